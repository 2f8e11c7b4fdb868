"""Missions: the navigation filter's Jacobians and equations, the DAC as gliders report it, the
surface pause, the energy account, the generated rollout against its step, the example missions'
targets, mission-file errors, the NetCDF file and the command line."""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import glider
from glider._manifest import layout_sizes, loop_variant, vector
from glider._native import function
from glider.cli import main
from glider.errors import MissingExtraError, MissionError, ParameterError
from glider.field import Current
from glider.mission import (
    geodetic_from_local,
    load_mission,
    local_from_geodetic,
    parse_mission,
    prepare_mission,
    run_mission,
)
from glider.observer import SensorModel
from tests.reference_model import _rx, _ry, _rz

SHORT = {
    "name": "short", "capture_radius": 15.0,
    "waypoints": [{"north": 150.0, "east": 0.0}],
    "yo": {"min_depth": 1.0, "max_depth": 6.0},
    "surfacing": {"at_waypoints": True, "gps_wait": 30.0, "gps_interval": 10.0, "gps_noise": 3.0},
    "limits": {"max_depth": 10.0, "max_time": 2000.0},
    "current": {"uniform": [0.02, 0.05, 0.0]},
    "run": {"seed": 4},
    "navigation": {"surface_prior": False},
}
"""A short mission (one waypoint 150 m away) for the tests that look at single periods. Its
30 s deployment wait has 4 fixes, whose drift is 13 cm/s off per axis (1 sigma): in its 5 cm/s
current the first dive is better off without that prior (with it, seed 4 runs out of time)."""
NOISE_FREE = SensorModel.noise_free()


def short(**changes) -> glider.mission.Mission:
    data = json.loads(json.dumps(SHORT))
    for key, value in changes.items():
        section, _, name = key.partition("__")
        if name:
            data[section][name] = value
        else:
            data[section] = value
    return parse_mission(data, "short.toml")


def rotation(att):
    return _rz(att[2]) @ _ry(att[1]) @ _rx(att[0])


def _nav_point(rng):
    mean = np.r_[rng.uniform(-300, 300, 2), rng.uniform(-0.15, 0.15, 4)]
    v = np.r_[rng.uniform(0.1, 0.4), rng.uniform(-0.05, 0.05, 2)]
    att = np.r_[rng.uniform(-0.3, 0.3), rng.uniform(-0.8, 0.8), rng.uniform(-np.pi, np.pi)]
    return mean, v, att, float(rng.uniform() < 0.4), rng.uniform(0.01, 0.2)


def test_the_navigation_filters_jacobians_match_finite_differences(rng):
    """F = df/dmean, G_v = df/dv_body, G_a = df/dattitude of the generated process model, and H of
    the fix, against central differences of the generated process (1e-7 relative), 200 points."""
    process = function("glider_nav_process")
    jacobians = function("glider_nav_jacobians")

    def f(mean, v, att, surface, dt):
        return process.evaluate(mean=mean, v_body=v, attitude=att, surface=surface, dt=dt)["mean_next"]

    worst = 0.0
    for _ in range(200):
        mean, v, att, surface, dt = _nav_point(rng)
        got = jacobians.evaluate(mean=mean, v_body=v, attitude=att, surface=surface, dt=dt)
        for key, arg in (("F", 0), ("G_v", 1), ("G_a", 2)):
            point = [mean, v, att]
            columns = []
            for j in range(point[arg].size):
                step = 1e-6 * max(1.0, abs(point[arg][j]))
                up = [p.copy() for p in point]
                down = [p.copy() for p in point]
                up[arg][j] += step
                down[arg][j] -= step
                columns.append((f(*up, surface, dt) - f(*down, surface, dt)) / (2 * step))
            fd = np.column_stack(columns)
            worst = max(worst, np.abs(got[key] - fd).max() / max(1.0, np.abs(fd).max()))
        assert np.array_equal(got["H"], np.eye(2, 6))
    assert worst <= 1e-7, worst


def _unpack(nav):
    mean, cov, k = nav[:6], np.zeros((6, 6)), 6
    for i in range(6):
        for j in range(i, 6):
            cov[i, j] = cov[j, i] = nav[k]
            k += 1
    return mean, cov


def _nav_step(mean, v_body, attitude, surface, dt):
    """The filter's mean over a period, written again: underwater the position moves with the
    rotated through-water velocity plus the current, at the surface with the surface current."""
    drift = (1 - surface) * ((rotation(attitude) @ v_body)[:2] + mean[2:4]) + surface * mean[4:6]
    return np.r_[mean[:2] + dt * drift, mean[2:]]


def _fd(fun, x0, step=1e-6):
    """Central differences of ``fun`` at ``x0``, column by column."""
    cols = []
    for j in range(x0.size):
        e = np.zeros(x0.size)
        e[j] = step
        cols.append((fun(x0 + e) - fun(x0 - e)) / (2 * step))
    return np.column_stack(cols)


def test_the_navigation_filters_equations_against_numpy(rng):
    """The generated prediction and fix update are the extended Kalman filter's equations,
    written again here with NumPy: the mean by the process model, ``F P F^T + G_v S_v G_v^T +
    G_a S_a G_a^T + Q`` (the Jacobians by finite differences of the mean's map, not the generated
    ones), and the update with ``K = P H^T (H P H^T + R)^-1`` (one 2-D update, Joseph form)."""
    predict, update = function("glider_nav_predict"), function("glider_nav_update")
    sigma = np.array([3.0, 0.005, 0.0087, 1e-8, 1e-7, 1.0, 0.05])
    g_sig, v_sig, h_sig, q_c, q_s = sigma[:5]
    for _ in range(100):
        mean, v, att, surface, dt = _nav_point(rng)
        a = rng.normal(0, 1, (6, 6)) * np.r_[3, 3, 0.02, 0.02, 0.02, 0.02]
        cov = a @ a.T + np.diag([1, 1, 1e-4, 1e-4, 1e-4, 1e-4])
        nav = np.r_[mean, [cov[i, j] for i in range(6) for j in range(i, 6)]]
        f_mat = _fd(lambda m, v=v, a=att, s=surface, d=dt: _nav_step(m, v, a, s, d), mean)
        g_v = _fd(lambda vb, m=mean, a=att, s=surface, d=dt: _nav_step(m, vb, a, s, d), v)
        g_a = _fd(lambda at, m=mean, v=v, s=surface, d=dt: _nav_step(m, v, at, s, d), att)
        q = np.diag([0, 0, q_c * dt, q_c * dt, q_s * dt, q_s * dt])
        expected_cov = (f_mat @ cov @ f_mat.T + v_sig**2 * g_v @ g_v.T
                        + h_sig**2 * np.outer(g_a[:, 2], g_a[:, 2]) + q)
        got_mean, got_cov = _unpack(predict.evaluate(nav=nav, v_body=v, attitude=att, surface=surface,
                                                     navigation=sigma, dt=dt)["nav_next"])
        np.testing.assert_allclose(got_mean, _nav_step(mean, v, att, surface, dt), rtol=1e-12,
                                   atol=1e-12)
        np.testing.assert_allclose(got_cov, expected_cov, rtol=1e-6, atol=1e-9 * np.abs(cov).max())

        fix = mean[:2] + rng.normal(0, 5, 2)
        h = np.eye(2, 6)
        gain = cov @ h.T @ np.linalg.inv(h @ cov @ h.T + g_sig**2 * np.eye(2))
        keep = np.eye(6) - gain @ h
        got_mean, got_cov = _unpack(update.evaluate(nav=nav, fix=fix, navigation=sigma)["nav_next"])
        np.testing.assert_allclose(got_mean, mean + gain @ (fix - mean[:2]), rtol=1e-10, atol=1e-10)
        np.testing.assert_allclose(got_cov, keep @ cov @ keep.T + g_sig**2 * gain @ gain.T,
                                   rtol=1e-8, atol=1e-10 * np.abs(cov).max())


def test_the_first_dives_current_prior_against_numpy(rng):
    """At the end of the deployment's wait the filter fuses the pseudo-measurement ``c - s = 0``
    (error ``shear_sigma`` per axis), written again here with NumPy as one 2-D Kalman update:
    ``K = P H^T (H P H^T + R)^-1``, ``H = [0 0 I -I]``, Joseph's form; a sharp surface drift
    against a vague current gives the current the drift."""
    seed = function("glider_nav_seed_current")
    settings = dict.fromkeys(vector("nav_settings"), 0.0)
    settings.update(gps_sigma=3.0, surface_prior=1.0, shear_sigma=0.05)
    sigma = np.array([settings[k] for k in vector("nav_settings")])
    h = np.zeros((2, 6))
    h[0, 2] = h[1, 3] = 1
    h[0, 4] = h[1, 5] = -1
    r = 0.05**2 * np.eye(2)
    for _ in range(50):
        mean = rng.normal(0, 1, 6) * np.r_[100, 100, 0.1, 0.1, 0.1, 0.1]
        a = rng.normal(0, 1, (6, 6)) * np.r_[3, 3, 0.02, 0.02, 0.02, 0.02]
        cov = a @ a.T + np.diag([1, 1, 1e-4, 1e-4, 1e-4, 1e-4])
        nav = np.r_[mean, [cov[i, j] for i in range(6) for j in range(i, 6)]]
        got_mean, got_cov = _unpack(seed.evaluate(nav=nav, navigation=sigma)["nav_next"])
        gain = cov @ h.T @ np.linalg.inv(h @ cov @ h.T + r)
        keep = np.eye(6) - gain @ h
        np.testing.assert_allclose(got_mean, mean - gain @ (h @ mean), rtol=1e-10, atol=1e-12)
        np.testing.assert_allclose(got_cov, keep @ cov @ keep.T + gain @ r @ gain.T, rtol=1e-8,
                                   atol=1e-10 * np.abs(cov).max())
    vague = np.diag([1.0, 1.0, 0.2**2, 0.2**2, 1e-6, 1e-6])
    mean = np.r_[0, 0, 0, 0, 0.1, -0.03]
    nav = np.r_[mean, [vague[i, j] for i in range(6) for j in range(i, 6)]]
    got_mean, got_cov = _unpack(seed.evaluate(nav=nav, navigation=sigma)["nav_next"])
    np.testing.assert_allclose(got_mean[2:4], mean[4:6] * 0.04 / (0.04 + 1e-6 + 0.0025), rtol=1e-9)
    np.testing.assert_allclose(np.diag(got_cov)[2:4], 0.04 * (1e-6 + 0.0025) / (0.04 + 1e-6 + 0.0025),
                               rtol=1e-9)


@pytest.mark.parametrize("prior", [True, False])
def test_the_deployments_wait_gives_the_first_dive_its_current(prior):
    """The first dive starts after ``deploy_wait`` (not ``gps_wait``). With ``surface_prior`` the
    filter's depth-averaged current at the dive is the surface drift it measured during that wait
    (in a uniform current: the current, within the drift's error from 3 m fixes); without, it is
    still the zero it started from."""
    m = short(surfacing={"at_waypoints": True, "gps_wait": 30.0, "gps_interval": 10.0,
                         "gps_noise": 3.0, "deploy_wait": 300.0},
              navigation={"surface_prior": prior}, run={"seed": 4, "record_period": 0.05})
    assert m.deploy_wait == 300.0 and m.gps_wait == 30.0
    r = run_mission(m, sensors=NOISE_FREE)
    surface = r["mission.phase"] == 3
    first_dive = np.flatnonzero(~surface)[0]
    assert r.t[first_dive] == pytest.approx(300.0, abs=1e-9)
    c = np.c_[r["nav.c_north"], r["nav.c_east"]][first_dive + 1]
    s = np.c_[r["nav.s_north"], r["nav.s_east"]][first_dive + 1]
    true = np.array([0.02, 0.05])
    # 31 fixes over 300 s at 3 m: the drift's slope has 0.6 cm/s error per axis (1 sigma)
    assert np.abs(s - true).max() < 0.03
    if prior:
        assert np.abs(c - s).max() < 0.01          # c takes the drift; s keeps its own estimate
        assert np.abs(c - true).max() < 0.03
    else:
        assert np.abs(c).max() < 1e-12


def _offsets(setup) -> dict[str, int]:
    """Where each block of the mission loop's state starts."""
    sizes = layout_sizes(loop_variant(setup.variant)["state_layout"])
    return {name: sum(n for _, n in sizes[:i]) for i, (name, _) in enumerate(sizes)}


def test_a_pilots_prior_current_starts_the_filter():
    """``navigation.prior_current`` starts the filter's depth-averaged current there, with
    ``prior_current_sigma``; given the true current, the first segment's error before its fix is
    a few percent instead of the current over the speed (22 % without)."""
    m = short(navigation={"surface_prior": False, "prior_current": [0.02, 0.05]})
    assert m.prior_current == (0.02, 0.05) and m.navigation["prior_current_sigma"] == 0.01
    setup = prepare_mission(m)
    at = _offsets(setup)
    mean, cov = _unpack(setup.initial[at["nav_state"]:at["nav_state"] + 27])
    np.testing.assert_array_equal(mean[2:4], [0.02, 0.05])
    np.testing.assert_allclose(np.diag(cov)[2:6], [0.01**2, 0.01**2, 0.2**2, 0.2**2], rtol=1e-15)
    with_prior = run_mission(m).segments[0]["error_percent"]
    without = run_mission(short()).segments[0]["error_percent"]
    assert with_prior < 5 and without > 15, (with_prior, without)


def test_a_surfacing_whose_first_fix_falls_short_makes_no_degenerate_segment():
    """The survey whose first surfacing's first fix falls short of confirming the capture: the
    rest of the wait confirms it (a later fix, or the line through the fixes), and no segment is
    degenerate (when only the first fix could confirm, this glider dived at the end of the wait,
    turned up at once inside half the capture radius and surfaced again 0.15 s later). Flown
    without the check dive, as this case was found."""
    base = glider.mission.load_mission("lake-survey")
    m = replace(base, deploy_wait=300.0, seed=1, check_dive=0.0)
    r = run_mission(m)
    assert r.status == "complete" and all(w["reached"] for w in r.waypoints)
    segments = r.segments
    assert len(segments) == len(m.waypoints), r.segment_table()
    assert min(s["duration"] for s in segments) > 600, r.segment_table()


def _line(times, positions, at):
    slope, intercept = np.polyfit(times, positions, 1)
    return intercept + slope * at


def test_the_dac_is_exact_on_a_noise_free_straight_segment_in_a_uniform_current():
    """A straight first segment (no current estimate yet: the glider holds its heading and drifts),
    no sensor or GPS noise, the observer started exact, a uniform current of (3, 8) cm/s, the
    example's yo band (1-10 m). The reported DAC is the formula recomputed here from the recorded fixes (a
    least-squares line through each surface wait's fixes) and the recorded through-water
    displacement (1e-12), and it is the current within 1e-4 m/s: what is left is the velocity
    observer's own mean error over the yos (it sees the along-track velocity through depth alone;
    the error comes at the inflexions, so it grows with their number), about 5e-5 m/s along the
    track and 1e-6 across it; the true time-mean current at the vehicle is the current (1e-12)."""
    c = np.array([0.03, 0.08])
    m = short(current={"uniform": [0.03, 0.08, 0.0]}, surfacing__gps_noise=0.0,
              yo={"min_depth": 1.0, "max_depth": 10.0},
              run={"observer_init_error": 0.0, "record_period": 0.05},
              waypoints=[{"north": 300.0, "east": 0.0}], limits={"max_depth": 15.0, "max_time": 3000.0})
    r = run_mission(m, sensors=NOISE_FREE)
    assert r.status == "complete"
    seg = r.segments[0]
    assert seg["duration"] > 1000
    during = (r.t >= seg["dive"]) & (r.t <= seg["surface"] - 60)   # before the climb's last turn
    track = np.column_stack([r["x.x"][during], r["x.y"][during]])
    chord = (track[-1] - track[0]) / np.linalg.norm(track[-1] - track[0])
    off = (track - track[0]) @ np.array([-chord[1], chord[0]])
    assert np.abs(off).max() < 1.0                        # straight over ground, within 1 m
    np.testing.assert_allclose([seg["true_north"], seg["true_east"]], c, rtol=0, atol=1e-12)
    fixes = r.fixes
    before = fixes["t"] <= seg["dive"] + 1e-9
    after = (fixes["t"] >= seg["surface"] - 1e-9) & (fixes["t"] <= seg["surface"] + m.gps_wait + 1e-9)
    dive = [_line(fixes["t"][before], fixes[k][before], seg["dive"]) for k in ("north", "east")]
    surface = [_line(fixes["t"][after], fixes[k][after], seg["surface"]) for k in ("north", "east")]
    t, rows = r.events
    names = vector("mission_state")
    k_dive, k_surface = (int(np.argmin(np.abs(t - x))) for x in (seg["dive"], seg["surface"]))
    tw = [rows[k_surface, names.index(f"tw_{k}")] - rows[k_dive, names.index(f"tw_{k}")]
          for k in ("north", "east")]
    formula = (np.array(surface) - np.array(dive) - np.array(tw)) / seg["duration"]
    np.testing.assert_allclose([seg["dac_north"], seg["dac_east"]], formula, rtol=0, atol=1e-12)
    error = np.array([seg["dac_north"], seg["dac_east"]]) - c
    assert np.abs(error).max() <= 1e-4, error
    assert abs(error[1]) <= 1e-5, error                  # across the track: nothing left


def test_the_surface_pause():
    """At the surface the flight is paused (depth, attitude, velocities held), the vehicle drifts
    with the water (exactly dt times the current per period), and GPS fixes come every
    gps_interval from the surfacing to the dive, both included."""
    m = short(run={"record_period": 0.05, "seed": 4})
    r = run_mission(m)
    surface = r["mission.phase"] == 3
    assert surface[0]                                   # the deployment's wait
    rises = np.flatnonzero(np.diff(surface.astype(int)) == 1) + 1
    falls = np.flatnonzero(np.diff(surface.astype(int)) == -1) + 1
    start = rises[0]                                    # the first surfacing after the deployment
    stop = falls[falls > start][0] - 1                  # its last period at the surface
    assert stop - start == round(m.gps_wait / m.dt) - 1
    held = r.blocks["x"][start + 1:stop + 1, 2:12]
    assert np.array_equal(held, np.repeat(held[:1], len(held), axis=0))
    drift = np.diff(r.blocks["x"][start:stop + 1, 0:2], axis=0)
    np.testing.assert_allclose(drift, np.tile(0.05 * np.array([0.02, 0.05]), (len(drift), 1)),
                               rtol=0, atol=1e-12)
    fixes = r.fixes["t"]
    t0, t1 = r.t[start], r.t[stop + 1] if stop + 1 < r.t.size else r.duration
    during = fixes[(fixes >= t0 - 1e-9) & (fixes <= t1 + 1e-9)]
    np.testing.assert_allclose(np.diff(during), m.gps_interval, atol=1e-9)
    assert during[0] == pytest.approx(t0) and during.size == round(m.gps_wait / m.gps_interval) + 1


def test_the_energy_account():
    """The hotel energy is the hotel load over the mission plus the surface load at the surface;
    the pump's is the buoyancy gained times the pressure (depth plus the pump's own) over the
    water's density and the efficiency; the movable mass's and the tail's their travel times their
    energy per unit. Recomputed from the records of every period."""
    m = short(run={"record_period": 0.05, "seed": 4}, limits={"max_depth": 10.0, "max_time": 900.0})
    r = run_mission(m)
    e = dict(r.params.energy)
    surface = r["mission.phase"] == 3
    dt = m.dt
    hotel = dt * (e["hotel_power"] * r.t.size + e["surface_power"] * surface.sum())
    assert r.energy["hotel"] == pytest.approx(hotel, rel=1e-9)
    u = np.vstack([r.setup.initial[12:15], r.blocks["u"]])
    depth = r["x.z"]
    rho, g = r.params.rho, r.params.g
    gained = np.clip(u[:-1, 0] - u[1:, 0], 0, None)
    pump = np.sum(gained / rho * (rho * g * np.clip(depth, 0, None) + e["pump_pressure"])
                  / e["pump_efficiency"])
    mass = e["mass_energy"] * np.abs(np.diff(u[:, 1])).sum()
    tail = e["tail_energy"] * np.abs(np.diff(u[:, 2])).sum()
    final = r.energy
    assert final["pump"] == pytest.approx(pump, rel=1e-9)
    assert final["mass"] == pytest.approx(mass, rel=1e-9)
    assert final["tail"] == pytest.approx(tail, rel=1e-9)
    assert final["total"] == pytest.approx(pump + mass + tail + hotel, rel=1e-9)


def _wait_state(m, setup, **mission_state):
    """The step's state at ``clock`` 10000 with the mission state's fields changed; the blocks'
    offsets."""
    at = _offsets(setup)
    names = vector("mission_state")
    s = setup.initial.copy()
    s[at["clock"]] = 10000
    block = slice(at["mission_state"], at["mission_state"] + len(names))
    state = dict(zip(names, s[block], strict=True))
    state.update(mission_state)
    s[block] = [state[n] for n in names]
    return s, at, block, names


@pytest.mark.parametrize("distance, confirmed", [(10.0, True), (11.0, False)])
def test_a_capture_is_confirmed_where_the_glider_surfaced(distance, confirmed):
    """At the end of a surface wait whose fixes did not confirm the capture, the line through them
    does when the point it puts the *surfacing* at is within the radius by two of its standard
    deviations (13 fixes of 3 m: 1.57 m per axis, 2 sqrt(2) of it 4.45 m): the glider came up
    10 m from the waypoint of a 15 m radius (confirmed; the mission, one waypoint, is done) or
    11 m (not), and drifted 0.15 m/s away during the wait, 28 m from it at the last fix. The true
    distance recorded for the capture is the one at the surfacing."""
    m = replace(short(), gps_wait=120.0)
    setup = prepare_mission(m)
    t = 10000 * m.dt
    point = np.array(m.waypoints[0]) + np.array([-distance, 0.0])
    taus = np.arange(13) * 10.0
    north = point[0] - 0.15 * taus                      # drifting away, to the south
    s, at, block, names = _wait_state(
        m, setup, phase=3.0, t_surface=t - 120.0, profile=7.0, waypoint=0.0, confirmed=0.0,
        next_fix=t + 10.0, fit_n=13.0, fit_t=taus.sum(), fit_tt=(taus**2).sum(),
        fit_north=north.sum(), fit_t_north=(taus * north).sum(), fit_east=13 * point[1],
        fit_t_east=taus.sum() * point[1], surface_distance=7.0, capture_distance=0.0, status=0.0,
        done=0.0)
    step = function(f"glider_step_{setup.variant}", **setup.arguments, dt=m.dt)
    after = step.evaluate(s=s, u_copy=np.zeros(3), noise=np.zeros(11))["s_next"]
    new = dict(zip(names, after[block], strict=True))
    assert new["fixes"] == 0                               # no fix in this period
    if confirmed:
        assert new["waypoint"] == 1 and new["done"] == 1 and new["status"] == 1
        assert new["capture_distance"] == 7.0
    else:
        assert new["waypoint"] == 0 and new["done"] == 0 and new["phase"] == 2


@pytest.mark.parametrize("already", [False, True])
def test_a_wait_confirms_one_capture(already, monkeypatch):
    """Two waypoints 2 m apart, the filter at the second with a small covariance, a fix due: the
    fix confirms the target (the second waypoint, the first being done) unless this wait has
    already confirmed one. A file (and check_mission) refuses waypoints within the capture
    radius; the generated step is tested on them all the same."""
    import glider.mission

    m = replace(short(waypoints=[{"north": 150.0, "east": 0.0}, {"north": 250.0, "east": 0.0}]),
                gps_wait=120.0, waypoints=((150.0, 0.0), (152.0, 0.0)))   # a file may not say so
    with pytest.raises(MissionError, match="not more than twice the capture radius"):
        prepare_mission(m)
    monkeypatch.setattr(glider.mission, "check_mission", lambda mission: mission)
    setup = prepare_mission(m)
    t = 10000 * m.dt
    s, at, block, names = _wait_state(
        m, setup, phase=3.0, t_surface=t - 50.0, profile=7.0, waypoint=1.0,
        confirmed=float(already), next_fix=t, status=0.0, done=0.0)
    nav = np.r_[152.0, 0.0, 0, 0, 0, 0]
    cov = np.diag([0.5, 0.5, 1e-4, 1e-4, 1e-4, 1e-4])
    s[at["nav_state"]:at["nav_state"] + 27] = np.r_[nav, [cov[i, j] for i in range(6)
                                                          for j in range(i, 6)]]
    step = function(f"glider_step_{setup.variant}", **setup.arguments, dt=m.dt)
    noise = np.zeros(11)
    after = step.evaluate(s=s, u_copy=np.zeros(3), noise=noise)["s_next"]
    new = dict(zip(names, after[block], strict=True))
    assert new["fixes"] == dict(zip(names, s[block], strict=True))["fixes"] + 1
    assert new["waypoint"] == (1 if already else 2)


def test_the_rollout_is_its_step_and_chunking_changes_nothing():
    """The generated mission loop equals its step function called period by period (bitwise), and
    the chunked run used for the progress bar equals one call (bitwise)."""
    m = short(run={"record_period": 0.05, "seed": 2}, limits={"max_depth": 10.0, "max_time": 400.0})
    setup = prepare_mission(m)
    one = run_mission(setup, chunks=1)
    many = run_mission(setup, chunks=37)
    assert one.steps == many.steps
    for key in one.blocks:
        assert np.array_equal(one.blocks[key], many.blocks[key]), key
    step = function(f"glider_step_{setup.variant}", **setup.arguments, dt=m.dt)
    rng = np.random.default_rng(m.seed)
    noise = setup.noise(rng, 3000)
    s = setup.initial.copy()
    sizes = layout_sizes(loop_variant(setup.variant)["record"])
    for k in range(3000):
        out = step.evaluate(s=s, u_copy=np.zeros(3), noise=noise[k])
        expected = np.concatenate([one.blocks[name][k] for name, _ in sizes])
        assert np.array_equal(out["out"], expected), k
        s = out["s_next"]


@pytest.mark.parametrize("name", ["lake-survey", "lake-survey-shear"])
def test_the_example_missions_meet_their_targets(name):
    """The packaged lake survey (seeded), in the uniform 10 cm/s current and in the sheared one:
    every waypoint reached (the true distance at the confirming fix within the capture radius),
    the DAC within 1 cm/s of the true time-mean current on every segment after the first, and the
    position error just before each fix within 5 % of the distance travelled underwater after the
    first segment. The first segment is the 15 min check dive, flown on the surface drift of the
    deployment's 10-minute wait: in the uniform current that is the current, and the first
    segment meets the 5 % too; in the sheared one the surface (15 cm/s east) is not the depth mean
    (about 10 cm/s), so the first segment's error stays above 15 %, though below the same
    mission's without the prior. The check dive's surfacing gives every leg to a waypoint a
    measured current: one segment per waypoint after it, no dive back."""
    r = run_mission(name)
    assert r.status == "complete"
    assert all(w["reached"] for w in r.waypoints), r.waypoint_table()
    segments = r.segments
    assert r.mission.check_dive == 900.0
    assert len(segments) == 1 + len(r.waypoints), r.segment_table()
    assert 900.0 <= segments[0]["duration"] <= 1000.0, r.segment_table()
    for s in segments[1:]:
        assert s["dac_error"] <= 0.01, r.segment_table()
        assert s["error_percent"] <= 5.0, r.segment_table()
    assert 1.8 * 3600 <= r.duration <= 2.8 * 3600
    if name == "lake-survey":
        assert segments[0]["error_percent"] <= 5.0, r.segment_table()
    else:
        m = r.mission
        blind = run_mission(replace(m, navigation={**m.navigation, "surface_prior": 0.0}))
        assert 15 < segments[0]["error_percent"] < blind.segments[0]["error_percent"], (
            r.segment_table(), blind.segment_table())


def test_the_check_dive_ends_the_first_dive_only():
    """``surfacing.check_dive = 200``: the first dive turns up after 200 s underwater (its segment
    is that plus the climb, under a minute from the 6 m band), the next dive is not cut short
    (it lasts until the waypoint), and the leg after the check dive flies on the current its
    surfacing measured: its error before the fix is under half the first segment's without the
    check dive, which flies the 150 m on no current (``surface_prior`` off in this mission)."""
    m = replace(short(), max_time=4000.0)
    plain = run_mission(m)
    checked = run_mission(replace(m, check_dive=200.0))
    assert plain.status == checked.status == "complete"
    assert all(w["reached"] for w in checked.waypoints), checked.waypoint_table()
    first, leg = checked.segments[0], checked.segments[1]
    assert 200.0 <= first["duration"] <= 260.0, checked.segment_table()
    assert plain.segments[0]["duration"] > 400.0, plain.segment_table()
    assert leg["duration"] > 260.0, checked.segment_table()
    assert leg["error_percent"] < 0.5 * plain.segments[0]["error_percent"], (
        checked.segment_table(), plain.segment_table())


def test_a_mission_that_runs_out_of_time_surfaces_and_ends():
    m = short(limits={"max_depth": 10.0, "max_time": 200.0})
    r = run_mission(m)
    assert r.status == "aborted: time limit"
    assert r["mission.phase"][-1] == 3 and r.duration < 200 + 200
    assert not any(w["reached"] for w in r.waypoints)


def test_a_mission_out_of_time_at_the_surface_ends_there():
    """The survey surfacing every 2 yos runs out of time during a surface wait: the mission ends
    at that wait (status: time limit) instead of diving past the limit, being turned back at once
    and surfacing again within a period (a degenerate last segment, its DAC 11 m/s)."""
    m = glider.mission.with_rules(glider.mission.load_mission("lake-survey"), "every_yos=2+at_waypoints")
    r = run_mission(m)
    assert r.status == "aborted: time limit"
    assert r.duration <= m.max_time + m.gps_wait + 1
    assert min(s["duration"] for s in r.segments) > 200, r.segment_table()
    assert max(s["dac_error"] for s in r.segments) < 0.05, r.segment_table()


@pytest.mark.parametrize("left", [20.0, 60.0])
def test_no_dive_is_started_that_the_time_limit_would_cut_short(left):
    """A surface wait that ends less than a surface wait (30 s here) before the time limit ends
    the mission there (status: time limit) rather than start a dive the limit would turn back at
    once, a segment too short for its DAC; with more time left the glider dives, and the limit
    turns it back at least a wait later."""
    m = replace(short(), max_time=10000.0)
    base = run_mission(m)
    assert len(base.segments) >= 2, base.segment_table()
    dive = base.segments[1]["dive"]
    r = run_mission(replace(m, max_time=dive + left))
    assert r.status == "aborted: time limit", r.segment_table()
    if left < m.gps_wait:
        assert len(r.segments) == 1 and r.duration <= dive + m.dt + 1e-6, r.segment_table()
    else:
        assert len(r.segments) == 2 and r.segments[1]["duration"] >= m.gps_wait, r.segment_table()


BAD_FILES = [
    ("extra = 1\n", "[extra] unknown key"),
    ("", "[yo] table is missing", "yo"),
    ("", "[yo.max_depth] must be more than 1 m below", ("yo", "max_depth", 1.5)),
    ("", "[waypoints[0]] needs either north and east", ("waypoints", [{"north": 1.0}])),
    ("", "[waypoints[0]] is given in lat/lon: the file needs a [frame]",
     ("waypoints", [{"lat": 46.0, "lon": 6.0}])),
    ("", "[run.law] must be one of", ("run", "law", "pid")),
    ("", "[surfacing.gps_wait] must be a whole number of gps_interval", ("surfacing", "gps_wait", 25.0)),
    ("", "[surfacing.surface_depth] must be shallower", ("surfacing", "surface_depth", 1.2)),
    ("", "[limits.max_depth] must be more than 0.5 m below", ("limits", "max_depth", 6.2)),
    ("", "[surfacing] needs a surfacing rule", ("surfacing", "at_waypoints", False)),
    ("", "[waypoints] has 17 waypoints; at most 16", ("waypoints", [{"north": 1.0, "east": 2.0}] * 17)),
    ("", "[surfacing.every_yos] must be a whole number", ("surfacing", "every_yos", 1.5)),
    ("", "[current.speed] unknown key", ("current", "speed", 0.1)),
    ("", "[capture_radius] must be positive", ("capture_radius", None, -3.0)),
    ("", "[run.record_period] must not exceed half of surfacing.gps_interval",
     ("run", "record_period", 20.0)),
    ("", "[run.record_period] must not exceed half of surfacing.gps_interval",
     ("run", "record_period", 10.0)),
    ("", "[waypoints[1]] is 0.0 m from waypoints[0], not more than twice the capture radius",
     ("waypoints", [{"north": 100.0, "east": 0.0}] * 2)),
    ("", "[waypoints[1]] is 30.0 m from waypoints[0], not more than twice the capture radius (15 m)",
     ("waypoints", [{"north": 100.0, "east": 0.0}, {"north": 130.0, "east": 0.0}])),
    ("start_time = 2025-06-02T08:00:00\n", "[start_time] must name its zone"),   # a TOML datetime
    ("", "[start_time] must be within the years 1970-2200",
     ("start_time", None, "1970-01-01T00:30:00+01:00")),
    ("", "[waypoints[0]] is 10000.0 km from the frame's origin; at most 20 km",
     ("waypoints", [{"north": 1e7, "east": 0.0}])),
    ("", "[surfacing.every_seconds] must be 0 (none) or at least surfacing.gps_wait",
     ("surfacing", "every_seconds", 1.0)),
    ("", "[start_time] must be within the years 1970-2200", ("start_time", None, "9999-12-31T23:59:59Z")),
    ("", "[guidance.gain] unknown key", ("guidance", "gain", 1.0)),
    ("", "[run.robust.tau] unknown setting", ("run", "robust", {"tau": 1.0})),
    ("", "[name] must be a non-empty string", ("name", None, "")),
    ("", "[start_time] must be an ISO 8601", ("start_time", None, "yesterday")),
    ("", "[surfacing.deploy_wait] must be a whole number of gps_interval",
     ("surfacing", "deploy_wait", 95.0)),
    ("", "[navigation.surface_prior] must be true or false", ("navigation", "surface_prior", 1)),
    ("", "[navigation.prior_current] must be [north, east]", ("navigation", "prior_current", [0.1])),
    ("", "[surfacing.deploy_wait] must be shorter than limits.max_time",
     ("surfacing", "deploy_wait", 3000.0)),
    ("", "[navigation.shear_sigma] must be non-negative", ("navigation", "shear_sigma", -0.1)),
    ("", "[surfacing.check_dive] must be non-negative", ("surfacing", "check_dive", -60.0)),
    ("", "[surfacing.check_dive] must be 0 (none) or at least surfacing.gps_wait",
     ("surfacing", "check_dive", 10.0)),
    ("", "[surfacing.check_dive] must be a number", ("surfacing", "check_dive", True)),
    ("", "[surfacing.check_dive] must be a number", ("surfacing", "check_dive", "900")),
    ("", "[metadata.history] is written from the run and cannot be set",
     ("metadata", "history", "edited by hand")),
    ("", "[metadata.geospatial_lat_min] is written from the run", ("metadata", "geospatial_lat_min", "0")),
    ("", "[metadata.license] must be a non-empty string (global attributes are strings), got 1",
     ("metadata", "license", 1)),
    ("", "[metadata.project] must be a non-empty string", ("metadata", "project", " ")),
    ("", "[metadata] must be a table", ("metadata", "A Pilot")),
]


def _toml(data: dict) -> str:
    lines, tables = [], []
    for key, value in data.items():
        if isinstance(value, dict):
            tables.append((key, value))
        elif isinstance(value, list) and value and isinstance(value[0], dict):
            continue
        else:
            lines.append(f"{key} = {json.dumps(value)}")
    for key, value in tables:
        lines.append(f"[{key}]")
        for k, v in value.items():
            lines.append(f"{k} = {_inline(v)}")
    for key, value in data.items():
        if isinstance(value, list) and value and isinstance(value[0], dict):
            for item in value:
                lines.append(f"[[{key}]]")
                lines += [f"{k} = {_inline(v)}" for k, v in item.items()]
    return "\n".join(lines) + "\n"


def _inline(value) -> str:
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{k} = {_inline(v)}" for k, v in value.items()) + " }"
    if isinstance(value, bool):
        return "true" if value else "false"
    return json.dumps(value)


@pytest.mark.parametrize("case", BAD_FILES, ids=[c[1][:40] for c in BAD_FILES])
def test_mission_file_errors_name_the_file_and_the_key(tmp_path, case):
    prefix, message, *change = case
    data = json.loads(json.dumps(SHORT))
    if change:
        change = change[0]
        if isinstance(change, str):
            del data[change]
        elif len(change) == 2:
            data[change[0]] = change[1]
        elif change[1] is None:
            data[change[0]] = change[2]
        else:
            data.setdefault(change[0], {})[change[1]] = change[2]
    path = tmp_path / "bad.toml"
    path.write_text(prefix + _toml(data))
    with pytest.raises(MissionError) as info:
        load_mission(path)
    assert str(info.value).startswith(f"{path}: [") and message in str(info.value), str(info.value)
    assert "\n" not in str(info.value)


def test_mission_files_that_cannot_be_read(tmp_path):
    path = tmp_path / "broken.toml"
    path.write_text("name = \n")
    with pytest.raises(MissionError, match=r"broken.toml: \[toml\] not valid TOML"):
        load_mission(path)
    with pytest.raises(MissionError, match=r"missing.toml: \[file\] does not exist"):
        load_mission(tmp_path / "missing.toml")
    with pytest.raises(MissionError, match=r"no such mission \(packaged: \['lake-survey'"):
        load_mission("lake-tour")


def test_the_local_frame_and_lat_lon():
    """Lat/lon and local metres (WGS84 radii at the origin) are inverse to each other; a
    thousandth of a degree at 46.45 N is 111.160 m north (meridional radius 6 369 048 m) and
    76.833 m east (prime-vertical radius times cos(lat), 4 402 475 m); a waypoint given in lat/lon
    lands where its metres say."""
    origin = (46.45, 6.60)
    north, east = local_from_geodetic(46.451, 6.601, origin)
    assert north == pytest.approx(111.160, abs=0.001) and east == pytest.approx(76.833, abs=0.001)
    lat, lon = geodetic_from_local(np.array([north]), np.array([east]), origin)
    assert lat[0] == pytest.approx(46.451, abs=1e-12) and lon[0] == pytest.approx(6.601, abs=1e-12)
    data = json.loads(json.dumps(SHORT))
    data["frame"] = {"lat": 46.45, "lon": 6.60}
    data["waypoints"] = [{"lat": 46.451, "lon": 6.601}]
    assert parse_mission(data).waypoints[0] == pytest.approx((north, east))


def test_the_vehicle_files_energy_table(tmp_path):
    text = Path(glider.load_params().source).read_text()
    for old, new, message in [
        ("pump_efficiency = { value = 0.3,", "pump_efficiency = { value = 1.3,",
         r"\[energy.pump_efficiency\] must be in"),
        ("hotel_power     = { value = 0.5,", "hotel_power     = { value = -0.5,",
         r"\[energy.hotel_power\] must be non"),
        ("tail_energy ", "tale_energy ", r"\[energy.tale_energy\] unknown entry"),
    ]:
        assert old in text
        path = tmp_path / "vehicle.toml"
        path.write_text(text.replace(old, new))
        with pytest.raises(ParameterError, match=message):
            glider.load_params(path)


@pytest.fixture(scope="module")
def flown():
    return run_mission(short(run={"seed": 3}))


def test_the_netcdf_file(tmp_path, flown):
    """The file opens with xarray and carries the IOOS glider DAC variables and attributes (and
    OG1's phase and GPS variables), with the values of the run."""
    xr = pytest.importorskip("xarray")
    from glider.netcdf import QC_MEANINGS, write_netcdf

    path = write_netcdf(flown, tmp_path / "mission.nc")
    ds = xr.open_dataset(path)
    for name in ("trajectory", "time", "lat", "lon", "depth", "pressure", "profile_id", "u", "v",
                 "time_uv", "lat_uv", "lon_uv", "phase", "dead_reckoning", "platform", "time_qc",
                 "lat_qc", "lon_qc", "depth_qc", "pressure_qc", "u_qc", "v_qc", "time_uv_qc",
                 "lat_uv_qc", "lon_uv_qc", "time_gps", "lat_gps", "lon_gps", "lat_true", "lon_true",
                 "u_true", "v_true", "position_error_before_fix", "segment_energy"):
        assert name in ds.variables, name
    assert ds.attrs["featureType"] == "trajectory"
    assert ds.attrs["navigation_prior"] == ("depth-averaged current before the first dive: pilot's "
                                            "prior none (0 +- 0.2 m/s); surface drift of the 30 s "
                                            "deployment wait not used")
    assert ds.attrs["format_version"] == "IOOS_Glider_NetCDF_v2.0.nc"
    assert "CF-1.8" in ds.attrs["Conventions"] and "ACDD-1.3" in ds.attrs["Conventions"]
    assert ds["trajectory"].attrs["cf_role"] == "trajectory_id"
    assert str(ds["trajectory"].values) == "short-20250602T0800"
    assert ds["u"].attrs["standard_name"] == "eastward_sea_water_velocity"
    assert ds["v"].attrs["units"] == "m s-1" and ds["u"].attrs["ancillary_variables"] == "u_qc"
    assert ds["lat_qc"].attrs["flag_meanings"] == QC_MEANINGS
    assert ds["time"].attrs["standard_name"] == "time" and ds["lat"].attrs["units"] == "degrees_north"
    assert list(ds["phase"].attrs["flag_values"]) == [1, 2, 3]
    segments = flown.segments
    np.testing.assert_allclose(ds["u"].values, [s["dac_east"] for s in segments])
    np.testing.assert_allclose(ds["v"].values, [s["dac_north"] for s in segments])
    assert ds.sizes["time"] == flown.t.size and ds.sizes["gps"] == flown.fixes["t"].size
    phase = ds["phase"].values
    np.testing.assert_array_equal(ds["dead_reckoning"].values, (phase != 3).astype(float))
    lat, lon = geodetic_from_local(flown["nav.x_nav"], flown["nav.y_nav"], flown.mission.origin)
    np.testing.assert_allclose(ds["lat"].values, lat)
    np.testing.assert_allclose(ds["lon"].values, lon)
    start = np.datetime64("2025-06-02T08:00:00")
    assert ds["time"].values[0] == start
    assert set(np.unique(ds["lat_qc"].values)) <= {1.0, 2.0}
    # IOOS's per-profile variables: the record nearest each profile's mid-point
    ids = np.unique(ds["profile_id"].values[ds["profile_id"].values >= 1])
    np.testing.assert_array_equal(ds["profile"].values, ids)
    assert ids.size >= 4 and np.all(np.diff(ds["profile_time"].values) > np.timedelta64(0))
    for k in (0, ids.size - 1):
        inside = ds["time"].values[ds["profile_id"].values == ids[k]]
        middle = inside[0] + (inside[-1] - inside[0]) / 2
        assert abs(ds["profile_time"].values[k] - middle) <= np.timedelta64(1, "s")
        at = np.flatnonzero(ds["time"].values == ds["profile_time"].values[k])[0]
        assert ds["profile_lat"].values[k] == ds["lat"].values[at]
    # every variable says what it is (ACDD), the truth is a model result and flags are quality
    for name, var in ds.variables.items():
        assert "coverage_content_type" in var.attrs, name
    assert ds["lat_true"].attrs["coverage_content_type"] == "modelResult"
    assert ds["lat_qc"].attrs["coverage_content_type"] == "qualityInformation"
    # which waypoints were truly reached, and when the mission took each as reached
    assert ds["waypoint_reached"].values.tolist() == [int(w["reached"]) for w in flown.waypoints]
    np.testing.assert_array_equal(ds["waypoint_distance_true"].values,
                                  [w["true_distance"] for w in flown.waypoints])      # NaN: never
    # the depth sensor the file describes is the run's
    assert ds["depth"].attrs["accuracy"] == flown.setup.sensors.depth_noise
    assert ds["depth"].attrs["instrument"] == "instrument_depth" and "instrument_depth" in ds.variables
    depth_all = np.r_[ds["depth"].values, ds["depth_true"].values]
    assert ds.attrs["geospatial_vertical_min"] == np.nanmin(depth_all)
    assert ds.attrs["geospatial_vertical_max"] == np.nanmax(depth_all)
    assert ds.attrs["time_coverage_duration"] == f"PT{round(flown.duration):d}S"
    # the global attributes the writer computes are exactly those a mission file may not set
    from glider.mission import NETCDF_COMPUTED, NETCDF_DESCRIPTIVE
    assert set(ds.attrs) == NETCDF_COMPUTED | NETCDF_DESCRIPTIVE
    ds.close()
    # as IOOS's format (and CF for a dimension variable) asks: no fill value on time, the
    # trajectory a character array on traj_strlen
    netCDF4 = pytest.importorskip("netCDF4")
    with netCDF4.Dataset(path) as raw:
        assert "_FillValue" not in raw["time"].ncattrs()
        assert raw["trajectory"].dimensions == ("traj_strlen",)
        for name in ("time_uv", "profile_time"):            # IOOS gives these -999, not NaN
            assert raw[name].getncattr("_FillValue") == -999.0, name
        assert "_FillValue" not in raw["time_gps"].ncattrs()


def test_the_netcdf_file_takes_the_teams_metadata(tmp_path):
    """A mission file's [metadata] lands in the file's global attributes (the platform's WMO id
    too), and replaces a descriptive default."""
    xr = pytest.importorskip("xarray")
    from glider.netcdf import write_netcdf

    mission = short(run={"seed": 3},
                    metadata={"creator_name": "A Pilot", "license": "CC-BY-4.0", "wmo_id": "4801518",
                              "title": "Trial dive"})
    path = write_netcdf(run_mission(mission), tmp_path / "mission.nc")
    with xr.open_dataset(path) as ds:
        assert ds.attrs["creator_name"] == "A Pilot" and ds.attrs["license"] == "CC-BY-4.0"
        assert ds.attrs["title"] == "Trial dive" and ds["platform"].attrs["wmo_id"] == "4801518"
        assert ds.attrs["history"].startswith("glider ")


def test_netcdf_without_xarray_is_a_one_line_error(tmp_path, monkeypatch, flown, capsys):
    """Without the extra the package works, and asking for NetCDF says what to install, in one
    line (the command line before running anything, exit 2)."""
    monkeypatch.setitem(sys.modules, "xarray", None)
    from glider.netcdf import write_netcdf

    with pytest.raises(MissingExtraError, match=r"pip install 'glider\[netcdf\]'"):
        write_netcdf(flown, tmp_path / "x.nc")
    assert not (tmp_path / "x.nc").exists()
    code = main(["mission", "lake-survey", "--out", str(tmp_path / "out"), "--no-progress"])
    err = capsys.readouterr().err
    assert code == 2 and err.startswith("glider: error: writing NetCDF needs xarray")
    assert err.count("\n") == 1
    assert not (tmp_path / "out" / "mission.md").exists()


def test_the_command_line(tmp_path):
    """`glider mission FILE --out DIR` writes the NetCDF file, the figure, the tables and the
    run's manifest; a mission that does not complete exits 1 (its outputs still written)."""
    path = tmp_path / "short.toml"
    path.write_text(_toml(SHORT))
    out = tmp_path / "out"
    run = subprocess.run([sys.executable, "-m", "glider", "mission", str(path), "--out", str(out),
                          "--no-progress", "--prior-current", "0.02,0.05"], capture_output=True,
                         text=True)
    assert run.returncode == 0, run.stderr
    for name in ("mission.nc", "mission.png", "mission.md", "mission.json", "glider-run.json"):
        assert (out / name).is_file(), name
    assert "| segment |" in run.stdout and "within the radius" in run.stdout
    report = json.loads((out / "mission.json").read_text())
    assert report["summary"]["status"] == "complete"
    assert report["segments"][0]["error_percent"] < 5            # the prior current was used
    data = json.loads(json.dumps(SHORT))
    data["limits"]["max_time"] = 150.0
    path.write_text(_toml(data))
    run = subprocess.run([sys.executable, "-m", "glider", "mission", str(path), "--out", str(out),
                          "--no-progress", "--no-netcdf"], capture_output=True, text=True)
    assert run.returncode == 1 and "did not complete: aborted: time limit" in run.stderr
    assert (out / "mission.md").is_file() and not (out / "mission.nc").exists()


def test_missions_need_the_paper_configuration_and_an_energy_table():
    with pytest.raises(glider.ArgumentError, match="paper configuration"):
        prepare_mission(short(), glider.load_params("rogue"))
    plain = replace(glider.load_params(), energy=None)
    with pytest.raises(glider.ArgumentError, match=r"no \[energy\] table"):
        prepare_mission(short(), plain)
    r = run_mission(short(limits={"max_depth": 10.0, "max_time": 300.0}),
                    current=Current(uniform=(0.0, 0.0, 0.0)))
    assert r.mission.current.is_still


def test_the_reports_numbers_by_their_definitions():
    """What a review's mutations showed unchecked: each segment's energy runs from its dive to the
    next dive (its surfacing included), so the segments' energies and the deployment wait's add
    up to the mission's, per consumer; the summary's DAC and position errors are over the
    segments after the first, its first error the first segment's; a fix's true position is the
    vehicle's at the fix (records every period here)."""
    r = run_mission(load_mission("lake-survey-shear"))     # its first segment's DAC the worst
    segs = r.segments                      # (the last had ended at the last record, 0.15 J short)
    wait = {k: float(np.interp(segs[0]["dive"], r.t, r[f"mission.energy_{k}"]))
            for k in ("pump", "mass", "tail", "hotel")}
    for key in wait:
        assert sum(s[f"energy_{key}"] for s in segs) + wait[key] == pytest.approx(r.energy[key],
                                                                                  rel=1e-12)
    assert sum(s["energy"] for s in segs) + sum(wait.values()) == pytest.approx(r.energy["total"])
    summary = r.summary
    assert summary["max_dac_error_after_first_cm_s"] == 100 * max(s["dac_error"] for s in segs[1:])
    assert summary["max_error_percent_after_first"] == max(s["error_percent"] for s in segs[1:])
    assert summary["first_error_percent"] == segs[0]["error_percent"]
    assert summary["segments"] == len(segs) and summary["waypoints_reached"] == 4
    assert max(s["dac_error"] for s in segs[1:]) != max(s["dac_error"] for s in segs)  # the first differs
    m = short(run={"record_period": 0.05, "seed": 4})
    flown = run_mission(m)
    fixes = flown.fixes
    at = np.searchsorted(flown.t, fixes["t"] - 1e-9)
    assert np.abs(flown.t[at] - fixes["t"]).max() < 1e-9             # every fix at a record
    np.testing.assert_array_equal(fixes["true_north"], flown["x.x"][at])
    np.testing.assert_array_equal(fixes["true_east"], flown["x.y"][at])
    assert np.abs(fixes["north"] - fixes["true_north"]).max() < 5 * m.gps_noise


def test_a_start_time_is_read_in_utc_and_may_be_a_toml_datetime(tmp_path):
    """1970-01-01T00:30+01:00 is 23:30 UTC the day before, before the epoch: refused above (its
    local year had been taken). An unquoted TOML datetime is the same time as the quoted text."""
    path = tmp_path / "m.toml"
    path.write_text("start_time = 2025-06-02T10:00:00+02:00\n" + _toml(SHORT))
    m = load_mission(path)
    assert m.start_time == "2025-06-02T08:00:00Z"
    assert m.epoch == short().epoch == 1748851200.0       # the default, 2025-06-02T08:00:00Z


def test_waypoints_missed_on_a_wrong_estimate_are_not_complete(tmp_path):
    """Surfacing every 3 yos only, the survey moves on underwater when the dead-reckoned estimate
    is within the radius: waypoints 1 and 2 were passed 21.7 and 20.4 m from them (20 m radius).
    The plan is flown, but the status says which were missed and the command exits 1."""
    m = glider.mission.with_rules(load_mission("lake-survey"), "every_yos=3")
    r = run_mission(m)
    missed = [w["waypoint"] for w in r.waypoints if not w["reached"]]
    assert missed and all(w["true_distance"] > m.capture_radius for w in r.waypoints
                          if w["waypoint"] in missed)
    assert r.status == f"complete, waypoint{'s' if len(missed) > 1 else ''} " \
        f"{', '.join(map(str, missed))} missed"
    assert r.summary["status"] == r.status
    path = tmp_path / "m.toml"
    text = Path(m.source).read_text()
    path.write_text(text.replace("at_waypoints = true", "at_waypoints = false").replace(
        "every_yos = 0 ", "every_yos = 3 "))
    run = subprocess.run([sys.executable, "-m", "glider", "mission", str(path), "--out",
                          str(tmp_path / "out"), "--no-progress", "--no-netcdf"],
                         capture_output=True, text=True)
    assert run.returncode == 1 and run.stderr.count("\n") == 1, run.stderr
    assert "missed a waypoint: complete, waypoint" in run.stderr


def test_a_deep_mission_has_the_periods_to_climb_after_its_time_limit():
    """A 300 m yo: the time limit comes underwater, and the climb from the bottom takes longer
    than the fixed 900 s the run once allowed beyond it (it ended underwater, reported as aborted
    at the time limit). The run's periods now cover the climb: it ends at the surface."""
    m = short(yo={"min_depth": 1.0, "max_depth": 300.0},
              limits={"max_depth": 310.0, "max_time": 3000.0},
              waypoints=[{"north": 3000.0, "east": 0.0}])
    r = run_mission(m)
    assert r.reason == 5 and r.status == "aborted: time limit", r.status
    assert r["mission.phase"][-1] == 3 and r.duration > m.max_time + 900
    cut = replace(r, reason=0)                           # as if the periods had run out
    assert cut.status.startswith("unfinished: out of periods at t = ")


def test_the_prior_current_flag_is_checked_as_itself(capsys):
    assert main(["mission", "lake-survey", "--prior-current", "3,0", "--out", "unused"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("glider: error: --prior-current: must be within +-2 m/s") and "toml" not in err


def test_a_glider_deployed_inside_the_first_waypoints_circle_has_reached_it():
    """Deployed within the capture radius, the deployment wait's first fix confirms the first
    waypoint in the very first period: the report has it reached (the counters' first records
    are read as changes from 0), and then flies to the second."""
    from glider.mission import run_mission

    m = short(start={"north": 150.0, "east": 0.0},
              waypoints=[{"north": 150.0, "east": 0.0}, {"north": 150.0, "east": 60.0}])
    r = run_mission(prepare_mission(m))
    first, second = r.waypoints
    assert first["reached"] and first["t"] <= m.record_period and first["true_distance"] < 1.0
    assert second["reached"], r.waypoint_table()
    assert r.fixes["t"][0] == 0.0 and len(r.fixes["t"]) == int(r.last("fixes"))


def test_a_mission_made_in_python_is_checked_as_a_file_is():
    """prepare_mission, run_mission and with_rules check a Mission built or changed in Python
    (dataclasses.replace) as parse_mission checks a file, naming the key: 17 waypoints had flown
    the 17th to (0, 0) (the generated loop has 16 slots); a GPS wait that is not a whole number of
    fix intervals, a record period above half of it, an unknown law, a non-finite time limit, no
    waypoints and a surfacing rule shorter than the wait had run or been raw errors; a prior
    current is at most 2 m/s."""
    from glider.mission import check_mission, with_rules

    m = short()
    assert check_mission(m) is m
    many = tuple((150.0 + 30.0 * k, 0.0) for k in range(17))
    for changes, match in [
            (dict(waypoints=many), r"\[waypoints\] has 17 waypoints; at most 16"),
            (dict(waypoints=()), r"\[waypoints\] must be a non-empty list"),
            (dict(gps_wait=15.0), r"\[surfacing.gps_wait\] must be a whole number of gps_interval"),
            (dict(record_period=20.0, gps_interval=30.0, gps_wait=30.0, deploy_wait=30.0),
             r"\[run.record_period\] must not exceed half"),
            (dict(law="pid"), r"\[run.law\] must be one of"),
            (dict(law=["robust"]), r"\[run.law\] must be one of"),
            (dict(max_time=float("nan")), r"\[limits.max_time\] must be a finite number"),
            (dict(waypoints=((150.0, float("inf")),)), r"\[waypoints\] every point"),
            (dict(prior_current=(1000.0, 0.0)), r"\[navigation.prior_current\] must be within"),
            (dict(current=(0.1, 0.0, 0.0)), r"\[current\] must be a glider.field.Current"),
            (dict(metadata={"Conventions": "bogus"}), r"\[metadata.Conventions\] is written from the run")]:
        bad = replace(m, **changes)
        with pytest.raises(MissionError, match=match):
            prepare_mission(bad)
    with pytest.raises(glider.ArgumentError, match=r"surfacing rules 'every_seconds=10': must be 0 "
                                                   r"\(none\) or at least surfacing.gps_wait"):
        with_rules(m, "every_seconds=10")
    assert with_rules(m, "every_seconds=60").every_seconds == 60.0
    with pytest.raises(glider.errors.ArgumentTypeError, match="mission must be a glider.mission.Mission"):
        with_rules("lake-survey", "at_waypoints")
    with pytest.raises(MissionError, match=r"\[navigation.prior_current\] must be within"):
        short(navigation={"prior_current": [3.0, 0.0]})


def test_a_flown_missions_api_names_what_it_lacks(tmp_path, flown):
    """MissionResult's signal, [] and last raise UnknownNameError for an unknown block, column or
    state (KeyError, 'tuple.index' and AttributeError before), as SimulationResult does;
    write_netcdf names a result that is not a flown mission; prepare_mission takes a current as
    simulate does (a tuple had been an AttributeError)."""
    pytest.importorskip("xarray")
    from glider.errors import ArgumentTypeError, UnknownNameError
    from glider.netcdf import write_netcdf

    for bad in (lambda: flown.signal("missio", "phase"), lambda: flown.signal("mission", "nope"),
                lambda: flown["mission.nope"], lambda: flown.last("nope")):
        with pytest.raises(UnknownNameError):
            bad()
    with pytest.raises(ArgumentTypeError, match="indexed by a 'block.column' name"):
        flown[0]
    with pytest.raises(ArgumentTypeError, match="result must be a glider.mission.MissionResult"):
        write_netcdf(glider.simulate("spiral", duration=2.0), tmp_path / "x.nc")
    setup = prepare_mission(short(), current=(0.1, 0.0, 0.0))
    assert setup.mission.current == Current((0.1, 0.0, 0.0))
