"""Tracking errors, hybrid error, zeta-chain and the backstepping laws (Sections II.B-III).

Conventions (``docs/model.md``, "Tracking"; ``docs/derivation.md`` maps equations to code):

- The planar error points from the robot to its target: ``e = (x_d - x, y_d - y)``,
  ``rho_e = |e|``, ``eta = atan2(e_y, e_x)``, ``psi_e = wrap(psi - eta)`` (Eq. 4, Fig. 2).
- Within ``eps`` of the target, ``psi_e`` uses the direction from a point ``l`` behind the robot:
  ``a = e + l [cos psi, sin psi]``.
- ``d eta/dt`` is Eq. 6 with ``eps`` added to the radius in the denominator.
- Hybrid error (Eq. 5, sign for the robot-to-target vector): ``xi = theta_e + c f1(theta) f2(e, psi_e)``
  with the default ``f1 = tanh``, ``f2 = tanh(rho_e cos psi_e)``.
- ``zeta = [dz_e/dt + k_z z_e, dpsi_e/dt + k_psi psi_e, dxi/dt + k_xi xi]``; their time derivatives
  along the dynamics are affine in m0, rp1 and quadratic in delta, and the coefficients ``f_ij``
  come from automatic differentiation (never by hand).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import casadi as ca

from .model import (
    dynamics,
    euler_rate_matrix,
    input_affine_terms,
    input_structure_derivatives,
    named,
    rotation_zyx,
    signed_floor,
)
from .symbols import GAINS, PARAMS, Configuration

RADIUS_FLOOR = 1e-9
"""m; the planar error's norm is ``sqrt(|e|^2 + RADIUS_FLOOR^2)`` so its derivatives stay finite."""

DENOMINATOR_FLOOR = 1e-6
"""Coefficients f11, f23, f32 (and the 2x2 determinant) smaller than this are floored and flagged."""

COS_FLAG = 1e-3
"""|cos(theta)| below this flags the pitch singularity of the Euler rates."""



def wrap(angle: ca.SX) -> ca.SX:
    """Angle wrapped to (-pi, pi]."""
    return ca.atan2(ca.sin(angle), ca.cos(angle))


def planar_norm(e: ca.SX) -> ca.SX:
    """``|e|`` with a floor of RADIUS_FLOOR so that its derivatives exist at the target."""
    return ca.sqrt(ca.sumsqr(e) + RADIUS_FLOOR**2)


@dataclass(frozen=True)
class HybridShape:
    """The pluggable part of Eq. 5: ``xi = theta_e + sign * c * f1(theta) * f2(e, psi_e)``.

    ``f1(0) = 0`` and ``f2(0, psi_e) = 0`` are required; :meth:`check` verifies them (at
    psi_e in [-pi, pi]) and :func:`tracking` refuses a shape that fails. The default is the
    paper's ``tanh(theta) tanh(rho_e cos psi_e)`` with the sign that fits the robot-to-target
    error vector.
    """

    f1: Callable[[ca.SX], ca.SX] = ca.tanh
    f2: Callable[[ca.SX, ca.SX], ca.SX] = staticmethod(
        lambda e, psi_e: ca.tanh(planar_norm(e) * ca.cos(psi_e)))
    sign: float = 1.0

    def check(self, tol: float = 1e-8) -> None:
        """Raise ``ValueError`` unless ``f1(0) = 0`` and ``f2(0, psi_e) = 0`` (Eq. 5's conditions)."""
        theta, psi_e = ca.SX.sym("theta"), ca.SX.sym("psi_e")
        f1 = ca.Function("f1", [theta], [self.f1(theta)])
        f2 = ca.Function("f2", [psi_e], [self.f2(ca.SX.zeros(2), psi_e)])
        if abs(float(f1(0.0))) > tol:
            raise ValueError(f"hybrid-error shape: f1(0) = {float(f1(0.0))!r}, must be 0")
        for value in (-3.14159, -2.0, -1.0, -0.3, 0.0, 0.3, 1.0, 2.0, 3.14159):
            if abs(float(f2(value))) > tol:
                raise ValueError(f"hybrid-error shape: f2(0, {value}) = {float(f2(value))!r}, "
                                 "must be 0")


@dataclass(frozen=True)
class Tracking:
    """Every tracking quantity as an expression of (x, p_d, dp_d) and the gains."""

    errors: ca.SX   # [rho_e, psi_e, z_e, theta_e, xi]
    rates: ca.SX    # [rho_e', psi_e' (Eq. 6 with eps), z_e', theta_e', xi']
    zeta: ca.SX     # [zeta1, zeta2, zeta3]
    yaw_rate: ca.SX  # psi' from the Euler rates
    near_target: ca.SX


def tracking(x: ca.SX, pd: ca.SX, dpd: ca.SX, gains: ca.SX, p_vec: ca.SX,
             shape: HybridShape = HybridShape(), smooth: ca.SX | None = None,
             depth_scale: ca.SX | None = None, along: ca.SX | None = None) -> Tracking:
    """Eq. 4-6 and the hybrid error, their rates, and the zeta-chain of Section III.A.

    ``smooth`` (0 or 1, for the robust law) blends the paper's look-behind switch at ``eps`` with
    a smooth weight ``1 / (1 + (rho_e / eps)^4)``, so that ``psi_e`` and its rate are continuous
    through ``rho_e = eps``; ``None`` is the paper's switch.

    ``along`` (0 or 1, for the robust law; ``None``: the paper's) blends the default shape's
    ``tanh(rho_e cos psi_e)`` with ``tanh(e . h)`` (h the heading): the same away from the
    look-behind, and smooth through ``e = 0``, where ``rho_e`` has a cone.

    ``depth_scale`` (m, for the robust law; 0 or ``None``: off) weighs the planar term of the
    hybrid error by ``1 / (1 + (z_e / depth_scale)^2)``: depth before planar position. With depth
    off by more than about ``depth_scale`` the law stops flattening (or steepening) the glide to
    catch the target, which costs sink rate that the buoyancy may not have to spare.
    """
    shape.check()
    k = named(gains, GAINS)
    s = x[5]  # psi
    velocity = rotation_zyx(x[3], x[4], x[5]) @ x[6:9]
    euler_dot = euler_rate_matrix(x[3], x[4]) @ x[9:12]
    yaw_rate = euler_dot[2]

    e = ca.vertcat(pd[0] - x[0], pd[1] - x[1])
    e_dot = ca.vertcat(dpd[0] - velocity[0], dpd[1] - velocity[1])
    rho_e = planar_norm(e)
    near = rho_e < k["eps"]
    heading = ca.vertcat(ca.cos(s), ca.sin(s))
    heading_dot = yaw_rate * ca.vertcat(-ca.sin(s), ca.cos(s))
    if smooth is None:
        a = ca.if_else(near, e + k["l"] * heading, e)
        a_dot = ca.if_else(near, e_dot + k["l"] * heading_dot, e_dot)
    else:
        r = rho_e / k["eps"]
        r_dot = ca.dot(e, e_dot) / rho_e / k["eps"]
        weight = smooth / (1 + r**4) + (1 - smooth) * ca.if_else(near, 1, 0)
        weight_dot = smooth * (-4 * r**3 / (1 + r**4) ** 2) * r_dot
        a = e + k["l"] * weight * heading
        a_dot = e_dot + k["l"] * (weight * heading_dot + weight_dot * heading)
    eta = ca.atan2(a[1], a[0])
    eta_dot = (ca.cos(eta) * a_dot[1] - ca.sin(eta) * a_dot[0]) / (planar_norm(a) + k["eps"])
    psi_e = wrap(s - eta)
    psi_e_dot = yaw_rate - eta_dot
    rho_e_dot = ca.dot(e, e_dot) / rho_e

    z_e, z_e_dot = x[2] - pd[2], velocity[2] - dpd[2]
    theta_e, theta_e_dot = x[4] - pd[3], euler_dot[1] - dpd[3]

    # xi as a function of its arguments; its rate by the chain rule, through automatic differentiation.
    th, th_d, e_s, psi_s, z_s, h_s = (ca.SX.sym("theta"), ca.SX.sym("theta_d"), ca.SX.sym("e", 2),
                                      ca.SX.sym("psi_e"), ca.SX.sym("z_e"), ca.SX.sym("psi"))
    args = ca.vertcat(th, th_d, e_s, psi_s, z_s, h_s)
    planar_weight = 1
    if depth_scale is not None:
        scale = ca.if_else(depth_scale > 0, depth_scale, 1)
        planar_weight = ca.if_else(depth_scale > 0, 1 / (1 + (z_s / scale) ** 2), 1)
    planar = shape.f2(e_s, psi_s)
    if along is not None:
        if shape != HybridShape():
            raise ValueError("the along-track planar term replaces the default shape's rho_e cos psi_e")
        # the signed along-track error e . h: the paper's rho_e cos psi_e away from the look-behind
        # (a = e), smooth through the target where |e| has a cone
        planar = along * ca.tanh(e_s[0] * ca.cos(h_s) + e_s[1] * ca.sin(h_s)) + (1 - along) * planar
    xi_of = (th - th_d) + shape.sign * k["c"] * planar_weight * shape.f1(th) * planar
    grad_of = ca.jacobian(xi_of, args)
    xi, grad = ca.substitute([xi_of, grad_of], [args], [ca.vertcat(x[4], pd[3], e, psi_e, z_e, s)])
    xi_dot = grad @ ca.vertcat(euler_dot[1], dpd[3], e_dot, psi_e_dot, z_e_dot, yaw_rate)

    zeta = ca.vertcat(z_e_dot + k["k_z"] * z_e, psi_e_dot + k["k_psi"] * psi_e,
                      xi_dot + k["k_xi"] * xi)
    return Tracking(
        errors=ca.vertcat(rho_e, psi_e, z_e, theta_e, xi),
        rates=ca.vertcat(rho_e_dot, psi_e_dot, z_e_dot, theta_e_dot, xi_dot),
        zeta=zeta, yaw_rate=yaw_rate, near_target=near,
    )


def time_derivative(q: ca.SX, x: ca.SX, pd: ca.SX, dpd: ca.SX, xdot: ca.SX, ddpd: ca.SX) -> ca.SX:
    """``dq/dt = dq/dX f(X, u) + dq/dP_d dP_d/dt + dq/d(dP_d/dt) d2P_d/dt2`` (forward-mode AD)."""
    return ca.jtimes(q, ca.vertcat(x, pd, dpd), ca.vertcat(xdot, dpd, ddpd))


@dataclass(frozen=True)
class ZetaRates:
    """``dzeta/dt`` as expressions in u, and the coefficient table ``F = [f_i1 .. f_i4, f_i5]``."""

    exact: ca.SX        # (3,) the true time derivative of zeta along the dynamics
    simplified: ca.SX   # (3,) row 2 without the d2eta/dt2 terms (the paper's assumption)
    table_exact: ca.SX  # (3, 5)
    table_simplified: ca.SX
    vanishing: ca.SX    # (3, 9): derivatives that the affine-quadratic form says are zero


def zeta_rates(x: ca.SX, u: ca.SX, pd: ca.SX, dpd: ca.SX, ddpd: ca.SX, gains: ca.SX, p: ca.SX,
               trk: Tracking) -> ZetaRates:
    """The zeta-chain's time derivatives and their coefficients f_ij (Section III.A) by AD.

    ``f_ij = d(dzeta_i/dt)/du_j`` (j = 1, 2, 3 at u = 0, and f_i4 = half the second derivative in
    delta), ``f_i5`` = dzeta_i/dt at u = 0, with ``u4 = delta^2``. The simplified row 2 keeps
    ``d2psi/dt2 + k_psi dpsi_e/dt``: the rate of the Eq. 6 term ``deta/dt`` is dropped.
    """
    k = named(gains, GAINS)
    xdot = dynamics(x, u, p)
    exact = time_derivative(trk.zeta, x, pd, dpd, xdot, ddpd)
    row2 = time_derivative(trk.yaw_rate, x, pd, dpd, xdot, ddpd) + k["k_psi"] * trk.rates[1]
    simplified = ca.vertcat(exact[0], row2, exact[2])
    tables = []
    for expr in (exact, simplified):
        f0, g = input_affine_terms(expr, u)
        tables.append(ca.horzcat(g, f0))
    return ZetaRates(exact, simplified, tables[0], tables[1], input_structure_derivatives(exact, u))


def safe_divide(num: ca.SX, den: ca.SX) -> tuple[ca.SX, ca.SX]:
    """``num / den`` with ``|den|`` floored at DENOMINATOR_FLOOR, and whether it was floored."""
    return num / signed_floor(den, DENOMINATOR_FLOOR), ca.fabs(den) < DENOMINATOR_FLOOR


def simplified_law(table: ca.SX, gamma: ca.SX) -> tuple[ca.SX, ca.SX]:
    """Eq. 7: ``u3 = G2/f23``, then u1 from row 1, then u2 from row 3 (phi = 0, d2eta/dt2 = 0).

    Returns the unsaturated input and whether a denominator (f23, f11, f32) was floored.
    """
    f = table
    u3, s23 = safe_divide(gamma[1], f[1, 2])
    u1, s11 = safe_divide(gamma[0] - f[0, 2] * u3 - f[0, 3] * u3**2, f[0, 0])
    u2, s32 = safe_divide(gamma[2] - f[2, 0] * u1 - f[2, 2] * u3 - f[2, 3] * u3**2, f[2, 1])
    return ca.vertcat(u1, u2, u3), s23 + s11 + s32 > 0


def exact_law(table: ca.SX, gamma: ca.SX, u3_guess: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
    """Every term kept: rows 1 and 3 give u1, u2 as quadratics in u3; row 2 is a quadratic in u3.

    The root nearest ``u3_guess`` (the simplified law's) is taken; without a real root, the
    quadratic's vertex (the least-squares choice) is used and flagged. Returns the unsaturated
    input, a singular-denominator flag and the no-real-root flag.
    """
    f = table
    det = f[0, 0] * f[2, 1] - f[0, 1] * f[2, 0]
    det_safe = signed_floor(det, DENOMINATOR_FLOOR)
    singular = ca.fabs(det) < DENOMINATOR_FLOOR

    def solve_rows13(r1: ca.SX, r3: ca.SX) -> tuple[ca.SX, ca.SX]:
        return (f[2, 1] * r1 - f[0, 1] * r3) / det_safe, (f[0, 0] * r3 - f[2, 0] * r1) / det_safe

    # rows 1, 3: [u1, u2] = c0 + c1 u3 + c2 u3^2, one solve per power of u3
    c0 = solve_rows13(gamma[0], gamma[2])
    c1 = solve_rows13(-f[0, 2], -f[2, 2])
    c2 = solve_rows13(-f[0, 3], -f[2, 3])
    qa = f[1, 0] * c2[0] + f[1, 1] * c2[1] + f[1, 3]
    qb = f[1, 0] * c1[0] + f[1, 1] * c1[1] + f[1, 2]
    qc = f[1, 0] * c0[0] + f[1, 1] * c0[1] - gamma[1]
    u3, floored, no_root = nearest_root(qa, qb, qc, u3_guess)
    u1 = c0[0] + c1[0] * u3 + c2[0] * u3**2
    u2 = c0[1] + c1[1] * u3 + c2[1] * u3**2
    return ca.vertcat(u1, u2, u3), singular + floored > 0, no_root


def nearest_root(qa: ca.SX, qb: ca.SX, qc: ca.SX, guess: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
    """The root of ``qa u^2 + qb u + qc = 0`` nearest ``guess`` (the cancellation-free pair of
    roots); the linear root if ``|qa|`` is below DENOMINATOR_FLOOR; the vertex (the least-squares
    choice) without a real root. Returns the root, whether a denominator was floored and whether
    there was no real root (with ``qa`` not negligible)."""
    disc = qb**2 - 4 * qa * qc
    no_root = disc < 0
    q = -0.5 * (qb + ca.if_else(qb < 0, -1, 1) * ca.sqrt(ca.fmax(disc, 0)))
    root_far, _ = safe_divide(q, qa)
    root_near, s_q = safe_divide(qc, q)
    pick = ca.if_else(ca.fabs(root_far - guess) < ca.fabs(root_near - guess), root_far, root_near)
    vertex, _ = safe_divide(-qb, 2 * qa)
    linear, s_b = safe_divide(-qc, qb)
    tiny_a = ca.fabs(qa) < DENOMINATOR_FLOOR
    root = ca.if_else(tiny_a, linear, ca.if_else(no_root, vertex, pick))
    return root, ca.if_else(tiny_a, s_b, s_q), ca.logic_and(no_root, ca.logic_not(tiny_a))


def lyapunov(errors: ca.SX, zeta: ca.SX) -> ca.SX:
    """``[V, V_A]``: ``V = (xi^2 + z_e^2 + psi_e^2) / 2`` and ``V_A = V + |zeta|^2 / 2`` (Sec. III.A)."""
    v = 0.5 * (errors[4] ** 2 + errors[2] ** 2 + errors[1] ** 2)
    return ca.vertcat(v, v + 0.5 * ca.sumsqr(zeta))


def all_finite(*exprs: ca.SX) -> ca.SX:
    """1 when every entry of every expression is finite (``|e| < inf`` is false for NaN and inf)."""
    entries = [e for expr in exprs for e in ca.vertsplit(ca.vec(expr))]
    return ca.logic_all(ca.vertcat(*[ca.fabs(e) < ca.inf for e in entries]))


def safe_input(p_vec: ca.SX) -> ca.SX:
    """The input a law gives when its command is not finite: neutral trim (m0 = 0, rp1 = 0,
    delta = 0: neither sinking nor rising, no pitch or turn command), within the limits (which
    contain 0 by the vehicle file's validation)."""
    lower, upper = limits(p_vec)
    return ca.fmin(ca.fmax(ca.DM.zeros(3), lower), upper)


def guarded(u: ca.SX, finite: ca.SX, p_vec: ca.SX) -> ca.SX:
    """``u`` if ``finite``, else :func:`safe_input`: no non-finite command ever becomes a
    saturated full dive."""
    return ca.if_else(finite, u, safe_input(p_vec))


def limits(p_vec: ca.SX) -> tuple[ca.SX, ca.SX]:
    """The actuator limits ``(lower, upper)`` of [m0, rp1, delta] from the parameter vector."""
    p = named(p_vec, PARAMS)
    return (ca.vertcat(p["m0_min"], p["rp1_min"], p["delta_min"]),
            ca.vertcat(p["m0_max"], p["rp1_max"], p["delta_max"]))


def controller(x: ca.SX, pd: ca.SX, dpd: ca.SX, ddpd: ca.SX, gains: ca.SX, p_vec: ca.SX,
               law: str, shape: HybridShape = HybridShape()) -> dict[str, ca.SX]:
    """The backstepping controller: errors, zeta, Lyapunov values, f_ij table, inputs and flags."""
    if law not in ("simplified", "exact"):
        raise ValueError(f"law must be 'simplified' or 'exact', got {law!r}")
    k = named(gains, GAINS)
    trk = tracking(x, pd, dpd, gains, p_vec, shape)
    u = ca.SX.sym("u", 3)
    rates = zeta_rates(x, u, pd, dpd, ddpd, gains, p_vec, trk)
    k_second = ca.vertcat(k["k1"], k["k2"], k["k3"])
    gamma_s = -rates.table_simplified[:, 4] - k_second * trk.zeta
    u_simple, singular = simplified_law(rates.table_simplified, gamma_s)
    if law == "simplified":
        table, u_raw, no_root = rates.table_simplified, u_simple, ca.SX(0)
    else:
        gamma = -rates.table_exact[:, 4] - k_second * trk.zeta
        u_raw, singular, no_root = exact_law(rates.table_exact, gamma, u_simple[2])
        table = rates.table_exact
    lower, upper = limits(p_vec)
    err = trk.errors
    finite = all_finite(u_raw, table, trk.zeta, err)
    u_sat = guarded(ca.fmin(ca.fmax(u_raw, lower), upper), finite, p_vec)
    flags = ca.vertcat(
        ca.fabs(u_sat - u_raw) > 0,
        singular,
        ca.fabs(ca.cos(x[4])) < COS_FLAG,
        no_root,
        trk.near_target,
        ca.logic_not(finite),
    )
    return {
        "u": u_sat, "u_raw": u_raw, "errors": err, "rates": trk.rates, "zeta": trk.zeta,
        "lyapunov": lyapunov(err, trk.zeta), "F": table, "flags": flags,
    }


def vertical_controller(x: ca.SX, u_now: ca.SX, pd: ca.SX, dpd: ca.SX, ddpd: ca.SX, gains: ca.SX,
                        p_vec: ca.SX, cfg: Configuration) -> dict[str, ca.SX]:
    """The vertical-plane law for a vehicle without a steering input (inputs m0, rp1): rows 1
    and 3 of the zeta-chain.

    The hybrid error uses the signed along-track error ``e . h`` (``h`` the heading), which equals
    the paper's ``rho_e cos(psi_e)`` away from the target and stays signed and smooth through it:
    ``xi = theta_e + c tanh(theta) tanh(e . h)``. ``zeta1 = z_e' + k_z z_e``,
    ``zeta3 = xi' + k_xi xi``; their rates along the dynamics are affine in (m0, rp1) when the mass
    matrix is taken at the actuators' current position ``u_now`` (the movable and ballast masses
    move little in one period); the 2x2 coefficients come from automatic differentiation, and
    ``[zeta1', zeta3'] = -[k1 zeta1, k3 zeta3]`` is solved for (m0, rp1).
    """
    k = named(gains, GAINS)
    u = ca.SX.sym("u", len(cfg.inputs))
    heading = ca.vertcat(ca.cos(x[5]), ca.sin(x[5]))
    e = ca.vertcat(pd[0] - x[0], pd[1] - x[1])
    z_e, theta_e = x[2] - pd[2], x[4] - pd[3]
    xi = theta_e + k["c"] * ca.tanh(x[4]) * ca.tanh(ca.dot(e, heading))
    first = ca.vertcat(z_e, xi)
    xdot_kinematic = dynamics(x, u_now, p_vec, cfg)  # first rates depend on the kinematics only
    rates = time_derivative(first, x, pd, dpd, xdot_kinematic, ddpd)
    zeta = rates + ca.vertcat(k["k_z"], k["k_xi"]) * first
    xdot = dynamics(x, u, p_vec, cfg, inertia_u=u_now)
    zeta_dot = time_derivative(zeta, x, pd, dpd, xdot, ddpd)
    f0, g = input_affine_terms(zeta_dot, u, quadratic=None)
    gamma = -f0 - ca.vertcat(k["k1"], k["k3"]) * zeta
    det = g[0, 0] * g[1, 1] - g[0, 1] * g[1, 0]
    det_safe = signed_floor(det, DENOMINATOR_FLOOR)
    u_raw = ca.vertcat(g[1, 1] * gamma[0] - g[0, 1] * gamma[1],
                       g[0, 0] * gamma[1] - g[1, 0] * gamma[0]) / det_safe
    p = named(p_vec, cfg.params)
    lower = ca.vertcat(*(p[f"{n}_min"] for n in cfg.inputs))
    upper = ca.vertcat(*(p[f"{n}_max"] for n in cfg.inputs))
    table = ca.horzcat(g, f0)
    finite = all_finite(u_raw, table, zeta, first)
    safe = ca.fmin(ca.fmax(ca.DM.zeros(len(cfg.inputs)), lower), upper)
    u_sat = ca.if_else(finite, ca.fmin(ca.fmax(u_raw, lower), upper), safe)
    eta = ca.atan2(e[1], e[0])
    errors = ca.vertcat(planar_norm(e), wrap(x[5] - eta), z_e, theta_e, xi)
    zeta3 = ca.vertcat(zeta[0], 0, zeta[1])
    saturated = ca.fabs(u_sat - u_raw) > 0
    flags = ca.vertcat(saturated[0], saturated[1], 0, ca.fabs(det) < DENOMINATOR_FLOOR,
                       ca.fabs(ca.cos(x[4])) < COS_FLAG, 0, 0, ca.logic_not(finite))
    return {"u": u_sat, "u_raw": u_raw, "errors": errors, "zeta": zeta3,
            "lyapunov": lyapunov(errors, zeta3), "F": table, "flags": flags,
            "vanishing": input_structure_derivatives(zeta_dot, u, quadratic=None)}
