"""One closed-loop step, composed from the model, the laws, the PID and the observer, and the C
loop that rolls it out over a whole run (issue: speed).

Step state ``S`` (37) = plant ``x`` (12), virtual copy ``x_c`` (12), PID state (7: integrals,
previous errors, started flag), observer state ``z_hat`` (6). Per step it takes the copy's input and
the measurement noise, and records ``OUT`` (71 values, :data:`OUT_LAYOUT`) at the start of the step.
The plant may have other parameters (``p_plant``) than the copy, the law and the observer (``p``):
model mismatch for robustness sweeps.
"""

from __future__ import annotations

import math
from functools import cache

import casadi as ca

from . import observer as obs
from .model import named, pose_derivatives, rk4_step
from .symbols import GAINS, PARAMS
from .tracking import controller, tracking

STATE_LAYOUT = (("x", 12), ("x_copy", 12), ("pid", 7), ("z_hat", 6))
OUT_LAYOUT = (("x", 12), ("u", 3), ("u_raw", 3), ("errors", 5), ("zeta", 3), ("lyapunov", 2),
              ("flags", 7), ("pose", 4), ("pose_dot", 4), ("pose_ddot", 4), ("x_hat", 12),
              ("x_copy", 12))
N_STATE = sum(n for _, n in STATE_LAYOUT)
N_OUT = sum(n for _, n in OUT_LAYOUT)
PID_GAINS = ("z_e_kp", "z_e_ki", "z_e_kd", "xi_kp", "xi_ki", "xi_kd", "psi_e_kp", "psi_e_ki",
             "psi_e_kd")
PID_SIGNS = (-1.0, 1.0, 1.0)
VARIANTS = tuple(f"{c}_{f}" for c in ("bc_simplified", "bc_exact", "pid") for f in ("state", "observer"))


def wrap_difference(d: ca.SX) -> ca.SX:
    """``d`` wrapped to [-pi, pi) as ``d - 2 pi floor(d / 2 pi + 1/2)`` (same formula as glider.pid)."""
    return d - 2 * math.pi * ca.floor(d / (2 * math.pi) + 0.5)


def pid_law(errors: ca.SX, state: ca.SX, gains: ca.SX, p_vec: ca.SX, dt: ca.SX):
    """The PID baseline with clamping anti-windup (glider/pid.py, the per-step reference)."""
    p = named(p_vec, PARAMS)
    lower = ca.vertcat(p["m0_min"], p["rp1_min"], p["delta_min"])
    upper = ca.vertcat(p["m0_max"], p["rp1_max"], p["delta_max"])
    signs = ca.DM(PID_SIGNS)
    k = ca.reshape(gains, 3, 3).T  # rows: channels [m0, rp1, delta]; columns kp, ki, kd
    e = ca.vertcat(errors[2], errors[4], errors[1])
    integral, previous, started = state[0:3], state[3:6], state[6]
    raw_de = e - previous
    raw_de = ca.vertcat(raw_de[0], raw_de[1], wrap_difference(raw_de[2]))
    de = ca.if_else(started > 0, raw_de / dt, ca.DM.zeros(3))
    candidate = integral + e * dt
    u_try = signs * (k[:, 0] * e + k[:, 1] * candidate + k[:, 2] * de)
    push = ca.logic_or(ca.logic_and(u_try > upper, signs * e > 0),
                       ca.logic_and(u_try < lower, signs * e < 0))
    integral_new = ca.if_else(push, integral, candidate)
    u_raw = signs * (k[:, 0] * e + k[:, 1] * integral_new + k[:, 2] * de)
    u = ca.fmin(ca.fmax(u_raw, lower), upper)
    return u, u_raw, ca.vertcat(integral_new, e, 1)


@cache
def _symbolic(name: str) -> ca.Function:
    """A piece of the step as a Function of fresh symbols, so it can be called on expressions
    (its derivatives are taken with respect to its own symbolic inputs)."""
    x, u, p = ca.SX.sym("x", 12), ca.SX.sym("u", 3), ca.SX.sym("p", len(PARAMS))
    pd, dpd, ddpd = ca.SX.sym("pd", 4), ca.SX.sym("dpd", 4), ca.SX.sym("ddpd", 4)
    gains = ca.SX.sym("gains", len(GAINS))
    if name == "pose":
        return ca.Function(name, [x, u, p], list(pose_derivatives(x, u, p)))
    if name == "tracking":
        trk = tracking(x, pd, dpd, gains, p)
        return ca.Function(name, [x, pd, dpd, gains, p], [trk.errors, trk.zeta])
    out = controller(x, pd, dpd, ddpd, gains, p, name)
    return ca.Function(name, [x, pd, dpd, ddpd, gains, p], list(out.values()),
                       ["x", "pd", "dpd", "ddpd", "gains", "p"], list(out))


def closed_loop_step(variant: str, s: ca.SX, u_copy: ca.SX, noise: ca.SX, p_plant: ca.SX, p: ca.SX,
                     gains: ca.SX, pid_gains: ca.SX, obs_gains: ca.SX, dt: ca.SX):
    """One control period: copy pose -> (observer estimate) -> law -> ZOH RK4 of plant and copy."""
    law, feedback = variant.rsplit("_", 1)
    x, xc, pid_state, z_hat = s[0:12], s[12:24], s[24:31], s[31:37]
    pose, pose_dot, pose_ddot = _symbolic("pose")(xc, u_copy, p)
    if feedback == "observer":
        y = ca.vertcat(x[0:6], x[9:12]) + noise
        seen = obs.estimated_state(z_hat, y, obs_gains[3])
    else:
        seen = x
    if law == "pid":
        errors, zeta = _symbolic("tracking")(seen, pose, pose_dot, gains, p)
        u, u_raw, pid_next = pid_law(errors, pid_state, pid_gains, p, dt)
        v = 0.5 * (errors[4] ** 2 + errors[2] ** 2 + errors[1] ** 2)
        lyapunov = ca.vertcat(v, v + 0.5 * ca.sumsqr(zeta))
        flags = ca.vertcat(ca.fabs(u - u_raw) > 0, ca.DM.zeros(4))
    else:
        ctrl = _symbolic(law.split("_")[1])
        out = dict(zip(ctrl.name_out(), ctrl(seen, pose, pose_dot, pose_ddot, gains, p), strict=True))
        u, u_raw, errors, zeta = out["u"], out["u_raw"], out["errors"], out["zeta"]
        lyapunov, flags, pid_next = out["lyapunov"], out["flags"], pid_state
    z_next = obs.observer_step(z_hat, y, u, p, obs_gains, dt) if feedback == "observer" else z_hat
    s_next = ca.vertcat(rk4_step(x, u, p_plant, dt), rk4_step(xc, u_copy, p, dt), pid_next, z_next)
    record = ca.vertcat(x, u, u_raw, errors, zeta, lyapunov, flags, pose, pose_dot, pose_ddot,
                        seen, xc)
    return s_next, record


ROLLOUT_TEMPLATE = """
/* Rollout of {step}: n closed-loop steps in one call.
 * s: the step state (updated in place); u_copy (3 n), noise (9 n): per-step inputs, column k for
 * step k; out (N_OUT n): the record of each step. w, iw: work arrays of at least the step's sizes
 * plus N_STATE doubles. Returns n when every step stayed finite; otherwise k, the number of valid
 * records, and *reason: 1 the law's input became non-finite at step k, 2 the plant state became
 * non-finite after step k-1, 3 the virtual copy became non-finite at step k, 4 the step function
 * reported an error at step k. */
CASADI_SYMBOL_EXPORT long long int {name}(long long int n, casadi_real* s, const casadi_real* u_copy,
    const casadi_real* noise, const casadi_real* p_plant, const casadi_real* p,
    const casadi_real* gains, const casadi_real* pid_gains, const casadi_real* obs_gains,
    casadi_real dt, casadi_real* out, casadi_real* w, casadi_int* iw, int* reason) {{
  const casadi_real* arg[{sz_arg}];
  casadi_real* res[{sz_res}];
  casadi_real* s_next = w;
  casadi_real* work = w + {n_state};
  long long int k;
  int i;
  *reason = 0;
  for (k = 0; k < n; ++k) {{
    casadi_real* rec = out + {n_out} * k;
    arg[0] = s; arg[1] = u_copy + 3 * k; arg[2] = noise + 9 * k; arg[3] = p_plant; arg[4] = p;
    arg[5] = gains; arg[6] = pid_gains; arg[7] = obs_gains; arg[8] = &dt;
    res[0] = s_next; res[1] = rec;
    if ({step}(arg, res, iw, work, 0)) {{ *reason = 4; return k; }}
    for (i = {pose_at}; i < {pose_at} + 12; ++i) if (!isfinite(rec[i])) {{ *reason = 3; return k; }}
    for (i = {u_raw_at}; i < {u_raw_at} + 3; ++i) if (!isfinite(rec[i])) {{ *reason = 1; return k; }}
    for (i = 0; i < 12; ++i) if (!isfinite(s_next[i])) {{ *reason = 2; return k + 1; }}
    for (i = 0; i < {n_state}; ++i) s[i] = s_next[i];
  }}
  return n;
}}
"""


def offset(name: str) -> int:
    """Position of ``name`` in the per-step record."""
    at = 0
    for key, size in OUT_LAYOUT:
        if key == name:
            return at
        at += size
    raise KeyError(name)


def rollout_source(step_names: list[str], sizes: dict[str, tuple[int, int]]) -> str:
    """C source of one rollout loop per step function (``sizes``: name -> (sz_arg, sz_res))."""
    parts = ["#include <math.h>"]
    for step in step_names:
        parts.append(ROLLOUT_TEMPLATE.format(
            name=step.replace("glider_step_", "glider_rollout_"), step=step,
            sz_arg=sizes[step][0], sz_res=sizes[step][1], n_state=N_STATE, n_out=N_OUT,
            pose_at=offset("pose"), u_raw_at=offset("u_raw")))
    return "\n".join(parts)
