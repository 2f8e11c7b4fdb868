"""Every generated function, declared once (see :mod:`derive.registry`)."""

from __future__ import annotations

import casadi as ca

from . import closed_loop, field, mission, model, observer, pid, robust, tracking
from .registry import APPENDICES, Arg, Spec, register
from .symbols import CONFIGURATIONS, GLIDE, PAPER, Configuration

X = Arg("x", kind="state", doc="state [x y z (m), phi theta psi (rad), v (m/s), w (rad/s)]")
U = Arg("u", kind="input", doc="input [m0 (kg), rp1 (m), delta (rad)]")
P = Arg("p", kind="params", doc="vehicle parameters and actuator limits, in manifest order")
H = Arg("h", 1, doc="step (s)")

POSE_OUTPUTS = [Arg("pose", kind="pose", doc="[x y z (m), theta (rad)]"),
                Arg("pose_dot", kind="pose", doc="d pose/dt (m/s, rad/s)"),
                Arg("pose_ddot", kind="pose", doc="d2 pose/dt2 (m/s^2, rad/s^2)")]


def _model_functions(cfg: Configuration) -> None:
    """Dynamics, Jacobians, Eq. 3 (where the inputs enter affinely), the steady-spiral residual,
    RK4 and the pose derivatives of one member of the model family."""
    unit = "glider_model" if cfg is PAPER else f"glider_model_{cfg.name}"
    what = "the gliding robotic fish" if cfg is PAPER else f"the {cfg.name} configuration"
    u = Arg("u", kind=cfg.input_kind, doc="input [" + ", ".join(cfg.inputs) + "] (kg, m, rad)")
    p = Arg("p", kind=cfg.params_kind, doc=f"{cfg.name} vehicle parameters and limits, in manifest order")
    quadratic = cfg.inputs.index("delta") if "delta" in cfg.inputs else None

    def dyn(x, u, p):
        return [model.dynamics(x, u, p, cfg)]

    def jac(x, u, p):
        f = model.dynamics(x, u, p, cfg)
        return [ca.jacobian(f, x), ca.jacobian(f, u)]

    def affine(x, u, p):
        accel = model.dynamics(x, u, p, cfg)[6:12]
        f0, g = model.input_affine_terms(accel, u, quadratic)
        return [f0, g, model.input_structure_derivatives(accel, u, quadratic)]

    def steady(z, u, p):
        x = model.steady_state_from_unknowns(z)
        residual = model.dynamics(x, u, p, cfg)[6:12]
        return [residual, ca.jacobian(residual, z), x]

    n_u = len(cfg.inputs)
    register(Spec(cfg.function("dynamics"), unit, [X, u, p],
                  [Arg("xdot", kind="state", doc="dX/dt (state units per s)")], dyn,
                  doc=f"Right-hand side of the 6-DOF dynamics of {what} (docs/model.md)."))
    register(Spec(cfg.function("jacobians"), unit, [X, u, p],
                  [Arg("A", 12, 12, doc="df/dX"), Arg("B", 12, n_u, doc="df/du")], jac,
                  doc=f"Jacobians of the dynamics of {what} by automatic differentiation."))
    if cfg.movable != "roll":  # a roll angle enters through sin and cos: no Eq. 3 form
        n_g = n_u + (quadratic is not None)
        n_v = (n_u - (quadratic is not None)) * n_u + (n_u if quadratic is not None else 0)
        register(Spec(cfg.function("input_affine"), unit, [X, u, p],
                      [Arg("f0", 6, doc="accelerations at u = 0 (m/s^2, rad/s^2)"),
                       Arg("G", 6, n_g, doc="coefficients of the inputs (and delta^2), Eq. 3"),
                       Arg("vanishing", 6, n_v, doc="derivatives Eq. 3's form says vanish")],
                      affine, doc=f"Input-affine decomposition of the accelerations of {what}, "
                                  "Eq. 3, and its check."))
    register(Spec(cfg.function("steady_residual"), unit,
                  [Arg("z", kind="steady", doc="[v1 v2 v3 (m/s), phi theta (rad), Omega (rad/s)]"),
                   u, p],
                  [Arg("r", 6, doc="accelerations of the steady spiral (m/s^2, rad/s^2)"),
                   Arg("J", 6, 6, doc="dr/dz"), X.renamed("x", "the corresponding state")],
                  steady, doc=f"Residual of a steady spiral (or glide) of {what} for Newton's "
                              "method."))
    register(Spec(cfg.function("rk4"), unit, [X, u, p, H],
                  [X.renamed("x_next", "state after one RK4 step")],
                  lambda x, u, p, h: [model.rk4_step(x, u, p, h, cfg)],
                  doc=f"One RK4 step of {what} with the input held."))
    register(Spec(cfg.function("pose"), unit, [X, u, p], POSE_OUTPUTS,
                  lambda x, u, p: list(model.pose_derivatives(x, u, p, cfg)),
                  doc=f"Pose and its two time derivatives along the dynamics of {what} (the "
                      "virtual copy's reference)."))


for _cfg in CONFIGURATIONS.values():
    _model_functions(_cfg)


CONTROL = "glider_control"
PD = Arg("pd", kind="pose", doc="reference pose [x_d y_d z_d (m), theta_d (rad)]")
DPD = Arg("dpd", kind="pose", doc="its first time derivative (m/s, rad/s)")
DDPD = Arg("ddpd", kind="pose", doc="its second time derivative (m/s^2, rad/s^2)")
K = Arg("gains", kind="gains", doc="backstepping gains, in manifest order")
ERRORS = Arg("errors", kind="errors", doc="[rho_e (m), psi_e (rad), z_e (m), theta_e (rad), xi (rad)]")
RATES = Arg("rates", kind="rates", doc="their time derivatives (psi_e' and xi' with the eps of Eq. 6)")
ZETA = Arg("zeta", kind="zeta", doc="[zeta1 (m/s), zeta2 (rad/s), zeta3 (rad/s)]")
LYAP = Arg("lyapunov", kind="lyapunov", doc="[V, V_A]")
FLAGS = Arg("flags", kind="flags", doc="diagnostics, 1 raised (see the manifest's flags vector)")
U_SAT = U.renamed("u", "saturated input [m0 (kg), rp1 (m), delta (rad)]")
U_RAW = U.renamed("u_raw", "unsaturated input")
CONTROLLER_OUTPUTS = [U_SAT, U_RAW, ERRORS, RATES, ZETA, LYAP,
                      Arg("F", 3, 5, doc="coefficients f_i1..f_i4 of m0, rp1, delta, delta^2 and f_i5"),
                      FLAGS]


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


def _pid(x, pd, dpd, state, gains, pid_gains, p, dt):
    out = pid.pid_controller(x, pd, dpd, state, gains, pid_gains, p, dt)
    return [out[a] for a in ("u", "u_raw", "errors", "zeta", "lyapunov", "flags", "pid_state")]


register(Spec("glider_tracking", CONTROL, [X, PD, DPD, K, P], [ERRORS, RATES, ZETA], _tracking,
              doc="Tracking errors (Eq. 4, 6), hybrid error xi (Eq. 5) and zeta (Sec. III.A)."))
register(Spec("glider_zeta_rates", CONTROL, [X, U, PD, DPD, DDPD, K, P],
              [Arg("zeta_dot", 3, doc="d zeta/dt along the dynamics at input u"),
               Arg("zeta_dot_simplified", 3, doc="the same with d2eta/dt2 dropped in row 2"),
               Arg("F", 3, 5, doc="f_ij table of zeta_dot"),
               Arg("F_simplified", 3, 5, doc="f_ij table of zeta_dot_simplified"),
               Arg("vanishing", 3, 9, doc="derivatives the affine-quadratic form says vanish")],
              _zeta_rates, doc="Time derivatives of the zeta-chain and their coefficients."))
PAPER_LAWS = {
    "simplified": ("glider_controller", "Backstepping controller, the paper's simplified law (Eq. 7)."),
    "exact": ("glider_controller_exact", "Backstepping controller keeping every term (row 2 a "
                                         "quadratic in delta)."),
}
"""The backstepping laws of the paper configuration: law -> (generated function, doc), registered
with ``Spec.law``. The embedded export (``derive/export.py``, ``glider export c --law``) offers
every law registered here, so a new law (derived in ``tracking.controller``) is exported by its
entry in this table alone."""
for _law, (_name, _doc) in PAPER_LAWS.items():
    register(Spec(_name, CONTROL, [X, PD, DPD, DDPD, K, P], CONTROLLER_OUTPUTS, _controller(_law),
                  doc=_doc, law=_law))
RGAINS = Arg("robust_gains", kind="robust_gains",
             doc="the robust law's settings: estimator bandwidth (1/s), filter time constants (s) "
                 "and bias gain, smooth switch, depth_scale (m), buoyancy governor (1/s, 1/s, floor), "
                 "buoyancy band (kg), its learned centre's time constant (s) and lead (s), "
                 "saturation-aware priority (0/1)")
RSTATE = Arg("robust_state", kind="robust_state",
             doc="the robust law's memory: started, disturbance estimate, estimator zeta, filtered "
                 "state, the governor's shed fraction, the band's trim ratio, the filter's bias "
                 "estimate")
DT_ROBUST = Arg("dt", 1, doc="control period (s)")
U_REF = U.renamed("u_ref", "the reference's input (the virtual copy's): its m0 times 1 + the learned "
                           "trim ratio is the centre of the buoyancy band; NaN where not known (no "
                           "band, the ratio held)")


def _robust(x, pd, dpd, ddpd, u_ref, gains, rgains, p, state, dt):
    out = robust.robust_controller(x, pd, dpd, ddpd, u_ref, gains, rgains, p, state, dt)
    return [out[a] for a in ("u", "u_raw", "errors", "rates", "zeta", "lyapunov", "F", "flags",
                             "x_seen")]


register(Spec("glider_controller_robust", CONTROL, [X, PD, DPD, DDPD, U_REF, K, RGAINS, P, RSTATE, DT_ROBUST],
              CONTROLLER_OUTPUTS + [X.renamed("x_seen", "the filtered state the law used")], _robust,
              doc="The robust backstepping law: the exact law with a disturbance estimator on the "
                  "zeta-chain, a measurement filter, a smooth target neighbourhood and a buoyancy governor "
                  "(docs/robust.md)."))
register(Spec("glider_robust_update", CONTROL,
              [RSTATE, X.renamed("x_seen", "the filtered state the law used"),
               ZETA, Arg("F", 3, 5, doc="the law's coefficient table"),
               U.renamed("u", "the input the actuators applied over the period"), U_REF, RGAINS, P,
               DT_ROBUST],
              [RSTATE.renamed("robust_state_next", "the robust law's memory after the period")],
              lambda st, xs, z, f, u, ur, g, p, dt: [robust.robust_update(st, xs, z, f, u, ur, g, p, dt)],
              doc="The robust law's memory after one period (estimator, governor and band-trim "
                  "steps with the applied input)."))
RLOCAL = Arg("robust_state", kind="robust_local",
             doc="the robust law's memory, measurement-centred: started, disturbance estimate, "
                 "estimator zeta, the prediction's offset from the last state given, that state, "
                 "the governor's shed fraction, the band's trim ratio, the filter's bias estimate")


def _robust_local(x, pd, dpd, ddpd, u_ref, gains, rgains, p, state, dt):
    out = robust.robust_controller_local(x, pd, dpd, ddpd, u_ref, gains, rgains, p, state, dt)
    return [out[a] for a in ("u", "u_raw", "errors", "rates", "zeta", "lyapunov", "F", "flags",
                             "x_seen")]


# The robust law as the embedded export offers it (law="robust"): the measurement-centred form of
# its memory (single-precision friendly; in exact arithmetic the law above), and its update.
register(Spec("glider_controller_robust_local", CONTROL,
              [X, PD, DPD, DDPD, U_REF, K, RGAINS, P, RLOCAL, DT_ROBUST],
              CONTROLLER_OUTPUTS + [X.renamed("x_seen", "the filtered state the law used")],
              _robust_local, law="robust", update="glider_robust_update_local",
              doc="The robust backstepping law, measurement-centred memory (the embedded export; "
                  "the same law as glider_controller_robust in exact arithmetic)."))
register(Spec("glider_robust_update_local", CONTROL,
              [RLOCAL, X.renamed("x", "the state the law was given this period"),
               ZETA, Arg("F", 3, 5, doc="the law's coefficient table"),
               U.renamed("u", "the input the actuators applied over the period"), U_REF, RGAINS, P,
               DT_ROBUST],
              [RLOCAL.renamed("robust_state_next", "the robust law's memory after the period")],
              lambda st, x, z, f, u, ur, g, p, dt: [robust.robust_update_local(st, x, z, f, u, ur, g, p,
                                                                                dt)],
              doc="The robust law's measurement-centred memory after one period (estimator step "
                  "with the applied input; the prediction relative to x)."))
PID_STATE = Arg("pid_state", kind="pid_state", doc="the PID's memory: integrals, previous errors, "
                                                   "started (0/1)")
PID_GAINS = Arg("pid_gains", kind="pid_gains", doc="kp, ki (1/s), kd (s) of z_e, xi, psi_e")
DT = Arg("dt", 1, doc="control period (s)")
register(Spec("glider_pid", CONTROL, [X, PD, DPD, PID_STATE, K, PID_GAINS, P, DT],
              [U_SAT, U_RAW, ERRORS, ZETA, LYAP, FLAGS,
               PID_STATE.renamed("pid_state_next", "the PID's memory after the period")], _pid,
              doc="The PID baseline (Sec. IV) for one control period, with clamping anti-windup."))

def _vertical(x, u_now, pd, dpd, ddpd, gains, p):
    out = tracking.vertical_controller(x, u_now, pd, dpd, ddpd, gains, p, GLIDE)
    return [out[n] for n in ("u", "u_raw", "errors", "zeta", "lyapunov", "F", "flags", "vanishing")]


_U_GLIDE = Arg("u", kind=GLIDE.input_kind, doc="input [m0 (kg), rp1 (m)]")
register(Spec(GLIDE.function("vertical_controller"), CONTROL,
              [X, _U_GLIDE.renamed("u_now", "the actuators' current position (for the mass matrix)"),
               PD, DPD, DDPD, K, Arg("p", kind=GLIDE.params_kind, doc="glide vehicle parameters")],
              [_U_GLIDE.renamed("u", "saturated input [m0 (kg), rp1 (m)]"),
               _U_GLIDE.renamed("u_raw", "unsaturated input"), ERRORS, ZETA, LYAP,
               Arg("F", 2, 3, doc="[d zeta1'/du, d zeta3'/du | zeta1', zeta3' at u = 0]"), FLAGS,
               Arg("vanishing", 2, 4, doc="second derivatives in u (zero: affine)")],
              _vertical, doc="The vertical-plane backstepping law (rows 1 and 3 of the zeta-chain, "
                             "inputs m0 and rp1) for glide-only vehicles."))

CONSTANT_DOCS = {
    "p_plant": "the plant's parameters (may differ from p: mismatch)",
    "p": "the parameters known to the copy, the law and the observer",
    "gains": "backstepping gains (they also define the PID's errors)",
    "pid_gains": "kp, ki (1/s), kd (s) of z_e, xi, psi_e",
    "obs_gains": "[lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]",
    "current": "the water's velocity: uniform, tidal and depth-profile parts (docs/model.md, 9)",
    "actuators": "the plant's actuators per period: largest step, lag's kept fraction",
    "robust_gains": "the robust law's estimator bandwidth, filter time constants and bias gain, "
                    "smooth switch, depth first, buoyancy governor",
    "copy_actuators": "the virtual copy's actuators",
    "sensor_timing": "per channel: sample every N periods, latency (samples), quantum",
    "mission": "waypoints, capture radius, yo band, surfacing rule, GPS wait, aborts, guidance",
    "navigation": "the navigation filter's noise model (GPS, velocity, heading, current walks)",
    "energy": "the energy account's coefficients (pump, movable mass, tail, hotel, surface)",
}


OBSERVER = "glider_observer"
ZH = Arg("z_hat", kind="observer_state", doc="observer state [p_hat (m), v_hat (m/s)]")
Y = Arg("y", kind="measurement", doc="measurement [x y z (m), phi theta psi (rad), w (rad/s)]")
NOISE = Arg("noise", kind="measurement", doc="additive measurement noise and bias")
OG = Arg("obs_gains", kind="obs_gains",
         doc="[lambda1 (m/s), lambda2 (m/s^2), layer (m), dead_reckoning (0/1)]")

register(Spec("glider_measure", OBSERVER, [X, NOISE], [Y], lambda x, n: [observer.measure(x, n)],
              doc="What the vehicle measures of its state, with noise."))
register(Spec("glider_observer_estimate", OBSERVER, [ZH, Y, OG],
              [X.renamed("x_hat", "the state the law sees: measured pose and rates, estimated v")],
              lambda z, y, g: [observer.estimated_state(z, y, g[3])],
              doc="The observer's output: the 12-state handed to the law."))
register(Spec("glider_observer_start", OBSERVER,
              [X, NOISE, Arg("init_error", 1, doc="relative initial velocity error (-)")],
              [ZH], lambda x, n, e: [observer.observer_start(x, n, e)],
              doc="The observer's first estimate (measured position, scaled true velocity)."))
register(Spec("glider_observer_rhs", OBSERVER, [ZH, Y, U, P, OG],
              [ZH.renamed("z_hat_dot", "d z_hat/dt")],
              lambda z, y, u, p, g: [observer.observer_rhs(z, y, u, p, g)],
              doc="Sliding mode velocity observer, continuous time."))
register(Spec("glider_observer_step", OBSERVER, [ZH, Y, U, P, OG, H],
              [ZH.renamed("z_hat_next", "observer state after one RK4 step")],
              lambda z, y, u, p, g, h: [observer.observer_step(z, y, u, p, g, h)],
              doc="One RK4 step of the observer with measurement and input held."))
RH = Arg("r_hat", kind="observer_local",
         doc="measurement-centred observer state [p_hat - anchor (m), v_hat (m/s)]")
ANCHOR = Arg("anchor", kind="anchor", doc="the measured position r_hat is relative to (m)")
register(Spec("glider_observer_estimate_local", OBSERVER, [RH, ANCHOR, Y, OG],
              [X.renamed("x_hat", "the state the law sees: measured pose and rates, estimated v")],
              lambda r, a, y, g: [observer.estimated_state_local(r, a, y, g[3])],
              doc="The observer's output, measurement-centred form (p_hat = anchor + r_hat)."))
register(Spec("glider_observer_step_local", OBSERVER, [RH, ANCHOR, Y, U, P, OG, H],
              [RH.renamed("r_hat_next", "observer state after one RK4 step, relative to y's "
                                        "position (the next anchor)")],
              lambda r, a, y, u, p, g, h: [observer.observer_step_local(r, a, y, u, p, g, h)],
              doc="One RK4 step of the observer in the frame centred on the measured position "
                  "(single-precision friendly: no absolute position is rounded)."))
register(Spec("glider_observer_design", OBSERVER, [X, U, P],
              [Arg("M", 3, 3, doc="R A_vv R^T + R' R^T (1/s)")],
              lambda x, u, p: [observer.velocity_error_matrix(x, u, p)],
              doc="Matrix of the observer's velocity-error dynamics (design rule)."))

FIELD = "glider_field"
CURRENT = Arg("current", kind="current", doc=CONSTANT_DOCS["current"])
WATER = Arg("water", kind="water", doc="the water's velocity (inertial, m/s)")
register(Spec("glider_water", FIELD, [CURRENT, Arg("depth", 1, doc="depth z (m)"),
                                      Arg("t", 1, doc="time (s)")],
              [WATER, Arg("gradient", 3, doc="its derivative in depth (1/s)"),
               Arg("rate", 3, doc="its derivative in time (m/s^2)")],
              lambda c, z, t: list(field.water(c, z, t)),
              doc="The current at a depth and time (uniform + tide + depth profile)."))
register(Spec("glider_dynamics_in_current", FIELD,
              [X, U, P, WATER.renamed("water", "the water's velocity at the vehicle (inertial)"),
               Arg("gradient", 3, doc="its derivative in depth (1/s)"),
               Arg("rate", 3, doc="its derivative in time (m/s^2)")],
              [Arg("xdot", kind="state", doc="dX/dt (state units per s)")],
              lambda x, u, p, w, g, r: [field.dynamics_in_current(x, u, p, w, g, r)],
              doc="The paper configuration's dynamics in a current (relative-velocity form)."))
register(Spec("glider_rk4_in_current", FIELD,
              [X, U, P, CURRENT, Arg("t", 1, doc="time at the step's start (s)"), H],
              [X.renamed("x_next", "state after one RK4 step")],
              lambda x, u, p, c, t, h: [field.rk4_in_current(x, u, p, c, t, h)],
              doc="One RK4 step of the plant in a current, input held."))
ACT = Arg("actuators", kind="actuators", doc=CONSTANT_DOCS["actuators"])
register(Spec("glider_actuate", FIELD,
              [U.renamed("position", "the actuators' position [m0 (kg), rp1 (m), delta (rad)]"),
               U.renamed("command", "the command"), ACT, P],
              [U.renamed("next", "the position after the period (applied over it)")],
              lambda a, c, act, p: [field.actuate(a, c, act, p)],
              doc="Actuator dynamics over one period: lag, rate limit, position limits."))
BUFFER = Arg("buffer", kind="sensor_buffer", doc="the channels' last samples, newest first")
register(Spec("glider_sense", FIELD,
              [X, NOISE, BUFFER, Arg("sensor_timing", kind="sensor_timing",
                                     doc=CONSTANT_DOCS["sensor_timing"]),
               Arg("step", 1, doc="the period's index")],
              [Y.renamed("y", "the measurement the observer sees"),
               BUFFER.renamed("buffer_next", "the buffer after the period")],
              lambda x, n, b, t, k: list(field.sense(x, n, b, t, k)),
              doc="Sensor timing: sampling, latency and quantisation of each channel."))

CLOSED_LOOP = "glider_closed_loop"




def _step_inputs(variant: closed_loop.Variant) -> list[Arg]:
    cfg = variant.configuration
    noise = (Arg("noise", kind="mission_noise", doc="measurement noise and the GPS fix's error "
                 "(north, east; m) this period") if variant.mission else
             NOISE.renamed("noise", "measurement noise this period (observer feedback)"))
    return [
        Arg("s", closed_loop.size(variant.state_layout),
            doc="step state [" + ", ".join(n for n, _ in variant.state_layout) + "]"),
        Arg("u_copy", kind=cfg.input_kind,
            doc=("unused (guidance computes the copy's input)" if variant.mission
                 else "the virtual copy's commanded input this period")),
        noise,
        *(Arg(name, kind=kind, doc=CONSTANT_DOCS[name]) for name, kind in variant.constants),
        DT,
    ]


def _step(variant):
    def build(*args):
        return list(closed_loop.closed_loop_step(variant, *args))
    return build


for _variant in closed_loop.VARIANTS:
    register(Spec(_variant.step, CLOSED_LOOP, _step_inputs(_variant),
                  [Arg("s_next", closed_loop.size(_variant.state_layout),
                       doc="step state after the period"),
                   Arg("out", closed_loop.size(_variant.record),
                       doc="record of the period, taken at its start (manifest: rollout)")],
                  _step(_variant), doc=f"One closed-loop control period, {_variant.name}."))


def _rollout_appendix(functions: dict[str, ca.Function]) -> str:
    return "\n".join(closed_loop.rollout_source(v, functions[v.step]) for v in closed_loop.VARIANTS)


APPENDICES[CLOSED_LOOP] = _rollout_appendix

MISSION_UNIT = "glider_mission"
NAV = Arg("nav", kind="nav_state", doc="navigation filter: [x y (m), c, s (m/s)] and covariance")
NAVS = Arg("navigation", kind="nav_settings", doc=CONSTANT_DOCS["navigation"])
MEAN = Arg("mean", 6, doc="filter mean [x y (m), c_north c_east, s_north s_east (m/s)]")
V_BODY = Arg("v_body", 3, doc="through-water body velocity (m/s), the observer's")
ATT = Arg("attitude", 3, doc="Euler angles [phi theta psi] (rad)")
SURF = Arg("surface", 1, doc="1 at the surface, 0 underwater")
register(Spec("glider_nav_process", MISSION_UNIT, [MEAN, V_BODY, ATT, SURF, DT],
              [MEAN.renamed("mean_next", "the filter's mean after the period")],
              lambda m, v, a, s, dt: [mission.nav_process(m, v, a, s, dt)],
              doc="The navigation filter's process model over one period."))
register(Spec("glider_nav_jacobians", MISSION_UNIT, [MEAN, V_BODY, ATT, SURF, DT],
              [Arg("F", 6, 6, doc="d mean_next / d mean"), Arg("G_v", 6, 3, doc="d mean_next / d v_body"),
               Arg("G_a", 6, 3, doc="d mean_next / d attitude"), Arg("H", 2, 6, doc="d fix / d mean")],
              lambda m, v, a, s, dt: mission.nav_jacobians(m, v, a, s, dt),
              doc="Jacobians of the navigation filter's process and GPS measurement (AD)."))
register(Spec("glider_nav_predict", MISSION_UNIT, [NAV, V_BODY, ATT, SURF, NAVS, DT],
              [NAV.renamed("nav_next", "the filter after the prediction")],
              lambda n, v, a, s, g, dt: [mission.nav_predict(n, v, a, s, g, dt)],
              doc="The navigation filter's prediction (extended Kalman filter) over one period."))
register(Spec("glider_nav_update", MISSION_UNIT,
              [NAV, Arg("fix", 2, doc="GPS fix [north east] (m, local frame)"), NAVS],
              [NAV.renamed("nav_next", "the filter after the fix")],
              lambda n, f, g: [mission.nav_update(n, f, g)],
              doc="The navigation filter's update with a GPS fix."))
register(Spec("glider_nav_seed_current", MISSION_UNIT, [NAV, NAVS],
              [NAV.renamed("nav_next", "the filter with the first dive's current prior")],
              lambda n, g: [mission.nav_seed_current(n, g)],
              doc="The first dive's depth-averaged current from the deployment's surface drift."))
MISSION_ARG = Arg("mission", kind="mission", doc=CONSTANT_DOCS["mission"])
register(Spec("glider_guidance", MISSION_UNIT,
              [X.renamed("x_copy", "the virtual copy's state"), Arg("phase", 1, doc="1 ascent, 2 descent"),
               Arg("target", 2, doc="waypoint [north east] (m)"),
               Arg("position", 2, doc="estimated position [north east] (m)"),
               Arg("current_estimate", 2, doc="estimated current [north east] (m/s)"), MISSION_ARG],
              [U.renamed("u_copy", "the copy's commanded input"),
               Arg("psi_d", 1, doc="the heading steered to (rad)")],
              lambda xc, ph, tg, po, cu, m: list(mission.guidance(xc, ph, tg, po, cu, m)),
              doc="Guidance: the virtual copy's input toward a waypoint within the yo."))
for _variant in closed_loop.MISSION_VARIANTS:
    register(Spec(_variant.step, MISSION_UNIT, _step_inputs(_variant),
                  [Arg("s_next", closed_loop.size(_variant.state_layout),
                       doc="step state after the period"),
                   Arg("out", closed_loop.size(_variant.record),
                       doc="record of the period (manifest: rollout)")],
                  _step(_variant), doc=f"One period of a mission, {_variant.name}."))


def _mission_appendix(functions: dict[str, ca.Function]) -> str:
    return "\n".join(closed_loop.rollout_source(v, functions[v.step])
                     for v in closed_loop.MISSION_VARIANTS)


APPENDICES[MISSION_UNIT] = _mission_appendix
