"""The glider's dynamics from the compiled generated code: right-hand side, Jacobians, equilibria.

All quantities are SI: state ``X = [x, y, z (m, z down), phi, theta, psi (rad), v1, v2, v3 (m/s),
w1, w2, w3 (rad/s)]`` (Eq. 1) and input ``u = [m0 (kg), rp1 (m), delta (rad)]``.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from ._checks import as_vector, number_problem
from ._manifest import config_function, configuration, manifest
from ._native import function
from .errors import (
    ArgumentError,
    ArgumentTypeError,
    NonFiniteWarning,
    SingularConfigurationWarning,
    SteadyStateError,
)
from .params import Params

MAX_SUBSTEPS = 10_000
"""More integration steps per control period than any run or virtual copy may take (a 50 Hz
period cut into 2 microsecond steps)."""

MAX_RK4_STEP = 0.2
"""The longest RK4 step (s) of the vehicle's dynamics the package takes or lets a caller take:
the stand-in's fastest mode is about 14 1/s at full buoyancy and movable mass (3.8 1/s on the
spiral's trim), and RK4 is stable to 2.8 / 14 = 0.2 s. The robust law's prediction
(:data:`glider.control.MAX_ROBUST_DT`), the observer (:data:`glider.observer.MAX_OBSERVER_DT`),
the virtual copy (:data:`glider.reference.MAX_COPY_STEP`) and a mission's ``run.dt`` use it."""

N_STATE = 12
SINGULAR_COS = 1e-6
"""|cos(theta)| below this is flagged: the Euler-angle rates of Eq. 2 are singular at +/-90 deg."""


class Model:
    """The 6-DOF glider of Eq. 1-2 (with the specification's corrections) for one vehicle.

    Parameters
    ----------
    params : Params
        The vehicle (see :func:`glider.load_params`); passed to the generated code at run time.

    Examples
    --------
    >>> import glider
    >>> model = glider.Model(glider.load_params())
    >>> xdot = model.rhs(x, [0.05, 0.005, 0.0])  # doctest: +SKIP
    """

    def __init__(self, params: Params) -> None:
        if not isinstance(params, Params):
            raise ArgumentTypeError(f"params must be glider.Params, got {type(params).__name__}")
        self.params = params
        self.n_input = len(params.input_names)
        self._rhs = function(config_function(params.configuration, "dynamics"), p=params)
        self._jac = function(config_function(params.configuration, "jacobians"), p=params)
        affine = config_function(params.configuration, "input_affine")
        self._affine = function(affine, p=params) if affine in manifest()["functions"] else None

    @staticmethod
    def _flag_singular(x: np.ndarray) -> None:
        # One constant message, so that the default warning filter shows it once per call site.
        if abs(math.cos(x[4])) < SINGULAR_COS:
            warnings.warn(f"|cos(theta)| < {SINGULAR_COS:g}: the Euler rates are regularised "
                          "(finite but not physical)", SingularConfigurationWarning, stacklevel=3)

    @staticmethod
    def _flag_non_finite(*outputs: np.ndarray) -> None:
        if not all(np.isfinite(o).all() for o in outputs):
            warnings.warn("the dynamics overflowed: finite inputs gave a non-finite result",
                          NonFiniteWarning, stacklevel=3)

    def rhs(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Time derivative of the state, Eq. 2.

        Parameters
        ----------
        x : array_like, shape (12,)
            State [x, y, z (m), phi, theta, psi (rad), v1, v2, v3 (m/s), w1, w2, w3 (rad/s)].
        u : array_like, shape (3,)
            Input [m0 (kg), rp1 (m), delta (rad)].

        Returns
        -------
        numpy.ndarray, shape (12,)
            dX/dt in the units of the state per second.
        """
        x, u = as_vector(x, N_STATE, "x"), as_vector(u, self.n_input, "u")
        self._flag_singular(x)
        xdot = self._rhs.evaluate(x=x, u=u)["xdot"]
        self._flag_non_finite(xdot)
        return xdot

    def jacobians(self, x: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Jacobians of :meth:`rhs` by automatic differentiation.

        Parameters
        ----------
        x : array_like, shape (12,)
            State (SI units, as in :meth:`rhs`).
        u : array_like, shape (3,)
            Input [m0 (kg), rp1 (m), delta (rad)].

        Returns
        -------
        A : numpy.ndarray, shape (12, 12)
            d(dX/dt)/dX.
        B : numpy.ndarray, shape (12, 3)
            d(dX/dt)/du.
        """
        x, u = as_vector(x, N_STATE, "x"), as_vector(u, self.n_input, "u")
        self._flag_singular(x)
        out = self._jac.evaluate(x=x, u=u)
        self._flag_non_finite(out["A"], out["B"])
        return np.array(out["A"]), np.array(out["B"])

    def input_affine(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Eq. 3: accelerations ``[dv/dt, dw/dt] = f0 + G [m0, rp1, delta, delta^2]``.

        Parameters
        ----------
        x : array_like, shape (12,)
            State (SI units).

        Returns
        -------
        f0 : numpy.ndarray, shape (6,)
            Accelerations at zero input (m/s^2, rad/s^2).
        G : numpy.ndarray, shape (6, 4)
            Their coefficients of m0 (per kg), rp1 (per m), delta (per rad) and delta^2.
        """
        if self._affine is None:
            raise ArgumentError(f"the {self.params.configuration} configuration's inputs do not "
                                "enter affinely (a roll angle enters through sin and cos): no Eq. 3 "
                                "form")
        out = self._affine.evaluate(x=as_vector(x, N_STATE, "x"))
        self._flag_non_finite(out["f0"], out["G"])
        return out["f0"], np.array(out["G"])


class RK4Plant:
    """The generated RK4 step (``glider_rk4``), input held over one control period.

    Parameters
    ----------
    params : Params
        The vehicle being integrated.
    dt : float
        Control period (s).
    substeps : int
        RK4 steps of ``dt / substeps`` per period.
    """

    def __init__(self, params: Params, dt: float, substeps: int = 1) -> None:
        self.substeps = substeps
        self._rk4 = function(config_function(params.configuration, "rk4"), p=params,
                             h=dt / substeps)

    def advance(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """The state one control period after ``x`` under the held input ``u``.

        Parameters
        ----------
        x : ndarray (12,)
            State.
        u : ndarray (3,)
            Held input.
        """
        fn = self._rk4
        with fn.lock:
            fn.inputs["u"][:] = u
            for _ in range(self.substeps):
                fn.inputs["x"][:] = x
                fn.call()
                x = fn.outputs["x_next"].copy()
        return x


@dataclass(frozen=True)
class SteadyState:
    """A steady glide or steady spiral (all angles in rad, speeds in m/s, lengths in m).

    Attributes
    ----------
    x, u : ndarray
        The equilibrium state (12; position and heading zero) and the input (3).
    speed, alpha, beta : float
        Speed V (m/s), angle of attack and side-slip (rad).
    theta, phi, turn_rate : float
        Pitch and roll (rad); dpsi/dt (rad/s; negative turns to port).
    radius : float
        Turn radius (m); ``inf`` for a straight glide.
    glide_angle : float
        Flight-path angle ``-atan2(dz/dt, horizontal speed)`` (rad), negative when descending
        (``theta - alpha`` in the vertical plane).
    descent_rate : float
        dz/dt (m/s, positive down).
    iterations, residual : int, float
        Newton iterations used; the largest acceleration residual left (m/s^2, rad/s^2).
    """

    x: np.ndarray
    u: np.ndarray
    speed: float
    alpha: float
    beta: float
    theta: float
    phi: float
    turn_rate: float
    radius: float
    glide_angle: float
    descent_rate: float
    iterations: int
    residual: float


def _newton(fn, z: np.ndarray, tol: float, max_iter: int,
            keep: list[int] | None = None) -> tuple[np.ndarray, int, float]:
    """Damped Newton on the steady residual; ``keep`` restricts unknowns and residuals to a subset
    (the longitudinal problem), the other unknowns staying at their values (zero)."""
    idx = list(range(z.size)) if keep is None else keep

    def evaluate(zz):
        fn.inputs["z"][:] = zz
        fn.call()
        return fn.outputs["r"][idx].copy(), np.array(fn.outputs["J"])[np.ix_(idx, idx)]

    r, jac = evaluate(z)
    norm = float(np.max(np.abs(r)))
    for iteration in range(1, max_iter + 1):
        if norm < tol:
            return z, iteration - 1, norm
        try:
            step = np.zeros_like(z)
            step[idx] = np.linalg.solve(jac, -r)
        except np.linalg.LinAlgError:
            break
        lam = 1.0
        while lam > 1e-4:
            trial = z + lam * step
            r_t, jac_t = evaluate(trial)
            norm_t = float(np.max(np.abs(r_t)))
            if np.isfinite(norm_t) and norm_t < norm * (1 - 1e-4 * lam) or norm_t < tol:
                z, r, jac, norm = trial, r_t, jac_t, norm_t
                break
            lam *= 0.5
        else:
            break
    if norm < tol:
        return z, max_iter, norm
    raise SteadyStateError(f"Newton's method did not converge (max residual {norm:.3g})")


FLOW_ANGLE_LIMIT = math.radians(30.0)
"""|alpha| and |beta| beyond this (rad) are outside the hydrodynamic model's validity (lift linear,
drag quadratic in the flow angles): such equilibria are reported as non-physical."""
LONGITUDINAL = [0, 2, 4]
"""Unknowns [v1, v3, theta] and residuals [dv1/dt, dv3/dt, dw2/dt] of a glide in the vertical
plane (v2 = phi = Omega = 0), the problem solved for vehicles without a steering input."""


def _describe(u: np.ndarray, names: tuple[str, ...]) -> str:
    return ", ".join(f"{n} = {v:g}" for n, v in zip(names, u, strict=True))


def _check_physical(s: SteadyState, names: tuple[str, ...]) -> None:
    """Raise :class:`SteadyStateError` for a non-physical equilibrium of input ``s.u``."""
    problems = []
    if s.x[6] <= 0:
        problems.append(f"it flies backwards (v1 = {s.x[6]:.3g} m/s)")
    if abs(s.alpha) > FLOW_ANGLE_LIMIT:
        problems.append(f"|alpha| = {math.degrees(abs(s.alpha)):.1f} deg")
    if abs(s.beta) > FLOW_ANGLE_LIMIT:
        problems.append(f"|beta| = {math.degrees(abs(s.beta)):.1f} deg")
    if abs(s.theta) >= math.pi / 2:
        problems.append(f"|theta| = {math.degrees(abs(s.theta)):.1f} deg >= 90 deg")
    if abs(s.phi) >= math.pi / 2:
        problems.append(f"|phi| = {math.degrees(abs(s.phi)):.1f} deg >= 90 deg")
    if problems:
        raise SteadyStateError(
            f"u = ({_describe(s.u, names)}): the only equilibrium found is not physical: "
            f"{'; '.join(problems)} (limits: v1 > 0, |alpha|, |beta| <= "
            f"{math.degrees(FLOW_ANGLE_LIMIT):.0f} deg, |theta|, |phi| < 90 deg)")


def steady_state(params: Params, u: np.ndarray, tol: float = 1e-12, max_iter: int = 60,
                 allow_outside: bool = False) -> SteadyState:
    """Steady glide or steady spiral of the vehicle under a constant input (Newton's method).

    Solves the six accelerations = 0 for ``[v1, v2, v3, phi, theta, Omega]`` with the angular
    velocity a turn about the vertical, ``w = Omega R^T k`` (as in the reference work on gliding
    robotic fish and on Seawing). The straight glide at zero steering (delta or gamma) is solved
    first from a generic guess; the steering input is then reached by continuation. A vehicle
    without a steering input glides in the vertical plane: the three longitudinal equations are
    solved for ``[v1, v3, theta]``.

    Parameters
    ----------
    params : Params
        The vehicle.
    u : array_like
        Constant input in the vehicle's input order (``params.input_names``; the paper's
        [m0 (kg), rp1 (m), delta (rad)]); ``m0`` must be nonzero (a neutrally buoyant glider has no
        steady glide).
    tol : float
        Tolerance on the largest acceleration residual (m/s^2, rad/s^2).
    max_iter : int
        Newton iterations allowed per continuation step.
    allow_outside : bool
        Accept an input outside the vehicle's actuator limits (refused by default).

    Returns
    -------
    SteadyState
        The equilibrium state and its speed V, alpha, beta, theta, phi, turn rate (the rate of
        heading change about the vertical, dpsi/dt), radius and glide angle.

    Raises
    ------
    ArgumentError
        If ``u`` has the wrong shape, is not finite, ``m0`` is zero, or ``u`` is outside the
        limits (unless ``allow_outside``).
    SteadyStateError
        If Newton's method does not converge, or the equilibrium it finds is not physical:
        backward flight, ``|alpha|`` or ``|beta|`` above :data:`FLOW_ANGLE_LIMIT` (30 deg),
        ``|theta|`` or ``|phi|`` of 90 deg or more. The message names the input.
    """
    if not isinstance(params, Params):
        raise ArgumentTypeError(f"params must be glider.Params, got {type(params).__name__}")
    names = params.input_names
    u = as_vector(u, len(names), "u")
    if number_problem(tol, positive=True) or not tol <= 1e-6:
        raise ArgumentError(f"tol must be a number in (0, 1e-6], got {tol!r}")
    if isinstance(max_iter, bool) or not isinstance(max_iter, (int, np.integer)) \
            or not 1 <= max_iter <= 10_000:
        raise ArgumentError(f"max_iter must be an integer from 1 to 10000, got {max_iter!r}")
    m0 = u[names.index("m0")]
    if m0 == 0:
        raise ArgumentError("u: m0 must be nonzero for a steady glide (neutral buoyancy only hovers)")
    if not allow_outside:
        lower, upper = params.limits.lower, params.limits.upper
        for name, value, lo, hi in zip(names, u, lower, upper, strict=True):
            slack = 1e-9 * (hi - lo)  # rounding of a value computed at the limit
            if not lo - slack <= value <= hi + slack:
                raise ArgumentError(f"u: {name} = {value:g} is outside the vehicle's limits "
                                    f"[{lo:g}, {hi:g}] (allow_outside=True, or --allow-outside, "
                                    "solves anyway)")
    fn = function(config_function(params.configuration, "steady_residual"), p=params)
    steering = configuration(params.configuration)["steering"]
    sink = math.copysign(1.0, m0)
    z = np.array([0.3, 0.0, 0.01 * sink, 0.0, -0.4 * sink, 0.0])
    keep = LONGITUDINAL if steering is None else None
    iterations = 0
    path = [u]
    if steering is not None:
        at = names.index(steering)
        if not abs(u[at]) <= math.pi:       # an angle; allow_outside admits the limits, not this
            raise ArgumentError(f"u: {steering} = {u[at]:g} rad is beyond any steering angle "
                                "(|value| <= pi)")
        n_steps = max(1, math.ceil(abs(u[at]) / 0.05))
        path = [np.r_[u[:at], value, u[at + 1:]] for value in np.linspace(0.0, u[at], n_steps + 1)]
    for point in path:
        fn.inputs["u"][:] = point
        try:
            z, its, residual = _newton(fn, z, tol, max_iter, keep)
        except SteadyStateError as exc:
            raise SteadyStateError(f"u = ({_describe(u, names)}): {exc}") from None
        iterations += its
    x = fn.outputs["x"].copy()
    left = float(np.max(np.abs(fn.outputs["r"])))
    if left > 1e3 * tol:  # a glide-only vehicle whose lateral equations do not vanish by symmetry
        raise SteadyStateError(f"u = ({_describe(u, names)}): no glide in the vertical plane "
                               f"(lateral residual {left:.3g} left)")
    v = x[6:9]
    speed = float(np.linalg.norm(v))
    theta, phi, omega = (math.remainder(float(z[4]), 2 * math.pi),
                         math.remainder(float(z[3]), 2 * math.pi), float(z[5]))
    c_t, s_t, c_f, s_f = math.cos(theta), math.sin(theta), math.cos(phi), math.sin(phi)
    descent = -s_t * v[0] + s_f * c_t * v[1] + c_f * c_t * v[2]
    horizontal = math.sqrt(max(speed**2 - descent**2, 0.0))
    radius = horizontal / abs(omega) if abs(omega) > 1e-12 else math.inf
    state = SteadyState(
        x=x, u=u, speed=speed, alpha=math.atan2(v[2], v[0]), beta=math.asin(v[1] / speed),
        theta=theta, phi=phi, turn_rate=omega, radius=radius,
        glide_angle=-math.atan2(descent, horizontal), descent_rate=float(descent),
        iterations=iterations, residual=residual,
    )
    _check_physical(state, names)
    return state
