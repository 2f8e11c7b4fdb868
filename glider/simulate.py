"""Closed-loop simulation: a controller at a fixed rate with zero-order hold, an RK4 plant.

Two engines share every generated piece: ``"rollout"`` (default) runs the whole loop in generated C
in one call (:mod:`glider.rollout`); ``"python"`` is a Python loop over compiled calls, simple to
follow and to debug, and the cross-check of the rollout (they agree to 1e-9, tests).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import numpy as np

from ._checks import as_vector
from ._native import library
from .control import LAWS, BacksteppingController, BacksteppingGains, resolve_gains
from .model import RK4Plant
from .observer import ObserverGains, SensorModel, VelocityObserver, measure
from .params import Params, load_params
from .pid import PIDController, PIDGains
from .reference import Reference, virtual_copy
from .rollout import REASONS, Rollout, argument_vectors, copy_start, initial_step_state
from .scenario import Scenario, load_scenario

DEFAULT_DT = 0.02
"""s; the paper's 50 Hz control rate."""
DEFAULT_OBSERVER_INIT_ERROR = 0.5
"""The observer starts from half the true velocity (a 50 % error)."""
CONTROLLERS = ("bc", "pid")
FEEDBACK = ("state", "observer", "dead-reckoning")
ENGINES = ("rollout", "python")


@dataclass
class SimulationResult:
    """One closed-loop run, sampled at the control instants (SI units).

    Attributes
    ----------
    scenario, controller : str
        The scenario's name and the controller's label (``bc-simplified``, ``pid-paper+obs``...).
    t : ndarray (N,)
        Time (s).
    x : ndarray (N, 12)
        Plant state at ``t``.
    u, u_raw : ndarray (N, 3)
        Input applied over ``[t_k, t_k + dt)`` (saturated) and the law's unsaturated value.
    reference : Reference
        The virtual copy at the same instants.
    errors : ndarray (N, 5)
        [rho_e (m), psi_e (rad), z_e (m), theta_e (rad), xi (rad)].
    zeta : ndarray (N, 3)
        The backstepping variables (also evaluated for PID runs).
    lyapunov : ndarray (N, 2)
        [V, V_A].
    flags : ndarray (N, 7) of bool
        Controller flags (``glider.control.FLAG_NAMES``; saturation only for PID).
    x_hat : ndarray (N, 12)
        What the controller saw: the state itself (``feedback="state"``) or the measured pose
        and rates with the observer's velocity (``feedback="observer"``).
    status, message : str
        ``"ok"``, or ``"diverged"`` when the run stopped on a non-finite value; ``message`` says
        when and why (everything before is kept).
    settings : dict
        How the run was made: dt, substeps, law, duration, gains, PID gains, feedback, engine.
    """

    scenario: str
    controller: str
    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    u_raw: np.ndarray
    reference: Reference
    errors: np.ndarray
    zeta: np.ndarray
    lyapunov: np.ndarray
    flags: np.ndarray
    x_hat: np.ndarray
    status: str = "ok"
    message: str = ""
    settings: dict = field(default_factory=dict)

    @property
    def position_error(self) -> np.ndarray:
        """(N, 4): x_e, y_e, z_e (m), theta_e (rad) as in Eq. 4 (robot minus reference)."""
        return np.column_stack([self.x[:, :3] - self.reference.pose[:, :3],
                                self.x[:, 4] - self.reference.pose[:, 3]])

    @property
    def velocity_error(self) -> np.ndarray:
        """(N, 3): estimated minus true body velocity (m/s); zero for state feedback."""
        return self.x_hat[:, 6:9] - self.x[:, 6:9]

    @property
    def metrics(self) -> dict:
        """Summary numbers (see :func:`glider.metrics.compute_metrics`)."""
        from .metrics import compute_metrics

        return compute_metrics(self)


def _progress(total: int, enabled: bool, label: str):
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, desc=label, unit="step", leave=False, mininterval=0.5)


@dataclass
class _Setup:
    """Everything both engines need, prepared once."""

    scenario: Scenario
    controller: str
    law: str
    feedback: str
    params: Params
    plant_params: Params
    gains: BacksteppingGains
    pid_gains: PIDGains | None
    observer_gains: ObserverGains
    dt: float
    substeps: int
    n: int
    start: np.ndarray | None
    noise: np.ndarray
    init_error: float
    label: str

    @property
    def loop(self) -> str:
        """The generated loop's feedback: ``state`` or ``observer`` (dead reckoning included)."""
        return "state" if self.feedback == "state" else "observer"


def simulate(
    scenario: str | Scenario,
    controller: str = "bc",
    *,
    law: str = "simplified",
    params: Params | None = None,
    plant_params: Params | None = None,
    gains: BacksteppingGains | Mapping[str, float] | None = None,
    pid_gains: PIDGains | str | None = None,
    dt: float = DEFAULT_DT,
    substeps: int = 1,
    duration: float | None = None,
    start: np.ndarray | None = None,
    feedback: str = "state",
    sensors: SensorModel | None = None,
    observer_gains: ObserverGains | None = None,
    observer_init_error: float = DEFAULT_OBSERVER_INIT_ERROR,
    engine: str = "rollout",
    progress: bool = False,
) -> SimulationResult:
    """Run one scenario in closed loop.

    Parameters
    ----------
    scenario : str or Scenario
        A packaged scenario name (``sawtooth``, ``spiral``, ``arbitrary``), a TOML path, or a
        loaded :class:`~glider.scenario.Scenario`.
    controller : {"bc", "pid"}
        Backstepping or the PID baseline.
    law : {"simplified", "exact"}
        Backstepping law (ignored for PID).
    params : Params, optional
        The vehicle (default: packaged), as known to the virtual copy, the law and the observer.
    plant_params : Params, optional
        The simulated plant's parameters if they differ from ``params`` (model mismatch).
    gains : BacksteppingGains or mapping, optional
        Backstepping gains (or overrides). For PID runs, ``c``, ``eps`` and ``l`` still define the
        errors psi_e and xi that the PID acts on.
    pid_gains : PIDGains or str, optional
        PID gains or a packaged name (``"paper"``, default, or ``"retuned"``).
    dt : float
        Control period (s); 0.02 s is 50 Hz.
    substeps : int
        RK4 steps of plant and copy per control period (more than 1 uses the Python engine).
    duration : float, optional
        Override the scenario's duration (s).
    start : array_like (12,), optional
        Robot's initial state (default: the copy's initial state plus the scenario's offset).
    feedback : {"state", "observer", "dead-reckoning"}
        Full state feedback; output feedback through the sliding mode velocity observer (x, y
        measured, as in the paper); or the observer with x, y dead-reckoned from ``R v_hat``.
    sensors : SensorModel, optional
        Measurement noise and biases for the observer (default: the packaged noise
        levels, seed 0; ``SensorModel.noise_free()`` for none).
    observer_gains : ObserverGains, optional
        Default: the packaged observer gains.
    observer_init_error : float
        The observer starts from ``(1 - observer_init_error)`` times the true velocity (0.5: a
        50 % error) and the measured position.
    engine : {"rollout", "python"}
        The whole loop in generated C (default), or the per-step Python loop (cross-check).
    progress : bool
        Show a progress bar (Python engine; a rollout takes milliseconds).

    Returns
    -------
    SimulationResult
    """
    setup = _prepare(scenario, controller, law, params, plant_params, gains, pid_gains, dt,
                     substeps, duration, start, feedback, sensors, observer_gains,
                     observer_init_error, engine)
    if engine == "rollout" and substeps == 1:
        return _run_rollout(setup)
    return _run_python(setup, progress)


def _prepare(scenario, controller, law, params, plant_params, gains, pid_gains, dt, substeps,
             duration, start, feedback, sensors, observer_gains, init_error, engine) -> _Setup:
    if controller not in CONTROLLERS:
        raise ValueError(f"controller must be one of {CONTROLLERS}, got {controller!r}")
    if law not in LAWS:
        raise ValueError(f"law must be one of {sorted(LAWS)}, got {law!r}")
    if isinstance(dt, bool) or not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
        raise ValueError(f"dt must be a positive, finite number of seconds, got {dt!r}")
    if params is not None and not isinstance(params, Params):
        raise TypeError(f"params must be glider.Params, got {type(params).__name__}")
    if plant_params is not None and not isinstance(plant_params, Params):
        raise TypeError(f"plant_params must be glider.Params, got {type(plant_params).__name__}")
    if pid_gains is not None and not isinstance(pid_gains, (PIDGains, str)):
        raise TypeError(f"pid_gains must be PIDGains or a packaged name, got {type(pid_gains)}")
    if not (isinstance(init_error, (int, float)) and math.isfinite(init_error)):
        raise ValueError(f"observer_init_error must be a finite number, got {init_error!r}")
    if start is not None:
        start = as_vector(start, 12, "start")
    if feedback not in FEEDBACK:
        raise ValueError(f"feedback must be one of {FEEDBACK}, got {feedback!r}")
    if engine not in ENGINES:
        raise ValueError(f"engine must be one of {ENGINES}, got {engine!r}")
    if not (isinstance(substeps, int) and substeps >= 1):
        raise ValueError(f"substeps must be a positive integer, got {substeps!r}")
    scen = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    if duration is not None:
        if isinstance(duration, bool) or not (isinstance(duration, (int, float))
                                              and math.isfinite(duration) and duration > 0):
            raise ValueError(f"duration must be a positive, finite number of seconds, got {duration!r}")
        scen = Scenario(scen.name, scen.description, float(duration), scen.start_offset,
                        scen.segments, scen.source)
    params = params or load_params()
    if controller == "pid" and (pid_gains is None or isinstance(pid_gains, str)):
        pid_gains = PIDGains.load(pid_gains or "paper")
    n = int(round(scen.duration / dt)) + 1
    noise = np.zeros((n, 9))
    if feedback != "state":
        noise = (sensors or SensorModel.default()).noise(n)
    observer_gains = observer_gains or ObserverGains.default()
    if feedback == "dead-reckoning":
        observer_gains = replace(observer_gains, dead_reckoning=True)
    label = f"pid-{pid_gains.name}" if controller == "pid" else f"bc-{law}"
    label += {"observer": "+obs", "dead-reckoning": "+dr"}.get(feedback, "")
    return _Setup(
        scenario=scen, controller=controller, law=law, feedback=feedback, params=params,
        plant_params=plant_params or params, gains=resolve_gains(gains),
        pid_gains=pid_gains if controller == "pid" else None,
        observer_gains=observer_gains.validate(), dt=float(dt),
        substeps=substeps, n=n, start=None if start is None else np.array(start, dtype=float),
        noise=noise, init_error=float(init_error), label=label,
    )


def _settings(setup: _Setup, engine: str) -> dict:
    return {"dt": setup.dt, "substeps": setup.substeps, "law": setup.law,
            "duration": setup.scenario.duration, "gains": dict(vars(setup.gains)),
            "pid_gains": None if setup.pid_gains is None else setup.pid_gains.name,
            "feedback": setup.feedback, "engine": engine,
            "mismatch": setup.plant_params is not setup.params}


def _run_rollout(setup: _Setup) -> SimulationResult:
    variant = ("pid" if setup.controller == "pid" else f"bc_{setup.law}") + f"_{setup.loop}"
    t = np.arange(setup.n) * setup.dt
    u_copy = setup.scenario.inputs_at(t)
    x_copy = copy_start(setup.params, tuple(u_copy[0]))
    x0 = x_copy + setup.scenario.start_offset if setup.start is None else setup.start
    s0 = initial_step_state(x0, x_copy, setup.loop, setup.noise[0], setup.init_error)
    args = argument_vectors(setup.params, setup.plant_params, setup.gains, setup.pid_gains,
                            setup.observer_gains)
    run = Rollout(variant).run(s0, u_copy, setup.noise, dt=setup.dt, **args)
    rec, last = run.records, run.steps
    status, message = "ok", ""
    if run.reason:
        status = "diverged"
        message = (f"stopped at t = {last * setup.dt:.2f} s (step {last}): "
                   f"{REASONS[run.reason]}; the {last} steps before are kept")
    # The records are views into one buffer allocated for this run (no copies).
    reference = Reference(t[:last], rec["x_copy"], u_copy[:last], rec["pose"], rec["pose_dot"],
                          rec["pose_ddot"], status, message)
    return SimulationResult(
        scenario=setup.scenario.name, controller=setup.label, t=t[:last], x=rec["x"],
        u=rec["u"], u_raw=rec["u_raw"], reference=reference, errors=rec["errors"],
        zeta=rec["zeta"], lyapunov=rec["lyapunov"], flags=rec["flags"] != 0, x_hat=rec["x_hat"],
        status=status, message=message, settings=_settings(setup, "rollout"),
    )


def _run_python(setup: _Setup, progress: bool) -> SimulationResult:
    params, dt, substeps = setup.params, setup.dt, setup.substeps
    ref = virtual_copy(setup.scenario, params, dt, substeps)
    n = ref.t.size
    lib = library()
    bc = None if setup.pid_gains else BacksteppingController(params, setup.gains, setup.law)
    tracker = lib.function("glider_tracking")
    tracker.inputs["p"][:] = params.vector(lib.vector_names("params"))
    tracker.inputs["gains"][:] = setup.gains.vector(lib.vector_names("gains"))
    pid = PIDController(params, setup.pid_gains) if setup.pid_gains else None
    plant = RK4Plant(setup.plant_params, dt, substeps)

    x = (ref.x[0] + setup.scenario.start_offset) if setup.start is None else setup.start.copy()
    noise = setup.noise
    observer = None
    if setup.loop == "observer":
        observer = VelocityObserver(params, setup.observer_gains)
        observer.reset(measure(x, noise[0])[0:3], (1 - setup.init_error) * x[6:9])
    xs, us, us_raw = np.empty((n, 12)), np.empty((n, 3)), np.empty((n, 3))
    x_hats = np.empty((n, 12))
    errors, zetas = np.empty((n, 5)), np.empty((n, 3))
    lyap, flags = np.empty((n, 2)), np.zeros((n, 7), dtype=bool)
    status, message, last = ref.status, ref.message, n
    bar = _progress(n, progress, f"{setup.scenario.name}/{setup.label}")
    for k in range(n):
        xs[k] = x
        if observer is None:
            y, seen = None, x
        else:
            y = measure(x, noise[k])
            seen = observer.estimate(y)
        x_hats[k] = seen
        if pid is None:
            out = bc(seen, ref.pose[k], ref.pose_dot[k], ref.pose_ddot[k])
            u, u_raw = out.u, out.u_raw
            errors[k], zetas[k], lyap[k] = out.errors, out.zeta, (out.V, out.V_A)
            flags[k] = list(out.flags.values())
        else:
            tracker.inputs["x"][:], tracker.inputs["pd"][:] = seen, ref.pose[k]
            tracker.inputs["dpd"][:] = ref.pose_dot[k]
            tracker.call()
            errors[k], zetas[k] = tracker.outputs["errors"], tracker.outputs["zeta"]
            e = errors[k]
            v = 0.5 * (e[4] ** 2 + e[2] ** 2 + e[1] ** 2)
            lyap[k] = (v, v + 0.5 * zetas[k] @ zetas[k])
            u, u_raw = pid.step(e, dt)
            flags[k, :3] = u != u_raw
        us[k], us_raw[k] = u, u_raw
        if not np.isfinite(u_raw).all():
            status, last = "diverged", k
            message = (f"stopped at t = {ref.t[k]:.2f} s (step {k}): the law's input became "
                       f"non-finite ({u_raw}); the {k} steps before are kept")
            break
        if observer is not None:
            observer.step(y, u, dt)
        x = plant.advance(x, u)
        if not np.isfinite(x).all():
            status, last = "diverged", k + 1
            message = (f"stopped at t = {ref.t[k] + dt:.2f} s (step {k + 1}): the plant state "
                       f"became non-finite after applying u = {u}; the {k + 1} steps before are "
                       "kept")
            break
        if bar is not None:
            bar.update()
    if bar is not None:
        bar.close()
    return SimulationResult(
        scenario=setup.scenario.name, controller=setup.label, t=ref.t[:last], x=xs[:last],
        u=us[:last], u_raw=us_raw[:last], reference=ref.truncated(last), errors=errors[:last],
        zeta=zetas[:last], lyapunov=lyap[:last], flags=flags[:last], x_hat=x_hats[:last],
        status=status, message=message, settings=_settings(setup, "python"),
    )
