"""The identification manoeuvre (glider.identify; docs/robust.md, section 11): the flight and its
replay agree, the guard undoes a step that would leave the envelope, the fit finds the plant's
trim pitch, and the robust law's pitch_ratio scales the pitch reference it tracks."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import glider
from glider import RobustGains
from glider._manifest import vector
from glider._native import function
from glider.errors import ArgumentError, ArgumentTypeError, GainError
from glider.feasibility import steady_conditions
from glider.field import Actuators, Current
from glider.identify import FITTED, Manoeuvre, fit, fly, pitch_ratio, response
from glider.observer import SensorModel
from glider.scenario import load_scenario

SPIRAL = np.array([0.05, 0.005, 0.5])


def test_the_flight_replayed_on_its_own_vehicle_is_its_log(params):
    """Noise-free sensors, the nominal vehicle: the fit's replay of the logged inputs (one RK4 step
    per sample) reproduces the flight (five per sample, with the actuators' ramps) to within a
    small fraction of the sensors' noise, and before the first step the glide is steady."""
    flight = fly(params, SPIRAL, sensors=SensorModel.noise_free(), actuators=Actuators.of(params))
    replay = response(params, flight)
    assert flight.guarded_at is None and flight.u.shape == (900, 3) and flight.y.shape == (900, 9)
    sigma = SensorModel.default().sigma
    for i in (3, 4, 6, 7, 8):                      # phi, theta, w1, w2, w3
        assert np.max(np.abs(replay[:, i] - flight.y[:, i])) < 0.1 * sigma[i]
    depth = (replay[:, 2] - replay[0, 2]) - (flight.y[:, 2] - flight.y[0, 2])
    assert np.max(np.abs(depth)) < 0.1 * sigma[2]
    assert np.ptp(flight.y[:85, 4]) < 1e-9                          # steady pitch before 9 s
    assert np.ptp(flight.y[100:, 4]) > math.radians(1)              # the steps move it
    # the steps reached the actuators, at their rates and within their limits: buoyancy 1.25x
    # from 9 s, the movable mass to its 7 mm limit, the tail by a quarter of its limit
    assert flight.u[0, 0] == pytest.approx(0.05) and flight.u[-1, 0] == pytest.approx(0.0625)
    assert flight.u[-1, 1] == pytest.approx(0.007) == params.limits.upper[1]
    assert flight.u[-1, 2] == pytest.approx(0.5 - 0.25 * params.limits.upper[2])
    assert 0.05 < flight.u[92, 0] < 0.0625                         # mid-ramp at 9.2 s


def test_the_guard_undoes_a_step_that_would_leave_the_envelope(params):
    """A movable-mass step to its limit (1.4x) pitches the glider down by about 14 deg: with a guard of 5 deg
    every input returns to the glide's once pitch has moved that far, and the glider comes back to
    its glide; with the guard out of the way the step runs to the end."""
    hard = Manoeuvre(steps=((9.0, 1, 0.3),), guard=math.radians(5))
    flight = fly(params, SPIRAL, hard, sensors=SensorModel.noise_free(),
                 actuators=Actuators.of(params))
    assert flight.guarded_at is not None and 9.0 < flight.guarded_at < 30.0
    k = int(flight.guarded_at / hard.dt)
    assert np.max(np.abs(flight.y[: k + 1, 4] - flight.y[0, 4])) < math.radians(5) + 0.005
    assert np.max(np.abs(flight.u[-1] - SPIRAL)) < 1e-12            # back at the glide's inputs
    assert abs(flight.y[-1, 4] - flight.y[0, 4]) < math.radians(1)
    free = fly(params, SPIRAL, dataclasses.replace(hard, guard=math.radians(80)),
               sensors=SensorModel.noise_free(), actuators=Actuators.of(params))
    assert free.guarded_at is None and np.ptp(free.y[:, 4]) > math.radians(10)
    assert free.u[-1, 1] == pytest.approx(0.007)


def test_the_fit_finds_the_plants_trim_pitch(params):
    """A plant with 15 % less lift slope, 15 % more drag at zero lift and a 10 % larger m3 trims for
    the copy's spiral about a degree and a half flatter than the copy. Fitted to the manoeuvre (the packaged
    sensors' noise, seeded; a 2 cm/s current, which changes nothing the fit sees), the vehicle's
    trim pitch ratio is within a quarter of the plant's own (about 15 % at this seed; the campaign's
    median error is about that) and of the right sign; the nominal vehicle's
    own flight fits to factors near zero."""
    plant = params.replace(m3=params.m3 * 1.1, C_L_a=params.C_L_a * 0.85, C_D0=params.C_D0 * 1.15)
    conditions = [SPIRAL]
    truth = pitch_ratio(plant, params, conditions)
    theta = glider.steady_state(params, SPIRAL).theta
    assert abs(truth * theta) > math.radians(1.0)
    flight = fly(plant, SPIRAL, sensors=SensorModel.default(seed=3), actuators=Actuators.of(params),
                 current=Current(uniform=(0.02, 0.0, 0.0)))
    found = fit(params, flight)
    assert 0.9 < found.rms < 1.1                                  # down to the sensors' noise
    estimate = pitch_ratio(found.params, params, conditions)
    assert estimate * truth > 0 and abs(estimate - truth) < 0.25 * abs(truth)
    assert pitch_ratio(params, params, conditions) == pytest.approx(0.0, abs=1e-9)
    nominal = fit(params, fly(params, SPIRAL, sensors=SensorModel.default(seed=4),
                              actuators=Actuators.of(params)))
    assert abs(pitch_ratio(nominal.params, params, conditions)) < 0.2 * abs(truth)
    assert len(nominal.log_factors) == len(FITTED)


def test_the_ratio_is_over_the_scenarios_steady_glides(params):
    """The sawtooth's glides down and up give one ratio each; the ratio is their median;
    no condition, no ratio."""
    plant = params.replace(m3=params.m3 * 1.1)
    conditions = steady_conditions(load_scenario("sawtooth"))
    each = [pitch_ratio(plant, params, [u]) for u in conditions]
    assert len(conditions) == 2 and pitch_ratio(plant, params, conditions) == pytest.approx(
        float(np.median(each)))
    assert each[0] != each[1] and pitch_ratio(plant, params, []) == 0.0


def test_a_trim_near_the_limits_keeps_the_copys_pitch(params):
    """With max_margin, a plant whose trim for one of the copy's glides takes more than that share
    of an input's half-range (10 % larger m3 and a 17 % lighter movable mass: the movable mass at
    about 97 % of its 7 mm) gives the ratio 0, the copy's pitch; within the margin, or without
    one, its own ratio; a trim beyond the limits gives 0 whatever the margin."""
    from glider.feasibility import closest_trim
    from glider.identify import MAX_MARGIN

    edge = params.replace(m3=params.m3 * 1.1, mbar=params.mbar * 0.83)
    trim = closest_trim(edge, params, SPIRAL)
    assert trim.feasible and 0.96 < trim.margin < 0.98 and trim.margin > MAX_MARGIN
    own = pitch_ratio(edge, params, [SPIRAL])
    assert abs(own) > 0.005
    assert pitch_ratio(edge, params, [SPIRAL], max_margin=MAX_MARGIN) == 0.0
    assert pitch_ratio(edge, params, [SPIRAL], max_margin=0.98) == own
    inside = params.replace(m3=params.m3 * 1.1)
    assert closest_trim(inside, params, SPIRAL).margin < MAX_MARGIN
    assert pitch_ratio(inside, params, [SPIRAL], max_margin=MAX_MARGIN) == pitch_ratio(
        inside, params, [SPIRAL])
    beyond = params.replace(m3=params.m3 * 1.1, mbar=params.mbar * 0.75)
    assert not closest_trim(beyond, params, SPIRAL).feasible
    assert pitch_ratio(beyond, params, [SPIRAL]) != 0.0
    assert pitch_ratio(beyond, params, [SPIRAL], max_margin=1.0) == 0.0
    for bad in (0.0, 1.5, math.nan, "0.9"):
        with pytest.raises(ArgumentError, match="max_margin"):
            pitch_ratio(edge, params, [SPIRAL], max_margin=bad)


def test_pitch_ratio_scales_the_pitch_reference_the_law_tracks(params):
    """glider_controller_robust with pitch_ratio r is the law with r = 0 given the reference's pitch,
    and its rates, times 1 + r; the other entries of the reference are its own."""
    x = glider.steady_state(params, SPIRAL).x
    target = np.array([x[0] + 0.5, x[1] - 0.2, x[2] + 0.1, x[4] + 0.05])
    rates, accel = np.array([0.2, 0.1, 0.05, 0.01]), np.array([0.01, -0.02, 0.0, 0.003])
    memory = np.zeros(len(vector("robust_state")))
    r = -0.07

    def law(ratio, scale):
        g = dataclasses.replace(RobustGains.default(), pitch_ratio=ratio)
        fn = function("glider_controller_robust", p=params, gains=glider.BacksteppingGains.default(),
                      robust_gains=g)
        s = np.array([1, 1, 1, scale])
        return fn.evaluate(x=x, pd=target * s, dpd=rates * s, ddpd=accel * s, dt=0.02,
                           robust_state=memory, u_ref=SPIRAL)

    scaled, given = law(r, 1.0), law(0.0, 1.0 + r)
    for key in ("u", "u_raw", "errors", "zeta"):
        np.testing.assert_allclose(scaled[key], given[key], rtol=1e-12, atol=1e-15)
    assert abs(scaled["errors"][3] - law(0.0, 1.0)["errors"][3]) > 1e-4


def test_bad_settings_are_refused():
    with pytest.raises(GainError, match="pitch_ratio"):
        dataclasses.replace(RobustGains.default(), pitch_ratio=0.6).validate()
    assert dataclasses.replace(RobustGains.default(), pitch_ratio=-0.3).validate().pitch_ratio == -0.3
    assert RobustGains.default().pitch_ratio == 0.0
    with pytest.raises(ArgumentError, match="guard"):
        Manoeuvre(guard=0.0)
    with pytest.raises(ArgumentError, match="whole number"):
        Manoeuvre(dt=0.05, control_dt=0.03)
    with pytest.raises(ArgumentError, match="steps"):
        Manoeuvre(steps=((100.0, 0, 0.2),))
    with pytest.raises(ArgumentError, match="steps"):
        Manoeuvre(steps=((10.0, 0, 0.0),))
    with pytest.raises(ArgumentError, match="prior"):
        fit(glider.load_params(), None, prior=-1.0)
    with pytest.raises(ArgumentTypeError, match="flight must be a Flight"):
        fit(glider.load_params(), None)
    with pytest.raises(ArgumentError, match="steps"):
        Manoeuvre(steps=((1.0, True, 0.1),))                 # a bool is not an input index
    with pytest.raises(ArgumentError, match="steps"):
        Manoeuvre(steps=5)
    with pytest.raises(ArgumentError, match="whole number"):
        Manoeuvre(duration=2.04)
    with pytest.raises(ArgumentError, match="u0"):
        fly(glider.load_params(), [0.05, 0.005])


def test_a_sweep_with_identify_gives_each_case_its_fitted_ratio(params, tmp_path):
    """``[identify]`` in a sweep: each case flies the manoeuvre on its own plant (seeded apart from
    the run's sensors), its robust loop tracks the fitted pitch_ratio, the store's inputs keep it,
    and the same spec without the table runs the copy's pitch; bad tables name their key."""
    from glider.batch import (
        case_options,
        case_pitch_ratio,
        make_case,
        nominal_start,
        parse_sweep_spec,
        run_sweep,
    )
    from glider.errors import SweepSpecError
    from glider.store import open_store

    base = {"scenario": "spiral", "runs": 2, "seed": 6, "duration": 40.0, "actuators": "vehicle",
            "controllers": ["bc-robust"], "params_rel_std": {"C_L_a": 0.1, "m3": 0.1}}
    spec = parse_sweep_spec({**base, "identify": {}})
    assert spec.identify == 0.1 and spec.identify_gate is None          # glider.identify.GATE
    assert parse_sweep_spec({**base, "identify": {"gate": 0}}).identify_gate == 0.0
    case = make_case(spec, params, nominal_start(params, load_scenario("spiral")), 1)
    ratio = case_pitch_ratio(spec, params, case)
    plant_own = pitch_ratio(case.plant_params, params, [SPIRAL])
    assert abs(plant_own) > 0.03 and abs(ratio - plant_own) < 0.3 * abs(plant_own)
    assert case_options(spec, params, case, pitch_ratio=ratio).robust_gains["pitch_ratio"] == ratio
    assert case_options(spec, params, case, pitch_ratio=math.nan).robust_gains["pitch_ratio"] == 0.0
    result = run_sweep(spec, params, workers=1, progress=False, store=tmp_path / "c")
    inputs = open_store(tmp_path / "c")["inputs"]
    assert list(inputs["input"].values[-2:]) == ["pitch_ratio", "identified"]
    assert float(inputs[1, -2]) == ratio and list(inputs[:, -1].values) == [1.0, 1.0]
    first = make_case(spec, params, nominal_start(params, load_scenario("spiral")), 0)
    assert float(inputs[0, -2]) * pitch_ratio(first.plant_params, params, [SPIRAL]) > 0
    plain = run_sweep(parse_sweep_spec(base), params, workers=1, progress=False, store=tmp_path / "p")
    assert "pitch_ratio" not in list(open_store(tmp_path / "p")["inputs"]["input"].values)
    loop = spec.loops[0]
    assert not np.array_equal(plain.metrics["final_rho_e"][loop], result.metrics["final_rho_e"][loop])
    for bad, key in (({"identify": 0.1}, "identify"), ({"identify": {"prior": 0.0}}, "identify.prior"),
                     ({"identify": {"priors": 0.1}}, "identify.priors"),
                     ({"identify": {"gate": -1}}, "identify.gate"),
                     ({"identify": {"gate": True}}, "identify.gate"),
                     ({"identify": {}, "controllers": ["bc-exact"]}, "identify"),
                     ({"identify": {}, "robust_gains": {"pitch_ratio": 0.1}}, "robust_gains.pitch_ratio")):
        with pytest.raises(SweepSpecError, match=rf"spec\.toml.*\[{key}\]"):
            parse_sweep_spec({**base, **bad}, "spec.toml")


def test_a_fit_that_does_not_explain_its_flight_is_not_used(params):
    """A pitch-rate gyro off by 0.05 rad/s (a fault the model has no term for) leaves the fit's
    weighted residual at about twice the sensors' noise: identified_ratio refuses it (a sweep's
    case then gets NaN, the law keeps the copy's pitch and the store's ``identified`` is 0). A fit
    cut short by its budget says so; the healthy sensors' fit is used."""
    from glider.errors import GliderError, IdentificationError
    from glider.identify import MAX_RMS, identified_ratio

    spiral = load_scenario("spiral")
    faulty = dataclasses.replace(SensorModel.default(seed=5), bias=np.eye(9)[7] * 0.05)
    flight = fly(params, SPIRAL, sensors=faulty, actuators=Actuators.of(params))
    found = fit(params, flight)
    assert found.converged and found.rms > MAX_RMS
    with pytest.raises(IdentificationError, match=r"residual is 2\.\d+, above 1\.5"):
        identified_ratio(params, params, spiral, sensors=faulty, actuators=Actuators.of(params))
    ratio, healthy = identified_ratio(params, params, spiral, sensors=SensorModel.default(seed=5),
                                      actuators=Actuators.of(params), gate=0)
    assert healthy.converged and healthy.rms < 1.1 and abs(ratio) < 0.05
    # the copy's own trims take 0.71 of the movable mass's half-range: a margin below it keeps the
    # copy's pitch, the same fit (the gate off, which would hold this noise-sized ratio too)
    held, same = identified_ratio(params, params, spiral, sensors=SensorModel.default(seed=5),
                                  actuators=Actuators.of(params), max_margin=0.5, gate=0)
    assert ratio != 0.0 == held and np.array_equal(same.log_factors, healthy.log_factors)
    assert not fit(params, flight, max_evaluations=2).converged
    assert issubclass(IdentificationError, GliderError)     # a sweep's case: NaN, identified 0


def test_another_configuration_is_refused_by_name():
    """The fit knows the paper configuration's parameters: a vehicle of another configuration is
    refused before any run, naming the sweep's key, and by the fit itself."""
    from glider.batch import check_vehicle, parse_sweep_spec
    from glider.errors import SweepSpecError

    rogue = glider.load_params("rogue")
    spec = parse_sweep_spec({"scenario": "spiral", "runs": 1, "identify": {}, "controllers": ["bc-robust"]})
    with pytest.raises(SweepSpecError, match=r"spec\.toml.*\[identify\].*rogue.*'glide'"):
        check_vehicle(spec, rogue, "spec.toml")
    with pytest.raises(ArgumentError, match="identify: .*configuration"):
        check_vehicle(spec, rogue)
    check_vehicle(spec, glider.load_params())
    with pytest.raises(ArgumentError, match="paper configuration"):
        fit(rogue, None)


def test_the_gate_holds_a_ratio_not_told_apart_from_the_noise(params):
    """The nominal vehicle's own manoeuvre fits to a ratio of about one spread from the sensors'
    noise (ratio_spread: the fit's noise covariance through the trim's pitch); identified_ratio
    holds it at 0. The spread's linearisation (the trim equations differentiated implicitly) is
    the finite difference of the whole pitch_ratio over the 23 factors, to 2 %. A plant with 15 %
    less lift slope keeps its ratio, many spreads away; the gate is checked by name."""
    from glider.identify import GATE, MAX_MARGIN, _fitted_params, identified_ratio, ratio_spread

    spiral = load_scenario("spiral")
    conditions = steady_conditions(spiral)
    found = fit(params, fly(params, SPIRAL, sensors=SensorModel.default(seed=5),
                            actuators=Actuators.of(params)))
    free = pitch_ratio(found.params, params, conditions, MAX_MARGIN)
    spread = ratio_spread(found, params, conditions, MAX_MARGIN)
    assert found.noise_covariance.shape == (23, 23)
    assert np.all(np.linalg.eigvalsh(found.noise_covariance) > -1e-12)
    assert 0.002 < spread < 0.02 and 0 < abs(free) <= GATE * spread
    held, same = identified_ratio(params, params, spiral, sensors=SensorModel.default(seed=5),
                                  actuators=Actuators.of(params))
    assert held == 0.0 and np.array_equal(same.log_factors, found.log_factors)

    step = 1e-3
    gradient = np.array([(pitch_ratio(_fitted_params(params, found.log_factors + step * e), params,
                                      conditions)
                          - pitch_ratio(_fitted_params(params, found.log_factors - step * e), params,
                                        conditions)) / (2 * step) for e in np.eye(len(FITTED))])
    assert spread == pytest.approx(math.sqrt(gradient @ found.noise_covariance @ gradient), rel=0.02)
    assert ratio_spread(found, params, []) == 0.0 == pitch_ratio(found.params, params, [])

    plant = params.replace(C_L_a=params.C_L_a * 0.85)
    kept, other = identified_ratio(plant, params, spiral, sensors=SensorModel.default(seed=3),
                                   actuators=Actuators.of(params))
    assert kept == pytest.approx(pitch_ratio(other.params, params, conditions, MAX_MARGIN), abs=1e-15)
    assert abs(kept) > 3 * GATE * ratio_spread(other, params, conditions, MAX_MARGIN)
    for bad in (-1.0, math.nan, True):
        with pytest.raises(ArgumentError, match="gate"):
            identified_ratio(params, params, spiral, gate=bad)
    with pytest.raises(ArgumentTypeError, match="found must be an Identified"):
        ratio_spread(params, params, conditions)


def test_bad_flights_and_fits_without_a_spread_are_refused_by_name(params):
    """A log with a missing sample, the wrong shapes or no period is refused naming the field; a
    step in the log's first sample (which the replay takes for the glide) is refused; a fit whose
    candidate vehicles cannot be flown through the log (its first input has no steady glide) is
    an IdentificationError, not a covariance of a 1e3 stand-in residual; a median glide whose trim
    is not feasible has no spread from the trim equations (inf: the ratio would be held); the
    vehicles are type-checked by name."""
    from glider.errors import IdentificationError
    from glider.identify import Identified, _fitted_params, identified_ratio, ratio_spread

    short = Manoeuvre(duration=20.0, steps=((2.0, 0, 0.125), (8.0, 1, 0.35), (14.0, 2, -0.25)))
    flight = fly(params, SPIRAL, short, sensors=SensorModel.default(seed=1), actuators=Actuators.of(params))
    y = flight.y.copy()
    y[50, 4] = math.nan
    for change, message in ((dict(y=y), r"Flight y is not finite at sample 50"),
                            (dict(sigma=np.ones(3)), "Flight sigma must be 9"),
                            (dict(u=flight.u[:10]), "as many samples"),
                            (dict(u=flight.u[:, :2]), r"Flight u must be an \(n, 3\)"),
                            (dict(dt=0.0), "Flight dt must be positive"),
                            (dict(u="log"), "Flight u must be an array of numbers")):
        with pytest.raises(ArgumentError, match=message):
            dataclasses.replace(flight, **change)
    with pytest.raises(ArgumentError, match=r"time from dt \(0.1 s\)"):
        Manoeuvre(steps=((0.0, 0, 0.125),))
    Manoeuvre(steps=((0.1, 0, 0.125),))

    u = flight.u.copy()
    u[0] = 0.0                                   # neutral: no glide to start the replay from
    with pytest.raises(IdentificationError, match="cannot be flown through"):
        fit(params, dataclasses.replace(flight, u=u))

    x = np.zeros(len(FITTED))
    x[FITTED.index("m3")], x[FITTED.index("mbar")] = math.log(1.1), math.log(0.75)
    heavy = Identified(_fitted_params(params, x), x, 0.0, 1.0, True, np.eye(len(FITTED)) * 1e-4)
    assert math.isinf(ratio_spread(heavy, params, [SPIRAL]))          # no feasible trim
    assert math.isfinite(ratio_spread(dataclasses.replace(heavy, params=params, log_factors=0 * x),
                                      params, [SPIRAL]))

    spiral = load_scenario("spiral")
    with pytest.raises(ArgumentTypeError, match="params must be a Params"):
        identified_ratio(params, "default", spiral)
    with pytest.raises(ArgumentTypeError, match="plant must be a Params"):
        identified_ratio(None, params, spiral)
    with pytest.raises(ArgumentTypeError, match="fitted must be a Params"):
        pitch_ratio(None, params, [SPIRAL])


def test_a_climb_is_stepped_as_the_mirror_of_a_dive(params):
    """From a climb turning left (every input below 0) each step is the mirror of the dive's (the
    stand-in's limits are symmetric), so that the buoyancy and mass steps steepen the glide rather
    than level it; the guard, which undid the mirror-less manoeuvre at 41 s, lets it run."""
    lower, upper = params.limits.lower, params.limits.upper
    m = Manoeuvre()
    np.testing.assert_array_equal(m.commands(-SPIRAL, lower, upper), -m.commands(SPIRAL, lower, upper))
    climb = fly(params, -SPIRAL, sensors=SensorModel.default(seed=1), actuators=Actuators.of(params))
    assert climb.guarded_at is None
    np.testing.assert_allclose(climb.u[-1], -np.array([0.0625, 0.007, 0.5 - 0.25 * upper[2]]), atol=1e-12)


def test_a_trim_the_solver_cannot_reach_reports_no_motion(params):
    """Started on inputs that have no steady state (a climb with the movable mass centred: the only
    equilibrium is at 47 deg angle of attack), the trim solver finds no direction to move: the trim
    is not feasible and what it achieved is nan, not the solver's stand-in residual as a motion."""
    from glider.feasibility import closest_trim

    trim = closest_trim(params, params, np.array([-0.05, 0.0, 0.0]), target=np.array([0.2, -0.1, 0.0]))
    assert not trim.feasible and np.all(np.isnan(trim.achieved))
    reached = closest_trim(params, params, SPIRAL)
    assert reached.feasible and np.all(np.isfinite(reached.achieved))


def test_the_trim_checks_name_their_arguments(params):
    """closest_trim and feasible name a target that is not three finite numbers, an input that is
    not the vehicle's, and courses that are not condition_courses' (a KeyError and SciPy's
    'Residuals are not finite' before)."""
    from glider.feasibility import closest_trim, feasible

    for target, match in (([math.nan, 0.1, 0.0], "target must be finite"),
                          ([0.1, 0.0], r"target must have shape \(3,\)")):
        with pytest.raises(ArgumentError, match=match):
            closest_trim(params, params, SPIRAL, target=target)
    with pytest.raises(ArgumentError, match=r"u_ref must have shape \(3,\)"):
        closest_trim(params, params, SPIRAL[:2])
    with pytest.raises(ArgumentError, match="courses must be condition_courses"):
        feasible(params, params, "spiral", current=(0.01, 0.0), courses={})
    assert feasible(params, params, "spiral", current=(0.01, 0.0))[0]
