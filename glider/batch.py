"""Batch runs: many rollouts over perturbed starts and plant parameters.

Each rollout is one call into generated C, which releases the GIL, so a thread per core runs them
in parallel; :mod:`glider.campaign` runs the same batches on a Dask cluster and stores them as they
finish (:mod:`glider.store`). The perturbations come from a sweep file (TOML, data only)::

    scenario = "spiral"
    runs = 1000
    seed = 1
    controllers = ["bc-simplified", "bc-exact", "pid-paper"]   # loop labels (glider.loops)
    feedback = "observer"         # optional: given to every label without feedback of its own
                                  # (observer / dead-reckoning: packaged noise, seeded per case)
    actuators = "vehicle"         # optional: the vehicle file's actuator dynamics ("ideal")
    copy_rate_fraction = 0.5      # optional: the copy's actuator rates, a fraction of the vehicle's
    [start_offset_std]            # Gaussian, added to the scenario's start offset (state units)
    x = 0.5
    [params_rel_std]              # log-normal factor exp(N(0, s)) on the plant's parameters;
    m1 = 0.05                     # the law, the observer and the copy keep the nominal ones
    [params_follow]               # optional: scaled by the factor drawn for another parameter
    m_rb = "m1"
    [current]                     # optional: a current table (glider.field), or a random one:
    random_speed = [0.0, 0.05]    #   speed ~ U(min, max) m/s, direction ~ U(0, 2 pi), per case
    [robust_gains]                # optional: the bc-robust loops' settings (0 switches one off)
    w_d = 0.0
    [identify]                    # optional: before each case, the identification manoeuvre on
    prior = 0.1                   #   its plant, and the bc-robust loops' pitch_ratio from the fit
    gate = 2.0                    #   (glider.identify; prior: the fit's, relative, default 0.1;
                                  #   gate: the ratio's noise spreads it must exceed, default
                                  #   glider.identify.GATE, 0 for none)

``docs/robust_campaign/*.toml`` use all but ``[robust_gains]``.

Everything about one run lives in three functions, shared by every engine: :func:`make_case` (the
draws, from the case's own seed), :func:`case_options` (the case as run options) and
:func:`case_metrics` (the numbers kept per run: the store has one variable per key).
"""

from __future__ import annotations

import functools
import math
import os
import socket
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass, field, fields, replace
from pathlib import Path

import numpy as np

from ._checks import beside, check_path, number_problem, positive_seconds
from ._data import read_toml
from ._manifest import manifest, vector
from .control import RobustGains, resolve_robust_gains
from .engines import layout_of, run_rollout
from .errors import ArgumentError, ArgumentTypeError, DataFileError, GainError, GliderError, SweepSpecError
from .field import Actuators, Current
from .loops import LoopSpec
from .metrics import TRANSIENT, total_variation_per_s, tracking_summary
from .observer import SensorModel
from .params import Params, load_params
from .prepare import (
    DEFAULT_DT,
    MAX_PERIODS,
    RunOptions,
    memory_limit,
    prepare,
    scenario_glide,
    warn_if_made_for_another,
)
from .results import SimulationResult
from .scenario import Scenario, load_scenario

SPEC_FIELDS = {"scenario", "runs", "seed", "duration", "controllers", "feedback", "actuators",
               "copy_rate_fraction", "current", "start_offset_std", "params_rel_std", "params_follow",
               "robust_gains", "identify"}
DEFAULT_LOOPS = ("bc-simplified", "bc-exact", "pid-paper")
MAX_REL_STD = 3.0
"""The widest ``params_rel_std`` (factors ``exp(N(0, s))``: at 3, a factor of 20 one run in 6)."""
MAX_RUNS = 100_000_000
"""The most runs one sweep spec may ask (10^8 cases; a campaign's batches are listed in memory)."""


@dataclass(frozen=True)
class SweepSpec:
    """What to perturb and how much (see the module docstring for the file format).

    Attributes
    ----------
    scenario : str
        Packaged scenario name or TOML path.
    runs : int
        Perturbed cases (each run by every loop).
    seed : int
        Seeds the perturbations and the per-case sensor noise.
    duration : float or None
        Overrides the scenario's duration (s).
    loops : tuple of LoopSpec
        The loops compared.
    start_offset_std : dict
        Gaussian standard deviation added to the start offset, by state name (state units).
    params_rel_std : dict
        Log-normal factor ``exp(N(0, s))`` on the plant's parameters, by name.
    actuators : str
        ``"ideal"`` or ``"vehicle"`` (the vehicle file's actuator dynamics, for plant and copy).
    current : Current or None
        A fixed current for every case.
    current_speed : tuple of float or None
        ``(min, max)``: each case gets a uniform current of speed ~ U(min, max) (m/s) in a
        direction ~ U(0, 2 pi), from its own seed.
    copy_rate_fraction : float or None
        With ``actuators = "vehicle"``: the virtual copy flies the vehicle's actuator lags with
        its rate limits times this fraction (a reference that leaves the robot rate to spare);
        None: the copy flies the plant's actuator model.
    params_follow : dict of str to str
        ``name -> other``: the plant's ``name`` is scaled by the factor drawn for ``other`` (a
        parameter physically tied to another, e.g. the rigid-body mass ``m_rb`` to ``m1``).
    robust_gains : dict of str to float
        Settings of the robust law (:class:`~glider.control.RobustGains`) that differ from the
        packaged ones, for the ``bc-robust`` loops (an ablation switches an addition off with 0).
    identify : float or None
        The prior (relative standard deviation) of the identification fit, or None for none.
        With it every case first flies the identification manoeuvre on its plant (in its current,
        with its actuators and seeded sensors), the vehicle is fitted to the log, and the
        ``bc-robust`` loops get the fitted vehicle's ``pitch_ratio`` (:mod:`glider.identify`); the
        store keeps it as the case's input ``pitch_ratio``, and ``identified`` (1, or 0 where the
        manoeuvre, the fit or the trims raised an error, or the fit was not trusted, and the law
        kept the copy's pitch). ``pitch_ratio`` is 0 with ``identified`` 1 where the fitted
        vehicle's trims take more than :data:`glider.identify.MAX_MARGIN` of an input's range,
        or the ratio is within ``identify_gate`` of its spreads from the noise.
    identify_gate : float or None
        With ``identify``: how many of its spreads from the sensors' noise the fitted ratio must
        exceed (:func:`glider.identify.ratio_spread`); None: :data:`glider.identify.GATE`.
    """

    scenario: str
    runs: int
    seed: int = 0
    duration: float | None = None
    loops: tuple[LoopSpec, ...] = tuple(LoopSpec.from_label(n) for n in DEFAULT_LOOPS)
    start_offset_std: dict[str, float] = field(default_factory=dict)
    params_rel_std: dict[str, float] = field(default_factory=dict)
    actuators: str = "ideal"
    current: Current | None = None
    current_speed: tuple[float, float] | None = None
    copy_rate_fraction: float | None = None
    params_follow: dict[str, str] = field(default_factory=dict)
    robust_gains: dict[str, float] = field(default_factory=dict)
    identify: float | None = None
    identify_gate: float | None = None


def parse_sweep_spec(data: dict, where: str = "<memory>") -> SweepSpec:
    """Validate a parsed sweep table (:class:`SweepSpecError` names the file and field).

    Parameters
    ----------
    data : dict
        The parsed TOML.
    where : str
        The file, for messages.
    """
    def fail(key, problem):
        raise SweepSpecError(where, key, problem)

    if not isinstance(data, dict):
        raise ArgumentTypeError(f"{where}: a sweep spec must be a table (dict) of fields, got "
                                f"{type(data).__name__}")
    for key in sorted(set(data) - SPEC_FIELDS):
        fail(key, f"unknown field (allowed: {sorted(SPEC_FIELDS)})")
    for key in ("scenario", "runs"):
        if key not in data:
            fail(key, "missing")
    scenario = data["scenario"]
    if not isinstance(scenario, str) or not scenario:
        fail("scenario", f"must be a packaged scenario's name or a scenario file, got {scenario!r}")
    scenario = beside(where, scenario)           # a file: from the spec's folder
    try:
        load_scenario(scenario)
    except (DataFileError, ArgumentError) as exc:
        fail("scenario", str(exc))
    runs = data["runs"]
    if isinstance(runs, bool) or not isinstance(runs, int) or runs < 1:
        fail("runs", f"must be a positive integer, got {runs!r}")
    if runs > MAX_RUNS:
        fail("runs", f"must be at most {MAX_RUNS:,} (split a larger campaign into specs with "
             f"different seeds), got {runs:,}")
    seed = data.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        fail("seed", f"must be a non-negative integer, got {seed!r}")
    duration = data.get("duration")
    if duration is not None and (isinstance(duration, bool) or not isinstance(duration, (int, float))
                                 or not math.isfinite(duration) or duration <= 0):
        fail("duration", f"must be a positive number of seconds, got {duration!r}")
    if duration is not None and not DEFAULT_DT <= duration < MAX_PERIODS * DEFAULT_DT:
        fail("duration", f"must be from one control period ({DEFAULT_DT:g} s) to "
             f"{MAX_PERIODS:.0e} of them, got {duration:g} s")
    names = data.get("controllers", list(DEFAULT_LOOPS))
    if not isinstance(names, list) or not names or not all(isinstance(n, str) for n in names):
        fail("controllers", f"must be a non-empty list of loop names, got {names!r}")
    feedback = data.get("feedback")
    loops = []
    for name in names:
        try:
            loop = LoopSpec.from_label(name)
            if feedback is not None and loop.feedback == "state":
                loop = loop.with_feedback(feedback)
        except ValueError as exc:
            fail("feedback" if "feedback" in str(exc) else "controllers", str(exc))
        if feedback is not None and loop.feedback != feedback:
            fail("feedback", f"{feedback!r} contradicts the loop {name!r} of controllers, which "
                 f"names its own ({loop.feedback})")
        if loop in loops:
            fail("controllers", f"{name!r} is the loop {loop.label!r} a second time")
        loops.append(loop)
    tables = {}
    every_parameter = {n for c in manifest()["configurations"] for n in Params.physical_names(c)}
    for key, allowed in (("start_offset_std", vector("state")),
                         ("params_rel_std", every_parameter)):
        table = data.get(key, {})
        if not isinstance(table, dict):
            fail(key, "must be a table")
        for name, value in table.items():
            if name not in allowed:
                fail(f"{key}.{name}", f"unknown {'state' if key[0] == 's' else 'parameter'}")
            if isinstance(value, bool) or not isinstance(value, (int, float)) \
                    or not math.isfinite(value) or value < 0:
                fail(f"{key}.{name}", f"must be non-negative and finite, got {value!r}")
            if key == "params_rel_std" and value > MAX_REL_STD:
                fail(f"{key}.{name}", f"must be at most {MAX_REL_STD:g} (the log of the factor's "
                     f"standard deviation), got {value!r}")
        tables[key] = {k: float(v) for k, v in table.items()}
    actuators = data.get("actuators", "ideal")
    if actuators not in ("ideal", "vehicle"):
        fail("actuators", f"must be 'ideal' or 'vehicle', got {actuators!r}")
    current, speed = None, None
    table = data.get("current")
    if table is not None:
        if not isinstance(table, dict):
            fail("current", "must be a table")
        if "random_speed" in table:
            speed = table["random_speed"]
            if (set(table) != {"random_speed"} or not isinstance(speed, list) or len(speed) != 2
                    or not all(isinstance(v, (int, float)) and not isinstance(v, bool)
                               and math.isfinite(v) and v >= 0 for v in speed) or speed[0] > speed[1]):
                fail("current.random_speed", "must be [min, max] m/s, 0 <= min <= max, alone")
            speed = (float(speed[0]), float(speed[1]))
        else:
            try:
                current = Current.from_table(table, where)
            except DataFileError as exc:     # the spec's key, or the profile CSV's own row
                raise SweepSpecError(exc.path, exc.key, exc.problem) from None
    fraction = data.get("copy_rate_fraction")
    if fraction is not None:
        if isinstance(fraction, bool) or not isinstance(fraction, (int, float)) \
                or not 0 < fraction <= 1:
            fail("copy_rate_fraction", f"must be a number in (0, 1], got {fraction!r}")
        if actuators != "vehicle":
            fail("copy_rate_fraction", "needs actuators = 'vehicle'")
        fraction = float(fraction)
    follow = data.get("params_follow", {})
    if not isinstance(follow, dict):
        fail("params_follow", "must be a table")
    for name, other in follow.items():
        if name not in every_parameter:
            fail(f"params_follow.{name}", "unknown parameter")
        if name in tables["params_rel_std"]:
            fail(f"params_follow.{name}", "is drawn in params_rel_std already")
        if not isinstance(other, str) or other not in tables["params_rel_std"]:
            fail(f"params_follow.{name}", f"must name a parameter of params_rel_std, got {other!r}")
    robust = data.get("robust_gains", {})
    if not isinstance(robust, dict):
        fail("robust_gains", "must be a table")
    names = [f.name for f in fields(RobustGains)]
    for name in robust:
        if name not in names:
            fail(f"robust_gains.{name}", f"unknown setting (allowed: {names})")
    try:
        resolve_robust_gains(robust)
    except GainError as exc:
        fail("robust_gains", str(exc))
    identify = data.get("identify")
    gate = None
    if identify is not None:
        if not isinstance(identify, dict):
            fail("identify", "must be a table (its optional keys: prior, gate)")
        for key in sorted(set(identify) - {"prior", "gate"}):
            fail(f"identify.{key}", "unknown key (allowed: ['gate', 'prior'])")
        if "gate" in identify:
            gate = identify["gate"]
            problem = number_problem(gate, non_negative=True)
            if problem:
                fail("identify.gate", problem)
            gate = float(gate)
        identify = identify.get("prior", 0.1)
        if isinstance(identify, bool) or not isinstance(identify, (int, float)) \
                or not 0 < identify <= MAX_REL_STD:
            fail("identify.prior", f"must be a number in (0, {MAX_REL_STD:g}], got {identify!r}")
        if "pitch_ratio" in robust:
            fail("robust_gains.pitch_ratio", "is the fit's with [identify]; give one or the other")
        if not any(loop.law == "robust" for loop in loops):
            fail("identify", "sets the bc-robust loops' pitch_ratio, and controllers has none")
        identify = float(identify)
    return SweepSpec(scenario, runs, seed, None if duration is None else float(duration),
                     tuple(loops), tables["start_offset_std"], tables["params_rel_std"], actuators,
                     current, speed, fraction, dict(follow), {k: float(v) for k, v in robust.items()},
                     identify, gate)


def load_sweep_spec(path: str | Path) -> SweepSpec:
    """Read and validate a sweep file.

    Parameters
    ----------
    path : str or Path
        The TOML file.
    """
    check_path(path, "sweep file")
    return parse_sweep_spec(read_toml(path, SweepSpecError), str(path))


@dataclass(frozen=True)
class Case:
    """One perturbed run.

    Attributes
    ----------
    index : int
        Its number in the sweep.
    start : ndarray (12,)
        The robot's start.
    plant_params : Params
        The plant's (perturbed) parameters.
    current : Current or None
        The case's current (None: the spec's, or still water).
    inputs : dict of str to float
        Every random draw of the case, by name (``offset.<state>``: the added start offset;
        ``factor.<parameter>``: the plant's factor; ``current.speed`` (m/s), ``current.heading``
        (rad)); the store keeps them beside the metrics, the report correlates them.
    """

    index: int
    start: np.ndarray
    plant_params: Params
    current: Current | None = None
    inputs: dict[str, float] = field(default_factory=dict)


def case_seed(seed: int, index: int) -> np.random.SeedSequence:
    """The seed of one case: its own stream, so any case can be made alone, in any order, on any
    worker, with the same numbers.

    Parameters
    ----------
    seed : int
        The campaign's seed.
    index : int
        The case.
    """
    return np.random.SeedSequence([seed, index])


def perturbed_plant(params: Params, factors: dict[str, float], follow: dict[str, str]) -> Params:
    """The plant of a case: each parameter of ``factors`` scaled by its factor, each of
    ``follow`` by the factor of the parameter it names.

    Parameters
    ----------
    params : Params
        The nominal vehicle.
    factors : dict of str to float
        The drawn factors, by parameter.
    follow : dict of str to str
        :attr:`SweepSpec.params_follow`.
    """
    factors = {**factors, **{name: factors[other] for name, other in follow.items()}}
    return params.replace(**{k: getattr(params, k) * f for k, f in factors.items()})


def make_case(spec: SweepSpec, params: Params, x_start: np.ndarray, index: int) -> Case:
    """Case ``index`` of the sweep (its start perturbation and plant parameters).

    Every draw is recorded in :attr:`Case.inputs` (a new perturbation should record its draws
    there too: the store and the report read them from it).

    Parameters
    ----------
    spec : SweepSpec
        The sweep.
    params : Params
        The nominal vehicle.
    x_start : ndarray (12,)
        The nominal robot start (the copy's start plus the scenario's offset).
    index : int
        The case.
    """
    rng = np.random.default_rng(case_seed(spec.seed, index))
    states = vector("state")
    start = np.array(x_start, dtype=float)
    inputs = {}
    for name, std in spec.start_offset_std.items():
        offset = inputs[f"offset.{name}"] = std * rng.standard_normal()
        start[states.index(name)] += offset
    factors = {name: math.exp(std * rng.standard_normal())
               for name, std in spec.params_rel_std.items()}
    inputs.update({f"factor.{name}": f for name, f in factors.items()})
    try:
        plant = perturbed_plant(params, factors, spec.params_follow)
    except ArgumentError as exc:          # e.g. a drawn mass below the rigid-body mass
        raise ArgumentError(f"case {index}'s drawn plant is not one: {exc} (narrow params_rel_std, "
                            "or make the parameter follow another in params_follow)") from None
    current = spec.current
    if spec.current_speed is not None:
        speed = inputs["current.speed"] = rng.uniform(*spec.current_speed)
        heading = inputs["current.heading"] = rng.uniform(0.0, 2 * math.pi)
        current = Current((speed * math.cos(heading), speed * math.sin(heading), 0.0))
    return Case(index, start, plant, current, {k: float(v) for k, v in inputs.items()})


def nominal_start(params: Params, scenario: Scenario) -> np.ndarray:
    """The robot's nominal start: the copy's start plus the scenario's offset.

    Parameters
    ----------
    params : Params
        The nominal vehicle.
    scenario : Scenario
        The loaded scenario.
    """
    return scenario_glide(params, scenario, scenario.inputs(0.0)) + scenario.start_offset


def iter_cases(spec: SweepSpec, params: Params, scenario: Scenario | None = None) -> Iterator[Case]:
    """The perturbed cases, one at a time (never all in memory).

    Parameters
    ----------
    spec : SweepSpec
        The sweep.
    params : Params
        The nominal vehicle.
    scenario : Scenario, optional
        The loaded scenario (default: loaded from the spec).
    """
    x_start = nominal_start(params, scenario or load_scenario(spec.scenario))
    for index in range(spec.runs):
        yield make_case(spec, params, x_start, index)


def case_options(spec: SweepSpec, params: Params, case: Case, scenario: Scenario | None = None,
                 pitch_ratio: float | None = None) -> RunOptions:
    """How case ``case`` runs: the nominal vehicle for the law, the observer and the copy, the
    case's plant, start and current, and sensor noise seeded by the case. With ``spec.identify``
    the identification manoeuvre is flown and fitted first (:func:`case_pitch_ratio`; seconds).

    Parameters
    ----------
    spec : SweepSpec
        The sweep.
    params : Params
        The nominal vehicle.
    case : Case
        The case.
    scenario : Scenario, optional
        The sweep's scenario, loaded (default: loaded from ``spec.scenario``); for the
        identification only.
    pitch_ratio : float, optional
        With ``spec.identify``: the case's :func:`case_pitch_ratio`, if computed already (NaN:
        the identification failed, and the law keeps the copy's pitch).
    """
    copy = None
    if spec.copy_rate_fraction is not None:
        copy = Actuators.of(params).slower(spec.copy_rate_fraction)
    robust = dict(spec.robust_gains)
    if spec.identify is not None:
        if pitch_ratio is None:
            pitch_ratio = case_pitch_ratio(spec, params, case, scenario)
        robust["pitch_ratio"] = pitch_ratio if math.isfinite(pitch_ratio) else 0.0
    return RunOptions(params=params, plant_params=case.plant_params, start=case.start,
                      duration=spec.duration, current=case.current, actuators=spec.actuators,
                      copy_actuators=copy,
                      robust_gains={**vars(RobustGains.default()), **robust} if robust else None,
                      sensors=SensorModel.default(seed=sensor_seed(spec.seed, case.index)))


SEED_STRIDE = 100_003
"""Cases below it draw their sensor noise from ``seed * SEED_STRIDE + index`` (every stored
campaign's); from it on, from a stream of their own (:func:`sensor_seed`)."""


def sensor_seed(seed: int, index: int) -> int:
    """The seed of case ``index``'s sensor noise in the campaign of ``seed``: distinct for every
    (seed, index) pair. Below :data:`SEED_STRIDE` cases it is ``seed * SEED_STRIDE + index``, as
    it has been; beyond, ``seed * SEED_STRIDE + index`` would be another seed's case (seed 0's
    case 100003 is seed 1's case 0), so those cases take a 128-bit value above 2**64 derived from
    ``(seed, index)``, which no case below the stride reaches (for seeds below 2**64 / 100003).
    So does case 0 of seed 0, whose ``seed * SEED_STRIDE + index``, 0, is the stream of its own
    perturbation draw (``SeedSequence([0, 0])`` pads to ``SeedSequence(0)``'s state): its offsets
    were its first depth noise.

    Parameters
    ----------
    seed : int
        The campaign's seed.
    index : int
        The case.
    """
    if index < SEED_STRIDE and (seed, index) != (0, 0):
        return seed * SEED_STRIDE + index
    words = np.random.SeedSequence([seed, index, 1]).generate_state(2, np.uint64)
    return 2**64 + (int(words[0]) << 64 | int(words[1]))


IDENTIFY_SEED = 2**40
"""Added to a case's sensor seed for its identification manoeuvre's noise (not the run's)."""


def case_pitch_ratio(spec: SweepSpec, params: Params, case: Case,
                     scenario: Scenario | None = None) -> float:
    """The robust law's ``pitch_ratio`` for ``case`` of a sweep with ``[identify]``: the
    manoeuvre flown on the case's plant from the scenario's first glide, in the case's current,
    with the sweep's actuators and sensors seeded by the case, and the vehicle fitted with the
    sweep's prior and gate (:func:`glider.identify.identified_ratio`). NaN where the manoeuvre or the fit
    fails, or the fit is not trusted (:class:`glider.errors.IdentificationError`; the law then keeps
    the copy's pitch, and the store shows which cases).

    Parameters
    ----------
    spec : SweepSpec
        The sweep (``spec.identify`` the prior).
    params : Params
        The nominal vehicle.
    case : Case
        The case.
    scenario : Scenario, optional
        The sweep's scenario, loaded (default: loaded from ``spec.scenario``).
    """
    from .identify import GATE, identified_ratio

    scenario = load_scenario(spec.scenario) if scenario is None else scenario
    actuators = Actuators.of(params) if spec.actuators == "vehicle" else Actuators.ideal()
    sensors = SensorModel.default(seed=sensor_seed(spec.seed, case.index) + IDENTIFY_SEED)
    current = case.current if case.current is not None else scenario.current
    try:
        return identified_ratio(case.plant_params, params, scenario, spec.identify, sensors,
                                actuators, current,
                                gate=GATE if spec.identify_gate is None else spec.identify_gate)[0]
    except (GliderError, ValueError, ArithmeticError):
        return math.nan


METRICS = {
    "final_rho_e": ("final planar error rho_e", "m"),
    "rms_after_rho_e": (f"planar error rho_e RMS after {TRANSIENT:g} s", "m"),
    "rms_after_z_e": (f"depth error z_e RMS after {TRANSIENT:g} s", "m"),
    "tv_m0": ("total variation per second of the commanded buoyancy mass m0", "kg/s"),
    "tv_rp1": ("total variation per second of the commanded movable-mass position rp1", "m/s"),
    "tv_delta": ("total variation per second of the commanded tail angle delta", "rad/s"),
    "diverged": ("diverged (1) or not (0)", ""),
}
"""Description and unit of the keys of :func:`case_metrics` on the stand-in vehicle, in their
order (for the store's attributes and the report's axes; a key without an entry is still stored
and reported, under its own name). A roll-steered vehicle has ``tv_gamma`` for ``tv_delta``."""
DESCRIPTIONS = {**METRICS, "tv_gamma": ("total variation per second of the commanded roll angle gamma",
                                        "rad/s")}
""":data:`METRICS` and the keys other vehicles give."""


def case_metrics(case: Case, result: SimulationResult) -> dict[str, float]:
    """The numbers a sweep keeps of one run: the store has one variable per key, and the report
    a row per key (see :data:`METRICS`).

    Parameters
    ----------
    case : Case
        The case that ran.
    result : SimulationResult
        Its run.

    Returns
    -------
    dict of str to float
        ``final_rho_e``, ``rms_after_rho_e``, ``rms_after_z_e`` (m), ``tv_<input>`` for each
        of the vehicle's inputs (:func:`~glider.metrics.total_variation_per_s` of the law's
        command, before the actuators: what they are asked to do; NaN for a diverged run) and
        ``diverged`` (1.0 or 0.0). Every run must give the same keys.
    """
    summary = tracking_summary(result)
    tv = total_variation_per_s(result.t, result.blocks.get("u_cmd", result.blocks["u"]))
    summary.update({f"tv_{name}": float(v) for name, v in zip(result.input_names, tv, strict=True)})
    if result.status != "ok":
        summary = dict.fromkeys(summary, math.nan)
    return {**summary, "diverged": float(result.status != "ok")}


TRAJECTORY_SIGNALS = ("x", "y", "z", "x_e", "y_e", "z_e", "rho_e")
"""The signals of a stored trajectory: the robot's position and its tracking errors (m)."""


def case_trajectory(result: SimulationResult, every: int, rows: int) -> np.ndarray:
    """A run's position and errors every ``every`` periods, NaN after a divergence.

    Parameters
    ----------
    result : SimulationResult
        The run.
    every : int
        Periods between kept samples.
    rows : int
        Samples of a whole run (``ceil(periods / every)``).

    Returns
    -------
    ndarray (rows, len(TRAJECTORY_SIGNALS))
    """
    out = np.full((rows, len(TRAJECTORY_SIGNALS)), math.nan)
    kept = slice(0, None, every)
    x = result.x[kept, :3]  # error_components' x_e, y_e, z_e and rho_e, on the kept samples only
    err = x - result.reference.pose[kept, :3]
    values = np.column_stack([x, err, np.hypot(err[:, 0], err[:, 1])])
    out[:len(values)] = values
    return out


@functools.cache
def library_version() -> dict[str, str]:
    """What must agree between the processes of one campaign, and between a store and the
    campaign that resumes it, for the results to be reproducible: the package's version and code
    (SHA-256 of its Python and data files), the generated code (its manifest's SHA-256) and NumPy
    (its random streams)."""
    import hashlib

    from ._manifest import PACKAGE_DIR, manifest_text
    from ._version import __version__

    code = hashlib.sha256()
    files = sorted([*PACKAGE_DIR.glob("*.py"), *PACKAGE_DIR.glob("data/**/*.toml"),
                    *PACKAGE_DIR.glob("data/**/*.csv")])
    for path in files:
        code.update(path.relative_to(PACKAGE_DIR).as_posix().encode() + b"\0" + path.read_bytes())
    return {"glider": __version__, "code": code.hexdigest(), "numpy": np.__version__,
            "generated": hashlib.sha256(manifest_text().encode("ascii")).hexdigest()}


@dataclass
class BatchResult:
    """The runs of cases ``start`` to ``stop - 1``, every loop, as one engine task returns them.

    Attributes
    ----------
    start, stop : int
        The cases (``stop`` excluded).
    metrics : dict of str to ndarray (cases, loops)
        :func:`case_metrics` of every run, by key.
    input_names : tuple of str
        The keys of :attr:`Case.inputs`.
    inputs : ndarray (cases, inputs)
        The cases' draws.
    trajectory : ndarray (cases, loops, times, signals) or None
        Decimated trajectories, if asked for.
    seconds : float
        Time spent computing (s), in the process that ran it.
    worker : str
        ``host:pid`` of that process.
    versions : dict
        :func:`library_version` there.
    """

    start: int
    stop: int
    metrics: dict[str, np.ndarray]
    input_names: tuple[str, ...]
    inputs: np.ndarray
    trajectory: np.ndarray | None = None
    seconds: float = 0.0
    worker: str = ""
    versions: dict = field(default_factory=dict)


class CaseRunner:
    """Runs the cases of one sweep in this process, for any engine: the scenario is loaded, the
    vehicle checked and the nominal start solved once; each thread reuses one record buffer.

    Parameters
    ----------
    spec : SweepSpec
        The sweep.
    params : Params
        The nominal vehicle.
    trajectory_every : float or None
        Keep each run's position and errors every this many seconds (None: metrics only).
    warned : bool
        The caller has already warned that the scenario is made for another vehicle (a
        campaign's client, for the runners in its worker processes). Otherwise the runner warns,
        once: its runs do not.
    """

    def __init__(self, spec: SweepSpec, params: Params, trajectory_every: float | None = None,
                 warned: bool = False) -> None:
        check_vehicle(spec, params)
        self.spec, self.params = spec, params
        self.scenario = load_scenario(spec.scenario)
        if not warned:
            warn_if_made_for_another(self.scenario, params)
        self.scenario = replace(self.scenario, vehicle="")      # said once, not once per run
        self.x_start = nominal_start(params, self.scenario)
        if spec.duration is not None:   # once, so that every run shares this scenario object
            self.scenario = replace(self.scenario, duration=positive_seconds(spec.duration, "duration"))
        self.trajectory_every = trajectory_every
        self._local = threading.local()

    def case(self, index: int) -> Case:
        """Case ``index`` of the sweep.

        Parameters
        ----------
        index : int
            The case.
        """
        return make_case(self.spec, self.params, self.x_start, index)

    def run(self, loop: LoopSpec, case: Case, options: RunOptions | None = None) -> SimulationResult:
        """One rollout (its records are views of this thread's buffer, valid until its next run).

        Parameters
        ----------
        loop : LoopSpec
            The loop.
        case : Case
            The case.
        options : RunOptions, optional
            :func:`case_options` of the case, if made already (the loops of a case share it, and
            with it their sensor noise).
        """
        options = options or case_options(self.spec, self.params, case, self.scenario)
        setup = self._local.last = prepare(self.scenario, loop, options,
                                           reuse=getattr(self._local, "last", None))
        out = getattr(self._local, "out", None)
        width = sum(len(vector(kind)) for _, kind in layout_of(setup))
        if out is None or out.shape != (setup.n, width):
            out = self._local.out = np.empty((setup.n, width))
        return SimulationResult.from_records(setup, run_rollout(setup, out=out), "rollout")

    def batch(self, start: int, stop: int, cancel: threading.Event | None = None) -> BatchResult:
        """Every loop on cases ``start`` to ``stop - 1``.

        Parameters
        ----------
        start, stop : int
            The cases (``stop`` excluded).
        cancel : threading.Event, optional
            Checked between runs: when set, the batch stops (:class:`KeyboardInterrupt`).
        """
        started = time.perf_counter()
        loops, n = self.spec.loops, stop - start
        metrics, names, inputs, trajectory, every = None, None, None, None, None
        for row, index in enumerate(range(start, stop)):
            case = self.case(index)
            drawn = dict(case.inputs)
            ratio = None
            if self.spec.identify is not None:
                ratio = case_pitch_ratio(self.spec, self.params, case, self.scenario)
                drawn["pitch_ratio"] = ratio if math.isfinite(ratio) else 0.0   # what the law had
                drawn["identified"] = float(math.isfinite(ratio))
            if names is None:
                names = tuple(drawn)
                inputs = np.full((n, len(names)), math.nan)
            elif tuple(drawn) != names:
                raise GliderError(f"case {index} draws {sorted(drawn)}, case {start} "
                                  f"{sorted(names)}: every case must draw the same inputs")
            inputs[row] = [drawn[k] for k in names]
            options = case_options(self.spec, self.params, case, self.scenario, ratio)
            for col, loop in enumerate(loops):
                if cancel is not None and cancel.is_set():
                    raise KeyboardInterrupt
                result = self.run(loop, case, options)
                values = case_metrics(case, result)
                if metrics is None:
                    metrics = {key: np.full((n, len(loops)), math.nan) for key in values}
                elif values.keys() != metrics.keys():
                    raise GliderError(f"case_metrics gave {sorted(values)} for case {index}, "
                                      f"{sorted(metrics)} before: every run must give the same keys")
                for key, value in values.items():
                    metrics[key][row, col] = value
                if self.trajectory_every is not None:
                    if trajectory is None:
                        every = trajectory_step(self.trajectory_every, result.settings["dt"])
                        rows = -(-(int(round(result.settings["duration"] / result.settings["dt"])) + 1)
                                 // every)
                        trajectory = np.full((n, len(loops), rows, len(TRAJECTORY_SIGNALS)), math.nan)
                    trajectory[row, col] = case_trajectory(result, every, trajectory.shape[2])
        return BatchResult(start, stop, metrics, names, inputs, trajectory,
                           time.perf_counter() - started, f"{socket.gethostname()}:{os.getpid()}",
                           library_version())


def trajectory_step(every: float, dt: float, name: str = "trajectory_every") -> int:
    """Periods between kept trajectory samples: ``every`` seconds at the control period ``dt``.

    Parameters
    ----------
    every : float
        Seconds between samples (a positive multiple of ``dt``).
    dt : float
        The control period (s).
    name : str
        The argument, for messages.
    """
    if isinstance(every, bool) or not isinstance(every, (int, float)) or not math.isfinite(every):
        raise ArgumentError(f"{name} must be a number of seconds, got {every!r}")
    ratio = every / dt
    steps = int(round(ratio)) if math.isfinite(ratio) else 0   # 1e308 s over dt is inf
    if steps < 1 or not math.isclose(steps * dt, every, rel_tol=1e-9, abs_tol=1e-12):
        raise ArgumentError(f"{name} must be a positive multiple of the control period "
                            f"({dt:g} s), got {every!r}")
    return steps


def check_vehicle(spec: SweepSpec, params: Params, where: str | None = None) -> None:
    """Raise :class:`ArgumentError` if the sweep perturbs a parameter the vehicle lacks, or
    identifies a vehicle whose configuration the fit does not know (:class:`SweepSpecError`
    naming the file, given ``where``).

    Parameters
    ----------
    spec : SweepSpec
        The sweep.
    params : Params
        The nominal vehicle.
    where : str, optional
        The sweep file.
    """
    for table in ("params_rel_std", "params_follow"):
        unknown = sorted(set(getattr(spec, table)) - set(params.names()))
        if unknown:
            problem = f"vehicle {params.name} has no such parameter"
            if where is not None:
                raise SweepSpecError(where, f"{table}.{unknown[0]}", problem)
            raise ArgumentError(f"{table}.{unknown[0]}: {problem}")
    lightest = min(("m1", "m2", "m3"), key=params.value) if "m_rb" in params.names() else None
    drawn = sorted({"m1", "m2", "m3"} & set(spec.params_rel_std)) if lightest else []
    key, problem = None, None
    if drawn and "m_rb" in spec.params_rel_std:       # drawn on its own, it exceeds a drawn mass
        key, problem = "params_rel_std.m_rb", (
            f"the rigid-body mass drawn on its own exceeds a drawn total mass in some cases (at 5 % "
            f"on m1 and m_rb, 2 in 100): make it follow one, params_follow m_rb = \"{lightest}\"")
    elif lightest in spec.params_rel_std and "m_rb" not in spec.params_follow:
        key, problem = "params_follow.m_rb", (      # the total mass nearest the rigid-body mass
            f"{lightest} is drawn but the rigid-body mass is not: add m_rb = \"{lightest}\" (a "
            f"drawn {lightest} below m_rb = {params.m_rb:g} kg is a negative added mass)")
    if problem:
        if where is not None:
            raise SweepSpecError(where, key, problem)
        raise ArgumentError(f"{key}: {problem}")
    problem = None
    if spec.identify is not None:
        from .identify import configuration_problem

        problem = configuration_problem(params)
    if problem:
        if where is not None:
            raise SweepSpecError(where, "identify", problem)
        raise ArgumentError(f"identify: {problem}")


@dataclass
class SweepResult:
    """A finished sweep.

    Attributes
    ----------
    spec : SweepSpec
        What was run (:func:`make_case` remakes any case from it).
    final_planar_error, rms_planar_after, rms_depth_after : dict of LoopSpec to ndarray
        Per loop and case: final planar distance, RMS of it and of z_e after the transient (m);
        NaN for diverged runs.
    diverged : dict of LoopSpec to int
        Diverged runs per loop.
    seconds : float
        Wall time (s).
    metrics : dict of str to dict of LoopSpec to ndarray
        Every key of :func:`case_metrics`, per loop and case.
    store : Path or None
        The campaign folder the results were stored in (:func:`glider.store.open_store`).
    """

    spec: SweepSpec
    final_planar_error: dict[LoopSpec, np.ndarray]
    rms_planar_after: dict[LoopSpec, np.ndarray]
    rms_depth_after: dict[LoopSpec, np.ndarray]
    diverged: dict[LoopSpec, int]
    seconds: float
    metrics: dict[str, dict[LoopSpec, np.ndarray]] = field(default_factory=dict)
    store: Path | None = None

    @classmethod
    def from_metrics(cls, spec: SweepSpec, metrics: dict[str, np.ndarray], seconds: float,
                     store: Path | None = None) -> SweepResult:
        """A result from the metric arrays (cases, loops) by key.

        Parameters
        ----------
        spec : SweepSpec
            The sweep.
        metrics : dict of str to ndarray (cases, loops)
            Every key of :func:`case_metrics`.
        seconds : float
            Wall time (s).
        store : Path, optional
            Where they are stored.
        """
        per_loop = {key: {loop: np.asarray(a[:, j]) for j, loop in enumerate(spec.loops)}
                    for key, a in metrics.items()}
        diverged = {loop: int(np.nansum(per_loop["diverged"][loop])) for loop in spec.loops}
        return cls(spec, per_loop["final_rho_e"], per_loop["rms_after_rho_e"],
                   per_loop["rms_after_z_e"], diverged, seconds, per_loop, store)

    def table(self) -> str:
        """Markdown table of the distributions (median, 90th percentile, max)."""
        lines = ["| controller | runs | diverged | final rho_e median / p90 / max (m) "
                 "| rho_e RMS t>150 s median / p90 (m) | z_e RMS t>150 s median / p90 (cm) |",
                 "|---|---:|---:|---:|---:|---:|"]
        for loop, final in self.final_planar_error.items():
            rms, depth = self.rms_planar_after[loop], self.rms_depth_after[loop]

            def q(a, p, scale=1.0, digits=3):
                """A percentile of the finite values, '-' where there are none."""
                if not np.isfinite(a).any():
                    return "-"
                return f"{scale * float(np.nanpercentile(a, p)):.{digits}f}"

            lines.append(f"| {loop.label} | {final.size} | {self.diverged[loop]} "
                         f"| {q(final, 50)} / {q(final, 90)} / {q(final, 100)} "
                         f"| {q(rms, 50)} / {q(rms, 90)} "
                         f"| {q(depth, 50, 100, 2)} / {q(depth, 90, 100, 2)} |")
        duration = self.spec.duration
        if duration is None:
            duration = load_scenario(self.spec.scenario).duration
        if duration <= TRANSIENT:
            lines.append(f"\n('-' after {TRANSIENT:g} s: the runs end at {duration:g} s.)")
        return "\n".join(lines)

    def figure(self):
        """Histogram of the final planar error per loop (log scale), a Matplotlib Figure."""
        from .plots import sweep_figure

        return sweep_figure(self)


def run_sweep(spec: SweepSpec, params: Params | None = None, workers: int = 2,
              progress: bool = True, *, client=None, store: str | Path | None = None,
              batch_size: int | None = None, resume: bool = False, overwrite: bool = False,
              trajectory_every: float | None = None) -> SweepResult:
    """Run every (loop, case) rollout: on ``workers`` threads, or on a Dask cluster.

    The cases are run in batches (tasks of seconds of work, :func:`glider.campaign.run_campaign`);
    each case is made from its own seed, so the results are the same bitwise whatever the engine,
    the workers and the batch size. Cases are made lazily and a few batches per worker are in
    flight, so memory does not grow with the number of runs beyond the per-run metrics (checked
    against the memory limit first).

    Parameters
    ----------
    spec : SweepSpec
        The sweep.
    params : Params, optional
        The nominal vehicle (default: packaged).
    workers : int
        Threads (each rollout releases the GIL); ignored with ``client``.
    progress : bool
        Show a progress bar.
    client : distributed.Client, optional
        Run the batches on this Dask cluster instead (``pip install glider[cluster]``).
    store : str or Path, optional
        A campaign folder to store the results in as they finish (:mod:`glider.store`); the
        returned arrays are read back from it.
    batch_size : int, optional
        Cases per task (default: :func:`glider.campaign.default_batch_size`).
    resume : bool
        With ``store``: continue the campaign there, computing only its missing batches.
    overwrite : bool
        With ``store``: replace a campaign already there.
    trajectory_every : float, optional
        With ``store``: also keep each run's position and errors every this many seconds.
    """
    from .campaign import MemorySink, run_campaign

    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ArgumentError(f"workers must be a positive integer, got {workers!r}")
    need = len(METRICS) * 8 * spec.runs * len(spec.loops)
    if need > memory_limit():
        raise ArgumentError(f"a sweep of {spec.runs} runs x {len(spec.loops)} loops keeps "
                            f"{need / 2**30:.1f} GiB of metrics, more than the "
                            f"{memory_limit() / 2**30:.1f} GiB allowed (glider sweep streams them "
                            "to a store instead)")
    params = params or load_params()
    check_vehicle(spec, params)
    if store is None:
        if resume or overwrite or trajectory_every is not None:
            raise ArgumentError("resume, overwrite and trajectory_every need a store")
        sink = MemorySink(spec)
        started = time.perf_counter()
        run_campaign(spec, sink, params=params, workers=workers, client=client,
                     batch_size=batch_size, progress=progress)
        return SweepResult.from_metrics(spec, sink.metrics, time.perf_counter() - started)
    from .store import open_store

    started = time.perf_counter()
    folder = run_campaign(spec, store, params=params, workers=workers, client=client,
                          batch_size=batch_size, resume=resume, overwrite=overwrite,
                          trajectory_every=trajectory_every, progress=progress)
    seconds = time.perf_counter() - started
    data = open_store(folder)
    metrics = {key: data[key].values for key in data.attrs["glider_campaign"]["metrics"]}
    return SweepResult.from_metrics(spec, metrics, seconds, folder)
