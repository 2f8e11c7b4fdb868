"""Summary numbers of a closed-loop run: tracking errors, effort, saturation, chattering."""

from __future__ import annotations

import numpy as np

from ._checks import real_number
from .errors import ArgumentError

TRANSIENT = 150.0
"""s; "after the transient" means t > TRANSIENT."""
COMPONENTS = ("x_e", "y_e", "z_e", "theta_e", "rho_e")
"""Error components summarised: Eq. 4's robot-minus-reference errors and the true planar distance."""


def _rms(a: np.ndarray) -> float:
    return float(np.sqrt(np.mean(a**2))) if a.size else float("nan")


def _mean(a: np.ndarray) -> float:
    return float(np.mean(a)) if a.size else float("nan")


def error_components(result) -> np.ndarray:
    """(N, 5) x_e, y_e, z_e (m), theta_e (rad) and the true planar distance rho_e (m).

    Parameters
    ----------
    result : SimulationResult
        The run.

    The true distance, not the controller's rho_e (what it saw): with dead reckoning the two
    differ by the position estimate's error.
    """
    err = result.position_error
    return np.column_stack([err, np.hypot(err[:, 0], err[:, 1])])


def tracking_summary(result, transient: float = TRANSIENT) -> dict[str, float]:
    """The few numbers a sweep keeps per run.

    Parameters
    ----------
    result : SimulationResult
        The run.
    transient : float
        "After the transient" means t > transient (s).

    Returns
    -------
    dict
        ``final_rho_e`` (m), ``rms_after_rho_e`` (m), ``rms_after_z_e`` (m); NaN where the run has
        no such samples. The same numbers, bitwise, as from :func:`error_components`, computed
        on the samples they need only (the records are in time order).
    """
    transient = real_number(transient, "transient", non_negative=True)
    nan = float("nan")
    if result.t.size == 0:
        return {"final_rho_e": nan, "rms_after_rho_e": nan, "rms_after_z_e": nan}
    x, pose = result.x, result.reference.pose
    after = slice(int(np.searchsorted(result.t, transient, side="right")), None)
    rho = np.hypot(x[after, 0] - pose[after, 0], x[after, 1] - pose[after, 1])
    final = np.hypot(x[-1:, 0] - pose[-1:, 0], x[-1:, 1] - pose[-1:, 1])
    return {"final_rho_e": float(final[0]), "rms_after_rho_e": _rms(rho),
            "rms_after_z_e": _rms(x[after, 2] - pose[after, 2])}


def compute_metrics(result, transient: float = TRANSIENT) -> dict:
    """Metrics of a :class:`~glider.results.SimulationResult` (SI units; angles in rad).

    Parameters
    ----------
    result : SimulationResult
        The run, of any length: a quantity a run is too short for is NaN (a run that stopped at
        step 0 has NaN everywhere).
    transient : float
        "After the transient" means t > transient (s).

    Returns
    -------
    dict

    - ``rms``, ``rms_after``, ``final``: per component (x_e, y_e, z_e, theta_e, and the true
      planar distance rho_e), over the whole run, after ``transient`` s, and at the last sample.
    - ``effort_rms``: RMS of each input (kg, m, rad).
    - ``saturated_fraction``: fraction of steps with each input at a limit.
    - ``total_variation_per_s``: sum of |u_k+1 - u_k| per second of run, per input (chattering).
    - ``velocity_error`` (observer runs): see :func:`velocity_error_metrics`.
    """
    transient = real_number(transient, "transient", non_negative=True)
    comps = error_components(result)
    inputs = result.input_names
    saturated = np.column_stack([result.signal("flags", f"saturated_{name}") != 0
                                 for name in inputs])
    after = result.t > transient
    nan = float("nan")
    tv = total_variation_per_s(result.t, result.u)
    last = comps[-1] if len(comps) else np.full(len(COMPONENTS), nan)
    extra = {}
    if result.settings.get("feedback", "state") != "state":
        with np.errstate(all="ignore"):  # a diverged run's last samples may overflow
            extra["velocity_error"] = velocity_error_metrics(result)
    return extra | {
        "status": result.status,
        "rms": dict(zip(COMPONENTS, map(_rms, comps.T), strict=True)),
        "rms_after": dict(zip(COMPONENTS, map(_rms, comps[after].T), strict=True)),
        "final": dict(zip(COMPONENTS, map(float, last), strict=True)),
        "effort_rms": dict(zip(inputs, map(_rms, result.u.T), strict=True)),
        "saturated_fraction": dict(zip(inputs, map(_mean, saturated.T), strict=True)),
        "total_variation_per_s": dict(zip(inputs, map(float, tv), strict=True)),
    }


def total_variation_per_s(t: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Sum of |u_k+1 - u_k| per second of run, per column of ``u`` (NaN for fewer than two
    samples): how fast an input is moved on average (chattering shows as a large value).

    Parameters
    ----------
    t : ndarray (N,)
        Time (s).
    u : ndarray (N, m)
        The input, sampled at ``t``.
    """
    t, u = np.asarray(t, dtype=float), np.asarray(u, dtype=float)
    if t.ndim != 1 or u.ndim != 2 or u.shape[0] != t.size:
        raise ArgumentError(f"t must be (N,) and u (N, m) with the same N, got {t.shape} and {u.shape}")
    if t.size < 2:
        return np.full(u.shape[1], float("nan"))
    if not np.all(np.diff(t) > 0):
        raise ArgumentError("t must increase")
    return np.abs(np.diff(u, axis=0)).sum(axis=0) / float(t[-1] - t[0])


def velocity_error_metrics(result, settle: float = 20.0) -> dict:
    """Observer accuracy: RMS and max of |v_hat - v| (m/s) after ``settle`` s (``rms_settled``,
    ``max_settled``), and the last time (s) the error exceeded 5 % of the speed.

    Parameters
    ----------
    result : SimulationResult
        An observer-feedback run.
    settle : float
        Time (s) after which the estimate counts as settled.
    """
    err = np.linalg.norm(result.velocity_error, axis=1)
    speed = np.linalg.norm(result.x[:, 6:9], axis=1)
    late = result.t > settle
    above = np.flatnonzero(err > 0.05 * speed)
    return {
        "settle_s": settle,
        "rms_settled": _rms(err[late]),
        "max_settled": float(err[late].max()) if late.any() else float("nan"),
        "last_above_5pct": (float(result.t[above[-1]]) if above.size
                            else 0.0 if result.t.size else float("nan")),
    }
