"""The robust law's ablation and its nominal reference (README, "Robust tracking").

1. **Ablation**: the campaign of ``docs/robust_campaign/<scenario>.toml`` (the same draws: same
   seed, the first ``--runs`` cases) with the robust law alone, each of its additions switched off
   in turn through the sweep's ``[robust_gains]`` (0 switches one off; all off is the exact law),
   and the exact law beside it. Without the campaign's ``[identify]``: the ingredients are the
   law's, and each variant would fly the same manoeuvre again; what the manoeuvre buys is
   ``benchmarks/robust_identify.py``'s table, over the whole campaign.
2. **Nominal**: on the nominal plant in still water with ideal actuators, full state, each
   scenario: the exact and the robust law (RMS errors after 150 s, the commanded inputs' total
   variation per second, which the campaign's are compared with); and the robust law as the
   campaign flies it, with the pitch ratio of the nominal vehicle fitted to its own manoeuvre
   (the vehicle's actuators and sensor noise there, as in a sweep with ``[identify]``), over
   ``--seeds`` manoeuvres with their own noise, with the campaign's gate and without it.
3. **The pump alone**: the nominal plant in still water with full state, but the vehicle's
   actuators (the copy at half their rates, as in the campaign) and the scenario's start offset:
   the exact law, the robust law, and the robust law without its band's lead, without its
   learned trim, without its buoyancy band, without depth first, and without both.
4. **Depth first over the campaign** (its first 1000 cases, all runs) and **the sawtooth's
   conditions one at a time** (40 cases: the pump alone, then with the current).

Not a test: it asserts nothing. Prints markdown, writes ``--out`` (.md and .json).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import time
from pathlib import Path

import numpy as np

import glider
from benchmarks.robust_identify import campaign_store
from glider._io import write_text
from glider.batch import IDENTIFY_SEED, case_metrics, load_sweep_spec, run_sweep
from glider.control import RobustGains
from glider.feasibility import steady_conditions
from glider.field import Actuators
from glider.identify import GATE, MAX_MARGIN, identified_ratio, pitch_ratio, ratio_spread
from glider.loops import LoopSpec
from glider.observer import SensorModel
from glider.scenario import load_scenario

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ("spiral", "sawtooth", "arbitrary")
DEPTH_FIRST = 0.05
WITH_AND_WITHOUT_DEPTH_FIRST = ((f"robust (defaults: depth first at {DEPTH_FIRST} m)", {}),
                                ("without depth first (depth_scale = 0)", {"depth_scale": 0.0}))
NO_FILTER = {"tau_angle": 0.0, "tau_rate": 0.0, "tau_depth": 0.0, "tau_velocity": 0.0}
VARIANTS = {
    "robust (the defaults: estimator, filter, smooth target neighbourhood, buoyancy governor, "
    "depth first, buoyancy band with its learned trim and lead, saturation-aware priority)": {},
    "without the disturbance estimator (w_d = 0)": {"w_d": 0.0},
    "without the measurement filter (its four time constants 0)": NO_FILTER,
    "without the filter's bias estimate (k_bias = 0)": {"k_bias": 0.0},
    "without the smooth target neighbourhood (smooth = 0: the paper's switch and rho_e cos psi_e)":
        {"smooth": 0.0},
    "without the buoyancy governor (m0_shed = 0)": {"m0_shed": 0.0},
    "without the band's lead (m0_lead = 0: centred on the copy's present buoyancy)": {"m0_lead": 0.0},
    "without the band's learned trim (tau_trim = 0: centred on the copy's buoyancy)": {"tau_trim": 0.0},
    "without the buoyancy band (m0_band = 0)": {"m0_band": 0.0},
    f"without depth first (depth_scale = 0; the default is {DEPTH_FIRST} m)": {"depth_scale": 0.0},
    "with the tail's re-solve too (resolve = 2: delta from the turn row with the clipped m0 and rp1)":
        {"resolve": 2.0},
    "without saturation-aware priority (resolve = 0: each input of the joint solution clipped alone)":
        {"resolve": 0.0},
    "all off (= exact law)": dataclasses.asdict(RobustGains.off()),
}


def quantiles(values: np.ndarray) -> tuple[float, float]:
    finite = values[np.isfinite(values)]
    if not finite.size:
        return math.nan, math.nan
    return float(np.median(finite)), float(np.percentile(finite, 90))


def _row(spec, scenario: str, name: str) -> dict:
    result = run_sweep(spec, workers=2, progress=False)
    loop = spec.loops[0]
    m = result.metrics
    return {"scenario": scenario, "variant": name, "runs": spec.runs,
            "diverged": int(result.diverged[loop]),
            "planar": quantiles(m["rms_after_rho_e"][loop]),
            "depth": quantiles(m["rms_after_z_e"][loop]),
            "tv_delta": quantiles(m["tv_delta"][loop]),
            "tv_m0": quantiles(m["tv_m0"][loop])}


def _spec(scenario: str, runs: int, gains: dict, **changes):
    base = load_sweep_spec(ROOT / "docs" / "robust_campaign" / f"{scenario}.toml")
    return dataclasses.replace(base, runs=runs, loops=(LoopSpec.from_label("bc-robust+obs"),),
                               robust_gains=gains, identify=None, **changes)


IDENTIFIED = "with the identification manoeuvre (the campaign's [identify]; from its store)"


def _campaign_row(scenario: str, runs: int) -> dict:
    """The robust law's row over the first ``runs`` cases of the campaign as committed (its store
    under results/robust/<scenario>, written by ``glider sweep`` and checked to be the campaign of
    the spec as it is now; gitignored): the law with the manoeuvre, beside the variants without it."""
    data, loop = campaign_store(scenario, runs)
    m = {k: np.asarray(data[k].values)[:runs, loop]
         for k in ("rms_after_rho_e", "rms_after_z_e", "tv_delta", "tv_m0")}
    return {"scenario": scenario, "variant": IDENTIFIED, "runs": runs,
            "diverged": int(np.asarray(data["diverged"].values)[:runs, loop].sum()),
            "planar": quantiles(m["rms_after_rho_e"]), "depth": quantiles(m["rms_after_z_e"]),
            "tv_delta": quantiles(m["tv_delta"]), "tv_m0": quantiles(m["tv_m0"])}


def ablation(runs: int) -> list[dict]:
    rows = []
    for scenario in SCENARIOS:
        rows += [_row(_spec(scenario, runs, gains), scenario, name) for name, gains in VARIANTS.items()]
        rows.append(_campaign_row(scenario, runs))
    return rows


def depth_first_campaign(runs: int) -> list[dict]:
    """The robust law with and without depth first over the campaign's first ``runs`` cases."""
    return [_row(_spec(scenario, runs, gains), scenario, name)
            for scenario in SCENARIOS
            for name, gains in WITH_AND_WITHOUT_DEPTH_FIRST]


def sawtooth_conditions(runs: int) -> list[dict]:
    """The sawtooth's campaign conditions one at a time: the nominal plant, the observer with its
    noise, the vehicle's actuators (the copy at half rates) and the scenario's start offset, with
    the pump alone and with the campaign's current, the robust law with and without depth first."""
    rows = []
    for condition, changes in (("the pump alone", {"current_speed": None}), ("the pump and the current", {})):
        for name, gains in WITH_AND_WITHOUT_DEPTH_FIRST:
            spec = _spec("sawtooth", runs, gains, params_rel_std={}, params_follow={}, start_offset_std={},
                         **changes)
            rows.append({**_row(spec, "sawtooth", name), "condition": condition})
    return rows


def _campaign_lines(title: str, rows: list[dict], first: str = "scenario") -> list[str]:
    lines = ["", title, "",
             f"| {first} | variant | diverged | planar RMS t>150 s (m) | depth RMS t>150 s (cm) | "
             "delta command TV (deg/s) | m0 command TV (g/s) |",
             "|---|---|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r.get('condition', r['scenario'])} | {r['variant']} | {r['diverged']} | "
                     f"{r['planar'][0]:.3f} / {r['planar'][1]:.3f} | "
                     f"{100 * r['depth'][0]:.1f} / {100 * r['depth'][1]:.1f} | "
                     f"{math.degrees(r['tv_delta'][0]):.1f} / {math.degrees(r['tv_delta'][1]):.1f} | "
                     f"{1e3 * r['tv_m0'][0]:.2f} / {1e3 * r['tv_m0'][1]:.2f} |")
    return lines


def nominal() -> list[dict]:
    rows = []
    for scenario in SCENARIOS:
        for label in ("bc-exact", "bc-robust", "bc-exact+obs", "bc-robust+obs"):
            result = glider.simulate(scenario, label)
            m = case_metrics(None, result)
            rows.append({"scenario": scenario, "loop": label, **m})
    return rows


def nominal_identified(seeds: int) -> list[dict]:
    """The nominal vehicle fitted to its own manoeuvre, ``seeds`` times (the sensors' noise seeded
    as a sweep's case ``k`` of seed 0 would be), and the robust law run with each fitted ratio on
    the nominal plant in still water (ideal actuators, full state and with the observer): the
    nominal target as the campaign flies the law, the fit's noise included. Twice: with the
    campaign's gate (its ``[identify] gate``; the ratio held at 0 within that many spreads) and
    without it (every fitted ratio used); and the spreads :func:`glider.identify.ratio_spread`
    gives each fit beside the spread of the ungated ratios over the seeds."""
    params = glider.load_params()
    rows = []
    for scenario in SCENARIOS:
        exact = case_metrics(None, glider.simulate(scenario, "bc-exact"))["rms_after_rho_e"]
        loaded = load_scenario(scenario)
        conditions = steady_conditions(loaded)
        spec = load_sweep_spec(ROOT / "docs" / "robust_campaign" / f"{scenario}.toml")
        gate = GATE if spec.identify_gate is None else spec.identify_gate
        gated, free, spreads = [], [], []
        for k in range(seeds):
            ratio, found = identified_ratio(params, params, loaded, spec.identify,
                                            SensorModel.default(seed=k + IDENTIFY_SEED),
                                            Actuators.of(params), gate=gate)
            gated.append(ratio)
            free.append(float(np.clip(pitch_ratio(found.params, params, conditions, MAX_MARGIN), -0.5, 0.5)))
            spreads.append(ratio_spread(found, params, conditions, MAX_MARGIN))
        for name, ratios in ((f"gate {gate:g}", gated), ("no gate", free)):
            for label in ("bc-robust", "bc-robust+obs"):
                runs = [case_metrics(None, glider.simulate(scenario, label, robust_gains={"pitch_ratio": r}))
                        for r in ratios]
                planar = np.array([m["rms_after_rho_e"] for m in runs])
                rows.append({"scenario": scenario, "loop": label, "gate": name, "seeds": seeds,
                             "ratios": ratios, "spreads": spreads,
                             "spread_of_ratios": float(np.std(free, ddof=1)),
                             "exact_full_state": exact, "planar": planar.tolist(),
                             "tv_delta": [m["tv_delta"] for m in runs]})
    return rows


def _identified_lines(rows: list[dict]) -> list[str]:
    title = (f"## Nominal plant, still water, ideal actuators: the law with the nominal vehicle's own "
             f"fitted ratio ({rows[0]['seeds']} manoeuvres, each with its noise; median / p90 / max)")
    lines = ["", title, "",
             "| scenario | loop | gate | fitted pitch_ratio: median, p90 of its size, held at 0 | "
             "planar RMS t>150 s (m) | against the exact law with full state | runs beyond 1.2x | "
             "delta command TV median (deg/s) |",
             "|---|---|---|---|---:|---:|---:|---:|"]
    for r in rows:
        planar, ratio = np.array(r["planar"]), np.array(r["ratios"])
        q = (np.median(planar), np.percentile(planar, 90), planar.max())
        lines.append(f"| {r['scenario']} | {r['loop']} | {r['gate']} | {np.median(ratio):+.4f}, "
                     f"{np.percentile(np.abs(ratio), 90):.4f}, {int((ratio == 0).sum())} | "
                     + " / ".join(f"{v:.4f}" for v in q) + " | "
                     + " / ".join(f"{v / r['exact_full_state']:.2f}x" for v in q) + " | "
                     f"{int((planar > 1.2 * r['exact_full_state']).sum())} of {r['seeds']} | "
                     f"{math.degrees(np.median(r['tv_delta'])):.2f} |")
    lines += ["", "The fitted ratio's spread from the sensors' noise (glider.identify.ratio_spread, "
              "median over the manoeuvres) against the standard deviation of the ungated ratios "
              "over them:", "", "| scenario | ratio_spread (median) | spread of the fitted ratios |",
              "|---|---:|---:|"]
    for r in rows[::4]:
        lines.append(f"| {r['scenario']} | {np.median(r['spreads']):.4f} | {r['spread_of_ratios']:.4f} |")
    return lines


def pump_alone() -> list[dict]:
    copy = Actuators.of(glider.load_params()).slower(0.5)
    variants = (("bc-exact", None), ("bc-robust", None), ("bc-robust", {"m0_lead": 0.0}),
                ("bc-robust", {"tau_trim": 0.0}),
                ("bc-robust", {"m0_band": 0.0}),
                ("bc-robust", {"depth_scale": 0.0}), ("bc-robust", {"depth_scale": 0.0, "m0_band": 0.0}))
    rows = []
    for scenario in SCENARIOS:
        for label, gains in variants:
            result = glider.simulate(scenario, label, actuators="vehicle", copy_actuators=copy,
                                     robust_gains=gains)
            name = label if gains is None else f"{label}, " + ", ".join(f"{k} = {v:g}"
                                                                       for k, v in gains.items())
            rows.append({"scenario": scenario, "loop": name, **case_metrics(None, result)})
    return rows


def _nominal_lines(title: str, rows: list[dict]) -> list[str]:
    lines = ["", title, "",
             "| scenario | loop | planar RMS t>150 s (m) | depth RMS t>150 s (cm) | "
             "delta command TV (deg/s) | m0 command TV (g/s) | "
             "rp1 command TV (mm/s) |", "|---|---|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['scenario']} | {r['loop']} | {r['rms_after_rho_e']:.4f} | "
                     f"{100 * r['rms_after_z_e']:.3f} | {math.degrees(r['tv_delta']):.2f} | "
                     f"{1e3 * r['tv_m0']:.3f} | {1e3 * r['tv_rp1']:.3f} |")
    return lines


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=200, help="cases per scenario and variant")
    parser.add_argument("--campaign-runs", type=int, default=1000,
                        help="cases for depth first over the campaign")
    parser.add_argument("--condition-runs", type=int, default=40, help="cases for the sawtooth's conditions")
    parser.add_argument("--seeds", type=int, default=20,
                        help="manoeuvres of the nominal vehicle for the nominal target with its fitted ratio")
    parser.add_argument("--out", type=Path, default=ROOT / "results" / "robust" / "ablation")
    args = parser.parse_args()
    started = time.time()
    rows = ablation(args.runs)
    nominal_rows = nominal()
    identified_rows = nominal_identified(args.seeds)
    pump_rows = pump_alone()
    campaign_rows = depth_first_campaign(args.campaign_runs)
    condition_rows = sawtooth_conditions(args.condition_runs)
    lines = _campaign_lines(f"## Ablation ({args.runs} cases per scenario of docs/robust_campaign/, "
                            "robust law with the observer; median / p90)", rows)[1:]
    lines += _nominal_lines("## Nominal plant, still water, ideal actuators", nominal_rows)
    lines += _identified_lines(identified_rows)
    lines += _nominal_lines("## Nominal plant, still water, full state, the vehicle's actuators "
                            "(copy at half rates)", pump_rows)
    lines += _campaign_lines(f"## Depth first over the campaign ({args.campaign_runs} cases per scenario, "
                             "all runs; median / p90)", campaign_rows)
    lines += _campaign_lines(f"## The sawtooth's conditions one at a time ({args.condition_runs} cases: the "
                             "nominal plant, the observer with its noise, the vehicle's actuators, the "
                             "scenario's start offset; median / p90)", condition_rows, first="condition")
    text = "\n".join(lines) + f"\n\n({time.time() - started:.0f} s)\n"
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_text(args.out.with_suffix(".md"), text)
    write_text(args.out.with_suffix(".json"),
               json.dumps({"ablation": rows, "nominal": nominal_rows, "nominal_identified": identified_rows,
                           "pump_alone": pump_rows,
                           "depth_first_campaign": campaign_rows, "sawtooth_conditions": condition_rows},
                          indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
