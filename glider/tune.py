"""Retune the PID baseline by optimisation (scipy) on a scenario, and save the gains as data."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
from scipy.optimize import minimize

from ._checks import optional_instance
from ._io import write_text
from .errors import ArgumentError, GliderError
from .params import Params, load_params
from .pid import CHANNELS, PIDChannel, PIDGains
from .simulate import simulate

FLOOR = 1e-3
"""Gains are optimised in log space; a zero starting gain starts from this."""


def tracking_cost(result) -> float:
    """RMS over the run of rho_e (m) + z_e (m) + theta_e (rad); inf for a diverged run.

    Parameters
    ----------
    result : SimulationResult
        The run.
    """
    if result.status != "ok":
        return math.inf
    err = result.position_error
    rms = lambda a: float(np.sqrt(np.mean(a**2)))  # noqa: E731
    return rms(result.errors[:, 0]) + rms(err[:, 2]) + rms(err[:, 3])


def _gains(log_k: np.ndarray) -> PIDGains:
    k = np.exp(log_k).reshape(3, 3)
    return PIDGains(name="retuned", **{c: PIDChannel(*k[i]) for i, c in enumerate(CHANNELS)})


def tune_pid(scenario: str = "arbitrary", start: PIDGains | None = None, params: Params | None = None,
             max_evaluations: int = 200, progress: bool = True) -> tuple[PIDGains, dict]:
    """Nelder-Mead on the log of the nine gains, minimising :func:`tracking_cost` on ``scenario``.

    Parameters
    ----------
    scenario : str
        The scenario tuned on.
    start : PIDGains, optional
        Starting gains (default: the paper's); a gain below :data:`FLOOR` starts at it (the
        search is on the gains' logarithms).
    params : Params, optional
        The vehicle.
    max_evaluations : int
        Runs allowed (a positive integer).
    progress : bool
        Progress bar.

    Returns
    -------
    PIDGains, dict
        The tuned gains and a report (costs before and after, evaluations).
    """
    if isinstance(max_evaluations, bool) or not isinstance(max_evaluations, (int, np.integer)) \
            or max_evaluations < 1:
        raise ArgumentError(f"max_evaluations must be a positive integer, got {max_evaluations!r}")
    optional_instance(start, PIDGains, "start", "PIDGains or None")
    optional_instance(params, Params, "params", "glider.Params or None")
    params = params or load_params()
    start = start or PIDGains.load("paper")
    k0 = np.array([[getattr(start, c).kp, getattr(start, c).ki, getattr(start, c).kd]
                   for c in CHANNELS])
    x0 = np.log(np.maximum(k0, FLOOR)).ravel()
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=max_evaluations, desc=f"tuning PID on {scenario}", unit="run")

    def cost(log_k):
        if bar is not None:
            bar.update()
        return tracking_cost(simulate(scenario, "pid", params=params, pid_gains=_gains(log_k)))

    before = tracking_cost(simulate(scenario, "pid", params=params, pid_gains=start))
    res = minimize(cost, x0, method="Nelder-Mead",
                   options={"maxfev": max_evaluations, "xatol": 1e-3, "fatol": 1e-5,
                            "initial_simplex": x0 + np.vstack([np.zeros(9), 0.7 * np.eye(9)])})
    if bar is not None:
        bar.close()
    if not math.isfinite(float(res.fun)):
        raise GliderError(f"tuning on {scenario} failed: every one of the {int(res.nfev)} runs "
                          "diverged or left the model's domain (cost inf); no gains written")
    tuned = _gains(res.x)
    return tuned, {"scenario": scenario, "cost_before": before, "cost_after": float(res.fun),
                   "evaluations": int(res.nfev), "cost": "RMS(rho_e) + RMS(z_e) + RMS(theta_e)"}


def write_gains(gains: PIDGains, report: dict, path: Path | str) -> Path:
    """Write tuned gains as a ``[pid.retuned]`` TOML table with its provenance (atomically).

    Parameters
    ----------
    gains : PIDGains
        The gains.
    report : dict
        From :func:`tune_pid`.
    path : str or Path
        Target file.
    """
    path = Path(path)
    scenario = " ".join(str(report["scenario"]).splitlines())       # one comment line
    note = (f"retuned on {report['scenario']}: cost {report['cost_before']:.4f} -> "
            f"{report['cost_after']:.4f}")
    lines = [
        "# PID gains retuned by `glider tune-pid` (Nelder-Mead on the log of the nine gains).",
        f"# Scenario: {scenario}; cost {report['cost']}: "
        f"{report['cost_before']:.4f} (paper gains) -> {report['cost_after']:.4f} "
        f"after {report['evaluations']} runs.",
        "# Data, not code: read by glider.pid.PIDGains.load('retuned').",
        "",
        "[pid.retuned]",
        f"note = {json.dumps(note)}",       # a TOML basic string: quotes and backslashes escaped
    ]
    for c in CHANNELS:
        ch = getattr(gains, c)
        lines.append(f"{c:<5} = {{ kp = {ch.kp:.6g}, ki = {ch.ki:.6g}, kd = {ch.kd:.6g} }}")
    write_text(path, "\n".join(lines) + "\n")
    return path
