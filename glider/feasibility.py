"""Can a plant follow a scenario's reference at all? Trims of the perturbed plant.

The virtual copy flies the nominal model. A plant that differs from it (a sweep's perturbed
parameters) can follow the copy's steady motion only if some steady glide or spiral of the plant,
with inputs within its limits, has the same horizontal speed, sink rate and turn rate. This
module finds the closest such trim by bounded least squares over the inputs (each evaluation is
the steady-state solver on the plant) and says whether it matches within a tolerance.

A scenario's steady conditions are its segments' inputs; a segment whose input is a sine table is
checked at the sine's two extremes (the steady motions its slow input sweeps between).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from .errors import GliderError
from .model import steady_state
from .params import Params
from .scenario import Scenario, Sine

TOLERANCE = {"relative": 0.02, "speed": 1e-3, "turn": 1e-3}
"""A trim matches when each of horizontal speed (m/s), sink rate (m/s) and turn rate (rad/s) is
within 2 % of the copy's, or within 1e-3 of it in absolute terms."""


@dataclass(frozen=True)
class Trim:
    """The closest trim of the plant to one steady condition of the copy.

    Attributes
    ----------
    reference_inputs : ndarray (3,)
        The copy's inputs.
    target : ndarray (3,)
        The copy's horizontal speed (m/s), sink rate (m/s) and turn rate (rad/s).
    inputs : ndarray (3,)
        The plant's closest trim, within its limits.
    achieved : ndarray (3,)
        Its horizontal speed, sink rate and turn rate.
    feasible : bool
        Whether each matches within :data:`TOLERANCE`.
    margin : float
        The largest fraction of an input's half-range the trim uses away from the centre of its
        limits (1: at a limit).
    """

    reference_inputs: np.ndarray
    target: np.ndarray
    inputs: np.ndarray
    achieved: np.ndarray
    feasible: bool
    margin: float


def steady_conditions(scenario: Scenario) -> list[np.ndarray]:
    """The scenario's steady input sets (distinct; sines at their extremes).

    Parameters
    ----------
    scenario : Scenario
        The scenario.
    """
    points: list[np.ndarray] = []
    for segment in scenario.segments:
        options = [[v] if not isinstance(v, Sine) else [v.offset - v.amplitude, v.offset + v.amplitude]
                   for v in segment.inputs]
        grid = np.array(np.meshgrid(*options, indexing="ij")).reshape(len(options), -1).T
        for u in grid:
            if not any(np.array_equal(u, q) for q in points):
                points.append(np.array(u, dtype=float))
    return points


def motion(params: Params, u: np.ndarray) -> np.ndarray:
    """Horizontal speed, sink rate and turn rate of the steady state at inputs ``u``.

    Parameters
    ----------
    params : Params
        The vehicle.
    u : ndarray (3,)
        The inputs.
    """
    s = steady_state(params, u, allow_outside=True)
    return np.array([s.speed * math.cos(s.glide_angle), s.descent_rate, s.turn_rate])


def closest_trim(plant: Params, params: Params, u_ref: np.ndarray) -> Trim:
    """The plant's trim closest to the copy's steady motion at ``u_ref``.

    Parameters
    ----------
    plant : Params
        The plant (perturbed).
    params : Params
        The nominal vehicle the copy flies.
    u_ref : ndarray (3,)
        The copy's inputs.
    """
    target = motion(params, u_ref)
    lower, upper = plant.limits.lower, plant.limits.upper
    scale = (upper - lower) / 2
    tol = np.maximum(TOLERANCE["relative"] * np.abs(target),
                     [TOLERANCE["speed"], TOLERANCE["speed"], TOLERANCE["turn"]])

    def residual(z: np.ndarray) -> np.ndarray:
        try:
            return (motion(plant, z * scale) - target) / tol
        except (GliderError, ValueError, FloatingPointError):
            return np.full(3, 1e3)

    start = np.clip(u_ref, lower, upper) / scale
    best = least_squares(residual, start, bounds=(lower / scale, upper / scale), x_scale=1.0,
                         diff_step=1e-4, max_nfev=80)
    inputs = best.x * scale
    achieved = best.fun * tol + target
    centre = (upper + lower) / 2
    return Trim(np.array(u_ref, dtype=float), target, inputs, achieved,
                bool(np.all(np.abs(best.fun) <= 1.0)), float(np.max(np.abs(inputs - centre) / scale)))


def feasible(plant: Params, params: Params, scenario: Scenario) -> tuple[bool, list[Trim]]:
    """Whether the plant can follow every steady condition of the scenario's copy.

    Parameters
    ----------
    plant : Params
        The plant (perturbed).
    params : Params
        The nominal vehicle.
    scenario : Scenario
        The scenario.

    Returns
    -------
    (bool, list of Trim)
        All feasible, and the trim of each condition.
    """
    trims = [closest_trim(plant, params, u) for u in steady_conditions(scenario)]
    return all(t.feasible for t in trims), trims


def campaign_feasibility(data, params: Params | None = None) -> np.ndarray:
    """Per case of a stored campaign, whether its plant is :func:`feasible` for the campaign's
    scenario (the plant rebuilt from the stored factors; the current is not part of a trim).

    Parameters
    ----------
    data : xarray.Dataset
        From :func:`glider.store.open_store`.
    params : Params or None
        The nominal vehicle; default: the campaign's vehicle by name, which must still hold the
        values the campaign was run with.

    Returns
    -------
    ndarray of bool (runs,)
        False for cases not stored.
    """
    from .batch import perturbed_plant
    from .params import load_params
    from .scenario import load_scenario
    from .store import ATTRIBUTE, done_cases

    record = data.attrs[ATTRIBUTE]
    vehicle = record["vehicle"]
    if params is None:
        params = load_params(vehicle["name"])
    own = dict(params.values)
    changed = sorted(k for k, v in vehicle["values"].items() if own.get(k) != v)
    if changed:
        raise GliderError(f"vehicle {params.name!r} differs from the campaign's in {changed[:5]}: "
                          "give the vehicle the campaign was run with")
    scenario = load_scenario(record["spec"]["scenario"])
    follow = record["spec"].get("params_follow") or {}
    names = [str(n) for n in data["input"].values] if "input" in data.coords else []
    inputs = np.asarray(data["inputs"].values) if names else np.zeros((record["runs"], 0))
    done = done_cases(data)
    out = np.zeros(record["runs"], bool)
    for case in np.flatnonzero(done):
        factors = {n[len("factor."):]: float(v) for n, v in zip(names, inputs[case], strict=True)
                   if n.startswith("factor.")}
        out[case] = feasible(perturbed_plant(params, factors, follow), params, scenario)[0]
    return out
