"""The sliding mode velocity observer: convergence, noise, output-feedback tracking, design rule."""

from __future__ import annotations

import numpy as np
import pytest

import glider
from glider.observer import ObserverGains, SensorModel, VelocityObserver

SCENARIOS = ("sawtooth", "spiral", "arbitrary")
TRANSIENT = 150.0


def _rms(a):
    return float(np.sqrt(np.mean(np.asarray(a) ** 2)))


@pytest.fixture(scope="module")
def runs(params):
    out = {}
    for s in SCENARIOS:
        out[(s, "clean")] = glider.simulate(s, "bc", law="exact", params=params, feedback="observer",
                                            sensors=SensorModel.noise_free())
        out[(s, "noisy")] = glider.simulate(s, "bc", law="exact", params=params, feedback="observer")
        out[(s, "state")] = glider.simulate(s, "bc", law="exact", params=params)
    for s in ("spiral", "arbitrary"):
        out[(s, "pid-noisy")] = glider.simulate(s, "pid", params=params, feedback="observer")
    return out


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_estimate_converges_from_50_percent_error(runs, scenario):
    """Noise-free: from v_hat = 0.5 v, |v_hat - v| < 5 % of the speed for all t >= 20 s."""
    r = runs[(scenario, "clean")]
    err = np.linalg.norm(r.velocity_error, axis=1)
    speed = np.linalg.norm(r.x[:, 6:9], axis=1)
    assert err[0] == pytest.approx(0.5 * speed[0])
    late = r.t >= 20.0
    assert np.all(err[late] < 0.05 * speed[late]), (err[late] / speed[late]).max()


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_estimate_stays_bounded_with_sensor_noise(runs, scenario):
    """Default noise (0.5 deg, 0.01 rad/s, 1 cm): error bounded by 3 cm/s after 20 s, RMS < 1 cm/s."""
    r = runs[(scenario, "noisy")]
    err = np.linalg.norm(r.velocity_error, axis=1)[r.t > 20]
    assert err.max() < 0.03 and _rms(err) < 0.01


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_output_feedback_tracking_within_1p5_of_full_state(runs, scenario):
    after = runs[(scenario, "state")].t > TRANSIENT
    full = _rms(runs[(scenario, "state")].errors[after, 0])
    observed = _rms(runs[(scenario, "noisy")].errors[after, 0])
    assert observed < 1.5 * full, (observed, full)


@pytest.mark.parametrize("scenario", ["spiral", "arbitrary"])
def test_output_feedback_backstepping_beats_pid(runs, scenario):
    after = runs[(scenario, "noisy")].t > TRANSIENT
    bc = _rms(runs[(scenario, "noisy")].errors[after, 0])
    pid = _rms(runs[(scenario, "pid-noisy")].errors[after, 0])
    assert bc < pid, (bc, pid)


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_dead_reckoning_option(params, scenario):
    """Without x, y measurements (dead reckoning from R v_hat): the velocity still converges
    (noise-free, 5 % of the speed after 20 s), the position estimate drifts by a bounded amount
    (the integral of the initial velocity error, under 0.5 m), and the true planar error after
    the transient stays below 0.5 m RMS."""
    r = glider.simulate(scenario, "bc", law="exact", params=params, feedback="dead-reckoning",
                        sensors=SensorModel.noise_free())
    assert r.controller == "bc-exact+dr"
    late = r.t >= 20.0
    err = np.linalg.norm(r.velocity_error, axis=1)
    assert np.all(err[late] < 0.05 * np.linalg.norm(r.x[late, 6:9], axis=1))
    drift = np.hypot(*(r.x_hat[:, :2] - r.x[:, :2]).T)
    assert drift[0] == 0.0 and 0.05 < drift.max() < 0.5
    true_planar = np.hypot(*(r.x[:, :2] - r.reference.pose[:, :2]).T)
    assert _rms(true_planar[r.t > TRANSIENT]) < 0.5


def test_plain_sign_injection_converges_but_chatters(params):
    """layer = 0 (sign injection): still converges noise-free, with a rougher estimate."""
    gains = ObserverGains(0.3, 0.3, 0.0)
    sign = glider.simulate("spiral", "bc", params=params, feedback="observer", duration=60.0,
                           sensors=SensorModel.noise_free(), observer_gains=gains)
    layer = glider.simulate("spiral", "bc", params=params, feedback="observer", duration=60.0,
                            sensors=SensorModel.noise_free())
    late = sign.t > 20
    speed = np.linalg.norm(sign.x[late, 6:9], axis=1)
    assert np.all(np.linalg.norm(sign.velocity_error[late], axis=1) < 0.05 * speed)
    roughness = [np.abs(np.diff(r.x_hat[late, 6:9], n=2, axis=0)).mean() for r in (sign, layer)]
    assert roughness[0] > 3 * roughness[1]


def test_design_rule_velocity_error_dynamics_contract(params, lib):
    """The log-norm mu of R A_vv R^T + R' R^T is negative on the steady glides and spirals of the
    envelope, so any lambda2/lambda1 > 0 converges there, at a rate of at least lambda2/lambda1."""
    fn = lib.function("glider_observer_design").set(p=params)
    worst = -np.inf
    for m0 in (-0.1, -0.05, 0.05, 0.1):
        for delta in (-1.0, -0.5, 0.0, 0.5, 1.0):
            u = np.array([m0, 0.07 * m0, delta])
            s = glider.steady_state(params, u)
            m = fn(x=s.x, u=u)["M"]
            worst = max(worst, np.linalg.eigvalsh(0.5 * (m + m.T)).max())
    assert worst < 0


def test_sensor_model_noise_is_seeded_and_scaled():
    model = SensorModel.default(seed=3)
    a, b = model.noise(2000), SensorModel.default(seed=3).noise(2000)
    np.testing.assert_array_equal(a, b)
    assert np.all(a[:, :2] == 0)                                    # x, y known
    # against the constructor's fields, not model.sigma (which could mix them up): z, angles, rates
    expected = np.r_[model.depth_noise, [model.angle_noise] * 3, [model.rate_noise] * 3]
    np.testing.assert_allclose(a.std(axis=0)[2:], expected, rtol=0.1)
    distinct = SensorModel(angle_noise=0.02, rate_noise=0.05, depth_noise=0.1, seed=5)
    c = distinct.noise(2000)
    assert np.all(c[:, :2] == 0)
    np.testing.assert_allclose(c.std(axis=0)[2:], np.r_[0.1, [0.02] * 3, [0.05] * 3], rtol=0.1)
    biased = SensorModel(0, 0, 0, bias=np.r_[np.zeros(6), 0.01, 0, 0])
    assert np.all(biased.noise(5)[:, 6] == 0.01)


def test_bad_observer_gains(params):
    with pytest.raises(glider.GainError, match="lambda1 and lambda2 must be positive"):
        VelocityObserver(params, ObserverGains(0.0, 0.3, 0.03))
    with pytest.raises(glider.GainError, match="layer must be >= 0"):
        VelocityObserver(params, ObserverGains(0.3, 0.3, -1.0))
    with pytest.raises(ValueError, match="feedback must be one of"):
        glider.simulate("spiral", feedback="kalman")


def test_the_observer_refuses_a_period_and_an_input_it_cannot_step(params):
    """The observer's step is one RK4 step of the vehicle's velocity: a period above
    MAX_OBSERVER_DT (at 1e6 s its estimate reached 1e42 m/s, at 1 s nan within five periods) and an
    applied input outside the limits (1e300 kg gave nan) are ArgumentErrors naming them. At the
    longest period the estimate converges from half the velocity to within 2 cm/s of it (1.3 cm/s
    below in u: the measurement held over the period lags the glide by 6 cm, twice the boundary
    layer); at 0.02 s to within 0.1 mm/s."""
    from glider.observer import MAX_OBSERVER_DT

    s = glider.steady_state(params, [0.05, 0.005, 0.0])
    y = np.r_[s.x[:6], s.x[9:]]
    ob = VelocityObserver(params)
    drift = glider.Model(params).rhs(s.x, s.u)[:3]     # the steady glide, measured each period
    for dt, within in ((MAX_OBSERVER_DT, 0.02), (0.02, 1e-4)):
        ob.start(s.x, np.zeros(9), 0.5)                # half the velocity
        for k in range(1, int(round(40 / dt)) + 1):
            ob.step(np.r_[s.x[:3] + drift * k * dt, y[3:]], s.u, dt)
        assert np.max(np.abs(ob.z_hat[3:] - s.x[6:9])) < within
    for dt, match in ((1e6, "dt = 1e\\+06 s is longer than the observer's longest period"),
                      (True, "dt must be a positive"), (float("nan"), "dt must be a positive")):
        with pytest.raises(glider.ArgumentError, match=match):
            ob.step(y, s.u, dt)
    for u in ([1e300, 0.0, 0.0], [0.0, 0.05, 0.0], [0.0, 0.0, 2.0]):
        with pytest.raises(glider.ArgumentError, match="u: the applied .* is outside vehicle default's"):
            ob.step(y, u, 0.02)
