"""The generated rollout (whole run in C) against the per-step Python path, and batch runs."""

from __future__ import annotations

import numpy as np
import pytest

import glider
from glider import LoopSpec, SweepSpecError
from glider.batch import SweepSpec, iter_cases, load_sweep_spec, make_case, run_sweep
from glider.metrics import tracking_summary
from glider.observer import SensorModel
from glider.plots import save_figure
from glider.reference import copy_start
from glider.scenario import load_scenario

CASES = [("bc", "simplified", "state"), ("bc", "exact", "state"), ("pid", "simplified", "state"),
         ("bc", "simplified", "observer"), ("bc", "exact", "observer"), ("pid", "simplified", "observer"),
         ("bc", "exact", "dead-reckoning")]
FIELDS = ("x", "u", "u_raw", "errors", "zeta", "lyapunov", "x_hat")


def _max_difference(a, b) -> float:
    worst = max(np.abs(getattr(a, f) - getattr(b, f)).max() for f in FIELDS)
    worst = max(worst, *(np.abs(getattr(a.reference, f) - getattr(b.reference, f)).max()
                         for f in ("x", "u", "pose", "pose_dot", "pose_ddot")))
    assert np.array_equal(a.flags, b.flags)
    return float(worst)


@pytest.mark.parametrize("scenario", ["sawtooth", "spiral", "arbitrary"])
@pytest.mark.parametrize("controller, law, feedback", CASES)
def test_rollout_matches_per_step_path(params, scenario, controller, law, feedback):
    """The generated rollout and the Python loop over compiled calls agree to 1e-9, 300 s."""
    kwargs = dict(law=law, params=params, feedback=feedback)
    fast = glider.simulate(scenario, controller, **kwargs)
    slow = glider.simulate(scenario, controller, engine="python", **kwargs)
    assert fast.settings["engine"] == "rollout" and slow.settings["engine"] == "python"
    assert fast.t.size == slow.t.size == 15001 and fast.controller == slow.controller
    assert _max_difference(fast, slow) <= 1e-9


def test_rollout_with_model_mismatch_matches(params):
    heavy = params.replace(m1=params.m1 * 1.2, C_D0=params.C_D0 * 1.3)
    kwargs = dict(params=params, plant_params=heavy, duration=60.0)
    fast, slow = glider.simulate("spiral", **kwargs), glider.simulate("spiral", engine="python", **kwargs)
    assert _max_difference(fast, slow) <= 1e-9
    nominal = glider.simulate("spiral", params=params, duration=60.0)
    assert np.abs(fast.x - nominal.x).max() > 1e-3          # the mismatch does change the plant


def test_rollout_divergence_report_matches(params):
    weak = params.replace(J1=2e-5)                  # diverges within three periods
    fast = glider.simulate("spiral", params=weak, duration=100.0)
    slow = glider.simulate("spiral", params=weak, duration=100.0, engine="python")
    assert fast.status == slow.status == "diverged"
    assert fast.t.size == slow.t.size and "non-finite" in fast.message
    np.testing.assert_array_equal(fast.x, slow.x)


def test_substeps_use_the_python_engine(params):
    """substeps > 1 runs on the per-step engine by default; asking the rollout for it is an error,
    never a silent switch."""
    r = glider.simulate("spiral", params=params, duration=2.0, substeps=2)
    assert r.settings["engine"] == "python" and r.settings["substeps"] == 2
    with pytest.raises(ValueError, match="substeps=2 needs engine='python'"):
        glider.simulate("spiral", params=params, duration=2.0, substeps=2, engine="rollout")
    with pytest.raises(ValueError, match="engine must be one of"):
        glider.simulate("spiral", engine="gpu")


SPEC = """
scenario = "spiral"
runs = 12
seed = 7
duration = 200.0
controllers = ["bc-exact", "pid-paper"]

[start_offset_std]
x = 0.5
y = 0.5
psi = 0.2

[params_rel_std]
m1 = 0.05
C_D0 = 0.1

[params_follow]
m_rb = "m1"
"""


def test_sweep_spec_validation(tmp_path):
    path = tmp_path / "sweep.toml"
    path.write_text(SPEC)
    spec = load_sweep_spec(path)
    assert spec.runs == 12 and [loop.label for loop in spec.loops] == ["bc-exact", "pid-paper"]
    path.write_text('feedback = "dead-reckoning"\n' + SPEC)
    assert [loop.label for loop in load_sweep_spec(path).loops] == ["bc-exact+dr", "pid-paper+dr"]
    path.write_text(SPEC)
    for bad, match in [
        (SPEC.replace("runs = 12", "runs = 0"), r"\[runs\] must be a positive integer"),
        (SPEC.replace("m1 = 0.05", "mass = 0.05"), r"\[params_rel_std.mass\] unknown parameter"),
        (SPEC.replace('"pid-paper"', '"lqr"'), r"\[controllers\] unknown loop 'lqr'"),
        (SPEC.replace("psi = 0.2", "psi = -0.2"), r"\[start_offset_std.psi\] must be non-negative"),
        ("extra = 1\n" + SPEC, r"\[extra\] unknown field"),
        ('feedback = "kalman"\n' + SPEC, r"\[feedback\] feedback must be one of"),
    ]:
        path.write_text(bad)
        with pytest.raises(SweepSpecError, match=match) as info:
            load_sweep_spec(path)
        assert "sweep.toml" in str(info.value)


def test_sweep_is_seeded_and_matches_single_runs(tmp_path, params):
    """Batch results are the same on one or two worker threads, and equal to the same runs done
    one by one through glider.simulate (for each feedback, dead reckoning included)."""
    loops = (LoopSpec("bc", "exact"), LoopSpec("bc", "exact", "dead-reckoning"))
    spec = SweepSpec(scenario="spiral", runs=6, seed=3, duration=160.0, loops=loops,
                     start_offset_std={"x": 0.5, "psi": 0.2}, params_rel_std={"m1": 0.05},
                     params_follow={"m_rb": "m1"})
    a = run_sweep(spec, params=params, workers=2, progress=False)
    b = run_sweep(spec, params=params, workers=1, progress=False)
    for loop in loops:
        np.testing.assert_array_equal(a.final_planar_error[loop], b.final_planar_error[loop])
        assert np.isfinite(a.final_planar_error[loop]).all()
    case = list(iter_cases(spec, params))[4]
    nominal = copy_start(params, (0.05, 0.005, 0.5)) + load_scenario("spiral").start_offset
    again = make_case(spec, params, nominal, 4)           # any case alone, in any order
    np.testing.assert_array_equal(again.start, case.start)
    assert again.plant_params == case.plant_params != params
    for loop in loops:
        single = glider.simulate("spiral", loop, params=params, duration=160.0,
                                 plant_params=case.plant_params, start=case.start,
                                 sensors=SensorModel.default(seed=3 * 100_003 + 4))
        summary = tracking_summary(single)
        assert summary["final_rho_e"] == a.final_planar_error[loop][4]
        assert summary["rms_after_z_e"] == a.rms_depth_after[loop][4]
    assert a.final_planar_error[loops[0]][4] != a.final_planar_error[loops[1]][4]
    table = a.table()
    assert "bc-exact+dr" in table and "median" in table
    figure = save_figure(a.figure(), tmp_path / "sweep.png")
    assert figure.stat().st_size > 5000


def test_the_metrics_name_a_bad_transient_and_a_bad_time_axis(params):
    """tracking_summary and compute_metrics refuse a transient that is not a number (they gave
    nan, or numpy's UFuncTypeError); total_variation_per_s refuses a time axis of another length
    (it gave 0) or one that does not increase (a negative variation)."""
    from glider.metrics import compute_metrics, total_variation_per_s, tracking_summary

    r = glider.simulate("spiral", params=params, duration=10.0)
    for bad in ("x", float("nan"), -1.0):
        with pytest.raises(glider.ArgumentError, match="transient must be"):
            tracking_summary(r, bad)
        with pytest.raises(glider.ArgumentError, match="transient must be"):
            compute_metrics(r, bad)
    with pytest.raises(glider.ArgumentError, match=r"t must be \(N,\) and u \(N, m\) with the same N"):
        total_variation_per_s(np.arange(3.0), np.zeros((5, 2)))
    with pytest.raises(glider.ArgumentError, match="t must increase"):
        total_variation_per_s(np.array([2.0, 1.0, 0.0]), np.zeros((3, 2)))
    assert np.all(total_variation_per_s(np.arange(3.0), np.array([[0.0], [1.0], [3.0]])) == 1.5)


def test_a_loop_and_a_sine_refuse_contradictions():
    """LoopSpec refuses a law given to the PID and PID gains given to backstepping (they were
    dropped silently); a Sine refuses a period that is not positive (0 was a ZeroDivisionError
    when evaluated, -5 accepted)."""
    from glider.loops import LoopSpec
    from glider.scenario import Sine

    with pytest.raises(glider.ArgumentError, match="law 'exact' is for backstepping"):
        LoopSpec("pid", law="exact")
    with pytest.raises(glider.ArgumentError, match="pid_gains 'retuned' is for the PID"):
        LoopSpec("bc", pid_gains="retuned")
    assert LoopSpec("pid").law is None and LoopSpec("pid").pid_gains == "paper"
    for period in (0, -5.0, float("nan")):
        with pytest.raises(glider.ArgumentError, match="Sine period must be"):
            Sine(1.0, period)
    assert Sine(1.0, 4.0)(1.0) == pytest.approx(1.0)
