"""Summary numbers of a closed-loop run: tracking errors, effort, saturation, chattering."""

from __future__ import annotations

import numpy as np

TRANSIENT = 150.0
"""s; "after the transient" means t > TRANSIENT."""
COMPONENTS = ("x_e", "y_e", "z_e", "theta_e", "rho_e")
INPUT_NAMES = ("m0", "rp1", "delta")


def _rms(a: np.ndarray) -> float:
    return float(np.sqrt(np.mean(a**2))) if a.size else float("nan")


def compute_metrics(result, transient: float = TRANSIENT) -> dict:
    """Metrics of a :class:`~glider.simulate.SimulationResult` (SI units; angles in rad).

    - ``rms``, ``rms_after``, ``final``: per component (x_e, y_e, z_e, theta_e, and the true
      planar distance rho_e), over the whole run, after ``transient`` s, and at the last sample.
    - ``effort_rms``: RMS of each input (kg, m, rad).
    - ``saturated_fraction``: fraction of steps with each input at a limit.
    - ``total_variation_per_s``: sum of |u_k+1 - u_k| per second of run, per input (chattering).
    - ``velocity_error`` (observer runs): see :func:`velocity_error_metrics`.
    """
    if result.t.size < 2:
        raise ValueError(f"metrics need at least two samples; the run has {result.t.size} "
                         f"({result.status}: {result.message})")
    err = result.position_error
    # The true planar distance (not the controller's rho_e, which is what it saw: with dead
    # reckoning the two differ by the position estimate's error).
    comps = np.column_stack([err, np.hypot(err[:, 0], err[:, 1])])
    after = result.t > transient
    dt = float(result.t[1] - result.t[0]) if result.t.size > 1 else float("nan")
    span = max(result.t[-1] - result.t[0], dt) if result.t.size else float("nan")
    tv = np.abs(np.diff(result.u, axis=0)).sum(axis=0) / span
    extra = {}
    if result.settings.get("feedback", "state") != "state":
        extra["velocity_error"] = velocity_error_metrics(result)
    return extra | {
        "status": result.status,
        "rms": dict(zip(COMPONENTS, map(_rms, comps.T), strict=True)),
        "rms_after": dict(zip(COMPONENTS, map(_rms, comps[after].T), strict=True)),
        "final": dict(zip(COMPONENTS, map(float, comps[-1]), strict=True)),
        "effort_rms": dict(zip(INPUT_NAMES, map(_rms, result.u.T), strict=True)),
        "saturated_fraction": dict(zip(INPUT_NAMES, map(float, result.flags[:, :3].mean(axis=0)),
                                       strict=True)),
        "total_variation_per_s": dict(zip(INPUT_NAMES, map(float, tv), strict=True)),
    }


def velocity_error_metrics(result, settle: float = 20.0) -> dict:
    """Observer accuracy: RMS and max of |v_hat - v| (m/s) after ``settle`` s (``rms_settled``,
    ``max_settled``), and the last time (s) the error exceeded 5 % of the speed."""
    err = np.linalg.norm(result.velocity_error, axis=1)
    speed = np.linalg.norm(result.x[:, 6:9], axis=1)
    late = result.t > settle
    above = np.flatnonzero(err > 0.05 * speed)
    return {
        "settle_s": settle,
        "rms_settled": _rms(err[late]),
        "max_settled": float(err[late].max()) if late.any() else float("nan"),
        "last_above_5pct": float(result.t[above[-1]]) if above.size else 0.0,
    }
