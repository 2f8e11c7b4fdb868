"""The dynamics: independent NumPy implementation, finite differences, Eq. 3, equilibria."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import glider
from derive import model as sym
from derive.symbols import PARAMS
from tests import reference_model
from tests.conftest import N_SAMPLES, random_input, random_state, relative_error


@pytest.fixture(scope="module")
def model(params):
    return glider.Model(params)


def test_rhs_matches_independent_numpy(model, params, rng):
    """Compiled rhs vs a NumPy model written separately from the spec, at 200 states: <= 1e-10."""
    worst = 0.0
    for _ in range(N_SAMPLES):
        x, u = random_state(rng), random_input(rng, params)
        worst = max(worst, relative_error(model.rhs(x, u), reference_model.rhs(x, u, params)))
    assert worst <= 1e-10, worst
    assert worst <= 1e-13, worst    # regression guard beside the documented 1e-10 (measured 1.4e-15)


def test_jacobians_match_central_differences(model, params, rng):
    """A, B vs central differences of the compiled rhs with per-component step scaling: <= 1e-6."""
    worst = 0.0
    for _ in range(N_SAMPLES):
        x, u = random_state(rng), random_input(rng, params)
        a, b = model.jacobians(x, u)
        for point, analytic, fd_of in ((x, a, lambda xx, u=u: model.rhs(xx, u)),
                                       (u, b, lambda uu, x=x: model.rhs(x, uu))):
            numeric = np.empty_like(analytic)
            for j in range(point.size):
                h = 1e-6 * max(1.0, abs(point[j]))
                if point is u:
                    h = 1e-6 * (params.limits.upper[j] - params.limits.lower[j])
                step = np.zeros_like(point)
                step[j] = h
                numeric[:, j] = (fd_of(point + step) - fd_of(point - step)) / (2 * h)
            worst = max(worst, relative_error(analytic, numeric))
    assert worst <= 1e-6, worst


def test_eq3_structure_symbolic():
    """Eq. 3: second derivatives in m0, rp1 (and mixed) and third in delta are structurally zero."""
    x, u, p = ca.SX.sym("x", 12), ca.SX.sym("u", 3), ca.SX.sym("p", len(PARAMS))
    accel = sym.dynamics(x, u, p)[6:12]
    vanishing = sym.input_structure_derivatives(accel, u)
    assert vanishing.shape == (6, 9) and vanishing.nnz() == 0
    f0, g = sym.input_affine_terms(accel, u)
    assert not ca.depends_on(ca.vertcat(f0, ca.vec(g)), u)


def test_eq3_structure_numeric(model, lib, params, rng):
    """The decomposition reproduces the accelerations at random inputs; the vanishing terms are 0."""
    fn = lib.function("glider_input_affine").set(p=params)
    for _ in range(N_SAMPLES):
        x, u = random_state(rng), random_input(rng, params)
        f0, g = model.input_affine(x)
        basis = np.array([u[0], u[1], u[2], u[2] ** 2])
        assert relative_error(f0 + g @ basis, model.rhs(x, u)[6:12]) <= 1e-12
        fn.inputs["x"][:], fn.inputs["u"][:] = x, u
        fn.call()
        assert np.all(fn.outputs["vanishing"] == 0.0)


def test_eq3_closed_form_coefficients(model, params, rng):
    """a_v1 sin(theta), a_v3 cos(theta), a_w2 cos(theta) of Eq. 3 (at phi = 0) and their phi forms."""
    g, m1, m3, j2, mbar = params.g, params.m1, params.m3, params.J2, params.mbar
    for _ in range(50):
        x = random_state(rng)
        phi, theta = x[3], x[4]
        _, coeff = model.input_affine(x)
        assert coeff[0, 0] == pytest.approx(-g / m1 * math.sin(theta), rel=1e-12, abs=1e-15)
        assert coeff[2, 0] == pytest.approx(g / m3 * math.cos(phi) * math.cos(theta), rel=1e-12)
        assert coeff[4, 1] == pytest.approx(-mbar * g / j2 * math.cos(phi) * math.cos(theta),
                                            rel=1e-12)
        x[3] = 0.0
        _, coeff0 = model.input_affine(x)
        assert np.allclose(coeff0[[3, 5], 1], 0.0, atol=1e-15)  # no rp1 in roll/yaw at phi = 0
        assert np.allclose(coeff0[:, 1], [0, 0, 0, 0, -mbar * g / j2 * math.cos(theta), 0])


def test_steady_glide_sanity_case(params):
    """u = (0.05 kg, 5 mm, 0): V = 0.285 m/s, theta = -26.1 deg, alpha = 2.4 deg, dz/dt = 0.136."""
    s = glider.steady_state(params, [0.05, 0.005, 0.0])
    assert round(s.speed, 3) == 0.285
    assert round(math.degrees(s.theta), 1) == -26.1
    assert round(math.degrees(s.alpha), 1) == 2.4
    assert round(s.descent_rate, 3) == 0.136
    assert s.phi == pytest.approx(0, abs=1e-12) and s.turn_rate == pytest.approx(0, abs=1e-12)
    assert s.radius == math.inf


def test_steady_spiral_sanity_case(params):
    """u = (0.05, 5 mm, 0.5 rad): radius 1.2 m, V 0.21, theta -25, phi -3.8 deg, -0.15 rad/s."""
    s = glider.steady_state(params, [0.05, 0.005, 0.5])
    assert round(s.radius, 1) == 1.2
    assert round(s.speed, 2) == 0.21
    assert round(math.degrees(s.theta)) == -25
    assert round(math.degrees(s.phi), 1) == -3.8
    assert round(s.turn_rate, 2) == -0.15


@pytest.mark.parametrize("u", [(0.05, 0.005, 0.0), (0.05, 0.005, 0.5), (-0.05, -0.005, 0.0)])
def test_long_simulation_settles_on_equilibrium(model, params, u):
    """From a perturbed start, 400 s of simulation settle on the solver's equilibrium."""
    s = glider.steady_state(params, u)
    x0 = s.x.copy()
    x0[3:6] += (0.1, 0.15, 0.0)
    x0[6:9] *= (1.3, 1.0, 0.5)
    x0[9:12] += (0.05, -0.05, 0.05)
    sol = solve_ivp(lambda t, x: model.rhs(x, u), (0, 400), x0, method="DOP853",
                    rtol=1e-10, atol=1e-12)
    end = sol.y[:, -1]
    np.testing.assert_allclose(end[[3, 4, 6, 7, 8, 9, 10, 11]],
                               s.x[[3, 4, 6, 7, 8, 9, 10, 11]], atol=1e-6)
    assert model.rhs(end, u)[5] == pytest.approx(s.turn_rate, abs=1e-6)


@pytest.mark.parametrize("bad, match", [
    (np.zeros(11), r"x must have shape \(12,\)"),
    (np.full(12, np.nan), "x must be finite"),
    ("abc", "x must be a vector of 12 real numbers"),
    ([1j] * 12, "x must be a vector of 12 real numbers, got an array of complex"),
    ([True] * 12, "x must be a vector of 12 real numbers, got an array of bool"),
    (np.array([None] * 12), "x must be a vector of 12 real numbers, got objects"),
])
def test_rhs_bad_state(model, bad, match):
    with pytest.raises(ValueError, match=match):
        model.rhs(bad, np.zeros(3))
    with pytest.raises(ValueError, match=match):
        model.jacobians(bad, np.zeros(3))


def test_bad_input_vectors(model, params):
    with pytest.raises(ValueError, match=r"u must have shape \(3,\)"):
        model.rhs(np.zeros(12), np.zeros(4))
    with pytest.raises(ValueError, match="u must be finite"):
        glider.steady_state(params, [0.05, np.inf, 0])
    with pytest.raises(ValueError, match="m0 must be nonzero"):
        glider.steady_state(params, [0.0, 0.005, 0])
    with pytest.raises(TypeError, match="params must be glider.Params"):
        glider.Model({"m1": 1})


def test_singular_pitch_is_flagged_and_finite(model):
    """cos(theta) = 0: a SingularConfigurationWarning and a finite (regularised) result."""
    x = np.zeros(12)
    x[4], x[6], x[9:12] = math.pi / 2, 0.2, (0.1, 0.1, 0.1)
    with pytest.warns(glider.SingularConfigurationWarning):
        xdot = model.rhs(x, [0.05, 0.0, 0.0])
    assert np.isfinite(xdot).all()
    with pytest.warns(glider.SingularConfigurationWarning):
        a, b = model.jacobians(x, [0.05, 0.0, 0.0])
    assert np.isfinite(a).all() and np.isfinite(b).all()


def test_rest_is_finite(model):
    """Zero velocity (undefined flow angles) gives finite dynamics and Jacobians."""
    xdot = model.rhs(np.zeros(12), [0.05, 0.0, 0.3])
    a, b = model.jacobians(np.zeros(12), [0.05, 0.0, 0.3])
    assert np.isfinite(xdot).all() and np.isfinite(a).all() and np.isfinite(b).all()
