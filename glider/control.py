"""Controllers: one protocol, the backstepping laws (Coleman & Tan, Sections II.B-III), compiled.

Every controller takes the state it sees and the reference at one instant and returns a command
with its diagnostics (:class:`Controller`). The backstepping law is derived symbolically in
``derive/tracking.py`` (see ``docs/derivation.md``) and called here through the generated C; the
PID baseline (:mod:`glider.pid`) implements the same protocol, and so can a user's own controller,
which :func:`glider.simulate` then runs beside ours.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, fields, replace
from typing import Protocol, runtime_checkable

import numpy as np

from ._checks import HoldsOneRun, OneRun, as_vector, positive_seconds
from ._data import packaged_toml
from ._manifest import NamedVector, vector
from ._native import function
from .errors import ArgumentError, ArgumentTypeError, GainError
from .model import MAX_RK4_STEP
from .params import Params

LAWS = {"simplified": "glider_controller", "exact": "glider_controller_exact",
        "robust": "glider_controller_robust", "vertical": "glider_glide_vertical_controller"}
"""Backstepping law -> its generated function."""
LAW_CONFIGURATION = {"simplified": "paper", "exact": "paper", "robust": "paper", "vertical": "glide"}
"""The configuration (input set) each law is derived for."""


@dataclass(frozen=True)
class ReferencePoint:
    """The reference at one instant.

    Attributes
    ----------
    pose : ndarray (4,)
        ``[x_d, y_d, z_d (m), theta_d (rad)]``.
    pose_dot, pose_ddot : ndarray (4,)
        Its first and second time derivatives (per s, per s^2).
    u : ndarray (3,) or None
        The reference's own input, the virtual copy's ``[m0, rp1, delta]``: the robust law's
        buoyancy band is centred on its m0 times 1 + the learned trim ratio
        (``RobustGains.m0_band``, ``tau_trim``). None: not known (no band, the ratio held).
    """

    pose: np.ndarray
    pose_dot: np.ndarray
    pose_ddot: np.ndarray
    u: np.ndarray | None = None

    @classmethod
    def of(cls, pose, pose_dot, pose_ddot, u=None) -> ReferencePoint:
        """A validated reference point (three finite 4-vectors, and the copy's input if known).

        Parameters
        ----------
        pose, pose_dot, pose_ddot : array_like (4,)
            The pose and its first two derivatives.
        u : array_like (3,), optional
            The reference's input (the virtual copy's).
        """
        return cls(as_vector(pose, 4, "p_d"), as_vector(pose_dot, 4, "dp_d"),
                   as_vector(pose_ddot, 4, "ddp_d"), None if u is None else as_vector(u, 3, "u_ref"))


def _nan(n: int) -> np.ndarray:
    return np.full(n, math.nan)


@dataclass(frozen=True)
class ControlOutput:
    """One evaluation of a controller (SI units).

    Attributes
    ----------
    u : ndarray (3,)
        Saturated input [m0 (kg), rp1 (m), delta (rad)]: what is applied.
    u_raw : ndarray (3,)
        The law's unsaturated input.
    errors : ndarray (5,)
        [rho_e (m), psi_e (rad), z_e (m), theta_e (rad), xi (rad)] (NaN if not computed).
    zeta : ndarray (3,)
        The backstepping variables [zeta1 (m/s), zeta2 (rad/s), zeta3 (rad/s)] (NaN if not computed).
    lyapunov : ndarray (2,)
        [V, V_A] (NaN if not computed).
    flags : dict[str, bool]
        The manifest's ``flags``: ``saturated_m0/rp1/delta``, ``singular_denominator`` (f11, f23,
        f32 or a determinant floored), ``singular_pitch`` (|cos theta| < 1e-3), ``no_real_root``
        (exact law), ``near_target`` (rho_e < eps: the look-behind heading is in use).
    F : ndarray (3, 5) or None
        Coefficient table [f_i1 .. f_i4, f_i5] of the backstepping law that was used.
    rates : ndarray (5,) or None
        Time derivatives of the errors (backstepping).
    seen : ndarray (12,) or None
        The state the law actually used, if it filters what it is given (the robust law).
    """

    u: np.ndarray
    u_raw: np.ndarray
    errors: np.ndarray = field(default_factory=lambda: _nan(5))
    zeta: np.ndarray = field(default_factory=lambda: _nan(3))
    lyapunov: np.ndarray = field(default_factory=lambda: _nan(2))
    flags: dict[str, bool] = field(default_factory=dict)
    F: np.ndarray | None = None
    rates: np.ndarray | None = None
    seen: np.ndarray | None = None

    @property
    def V(self) -> float:  # noqa: N802  (the paper's name)
        """The Lyapunov function V."""
        return float(self.lyapunov[0])

    @property
    def V_A(self) -> float:  # noqa: N802
        """The augmented Lyapunov function V_A."""
        return float(self.lyapunov[1])

    @property
    def saturated(self) -> np.ndarray:
        """Per input, whether the command was clipped to a limit."""
        return self.u != self.u_raw

    def flag_vector(self) -> np.ndarray:
        """The flags in the manifest's order (missing ones false)."""
        return np.array([bool(self.flags.get(n, False)) for n in vector("flags")])


@runtime_checkable
class Controller(Protocol):
    """What :func:`glider.simulate` needs of a controller: ``step`` once per control period.

    A user's class with ``reset()`` and ``step(x, reference, dt) -> ControlOutput`` (and, for
    tables, a ``label`` attribute) is run by the per-step engine beside ours.
    """

    def reset(self) -> None:
        """Forget any memory (integrators, previous errors) before a new run."""

    def step(self, x: np.ndarray, reference: ReferencePoint, dt: float) -> ControlOutput:
        """The command for the next period.

        Parameters
        ----------
        x : ndarray (12,)
            The state the controller sees (SI units).
        reference : ReferencePoint
            The reference pose and its two derivatives at this instant.
        dt : float
            The control period (s).
        """


@dataclass(frozen=True)
class BacksteppingGains(NamedVector):
    """Gains of the backstepping law.

    Attributes
    ----------
    c : float
        Weight of the planar error in the hybrid error xi (rad).
    k_z, k_psi, k_xi : float
        First-stage rates (1/s): ``zeta = [z_e', psi_e', xi'] + k [z_e, psi_e, xi]``.
    k1, k2, k3 : float
        Second-stage rates (1/s): ``zeta_i' = -k_i zeta_i``.
    eps : float
        Singularity radius (m): within it psi_e looks from ``l`` behind the robot; also added to
        rho_e in the denominator of Eq. 6.
    l : float
        Look-behind distance (m).
    """

    c: float
    k_z: float
    k_psi: float
    k_xi: float
    k1: float
    k2: float
    k3: float
    eps: float
    l: float  # noqa: E741  (the paper's name)

    VECTOR = "gains"

    @classmethod
    def default(cls) -> BacksteppingGains:
        """The packaged gains (``glider/data/controllers.toml``)."""
        table = packaged_toml("controllers.toml")["backstepping"]
        return cls(**{f.name: float(table[f.name]["value"]) for f in fields(cls)})

    def validate(self) -> BacksteppingGains:
        """Raise :class:`GainError` unless the gains satisfy the paper's conditions."""
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise GainError(f"gain {f.name} must be a finite number, got {value!r}")
            if value <= 0:
                raise GainError(f"gain {f.name} must be positive, got {value!r}")
        for second, first in (("k1", "k_z"), ("k2", "k_psi"), ("k3", "k_xi")):
            product = getattr(self, second) * getattr(self, first)
            if not product > 0.25:
                raise GainError(f"gains {second} * {first} = {product:g} must exceed 1/4 "
                                f"for dV_A/dt < 0 (Sec. III.A)")
        return self


@dataclass(frozen=True)
class RobustGains(NamedVector):
    """Settings of the robust law's additions to the exact law (``docs/robust.md``); a zero
    switches an addition off.

    Attributes
    ----------
    w_d : float
        Bandwidth of the disturbance estimator on the zeta-chain (1/s; 0: none).
    tau_angle : float
        Time constant of the measurement filter on the angles (s; 0: none).
    tau_rate : float
        Time constant of the measurement filter on the rates (s; 0: none).
    tau_depth : float
        Time constant of the measurement filter on depth (s; 0: none).
    tau_velocity : float
        Time constant of the measurement filter on the linear velocities (s; 0: none).
    k_bias : float
        Gain of the measurement filter's estimate of the nominal model's error per period, as a
        fraction of ``a^2`` (``a = dt / (tau + dt)``; 0.25: each channel a critically damped
        alpha-beta filter; 0: none).
    smooth : float
        1: the smooth look-behind weight and the signed along-track planar term of the hybrid
        error (``e . h``, smooth through the target); 0: the paper's switch at eps and
        ``rho_e cos psi_e``.
    depth_scale : float
        Depth error (m) beyond which the hybrid error's planar term fades, as
        ``1 / (1 + (z_e / depth_scale)^2)``: depth before planar position (0: none).
    m0_shed : float
        Buoyancy governor: the rate (fraction of m0's limit per second; 0: none) at which m0's
        authority is shed while the movable mass is held at a limit pushing the same way as m0.
    m0_restore : float
        The rate at which it is restored otherwise (fraction of the limit per second).
    m0_floor : float
        The fraction of m0's limit the governor never goes below (at most 1).
    m0_band : float
        Buoyancy band (kg; 0: none): m0 stays within this of the reference's own buoyancy (the
        virtual copy's input, :attr:`ReferencePoint.u`), inside the governor's limits, so that the
        law's buoyancy turns when the reference's does; its centre is the reference's buoyancy
        times ``1 + r``, where ``r`` is a learned trim ratio (:attr:`tau_trim`).
    tau_trim : float
        Time constant (s; 0: none) with which the band's centre learns the plant's trim: ``r``
        moves toward the applied m0 over the reference's, minus 1, while the reference's buoyancy
        is at least a quarter of m0's limit; ``r`` within [-0.5, 1].
    m0_lead : float
        How far ahead (s; 0: none) the band's centre runs along the reference's buoyancy ramp:
        it is centred on ``(u_ref[0] + m0_lead du_ref[0]/dt) (1 + r)`` (the rate from the
        reference's buoyancy last period; the lead within ``+-m0_band``), so that a reversal
        starts on time on a plant with a longer stroke to pump.
    resolve : float
        1 (the default): saturation-aware priority. When m0 is clipped (its limits, the
        governor, the band), rp1 is re-solved from the hybrid error's row of the zeta-chain with
        the clipped m0; when rp1 is then clipped and m0 was not, m0 is re-solved from the depth
        row with the clipped rp1 (the joint solution of the two rows assumes both inputs are
        had). 2: the same, and then, when either was clipped, delta re-solved from the turn row
        with the clipped m0 and rp1 (an option: over three seeds of the campaign it moved only
        the spiral's depth p90 beyond the sampling noise, by -1.7 cm; docs/robust.md, section
        7). 0: each input of the joint solution clipped alone, as the exact law.
    pitch_ratio : float
        The law tracks the reference's pitch times ``1 + pitch_ratio`` (and its rates), within
        [-0.5, 0.5]: the ratio of a fitted model's trim pitch to the copy's, less 1
        (:func:`glider.identify.pitch_ratio`; ``docs/robust.md``, section 11). 0 (the default):
        the reference's pitch.
    """

    w_d: float
    tau_angle: float
    tau_rate: float
    tau_depth: float
    tau_velocity: float
    k_bias: float
    smooth: float
    depth_scale: float
    m0_shed: float
    m0_restore: float
    m0_floor: float
    m0_band: float
    tau_trim: float
    m0_lead: float
    resolve: float
    pitch_ratio: float = 0.0

    VECTOR = "robust_gains"

    @classmethod
    def default(cls) -> RobustGains:
        """The packaged settings (``glider/data/controllers.toml``, ``[robust]``)."""
        table = packaged_toml("controllers.toml")["robust"]
        return cls(**{f.name: float(table[f.name]["value"]) for f in fields(cls)})

    @classmethod
    def off(cls) -> RobustGains:
        """Every addition off: the robust law is then the exact law."""
        return cls(**{f.name: 0.0 for f in fields(cls)})

    def validate(self) -> RobustGains:
        """Raise :class:`GainError` unless every setting is finite and non-negative (``pitch_ratio``
        within [-0.5, 0.5]), ``smooth`` 0 or 1, ``resolve`` 0, 1 or 2, ``m0_floor`` and
        ``k_bias`` at most 1."""
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise GainError(f"robust gain {f.name} must be a finite number, got {value!r}")
            if f.name == "pitch_ratio":
                if abs(value) > 0.5:
                    raise GainError(f"robust gain pitch_ratio must be within [-0.5, 0.5], got "
                                    f"{value!r}")
            elif value < 0:
                raise GainError(f"robust gain {f.name} must be non-negative, got {value!r}")
        if self.smooth not in (0.0, 1.0):
            raise GainError(f"robust gain smooth must be 0 or 1, got {self.smooth!r}")
        if self.resolve not in (0.0, 1.0, 2.0):
            raise GainError(f"robust gain resolve must be 0, 1 or 2, got {self.resolve!r}")
        if self.m0_floor > 1:
            raise GainError(f"robust gain m0_floor must be at most 1, got {self.m0_floor!r}")
        if self.k_bias > 1:
            raise GainError(f"robust gain k_bias must be at most 1 (the filter's stable range), "
                            f"got {self.k_bias!r}")
        return self


APPLIED_SLACK = 0.01
"""How far beyond a limit (a fraction of the input's range) an applied input the robust law is
told of (:meth:`BacksteppingController.applied`) may read: the actuators' sensors."""


def applied_input(params: Params, u: object, name: str = "u") -> np.ndarray:
    """``u`` as an input the actuators applied: finite, one value per input of ``params``, and
    within its limits (a slack of :data:`APPLIED_SLACK` of each range); else
    :class:`ArgumentError` naming ``name`` and the input.

    Parameters
    ----------
    params : Params
        The vehicle.
    u : array_like
        The applied input.
    name : str
        The argument's name in the message.
    """
    u = as_vector(u, len(params.input_names), name)
    lower, upper = params.limits.lower, params.limits.upper
    slack = APPLIED_SLACK * (upper - lower)
    for key, value, lo, hi, s in zip(params.input_names, u, lower, upper, slack, strict=True):
        if not lo - s <= value <= hi + s:
            raise ArgumentError(f"{name}: the applied {key} = {value:g} is outside vehicle "
                                f"{params.name}'s limits [{lo:g}, {hi:g}]")
    return u


MAX_ROBUST_DT = MAX_RK4_STEP
"""The robust law's longest control period (s): its measurement filter predicts the state one
RK4 step of the nominal model ahead per period (:data:`glider.model.MAX_RK4_STEP`). At a period
of 1 s the prediction leaves the finite numbers within a few periods."""


def robust_period(dt: object, gains: RobustGains, name: str = "dt") -> float:
    """``dt`` as the robust law's control period, or :class:`ArgumentError` naming ``name``: a
    positive number of seconds, at most :data:`MAX_ROBUST_DT`, and short enough that the
    disturbance estimator's Euler step is stable (``w_d dt < 2``).

    Parameters
    ----------
    dt : object
        What was given.
    gains : RobustGains
        The law's settings (``w_d``).
    name : str
        The argument's name in the message.
    """
    dt = positive_seconds(dt, name)
    problem = robust_period_problem(dt, gains)
    if problem:
        raise ArgumentError(f"{name} = {problem}")
    return dt


def robust_period_problem(dt: float, gains: RobustGains) -> str | None:
    """Why the positive period ``dt`` (s) is too long for the robust law with ``gains``, or None.

    Parameters
    ----------
    dt : float
        The control period (s).
    gains : RobustGains
        The law's settings (``w_d``).
    """
    if dt > MAX_ROBUST_DT:
        return (f"{dt:g} s is longer than the robust law's longest control period, {MAX_ROBUST_DT:g} s "
                "(its filter predicts one RK4 step of the vehicle per period; the stand-in's fastest "
                "mode is about 14 1/s)")
    if gains.w_d * dt >= 2:
        return (f"{dt:g} s is too long for the robust law's disturbance estimator: w_d dt = "
                f"{gains.w_d * dt:g} must be below 2 (its Euler step; w_d = {gains.w_d:g} 1/s)")
    return None


def _resolve(cls, gains, argument: str, what: str):
    """``cls`` from ``None`` (its defaults), a full set, or a mapping of overrides, validated."""
    if gains is None:
        gains = cls.default()
    elif isinstance(gains, Mapping):
        names = {f.name for f in fields(cls)}
        unknown = sorted(set(gains) - names)
        if unknown:
            raise GainError(f"unknown {what} {unknown[0]!r}; expected some of {sorted(names)}")
        values = {}
        for key, value in gains.items():
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise GainError(f"{what} {key} must be a finite number, got {value!r}")
            values[key] = float(value)
        gains = replace(cls.default(), **values)
    elif not isinstance(gains, cls):
        raise ArgumentTypeError(f"{argument} must be {cls.__name__}, a mapping or None, got {type(gains)}")
    return gains.validate()


def resolve_robust_gains(gains: RobustGains | Mapping[str, float] | None) -> RobustGains:
    """Robust-law settings from ``None`` (the defaults), a full set or overrides.

    Parameters
    ----------
    gains : RobustGains, mapping or None
        What the caller gave.
    """
    return _resolve(RobustGains, gains, "robust_gains", "robust gain")


def resolve_gains(gains: BacksteppingGains | Mapping[str, float] | None) -> BacksteppingGains:
    """Gains from ``None`` (the defaults), a full set, or a mapping of overrides of the defaults.

    Parameters
    ----------
    gains : BacksteppingGains, mapping or None
        What the caller gave.
    """
    return _resolve(BacksteppingGains, gains, "gains", "gain")


def _flags(values: np.ndarray) -> dict[str, bool]:
    return {name: bool(v) for name, v in zip(vector("flags"), values, strict=True)}


class BacksteppingController(HoldsOneRun):
    """The backstepping tracking controller, compiled from the symbolic derivation.

    The paper's laws are stateless and safe to share between threads. The vertical-plane law
    remembers the input it last gave (the actuators' position, where its mass matrix is taken),
    and the robust law its disturbance estimate and filtered state: one instance per run;
    :meth:`reset` starts over. A second thread that steps such an instance while a first is
    stepping it gets :class:`~glider.errors.SharedRunError` (two runs on it would mix their
    memories); two runs taking turns on it without overlapping are not seen.

    Parameters
    ----------
    params : Params
        The vehicle (its limits saturate the input).
    gains : BacksteppingGains or mapping, optional
        Gains: c (rad), rates (1/s), eps and l (m); or overrides of the packaged defaults;
        validated (:class:`GainError`).
    law : {"simplified", "exact", "robust", "vertical"}
        ``"simplified"``: the paper's Eq. 7 (phi = 0, d2eta/dt2 = 0). ``"exact"``: every term kept,
        row 2 solved as a quadratic in delta (root nearest the simplified one). ``"robust"``: the
        exact law with a disturbance estimator, a measurement filter, a smooth target neighbourhood
        and a buoyancy governor
        (``docs/robust.md``). The three need the paper's inputs (m0, rp1, delta).
        ``"vertical"``: rows 1 and 3 for a vehicle without a steering input (m0, rp1).
    robust_gains : RobustGains or mapping, optional
        The robust law's settings (default: packaged).

    Examples
    --------
    >>> ctrl = BacksteppingController(load_params(), law="exact")     # doctest: +SKIP
    >>> out = ctrl.step(x, ReferencePoint.of(p_d, dp_d, ddp_d))       # doctest: +SKIP
    >>> out.u, out.errors, out.zeta, out.flags                        # doctest: +SKIP
    """

    def __init__(self, params: Params, gains: BacksteppingGains | Mapping[str, float] | None = None,
                 law: str = "simplified",
                 robust_gains: RobustGains | Mapping[str, float] | None = None) -> None:
        if law not in LAWS:
            raise ArgumentError(f"law must be one of {sorted(LAWS)}, got {law!r}")
        if not isinstance(params, Params):
            raise ArgumentTypeError(f"params must be glider.Params, got {type(params).__name__}")
        if params.configuration != LAW_CONFIGURATION[law]:
            fits = [k for k, c in LAW_CONFIGURATION.items() if c == params.configuration]
            raise ArgumentError(f"the {law} law is derived for the {LAW_CONFIGURATION[law]} "
                                f"configuration's inputs; vehicle {params.name} has "
                                f"({', '.join(params.input_names)}): use law {fits or 'none'}")
        self.params, self.law = params, law
        self._lock = OneRun(f"BacksteppingController (law {law!r})")
        self.gains = resolve_gains(gains)
        if law == "robust":
            self.robust_gains = resolve_robust_gains(robust_gains)
            self.function = function(LAWS[law], p=params, gains=self.gains,
                                     robust_gains=self.robust_gains)
            self._update = function("glider_robust_update", robust_gains=self.robust_gains,
                                    p=params)
        else:
            self.function = function(LAWS[law], p=params, gains=self.gains)

    def reset(self, initial_input: np.ndarray | None = None) -> None:
        """Start a new run (only the vertical-plane law has memory: the actuators' position).

        Parameters
        ----------
        initial_input : array_like, optional
            Where the actuators start (default: the safe neutral trim within the limits).
        """
        if initial_input is None:
            initial_input = np.clip(0.0, self.params.limits.lower, self.params.limits.upper)
        actuator = as_vector(initial_input, len(self.params.input_names), "initial_input")
        with self._lock:
            self.actuator = actuator
            self.memory = np.zeros(len(vector("robust_state")))
            self._pending = None

    def step(self, x: np.ndarray, reference: ReferencePoint, dt: float | None = None) -> ControlOutput:
        """Evaluate the law.

        Parameters
        ----------
        x : array_like (12,)
            The state seen (SI units, Eq. 1).
        reference : ReferencePoint
            Reference pose [x_d, y_d, z_d (m), theta_d (rad)] and its two time derivatives.
        dt : float, optional
            Control period (s); the robust law needs it (its filter and estimator; at most
            :data:`MAX_ROBUST_DT`, :func:`robust_period`), the others are static (checked if
            given).

        Returns
        -------
        ControlOutput
        """
        if not isinstance(reference, ReferencePoint):
            raise ArgumentTypeError("reference must be a glider.ReferencePoint, got "
                                    f"{type(reference).__name__}")
        if dt is not None and self.law != "robust":
            positive_seconds(dt, "dt")           # unused by the static laws, but not nonsense
        inputs = dict(x=as_vector(x, 12, "x"), pd=as_vector(reference.pose, 4, "p_d"),
                      dpd=as_vector(reference.pose_dot, 4, "dp_d"),
                      ddpd=as_vector(reference.pose_ddot, 4, "ddp_d"))
        if self.law == "vertical":
            if not hasattr(self, "actuator"):
                self.reset()
            with self._lock:
                out = self.function.evaluate(u_now=self.actuator, **inputs)
                self.actuator = out["u"]
        elif self.law == "robust":
            if dt is None:
                raise ArgumentError("dt: the robust law needs the control period (s)")
            dt = robust_period(dt, self.robust_gains)
            u_ref = (np.full(3, math.nan) if reference.u is None
                     else as_vector(reference.u, 3, "reference.u"))
            if not hasattr(self, "memory"):
                self.reset()
            with self._lock:
                if self._pending is not None:       # the last command was applied as given
                    self._update_memory(self._pending[3])
                out = self.function.evaluate(robust_state=self.memory, dt=float(dt), u_ref=u_ref,
                                             **inputs)
                self._pending = (out["x_seen"], out["zeta"], np.array(out["F"]), out["u"], float(dt),
                                 u_ref)
        else:
            out = self.function.evaluate(**inputs)
        return ControlOutput(
            u=out["u"], u_raw=out["u_raw"], errors=out["errors"], zeta=out["zeta"],
            lyapunov=out["lyapunov"], flags=_flags(out["flags"]), F=np.array(out["F"]),
            rates=out.get("rates"), seen=out.get("x_seen"))

    def applied(self, u: np.ndarray) -> None:
        """Tell the robust law which input the actuators applied over the period after its last
        :meth:`step` (its disturbance estimator needs it). Without a call the command is taken
        as applied; the other laws ignore it.

        Parameters
        ----------
        u : array_like (3,)
            The applied input [m0 (kg), rp1 (m), delta (rad)], finite and within the vehicle's
            limits (a slack of :data:`APPLIED_SLACK` of each range, for the actuators' readings).
        """
        if self.law != "robust" or getattr(self, "_pending", None) is None:
            return
        u = applied_input(self.params, u)
        with self._lock:
            if self._pending is not None:
                self._update_memory(u)

    def _update_memory(self, u: np.ndarray) -> None:
        """The robust law's memory after the period its last step began, with ``u`` applied (the
        caller holds the guard)."""
        seen, zeta, table, _, dt, u_ref = self._pending
        self._pending = None
        self.memory = self._update.evaluate(robust_state=self.memory, x_seen=seen, zeta=zeta,
                                            F=table, u=u, u_ref=u_ref,
                                            dt=dt)["robust_state_next"]

    def gains_dict(self) -> dict[str, float]:
        """The gains in use, by name."""
        return asdict(self.gains)
