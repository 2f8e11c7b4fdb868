"""Bad input across the runtime: clear errors naming the argument, nothing silent."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import glider
from glider.batch import parse_sweep_spec
from glider.engines import Rollout
from glider.experiment import markdown_table, metrics_rows
from glider.observer import VelocityObserver
from glider.pid import PIDController, PIDGains


@pytest.mark.parametrize("kwargs, error, match", [
    ({"start": np.zeros(11)}, ValueError, r"start must have shape \(12,\)"),
    ({"start": np.full(12, np.nan)}, ValueError, "start must be finite"),
    ({"dt": float("inf")}, ValueError, "dt must be a positive, finite number"),
    ({"dt": True}, ValueError, "dt must be a positive, finite number"),
    ({"duration": float("inf")}, ValueError, "duration must be a positive, finite number"),
    ({"observer_init_error": float("nan")}, ValueError, "observer_init_error must be a finite"),
    ({"params": {"m1": 5.2}}, TypeError, "params must be glider.Params"),
    ({"plant_params": 3}, TypeError, "plant_params must be glider.Params"),
    ({"pid_gains": {"kp": 1}}, TypeError, "pid_gains must be PIDGains"),
    ({"gains": {"c": "big"}}, glider.GainError, "gain c must be a finite number"),
    ({"substeps": 0}, ValueError, "substeps must be a positive integer"),
    ({"controller": "lqr"}, ValueError, "unknown loop 'lqr'"),
    ({"controller": 3}, TypeError, "controller must be 'bc', 'pid', a loop label"),
])
def test_simulate_rejects_bad_arguments(kwargs, error, match):
    with pytest.raises(error, match=match):
        glider.simulate("spiral", **{"duration": 1.0, **kwargs})


def test_pid_and_observer_steps_validate(params):
    pid = PIDController(params)
    ref = glider.ReferencePoint.of(np.zeros(4), np.zeros(4), np.zeros(4))
    with pytest.raises(ValueError, match="dt must be a positive, finite number of seconds"):
        pid.step(np.zeros(12), ref, 0.0)
    with pytest.raises(ValueError, match=r"x must have shape \(12,\)"):
        pid.step(np.zeros(3), ref, 0.02)
    obs = VelocityObserver(params)
    with pytest.raises(ValueError, match=r"y must have shape \(9,\)"):
        obs.step(np.zeros(12), np.zeros(3), 0.02)
    with pytest.raises(ValueError, match="dt must be a positive, finite number of seconds"):
        obs.step(np.zeros(9), np.zeros(3), -1.0)


def test_rollout_checks_every_argument_shape(params, p_vec):
    rollout = Rollout("bc_simplified_state")
    good = dict(s0=np.zeros(24), u_copy=np.zeros((4, 3)), noise=np.zeros((4, 9)), p_plant=p_vec,
                p=p_vec, gains=np.ones(9), pid_gains=np.zeros(9), obs_gains=np.zeros(4), dt=0.02)
    for name, bad in [("p", p_vec[:-1]), ("gains", np.ones(8)), ("noise", np.zeros((3, 9))),
                      ("obs_gains", np.ones(3)), ("s0", np.zeros(37))]:
        with pytest.raises(ValueError, match=f"rollout argument {name} has shape"):
            rollout.run(**{**good, name: bad})
    with pytest.raises(ValueError, match="out must be a writeable C-contiguous float64 array"):
        rollout.run(**good, out=np.zeros((4, 70)))
    with pytest.raises(ValueError, match="out must be a writeable C-contiguous float64 array"):
        rollout.run(**good, out=np.zeros((71, 4)).T)


def test_sweep_controllers_must_be_a_list():
    with pytest.raises(glider.SweepSpecError, match=r"s.toml: \[controllers\] must be a non-empty"):
        parse_sweep_spec({"scenario": "spiral", "runs": 2, "controllers": "bc-exact"}, "s.toml")


def test_pid_gain_file_that_is_not_toml(tmp_path):
    bad = tmp_path / "gains.toml"
    bad.write_text("[pid.mine\n")
    with pytest.raises(glider.GainFileError, match=r"gains.toml: \[toml\] not valid TOML"):
        PIDGains.load("mine", bad)


@pytest.mark.parametrize("kept", [0, 1, 2])
def test_a_run_stopped_early_still_has_metrics_a_row_and_figures(params, kept):
    """A run that diverges at step 0 (or keeps one or two samples) keeps its row (status, NaN
    where the run is too short) in the table, and both figures still draw."""
    from glider.plots import observer_figure, scenario_figure

    r = glider.simulate("spiral", params=params.replace(J1=2e-5), duration=100.0, feedback="observer")
    stopped = dataclasses.replace(r, t=r.t[:kept], blocks={k: v[:kept] for k, v in r.blocks.items()},
                                  reference=r.reference.truncated(kept))
    m = stopped.metrics
    assert m["status"] == "diverged"
    assert np.isnan(m["rms_after"]["rho_e"])                       # no sample after 150 s
    assert np.isnan(m["total_variation_per_s"]["m0"]) == (kept < 2)
    assert np.isnan(m["rms"]["rho_e"]) == (kept == 0)
    rows = metrics_rows([stopped])
    assert rows[0]["status"] == "diverged"
    table = markdown_table(rows)
    assert "bc-simplified+obs (diverged)" in table and "nan" in table
    assert len(scenario_figure([stopped]).axes) == 9 and observer_figure([stopped]) is not None


def test_every_exception_raised_on_purpose_is_a_glider_error():
    """The package's raise statements name only classes of glider.errors, all under GliderError;
    data-file errors carry (path, key)."""
    import ast
    import inspect
    from pathlib import Path

    import glider.errors as errors

    classes = {n for n, c in vars(errors).items()
               if inspect.isclass(c) and issubclass(c, Exception) and not issubclass(c, Warning)}
    assert all(issubclass(getattr(errors, n), glider.GliderError) for n in classes)
    for path in Path(glider.__file__).parent.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Raise) and isinstance(node.exc, ast.Call):
                name = getattr(node.exc.func, "id", getattr(node.exc.func, "attr", None))
                # read_toml raises the DataFileError subclass its caller passes in as ``error``;
                # __getattr__ must raise AttributeError (Python's attribute protocol)
                allowed = classes | {"error", "AttributeError"}
                assert name in allowed, f"{path.name}:{node.lineno} raises {name}"
    err = glider.ScenarioError("s.toml", "duration", "missing")
    assert (err.path, err.key, str(err)) == ("s.toml", "duration", "s.toml: [duration] missing")
    assert isinstance(err, glider.DataFileError) and isinstance(err, ValueError)
