"""The identification manoeuvre over the robust campaign (README, "Robust tracking";
docs/robust.md, section 11).

For each scenario, the campaign of ``docs/robust_campaign/<scenario>.toml`` (its draws: same seed,
the first ``--runs`` cases) with the robust law and the observer alone, three times:

1. **copy's pitch**: the packaged law (``pitch_ratio = 0``), the campaign without its
   ``[identify]`` table;
2. **identified**: the same cases as the campaign ran them, with its ``[identify]`` table (each
   case flew the manoeuvre on its own plant first; its law tracked the fitted vehicle's
   ``pitch_ratio``, held at 0 within the table's gate): read from the campaign's own store
   (``results/robust/<scenario>``, written by its ``glider sweep``; gitignored), which must be
   the campaign of the spec as it is now;
3. **oracle**: the same cases with the true plant's still-water trim ratio
   (:func:`glider.identify.pitch_ratio` of the plant itself, its trims held to the same
   :data:`glider.identify.MAX_MARGIN` as the fitted vehicle's), which no glider knows.

Reported over the feasible runs (:func:`glider.feasibility.campaign_feasibility`, in the case's
current) and the infeasible ones apart: percentiles of the planar and depth RMS after 150 s and of
the tail command's activity, how many cases each ratio makes better, the fitted ratio's error
against the oracle's, the cases not identified, and those held at ratio 0 (the copy's pitch kept:
trims beyond the margin, or the fitted ratio within the gate). The copy's-pitch sweep is kept in a campaign
store under ``--stores`` and resumed there, so an interrupted run continues and a finished one is
read back. Not a test: it asserts nothing. About 4 minutes per scenario of 1000 cases on 2 cores
(the fits are the campaign's).
Prints markdown, writes ``--out`` (.md, .json, and _cdf.png).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

import glider
from glider._io import write_text
from glider.batch import CaseRunner, case_metrics, case_options, load_sweep_spec, run_sweep
from glider.errors import GliderError
from glider.feasibility import campaign_feasibility, steady_conditions
from glider.identify import MAX_MARGIN, pitch_ratio
from glider.loops import LoopSpec
from glider.params import load_params
from glider.scenario import load_scenario
from glider.store import STORE_NAME, describe, open_store

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ("spiral", "sawtooth", "arbitrary")
VARIANTS = ("copy's pitch", "identified", "oracle")
KEYS = ("rms_after_rho_e", "rms_after_z_e", "tv_delta", "tv_m0")


def campaign_spec(scenario: str, runs: int, identify: bool = False):
    """The robust campaign's spec for ``scenario``: its first ``runs`` cases, the robust law with
    the observer alone, with the campaign's own ``[identify]`` or without it."""
    base = load_sweep_spec(ROOT / "docs" / "robust_campaign" / f"{scenario}.toml")
    if identify and base.identify is None:
        raise GliderError(f"docs/robust_campaign/{scenario}.toml has no [identify] table")
    return dataclasses.replace(base, runs=runs, loops=(LoopSpec.from_label("bc-robust+obs"),),
                               identify=base.identify if identify else None)


def campaign_store(scenario: str, runs: int):
    """The campaign's own store for ``scenario`` (``results/robust/<scenario>``), checked to be the
    campaign of ``docs/robust_campaign/<scenario>.toml`` as it is now, with at least ``runs`` cases;
    and the index of its robust loop with the observer. Exits naming the folder otherwise."""
    folder = ROOT / "results" / "robust" / scenario
    command = (f"glider sweep --spec docs/robust_campaign/{scenario}.toml --out results/robust/{scenario} "
               f"--scheduler local")
    if not (folder / STORE_NAME).exists():
        raise SystemExit(f"{folder}: no campaign store; run {command}")
    data = open_store(folder)
    spec = load_sweep_spec(ROOT / "docs" / "robust_campaign" / f"{scenario}.toml")
    record = data.attrs["glider_campaign"]
    if record["spec"] != describe(spec, load_params(), None)["spec"] or not record.get("complete"):
        raise SystemExit(f"{folder}: not the finished campaign of docs/robust_campaign/{scenario}.toml; "
                         f"run {command}")
    if data.sizes["case"] < runs:
        raise SystemExit(f"{folder}: {data.sizes['case']} cases stored, {runs} asked for")
    return data, [str(v) for v in data["loop"].values].index("bc-robust+obs")


def stored_sweep(spec, folder: Path, workers: int):
    """``spec`` run into ``folder``'s store (on ``workers`` threads), resumed where one is there
    already."""
    resume = (folder / STORE_NAME).exists()
    run_sweep(spec, workers=workers, progress=False, store=folder, resume=resume)
    return open_store(folder)


def _oracle_chunk(args: tuple[str, int, int, int]) -> np.ndarray:
    """Cases ``start`` to ``stop - 1`` with their plant's own trim ratio: (ratio, *KEYS)."""
    scenario, runs, start, stop = args
    spec = campaign_spec(scenario, runs, identify=True)     # case_options takes the ratio given, no fit
    params = load_params()
    runner = CaseRunner(spec, params)
    conditions = steady_conditions(runner.scenario)
    out = np.full((stop - start, 1 + len(KEYS)), math.nan)
    for row, index in enumerate(range(start, stop)):
        case = runner.case(index)
        try:
            ratio = float(np.clip(pitch_ratio(case.plant_params, params, conditions, MAX_MARGIN), -0.5, 0.5))
        except GliderError:     # the plant's trim for one of the copy's glides is not physical
            ratio = math.nan
        options = case_options(spec, params, case, runner.scenario, pitch_ratio=ratio)
        metrics = case_metrics(case, runner.run(spec.loops[0], case, options))
        out[row] = [ratio, *(metrics[k] for k in KEYS)]
    return out


def oracle(scenario: str, runs: int, workers: int) -> np.ndarray:
    """Every case with its plant's own trim ratio, on ``workers`` processes: (runs, 1 + KEYS)."""
    edges = np.linspace(0, runs, 4 * workers + 1).astype(int)
    chunks = [(scenario, runs, int(a), int(b)) for a, b in zip(edges[:-1], edges[1:], strict=True) if b > a]
    with ProcessPoolExecutor(workers) as pool:
        return np.concatenate(list(pool.map(_oracle_chunk, chunks)))


def quantiles(values: np.ndarray) -> tuple[float, float]:
    if not values.size:
        return math.nan, math.nan
    return float(np.median(values)), float(np.percentile(values, 90))


def scenario_rows(scenario: str, runs: int, stores: Path, workers: int) -> dict:
    fitted, loop = campaign_store(scenario, runs)       # first: a stale store stops before any sweep
    started = time.time()
    base = stored_sweep(campaign_spec(scenario, runs), stores / scenario / "base", workers)
    sweep_s = time.time() - started
    feasible = campaign_feasibility(base)
    truth = oracle(scenario, runs, workers)
    names = [str(n) for n in fitted["input"].values]
    inputs = np.asarray(fitted["inputs"].values)[:runs]
    ratio, identified = inputs[:, names.index("pitch_ratio")], inputs[:, names.index("identified")]
    values = {VARIANTS[0]: {k: np.asarray(base[k].values)[:, 0] for k in KEYS},
              VARIANTS[1]: {k: np.asarray(fitted[k].values)[:runs, loop] for k in KEYS},
              VARIANTS[2]: {k: truth[:, 1 + i] for i, k in enumerate(KEYS)}}
    diverged = {VARIANTS[0]: int(np.asarray(base["diverged"].values).sum()),
                VARIANTS[1]: int(np.asarray(fitted["diverged"].values)[:runs, loop].sum())}
    theta = abs(glider.steady_state(load_params(),
                                    steady_conditions(load_scenario(scenario))[0]).theta)
    rows = []
    for subset, mask in (("feasible", feasible), ("infeasible", ~feasible)):
        for name in VARIANTS:
            v, copy = values[name], values[VARIANTS[0]]["rms_after_rho_e"][mask]
            rows.append({"scenario": scenario, "runs": subset, "count": int(mask.sum()), "variant": name,
                         "planar": quantiles(v["rms_after_rho_e"][mask]),
                         "depth": quantiles(v["rms_after_z_e"][mask]),
                         "tv_delta": quantiles(v["tv_delta"][mask]),
                         "tv_m0": quantiles(v["tv_m0"][mask]),
                         "better_planar": None if name == VARIANTS[0] else int(
                             (v["rms_after_rho_e"][mask] < copy).sum())})
    held = (identified == 1) & (ratio == 0.0)               # beyond the margin, or within the gate
    held_oracle = truth[:, 0] == 0.0                         # beyond the margin
    error = np.abs(ratio - truth[:, 0])[feasible & (identified == 1) & np.isfinite(truth[:, 0])
                                        & ~held & ~held_oracle]
    return {"scenario": scenario, "rows": rows, "feasible": int(feasible.sum()), "runs": runs,
            "diverged": diverged, "not_identified": np.flatnonzero(identified == 0).tolist(),
            "no_oracle": np.flatnonzero(~np.isfinite(truth[:, 0])).tolist(),
            "held": {subset: [int((held & mask).sum()), int((held_oracle & mask).sum())]
                     for subset, mask in (("feasible", feasible), ("infeasible", ~feasible))},
            "ratio_error": quantiles(error),
            "ratio_error_deg": [math.degrees(e * theta) for e in quantiles(error)],
            "copy_sweep_s": sweep_s,
            "cdf": {name: np.sort(values[name]["rms_after_rho_e"][feasible]).tolist() for name in VARIANTS},
            "cdf_depth": {name: np.sort(values[name]["rms_after_z_e"][feasible]).tolist()
                          for name in VARIANTS}}


def markdown(results: list[dict]) -> str:
    lines = ["## The pitch reference from an identification manoeuvre (robust law with the observer; "
             "after 150 s, median / p90)", "",
             "| scenario | runs | pitch reference | planar RMS (m) | depth RMS (cm) | "
             "delta command TV (deg/s) | m0 command TV (g/s) | better planar than the copy's pitch |",
             "|---|---|---|---:|---:|---:|---:|---:|"]
    for res in results:
        for r in res["rows"]:
            better = "" if r["better_planar"] is None else f"{r['better_planar']} of {r['count']}"
            lines.append(f"| {r['scenario']} | {r['runs']} ({r['count']}) | {r['variant']} | "
                         f"{r['planar'][0]:.3f} / {r['planar'][1]:.3f} | "
                         f"{100 * r['depth'][0]:.1f} / {100 * r['depth'][1]:.1f} | "
                         f"{math.degrees(r['tv_delta'][0]):.2f} / {math.degrees(r['tv_delta'][1]):.2f} | "
                         f"{1e3 * r['tv_m0'][0]:.2f} / {1e3 * r['tv_m0'][1]:.2f} | {better} |")
    lines += ["", "| scenario | cases | fitted ratio's error against the oracle's, feasible, both "
              "ratios used (median / p90) | not identified | no oracle (the plant's own trim not "
              "physical: the copy's pitch) | ratio held at 0, copy's pitch kept (identified: trims "
              "beyond the margin or the ratio within the gate; oracle: beyond the margin; feasible / "
              "infeasible runs) | diverged (copy's pitch, identified) |",
              "|---|---:|---|---|---|---|---|"]
    for res in results:
        e, d = res["ratio_error"], res["ratio_error_deg"]
        lines.append(f"| {res['scenario']} | {res['runs']} | {e[0]:.4f} / {e[1]:.4f} "
                     f"({d[0]:.2f} / {d[1]:.2f} deg of the first glide's pitch) | "
                     f"{len(res['not_identified'])} {res['not_identified'][:10]} | "
                     f"{len(res['no_oracle'])} {res['no_oracle'][:10]} | "
                     f"{res['held']['feasible'][0]}, {res['held']['feasible'][1]} / "
                     f"{res['held']['infeasible'][0]}, {res['held']['infeasible'][1]} | "
                     f"{res['diverged'][VARIANTS[0]]}, {res['diverged'][VARIANTS[1]]} |")
    return "\n".join(lines)


def figure(results: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from glider.plots import save_figure

    fig, axes = plt.subplots(2, len(results), figsize=(4.6 * len(results), 7.2), squeeze=False)
    styles = {VARIANTS[0]: ("tab:gray", "-"), VARIANTS[1]: ("tab:blue", "-"), VARIANTS[2]: ("k", ":")}
    labels = {VARIANTS[0]: "copy's pitch (no manoeuvre)",
              VARIANTS[1]: "identified (the campaign: its margin and gate)",
              VARIANTS[2]: "oracle (the plant's own trim ratio)"}
    for col, res in enumerate(results):
        for row, (key, scale, unit, target) in enumerate((("cdf", 1.0, "m", (0.15, 0.4)),
                                                         ("cdf_depth", 100.0, "cm", (2.0, 20.0)))):
            ax = axes[row, col]
            for name in VARIANTS:
                v = np.asarray(res[key][name]) * scale
                color, line = styles[name]
                ax.plot(v, np.arange(1, v.size + 1) / v.size, line, color=color, label=labels[name])
            for t, q in zip(target, (0.5, 0.9), strict=True):
                ax.plot([t], [q], "v", color="tab:red", ms=7,
                        label="targets (median, p90): pass left of them" if t == target[0] else None)
            ax.set_xscale("log")
            what = "planar" if row == 0 else "depth"
            ax.set_xlabel(f"{what} error RMS after 150 s ({unit})")
            ax.set_ylabel("fraction of feasible runs")
            ax.set_title(f"{res['scenario']}: {what} ({res['feasible']} feasible of {res['runs']})")
            ax.grid(True, which="both", alpha=0.3)
            if row == 0 and col == min(1, len(results) - 1):   # the sawtooth's empty corner
                ax.legend(loc="lower right", fontsize=8)
    fig.suptitle("Robust law's pitch reference: the copy's, the identified vehicle's, "
                 "the true plant's (oracle)", fontsize=10 if len(results) == 1 else 12)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=1000, help="cases per scenario")
    parser.add_argument("--scenarios", nargs="+", default=list(SCENARIOS), choices=SCENARIOS)
    parser.add_argument("--workers", type=int, default=2, help="worker processes")
    parser.add_argument("--stores", type=Path, default=ROOT / "results" / "robust" / "identify_stores",
                        help="where the sweeps' campaign stores are kept and resumed (large; not committed)")
    parser.add_argument("--out", type=Path, default=ROOT / "results" / "robust" / "identify")
    args = parser.parse_args()
    started = time.time()
    results = [scenario_rows(s, args.runs, args.stores, args.workers) for s in args.scenarios]
    text = markdown(results) + f"\n\n({time.time() - started:.0f} s)\n"
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_text(args.out.with_suffix(".md"), text)
    write_text(args.out.with_suffix(".json"),
               json.dumps([{k: v for k, v in r.items() if not k.startswith("cdf")} for r in results],
                          indent=1) + "\n")
    figure(results, args.out.parent / f"{args.out.name}_cdf.png")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
