"""The robust law's ablation and its nominal reference (README, "Robust tracking").

1. **Ablation**: the campaign of ``docs/robust_campaign/<scenario>.toml`` (the same draws: same
   seed, the first ``--runs`` cases) with the robust law alone, each of its additions switched off
   in turn through the sweep's ``[robust_gains]`` (0 switches one off; all off is the exact law),
   and the exact law beside it.
2. **Nominal**: on the nominal plant in still water with ideal actuators, full state, each
   scenario: the exact and the robust law (RMS errors after 150 s, the commanded inputs' total
   variation per second, which the campaign's are compared with).
3. **The pump alone**: the nominal plant in still water with full state, but the vehicle's
   actuators (the copy at half their rates, as in the campaign) and the scenario's start offset:
   the exact law, the robust law, and the robust law with depth first.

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
from glider._io import write_text
from glider.batch import case_metrics, load_sweep_spec, run_sweep
from glider.field import Actuators
from glider.loops import LoopSpec

ROOT = Path(__file__).resolve().parent.parent
SCENARIOS = ("spiral", "sawtooth", "arbitrary")
DEPTH_FIRST = 0.05
VARIANTS = {
    "robust (the defaults: estimator, filter, smooth look-behind, buoyancy governor)": {},
    "without the disturbance estimator (w_d = 0)": {"w_d": 0.0},
    "without the measurement filter (tau_angle = tau_rate = 0)": {"tau_angle": 0.0, "tau_rate": 0.0},
    "without the smooth look-behind (smooth = 0)": {"smooth": 0.0},
    "without the buoyancy governor (m0_shed = 0)": {"m0_shed": 0.0},
    "all off (= exact law)": {"w_d": 0.0, "tau_angle": 0.0, "tau_rate": 0.0, "smooth": 0.0,
                              "m0_shed": 0.0},
    f"with depth first (depth_scale = {DEPTH_FIRST} m; off by default)": {"depth_scale": DEPTH_FIRST},
}


def quantiles(values: np.ndarray) -> tuple[float, float]:
    finite = values[np.isfinite(values)]
    if not finite.size:
        return math.nan, math.nan
    return float(np.median(finite)), float(np.percentile(finite, 90))


def ablation(runs: int) -> list[dict]:
    rows = []
    for scenario in SCENARIOS:
        base = load_sweep_spec(ROOT / "docs" / "robust_campaign" / f"{scenario}.toml")
        for name, gains in VARIANTS.items():
            spec = dataclasses.replace(base, runs=runs, loops=(LoopSpec.from_label("bc-robust+obs"),),
                                       robust_gains=gains)
            result = run_sweep(spec, workers=2, progress=False)
            loop = spec.loops[0]
            m = result.metrics
            rows.append({"scenario": scenario, "variant": name, "runs": runs,
                         "diverged": int(result.diverged[loop]),
                         "planar": quantiles(m["rms_after_rho_e"][loop]),
                         "depth": quantiles(m["rms_after_z_e"][loop]),
                         "tv_delta": quantiles(m["tv_delta"][loop]),
                         "tv_m0": quantiles(m["tv_m0"][loop])})
    return rows


def nominal() -> list[dict]:
    rows = []
    for scenario in SCENARIOS:
        for label in ("bc-exact", "bc-robust", "bc-exact+obs", "bc-robust+obs"):
            result = glider.simulate(scenario, label)
            m = case_metrics(None, result)
            rows.append({"scenario": scenario, "loop": label, **m})
    return rows


def pump_alone() -> list[dict]:
    vehicle = Actuators.of(glider.load_params())
    copy = Actuators(tuple(r * 0.5 for r in vehicle.rate), vehicle.tau)
    variants = (("bc-exact", None), ("bc-robust", None), ("bc-robust", {"depth_scale": DEPTH_FIRST}))
    rows = []
    for scenario in SCENARIOS:
        for label, gains in variants:
            result = glider.simulate(scenario, label, actuators="vehicle", copy_actuators=copy,
                                     robust_gains=gains)
            name = label if gains is None else f"{label}, depth_scale = {DEPTH_FIRST} m"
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
    parser.add_argument("--out", type=Path, default=ROOT / "results" / "robust" / "ablation")
    args = parser.parse_args()
    started = time.time()
    rows = ablation(args.runs)
    nominal_rows = nominal()
    pump_rows = pump_alone()
    lines = [f"## Ablation ({args.runs} cases per scenario of docs/robust_campaign/, robust law with "
             "the observer; median / p90)", "",
             "| scenario | variant | diverged | planar RMS t>150 s (m) | depth RMS t>150 s (cm) | "
             "delta command TV (deg/s) | m0 command TV (g/s) |",
             "|---|---|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['scenario']} | {r['variant']} | {r['diverged']} | "
                     f"{r['planar'][0]:.3f} / {r['planar'][1]:.3f} | "
                     f"{100 * r['depth'][0]:.1f} / {100 * r['depth'][1]:.1f} | "
                     f"{math.degrees(r['tv_delta'][0]):.1f} / {math.degrees(r['tv_delta'][1]):.1f} | "
                     f"{1e3 * r['tv_m0'][0]:.2f} / {1e3 * r['tv_m0'][1]:.2f} |")
    lines += _nominal_lines("## Nominal plant, still water, ideal actuators", nominal_rows)
    lines += _nominal_lines("## Nominal plant, still water, full state, the vehicle's actuators "
                            "(copy at half rates)", pump_rows)
    text = "\n".join(lines) + f"\n\n({time.time() - started:.0f} s)\n"
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_text(args.out.with_suffix(".md"), text)
    write_text(args.out.with_suffix(".json"),
               json.dumps({"ablation": rows, "nominal": nominal_rows, "pump_alone": pump_rows},
                          indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
