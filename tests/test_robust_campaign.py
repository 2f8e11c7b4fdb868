"""The sweep's pieces that the robust-tracking campaign (docs/robust_campaign/) needs: the copy at a
fraction of the actuator rates, tied parameters, the robust law's settings per campaign, the
commanded inputs' total variation per run, and feasibility apart in the report."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

import glider
from glider.batch import (
    DESCRIPTIONS,
    METRICS,
    case_metrics,
    case_options,
    check_vehicle,
    iter_cases,
    load_sweep_spec,
    make_case,
    nominal_start,
    parse_sweep_spec,
    run_sweep,
)
from glider.control import RobustGains
from glider.feasibility import campaign_feasibility, condition_courses, feasible, water_motions
from glider.field import Actuators
from glider.identify import GATE
from glider.loops import LoopSpec
from glider.metrics import total_variation_per_s
from glider.outputs import OutputDir
from glider.reference import virtual_copy
from glider.report import write_report
from glider.scenario import load_scenario
from glider.store import open_store

ROOT = Path(__file__).resolve().parent.parent
BASE = {"scenario": "spiral", "runs": 3, "seed": 2}


@pytest.mark.parametrize("scenario", ["spiral", "sawtooth", "arbitrary"])
def test_the_campaign_specs_load_and_say_what_the_issue_asks(scenario, params):
    spec = load_sweep_spec(ROOT / "docs" / "robust_campaign" / f"{scenario}.toml")
    assert spec.runs == 1000 and spec.scenario == scenario and spec.actuators == "vehicle"
    assert {lp.label for lp in spec.loops} == {"bc-robust+obs", "bc-exact+obs", "pid-paper+obs",
                                               "pid-retuned+obs"}
    assert spec.current_speed == (0.0, 0.05) and spec.params_follow == {"m_rb": "m1"}
    assert spec.identify == 0.1 and not spec.robust_gains      # the manoeuvre, the packaged law
    assert spec.identify_gate == GATE                           # and the package's gate
    masses = {"m1", "m2", "m3", "mbar", "m_w", "J1", "J2", "J3"}
    assert masses <= set(spec.params_rel_std) and set(spec.params_rel_std.values()) == {0.1}
    assert {"C_D0", "C_L_a", "C_M_a", "C_MY_d", "K_q2"} <= set(spec.params_rel_std)


def test_bad_fields_name_the_file_and_key():
    for bad, key in (({"copy_rate_fraction": 0.5}, "copy_rate_fraction"),  # needs vehicle actuators
                     ({"actuators": "vehicle", "copy_rate_fraction": 1.5}, "copy_rate_fraction"),
                     ({"params_follow": {"m_rb": "m1"}}, "params_follow.m_rb"),  # m1 not drawn
                     ({"params_rel_std": {"m1": 0.1}, "params_follow": {"nope": "m1"}},
                      "params_follow.nope"),
                     ({"params_rel_std": {"m1": 0.1, "m_rb": 0.1}, "params_follow": {"m_rb": "m1"}},
                      "params_follow.m_rb"),
                     ({"robust_gains": {"w_x": 1.0}}, "robust_gains.w_x"),
                     ({"robust_gains": {"w_d": -1.0}}, "robust_gains")):
        with pytest.raises(glider.SweepSpecError, match=rf"spec\.toml.*\[{key}\]"):
            parse_sweep_spec({**BASE, **bad}, "spec.toml")


def test_a_drawn_mass_takes_the_rigid_body_mass_with_it(params):
    """m1 (5.2 kg) drawn without m_rb (4.5 kg): one case in about 400 at 5 % had m1 below m_rb, a
    negative added mass, which a current acts through. The vehicle check refuses the spec naming
    params_follow.m_rb, and m_rb drawn on its own; m_rb following passes; Params.replace refuses
    such a plant."""
    spec = parse_sweep_spec({**BASE, "params_rel_std": {"m1": 0.05, "m3": 0.05}}, "spec.toml")
    with pytest.raises(glider.SweepSpecError, match=r"spec\.toml: \[params_follow\.m_rb\] m1 is drawn"):
        check_vehicle(spec, params, "spec.toml")
    check_vehicle(parse_sweep_spec({**BASE, "params_rel_std": {"m1": 0.05},
                                    "params_follow": {"m_rb": "m1"}}), params)
    alone = parse_sweep_spec({**BASE, "params_rel_std": {"m1": 0.05, "m_rb": 0.05}})
    with pytest.raises(glider.ArgumentError, match=r"params_rel_std.m_rb: the rigid-body mass drawn "
                       "on its own exceeds"):          # 20 of 1000 cases had m_rb above m1
        check_vehicle(alone, params)
    check_vehicle(parse_sweep_spec({**BASE, "params_rel_std": {"m3": 0.05}}), params)  # 8.5 kg
    with pytest.raises(glider.ArgumentError, match=r"m_rb = 4.5 kg exceeds the total mass"):
        params.replace(m1=4.4)
    assert params.replace(m1=4.4, m_rb=4.4).m1 == 4.4


def test_a_tied_parameter_takes_the_factor_of_the_one_it_follows(params):
    spec = parse_sweep_spec({**BASE, "runs": 5, "params_rel_std": {"m1": 0.1, "m3": 0.1},
                             "params_follow": {"m_rb": "m1"}})
    for case in iter_cases(spec, params):
        f = case.inputs["factor.m1"]
        assert case.plant_params.m1 == params.m1 * f and case.plant_params.m_rb == params.m_rb * f
        assert case.plant_params.m3 == params.m3 * case.inputs["factor.m3"]
        assert "factor.m_rb" not in case.inputs
    assert len({c.inputs["factor.m1"] for c in iter_cases(spec, params)}) == 5


def test_the_copy_flies_a_fraction_of_the_vehicle_rates_and_the_robust_settings_reach_the_law(params):
    spec = parse_sweep_spec({**BASE, "actuators": "vehicle", "copy_rate_fraction": 0.25,
                             "robust_gains": {"w_d": 0.0}})
    case = make_case(spec, params, nominal_start(params, load_scenario("spiral")), 0)
    options = case_options(spec, params, case)
    vehicle = Actuators.of(params)
    assert options.copy_actuators.rate == tuple(0.25 * r for r in vehicle.rate)
    assert options.copy_actuators.tau == vehicle.tau
    assert options.robust_gains == {**vars(RobustGains.default()), "w_d": 0.0}
    assert case_options(dataclasses.replace(spec, robust_gains={}), params, case).robust_gains is None
    # the setting is the one the run used: all off in the sweep is the exact law, bitwise
    off = dataclasses.replace(spec, duration=60.0, robust_gains=dict(vars(RobustGains.off())),
                              loops=(LoopSpec.from_label("bc-robust"), LoopSpec.from_label("bc-exact")))
    result = run_sweep(off, params, workers=1, progress=False)
    robust, exact = off.loops
    for key in ("final_rho_e", "tv_m0", "tv_delta"):
        np.testing.assert_array_equal(result.metrics[key][robust], result.metrics[key][exact])
    default = run_sweep(dataclasses.replace(off, robust_gains={}), params, workers=1, progress=False)
    assert not np.array_equal(default.metrics["tv_delta"][robust], result.metrics["tv_delta"][robust])


def test_case_metrics_keep_the_commanded_inputs_total_variation(params):
    """With slow actuators the command moves more than the applied input: the metric is the
    command's, by the one formula of glider.metrics."""
    spec = parse_sweep_spec({**BASE, "duration": 60.0, "actuators": "vehicle",
                             "controllers": ["bc-exact+obs"]})
    case = make_case(spec, params, nominal_start(params, load_scenario("spiral")), 1)
    options = case_options(spec, params, case)
    result = glider.simulate("spiral", spec.loops[0], params=params, duration=spec.duration,
                             plant_params=case.plant_params, start=case.start, current=case.current,
                             actuators="vehicle", sensors=options.sensors)
    m = case_metrics(case, result)
    assert list(m) == list(METRICS)
    command = result.blocks["u_cmd"]
    expected = total_variation_per_s(result.t, command)
    assert [m["tv_m0"], m["tv_rp1"], m["tv_delta"]] == expected.tolist()
    span = result.t[-1] - result.t[0]
    np.testing.assert_allclose(expected[2], np.abs(np.diff(command[:, 2])).sum() / span)
    assert m["tv_delta"] > total_variation_per_s(result.t, result.u)[2]
    assert set(METRICS) < set(DESCRIPTIONS)


def test_feasibility_apart_in_the_report(params, tmp_path):
    """campaign_feasibility rebuilds each stored case's plant and decides as feasible() does on
    make_case's plant; the report then gives the feasible and infeasible cases' percentiles. (Seed
    4: seed 3 draws an m3 of 4.49 kg, below its m_rb, 5.52 kg with m1's factor: not a plant.)"""
    spec = parse_sweep_spec({**BASE, "runs": 6, "seed": 4, "duration": 20.0, "controllers": ["bc-exact"],
                             "params_rel_std": {"m1": 0.1, "m3": 0.25, "mbar": 0.25},
                             "params_follow": {"m_rb": "m1"}, "current": {"random_speed": [0.0, 0.05]}})
    run_sweep(spec, params, workers=1, progress=False, store=tmp_path / "c")
    data = open_store(tmp_path / "c")
    got = campaign_feasibility(data)
    scenario = load_scenario("spiral")
    expected = [feasible(c.plant_params, params, scenario, c.current.uniform[0:2])[0]
                for c in iter_cases(spec, params)]
    assert all(np.hypot(*c.current.uniform[0:2]) > 0 for c in iter_cases(spec, params))
    assert got.tolist() == expected
    assert 0 < sum(expected) < 6  # m3 and mbar off by 25 %: a plant that cannot trim to the spiral
    with OutputDir(tmp_path / "r", "test", {}) as out:
        files = write_report(data, out, feasible=got)
    text = files[0].read_text()
    assert f"{sum(expected)} of 6 stored cases" in text
    assert "Over the infeasible cases" in text
    other = params.replace(m3=params.m3 * 1.01)
    with pytest.raises(glider.GliderError, match="m3"):
        campaign_feasibility(data, other)
    assert np.isfinite(data["tv_delta"].values).all()


def test_feasibility_in_a_current_is_over_the_ground(params):
    """In a current the plant follows the copy over the ground: on the sawtooth's straight legs
    (the copy's course 0) a head current adds to the speed through the water and a following one
    takes from it, a cross current adds in quadrature; on a course of a turn the water-relative
    turn rate is (v_w x a) / |v_w|^2; a constant turn sweeps every course, and its two extremes are
    checked (V + c at V w / (V + c), V - c at V w / (V - c)); a sine's extremes are held on the
    copy's courses at those instants. The nominal plant then needs more buoyancy against the
    current than with it, and a current it cannot outrun at its limits is infeasible."""
    sawtooth, spiral = load_scenario("sawtooth"), load_scenario("spiral")
    assert condition_courses(sawtooth, params) == {0: [0.0], 1: [0.0]}
    assert condition_courses(spiral, params) == {0: None}
    target = np.array([0.25, 0.13, 0.0])
    np.testing.assert_allclose(water_motions(target, [0.0], (-0.04, 0.0))[0], [0.29, 0.13, 0.0])
    np.testing.assert_allclose(water_motions(target, [0.0], (0.04, 0.0))[0], [0.21, 0.13, 0.0])
    np.testing.assert_allclose(water_motions(target, [0.0], (0.0, 0.05))[0],
                               [np.hypot(0.25, 0.05), 0.13, 0.0])
    np.testing.assert_allclose(water_motions(target, [0.0], (0.0, 0.0))[0], target)
    turning = np.array([0.2, 0.1, 0.15])
    ahead, astern = water_motions(turning, None, (0.03, -0.04))
    np.testing.assert_allclose(ahead, [0.25, 0.1, 0.15 * 0.2 / 0.25])
    np.testing.assert_allclose(astern, [0.15, 0.1, 0.15 * 0.2 / 0.15])
    np.testing.assert_allclose(water_motions(turning, [0.0], (-0.04, 0.0))[0],
                               [0.24, 0.1, 0.15 * 0.2 / 0.24])              # head current on this course
    np.testing.assert_allclose(water_motions(turning, [math.pi / 2], (-0.04, 0.0))[0][0], np.hypot(0.2, 0.04))
    arbitrary = condition_courses(load_scenario("arbitrary"), params)
    assert sorted(arbitrary) == [0, 1, 2, 3]
    assert all(c is not None and len(c) >= 1 for c in arbitrary.values())   # a sine's extremes: courses
    copy = virtual_copy(load_scenario("arbitrary"), params)

    def course(t):   # the copy's course at t (delta = 0.6 sin(2 pi t / 80): +0.6 at 20 s, -0.6 at 60 s)
        k = int(round(t / 0.02))
        return math.atan2(copy.pose_dot[k, 1], copy.pose_dot[k, 0])

    assert arbitrary[1][0] == pytest.approx(course(20.0), abs=1e-9)     # (0.05, 5 mm, +0.6 rad)
    assert arbitrary[0][0] == pytest.approx(course(60.0), abs=1e-9)     # (0.05, 5 mm, -0.6 rad)
    with pytest.raises(glider.GliderError, match="current"):
        water_motions(turning, None, (0.3, 0.0))
    still_ok, still = feasible(params, params, sawtooth)
    head_ok, head = feasible(params, params, sawtooth, (-0.04, 0.0))
    tail_ok, tail = feasible(params, params, sawtooth, (0.04, 0.0))
    assert still_ok and head_ok and tail_ok
    np.testing.assert_allclose(still[0].inputs, [0.05, 0.005, 0.0], atol=1e-4)   # the copy's own
    assert head[0].inputs[0] > 0.065 > 0.05 > 0.04 > tail[0].inputs[0]          # dive: heavier into it
    assert head[1].inputs[0] < -0.065 and tail[1].inputs[0] > -0.04             # climb: lighter into it
    assert not feasible(params, params, sawtooth, (-0.12, 0.0))[0]
    assert len(feasible(params, params, spiral, (0.02, 0.0))[1]) == 2
    assert not feasible(params, params, spiral, (0.3, 0.0))[0]                  # faster than the copy


def test_campaign_feasibility_reads_each_cases_current(params, tmp_path):
    """On the sawtooth (straight legs on the copy's course 0) a strong random current makes some
    plants infeasible (a head current too fast to outrun, a following one that asks for a glide
    too slow) and others not: campaign_feasibility decides as
    feasible() does with each case's current (north = speed cos heading, east = speed sin heading);
    a campaign with a fixed current uses its uniform part."""
    spec = parse_sweep_spec({"scenario": "sawtooth", "runs": 6, "seed": 5, "duration": 5.0,
                             "controllers": ["bc-exact"], "params_rel_std": {"m1": 0.02},
                             "params_follow": {"m_rb": "m1"}, "current": {"random_speed": [0.08, 0.15]}})
    run_sweep(spec, params, workers=1, progress=False, store=tmp_path / "c")
    got = campaign_feasibility(open_store(tmp_path / "c"))
    scenario = load_scenario("sawtooth")
    cases = list(iter_cases(spec, params))
    expected = [feasible(c.plant_params, params, scenario, c.current.uniform[0:2])[0] for c in cases]
    assert got.tolist() == expected and 0 < sum(expected) < 6
    swapped = [feasible(c.plant_params, params, scenario, c.current.uniform[1::-1])[0] for c in cases]
    assert swapped != expected             # north and east matter: the test sees a heading mix-up
    for north, ok in ((-0.12, False), (0.04, True)):
        fixed = parse_sweep_spec({"scenario": "sawtooth", "runs": 2, "seed": 4, "duration": 5.0,
                                  "controllers": ["bc-exact"], "params_rel_std": {"m1": 0.02},
                                  "params_follow": {"m_rb": "m1"}, "current": {"uniform": [north, 0.0, 0.0]}})
        run_sweep(fixed, params, workers=1, progress=False, store=tmp_path / f"f{north}", overwrite=True)
        assert campaign_feasibility(open_store(tmp_path / f"f{north}")).tolist() == [ok, ok]
