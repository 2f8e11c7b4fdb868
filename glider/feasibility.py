"""Can a plant follow a scenario's reference at all? Trims of the perturbed plant.

The virtual copy flies the nominal model. A plant that differs from it (a sweep's perturbed
parameters) can follow the copy's steady motion only if some steady glide or spiral of the plant,
with inputs within its limits, has the same horizontal speed, sink rate and turn rate. This
module finds the closest such trim by bounded least squares over the inputs (each evaluation is
the steady-state solver on the plant) and says whether it matches within a tolerance.

A scenario's steady conditions are its segments' inputs; a segment whose input is a sine table is
checked at the sine's two extremes (the steady motions its slow input sweeps between).

In a current the plant has to follow the copy over the ground, so the motion it must hold through
the water is the copy's less the current (:func:`water_motions`), on the courses where the copy
holds that condition (:func:`condition_courses`): a straight leg on its one course, a sine's
extreme on the courses the copy flies at those instants. A constant turn sweeps every course and
its water-relative motion is not steady; the plant must hold, quasi-steadily, its two extremes:
the current dead ahead (speed ``V + c``, turn rate ``V w / (V + c)``) and dead astern (``V - c``,
``V w / (V - c)``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares

from ._checks import as_vector
from .errors import ArgumentError, ArgumentTypeError, GliderError, StandStillError, StoreError
from .model import steady_state
from .params import Params
from .scenario import Scenario, Sine, load_scenario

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
        Its horizontal speed, sink rate and turn rate; nan where the solver ended on inputs that
        have no steady state (the trim is then not feasible).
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


NO_STEADY_STATE = 1e3
"""The scaled residual :func:`closest_trim` gives inputs that have no steady state: a thousand
tolerances from the target, so the solver moves away from them."""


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


def condition_courses(scenario: Scenario, params: Params) -> dict[int, list[float] | None]:
    """Where the copy holds each steady condition (index into :func:`steady_conditions`): the
    courses (rad, the direction of its horizontal velocity) it flies them on.

    The copy is flown once (:func:`glider.reference.virtual_copy`). A constant segment whose
    condition is straight (steady turn rate below the turn tolerance) is held on the copy's course
    at the segment's end; a constant turn sweeps every course (None); a sine table is at its
    extremes at known instants, and the copy's courses there are taken. A condition no instant
    was found for is taken as sweeping every course (None, the stricter check).

    Parameters
    ----------
    scenario : Scenario
        The scenario.
    params : Params
        The nominal vehicle the copy flies.
    """
    from .reference import virtual_copy

    points = steady_conditions(scenario)
    out: dict[int, list[float] | None] = {i: [] for i in range(len(points))}
    flown: list = []                    # the copy, flown on first need (a constant turn needs none)
    ends = [s.start for s in scenario.segments[1:]] + [scenario.duration]

    def index(u: np.ndarray) -> int | None:
        """The condition ``u`` is, or None."""
        return next((q for q, pt in enumerate(points) if np.allclose(pt, u, rtol=0, atol=1e-12)), None)

    def add(i: int, t: float) -> None:
        """The copy's course at ``t`` for the condition ``i``, once per course."""
        if not flown:
            flown.append(virtual_copy(scenario, params))
        ref = flown[0]
        k = min(int(np.searchsorted(ref.t, t - 1e-9)), len(ref.t) - 1)
        course = float(math.atan2(ref.pose_dot[k, 1], ref.pose_dot[k, 0]))
        if out[i] is not None and not any(abs(math.remainder(course - c, 2 * math.pi)) < 1e-3
                                          for c in out[i]):
            out[i].append(course)

    for segment, end in zip(scenario.segments, ends, strict=True):
        sines = [(j, v) for j, v in enumerate(segment.inputs) if isinstance(v, Sine)]
        if not sines:
            u = np.asarray(segment.inputs, float)
            if abs(motion(params, u)[2]) > TOLERANCE["turn"]:
                out[index(u)] = None
            else:
                add(index(u), end)
            continue
        for j, v in sines:
            # offset + amplitude sin(2 pi t / period + phase) is extreme at phase angle pi/2 + k pi
            k = math.ceil(((2 * math.pi * segment.start / v.period + v.phase) - math.pi / 2) / math.pi)
            while (t := (math.pi / 2 + k * math.pi - v.phase) * v.period / (2 * math.pi)) < end:
                if t >= segment.start:
                    u = segment.at_times(np.array([t]))[0]
                    u[j] = v.offset + (v.amplitude if k % 2 == 0 else -v.amplitude)
                    if (i := index(u)) is not None:
                        add(i, t)
                k += 1
    return {i: (None if c is not None and not c else c) for i, c in out.items()}


def water_motions(target: np.ndarray, courses: list[float] | None,
                  current: tuple[float, float]) -> list[np.ndarray]:
    """The motions through the water that follow the copy's steady ``target`` over the ground.

    On a course ``chi`` the copy's ground velocity is ``V (cos chi, sin chi)`` and its
    acceleration ``V w (-sin chi, cos chi)`` (turn rate ``w``); through the water the plant must
    fly ``v_w = v_g - c`` turning at ``(v_w x a) / |v_w|^2`` (the current is uniform, so the
    accelerations are the same), at the same sink rate. Where the copy sweeps every course
    (``courses`` None) the two extremes: the current dead ahead (speed ``V + c``, turn rate
    ``V w / (V + c)``) and dead astern (``V - c``, ``V w / (V - c)``).

    Parameters
    ----------
    target : ndarray (3,)
        The copy's horizontal speed, sink rate and turn rate.
    courses : list of float or None
        The copy's courses where it holds the condition (rad); None: every course.
    current : (float, float)
        The uniform current (north, east) in m/s.

    Raises
    ------
    StandStillError
        Where the plant would have to stand still in the water (a current as fast as the copy).
    """
    speed, sink, turn = (float(v) for v in target)
    c = np.asarray(current, float)
    if not np.any(c):
        return [np.array(target, float)]
    cs = float(np.hypot(*c))
    if courses is None:
        if cs >= speed:
            raise StandStillError(f"a current of {cs:.3f} m/s is not slower than the copy's {speed:.3f} m/s")
        return [np.array([speed + cs, sink, turn * speed / (speed + cs)]),
                np.array([speed - cs, sink, turn * speed / (speed - cs)])]
    out = []
    for chi in courses:
        v_w = speed * np.array([math.cos(chi), math.sin(chi)]) - c
        a = speed * turn * np.array([-math.sin(chi), math.cos(chi)])
        norm2 = float(v_w @ v_w)
        if norm2 <= 1e-12:
            raise StandStillError(f"a current of {cs:.3f} m/s cancels the copy's {speed:.3f} m/s")
        out.append(np.array([math.sqrt(norm2), sink, float(v_w[0] * a[1] - v_w[1] * a[0]) / norm2]))
    return out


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


def closest_trim(plant: Params, params: Params, u_ref: np.ndarray,
                 target: np.ndarray | None = None) -> Trim:
    """The plant's trim closest to the copy's steady motion at ``u_ref``.

    Parameters
    ----------
    plant : Params
        The plant (perturbed).
    params : Params
        The nominal vehicle the copy flies.
    u_ref : ndarray (3,)
        The copy's inputs.
    target : ndarray (3,), optional
        The motion to hold through the water (default: the copy's at ``u_ref``, still water).
    """
    for name, value in (("plant", plant), ("params", params)):
        if not isinstance(value, Params):
            raise ArgumentTypeError(f"{name} must be glider.Params, got {type(value).__name__}")
    u_ref = as_vector(u_ref, len(params.input_names), "u_ref")
    target = motion(params, u_ref) if target is None else as_vector(target, 3, "target")
    lower, upper = plant.limits.lower, plant.limits.upper
    scale = (upper - lower) / 2
    tol = np.maximum(TOLERANCE["relative"] * np.abs(target),
                     [TOLERANCE["speed"], TOLERANCE["speed"], TOLERANCE["turn"]])

    def residual(z: np.ndarray) -> np.ndarray:
        try:
            return (motion(plant, z * scale) - target) / tol
        except (GliderError, ValueError, FloatingPointError):
            return np.full(3, NO_STEADY_STATE)

    start = np.clip(u_ref, lower, upper) / scale
    best = least_squares(residual, start, bounds=(lower / scale, upper / scale), x_scale=1.0,
                         diff_step=1e-4, max_nfev=80)
    inputs = best.x * scale
    # the stand-in residual is a miss, not a motion: there is no steady state at the inputs
    lost = bool(np.all(best.fun == NO_STEADY_STATE))
    achieved = np.full(3, np.nan) if lost else best.fun * tol + target
    centre = (upper + lower) / 2
    return Trim(np.array(u_ref, dtype=float), target, inputs, achieved,
                bool(np.all(np.abs(best.fun) <= 1.0)), float(np.max(np.abs(inputs - centre) / scale)))


def feasible(plant: Params, params: Params, scenario: Scenario,
             current: tuple[float, float] = (0.0, 0.0),
             courses: dict[int, list[float] | None] | None = None) -> tuple[bool, list[Trim]]:
    """Whether the plant can follow every steady condition of the scenario's copy.

    Parameters
    ----------
    plant : Params
        The plant (perturbed).
    params : Params
        The nominal vehicle.
    scenario : Scenario
        The scenario.
    current : (float, float)
        A uniform current (north, east) in m/s: the plant follows the copy over the ground
        (:func:`water_motions`).
    courses : dict, optional
        :func:`condition_courses` of the scenario, if already at hand (computed when needed).

    Returns
    -------
    (bool, list of Trim)
        All feasible, and the trim of each motion (one per condition in still water); not
        feasible, with the trims so far, where the plant would have to stand still in the water
        (a current as fast as the copy).
    """
    if isinstance(scenario, (str, Path)):
        scenario = load_scenario(scenario)
    for name, value in (("plant", plant), ("params", params)):
        if not isinstance(value, Params):
            raise ArgumentTypeError(f"{name} must be glider.Params, got {type(value).__name__}")
    if not isinstance(scenario, Scenario):
        raise ArgumentTypeError(f"scenario must be a Scenario or its name, got {type(scenario).__name__}")
    current = tuple(as_vector(current, 2, "current"))
    points = steady_conditions(scenario)
    moving = bool(np.any(np.asarray(current, float)))
    if moving and courses is None:
        courses = condition_courses(scenario, params)
    elif moving:
        if not isinstance(courses, dict) or set(courses) != set(range(len(points))):
            raise ArgumentError(f"courses must be condition_courses(scenario, params): one entry per "
                                f"steady condition 0..{len(points) - 1}, got {courses!r:.80}")
    trims = []
    for i, u in enumerate(points):
        try:                             # in still water: the copy's own motion
            targets = water_motions(motion(params, u), courses[i] if moving else None, current)
        except StandStillError:               # a current as fast as the copy: no trim holds it
            return False, trims
        trims += [closest_trim(plant, params, u, target) for target in targets]
    return all(t.feasible for t in trims), trims


def campaign_feasibility(data, params: Params | None = None) -> np.ndarray:
    """Per case of a stored campaign, whether its plant is :func:`feasible` for the campaign's
    scenario in the case's current (the plant rebuilt from the stored factors, the current from
    ``current.speed`` and ``current.heading``; where they are not stored, the uniform part of the
    campaign's fixed current, else still water: a tide or a depth profile is not part of a trim).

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
    fixed = (record["spec"].get("current") or {}).get("uniform") or (0.0, 0.0, 0.0)
    courses = None
    for case in np.flatnonzero(done):
        row = dict(zip(names, (float(v) for v in inputs[case]), strict=True))
        factors = {n[len("factor."):]: v for n, v in row.items() if n.startswith("factor.")}
        if "current.speed" in row:
            speed, heading = row["current.speed"], row["current.heading"]
            current = (speed * math.cos(heading), speed * math.sin(heading))
        else:
            current = (float(fixed[0]), float(fixed[1]))
        if any(current) and courses is None:
            courses = condition_courses(scenario, params)
        try:
            plant = perturbed_plant(params, factors, follow)
        except ArgumentError as exc:          # a store written before such plants were refused
            raise StoreError(f"case {case}'s plant is not one ({exc}): the store predates the check "
                             "of the rigid-body mass; rerun the sweep") from None
        out[case] = feasible(plant, params, scenario, current, courses)[0]
    return out
