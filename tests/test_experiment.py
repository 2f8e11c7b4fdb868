"""The experiment: reference copy, closed-loop accuracy, the paper's comparison, data files, CLI."""

from __future__ import annotations

import copy
import math
import tomllib
from importlib import resources

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import glider
from glider.cli import main as cli_main
from glider.experiment import load_run
from glider.metrics import total_variation_per_s, velocity_error_metrics
from glider.observer import SensorModel
from glider.reference import virtual_copy
from glider.scenario import ScenarioError, load_scenario, parse_scenario

TRANSIENT = 150.0


@pytest.fixture(scope="module")
def runs(params):
    """The closed-loop runs the bounds below are checked on (computed once)."""
    cases = [("sawtooth", "exact"), ("spiral", "exact"), ("arbitrary", "exact"),
             ("spiral", "simplified"), ("arbitrary", "simplified"), ("sawtooth", "simplified")]
    out = {(s, law): glider.simulate(s, "bc", law=law, params=params) for s, law in cases}
    for s in ("spiral", "arbitrary"):
        out[(s, "pid")] = glider.simulate(s, "pid", params=params)
    return out


def _rms(a):
    return float(np.sqrt(np.mean(np.asarray(a) ** 2)))


@pytest.mark.parametrize("name", ["spiral", "arbitrary"])
def test_reference_derivatives_match_finite_differences(params, name):
    """pose_dot and pose_ddot of the copy vs central differences of its sampled pose (dt = 2 ms)."""
    scen = load_scenario(name)
    scen = glider.scenario.Scenario(scen.name, "", 30.0, scen.start_offset, scen.segments)
    ref = virtual_copy(scen, params, dt=0.002)
    h = 0.002
    fd_dot = (ref.pose[2:] - ref.pose[:-2]) / (2 * h)
    fd_ddot = (ref.pose_dot[2:] - ref.pose_dot[:-2]) / (2 * h)
    err_dot = np.abs(fd_dot - ref.pose_dot[1:-1]).max() / np.abs(ref.pose_dot).max()
    err_ddot = np.abs(fd_ddot - ref.pose_ddot[1:-1]).max() / np.abs(ref.pose_ddot).max()
    assert err_dot < 1e-6, err_dot
    assert err_ddot < 1e-3, err_ddot
    start = glider.steady_state(params, scen.inputs(0.0))
    np.testing.assert_allclose(ref.x[0], start.x)


def test_rk4_plant_matches_adaptive_integration(params):
    """The RK4 plant at 50 Hz vs DOP853 (rtol 1e-11) over the same held inputs, 60 s of spiral."""
    result = glider.simulate("spiral", "bc", params=params, duration=60.0)
    model = glider.Model(params)
    x, worst = result.x[0].copy(), 0.0
    for k in range(result.t.size - 1):
        sol = solve_ivp(lambda t, s, u=result.u[k]: model.rhs(s, u), (0, 0.02), x,
                        method="DOP853", rtol=1e-11, atol=1e-13)
        x = sol.y[:, -1]
        worst = max(worst, np.abs(x - result.x[k + 1]).max())
    assert worst < 1e-6, worst


EXACT_LAW_REGRESSION = {"sawtooth": (0.09, 5e-5, 0.8), "spiral": (0.2, 1e-6, 1.8),
                        "arbitrary": (0.1, 7e-5, 1.0)}
"""Regression bounds on the exact law after the transient: planar (m), z_e (m), theta_e (deg) RMS."""


@pytest.mark.parametrize("scenario", ["sawtooth", "spiral", "arbitrary"])
def test_exact_law_tracks_every_scenario(runs, scenario):
    """After the transient: planar < 0.3 m RMS; z_e < 5 cm, theta_e < 3 deg (15 cm, 5 deg sawtooth)."""
    r = runs[(scenario, "exact")]
    after = r.t > TRANSIENT
    z_bound, th_bound = (0.15, 5.0) if scenario == "sawtooth" else (0.05, 3.0)
    planar, depth = _rms(r.errors[after, 0]), _rms(r.position_error[after, 2])
    pitch = math.degrees(_rms(r.position_error[after, 3]))
    assert r.status == "ok"
    assert planar < 0.3
    assert depth < z_bound
    assert pitch < th_bound
    # The paper's bounds above are far from what the exact law does; these guard regressions (about
    # 10x the measured value, 2-3x where that would reach the paper's bound; the spiral's depth,
    # at rounding level, 200x, not to depend on a machine's rounding). Measured: planar
    # 0.0088 / 0.097 / 0.031 m, z_e 4.2e-6 / 5.0e-9 / 7.2e-6 m, theta_e 0.080 / 0.89 / 0.29 deg
    # (sawtooth / spiral / arbitrary).
    planar_reg, depth_reg, pitch_reg = EXACT_LAW_REGRESSION[scenario]
    assert planar < planar_reg, planar
    assert depth < depth_reg, depth
    assert pitch < pitch_reg, pitch


@pytest.mark.parametrize("scenario", ["spiral", "arbitrary"])
def test_simplified_law_tracks_spiral_and_arbitrary(runs, scenario):
    r = runs[(scenario, "simplified")]
    after = r.t > TRANSIENT
    assert _rms(r.errors[after, 0]) < 0.3
    assert _rms(r.position_error[after, 2]) < 0.05
    assert math.degrees(_rms(r.position_error[after, 3])) < 3.0


def test_simplified_law_on_the_sawtooth_is_what_the_readme_reports(runs):
    """The paper's law loses the heading near the target on the sawtooth (README, 'Findings'):
    it still converges in planar error and depth in each leg, but not to the bounds above."""
    r = runs[("sawtooth", "simplified")]
    after = r.t > TRANSIENT
    assert r.status == "ok"
    assert 0.3 < _rms(r.errors[after, 0]) < 0.6
    assert r.flags[:, 6].any()                              # it did enter the eps disc
    assert abs(r.errors[-1, 2]) < 0.01 and r.errors[-1, 0] < 0.1   # recovered by the end


@pytest.mark.parametrize("scenario", ["spiral", "arbitrary"])
@pytest.mark.parametrize("law", ["simplified", "exact"])
def test_backstepping_beats_paper_pid(runs, scenario, law):
    """Planar RMS after the transient: backstepping below the paper-gain PID."""
    after = runs[(scenario, law)].t > TRANSIENT
    bc = _rms(runs[(scenario, law)].errors[after, 0])
    pid = _rms(runs[(scenario, "pid")].errors[after, 0])
    assert bc < pid, (bc, pid)


def test_metrics_are_consistent(runs):
    r = runs[("spiral", "exact")]
    m = r.metrics
    assert m["rms_after"]["rho_e"] == pytest.approx(_rms(r.errors[r.t > TRANSIENT, 0]))
    assert m["final"]["x_e"] == pytest.approx(r.position_error[-1, 0])
    for k, name in enumerate(r.input_names):
        flag = r.signal("flags", f"saturated_{name}")
        assert m["saturated_fraction"][name] == pytest.approx(np.mean(flag != 0), rel=1e-12)
        assert m["effort_rms"][name] == pytest.approx(np.sqrt(np.mean(r.u[:, k] ** 2)), rel=1e-12)
        assert m["total_variation_per_s"][name] == pytest.approx(
            np.abs(np.diff(r.u[:, k])).sum() / (r.t[-1] - r.t[0]), rel=1e-12)
    assert 0 < m["saturated_fraction"]["delta"] < 1       # measured 1.2 %: not a trivial 0 or 1


def test_total_variation_is_per_second_of_the_run_not_since_zero():
    """The time axis need not start at 0: |1 - 0| + |3 - 1| over the 2 s from 10 to 12 s."""
    t = np.array([10.0, 11.0, 12.0])
    u = np.array([[0.0, 5.0], [1.0, 4.0], [3.0, 6.0]])
    np.testing.assert_allclose(total_variation_per_s(t, u), [1.5, 1.5], rtol=1e-15)
    np.testing.assert_allclose(total_variation_per_s(t[:2] + 100.0, u[:2]), [1.0, 1.0], rtol=1e-15)
    assert np.isnan(total_variation_per_s(t[:1], u[:1])).all()


def test_velocity_error_metrics_by_their_definitions(params):
    """rms_settled, max_settled: RMS and max of |v_hat - v| after settle (t > settle, default 20 s);
    last_above_5pct: the last time |v_hat - v| > 0.05 |v| (a noisy observer run, seeded)."""
    r = glider.simulate("spiral", "bc", params=params, feedback="observer", duration=60.0,
                        sensors=SensorModel.default(seed=7))
    err = np.sqrt(np.sum((r.x_hat[:, 6:9] - r.x[:, 6:9]) ** 2, axis=1))
    speed = np.sqrt(np.sum(r.x[:, 6:9] ** 2, axis=1))
    above = r.t[err > 0.05 * speed]
    assert 0 < above.max() < 20                    # measured 6.02 s (3.90 s at 10 %, 59.2 s at 3 %)
    assert r.metrics["velocity_error"] == velocity_error_metrics(r)
    for settle, got in ((20.0, velocity_error_metrics(r)), (30.0, velocity_error_metrics(r, 30.0))):
        late = err[r.t > settle]
        assert got["settle_s"] == settle
        assert got["rms_settled"] == pytest.approx(np.sqrt(np.mean(late ** 2)), rel=1e-12)
        assert got["max_settled"] == pytest.approx(late.max(), rel=1e-12)
        assert got["last_above_5pct"] == above.max()


def test_divergence_stops_with_a_report_and_keeps_the_data(params):
    """A roll inertia of 2e-5 kg m^2 (a mode far beyond what an RK4 step of 0.02 s holds) makes
    the run blow up: it stops, says when and why, keeps the rest. (A 3 s period did, before such
    a period was refused.)"""
    r = glider.simulate("spiral", "bc", params=params.replace(J1=2e-5), duration=100.0)
    assert r.status == "diverged"
    assert "non-finite" in r.message and "t = " in r.message
    assert r.t.size == r.x.shape[0] == r.u.shape[0] >= 1
    assert np.isfinite(r.x).all()


def test_run_data_round_trip_without_pickle(runs, tmp_path):
    r = runs[("spiral", "exact")]
    path = r.save(tmp_path / "run.npz")
    data = load_run(path)
    np.testing.assert_array_equal(data["record_x"], r.x)
    np.testing.assert_array_equal(data["record_errors"], r.errors)
    assert str(data["controller"]) == "bc-exact" and list(data["columns_u"]) == ["m0", "rp1", "delta"]
    assert list(data["columns_errors"]) == ["rho_e", "psi_e", "z_e", "theta_e", "xi"]
    with np.load(path, allow_pickle=False) as raw:
        assert all(raw[k].dtype != object for k in raw.files)


def test_signals_by_name(runs):
    """Every record column is reachable by its name; unknown names are refused."""
    r = runs[("spiral", "exact")]
    np.testing.assert_array_equal(r.signal("errors", "z_e"), r.errors[:, 2])
    np.testing.assert_array_equal(r["u.delta"], r.u[:, 2])
    np.testing.assert_array_equal(r["x_copy.theta"], r.reference.pose[:, 3])
    with pytest.raises(KeyError, match="no column 'q'"):
        r.signal("u", "q")
    with pytest.raises(KeyError, match="no record block"):
        r["nothing.z"]


def test_result_plot_returns_a_figure_and_selects_no_backend(runs):
    """result.plot() returns a Matplotlib Figure; importing glider left the backend alone."""
    import subprocess
    import sys

    fig = runs[("spiral", "exact")].plot()
    assert type(fig).__name__ == "Figure" and len(fig.axes) == 9
    code = ("import matplotlib, glider, glider.plots, glider.cli; "
            "import sys; sys.exit(0 if 'matplotlib.pyplot' not in sys.modules else 1)")
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0


def test_cli_simulate_writes_figure_table_and_data(tmp_path):
    code = cli_main(["simulate", "--scenario", "spiral", "--controller", "bc", "pid", "--law", "exact",
                     "--duration", "20", "--out", str(tmp_path), "--no-progress"])
    assert code == 0
    assert (tmp_path / "spiral.png").stat().st_size > 10_000
    assert (tmp_path / "runs" / "spiral_bc-exact.npz").is_file()
    assert "bc-exact" in (tmp_path / "metrics.md").read_text()


# --- scenario files -------------------------------------------------------------------------


@pytest.fixture(scope="module")
def spiral_table():
    text = (resources.files("glider") / "data/scenarios/arbitrary.toml").read_text()
    return tomllib.loads(text)


def test_packaged_scenarios_load():
    assert glider.scenario.packaged_scenarios() == ["arbitrary", "rogue-sawtooth", "sawtooth",
                                                    "slocum-sawtooth", "spiral"]
    arb = load_scenario("arbitrary")
    assert arb.inputs(20.0)[2] == pytest.approx(0.6 * math.sin(2 * math.pi * 20 / 80))
    assert arb.inputs(200.0)[0] == -0.05
    saw = load_scenario("sawtooth")
    assert saw.inputs(49.99)[0] == 0.05 and saw.inputs(50.0)[0] == -0.05
    np.testing.assert_allclose(saw.start_offset[[0, 1, 2, 5]], [-1, 1, 0.5, 0.5])


def test_user_scenario_from_a_file(tmp_path):
    path = tmp_path / "mine.toml"
    path.write_text('name = "mine"\nduration = 10.0\n[[segments]]\nstart = 0.0\nm0 = 0.05\n'
                    'rp1 = 0.004\ndelta = { amplitude = 0.2, period = 5.0, offset = 0.1 }\n')
    scen = load_scenario(path)
    assert scen.name == "mine" and scen.inputs(0.0)[2] == pytest.approx(0.1)
    r = glider.simulate(path, "bc", duration=4.0)
    assert r.status == "ok" and r.t.size == 201


def _broken(table, edit):
    data = copy.deepcopy(table)
    edit(data)
    return data


@pytest.mark.parametrize("edit, match", [
    (lambda d: d.pop("duration"), r"\[duration\] missing"),
    (lambda d: d.update(duration=-1.0), r"\[duration\] must be positive"),
    (lambda d: d.update(speed=3), r"\[speed\] unknown field"),
    (lambda d: d.update(segments=[]), r"\[segments\] must be a non-empty list"),
    (lambda d: d["segments"][0].update(start=1.0), r"\[segments\[0\].start\] the first segment"),
    (lambda d: d["segments"][1].update(start=0.0), r"\[segments\[1\].start\] .*increasing"),
    (lambda d: d["segments"][1].update(start=400.0), r"\[segments\[1\].start\] starts at or after"),
    (lambda d: d["segments"][0].pop("rp1"), r"\[segments\[0\].rp1\] missing"),
    (lambda d: d["segments"][0].update(m0="heavy"), r"\[segments\[0\].m0\] must be a number"),
    (lambda d: d["segments"][0].update(m0=float("nan")), r"\[segments\[0\].m0\] must be finite"),
    (lambda d: d["segments"][0].update(delta={"amplitude": 0.6}), r"delta.period\] missing"),
    (lambda d: d["segments"][0].update(delta={"amplitude": 0.6, "period": 0.0}),
     r"delta.period\] must be positive"),
    (lambda d: d["segments"][0].update(delta={"amplitude": 1, "period": 8, "freq": 1}),
     r"delta.freq\] unknown key"),
    (lambda d: d["start_offset"].update(q=1.0), r"\[start_offset.q\] unknown state"),
    (lambda d: d.update(name=""), r"\[name\] must be a non-empty string"),
])
def test_invalid_scenarios_name_file_and_field(spiral_table, edit, match):
    with pytest.raises(ScenarioError, match=match) as info:
        parse_scenario(_broken(spiral_table, edit), "my.toml")
    assert str(info.value).startswith("my.toml: ")


def test_missing_or_malformed_scenario_files(tmp_path):
    with pytest.raises(ScenarioError, match="no such scenario"):
        load_scenario("loop-the-loop")
    with pytest.raises(ScenarioError, match="does not exist"):
        load_scenario(tmp_path / "absent.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("name = [")
    with pytest.raises(ScenarioError, match=r"bad.toml: \[toml\] not valid TOML"):
        load_scenario(bad)
