"""The model family on real gliders: vehicle files, the independent oracle, Jacobians, the
published steady states, the laws on other vehicles."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import glider
from glider.validation import validate
from tests import reference_full_model as oracle
from tests import reference_model
from tests.conftest import relative_error

VEHICLES = ("rogue", "slocum-like", "seawing")
N = 200


def as_oracle(p: glider.Params) -> oracle.Vehicle:
    """The oracle's vehicle from a loaded vehicle file (data only; no generated code)."""
    v = p.value
    triple = {k: tuple(v(f"{k}{i}") for i in (1, 2, 3)) for k in ("r_h", "J_h", "J_p", "r_w")}
    return oracle.Vehicle(
        name=p.name, rho=v("rho"), volume=v("volume"), g=v("g"), m_h=v("m_h"), mbar=v("mbar"),
        r_h=triple["r_h"], J_h=triple["J_h"], J_p=triple["J_p"], m_w=v("m_w"), r_w=triple["r_w"],
        movable="roll" if p.configuration == "roll" else "slide",
        rp2=v("rp2") if p.configuration == "glide" else 0.0,
        rp3=v("rp3") if p.configuration == "glide" else 0.0,
        R_ecc=v("R_ecc") if p.configuration == "roll" else 0.0,
        added_mass=tuple(v(n) for n in ("X_udot", "Y_vdot", "Z_wdot", "K_pdot", "M_qdot", "N_rdot")),
        Y_rdot=v("Y_rdot"), Z_qdot=v("Z_qdot"),
        **{k: v(k) for k in ("K_D0", "K_D", "K_L0", "K_a", "K_b", "K_MR", "K_p", "K_M0", "K_M",
                             "K_q", "K_MY", "K_r")},
        damp_lin=tuple(v(f"D_w{i}") for i in (1, 2, 3)),
        damp_quad=tuple(v(f"D_ww{i}") for i in (1, 2, 3)))


def sample(rng, p: glider.Params):
    x = np.concatenate([rng.uniform(-10, 10, 3), rng.uniform(-0.5, 0.5, 1), rng.uniform(-1, 1, 1),
                        rng.uniform(-np.pi, np.pi, 1), rng.uniform(0.05, 0.6, 1),
                        rng.uniform(-0.1, 0.1, 2), rng.uniform(-0.3, 0.3, 3)])
    return x, rng.uniform(p.limits.lower, p.limits.upper)


@pytest.fixture(scope="module", params=VEHICLES)
def vehicle(request):
    return glider.load_params(request.param)


def test_vehicles_load_by_name_and_by_path(vehicle):
    assert vehicle.name in VEHICLES and vehicle.configuration in ("glide", "roll")
    again = glider.load_params(Path(vehicle.source))
    assert again.values == vehicle.values and again.limits == vehicle.limits
    assert vehicle.input_names == (("m0", "rp1", "gamma") if vehicle.name == "seawing"
                                   else ("m0", "rp1"))
    assert glider.load_params("default").configuration == "paper"
    with pytest.raises(glider.ParameterError, match=r"\[name\] no such vehicle"):
        glider.load_params("submarine")


def test_every_value_has_a_unit_and_a_source(vehicle):
    import tomllib

    data = tomllib.loads(Path(vehicle.source).read_text())
    for section in ("parameters", "limits"):
        for key, entry in data[section].items():
            assert entry.get("unit") and (entry.get("source") or entry.get("note")), key
    assert "sources" in data["provenance"]


def test_dynamics_match_the_independent_oracle(vehicle, rng):
    """Generated dynamics of every configuration vs the NumPy oracle written from the equations
    (tests/reference_full_model.py), 200 seeded states and inputs per vehicle: <= 1e-12."""
    model, ref = glider.Model(vehicle), as_oracle(vehicle)
    worst = 0.0
    for _ in range(N):
        x, u = sample(rng, vehicle)
        worst = max(worst, relative_error(model.rhs(x, u), oracle.rhs(x, u, ref)))
    assert worst <= 1e-12, worst


def test_jacobians_match_central_differences(vehicle, rng):
    model = glider.Model(vehicle)
    span = vehicle.limits.upper - vehicle.limits.lower
    worst = 0.0
    for _ in range(N):
        x, u = sample(rng, vehicle)
        a, b = model.jacobians(x, u)
        for point, analytic, fd_of, steps in (
                (x, a, lambda xx, u=u: model.rhs(xx, u), 1e-6 * np.maximum(1.0, np.abs(x))),
                (u, b, lambda uu, x=x: model.rhs(x, uu), 1e-6 * span)):
            numeric = np.empty_like(analytic)
            for j in range(point.size):
                step = np.zeros_like(point)
                step[j] = steps[j]
                numeric[:, j] = (fd_of(point + step) - fd_of(point - step)) / (2 * steps[j])
            worst = max(worst, relative_error(analytic, numeric))
    assert worst <= 1e-6, worst


def test_the_paper_configuration_is_a_member_of_the_family(params, rng):
    """The oracle of the general family, with the stand-in mapped onto it (diagonal totals, point
    masses in gravity only, K = rho S C / 2), equals the generated paper dynamics and the
    project's own NumPy model (tests/reference_model.py)."""
    model, ref = glider.Model(params), oracle.from_project_params(params)
    for _ in range(N):
        x = np.concatenate([rng.uniform(-10, 10, 3), rng.uniform(-0.5, 0.5, 2),
                            rng.uniform(-np.pi, np.pi, 1), rng.uniform(0.05, 0.5, 1),
                            rng.uniform(-0.1, 0.1, 2), rng.uniform(-0.5, 0.5, 3)])
        u = rng.uniform(params.limits.lower, params.limits.upper)
        general = oracle.rhs(x, u[:2].tolist() + [0.0, u[2]], ref)
        assert relative_error(model.rhs(x, u), general) <= 1e-12
        assert relative_error(reference_model.rhs(x, u, params), general) <= 1e-12


def test_mass_matrix_and_couplings(rng):
    """The oracle's mass matrix is symmetric positive definite for every vehicle and input; the
    couplings enter the generated dynamics (Seawing differs without them)."""
    seawing = glider.load_params("seawing")
    for name in VEHICLES:
        p = glider.load_params(name)
        for _ in range(20):
            u = rng.uniform(p.limits.lower, p.limits.upper)
            m6 = oracle.mass_matrix(as_oracle(p), *u)
            assert np.allclose(m6, m6.T) and np.linalg.eigvalsh(m6).min() > 0
    x, u = sample(rng, seawing)
    x[9:12] = (0.05, -0.04, 0.03)
    plain = seawing.replace(Y_rdot=0.0, Z_qdot=0.0)
    assert np.abs(glider.Model(seawing).rhs(x, u) - glider.Model(plain).rhs(x, u)).max() > 1e-4


# The published tables -------------------------------------------------------------------------

def _by_reading(checks):
    rows = {}
    for c in checks:
        rows.setdefault((c.case, c.reading), []).append(c)
    return rows


def test_every_published_row_is_reproduced_by_a_reading_its_file_states(vehicle):
    """Each published row is reproduced, within the tolerances of vehicles' sources (ROGUE and
    Slocum-like: 0.005 m/s, 0.05 deg; Seawing: 1 %, 0.2 deg, turn rate 5 %), by at least one
    reading: the printed inputs, the source's exact equilibrium, or inputs solved for."""
    rows = _by_reading(validate(vehicle))
    cases = {case for case, _ in rows}
    assert cases == {row["case"] for row in vehicle.published}
    for case in cases:
        readings = [checks for (c, _), checks in rows.items() if c == case]
        assert any(all(ch.verdict != "outside" for ch in checks) for checks in readings), case


def test_seawing_spiral_from_the_printed_inputs():
    checks = [c for c in validate(glider.load_params("seawing"))
              if c.case == "steady spiral" and c.reading == "inputs as printed"]
    assert len(checks) == 6 and all(c.verdict == "ok" for c in checks)
    turn = next(c for c in checks if c.quantity == "turn_rate")
    assert turn.computed == pytest.approx(0.003854, rel=1e-3)   # dpsi/dt, not the body rate w3
    s = glider.steady_state(glider.load_params("seawing"), [0.3, 0.4216, math.pi / 4])
    assert s.radius == pytest.approx(101.5, abs=0.5) and abs(s.x[11] - 0.0039) / 0.0039 > 0.2


def test_the_sources_inconsistencies_are_real():
    """Where a file marks a printed value inconsistent, it contradicts the row's own V and alpha
    (u = V cos alpha, w = V sin alpha in a straight glide) by more than the tolerance."""
    for name in ("rogue", "slocum-like"):
        for row in glider.load_params(name).published:
            values, tol = row["values"], row["tolerance"]
            own = {"u": values["speed"] * math.cos(math.radians(values["alpha_deg"])),
                   "w": values["speed"] * math.sin(math.radians(values["alpha_deg"]))}
            for quantity in row.get("inconsistent", []):
                assert abs(own[quantity] - values[quantity]) > tol[quantity], (name, quantity)


def test_rounded_tables_are_explained_by_their_rounding():
    """ROGUE: the printed inputs miss theta (m0 is rounded to 10 g) but the exact equilibrium
    reproduces the row. Slocum-like: the inputs that give the printed V and glide angle round to
    the printed inputs, and reproduce theta, which the printed inputs miss by 0.06 deg."""
    rogue = _by_reading(validate(glider.load_params("rogue")))
    for (_, reading), checks in rogue.items():
        theta = next(c for c in checks if c.quantity == "theta_deg")
        if reading == "inputs as printed":
            assert 0.1 < abs(theta.difference) < 0.3
        else:
            assert theta.verdict == "ok"
    slocum = _by_reading(validate(glider.load_params("slocum-like")))
    for (_, reading), checks in slocum.items():
        if reading.startswith("inputs solved"):
            m0, rp1 = checks[0].inputs["m0"], checks[0].inputs["rp1"]
            assert round(abs(m0), 3) == 0.047 and round(abs(rp1), 4) == 0.0198
            assert all(c.verdict != "outside" for c in checks)


def test_seawing_straight_row_is_not_an_equilibrium_of_the_published_model():
    """In a straight glide the force balance fixes the glide angle from D/L: a straight glide
    with the printed alpha = 1.267 deg has theta = -36.89 deg, not the printed -35.641, whatever
    the inputs; so no input reproduces both (the row repeats the spiral's values)."""
    from scipy.optimize import brentq

    p = glider.load_params("seawing")

    def alpha_at(rp1):
        return math.degrees(glider.steady_state(p, [0.3, rp1, 0.0], allow_outside=True).alpha)

    rp1 = brentq(lambda r: alpha_at(r) - 1.267, 0.40, 0.45, xtol=1e-12)
    s = glider.steady_state(p, [0.3, rp1, 0.0])
    assert math.degrees(s.theta) == pytest.approx(-36.89, abs=0.01)
    assert abs(math.degrees(s.theta) - (-35.641)) > 1.0


def test_steady_spiral_is_an_attractor():
    """A Seawing simulation from a perturbed spiral settles on the solver's spiral (300 s)."""
    p = glider.load_params("seawing")
    u = [0.3, 0.4216, math.pi / 4]
    s = glider.steady_state(p, u)
    model = glider.Model(p)
    x0 = s.x.copy()
    x0[3:5] += (0.05, 0.05)
    x0[6:9] *= (1.1, 1.0, 0.8)
    sol = solve_ivp(lambda t, x: model.rhs(x, u), (0, 300), x0, method="DOP853", rtol=1e-10,
                    atol=1e-12)
    np.testing.assert_allclose(sol.y[[3, 4, 6, 7, 8, 9, 10, 11], -1],
                               s.x[[3, 4, 6, 7, 8, 9, 10, 11]], atol=1e-6)


# The laws on other vehicles -------------------------------------------------------------------

@pytest.mark.parametrize("name, scenario", [("rogue", "rogue-sawtooth"),
                                            ("slocum-like", "slocum-sawtooth")])
def test_vertical_plane_law_tracks_the_vehicles_own_sawtooth(name, scenario):
    """The vertical-plane law (rows 1 and 3 of the zeta-chain, inputs m0 and rp1) tracks a
    sawtooth of the vehicle's own virtual copy: z_e RMS after the transient below 5 cm, in
    both engines alike."""
    p = glider.load_params(name)
    r = glider.simulate(scenario, "bc-vertical", params=p)
    assert r.status == "ok" and r.input_names == ("m0", "rp1")
    assert r.metrics["rms_after"]["z_e"] < 0.05
    assert r.metrics["rms_after"]["rho_e"] < 0.1
    slow = glider.simulate(scenario, "bc-vertical", params=p, duration=60.0, engine="python")
    np.testing.assert_allclose(slow.x, r.x[:slow.t.size], rtol=0, atol=1e-9)


@pytest.mark.parametrize("name, loop, match", [
    ("rogue", "bc-exact", r"bc-exact needs the inputs \(m0, rp1, delta\); rogue has \(m0, rp1\)"),
    ("rogue", "pid-paper", r"needs the inputs \(m0, rp1, delta\); rogue has \(m0, rp1\).*bc-vertical"),
    ("seawing", "bc-vertical", r"bc-vertical needs the inputs \(m0, rp1\); seawing has"),
    ("default", "bc-vertical", r"default has \(m0, rp1, delta\)"),
])
def test_a_loop_the_vehicle_cannot_run_is_a_clear_error(name, loop, match):
    scenario = "rogue-sawtooth" if loop == "bc-vertical" and name == "seawing" else "sawtooth"
    with pytest.raises(glider.ArgumentError, match=match):
        glider.simulate(scenario, loop, params=glider.load_params(name))


def test_a_scenario_for_other_inputs_is_refused():
    with pytest.raises(glider.ArgumentError,
                       match=r"schedules the inputs \(m0, rp1\).*has \(m0, rp1, delta\)"):
        glider.simulate("rogue-sawtooth", "bc-exact")


def test_vehicle_file_errors(tmp_path):
    text = Path(glider.load_params("rogue").source).read_text()
    for old, new, match in [
        ('configuration = "glide"', 'configuration = "boat"', r"\[model.configuration\] unknown"),
        ('rp1 = { min = -0.03', 'gamma = { min = -0.03', r"\[limits.gamma\] unknown input"),
        ('m_h     = { value = 8.22,', 'm_h     = { value = -8.22,', r"\[parameters.m_h\] must be positive"),
        ('hydrodynamics = "dimensional"', 'hydrodynamics = "magic"', r"\[model.hydrodynamics\]"),
    ]:
        path = tmp_path / "v.toml"
        path.write_text(text.replace(old, new))
        with pytest.raises(glider.ParameterError, match=match):
            glider.load_params(path)


def test_a_published_row_without_a_steady_state_names_its_row(tmp_path):
    """A published row whose inputs (printed, exact or solved for) have no physical steady state,
    or are neutral, is an error of the file naming the row's case and the reading's key; the
    command line answers in one line."""
    text = Path(glider.load_params("rogue").source).read_text()
    printed, exact = "inputs = { m0 = 0.36, rp1 = 0.0041 }", "exact = { m0 = 0.354, rp1 = 0.0041 }"
    for old, new, match in [
        (printed, "inputs = { m0 = 0.36, rp1 = -0.06 }", r"inputs\] .*not physical"),
        (printed, "inputs = { m0 = 0.0, rp1 = 0.0041 }", r"\[published.glide -30 deg.inputs\] .*m0 must be"),
        (exact, "exact = { m0 = 0.354, rp1 = -0.06 }", r"\[published.glide -30 deg.exact\] .*not physical"),
    ]:
        assert old in text
        path = tmp_path / "v.toml"
        path.write_text(text.replace(old, new))
        with pytest.raises(glider.ParameterError, match=match):
            validate(glider.load_params(path))
    proc = subprocess.run([sys.executable, "-m", "glider", "vehicles", "--params", str(path), "--out",
                           str(tmp_path / "out"), "--no-progress"], capture_output=True, text=True)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert proc.stderr.count("\n") == 1 and "published.glide -30 deg.exact" in proc.stderr


def test_coefficient_form_gives_the_same_vehicle(tmp_path, rng):
    """A bodies vehicle given in the coefficient form (S and C_*) is converted with
    K = rho S C / 2: the same dynamics as its dimensional file."""
    import re

    rogue = glider.load_params("rogue")
    text = Path(rogue.source).read_text().replace('hydrodynamics = "dimensional"',
                                                  'hydrodynamics = "coefficients"')
    scale = 0.5 * rogue.rho * 0.02
    names = dict(map(reversed, glider.params.COEFFICIENT_NAMES.items()))
    for k_name, c_name in names.items():
        text = re.sub(rf"^{k_name}\s*= {{ value = ([-0-9.e]+),",
                      lambda m, c=c_name: f"{c} = {{ value = {float(m.group(1)) / scale!r},",
                      text, flags=re.M)
    text = text.replace("[parameters]\n", '[parameters]\nS = { value = 0.02, unit = "m^2", note = "area" }\n')
    path = tmp_path / "rogue_c.toml"
    path.write_text(text)
    again = glider.load_params(path)
    x, u = sample(rng, rogue)
    assert relative_error(glider.Model(again).rhs(x, u), glider.Model(rogue).rhs(x, u)) < 1e-14


def test_cli_steady_takes_the_vehicles_inputs(capsys):
    from glider.cli import main

    assert main(["steady", "--vehicle", "seawing", "0.3", "0.4216", "0.7853981633974483"]) == 0
    out = capsys.readouterr().out
    assert "-13.68" in out and "gamma" in out
    assert main(["steady", "--vehicle", "rogue", "0.354", "0.0041"]) == 0
    assert main(["steady", "--vehicle", "rogue", "0.354"]) == 2
    assert "needs 2 inputs (m0, rp1), got 1" in capsys.readouterr().err


def test_a_vehicle_without_published_rows_says_so(tmp_path, capsys):
    """`glider vehicles default` (no [[published]] rows) says there is nothing to compare, where it
    wrote a table whose header had five columns over a four-column rule and no rows."""
    from glider.cli import main

    assert main(["vehicles", "default", "--out", str(tmp_path / "v"), "--no-progress"]) == 0
    text = (tmp_path / "v" / "vehicles.md").read_text()
    assert "No published steady states: default has no [[published]] rows" in text and "|" not in text
    assert "No published steady states" in capsys.readouterr().out


def test_a_scenario_made_for_a_vehicle_file_does_not_warn_on_that_file(tmp_path):
    """A scenario whose `vehicle` is a file beside it, flown on that file, does not warn (it said
    'made for vehicle myfish.toml, flown on myfish'); flown on another vehicle it does."""
    import warnings

    vehicle = tmp_path / "myfish.toml"
    vehicle.write_text(Path(glider.load_params().source).read_text())
    text = (Path(glider.__file__).parent / "data" / "scenarios" / "spiral.toml").read_text()
    scenario = tmp_path / "s.toml"
    scenario.write_text('vehicle = "myfish.toml"\n' + text)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        glider.simulate(str(scenario), "bc", params=glider.load_params(vehicle), duration=2.0)
    with pytest.warns(glider.GliderWarning, match="made for vehicle myfish.toml, flown on default"):
        glider.simulate(str(scenario), "bc", duration=2.0)
