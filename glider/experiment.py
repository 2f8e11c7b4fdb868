"""The paper's experiment (Sec. IV): every scenario, every controller, figures, data and a table."""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from ._native import vector_names
from .metrics import COMPONENTS, INPUT_NAMES, TRANSIENT
from .params import Params, load_params
from .plots import observer_figure, scenario_figure
from .scenario import packaged_scenarios
from .simulate import SimulationResult, simulate

CONTROLLER_SETS = {
    "bc-simplified": {"controller": "bc", "law": "simplified"},
    "bc-exact": {"controller": "bc", "law": "exact"},
    "pid-paper": {"controller": "pid", "pid_gains": "paper"},
    "pid-retuned": {"controller": "pid", "pid_gains": "retuned"},
    "bc-simplified+obs": {"controller": "bc", "law": "simplified", "feedback": "observer"},
    "bc-exact+obs": {"controller": "bc", "law": "exact", "feedback": "observer"},
    "pid-paper+obs": {"controller": "pid", "pid_gains": "paper", "feedback": "observer"},
    "bc-exact+dr": {"controller": "bc", "law": "exact", "feedback": "dead-reckoning"},
}
"""Every run of the experiment; ``+obs`` runs close the loop through the velocity observer with
the packaged sensor noise (seed 0) and a 50 % initial velocity error; ``+dr`` also dead-reckons
x and y instead of measuring them."""
FIGURE_CONTROLLERS = ("bc-simplified", "bc-exact", "pid-paper")


def save_run(result: SimulationResult, path: Path) -> Path:
    """Write a run as ``.npz`` (plain arrays with their column names; no pickled objects)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(
        path, t=result.t, x=result.x, u=result.u, u_raw=result.u_raw,
        pose_d=result.reference.pose, pose_d_dot=result.reference.pose_dot,
        pose_d_ddot=result.reference.pose_ddot, x_copy=result.reference.x,
        errors=result.errors, zeta=result.zeta, lyapunov=result.lyapunov, flags=result.flags,
        x_hat=result.x_hat,
        state_names=np.array(vector_names("state")), input_names=np.array(vector_names("input")),
        error_names=np.array(vector_names("errors")), flag_names=np.array(vector_names("flags")),
        status=np.array(result.status), message=np.array(result.message),
        scenario=np.array(result.scenario), controller=np.array(result.controller),
    )
    return path


def load_run(path: Path | str) -> dict[str, np.ndarray]:
    """Read a run written by :func:`save_run` (``allow_pickle=False``)."""
    with np.load(path, allow_pickle=False) as data:
        return {k: data[k] for k in data.files}


def metrics_rows(results: Sequence[SimulationResult]) -> list[dict]:
    """One flat row of metrics per run."""
    rows = []
    nan = float("nan")
    for r in results:
        row = {"scenario": r.scenario, "controller": r.controller, "status": r.status}
        if r.t.size < 2:  # stopped at once: nothing to summarise, but keep its row and status
            row.update({f"{k}_{c}": nan for k in ("rms", "rms_after", "final") for c in COMPONENTS})
            row.update({f"{k}_{n}": nan for k in ("effort_rms", "saturated", "tv_per_s")
                        for n in INPUT_NAMES})
            rows.append(row)
            continue
        m = r.metrics
        for comp in COMPONENTS:
            row[f"rms_{comp}"] = m["rms"][comp]
            row[f"rms_after_{comp}"] = m["rms_after"][comp]
            row[f"final_{comp}"] = m["final"][comp]
        for name in INPUT_NAMES:
            row[f"effort_rms_{name}"] = m["effort_rms"][name]
            row[f"saturated_{name}"] = m["saturated_fraction"][name]
            row[f"tv_per_s_{name}"] = m["total_variation_per_s"][name]
        if "velocity_error" in m:
            row.update({f"v_err_{k}": v for k, v in m["velocity_error"].items()})
        rows.append(row)
    return rows


def markdown_table(rows: Sequence[dict]) -> str:
    """The comparison table: errors after the transient and over the run, effort, saturation."""
    t = f"{TRANSIENT:.0f}"
    head = (f"| scenario | controller | rho_e RMS t>{t} s (m) | x_e / y_e RMS t>{t} (m) "
            f"| z_e RMS t>{t} (cm) | theta_e RMS t>{t} (deg) | rho_e RMS all (m) "
            "| final rho_e (m) | RMS m0 (kg) / rp1 (mm) / delta (deg) | saturated m0 / rp1 / delta (%) "
            "| TV per s m0 (g/s) / rp1 (mm/s) / delta (deg/s) |")
    lines = [head, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(
            f"| {r['scenario']} | {r['controller']}"
            f"{'' if r['status'] == 'ok' else ' (' + r['status'] + ')'} | {r['rms_after_rho_e']:.3f} "
            f"| {r['rms_after_x_e']:.3f} / {r['rms_after_y_e']:.3f} | {100 * r['rms_after_z_e']:.2f} "
            f"| {math.degrees(r['rms_after_theta_e']):.2f} | {r['rms_rho_e']:.3f} "
            f"| {abs(r['final_rho_e']):.3f} "
            f"| {r['effort_rms_m0']:.3f} / {1e3 * r['effort_rms_rp1']:.2f} / "
            f"{math.degrees(r['effort_rms_delta']):.1f} "
            f"| {100 * r['saturated_m0']:.1f} / {100 * r['saturated_rp1']:.1f} / "
            f"{100 * r['saturated_delta']:.1f} "
            f"| {1e3 * r['tv_per_s_m0']:.2f} / {1e3 * r['tv_per_s_rp1']:.3f} / "
            f"{math.degrees(r['tv_per_s_delta']):.2f} |")
    observed = [r for r in rows if "v_err_rms_settled" in r]
    if observed:
        settle = f"{observed[0]['v_err_settle_s']:.0f}"
        lines += ["", f"| scenario | controller | v-error RMS t>{settle} s (m/s) "
                  f"| max t>{settle} s (m/s) | last time above 5 % of speed (s) |",
                  "|---|---|---:|---:|---:|"]
        for r in observed:
            lines.append(f"| {r['scenario']} | {r['controller']} | {r['v_err_rms_settled']:.4f} "
                         f"| {r['v_err_max_settled']:.4f} | {r['v_err_last_above_5pct']:.1f} |")
    return "\n".join(lines)


def run_experiment(out: Path | str, scenarios: Sequence[str] | None = None,
                   controllers: Sequence[str] | None = None, params: Params | None = None,
                   progress: bool = True) -> list[SimulationResult]:
    """Run every (scenario, controller) pair; write figures, run data and the metrics table.

    Writes ``OUT/<scenario>.png``, ``OUT/runs/<scenario>_<controller>.npz``, ``OUT/metrics.md``
    and ``OUT/metrics.json``.
    """
    out = Path(out)
    params = params or load_params()
    scenarios = list(scenarios or packaged_scenarios())
    controllers = list(controllers or CONTROLLER_SETS)
    for name in controllers:
        if name not in CONTROLLER_SETS:
            raise ValueError(f"unknown controller set {name!r} (known: {sorted(CONTROLLER_SETS)})")
    jobs = [(s, c) for s in scenarios for c in controllers]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(jobs, desc="closed-loop runs", unit="run")
    results = []
    for scenario, name in jobs:
        if bar is not None:
            bar.set_postfix_str(f"{scenario}/{name}")
        result = simulate(scenario, params=params, **CONTROLLER_SETS[name])
        save_run(result, out / "runs" / f"{scenario}_{name}.npz")
        results.append(result)
        if bar is not None:
            bar.update()
    if bar is not None:
        bar.close()
    for scenario in scenarios:
        shown = [r for r in results if r.scenario == scenario and r.controller in FIGURE_CONTROLLERS]
        if shown:
            scenario_figure(shown, out / f"{scenario}.png", f"Scenario '{scenario}': reference vs "
                            "backstepping (both laws) vs PID")
        observed = [r for r in results if r.scenario == scenario
                    and r.controller.endswith(("+obs", "+dr"))]
        if observed:
            observer_figure(observed, out / f"{scenario}_observer.png")
    rows = metrics_rows(results)
    (out / "metrics.md").write_text(markdown_table(rows) + "\n")
    (out / "metrics.json").write_text(json.dumps(rows, indent=1) + "\n")
    return results
