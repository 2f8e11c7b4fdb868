"""Every generated function, declared once (see :mod:`derive.registry`)."""

from __future__ import annotations

import casadi as ca

from . import closed_loop, model, observer, tracking
from .registry import APPENDICES, Arg, Spec, register
from .symbols import GAINS, INPUT, PARAMS, STATE, STEADY

X = Arg("x", len(STATE), doc="state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]")
U = Arg("u", len(INPUT), doc="input [m0 (kg), rp1 (m), delta (rad)]")
P = Arg("p", len(PARAMS), doc="vehicle parameters and actuator limits, in manifest order")

MODEL = "glider_model"


def _dynamics(x, u, p):
    return [model.dynamics(x, u, p)]


def _jacobians(x, u, p):
    f = model.dynamics(x, u, p)
    return [ca.jacobian(f, x), ca.jacobian(f, u)]


def _input_affine(x, u, p):
    accel = model.dynamics(x, u, p)[6:12]
    f0, g = model.input_affine_terms(accel, u)
    return [f0, g, model.input_structure_derivatives(accel, u)]


def _steady_residual(z, u, p):
    x = model.steady_state_from_unknowns(z)
    residual = model.dynamics(x, u, p)[6:12]
    return [residual, ca.jacobian(residual, z), x]


def _rk4(x, u, p, h):
    return [model.rk4_step(x, u, p, h)]


def _pose(x, u, p):
    return list(model.pose_derivatives(x, u, p))


register(Spec("glider_dynamics", MODEL, [X, U, P],
              [Arg("xdot", 12, doc="dX/dt, Eq. 2")], _dynamics,
              doc="Right-hand side of the 6-DOF glider dynamics (Eq. 1-2, corrected)."))
register(Spec("glider_jacobians", MODEL, [X, U, P],
              [Arg("A", 12, 12, doc="df/dX"), Arg("B", 12, 3, doc="df/du")], _jacobians,
              doc="Jacobians of the dynamics by automatic differentiation."))
register(Spec("glider_input_affine", MODEL, [X, U, P],
              [Arg("f0", 6, doc="accelerations at u = 0"),
               Arg("G", 6, 4, doc="coefficients of m0, rp1, delta, delta^2 (Eq. 3)"),
               Arg("vanishing", 6, 9, doc="derivatives Eq. 3 says vanish")], _input_affine,
              doc="Input-affine decomposition of the accelerations, Eq. 3, and its check."))
register(Spec("glider_steady_residual", MODEL,
              [Arg("z", len(STEADY), doc="[v1 v2 v3 (m/s), phi theta (rad), Omega (rad/s)]"), U, P],
              [Arg("r", 6, doc="accelerations of the steady spiral"),
               Arg("J", 6, 6, doc="dr/dz"), Arg("x", 12, doc="the corresponding state")],
              _steady_residual, doc="Residual of a steady spiral (or glide) for Newton's method."))
register(Spec("glider_rk4", MODEL, [X, U, P, Arg("h", 1, doc="step (s)")],
              [Arg("x_next", 12, doc="state after one RK4 step")], _rk4,
              doc="One RK4 step of the plant with the input held."))
register(Spec("glider_pose", MODEL, [X, U, P],
              [Arg("pose", 4, doc="[x y z (m), theta (rad)]"),
               Arg("pose_dot", 4, doc="d pose/dt"), Arg("pose_ddot", 4, doc="d2 pose/dt2")],
              _pose, doc="Pose and its two time derivatives along the dynamics (virtual copy)."))


CONTROL = "glider_control"
PD = Arg("pd", 4, doc="reference pose [x_d y_d z_d (m), theta_d (rad)]")
DPD = Arg("dpd", 4, doc="its first time derivative (m/s, rad/s)")
DDPD = Arg("ddpd", 4, doc="its second time derivative (m/s^2, rad/s^2)")
K = Arg("gains", len(GAINS), doc="backstepping gains, in manifest order")
CONTROLLER_OUTPUTS = [
    Arg("u", 3, doc="saturated input [m0 (kg), rp1 (m), delta (rad)]"),
    Arg("u_raw", 3, doc="unsaturated input"),
    Arg("errors", 5, doc="[rho_e (m), psi_e (rad), z_e (m), theta_e (rad), xi (rad)]"),
    Arg("rates", 5, doc="their time derivatives (psi_e' and xi' with the eps of Eq. 6)"),
    Arg("zeta", 3, doc="[zeta1 (m/s), zeta2 (rad/s), zeta3 (rad/s)]"),
    Arg("lyapunov", 2, doc="[V, V_A]"),
    Arg("F", 3, 5, doc="coefficients f_i1..f_i4 of m0, rp1, delta, delta^2 and f_i5"),
    Arg("flags", len(tracking.FLAGS), doc=", ".join(tracking.FLAGS)),
]


def _tracking(x, pd, dpd, gains, p):
    trk = tracking.tracking(x, pd, dpd, gains, p)
    return [trk.errors, trk.rates, trk.zeta]


def _zeta_rates(x, u, pd, dpd, ddpd, gains, p):
    trk = tracking.tracking(x, pd, dpd, gains, p)
    free_u = ca.SX.sym("u_free", 3)
    r = tracking.zeta_rates(x, free_u, pd, dpd, ddpd, gains, p, trk)
    at_u = ca.substitute([r.exact, r.simplified, r.vanishing], [free_u], [u])
    return [*at_u[:2], r.table_exact, r.table_simplified, at_u[2]]


def _controller(law):
    def build(x, pd, dpd, ddpd, gains, p):
        return list(tracking.controller(x, pd, dpd, ddpd, gains, p, law).values())
    return build


register(Spec("glider_tracking", CONTROL, [X, PD, DPD, K, P],
              [CONTROLLER_OUTPUTS[2], CONTROLLER_OUTPUTS[3], CONTROLLER_OUTPUTS[4]], _tracking,
              doc="Tracking errors (Eq. 4-6), hybrid error xi (Eq. 5) and zeta (Sec. III.A)."))
register(Spec("glider_zeta_rates", CONTROL, [X, U, PD, DPD, DDPD, K, P],
              [Arg("zeta_dot", 3, doc="d zeta/dt along the dynamics at input u"),
               Arg("zeta_dot_simplified", 3, doc="the same with d2eta/dt2 dropped in row 2"),
               Arg("F", 3, 5, doc="f_ij table of zeta_dot"),
               Arg("F_simplified", 3, 5, doc="f_ij table of zeta_dot_simplified"),
               Arg("vanishing", 3, 9, doc="derivatives the affine-quadratic form says vanish")],
              _zeta_rates, doc="Time derivatives of the zeta-chain and their coefficients."))
register(Spec("glider_controller", CONTROL, [X, PD, DPD, DDPD, K, P], CONTROLLER_OUTPUTS,
              _controller("simplified"), doc="Backstepping controller, simplified law (Eq. 7)."))
register(Spec("glider_controller_exact", CONTROL, [X, PD, DPD, DDPD, K, P], CONTROLLER_OUTPUTS,
              _controller("exact"), doc="Backstepping controller keeping every term."))

OBSERVER = "glider_observer"
ZH = Arg("z_hat", 6, doc="observer state [p_hat (m), v_hat (m/s)]")
Y = Arg("y", len(observer.MEASUREMENT), doc="measurement [x y z (m), phi theta psi (rad), w (rad/s)]")
OG = Arg("obs_gains", len(observer.OBSERVER_GAINS),
         doc="[lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]")

register(Spec("glider_observer_rhs", OBSERVER, [ZH, Y, U, P, OG],
              [Arg("z_hat_dot", 6, doc="d z_hat/dt")],
              lambda z, y, u, p, g: [observer.observer_rhs(z, y, u, p, g)],
              doc="Sliding mode velocity observer, continuous time."))
register(Spec("glider_observer_step", OBSERVER, [ZH, Y, U, P, OG, Arg("h", 1, doc="step (s)")],
              [Arg("z_hat_next", 6, doc="observer state after one RK4 step")],
              lambda z, y, u, p, g, h: [observer.observer_step(z, y, u, p, g, h)],
              doc="One RK4 step of the observer with measurement and input held."))
register(Spec("glider_observer_design", OBSERVER, [X, U, P],
              [Arg("M", 3, 3, doc="R A_vv R^T + R' R^T (1/s)")],
              lambda x, u, p: [observer.velocity_error_matrix(x, u, p)],
              doc="Matrix of the observer's velocity-error dynamics (design rule)."))

CLOSED_LOOP = "glider_closed_loop"
STEP_INPUTS = [
    Arg("s", closed_loop.N_STATE, doc="step state [x (12), x_copy (12), pid (7), z_hat (6)]"),
    Arg("u_copy", 3, doc="the virtual copy's input this step"),
    Arg("noise", len(observer.MEASUREMENT), doc="measurement noise this step (observer variants)"),
    Arg("p_plant", len(PARAMS), doc="the plant's parameters (may differ from p: mismatch)"),
    P, K,
    Arg("pid_gains", len(closed_loop.PID_GAINS), doc="kp, ki, kd of z_e, xi, psi_e"),
    OG, Arg("dt", 1, doc="control period (s)"),
]


def _step(variant):
    def build(*args):
        return list(closed_loop.closed_loop_step(variant, *args))
    return build


for _variant in closed_loop.VARIANTS:
    register(Spec(f"glider_step_{_variant}", CLOSED_LOOP, STEP_INPUTS,
                  [Arg("s_next", closed_loop.N_STATE, doc="step state after the period"),
                   Arg("out", closed_loop.N_OUT, doc="record of the step (see OUT_LAYOUT)")],
                  _step(_variant), doc=f"One closed-loop control period, {_variant}."))


def _rollout_appendix(functions: dict[str, ca.Function]) -> str:
    steps = sorted(n for n in functions if n.startswith("glider_step_"))
    return closed_loop.rollout_source(
        steps, {n: (int(functions[n].sz_arg()), int(functions[n].sz_res())) for n in steps})


APPENDICES[CLOSED_LOOP] = _rollout_appendix
