"""The two ways to run a prepared loop; both produce the same records.

- ``"rollout"``: the whole run in generated C, one call (``glider_rollout_<variant>``). The loop
  itself is generated (``derive/closed_loop.py``) around the generated closed-loop step.
- ``"python"``: a Python loop over generated pieces (the copy's pose, the measurement, the observer,
  the controller, RK4): simple to follow and to debug; it runs a user's controller object and RK4
  substeps, and cross-checks the rollout (the two agree bitwise, tests).

The record of a period is taken at its start; its blocks and their vectors are the manifest's.
"""

from __future__ import annotations

import ctypes
import math
from dataclasses import dataclass, field
from functools import cache

import numpy as np

from ._manifest import config_function, configuration, loop_variant, signature, vector
from ._native import function, library
from .control import BacksteppingController, Controller, ControlOutput, ReferencePoint
from .errors import ArgumentError, ArgumentTypeError
from .model import RK4Plant
from .observer import VelocityObserver
from .pid import PIDController
from .prepare import RunSetup, check_every

ENGINES = ("rollout", "python")
REASONS = {
    1: "the law's input became non-finite",
    2: "the plant state became non-finite",
    3: "the virtual copy became non-finite",
    4: "a generated function reported an error",
    5: "the mission ended",
}


def record_kinds(config: str = "paper") -> dict[str, str]:
    """Block -> the named vector it holds, for a configuration's still-water loops.

    Parameters
    ----------
    config : str
        ``paper``, ``glide`` or ``roll``.
    """
    return dict(configuration(config)["record"])


def layout_of(setup: RunSetup) -> list[tuple[str, str]]:
    """The record layout ``[(block, vector kind)]`` of a prepared run: its generated loop's, or
    for a user's controller the configuration's (with the field blocks in the field).

    Parameters
    ----------
    setup : RunSetup
        The prepared run.
    """
    if setup.variant is not None:
        return [tuple(b) for b in loop_variant(setup.variant)["record"]]
    layout = [tuple(b) for b in configuration(setup.params.configuration)["record"]]
    if not setup.conditions.nominal:
        inputs = configuration(setup.params.configuration)["inputs"]
        layout += [("u_cmd", inputs), ("water", "water"), ("u_copy", inputs)]
    return layout


@dataclass
class Records:
    """What an engine produced.

    Attributes
    ----------
    blocks : dict of str to ndarray
        (records, size) per record block.
    steps : int
        Valid periods.
    reason : int
        0, or the code of :data:`REASONS` that stopped the run.
    every : int
        Steps per record (the records are steps 0, every, 2 every, ... below ``steps``).
    kinds : dict of str to str
        The named vector each block holds.
    """

    blocks: dict[str, np.ndarray]
    steps: int
    reason: int
    every: int = 1
    kinds: dict = field(default_factory=dict)

    def message(self, dt: float) -> str:
        """Why and when the run stopped ("" if it did not).

        Parameters
        ----------
        dt : float
            The control period (s).
        """
        if not self.reason:
            return ""
        return (f"stopped at t = {self.steps * dt:.2f} s (step {self.steps}): "
                f"{REASONS[self.reason]}; the {self.steps} steps before are kept")


def _split(out: np.ndarray, rows: int, layout) -> dict[str, np.ndarray]:
    blocks, at = {}, 0
    for key, kind in layout:  # views into ``out``: no copies
        size = len(vector(kind))
        blocks[key] = out[:rows, at:at + size]
        at += size
    return blocks


class Rollout:
    """One generated rollout loop.

    Parameters
    ----------
    variant : str
        The generated loop, e.g. ``bc_simplified_state``, ``pid_observer_field``.

    Immutable after construction; :meth:`run` allocates its own work arrays, so one instance may
    be shared between threads (the C loop is reentrant and releases the GIL).
    """

    def __init__(self, variant: str) -> None:
        meta = loop_variant(variant)
        step = signature(meta["step"])
        self.variant = variant
        self.n_state, self.n_out, self.config = meta["n_state"], meta["n_out"], meta["config"]
        self.layout = [tuple(b) for b in meta["record"]]
        self.constants = [name for name, _ in meta["constants"]]
        self.n_input = len(vector(configuration(self.config)["inputs"]))
        self.n_noise = len(vector(meta.get("noise", "measurement")))
        self.per_step_copy = not meta.get("mission", False)
        self.n_instructions = int(step["n_instructions"])
        self._sz_w = step["sz_w"] + self.n_state + self.n_out
        self._sz_iw = max(step["sz_iw"], 1)
        fn = library().raw(meta["rollout"])
        fn.restype = ctypes.c_longlong
        fn.argtypes = ([ctypes.c_longlong] + [ctypes.c_void_p] * (3 + len(self.constants))
                       + [ctypes.c_double, ctypes.c_longlong] + [ctypes.c_void_p] * 4)
        self._fn = fn
        self._sizes = {name: len(vector(kind)) for name, kind in meta["constants"]}

    def run(self, s0: np.ndarray, u_copy: np.ndarray, noise: np.ndarray, dt: float,
            out: np.ndarray | None = None, every: int = 1,
            **constants: np.ndarray) -> tuple[Records, np.ndarray]:
        """Run ``len(u_copy)`` periods from the step state ``s0``.

        Parameters
        ----------
        s0 : ndarray
            The step state (the variant's layout).
        u_copy : ndarray (n, n_inputs)
            The copy's input per period (a mission loop: one unused ``(n_inputs,)`` vector, since
            its guidance computes the copy's input).
        noise : ndarray (n, 9)
            Measurement noise per period (a mission loop: ``(n, 11)``, the GPS fix's error too).
        dt : float
            Control period (s).
        out : ndarray (>= ceil(n / every), n_out), optional
            A reused record buffer.
        every : int
            Record every this many steps.
        **constants : ndarray
            The variant's constant vectors by name (``p_plant``, ``p``, ``gains``, ``pid_gains``,
            ``obs_gains``; in the field also ``current``, ``actuators``, ``copy_actuators``,
            ``sensor_timing``), in the generated code's order.

        Returns
        -------
        Records, ndarray
            The records (views into ``out``) and the final step state.
        """
        missing = sorted(set(self.constants) - set(constants))
        extra = sorted(set(constants) - set(self.constants))
        if missing or extra:
            raise ArgumentError(f"rollout {self.variant} needs the constants {self.constants} "
                                f"(missing {missing}, unknown {extra})")
        if (isinstance(dt, bool) or not isinstance(dt, (int, float, np.integer, np.floating))
                or not (math.isfinite(dt) and dt > 0)):
            raise ArgumentError(f"rollout dt must be a positive number of seconds, got {dt!r}")
        named = {"s0": s0, "u_copy": u_copy, "noise": noise, **constants}
        for name, value in named.items():       # real numbers only (not text, complex or objects)
            kind = np.asarray(value).dtype.kind
            if kind not in "iuf":
                raise ArgumentError(f"rollout argument {name} must be real numbers, got an array of "
                                    f"{np.asarray(value).dtype}")
        n = np.shape(u_copy)[0] if self.per_step_copy else np.shape(noise)[0]
        s = np.array(s0, dtype=np.float64)
        arrays = [np.ascontiguousarray(a, dtype=np.float64)
                  for a in (u_copy, noise, *(constants[k] for k in self.constants))]
        expected = {"s0": (self.n_state,),
                    "u_copy": (n, self.n_input) if self.per_step_copy else (self.n_input,),
                    "noise": (n, self.n_noise),
                    **{name: (self._sizes[name],) for name in self.constants}}
        for (name, shape), array in zip(expected.items(), [s, *arrays], strict=True):
            if array.shape != shape:
                raise ArgumentError(f"rollout argument {name} has shape {array.shape}, expected {shape}")
        every = check_every(every)
        rows = -(-n // every)
        if out is None:
            out = np.empty((rows, self.n_out))
        elif (not isinstance(out, np.ndarray) or out.dtype != np.float64 or not out.flags.c_contiguous
              or not out.flags.writeable or out.ndim != 2 or out.shape[0] < rows
              or out.shape[1] != self.n_out):
            raise ArgumentError(f"out must be a writeable C-contiguous float64 array of shape (>= "
                                f"{rows}, {self.n_out}), got {getattr(out, 'dtype', type(out).__name__)} "
                                f"{getattr(out, 'shape', '')}")
        w, iw = np.zeros(self._sz_w), np.zeros(self._sz_iw, dtype=np.int64)
        reason = ctypes.c_int(0)
        steps = int(self._fn(n, s.ctypes.data, *(a.ctypes.data for a in arrays), float(dt),
                             every, out.ctypes.data, w.ctypes.data, iw.ctypes.data,
                             ctypes.byref(reason)))
        return Records(_split(out, -(-steps // every), self.layout), steps, int(reason.value),
                       every, dict(self.layout)), s


@cache
def rollout(variant: str) -> Rollout:
    """The shared :class:`Rollout` of ``variant``."""
    return Rollout(variant)


def run_rollout(setup: RunSetup, out: np.ndarray | None = None) -> Records:
    """The whole run in generated C.

    Parameters
    ----------
    setup : RunSetup
        The prepared run (one of our loops, one RK4 step per period).
    out : ndarray, optional
        A reused record buffer.
    """
    if setup.loop is None:
        raise ArgumentError("the rollout engine runs the generated loops only; a controller object "
                         "runs with engine='python'")
    if setup.substeps != 1:
        raise ArgumentError(f"the rollout engine integrates one RK4 step per control period; "
                         f"substeps={setup.substeps} needs engine='python'")
    rollout_fn = rollout(setup.variant)
    records, _ = rollout_fn.run(
        setup.initial_state(), setup.u_copy, setup.noise, dt=setup.dt, out=out,
        every=setup.record_every, **{k: setup.arguments[k] for k in rollout_fn.constants})
    return records


def _check_output(out: object, label: str, inputs: int) -> None:
    """A user's controller's step must give a ControlOutput whose ``u`` and ``u_raw`` are
    ``inputs`` real numbers (NaN allowed: the engine stops there and says so)."""
    if not isinstance(out, ControlOutput):
        raise ArgumentTypeError(f"controller {label}: step must return a glider.ControlOutput, "
                                f"got {type(out).__name__}")
    for name in ("u", "u_raw"):
        value = np.asarray(getattr(out, name))
        if value.dtype.kind not in "iuf" or value.shape != (inputs,):
            raise ArgumentError(f"controller {label}: its ControlOutput.{name} must be {inputs} real "
                                f"numbers, got {value.dtype} of shape {value.shape}")


def controller_for(setup: RunSetup) -> Controller:
    """The controller object of the setup: the user's, or ours for its loop.

    Parameters
    ----------
    setup : RunSetup
        The prepared run.
    """
    if setup.controller is not None:
        return setup.controller
    if setup.loop.controller == "pid":
        return PIDController(setup.params, setup.pid_gains, setup.gains)
    return BacksteppingController(setup.params, setup.gains, setup.loop.law,
                                  robust_gains=setup.robust_gains)


class _Field:
    """The field pieces of the per-step loop: actuators, sensor timing, plant in a current."""

    def __init__(self, setup: RunSetup) -> None:
        a = setup.arguments
        self.actuate = function("glider_actuate", actuators=a["actuators"], p=setup.plant_params)
        self.actuate_copy = function("glider_actuate", actuators=a["copy_actuators"],
                                     p=setup.params)
        self.sense = function("glider_sense", sensor_timing=a["sensor_timing"])
        self.rk4 = function("glider_rk4_in_current", p=setup.plant_params, current=a["current"],
                            h=setup.dt)
        self.water = function("glider_water", current=a["current"])
        self.buffer = setup.initial_sensor_buffer() if setup.observed else None

    def seen(self, x: np.ndarray, noise: np.ndarray, k: int) -> np.ndarray:
        out = self.sense.evaluate(x=x, noise=noise, buffer=self.buffer, step=float(k))
        self.buffer = out["buffer_next"]
        return out["y"]


def run_python(setup: RunSetup, progress: bool = False) -> Records:
    """The per-step loop over generated pieces (same order as the generated step).

    Parameters
    ----------
    setup : RunSetup
        The prepared run.
    progress : bool
        Show a progress bar.
    """
    n, dt = setup.n, setup.dt
    controller = controller_for(setup)
    if isinstance(controller, BacksteppingController) and controller.law == "vertical":
        controller.reset(initial_input=setup.u_copy[0])   # as the generated loop's actuator block
    else:
        controller.reset()
    field_run = None if setup.conditions.nominal else _Field(setup)
    if field_run is not None and setup.substeps != 1:
        raise ArgumentError("field conditions integrate one RK4 step per control period: "
                            f"substeps={setup.substeps} is not supported with them")
    pose_fn = function(config_function(setup.params.configuration, "pose"), p=setup.params)
    copy = RK4Plant(setup.params, dt, setup.substeps)
    plant = RK4Plant(setup.plant_params, dt, setup.substeps)
    observer = measure = None
    if setup.observed:
        observer = VelocityObserver(setup.params, setup.observer_gains)
        observer.start(setup.start, setup.noise[0], setup.init_error)
        measure = function("glider_measure")
    every = setup.record_every
    layout = layout_of(setup)
    blocks = {name: np.zeros((-(-n // every), len(vector(kind)))) for name, kind in layout}
    x, xc = setup.start.copy(), setup.x_copy.copy()
    act = act_copy = setup.u_copy[0].copy()
    steps, reason = n, 0
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=n, desc=f"{setup.scenario.name}/{setup.label}", unit="step",
                   leave=False, mininterval=0.5)
    for k in range(n):
        u_copy = setup.u_copy[k]
        if field_run is not None:
            u_copy = act_copy = field_run.actuate_copy.evaluate(position=act_copy,
                                                                command=u_copy)["next"]
        ref = pose_fn.evaluate(x=xc, u=u_copy)
        reference = ReferencePoint(ref["pose"], ref["pose_dot"], ref["pose_ddot"], u_copy)
        if not all(np.isfinite(v).all() for v in ref.values()):
            steps, reason = k, 3
            break
        if observer is None:
            y, seen = None, x
        else:
            y = (field_run.seen(x, setup.noise[k], k) if field_run is not None
                 else measure.evaluate(x=x, noise=setup.noise[k])["y"])
            seen = observer.estimate(y)
        out = controller.step(seen, reference, dt)
        if setup.controller is not None:
            _check_output(out, setup.label, len(setup.params.input_names))
        u = out.u
        row = {"x": x, "u_raw": out.u_raw, "errors": out.errors, "zeta": out.zeta,
               "lyapunov": out.lyapunov, "flags": out.flag_vector(), "pose": ref["pose"],
               "pose_dot": ref["pose_dot"], "pose_ddot": ref["pose_ddot"],
               "x_hat": seen if out.seen is None else out.seen, "x_copy": xc}
        if field_run is not None:
            u = act = field_run.actuate.evaluate(position=act, command=out.u)["next"]
            row["u_cmd"] = out.u
            row["water"] = field_run.water.evaluate(depth=x[2], t=k * dt)["water"]
            row["u_copy"] = u_copy
        row["u"] = u
        if hasattr(controller, "applied"):
            controller.applied(u)
        if k % every == 0:
            for name, block in blocks.items():
                block[k // every] = row[name]
        if not np.isfinite(out.u_raw).all():
            steps, reason = k, 1
            break
        if observer is not None:
            observer._advance(y, u, dt)           # as the C loop: unchecked, divergence reported
        if field_run is not None:
            x = field_run.rk4.evaluate(x=x, u=u, t=k * dt)["x_next"]
        else:
            x = plant.advance(x, u)
        xc = copy.advance(xc, u_copy)
        if not np.isfinite(x).all():
            steps, reason = k + 1, 2
            break
        if bar is not None:
            bar.update()
    if bar is not None:
        bar.close()
    rows = -(-steps // every)
    return Records({name: block[:rows] for name, block in blocks.items()}, steps, reason, every,
                   dict(layout))


def run(setup: RunSetup, engine: str | None = None, progress: bool = False) -> tuple[Records, str]:
    """Run a prepared loop.

    Parameters
    ----------
    setup : RunSetup
        The prepared run.
    engine : {"rollout", "python"}, optional
        Default: the rollout for our loops at one RK4 step per period, the per-step loop for a
        controller object or substeps.
    progress : bool
        Progress bar (per-step engine).

    Returns
    -------
    Records, str
        The records and the engine used.
    """
    if engine is None:
        engine = "rollout" if setup.loop is not None and setup.substeps == 1 else "python"
    if engine not in ENGINES:
        raise ArgumentError(f"engine must be one of {ENGINES}, got {engine!r}")
    if engine == "rollout":
        return run_rollout(setup), engine
    return run_python(setup, progress), engine
