"""The glider model family as CasADi SX expressions: the gliding robotic fish of Coleman & Tan
(Eq. 1-3) and vehicles described by their bodies (Leonard & Graver; Fossen's mass matrix).

Specification: ``docs/model.md``. Two departures from the paper's printed Eq. 2, both forced
by its own Eq. 3: the movable mass sits at ``r_p = [rp1, 0, 0]`` (longitudinal), and the extra
``-J w`` term inside the bracket of ``dw/dt`` is left out.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca

from .symbols import INPUT, PAPER, PARAMS, STATE, Configuration

COS_FLOOR = 1e-9
"""|cos(theta)| is floored here in the Euler-rate matrix: finite (flagged at run time) at +/-90 deg."""

SPEED_FLOOR = 1e-12
"""m/s; keeps the side-slip angle and the angle of attack finite, with finite derivatives, at rest."""


def named(vector: ca.SX, names: tuple[str, ...]) -> dict[str, ca.SX]:
    """Split a symbolic vector into a name -> element dictionary."""
    assert vector.numel() == len(names)
    return {name: vector[i] for i, name in enumerate(names)}


def signed_floor(value: ca.SX, floor: float) -> ca.SX:
    """``value`` pushed away from zero to at least ``floor`` in magnitude, keeping its sign."""
    return ca.if_else(ca.fabs(value) < floor, ca.if_else(value < 0, -floor, floor), value)


def rotation_zyx(phi: ca.SX, theta: ca.SX, psi: ca.SX) -> ca.SX:
    """Body-to-inertial rotation ``R = Rz(psi) Ry(theta) Rx(phi)`` (Eq. 2)."""
    cf, sf = ca.cos(phi), ca.sin(phi)
    ct, st = ca.cos(theta), ca.sin(theta)
    cp, sp = ca.cos(psi), ca.sin(psi)
    rz = ca.vertcat(ca.horzcat(cp, -sp, 0), ca.horzcat(sp, cp, 0), ca.horzcat(0, 0, 1))
    ry = ca.vertcat(ca.horzcat(ct, 0, st), ca.horzcat(0, 1, 0), ca.horzcat(-st, 0, ct))
    rx = ca.vertcat(ca.horzcat(1, 0, 0), ca.horzcat(0, cf, -sf), ca.horzcat(0, sf, cf))
    return rz @ ry @ rx


def euler_rate_matrix(phi: ca.SX, theta: ca.SX) -> ca.SX:
    """``R_w`` of Eq. 2, mapping body rates to Euler-angle rates; cos(theta) floored at COS_FLOOR."""
    cf, sf = ca.cos(phi), ca.sin(phi)
    ct = signed_floor(ca.cos(theta), COS_FLOOR)
    tt = ca.sin(theta) / ct
    return ca.vertcat(
        ca.horzcat(1, tt * sf, cf * tt),
        ca.horzcat(0, cf, -sf),
        ca.horzcat(0, sf / ct, cf / ct),
    )


def gravity_in_body(phi: ca.SX, theta: ca.SX) -> ca.SX:
    """``R^T k``: the direction of gravity in the body frame."""
    return ca.vertcat(-ca.sin(theta), ca.sin(phi) * ca.cos(theta), ca.cos(phi) * ca.cos(theta))


def flow_angles(v: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX, tuple[ca.SX, ca.SX, ca.SX, ca.SX]]:
    """Speed V (m/s), angle of attack alpha = atan2(v3, v1), side-slip beta = asin(v2 / V) (rad),
    and (cos alpha, sin alpha, cos beta, sin beta) from the components (no trigonometric calls:
    the generated code runs a few hundred of these per control step)."""
    speed_sq = ca.sumsqr(v)
    speed = ca.sqrt(speed_sq)
    safe_speed = ca.sqrt(speed_sq + SPEED_FLOOR**2)
    plane_sq = v[0] ** 2 + v[2] ** 2
    moving = plane_sq > SPEED_FLOOR**2
    alpha = ca.if_else(moving, ca.atan2(v[2], v[0]), 0)
    plane = ca.sqrt(ca.if_else(moving, plane_sq, 1))
    cos_a, sin_a = ca.if_else(moving, v[0] / plane, 1), ca.if_else(moving, v[2] / plane, 0)
    sin_b = v[1] / safe_speed
    cos_b = ca.sqrt(plane_sq + SPEED_FLOOR**2) / safe_speed
    return speed, alpha, ca.asin(sin_b), (cos_a, sin_a, cos_b, sin_b)


def rotation_body_from_velocity(ca_: ca.SX, sa: ca.SX, cb: ca.SX, sb: ca.SX) -> ca.SX:
    """``R_bv = Ry(-alpha) Rz(beta)`` from the cosines and sines of alpha and beta: velocity
    frame to body frame, so ``v = R_bv [V, 0, 0]``."""
    return ca.vertcat(
        ca.horzcat(ca_ * cb, -ca_ * sb, -sa),
        ca.horzcat(sb, cb, 0),
        ca.horzcat(sa * cb, -sa * sb, ca_),
    )


@dataclass(frozen=True)
class Hydrodynamics:
    """Forces (N) and moments (N m) of the flow, in the velocity frame, and the flow state."""

    speed: ca.SX
    alpha: ca.SX
    beta: ca.SX
    r_bv: ca.SX
    drag: ca.SX
    lift: ca.SX
    side_force: ca.SX
    moments: ca.SX


def hydrodynamics(v: ca.SX, w: ca.SX, delta: ca.SX, p: dict[str, ca.SX]) -> Hydrodynamics:
    """Drag, lift, side force and the three moments of ``model.md`` (tail as a rudder)."""
    speed, alpha, beta, trig = flow_angles(v)
    q = 0.5 * p["rho"] * ca.sumsqr(v) * p["S"]
    drag = q * (p["C_D0"] + p["C_D_a"] * alpha**2 + p["C_D_d"] * delta**2)
    lift = q * (p["C_L0"] + p["C_L_a"] * alpha)
    side = q * (p["C_FS_b"] * beta + p["C_FS_d"] * delta)
    moments = q * ca.vertcat(
        p["C_MR_b"] * beta + p["K_q1"] * w[0],
        p["C_M0"] + p["C_M_a"] * alpha + p["K_q2"] * w[1],
        p["C_MY_b"] * beta + p["K_q3"] * w[2] + p["C_MY_d"] * delta,
    )
    return Hydrodynamics(speed, alpha, beta, rotation_body_from_velocity(*trig), drag, lift, side,
                         moments)


def _paper_dynamics(x: ca.SX, u: ca.SX, p_vec: ca.SX) -> ca.SX:
    """Eq. 2 with the corrections of ``docs/model.md`` (the paper configuration)."""
    s = named(x, STATE)
    m0, rp1, delta = (u[i] for i in range(len(INPUT)))
    p = named(p_vec, PARAMS)
    v = x[6:9]
    w = x[9:12]

    mass = ca.diag(ca.vertcat(p["m1"], p["m2"], p["m3"]))
    inertia = ca.diag(ca.vertcat(p["J1"], p["J2"], p["J3"]))
    gravity = gravity_in_body(s["phi"], s["theta"])
    flow = hydrodynamics(v, w, delta, p)
    r_bv = flow.r_bv
    force = r_bv @ ca.vertcat(-flow.drag, flow.side_force, -flow.lift)
    torque = r_bv @ flow.moments
    r_p = ca.vertcat(rp1, 0, 0)
    r_w = ca.vertcat(0, 0, p["r_w"])

    momentum = mass @ v
    v_dot = ca.solve(mass, ca.cross(momentum, w) + m0 * p["g"] * gravity + force)
    w_dot = ca.solve(
        inertia,
        ca.cross(inertia @ w, w)
        + ca.cross(momentum, v)
        + torque
        + p["m_w"] * p["g"] * ca.cross(r_w, gravity)
        + p["mbar"] * p["g"] * ca.cross(r_p, gravity),
    )
    position_dot = rotation_zyx(s["phi"], s["theta"], s["psi"]) @ v
    euler_dot = euler_rate_matrix(s["phi"], s["theta"]) @ w
    return ca.simplify(ca.vertcat(position_dot, euler_dot, v_dot, w_dot))


def skew(a: ca.SX) -> ca.SX:
    """``S(a)``, with ``S(a) b = a x b``."""
    return ca.vertcat(ca.horzcat(0, -a[2], a[1]), ca.horzcat(a[2], 0, -a[0]),
                      ca.horzcat(-a[1], a[0], 0))


def rotation_x(angle: ca.SX) -> ca.SX:
    """``Rx(angle)``."""
    c, s = ca.cos(angle), ca.sin(angle)
    return ca.vertcat(ca.horzcat(1, 0, 0), ca.horzcat(0, c, -s), ca.horzcat(0, s, c))


def hydrodynamics_dimensional(v: ca.SX, w: ca.SX, p: dict[str, ca.SX]) -> Hydrodynamics:
    """Leonard & Graver's dimensional form: forces and moments are coefficients times V^2."""
    speed, alpha, beta, trig = flow_angles(v)
    v2 = ca.sumsqr(v)
    drag = (p["K_D0"] + p["K_D"] * alpha**2) * v2
    lift = (p["K_L0"] + p["K_a"] * alpha) * v2
    side = p["K_b"] * beta * v2
    moments = v2 * ca.vertcat(p["K_MR"] * beta + p["K_p"] * w[0],
                              p["K_M0"] + p["K_M"] * alpha + p["K_q"] * w[1],
                              p["K_MY"] * beta + p["K_r"] * w[2])
    return Hydrodynamics(speed, alpha, beta, rotation_body_from_velocity(*trig), drag, lift, side,
                         moments)


def movable_mass_position(cfg: Configuration, u: dict[str, ca.SX], p: dict[str, ca.SX]) -> ca.SX:
    """``r_p``: slid along x by rp1 at a fixed (rp2, rp3), or also turned about x by gamma at an
    eccentricity R (roll-steered vehicles)."""
    if cfg.movable == "roll":
        gamma = u["gamma"]
        return ca.vertcat(u["rp1"], -p["R_ecc"] * ca.sin(gamma), p["R_ecc"] * ca.cos(gamma))
    return ca.vertcat(u["rp1"], p["rp2"], p["rp3"])


def mass_matrix(cfg: Configuration, u: dict[str, ca.SX], p: dict[str, ca.SX]) -> tuple[ca.SX, ca.SX]:
    """The generalized mass matrix ``M6 = M_RB + M_A`` about the centre of buoyancy, and the first
    moment of the masses ``sum m_i r_i`` (kg m) whose weight makes the gravity moment.

    Bodies (quasi-static: fixed relative to the hull while the matrix is evaluated): the hull
    ``m_h`` at ``r_h`` with its inertia about its own centre of gravity, the movable mass at
    ``r_p`` (its own inertia turned with gamma), a fixed point mass ``m_w`` at ``r_w`` and the
    variable ballast ``m_b = m0 + rho volume - (m_h + mbar + m_w)`` at the origin (so that m0 is the
    total mass minus the displaced mass). ``M_RB = [[m I, -S(c)], [S(c), J_O]]`` with ``c`` the
    first moment and ``J_O = sum (J_i - m_i S(r_i)^2)`` (parallel axes, Fossen); ``M_A`` holds the
    added masses and inertias and the couplings ``Y_rdot = N_vdot``, ``Z_qdot = M_wdot``.
    """
    r_p = movable_mass_position(cfg, u, p)
    j_p = ca.diag(ca.vertcat(p["J_p1"], p["J_p2"], p["J_p3"]))
    if cfg.movable == "roll":
        turn = rotation_x(u["gamma"])
        j_p = turn @ j_p @ turn.T
    displaced = p["rho"] * p["volume"]
    ballast = u["m0"] + displaced - (p["m_h"] + p["mbar"] + p["m_w"])
    bodies = [
        (p["m_h"], ca.vertcat(p["r_h1"], p["r_h2"], p["r_h3"]),
         ca.diag(ca.vertcat(p["J_h1"], p["J_h2"], p["J_h3"]))),
        (p["mbar"], r_p, j_p),
        (p["m_w"], ca.vertcat(p["r_w1"], p["r_w2"], p["r_w3"]), ca.SX.zeros(3, 3)),
    ]
    total = ballast + sum(m for m, _, _ in bodies)
    first = sum(m * r for m, r, _ in bodies)
    inertia = sum(j - m * skew(r) @ skew(r) for m, r, j in bodies)
    rigid = ca.vertcat(ca.horzcat(total * ca.SX.eye(3), -skew(first)),
                       ca.horzcat(skew(first), inertia))
    added = ca.diag(ca.vertcat(p["X_udot"], p["Y_vdot"], p["Z_wdot"], p["K_pdot"], p["M_qdot"],
                               p["N_rdot"]))
    couplings = ca.SX.zeros(6, 6)
    couplings[1, 5] = couplings[5, 1] = p["Y_rdot"]
    couplings[2, 4] = couplings[4, 2] = p["Z_qdot"]
    return rigid + added + couplings, first


def _body_accelerations(x: ca.SX, u: dict[str, ca.SX], p: dict[str, ca.SX],
                        inertia_u: dict[str, ca.SX], cfg: Configuration) -> ca.SX:
    """``d[v, w]/dt`` of the bodies model (Kirchhoff's equations about the body origin)::

        [P; Pi] = M6 [v; w]
        dP/dt  = P x w + m0 g R^T k + R_bv [-D, F_S, -L]
        dPi/dt = Pi x w + P x v + g (sum m_i r_i) x R^T k + R_bv [M1, M2, M3] + D_w w + D_ww |w| w

    The mass matrix may be evaluated at another input (``inertia_u``: the actuators' current
    position, for a law that must be affine in the command) than the forces.
    """
    v, w = x[6:9], x[9:12]
    m6, _ = mass_matrix(cfg, inertia_u, p)
    _, first = mass_matrix(cfg, u, p)
    gravity = gravity_in_body(x[3], x[4])
    flow = hydrodynamics_dimensional(v, w, p)
    force = flow.r_bv @ ca.vertcat(-flow.drag, flow.side_force, -flow.lift)
    damping = (ca.vertcat(p["D_w1"], p["D_w2"], p["D_w3"]) * w
               + ca.vertcat(p["D_ww1"], p["D_ww2"], p["D_ww3"]) * ca.fabs(w) * w)
    torque = flow.r_bv @ flow.moments + damping
    momentum = m6 @ ca.vertcat(v, w)
    linear, angular = momentum[0:3], momentum[3:6]
    rhs = ca.vertcat(ca.cross(linear, w) + u["m0"] * p["g"] * gravity + force,
                     ca.cross(angular, w) + ca.cross(linear, v) + p["g"] * ca.cross(first, gravity)
                     + torque)
    return ca.solve(m6, rhs)


def dynamics(x: ca.SX, u: ca.SX, p_vec: ca.SX, cfg: Configuration = PAPER,
             inertia_u: ca.SX | None = None) -> ca.SX:
    """``dX/dt = f(X, u)`` of a member of the model family (12-vector).

    ``cfg`` selects the member (``derive/symbols.py``): the paper's gliding robotic fish (Eq. 2 with
    the corrections of ``docs/model.md``: diagonal totals, point masses in the gravity moment,
    coefficient hydrodynamics with the tail), or a vehicle described by its bodies
    (:func:`mass_matrix`, dimensional hydrodynamics). ``inertia_u`` (bodies only) evaluates the
    mass matrix at another input than the forces.
    """
    if cfg.mass == "totals":
        return _paper_dynamics(x, u, p_vec)
    s = named(x, STATE)
    p = named(p_vec, cfg.params)
    inputs = named(u, cfg.inputs)
    accel = _body_accelerations(x, inputs, p, inputs if inertia_u is None else
                                named(inertia_u, cfg.inputs), cfg)
    position_dot = rotation_zyx(s["phi"], s["theta"], s["psi"]) @ x[6:9]
    euler_dot = euler_rate_matrix(s["phi"], s["theta"]) @ x[9:12]
    return ca.vertcat(position_dot, euler_dot, accel)


def input_affine_terms(accel: ca.SX, u: ca.SX, quadratic: int | None = 2) -> tuple[ca.SX, ca.SX]:
    """Eq. 3 by differentiation: ``accel = f0 + G [u_1 .. u_n, u_q^2]``.

    ``accel`` is the 6-vector ``[dv/dt, dw/dt]`` (or any expression of that form, such as the
    zeta-rates of the controller). Returns ``f0`` (its value at u = 0) and ``G``: the first
    derivatives in every input and, for the input ``quadratic`` (the paper's delta; None for none),
    half its second derivative, all at u = 0. For the paper's inputs that is
    ``accel = f0 + G [m0, rp1, delta, delta^2]``. :func:`input_structure_derivatives` shows that
    nothing else depends on u.
    """
    d_u = ca.jacobian(accel, u)
    cols = [d_u[:, j] for j in range(u.numel())]
    if quadratic is not None:
        cols.append(0.5 * ca.jacobian(d_u[:, quadratic], u[quadratic]))
    f0, g0 = ca.substitute([accel, ca.horzcat(*cols)], [u], [ca.DM.zeros(u.shape)])
    return f0, g0


def input_structure_derivatives(accel: ca.SX, u: ca.SX, quadratic: int | None = 2) -> ca.SX:
    """Every derivative that Eq. 3's form says vanishes, stacked.

    For the inputs that enter affinely: the Jacobian in u of their first derivatives (second and
    mixed derivatives); for the ``quadratic`` input: the Jacobian in u of its second derivative
    (third derivative and mixed terms). All are structurally zero exactly when the accelerations
    are affine in the other inputs, quadratic in that one, and free of cross terms (n x 9 for the
    paper's three inputs).
    """
    d_u = ca.jacobian(accel, u)
    linear = [j for j in range(u.numel()) if j != quadratic]
    parts = [ca.reshape(ca.jacobian(ca.vec(d_u[:, linear]), u), accel.numel(),
                        len(linear) * u.numel())]
    if quadratic is not None:
        parts.append(ca.jacobian(ca.jacobian(d_u[:, quadratic], u[quadratic]), u))
    return ca.horzcat(*parts)


def steady_state_from_unknowns(z: ca.SX) -> ca.SX:
    """The 12-state of a steady spiral from its unknowns ``z = [v1, v2, v3, phi, theta, Omega]``.

    In a steady spiral the angular velocity is a turn about the inertial vertical,
    ``w = Omega R^T k``, which makes the roll and pitch rates vanish and the yaw rate equal Omega.
    Position and heading are set to zero (they do not enter the accelerations).
    """
    phi, theta, omega = z[3], z[4], z[5]
    w = omega * gravity_in_body(phi, theta)
    return ca.vertcat(0, 0, 0, phi, theta, 0, z[0:3], w)


def rk4_increment(x: ca.SX, u: ca.SX, p: ca.SX, h: ca.SX, cfg: Configuration = PAPER) -> ca.SX:
    """The change of the state over one classical Runge-Kutta step of length h (s) with the input
    held: ``rk4_step(x) - x``, computed as the weighted stages (never as a difference)."""
    k1 = dynamics(x, u, p, cfg)
    k2 = dynamics(x + 0.5 * h * k1, u, p, cfg)
    k3 = dynamics(x + 0.5 * h * k2, u, p, cfg)
    k4 = dynamics(x + h * k3, u, p, cfg)
    return h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def rk4_step(x: ca.SX, u: ca.SX, p: ca.SX, h: ca.SX, cfg: Configuration = PAPER) -> ca.SX:
    """One classical Runge-Kutta step of length h (s) with the input held constant."""
    return x + rk4_increment(x, u, p, h, cfg)


def pose_derivatives(x: ca.SX, u: ca.SX, p: ca.SX,
                     cfg: Configuration = PAPER) -> tuple[ca.SX, ca.SX, ca.SX]:
    """The pose ``P = [x, y, z, theta]`` and its first two time derivatives along the dynamics.

    The second derivative is d/dt of ``[R v, theta_dot]`` along f(X, u) by differentiation, not by
    differencing samples: this is what the virtual copy hands the controller as its reference.
    """
    xdot = dynamics(x, u, p, cfg)
    pose = ca.vertcat(x[0:3], x[4])
    pose_dot = ca.vertcat(xdot[0:3], xdot[4])
    pose_ddot = ca.jtimes(pose_dot, x, xdot)
    return pose, pose_dot, pose_ddot
