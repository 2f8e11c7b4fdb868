"""Everything a closed-loop run needs, validated and prepared once for every engine.

:func:`prepare` turns a scenario, a :class:`~glider.loops.LoopSpec` (or a user's controller) and
:class:`RunOptions` into a :class:`RunSetup`: the copy's input schedule, the starts, the noise,
the constant vectors in the generated code's order and the initial step state. ``simulate``,
``batch``, ``tune`` and ``experiment`` all go through it.
"""

from __future__ import annotations

import math
import os
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import numpy as np

from ._checks import as_vector, beside, positive_seconds
from ._checks import optional_instance as _optional
from ._manifest import configuration, layout_sizes, loop_variant, vector
from ._native import function
from .control import (
    BacksteppingGains,
    Controller,
    RobustGains,
    resolve_gains,
    resolve_robust_gains,
    robust_period,
)
from .errors import ArgumentError, GliderWarning, ScenarioError, SteadyStateError
from .field import Actuators, Current, SensorTiming, resolve_actuators, resolve_current
from .loops import LoopSpec, feedback_suffix, variant_on
from .model import MAX_RK4_STEP, MAX_SUBSTEPS
from .observer import ObserverGains, SensorModel, check_observer_period
from .params import Params, load_params
from .pid import PIDGains
from .reference import copy_start
from .scenario import Scenario, Sine, load_scenario

DEFAULT_DT = 0.02
"""s; the paper's 50 Hz control rate."""
DEFAULT_OBSERVER_INIT_ERROR = 0.5
"""The observer starts from half the true velocity (a 50 % error)."""
MEMORY_LIMIT_ENV = "GLIDER_MEMORY_LIMIT_GB"
DEFAULT_MEMORY_LIMIT_GB = 4.0
"""A run that would need more memory than this (GiB; the environment variable overrides it) is
refused before anything is allocated."""
MAX_PERIODS = 1e12
"""More control periods than any run may have (checked before the memory a run needs, whose
count of periods must be an integer)."""


def check_every(every: object) -> int:
    """``every`` as a positive number of steps per record, or :class:`ArgumentError`.

    Parameters
    ----------
    every : object
        What was given.
    """
    if isinstance(every, (bool, np.bool_)) or not isinstance(every, (int, np.integer)) or every < 1:
        raise ArgumentError(f"record_every must be a positive integer, got {every!r}")
    if every > MAX_PERIODS:              # the generated loop takes it as a C integer
        raise ArgumentError(f"record_every must be at most {MAX_PERIODS:.0e} (a run's most periods), "
                            f"got {every!r}")
    return int(every)


def memory_limit() -> float:
    """The memory a single run may use (bytes): :data:`DEFAULT_MEMORY_LIMIT_GB` GiB, or the
    value of the environment variable ``GLIDER_MEMORY_LIMIT_GB``."""
    text = os.environ.get(MEMORY_LIMIT_ENV)
    try:
        gib = DEFAULT_MEMORY_LIMIT_GB if text is None else float(text)
    except ValueError:
        raise ArgumentError(f"{MEMORY_LIMIT_ENV} must be a number of GiB, got {text!r}") from None
    if not (math.isfinite(gib) and gib > 0):         # nan or inf would switch the guard off
        raise ArgumentError(f"{MEMORY_LIMIT_ENV} must be a positive, finite number of GiB, got {text!r}")
    return gib * 2**30


def run_memory(steps: int, every: int, config: str = "paper") -> int:
    """Bytes a run needs: its per-step inputs and times, and its records.

    Parameters
    ----------
    steps : int
        Control periods.
    every : int
        Periods per record.
    config : str
        The vehicle's configuration.
    """
    per_step = 8 * (1 + 3 + 9)          # t, the copy's input, the noise
    n_out = sum(size for _, size in layout_sizes(configuration(config)["record"]))
    return steps * per_step + -(-steps // every) * 8 * n_out


@dataclass(frozen=True)
class RunOptions:
    """How to run a loop, beside the loop and the scenario (SI units).

    Attributes
    ----------
    params : Params or None
        The vehicle known to the copy, the law and the observer (default: packaged).
    plant_params : Params or None
        The simulated plant, if it differs (model mismatch).
    gains : BacksteppingGains, mapping or None
        Backstepping gains or overrides (they also define the PID's errors psi_e and xi).
    pid_gains : PIDGains or None
        PID gains overriding the loop's packaged gain set.
    dt : float
        Control period (s).
    substeps : int
        RK4 steps of plant and copy per period (per-step engine only).
    duration : float or None
        Overrides the scenario's duration (s).
    start : ndarray (12,) or None
        The robot's start (default: the copy's start plus the scenario's offset).
    sensors : SensorModel or None
        Measurement noise for observer feedback (default: packaged levels, seed 0); its timing,
        unless default, replaces the scenario's ``[sensor_timing]``.
    observer_gains : ObserverGains or None
        Default: packaged.
    observer_init_error : float
        The observer starts from ``1 - observer_init_error`` times the true velocity.
    record_every : int
        Keep one record every this many periods (long runs).
    current : Current, mapping, sequence or None
        The water's velocity (default: the scenario's ``[current]``, else still water).
    actuators : {"ideal", "vehicle"}, Actuators or None
        The plant's actuator dynamics (default ideal; ``"vehicle"``: the vehicle file's).
    copy_actuators : {"ideal", "vehicle"}, Actuators or None
        The virtual copy's (default: the same as the plant's, so the reference stays feasible).
    robust_gains : RobustGains, mapping or None
        The robust law's settings (default: packaged).
    """

    params: Params | None = None
    plant_params: Params | None = None
    gains: BacksteppingGains | Mapping[str, float] | None = None
    pid_gains: PIDGains | None = None
    dt: float = DEFAULT_DT
    substeps: int = 1
    duration: float | None = None
    start: np.ndarray | None = None
    sensors: SensorModel | None = None
    observer_gains: ObserverGains | None = None
    observer_init_error: float = DEFAULT_OBSERVER_INIT_ERROR
    record_every: int = 1
    current: object = None
    actuators: object = None
    copy_actuators: object = None
    robust_gains: object = None


@dataclass(frozen=True)
class RunSetup:
    """A run, prepared: what both engines read.

    Attributes
    ----------
    scenario : Scenario
        The scenario (duration override applied).
    loop : LoopSpec or None
        Our loop, or None for a user's controller.
    controller : Controller or None
        The user's controller object.
    label, feedback : str
        The run's label and feedback.
    params, plant_params : Params
        The nominal vehicle and the plant.
    gains : BacksteppingGains
        Backstepping gains (also the PID's errors).
    pid_gains : PIDGains or None
        PID gains of a PID loop.
    robust_gains : RobustGains
        The robust law's settings (used by robust loops only).
    observer_gains : ObserverGains
        With the dead-reckoning switch set from the feedback.
    dt : float
        Control period (s).
    substeps : int
        RK4 steps per period.
    t : ndarray (n,)
        The control instants (s).
    u_copy : ndarray (n, 3)
        The copy's input schedule.
    x_copy, start : ndarray (12,)
        The copy's and the robot's start.
    noise : ndarray (n, 9)
        Measurement noise per period.
    init_error : float
        The observer's relative initial velocity error.
    record_every : int
        Periods per record.
    variant : str or None
        The generated loop that runs it (None for a user's controller).
    conditions : FieldConditions
        The current, the actuators and the sensor timing of the run.
    arguments : dict
        The constant vectors of the generated loop, by argument name.
    sensors : SensorModel or None
        The sensor model the noise was drawn from.
    """

    scenario: Scenario
    loop: LoopSpec | None
    controller: Controller | None
    label: str
    feedback: str
    params: Params
    plant_params: Params
    gains: BacksteppingGains
    pid_gains: PIDGains | None
    robust_gains: RobustGains
    observer_gains: ObserverGains
    dt: float
    substeps: int
    t: np.ndarray
    u_copy: np.ndarray
    x_copy: np.ndarray
    start: np.ndarray
    noise: np.ndarray
    init_error: float
    record_every: int = 1
    variant: str | None = None
    conditions: FieldConditions = None
    arguments: dict = field(default_factory=dict)
    sensors: SensorModel | None = None

    @property
    def n(self) -> int:
        """Number of control periods (records)."""
        return self.t.size

    @property
    def observed(self) -> bool:
        """Whether the loop feeds back the observer's estimate."""
        return self.feedback != "state"

    def initial_state(self) -> np.ndarray:
        """The generated loop's step state at t = 0, block by block (manifest layout); the
        actuators start at the copy's first input."""
        blocks = {"x": self.start, "x_copy": self.x_copy,
                  "pid_state": np.zeros(len(vector("pid_state"))), "actuator": self.u_copy[0],
                  "copy_actuator": self.u_copy[0], "clock": np.zeros(1),
                  "robust_state": np.zeros(len(vector("robust_state")))}
        layout = loop_variant(self.variant)["state_layout"]
        if self.observed:
            blocks["observer_state"] = function("glider_observer_start").evaluate(
                x=self.start, noise=self.noise[0], init_error=self.init_error)["z_hat"]
            if any(name == "sensor_buffer" for name, _ in layout):  # field loops only
                blocks["sensor_buffer"] = self.initial_sensor_buffer()
        return np.concatenate([blocks[name] for name, _ in layout])

    def initial_sensor_buffer(self) -> np.ndarray:
        """The field loops' sensor buffer at t = 0: every slot holds the first measurement."""
        y0 = function("glider_measure").evaluate(x=self.start, noise=self.noise[0])["y"]
        return np.repeat(y0, len(vector("sensor_buffer")) // y0.size)

    def settings(self, engine: str) -> dict:
        """How the run was made (stored with the result).

        Parameters
        ----------
        engine : str
            The engine that ran it.
        """
        return {"loop": self.label, "dt": self.dt, "substeps": self.substeps,
                "law": None if self.loop is None else self.loop.law,
                "duration": self.scenario.duration, "gains": dict(vars(self.gains)),
                "pid_gains": None if self.pid_gains is None else self.pid_gains.name,
                "robust_gains": (dict(vars(self.robust_gains))
                                 if self.loop is not None and self.loop.law == "robust" else None),
                "feedback": self.feedback, "engine": engine, "record_every": self.record_every,
                "variant": self.variant, "field": self.conditions.describe(),
                "mismatch": self.plant_params is not self.params}


@dataclass(frozen=True)
class FieldConditions:
    """The field conditions of a run.

    Attributes
    ----------
    current : Current
        The water's velocity.
    actuators, copy_actuators : Actuators
        The plant's and the virtual copy's actuator dynamics.
    timing : SensorTiming
        The sensors' timing (default for full-state feedback).
    """

    current: Current
    actuators: Actuators
    copy_actuators: Actuators
    timing: SensorTiming

    @property
    def nominal(self) -> bool:
        """Still water, ideal actuators, every sensor every period: the generated loop of the
        paper's experiment runs it (bitwise as before field conditions existed)."""
        return (self.current.is_still and self.actuators.is_ideal and self.copy_actuators.is_ideal
                and self.timing.is_default)

    def describe(self) -> dict:
        """A JSON-able summary."""
        return {"current": {"uniform": list(self.current.uniform), "tide": list(self.current.tide),
                            "profile": [list(r) for r in self.current.profile]},
                "actuators": {"rate": list(self.actuators.rate), "tau": list(self.actuators.tau)},
                "copy_actuators": {"rate": list(self.copy_actuators.rate),
                                   "tau": list(self.copy_actuators.tau)},
                "sensor_timing": {"rate": self.timing.rate, "latency": self.timing.latency,
                                  "quantum": self.timing.quantum}}


def _scenario(scenario: str | Scenario, duration: float | None) -> Scenario:
    scen = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    if duration is not None:
        duration = positive_seconds(duration, "duration")
        if duration != scen.duration:
            scen = replace(scen, duration=duration)
    return scen


def _check_schedule(scen: Scenario, params: Params) -> None:
    """:class:`ScenarioError` naming the file and segment if the copy's schedule leaves the
    vehicle's input limits (a sine by its extremes)."""
    lower, upper = params.limits.lower, params.limits.upper
    for i, segment in enumerate(scen.segments):
        for name, value, lo, hi in zip(scen.input_names, segment.inputs, lower, upper, strict=True):
            if isinstance(value, Sine):
                extremes = (value.offset - abs(value.amplitude), value.offset + abs(value.amplitude))
            else:
                extremes = (float(value), float(value))
            slack = 1e-9 * (hi - lo)
            if extremes[0] < lo - slack or extremes[1] > hi + slack:
                shown = f"{extremes[0]:g}" if extremes[0] == extremes[1] else \
                    f"{extremes[0]:g} to {extremes[1]:g}"
                raise ScenarioError(scen.source, f"segments[{i}].{name}",
                                    f"{shown} is outside vehicle {params.name}'s limits "
                                    f"[{lo:g}, {hi:g}]")


def warn_if_made_for_another(scen: Scenario, params: Params, stacklevel: int = 2) -> None:
    """Warn (:class:`~glider.GliderWarning`, naming the file and its key) when scenario ``scen``
    is made for another vehicle than ``params``; it is flown all the same.

    Parameters
    ----------
    scen : Scenario
        The loaded scenario.
    params : Params
        The vehicle flown.
    stacklevel : int
        As :func:`warnings.warn`'s, counted from the caller of this function.
    """
    made_for = beside(scen.source, scen.vehicle) if scen.vehicle else ""
    if made_for.endswith(".toml") or os.sep in made_for:     # a vehicle file: the same file?
        try:
            if os.path.samefile(made_for, params.source):
                return
        except OSError:
            pass
    if scen.vehicle and scen.vehicle != params.name:
        warnings.warn(f"{scen.source}: vehicle: scenario {scen.name} is made for vehicle "
                      f"{scen.vehicle}, flown on {params.name}", GliderWarning,
                      stacklevel=stacklevel + 1)


def first_glide(params: Params, u0, source: str, key: str, error: type,
                starts: str, has_none: str) -> np.ndarray:
    """The copy's start (:func:`glider.reference.copy_start`, read-only) for inputs a file gave,
    its errors naming the file and key: inputs the steady-state solver refuses (zero buoyancy,
    beyond the limits) as ``error(source, key, "<starts>: ...")``; a vehicle with no
    physical glide there stays a :class:`SteadyStateError` (the vehicle's physics as much as the
    file), ``"<source>: [<key>] vehicle <name> has no <has_none>: ..."``. The solver's API
    argument (``u: ``) and API advice (``allow_outside=True``) are left out.

    Parameters
    ----------
    params : Params
        The vehicle.
    u0 : array_like (3,)
        The inputs.
    source, key : str
        The file and the key the inputs came from.
    error : type
        The file's :class:`~glider.errors.DataFileError` (``ScenarioError``, ``MissionError``).
    starts, has_none : str
        The two messages' wording.
    """
    def problem(exc: Exception) -> str:
        text = str(exc)
        return (text[3:] if text.startswith("u: ") else text).split(" (allow_outside=True")[0]

    try:
        return copy_start(params, tuple(u0))
    except ArgumentError as exc:
        raise error(source, key, f"{starts}: {problem(exc)}") from None
    except SteadyStateError as exc:
        raise SteadyStateError(f"{source}: [{key}] vehicle {params.name} has no {has_none}: "
                               f"{problem(exc)}") from None


def scenario_glide(params: Params, scen: Scenario, u0) -> np.ndarray:
    """The copy's start for a scenario (:func:`first_glide` of its first inputs ``u0``, its
    errors naming the scenario's file and first segment).

    Parameters
    ----------
    params : Params
        The vehicle the copy flies.
    scen : Scenario
        The scenario.
    u0 : array_like (3,)
        Its first inputs.
    """
    return first_glide(params, u0, scen.source, "segments[0]", ScenarioError,
                       "the copy starts in the steady glide of its first inputs",
                       "steady glide at the scenario's first inputs")


def prepare(scenario: str | Scenario, loop: LoopSpec | None, options: RunOptions = RunOptions(),
            controller: Controller | None = None, feedback: str | None = None,
            reuse: RunSetup | None = None) -> RunSetup:
    """Validate and prepare one run of ``loop`` (or of a user's ``controller``, with ``feedback``).

    Parameters
    ----------
    scenario : str or Scenario
        Packaged name, TOML path, or a loaded scenario.
    loop : LoopSpec or None
        One of ours; None when ``controller`` is given.
    options : RunOptions
        Everything else.
    controller : Controller, optional
        A user's controller object (run by the per-step engine).
    feedback : str, optional
        The feedback for a user's controller (default ``"state"``).
    reuse : RunSetup, optional
        An earlier setup (a batch's previous run): its time grid and the copy's input schedule
        are shared if it has the same scenario object, vehicle object and period, and its noise
        if it drew it from the same ``SensorModel`` object; shared arrays become read-only. The
        setup is the same, bitwise, as without it.
    """
    o = options
    dt = positive_seconds(o.dt, "dt")
    if isinstance(o.substeps, bool) or not isinstance(o.substeps, (int, np.integer)) or o.substeps < 1:
        raise ArgumentError(f"substeps must be a positive integer, got {o.substeps!r}")
    if o.substeps > MAX_SUBSTEPS:
        raise ArgumentError(f"substeps must be at most {MAX_SUBSTEPS}, got {o.substeps!r}")
    _optional(o.params, Params, "params", "glider.Params")
    _optional(o.plant_params, Params, "plant_params", "glider.Params")
    _optional(o.pid_gains, PIDGains, "pid_gains", "PIDGains or a packaged name")
    _optional(o.sensors, SensorModel, "sensors", "glider.observer.SensorModel")
    _optional(o.observer_gains, ObserverGains, "observer_gains", "ObserverGains")
    init_error = o.observer_init_error
    if isinstance(init_error, bool) or not (isinstance(init_error, (int, float))
                                            and math.isfinite(init_error)):
        raise ArgumentError(f"observer_init_error must be a finite number, got {init_error!r}")
    if loop is None:
        if controller is None:
            raise ArgumentError("give a loop or a controller")
        fb = feedback or "state"
        label = getattr(controller, "label", type(controller).__name__) + feedback_suffix(fb)
    else:
        fb, label = loop.feedback, loop.label
    if dt / o.substeps > MAX_RK4_STEP:        # the plant's RK4 step: past it, numerically unstable
        raise ArgumentError(f"dt / substeps = {dt / o.substeps:g} s is longer than the longest RK4 "
                            f"step of the vehicle, {MAX_RK4_STEP:g} s (glider.model.MAX_RK4_STEP): "
                            f"give substeps >= {math.ceil(dt / MAX_RK4_STEP - 1e-12)}")
    if fb != "state":
        check_observer_period(dt)
    scen = _scenario(scenario, o.duration)
    params = o.params or load_params()
    plant = o.plant_params or params
    sensors = o.sensors or SensorModel.default()
    timing = sensors.timing
    if timing.is_default and scen.sensor_timing is not None:
        timing = scen.sensor_timing
    conditions = FieldConditions(
        resolve_current(o.current if o.current is not None else scen.current),
        resolve_actuators(o.actuators, plant),
        resolve_actuators(o.copy_actuators if o.copy_actuators is not None else o.actuators,
                          params, "copy_actuators"),
        timing if fb != "state" else SensorTiming())
    if not conditions.nominal and params.configuration != "paper":
        raise ArgumentError(f"field conditions (current, actuators, sensor timing) are derived for "
                            f"the paper configuration; vehicle {params.name} is {params.configuration}")
    variant = None if loop is None else variant_on(loop, params.configuration, params.name)
    if variant is not None and not conditions.nominal:
        variant += "_field"
    if scen.input_names != params.input_names:
        raise ArgumentError(f"scenario {scen.name} schedules the inputs "
                            f"({', '.join(scen.input_names)}); vehicle {params.name} has "
                            f"({', '.join(params.input_names)})")
    _check_schedule(scen, params)
    warn_if_made_for_another(scen, params)           # at prepare's caller
    if o.plant_params is not None and o.plant_params.configuration != params.configuration:
        raise ArgumentError(f"plant_params is a {o.plant_params.configuration} vehicle, params a "
                            f"{params.configuration} one")
    gains = resolve_gains(o.gains)
    robust_gains = resolve_robust_gains(o.robust_gains)
    if loop is not None and loop.law == "robust":
        robust_period(dt, robust_gains)
    pid_gains = o.pid_gains
    if loop is not None and loop.controller == "pid" and pid_gains is None:
        pid_gains = PIDGains.load(loop.pid_gains)
    if loop is not None and loop.controller != "pid":
        pid_gains = None
    observer_gains = (o.observer_gains or ObserverGains.default()).validate()
    observer_gains = replace(observer_gains, dead_reckoning=fb == "dead-reckoning")
    every = check_every(o.record_every)
    if scen.duration < dt:
        raise ArgumentError(f"duration ({scen.duration:g} s) must be at least one control period "
                            f"(dt = {dt:g} s)")
    if conditions.timing is scen.sensor_timing:     # the scenario file's: name its table
        try:
            conditions.timing.array(dt)
        except ArgumentError as exc:
            raise ScenarioError(scen.source, "sensor_timing", str(exc)) from None
    periods = scen.duration / dt
    if not periods < MAX_PERIODS:    # also inf: 1e308 s, or a dt of 5e-324 s
        raise ArgumentError(f"a {scen.duration:g} s run at dt = {dt:g} s is {periods:.3g} control "
                            f"periods, more than the {MAX_PERIODS:.0e} a run may have: shorten it or "
                            "raise dt")
    n = int(round(periods)) + 1
    need, limit = run_memory(n, every, params.configuration), memory_limit()
    if need > limit:
        raise ArgumentError(
            f"a {scen.duration:g} s run at dt = {dt:g} s ({n} periods) needs {need / 2**30:.1f} GiB, "
            f"more than the {limit / 2**30:.1f} GiB allowed: shorten it, record less often "
            f"(record_every), or raise {MEMORY_LIMIT_ENV}")
    if reuse is not None and reuse.scenario is scen and reuse.params is params and reuse.dt == dt:
        t, u_copy = _shared(reuse.t), _shared(reuse.u_copy)
    else:
        t = np.arange(n) * dt
        u_copy = scen.inputs_at(t)
    x_copy = scenario_glide(params, scen, u_copy[0])
    start = x_copy + scen.start_offset if o.start is None else as_vector(o.start, 12, "start").copy()
    noise = np.zeros((n, 9))
    if fb != "state":
        if (reuse is not None and reuse.observed and reuse.sensors is sensors
                and reuse.noise.shape == noise.shape):
            noise = _shared(reuse.noise)
        else:
            noise = sensors.noise(n)
    arguments = {"p_plant": plant.array(), "p": params.array(), "gains": gains.array(),
                 "pid_gains": pid_gains.array() if pid_gains else np.zeros(len(vector("pid_gains"))),
                 "obs_gains": observer_gains.array(), "robust_gains": robust_gains.array(),
                 "current": conditions.current.array(),
                 "actuators": conditions.actuators.array(dt),
                 "copy_actuators": conditions.copy_actuators.array(dt),
                 "sensor_timing": conditions.timing.array(dt)}
    return RunSetup(scenario=scen, loop=loop, controller=controller, label=label, feedback=fb,
                    params=params, plant_params=plant, gains=gains, pid_gains=pid_gains,
                    robust_gains=robust_gains, observer_gains=observer_gains, dt=dt,
                    substeps=int(o.substeps), t=t,
                    u_copy=u_copy, x_copy=np.array(x_copy), start=start, noise=noise,
                    init_error=float(init_error), record_every=every, variant=variant,
                    conditions=conditions, arguments=arguments, sensors=sensors)


def _shared(array: np.ndarray) -> np.ndarray:
    """``array``, now read-only: it is shared between setups."""
    array.setflags(write=False)
    return array
