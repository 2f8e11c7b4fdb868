"""The PID baseline: each channel's sign derived from the model, anti-windup, the psi_e seam."""

from __future__ import annotations

import math

import numpy as np
import pytest

import glider
from glider.errors import ArgumentTypeError
from glider.pid import PIDChannel, PIDController, PIDGains
from tests.oracles import PIDOracle


@pytest.fixture(scope="module")
def glide(params):
    return glider.steady_state(params, [0.05, 0.005, 0.3])


def case_with(z_e=0.0, xi=0.0, psi_e=0.0):
    """A level state (theta = psi = 0) and a reference 1 m away on the bearing -psi_e, so that
    the tracking errors are exactly z_e, xi (= theta_e, since tanh(theta) = 0) and psi_e."""
    x = np.zeros(12)
    x[6] = 0.3
    pd = np.array([math.cos(-psi_e), math.sin(-psi_e), -z_e, -xi])
    return x, glider.ReferencePoint(pd, np.zeros(4), np.zeros(4))


def test_case_construction_gives_the_errors(params):
    x, ref = case_with(z_e=0.01, xi=0.05, psi_e=0.2)
    e = glider.BacksteppingController(params).step(x, ref).errors
    np.testing.assert_allclose(e[[1, 2, 4]], [0.2, 0.01, 0.05], rtol=1e-12)


def test_z_e_channel_reduces_depth_error(params, glide):
    """z_e > 0 (robot below target): m0 goes negative, and d2z/dt2 grows with m0, so z_e falls."""
    u = PIDController(params).step(*case_with(z_e=0.01), 0.02).u
    assert u[0] < 0 and u[1] == 0 and u[2] == 0
    model = glider.Model(params)
    _, g = model.input_affine(glide.x)
    x = glide.x
    # d2z/dt2 per kg of m0 = (R dv'/dm0)_z: the change of dz/dt when v moves along dv'/dm0.
    dz_dm0 = (model.rhs(x + np.r_[np.zeros(6), 1e-6 * g[0:3, 0], np.zeros(3)], glide.u)[2]
              - model.rhs(x, glide.u)[2]) / 1e-6
    assert dz_dm0 > 0


def test_xi_channel_reduces_hybrid_error(params, glide):
    """xi > 0 (nose above its target): rp1 goes forward, which pitches the nose down."""
    u = PIDController(params).step(*case_with(xi=0.05), 0.02).u
    assert u[1] > 0 and u[0] == 0 and u[2] == 0
    _, g = glider.Model(params).input_affine(glide.x)
    assert g[4, 1] < 0      # d(w2')/d rp1 < 0: theta' decreases, so theta_e and xi decrease


def test_psi_e_channel_reduces_heading_error(params, glide):
    """psi_e > 0 (heading right of the target direction): delta > 0 turns to port (psi falls)."""
    u = PIDController(params).step(*case_with(psi_e=0.2), 0.02).u
    assert u[2] > 0 and u[0] == 0 and u[1] == 0
    _, g = glider.Model(params).input_affine(glide.x)
    assert g[5, 2] < 0      # d(w3')/d delta < 0


def test_closed_loop_depth_offset_shrinks(params):
    """The paper PID around the plant from a 0.3 m depth offset drives z_e toward zero (it then
    overshoots: kd = 0 and m0 saturates, which is the paper's tuning on this model)."""
    start = glider.steady_state(params, [0.05, 0.005, 0.0]).x.copy()
    start[2] += 0.3
    r = glider.simulate("sawtooth", "pid", params=params, duration=15.0, start=start)
    assert r.errors[0, 2] == pytest.approx(0.3)
    z_e = r.errors[:, 2]
    assert np.all(np.diff(z_e[: 100]) < 0)          # falling over the first 2 s
    assert z_e.min() < 0.05


def test_anti_windup_stops_integrating_in_saturation(params):
    ctrl = PIDController(params)
    for _ in range(500):
        out = ctrl.step(*case_with(z_e=1.0), 0.02)   # drives m0 to its lower limit
    assert out.u[0] == params.limits.m0[0] and out.u_raw[0] < out.u[0]
    assert ctrl.state[0] == 0.0                       # saturated from the first step: clamped
    assert ctrl.step(*case_with(z_e=-0.001), 0.02).u[0] > params.limits.m0[0]  # leaves saturation
    ctrl.reset()
    assert not ctrl.state.any()


def test_psi_e_derivative_does_not_jump_across_the_seam(params):
    gains = PIDGains(psi_e=PIDChannel(0, 0, 1.0), xi=PIDChannel(0, 0, 0), z_e=PIDChannel(0, 0, 0))
    ctrl = PIDController(params, gains)
    ctrl.step(*case_with(psi_e=math.pi - 0.01), 0.02)
    u = ctrl.step(*case_with(psi_e=-math.pi + 0.01), 0.02).u
    assert u[2] == pytest.approx(0.02 / 0.02)              # +0.02 rad in 0.02 s, not -2 pi


@pytest.mark.parametrize("gain_set", ["paper", "retuned"])
def test_generated_pid_matches_numpy_oracle(params, rng, gain_set):
    """The generated PID (with its explicit memory) against the NumPy oracle of tests/oracles.py,
    fed the errors the generated tracking computes, over 400 random periods that saturate."""
    from tests.conftest import random_state
    from tests.samplers import random_reference

    ctrl = PIDController(params, gain_set)
    oracle = PIDOracle(ctrl.gains.matrix(), params.limits.lower, params.limits.upper)
    worst = 0.0
    for _ in range(400):
        x = random_state(rng)
        ref = glider.ReferencePoint(*random_reference(rng, x))
        out = ctrl.step(x, ref, 0.02)
        u, u_raw = oracle.step(out.errors, 0.02)
        worst = max(worst, np.abs(out.u - u).max(), np.abs(out.u_raw - u_raw).max())
        assert np.array_equal(out.saturated, u != u_raw)
    assert worst <= 1e-12, worst


def test_packaged_gains_and_errors(tmp_path):
    paper = PIDGains.load("paper")
    assert (paper.psi_e.kp, paper.xi.ki, paper.z_e.kp) == (1.0, 0.036, 10.0)
    retuned = PIDGains.load("retuned")
    assert retuned.name == "retuned" and retuned.z_e.kp > 0
    bad = tmp_path / "g.toml"
    bad.write_text("[pid.mine]\nz_e = { kp = 1, ki = 0, kd = 0 }\nxi = { kp = 1, ki = 0, kd = 0 }\n"
                   "psi_e = { kp = 1, ki = 0, kd = -1 }\n")
    with pytest.raises(glider.GainFileError,
                       match=r"g.toml: \[pid.mine.psi_e.kd\] must be a finite non-negative"):
        PIDGains.load("mine", bad)
    with pytest.raises(glider.GainFileError, match=r"\[pid.other\] no such table"):
        PIDGains.load("other", bad)
    bad.write_text("[pid.mine]\nz_e = { kp = 1, ki = 0, kd = 0 }\n")
    with pytest.raises(glider.GainFileError, match=r"\[pid.mine.xi\] missing"):
        PIDGains.load("mine", bad)


def test_gains_built_in_python_are_checked_as_a_gain_file_is():
    """PIDGains made with its constructor is validated as a gain file's table: a negative gain
    (which turns the channel's sign: a dive while too deep), a non-finite one, a channel that is
    not a PIDChannel, a name that is not text, are refused naming them; the tuner's own arguments
    too."""
    from glider.tune import tune_pid

    ok = PIDChannel(1.0, 0.0, 0.0)
    for channel, bad, match in (
            ("z_e", PIDChannel(-5.0, 0.0, 0.0), r"PID gain z_e.kp must be a finite non-negative"),
            ("xi", PIDChannel(1.0, math.nan, 0.0), r"PID gain xi.ki must be"),
            ("psi_e", PIDChannel(1.0, 0.0, True), r"PID gain psi_e.kd must be")):
        with pytest.raises(glider.GainError, match=match):
            PIDGains(**{**dict(psi_e=ok, xi=ok, z_e=ok), channel: bad})
    with pytest.raises(ArgumentTypeError, match="PIDGains xi must be a PIDChannel"):
        PIDGains(psi_e=ok, xi=(1.0, 0.0, 0.0), z_e=ok)
    with pytest.raises(ArgumentTypeError, match="PIDGains name must be a str"):
        PIDGains(psi_e=ok, xi=ok, z_e=ok, name=3)
    assert PIDGains(psi_e=ok, xi=ok, z_e=PIDChannel(np.float64(5.0), 0, 0)).z_e.kp == 5.0
    for bad in (0, -5, math.nan, True, 1.5):
        with pytest.raises(glider.ArgumentError, match="max_evaluations must be a positive integer"):
            tune_pid("spiral", max_evaluations=bad, progress=False)
    with pytest.raises(ArgumentTypeError, match="start must be PIDGains"):
        tune_pid("spiral", start="paper", max_evaluations=1, progress=False)
