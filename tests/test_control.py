"""The backstepping controller: f_ij by finite differences, closed-loop identities, flags, gains."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import glider
import glider._manifest
import glider._native
from derive import tracking as sym
from derive.symbols import PARAMS
from glider.reference import virtual_copy
from glider.scenario import load_scenario
from tests.conftest import random_state
from tests.samplers import DEFAULT_GAINS, random_reference

N_COEFF_SAMPLES = 120
INPUT_SCALE = np.array([0.1, 0.007, math.pi / 3, (math.pi / 3) ** 2, 1.0])
"""Typical size of m0, rp1, delta, delta^2 and 1: a row's error is measured on f_ij * scale_j."""


class Numeric:
    """Only numeric evaluations: zeta (and psi_e') from glider_tracking, f(X, u) from the dynamics."""

    def __init__(self, lib, p_vec, gains=DEFAULT_GAINS):
        self.trk = lib.function("glider_tracking")
        self.dyn = lib.function("glider_dynamics")
        self.trk.inputs["p"][:] = p_vec
        self.trk.inputs["gains"][:] = gains
        self.dyn.inputs["p"][:] = p_vec
        self.gains = gains

    def tracking(self, x, pd, dpd):
        out = self.trk(x=x, pd=pd, dpd=dpd)
        return out["zeta"], out["errors"], out["rates"]

    def f(self, x, u):
        return self.dyn(x=x, u=u)["xdot"]

    def zeta_dot(self, x, u, pd, dpd, ddpd, h=1e-5):
        """Central difference of zeta along (f(X, u), dP_d, d2P_d); h = 1e-5 s keeps the O(h^2)
        error small even a few mm from the target, where xi curves sharply."""
        step = self.f(x, u)
        plus = self.tracking(x + h * step, pd + h * dpd, dpd + h * ddpd)[0]
        minus = self.tracking(x - h * step, pd - h * dpd, dpd - h * ddpd)[0]
        return (plus - minus) / (2 * h)

    def yaw_accel(self, x, u, h=1e-5):
        step = self.f(x, u)
        return (self.f(x + h * step, u)[5] - self.f(x - h * step, u)[5]) / (2 * h)

    def table(self, rate):
        """[f_i1..f_i4, f_i5] by central differences in u of ``rate(u)`` (exact for its form)."""
        lo = np.array([0.1, 0.007, math.pi / 3])
        zero = rate(np.zeros(3))
        cols = []
        for j in range(3):
            e = np.zeros(3)
            e[j] = lo[j]
            plus, minus = rate(e), rate(-e)
            cols.append((plus - minus) / (2 * lo[j]))
            if j == 2:
                cols.append((plus - 2 * zero + minus) / (2 * lo[j] ** 2))
        return np.column_stack([*cols, zero])


def row_errors(numeric: np.ndarray, analytic: np.ndarray) -> np.ndarray:
    scale = np.max(np.abs(analytic) * INPUT_SCALE, axis=1)
    return np.max(np.abs(numeric - analytic) * INPUT_SCALE, axis=1) / scale


def _sample(rng, numeric):
    """A state and reference away from the psi_e wrap and the eps switch (FD must not cross them)."""
    while True:
        x = random_state(rng)
        pd, dpd, ddpd = random_reference(rng, x, near=rng.uniform() < 0.25)
        _, errors, _ = numeric.tracking(x, pd, dpd)
        if abs(errors[1]) < 3.0 and abs(errors[0] - DEFAULT_GAINS[7]) > 0.02:
            return x, pd, dpd, ddpd


def test_f_coefficients_match_finite_differences(lib, p_vec, rng):
    """f_ij, f_i5 (exact and simplified tables) vs FD of numeric zeta along f(X, u): <= 1e-5."""
    numeric = Numeric(lib, p_vec)
    rates_fn = lib.function("glider_zeta_rates")
    rates_fn.inputs["p"][:] = p_vec
    rates_fn.inputs["gains"][:] = DEFAULT_GAINS
    k_psi = DEFAULT_GAINS[2]
    worst_exact = worst_simple = 0.0
    for _ in range(N_COEFF_SAMPLES):
        x, pd, dpd, ddpd = _sample(rng, numeric)
        out = rates_fn(x=x, u=np.zeros(3), pd=pd, dpd=dpd, ddpd=ddpd)
        fd = numeric.table(lambda u, x=x, pd=pd, dpd=dpd, ddpd=ddpd:
                           numeric.zeta_dot(x, u, pd, dpd, ddpd))
        worst_exact = max(worst_exact, row_errors(fd, out["F"]).max())
        psi_e_rate = numeric.tracking(x, pd, dpd)[2][1]
        fd_row2 = numeric.table(lambda u, x=x: np.array([numeric.yaw_accel(x, u)]))
        fd_row2[0, 4] += k_psi * psi_e_rate
        fd_simple = np.vstack([fd[0], fd_row2, fd[2]])
        worst_simple = max(worst_simple, row_errors(fd_simple, out["F_simplified"]).max())
    assert worst_exact <= 1e-5, worst_exact
    assert worst_simple <= 1e-5, worst_simple


@pytest.mark.parametrize("depth_scale", [None, "symbolic"])
def test_zeta_rate_structure_symbolic(depth_scale):
    """dzeta/dt is affine in m0, rp1 and quadratic in delta (structural zeros), and f12 = 0; also
    with the robust law's depth-first weight on the hybrid error (a symbolic depth_scale)."""
    x, u = ca.SX.sym("x", 12), ca.SX.sym("u", 3)
    pd, dpd, ddpd = ca.SX.sym("pd", 4), ca.SX.sym("dpd", 4), ca.SX.sym("ddpd", 4)
    gains, p = ca.SX.sym("g", 9), ca.SX.sym("p", len(PARAMS))
    scale = None if depth_scale is None else ca.SX.sym("depth_scale")
    trk = sym.tracking(x, pd, dpd, gains, p, depth_scale=scale)
    assert ca.depends_on(trk.zeta[2], x[2]) == (scale is not None)   # the weight sees depth
    rates = sym.zeta_rates(x, u, pd, dpd, ddpd, gains, p, trk)
    assert rates.vanishing.nnz() == 0
    assert not ca.depends_on(ca.vec(rates.table_exact), u)
    assert rates.table_exact[0, 1].is_zero()          # rp1 does not enter d2z/dt2
    assert rates.table_simplified[1, 0].is_zero() and rates.table_simplified[1, 3].is_zero()


def _xi(shape, x, pd, dpd):
    xs, pds, dpds = ca.SX.sym("x", 12), ca.SX.sym("pd", 4), ca.SX.sym("dpd", 4)
    gains = ca.SX.sym("g", 9)
    trk = sym.tracking(xs, pds, dpds, gains, ca.SX.sym("p", len(PARAMS)), shape)
    fn = ca.Function("xi", [xs, pds, dpds, gains], [trk.errors[4], trk.rates[4]])
    return [float(v) for v in fn(x, pd, dpd, DEFAULT_GAINS)]


def test_hybrid_shape_is_pluggable_and_checked(rng):
    """Eq. 5's general form: a custom f1 f2 changes xi (and its AD rate) as its formula says; a
    shape violating f1(0) = 0 or f2(0, psi_e) = 0 is refused."""
    sym.HybridShape().check()
    x = random_state(rng)
    pd, dpd, _ = random_reference(rng, x)
    custom = sym.HybridShape(f1=ca.sin, f2=lambda e, psi_e: sym.planar_norm(e) * ca.cos(psi_e))
    xi_default, rate_default = _xi(sym.HybridShape(), x, pd, dpd)
    xi_custom, rate_custom = _xi(custom, x, pd, dpd)
    rho = math.hypot(pd[0] - x[0], pd[1] - x[1])
    psi_e = math.remainder(x[5] - math.atan2(pd[1] - x[1], pd[0] - x[0]), 2 * math.pi)
    c, theta_e = DEFAULT_GAINS[0], x[4] - pd[3]
    assert xi_default == pytest.approx(theta_e + c * math.tanh(x[4]) * math.tanh(rho * math.cos(psi_e)))
    assert xi_custom == pytest.approx(theta_e + c * math.sin(x[4]) * rho * math.cos(psi_e))
    assert rate_custom != pytest.approx(rate_default)
    with pytest.raises(ValueError, match=r"f1\(0\) = "):
        sym.HybridShape(f1=ca.cos).check()
    with pytest.raises(ValueError, match=r"f2\(0, "):
        sym.HybridShape(f2=lambda e, psi_e: ca.cos(psi_e)).check()


def closed_loop_ode(model, ctrl, copy_u):
    """Plant + virtual copy with the law evaluated continuously (no hold): for exact identities."""
    pose_fn = glider._native.function("glider_pose", p=model.params)

    def reference(xc):
        out = pose_fn(x=xc, u=copy_u)
        return glider.ReferencePoint(out["pose"], out["pose_dot"], out["pose_ddot"])

    def rhs(t, s):
        x, xc = s[:12], s[12:]
        out = ctrl.step(x, reference(xc))
        return np.concatenate([model.rhs(x, out.u), model.rhs(xc, copy_u)])

    return rhs, reference


def run_identity(params, law, start_offset, copy_u, t_end=4.0):
    model = glider.Model(params)
    ctrl = glider.BacksteppingController(params, law=law)
    rhs, reference = closed_loop_ode(model, ctrl, copy_u)
    xc0 = glider.steady_state(params, copy_u).x
    sol = solve_ivp(rhs, (0, t_end), np.concatenate([xc0 + start_offset, xc0]), method="DOP853",
                    rtol=1e-12, atol=1e-12, dense_output=True)
    assert sol.success
    residuals, saturated = [], False
    for t in np.linspace(0.5, t_end - 0.5, 15):
        h = 1e-3
        zeta = [ctrl.step(sol.sol(tt)[:12], reference(sol.sol(tt)[12:])).zeta for tt in (t - h, t + h)]
        out = ctrl.step(sol.sol(t)[:12], reference(sol.sol(t)[12:]))
        saturated |= any(out.flags[n] for n in ("saturated_m0", "saturated_rp1", "saturated_delta"))
        rate = (zeta[1] - zeta[0]) / (2 * h)
        target = -np.array([ctrl.gains.k1, ctrl.gains.k2, ctrl.gains.k3]) * out.zeta
        residuals.append(np.abs(rate - target) / np.maximum(np.abs(target), 1e-12))
    return np.array(residuals), saturated


OFF_PLANE = np.array([-0.4, 0.3, 0.05, 0.02, 0.0, 0.1, 0, 0, 0, 0, 0, 0])
IN_PLANE = np.array([-0.4, 0.0, 0.05, 0.0, 0.0, 0.0, 0, 0, 0, 0, 0, 0])


def test_exact_law_closed_loop_identity(params):
    """Exact law, unsaturated: the closed loop of Eq. 8, d zeta_i/dt = -k_i zeta_i, along a 3D
    trajectory (relative 1e-4)."""
    residuals, saturated = run_identity(params, "exact", OFF_PLANE, np.array([0.05, 0.005, 0.5]))
    assert not saturated
    assert residuals.max() <= 1e-4, residuals.max()
    # a regression guard beside the documented 1e-4 (README, Verification): measured 1.7e-7
    assert residuals.max() <= 1e-5, residuals.max()


def test_simplified_law_identity_in_the_vertical_plane(params):
    """With phi = 0 and eta constant (target dead ahead in the vertical plane) the simplified law
    gives the same identity; off the plane it does not (row 2 misses d2eta/dt2 and f22)."""
    residuals, saturated = run_identity(params, "simplified", IN_PLANE, np.array([0.05, 0.005, 0.0]))
    assert not saturated
    assert residuals.max() <= 1e-4, residuals.max()
    residuals, _ = run_identity(params, "simplified", OFF_PLANE, np.array([0.05, 0.005, 0.5]))
    assert residuals[:, [0, 2]].max() <= 1e-4        # rows 1 and 3 are still solved exactly
    assert residuals[:, 1].max() > 1e-2               # row 2 is not


def test_augmented_lyapunov_non_increasing(params):
    """V_A decreases along an unsaturated exact-law run (eps small against rho_e, so that Eq. 6's
    regularisation does not perturb the Lyapunov argument)."""
    copy_u = np.array([0.05, 0.005, 0.5])
    model = glider.Model(params)
    ctrl = glider.BacksteppingController(params, gains={"eps": 1e-4}, law="exact")
    rhs, reference = closed_loop_ode(model, ctrl, copy_u)
    xc0 = glider.steady_state(params, copy_u).x
    sol = solve_ivp(rhs, (0, 20), np.concatenate([xc0 + OFF_PLANE, xc0]), method="DOP853",
                    rtol=1e-11, atol=1e-12, dense_output=True)
    outs = [ctrl.step(sol.sol(t)[:12], reference(sol.sol(t)[12:])) for t in np.linspace(0, 20, 401)]
    assert not any(o.flags["saturated_delta"] or o.flags["saturated_m0"] or o.flags["saturated_rp1"]
                   for o in outs)
    v_a = np.array([o.V_A for o in outs])
    assert v_a[-1] < 0.2 * v_a[0]
    assert np.all(np.diff(v_a) <= 1e-12 * v_a[0]), np.diff(v_a).max()


def test_spiral_smoke_run_converges(params):
    """Closed loop at 50 Hz on the spiral: the planar error falls from 1.41 m to below 0.3 m."""
    result = glider.simulate("spiral", "bc", params=params, duration=200.0)
    rho = result.errors[:, 0]
    assert result.status == "ok"
    assert rho[0] == pytest.approx(math.sqrt(2), abs=1e-9)
    assert np.sqrt(np.mean(rho[result.t > 150] ** 2)) < 0.3


@pytest.mark.parametrize("law", ["simplified", "exact"])
def test_singular_configurations_are_flagged_finite_and_saturated(params, law):
    """cos(theta) = 0 (f32 -> 0) and zero speed (f23 -> 0): finite, flagged, saturated."""
    ctrl = glider.BacksteppingController(params, law=law)
    pd, dpd, ddpd = np.array([1.0, 1.0, 0.5, -0.4]), np.array([0.2, 0.1, 0.1, 0.0]), np.zeros(4)
    pitch_up = np.zeros(12)
    pitch_up[4], pitch_up[6] = math.pi / 2, 0.25
    at_rest = np.zeros(12)
    for x, flag in ((pitch_up, "singular_pitch"), (at_rest, "singular_denominator")):
        out = ctrl.step(x, glider.ReferencePoint.of(pd, dpd, ddpd))
        for value in (out.u, out.u_raw, out.errors, out.zeta, out.F):
            assert np.isfinite(value).all()
        assert out.flags[flag] and out.flags["singular_denominator"]
        assert out.saturated.any()
        assert np.all(out.u >= params.limits.lower) and np.all(out.u <= params.limits.upper)


def test_controller_output_fields(params):
    """The output carries the saturated and raw input, errors, zeta, V, V_A, F and flags."""
    ref = virtual_copy(load_scenario("spiral"), params, 0.02)
    ctrl = glider.BacksteppingController(params)
    x = ref.x[0] + load_scenario("spiral").start_offset
    out = ctrl.step(x, ref.at(0))
    assert out.errors[0] == pytest.approx(math.sqrt(2))
    assert out.errors[2] == pytest.approx(0.5)
    assert out.V == pytest.approx(0.5 * (out.errors[4] ** 2 + 0.25 + out.errors[1] ** 2))
    assert out.V_A == pytest.approx(out.V + 0.5 * out.zeta @ out.zeta)
    assert out.F.shape == (3, 5) and tuple(out.flags) == glider._manifest.vector("flags")


@pytest.mark.parametrize("gains, match", [
    ({"k1": 0.4}, r"k1 \* k_z = 0.2 must exceed 1/4"),
    ({"k2": 0.5}, r"k2 \* k_psi = 0.25 must exceed 1/4"),
    ({"k_xi": 0.2}, r"k3 \* k_xi = 0.2 must exceed 1/4"),
    ({"c": -0.1}, "gain c must be positive"),
    ({"eps": float("nan")}, "gain eps must be a finite number"),
    ({"kz": 1.0}, "unknown gain 'kz'"),
])
def test_bad_gains_are_refused(params, gains, match):
    with pytest.raises(glider.GainError, match=match):
        glider.BacksteppingController(params, gains=gains)


def test_bad_controller_arguments(params):
    with pytest.raises(ValueError, match="law must be one of"):
        glider.BacksteppingController(params, law="paper")
    ctrl = glider.BacksteppingController(params)
    with pytest.raises(ValueError, match=r"p_d must have shape \(4,\)"):
        ctrl.step(np.zeros(12), glider.ReferencePoint(np.zeros(3), np.zeros(4), np.zeros(4)))
    with pytest.raises(ValueError, match="ddp_d must be finite"):
        ctrl.step(np.zeros(12), glider.ReferencePoint(np.zeros(4), np.zeros(4), [0, 0, np.nan, 0]))
    with pytest.raises(TypeError, match="reference must be a glider.ReferencePoint"):
        ctrl.step(np.zeros(12), np.zeros(4))
