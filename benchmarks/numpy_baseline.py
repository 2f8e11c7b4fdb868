"""What a user would write without this project: NumPy model, hand-written tracking errors, the
coefficients f_ij by finite differences, the simplified law (Eq. 7), and scipy's solve_ivp plant.

Used by ``make bench`` as the baseline of the end-to-end timing. The model is the independent
NumPy implementation of the tests (``tests/reference_model.py``).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

from tests.reference_model import _rx, _ry, _rz, rhs

GAINS = dict(c=0.4, k_z=0.5, k_psi=0.5, k_xi=0.5, k1=1.0, k2=1.0, k3=1.0, eps=0.1, l=0.2)


def _wrap(a: float) -> float:
    return math.atan2(math.sin(a), math.cos(a))


def tracking(x, pd, dpd, g=GAINS):
    """zeta and psi_e' by hand, following docs/derivation.md."""
    phi, theta, psi = x[3:6]
    vel = _rz(psi) @ _ry(theta) @ _rx(phi) @ x[6:9]
    ct = math.cos(theta)
    theta_dot = math.cos(phi) * x[10] - math.sin(phi) * x[11]
    yaw_rate = (math.sin(phi) * x[10] + math.cos(phi) * x[11]) / ct
    e = pd[:2] - x[:2]
    e_dot = dpd[:2] - vel[:2]
    rho = math.sqrt(e @ e + 1e-18)
    if rho < g["eps"]:
        a = e + g["l"] * np.array([math.cos(psi), math.sin(psi)])
        a_dot = e_dot + g["l"] * yaw_rate * np.array([-math.sin(psi), math.cos(psi)])
    else:
        a, a_dot = e, e_dot
    eta = math.atan2(a[1], a[0])
    eta_dot = (math.cos(eta) * a_dot[1] - math.sin(eta) * a_dot[0]) / (math.sqrt(a @ a + 1e-18)
                                                                      + g["eps"])
    psi_e = _wrap(psi - eta)
    psi_e_dot = yaw_rate - eta_dot
    z_e, z_e_dot = x[2] - pd[2], vel[2] - dpd[2]
    theta_e, theta_e_dot = theta - pd[3], theta_dot - dpd[3]
    arg = rho * math.cos(psi_e)
    rho_dot = e @ e_dot / rho
    xi = theta_e + g["c"] * math.tanh(theta) * math.tanh(arg)
    xi_dot = theta_e_dot + g["c"] * (
        (1 - math.tanh(theta) ** 2) * theta_dot * math.tanh(arg)
        + math.tanh(theta) * (1 - math.tanh(arg) ** 2)
        * (rho_dot * math.cos(psi_e) - rho * math.sin(psi_e) * psi_e_dot))
    zeta = np.array([z_e_dot + g["k_z"] * z_e, psi_e_dot + g["k_psi"] * psi_e,
                     xi_dot + g["k_xi"] * xi])
    return zeta, psi_e_dot, yaw_rate


def control(x, pd, dpd, ddpd, params, g=GAINS, h=1e-5):
    """The simplified law with f_ij from finite differences of the numeric zeta."""
    def rates(u):
        f = rhs(x, u, params)
        plus = tracking(x + h * f, pd + h * dpd, dpd + h * ddpd, g)
        minus = tracking(x - h * f, pd - h * dpd, dpd - h * ddpd, g)
        zdot = (plus[0] - minus[0]) / (2 * h)
        zdot[1] = (plus[2] - minus[2]) / (2 * h) + g["k_psi"] * tracking(x, pd, dpd, g)[1]
        return zdot

    zero = rates(np.zeros(3))
    scale = np.array([0.1, 0.007, math.pi / 3])
    table = np.zeros((3, 5))
    for j in range(3):
        step = np.zeros(3)
        step[j] = scale[j]
        plus, minus = rates(step), rates(-step)
        table[:, j] = (plus - minus) / (2 * scale[j])
        if j == 2:
            table[:, 3] = (plus - 2 * zero + minus) / (2 * scale[j] ** 2)
    table[:, 4] = zero
    zeta = tracking(x, pd, dpd, g)[0]
    gamma = -table[:, 4] - np.array([g["k1"], g["k2"], g["k3"]]) * zeta
    u3 = gamma[1] / table[1, 2]
    u1 = (gamma[0] - table[0, 2] * u3 - table[0, 3] * u3**2) / table[0, 0]
    u2 = (gamma[2] - table[2, 0] * u1 - table[2, 2] * u3 - table[2, 3] * u3**2) / table[2, 1]
    return np.clip([u1, u2, u3], params.limits.lower, params.limits.upper)


def run(reference, params, start, dt=0.02):
    """Closed loop over the reference samples: solve_ivp (RK45) per control period."""
    x = np.array(start, dtype=float)
    xs = [x]
    for k in range(reference.t.size - 1):
        u = control(x, reference.pose[k], reference.pose_dot[k], reference.pose_ddot[k], params)
        sol = solve_ivp(lambda t, s, u=u: rhs(s, u, params), (0, dt), x, rtol=1e-8, atol=1e-10)
        x = sol.y[:, -1]
        xs.append(x)
    return np.array(xs)
