"""Field conditions: currents (Galilean invariance, the relative-velocity equations against an
oracle), actuator dynamics, sensor timing, and their runs in both engines."""

from __future__ import annotations

import math

import numpy as np
import pytest

import glider
from glider._native import function
from glider.field import Actuators, Current, SensorTiming
from glider.observer import SensorModel
from tests import oracles
from tests.conftest import random_input, random_state, relative_error
from tests.reference_model import _rx, _ry, _rz

SHEAR = Current(profile=((0.0, 0.0, 0.0), (5.0, 0.08, -0.02), (12.0, 0.02, 0.05), (30.0, -0.04, 0.0)),
                uniform=(0.01, -0.02, 0.0), tide=(0.03, 600.0, 0.4, 1.1))


def test_galilean_invariance_in_a_uniform_current(params):
    """A steady glide in a uniform current: its velocity relative to the water stays the still-water
    steady state's, and its ground track drifts by exactly the current (1e-9 over 300 s)."""
    current = Current(uniform=(0.04, -0.05, 0.01))
    s = glider.steady_state(params, [0.05, 0.005, 0.0])
    still = function("glider_rk4", p=params, h=0.02)
    moving = function("glider_rk4_in_current", p=params, current=current, h=0.02)

    def rot(x):
        return _rz(x[5]) @ _ry(x[4]) @ _rx(x[3])

    x_still = s.x.copy()
    x_cur = s.x.copy()
    x_cur[6:9] += rot(s.x).T @ np.array(current.uniform)
    worst_v, worst_p = 0.0, 0.0
    for k in range(15000):
        x_still = still.evaluate(x=x_still, u=s.u)["x_next"]
        x_cur = moving.evaluate(x=x_cur, u=s.u, t=k * 0.02)["x_next"]
        relative = x_cur[6:9] - rot(x_cur).T @ np.array(current.uniform)
        worst_v = max(worst_v, np.abs(relative - x_still[6:9]).max())
        drift = x_cur[0:3] - x_still[0:3] - np.array(current.uniform) * (k + 1) * 0.02
        worst_p = max(worst_p, np.abs(drift).max())
    assert worst_v <= 1e-9 and worst_p <= 1e-9, (worst_v, worst_p)
    np.testing.assert_allclose(x_cur[3:6], x_still[3:6], atol=1e-9)


def test_sheared_tidal_current_matches_the_oracle(params, rng):
    """The water's velocity, gradient and rate, and the dynamics in a depth-sheared, tidal current,
    against tests/oracles.py (np.interp and the equations written out again), 200 seeded states."""
    water = function("glider_water", current=SHEAR)
    dyn = function("glider_dynamics_in_current", p=params)
    worst = 0.0
    for _ in range(200):
        z, t = rng.uniform(-3, 35), rng.uniform(0, 2000)
        if any(abs(z - r[0]) < 1e-6 for r in SHEAR.profile):
            continue
        got = water.evaluate(depth=z, t=t)
        ref = oracles.water_profile(SHEAR, z, t)
        for a, b in zip((got["water"], got["gradient"], got["rate"]), ref, strict=True):
            np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-15)
        x, u = random_state(rng), random_input(rng, params)
        x[2] = z
        out = dyn.evaluate(x=x, u=u, water=ref[0], gradient=ref[1], rate=ref[2])["xdot"]
        worst = max(worst, relative_error(out, oracles.dynamics_in_current(x, u, params, *ref)))
    assert worst <= 1e-12, worst


def test_still_water_in_the_current_form_is_eq2(params, rng):
    """With no current the relative-velocity dynamics are Eq. 2 (1e-13)."""
    dyn = function("glider_dynamics_in_current", p=params)
    model = glider.Model(params)
    for _ in range(100):
        x, u = random_state(rng), random_input(rng, params)
        out = dyn.evaluate(x=x, u=u, water=np.zeros(3), gradient=np.zeros(3), rate=np.zeros(3))
        assert relative_error(out["xdot"], model.rhs(x, u)) <= 1e-13


def test_a_drag_free_neutral_body_moves_with_an_accelerating_current(params):
    """Added mass and Froude-Krylov together: with no hydrodynamic forces, no net weight and the
    water accelerating uniformly, the body accelerates with the water."""
    p = params.replace(C_D0=0.0, C_D_a=0.0, C_D_d=0.0, C_L0=0.0, C_L_a=0.0, C_FS_b=0.0, C_FS_d=0.0,
                       C_M0=0.0, C_M_a=0.0, C_MR_b=0.0, C_MY_b=0.0, C_MY_d=0.0)
    dyn = function("glider_dynamics_in_current", p=p)
    x = np.zeros(12)
    x[6:9] = (0.1, 0.0, 0.0)
    rate = np.array([0.01, -0.02, 0.0])
    xdot = dyn.evaluate(x=x, u=np.zeros(3), water=np.array([0.1, 0, 0]), gradient=np.zeros(3),
                        rate=rate)["xdot"]
    np.testing.assert_allclose(xdot[6:9], rate, rtol=1e-12)


def test_actuators_respect_rate_limits_and_lags_exactly(params):
    """The applied inputs move at most rate dt per period, follow the lag exactly, and stay in
    the limits; ideal actuators apply the command as is."""
    act = Actuators(rate=(0.005, 0.001, 2.0), tau=(0.0, 0.5, 0.2))
    r = glider.simulate("sawtooth", "bc-exact", params=params, actuators=act, duration=120.0)
    applied, commanded = r.u, r.blocks["u_cmd"]
    prev = np.vstack([r.reference.u[0], applied[:-1]])      # the actuators start at the trim
    rate = np.array(act.rate) * 0.02
    assert np.all(np.abs(applied - prev) <= rate * (1 + 1e-12))
    taus = np.array(act.tau)
    factor = np.where(taus > 0, np.exp(-0.02 / np.where(taus > 0, taus, 1.0)), 0.0)
    lagged = commanded + (prev - commanded) * factor
    expected = np.clip(np.clip(lagged, prev - rate, prev + rate), params.limits.lower,
                       params.limits.upper)
    np.testing.assert_allclose(applied, expected, rtol=0, atol=1e-15)
    assert np.any(np.abs(applied - commanded).max(axis=0) > 1e-3)     # the dynamics do bite
    ideal = glider.simulate("sawtooth", "bc-exact", params=params, duration=20.0,
                            actuators="ideal", current=None)
    default = glider.simulate("sawtooth", "bc-exact", params=params, duration=20.0)
    assert ideal.settings["variant"] == "bc_exact_state" and np.array_equal(ideal.x, default.x)


def test_nominal_field_conditions_reproduce_the_still_loops(params):
    """The field loops with still water, ideal actuators and default timing agree with the
    paper's loops (which nominal runs use, bitwise as before) to 1e-9 over 300 s."""
    for loop in ("bc-simplified", "bc-exact+obs", "pid-paper+obs"):
        still = glider.simulate("arbitrary", loop, params=params)
        field = glider.simulate("arbitrary", loop, params=params,
                                actuators=Actuators(rate=(1e300,) * 3))
        assert field.settings["variant"].endswith("_field")
        assert np.abs(field.x - still.x).max() <= 1e-9


def _sample_step(k, every, latency):
    return max(0, (k // every - latency) * every)


def test_sensor_timing_samples_at_the_declared_rate_and_latency(params):
    """Noise-free sensors: what the observer sees of depth and attitude is the true value at the
    declared sampling instants, latency samples late, and quantised."""
    timing = SensorTiming(rate={"depth": 10.0, "attitude": 25.0}, latency={"depth": 2, "attitude": 1},
                          quantum={"depth": 0.01})
    sensors = SensorModel(0.0, 0.0, 0.0, timing=timing)
    r = glider.simulate("spiral", "bc-exact+obs", params=params, sensors=sensors, duration=30.0)
    seen_z, true_z = r.x_hat[:, 2], r.x[:, 2]
    for k in range(r.t.size):
        if k // 5 >= 2:    # depth: every 5 periods, 2 samples late, quantised to 1 cm
            assert seen_z[k] == 0.01 * math.floor(true_z[(k // 5 - 2) * 5] / 0.01 + 0.5), k
        else:              # before the first delayed sample: the first measurement
            assert seen_z[k] == true_z[0]
        source = (k // 2 - 1) * 2 if k >= 2 else 0           # attitude: every 2, 1 late
        assert r.x_hat[k, 4] == r.x[source, 4], k
    np.testing.assert_array_equal(r.x_hat[:, 9:12], r.x[:, 9:12])     # rates every period
    with pytest.raises(glider.ArgumentError, match="not the control rate"):
        glider.simulate("spiral", "bc-exact+obs", params=params, duration=2.0,
                        sensors=SensorModel(0, 0, 0, timing=SensorTiming(rate={"depth": 3.0})))
    with pytest.raises(glider.ArgumentError, match="latency of depth must be an integer 0..4"):
        SensorTiming(latency={"depth": 9})


@pytest.mark.parametrize("loop", ["bc-exact+obs", "pid-retuned+dr", "bc-simplified"])
def test_field_runs_agree_in_both_engines(params, loop):
    """Current, actuators and sensor timing in the generated rollout and in the per-step loop over
    generated pieces: the same run (1e-9)."""
    kwargs = dict(params=params, current=SHEAR, actuators="vehicle", duration=40.0,
                  sensors=SensorModel(0.008, 0.01, 0.01, seed=4,
                                      timing=SensorTiming(rate={"depth": 10.0},
                                                          latency={"attitude": 1})))
    fast = glider.simulate("arbitrary", loop, **kwargs)
    slow = glider.simulate("arbitrary", loop, engine="python", **kwargs)
    assert fast.settings["engine"] == "rollout" and slow.settings["engine"] == "python"
    for block in ("x", "u", "u_cmd", "water", "x_hat", "errors"):
        assert np.abs(fast.blocks[block] - slow.blocks[block]).max() <= 1e-9, block
    np.testing.assert_allclose(fast["water.water_north"][0],
                               oracles.water_profile(SHEAR, fast.x[0, 2], 0.0)[0][0], rtol=1e-12)


def test_a_users_controller_runs_in_the_field(params):
    """A user's controller (here one that delegates to ours) on the per-step engine in a current,
    with the vehicle's actuators and the observer: the same run as the generated loop's."""

    class Mine:
        label = "mine"

        def __init__(self):
            self.inner = glider.BacksteppingController(params, law="exact")

        def reset(self):
            self.inner.reset()

        def step(self, x, reference, dt):
            return self.inner.step(x, reference, dt)

    kwargs = dict(params=params, current=SHEAR, actuators="vehicle", duration=30.0,
                  feedback="observer")
    mine = glider.simulate("arbitrary", Mine(), **kwargs)
    ours = glider.simulate("arbitrary", "bc-exact+obs", **kwargs)
    assert mine.settings["variant"] is None and mine.status == "ok"
    assert np.abs(mine.x - ours.x).max() <= 1e-9


def test_scenario_current_and_csv_profile(tmp_path, params):
    csv = tmp_path / "adcp.csv"
    csv.write_text("depth,east,north,quality\n0,0.0,0.0,1\n5,0.05,0.01,1\n20,0.02,0.0,0.9\n")
    path = tmp_path / "s.toml"
    path.write_text('name = "currents"\nduration = 10.0\n[current]\nuniform = [0.0, 0.05, 0.0]\n'
                    'profile_csv = "adcp.csv"\ntide = { amplitude = 0.02, period = 3600.0, '
                    'phase = 0.0, direction = 90.0 }\n[[segments]]\nstart = 0.0\nm0 = 0.05\n'
                    'rp1 = 0.005\ndelta = 0.0\n')
    scen = glider.scenario.load_scenario(path)
    assert scen.current.profile[1] == (5.0, 0.05, 0.01)
    assert scen.current.tide[3] == pytest.approx(math.pi / 2)
    r = glider.simulate(path, "bc-exact", params=params)
    assert r.settings["variant"] == "bc_exact_state_field"
    assert r["water.water_east"][0] == pytest.approx(0.05, abs=1e-3)
    csv.write_text("depth,east\n0,1\n")
    with pytest.raises(glider.ScenarioError, match=r"adcp.csv: \[row 1\] the header must name depth, "
                                                   r"east and north; it lacks north"):
        glider.scenario.load_scenario(path)
    path.write_text(path.read_text().replace("uniform", "steady"))
    with pytest.raises(glider.ScenarioError, match=r"s.toml: \[current.steady\] unknown key"):
        glider.scenario.load_scenario(path)
    with pytest.raises(glider.ArgumentError, match="at most 16"):
        Current(profile=tuple((float(i), 0.0, 0.0) for i in range(17)))


def test_scenario_sensor_timing_reaches_the_observer(tmp_path, params):
    path = tmp_path / "s.toml"
    path.write_text('name = "slow-depth"\nduration = 10.0\n[sensor_timing.depth]\nrate = 5.0\n'
                    'latency = 1\n[[segments]]\nstart = 0.0\nm0 = 0.05\nrp1 = 0.005\ndelta = 0.0\n')
    scen = glider.scenario.load_scenario(path)
    assert scen.sensor_timing.rate == {"depth": 5.0}
    timed = glider.simulate(path, "bc-exact+obs", params=params)
    assert timed.settings["variant"] == "bc_exact_observer_field"
    own = SensorTiming(rate={"depth": 5.0}, latency={"depth": 1})
    direct = glider.simulate(path, "bc-exact+obs", params=params,
                             sensors=SensorModel.default().__class__(
                                 **{**vars(SensorModel.default()), "timing": own}))
    np.testing.assert_array_equal(timed.x, direct.x)
    state = glider.simulate(path, "bc-exact", params=params)
    assert state.settings["variant"] == "bc_exact_state"
    path.write_text(path.read_text().replace("latency = 1", "latency = 9"))
    with pytest.raises(glider.ScenarioError, match=r"s.toml: \[sensor_timing.depth\] latency of depth"):
        glider.scenario.load_scenario(path)


def test_field_conditions_on_a_bodies_vehicle_are_refused():
    with pytest.raises(glider.ArgumentError, match="derived for the paper configuration"):
        glider.simulate("rogue-sawtooth", "bc-vertical", params=glider.load_params("rogue"),
                        current=(0.0, 0.05, 0.0))


def test_vehicle_actuators_and_errors(params, tmp_path):
    assert Actuators.of(params).rate == (0.005, 0.001, 2.0)
    with pytest.raises(glider.ArgumentError, match="has no \\[actuators\\] table"):
        Actuators.of(glider.load_params("rogue"))
    text = open(params.source).read().replace("rate = 0.005", "rate = -1.0")
    bad = tmp_path / "v.toml"
    bad.write_text(text)
    with pytest.raises(glider.ParameterError, match=r"\[actuators.m0.rate\] must be positive"):
        glider.load_params(bad)
    with pytest.raises(glider.ArgumentError, match="actuators must be 'ideal', 'vehicle'"):
        glider.simulate("spiral", params=params, actuators="fast", duration=1.0)


def test_sweep_cases_draw_their_own_current_reproducibly(params):
    from glider.batch import iter_cases, parse_sweep_spec

    spec = parse_sweep_spec({"scenario": "spiral", "runs": 20, "seed": 5, "actuators": "vehicle",
                             "current": {"random_speed": [0.01, 0.05]}})
    first = [c.current.uniform for c in iter_cases(spec, params)]
    again = [c.current.uniform for c in iter_cases(spec, params)]
    assert first == again
    speeds = [math.hypot(n, e) for n, e, _ in first]
    assert all(0.01 <= s <= 0.05 for s in speeds)
    assert len({round(math.atan2(e, n), 6) for n, e, _ in first}) == 20
    fixed = parse_sweep_spec({"scenario": "spiral", "runs": 2, "seed": 1,
                              "current": {"uniform": [0.0, 0.02, 0.0]}})
    assert {c.current.uniform for c in iter_cases(fixed, params)} == {(0.0, 0.02, 0.0)}
    for bad, key in (({"actuators": "fast"}, "actuators"),
                     ({"current": {"random_speed": [0.05, 0.01]}}, "current.random_speed"),
                     ({"current": {"uniform": [0.0, 0.1]}}, "current")):
        with pytest.raises(glider.SweepSpecError, match=rf"\[{key}\]"):
            parse_sweep_spec({"scenario": "spiral", "runs": 2, "seed": 1, **bad}, "spec.toml")


def test_simulate_command_takes_a_current_and_the_vehicle_actuators(params, tmp_path):
    from glider.cli import main as cli_main
    from glider.experiment import load_run

    out = tmp_path / "out"
    assert cli_main(["simulate", "--scenario", "spiral", "--controller", "pid", "--duration", "20",
                     "--current", "0,0.05,0", "--actuators", "vehicle", "--out", str(out),
                     "--no-progress"]) == 0
    saved = load_run(out / "runs" / "spiral_pid-paper.npz")
    direct = glider.simulate("spiral", "pid", params=params, duration=20.0,
                             current=(0.0, 0.05, 0.0), actuators="vehicle")
    np.testing.assert_array_equal(saved["record_x"], direct.x)
    assert np.allclose(direct["water.water_east"], 0.05)


def test_a_current_profile_is_below_the_surface_and_given_once(tmp_path):
    """A profile row above the surface is refused (as the CSV path refuses it); a table with both
    a profile and a profile CSV is refused instead of one silently winning; a sweep spec whose
    profile CSV is missing names the CSV, not the spec."""
    from glider.batch import parse_sweep_spec
    from glider.errors import ArgumentError, DataFileError

    with pytest.raises(ArgumentError, match="at least 0 m"):
        Current(profile=((-5.0, 0.1, 0.0), (0.0, 0.1, 0.0)))
    with pytest.raises(DataFileError, match=r"s\.toml: \[current\] current profile depths must be at least"):
        Current.from_table({"profile": [[-5.0, 0.1, 0.0], [0.0, 0.1, 0.0]]}, "s.toml")
    (tmp_path / "p.csv").write_text("depth,east,north\n0,0.1,0\n5,0.05,0\n")
    with pytest.raises(DataFileError, match=r"\[current.profile_csv\] give either profile or profile_csv"):
        Current.from_table({"profile": [[0.0, 0.1, 0.0]], "profile_csv": "p.csv"}, str(tmp_path / "s.toml"))
    with pytest.raises(DataFileError, match=r"nope\.csv: \[file\]"):
        parse_sweep_spec({"scenario": "spiral", "runs": 1, "controllers": ["bc-robust"],
                          "current": {"profile_csv": "nope.csv"}}, str(tmp_path / "s.toml"))


def test_a_profile_csv_with_a_byte_order_mark_reads(tmp_path):
    """A CSV as a spreadsheet saves it (UTF-8 with a byte-order mark) reads as without one."""
    from glider.field import read_profile_csv

    text = "depth,east,north\n0,0.1,0\n5,0.05,0.02\n"
    (tmp_path / "plain.csv").write_text(text, encoding="utf-8")
    (tmp_path / "bom.csv").write_text(text, encoding="utf-8-sig")
    assert read_profile_csv(tmp_path / "bom.csv") == read_profile_csv(tmp_path / "plain.csv")


def test_a_profile_csvs_header_is_read_as_meant(tmp_path):
    """A profile CSV without a header row, with a column named twice, or lacking one, is an
    error at row 1 saying so (they were '[row 2] needs numbers', or the last of two depth columns
    taken silently); 'Depth' and ' East ' name their columns."""
    from glider.errors import ArgumentTypeError
    from glider.field import read_profile_csv

    cases = {"nh.csv": ("5,0.1,0\n10,0.2,0\n", r"\[row 1\] is not a header"),
             "dup.csv": ("depth,east,north,depth\n5,0.1,0,3\n", r"\[row 1\] the header names 'depth' twice"),
             "lack.csv": ("depth,east\n5,0.1\n", r"\[row 1\] the header must name .* lacks north")}
    for name, (text, match) in cases.items():
        (tmp_path / name).write_text(text)
        with pytest.raises(glider.DataFileError, match=match):
            read_profile_csv(tmp_path / name)
    (tmp_path / "caps.csv").write_text("Depth, East ,north\n5,0.1,0\n10,0.2,0\n")
    assert read_profile_csv(tmp_path / "caps.csv") == ((5.0, 0.1, 0.0), (10.0, 0.2, 0.0))
    with pytest.raises(ArgumentTypeError, match="path must be a CSV file's path"):
        read_profile_csv(5)


def test_a_current_refuses_what_it_cannot_mean():
    """A current's parts must be sequences (5 was a raw TypeError), its profile's knots at least
    MIN_KNOT_SPACING apart (1e-14 m apart, the hinges rounded a 0.1 m/s step to 0.0625) and its
    tide's period at least MIN_TIDE_PERIOD (1e-320 s made the frequency inf); a table's tide
    phase of true is refused by key (it was read as 1 degree), and a table's tide without its
    period (a 1 s tide) or its amplitude (none)."""
    from glider.field import MIN_KNOT_SPACING

    for kw, match in ((dict(uniform=5), "current uniform must be a sequence"),
                      (dict(tide=5), "current tide must be a sequence"),
                      (dict(profile=[1, 2, 3]), "current profile rows must be"),
                      (dict(profile=((0, 0, 0), (1e-14, 0.1, 0))), "at least 0.0001 m apart"),
                      (dict(tide=(0.1, 1e-320, 0, 0)), "tide period must be at least 1 s")):
        with pytest.raises(glider.ArgumentError, match=match):
            Current(**kw)
    from glider._native import function

    near = Current(profile=((0.0, 0.0, 0.0), (MIN_KNOT_SPACING, 0.1, 0.0)))
    water = function("glider_water", current=near.array()).evaluate(depth=50.0, t=0.0)["water"]
    assert water[1] == pytest.approx(0.1, abs=1e-10) and water[0] == 0.0   # east, below the step
    with pytest.raises(glider.DataFileError, match=r"\[current.tide.phase\] must be a number, got True"):
        Current.from_table({"tide": {"amplitude": 0.02, "period": 600.0, "phase": True}}, "x.toml")
    for tide, key in (({"amplitude": 0.1}, "period"), ({"period": 3600.0}, "amplitude")):
        with pytest.raises(glider.DataFileError, match=rf"\[current.tide.{key}\] missing"):
            Current.from_table({"tide": tide}, "x.toml")     # had been a 1 s tide, or none


def test_actuators_and_sensor_timing_name_what_they_cannot_take(params):
    """Actuators and SensorTiming refuse, by name, what had been raw errors: a rate that is not a
    sequence (TypeError), Actuators.of(None) (AttributeError), slower(0) ('rates ... got nan'),
    SensorTiming.array(0) (ZeroDivisionError), a rate so low its period is not finite
    (OverflowError), a table that is not one (AttributeError); NumPy scalars are numbers (a
    float32 rate had been refused as 'must be positive ... got 1.0')."""
    from glider.field import SensorTiming

    with pytest.raises(glider.ArgumentError, match="actuator rate must be a sequence"):
        Actuators(rate=5)
    with pytest.raises(glider.errors.ArgumentTypeError, match="params must be glider.Params"):
        Actuators.of(None)
    with pytest.raises(glider.ArgumentError, match="fraction must be positive"):
        Actuators.of(params).slower(0)
    assert Actuators(rate=(np.float32(1.0), 1, 1)).rate == (1.0, 1.0, 1.0)
    timing = SensorTiming(rate={"depth": 10.0})
    for dt, match in ((0, "dt must be positive"), (math.nan, "dt must be finite")):
        with pytest.raises(glider.ArgumentError, match=match):
            timing.array(dt)
    with pytest.raises(glider.ArgumentError, match="not a whole number of control periods"):
        SensorTiming(rate={"depth": 1e-320}).array(0.02)
    with pytest.raises(glider.DataFileError, match=r"\[sensor_timing\] must be a table of sensors"):
        SensorTiming.from_table(None)
    assert SensorTiming(latency={"depth": np.int64(2)}).array(0.02)[5] == 2.0
