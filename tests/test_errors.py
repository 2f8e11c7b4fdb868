"""Bad input across the runtime: clear errors naming the argument, nothing silent."""

from __future__ import annotations

import numpy as np
import pytest

import glider
from glider.batch import SweepSpecError, parse_sweep_spec
from glider.experiment import markdown_table, metrics_rows
from glider.observer import VelocityObserver
from glider.pid import PIDController, PIDGainError, PIDGains
from glider.rollout import Rollout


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
    ({"controller": "lqr"}, ValueError, "controller must be one of"),
])
def test_simulate_rejects_bad_arguments(kwargs, error, match):
    with pytest.raises(error, match=match):
        glider.simulate("spiral", **{"duration": 1.0, **kwargs})


def test_pid_and_observer_steps_validate(params):
    pid = PIDController(params)
    with pytest.raises(ValueError, match="dt must be a positive number"):
        pid.step(np.zeros(5), 0.0)
    with pytest.raises(ValueError, match=r"errors must have shape \(5,\)"):
        pid.step(np.zeros(3), 0.02)
    obs = VelocityObserver(params)
    with pytest.raises(ValueError, match=r"y must have shape \(9,\)"):
        obs.step(np.zeros(12), np.zeros(3), 0.02)
    with pytest.raises(ValueError, match="dt must be a positive number"):
        obs.step(np.zeros(9), np.zeros(3), -1.0)


def test_rollout_checks_every_argument_shape(params, p_vec):
    rollout = Rollout("bc_simplified_state")
    good = dict(s0=np.zeros(37), u_copy=np.zeros((4, 3)), noise=np.zeros((4, 9)), p_plant=p_vec,
                p=p_vec, gains=np.ones(9), pid_gains=np.zeros(9), obs_gains=np.zeros(4), dt=0.02)
    for name, bad in [("p", p_vec[:-1]), ("gains", np.ones(8)), ("noise", np.zeros((3, 9))),
                      ("obs_gains", np.ones(3)), ("s0", np.zeros(36))]:
        with pytest.raises(ValueError, match=f"rollout argument {name} has shape"):
            rollout.run(**{**good, name: bad})
    with pytest.raises(ValueError, match="out must be a C-contiguous float64 array"):
        rollout.run(**good, out=np.zeros((4, 70)))
    with pytest.raises(ValueError, match="out must be a C-contiguous float64 array"):
        rollout.run(**good, out=np.zeros((71, 4)).T)


def test_sweep_controllers_must_be_a_list():
    with pytest.raises(SweepSpecError, match="controllers: must be a non-empty list"):
        parse_sweep_spec({"scenario": "spiral", "runs": 2, "controllers": "bc-exact"}, "s.toml")


def test_pid_gain_file_that_is_not_toml(tmp_path):
    bad = tmp_path / "gains.toml"
    bad.write_text("[pid.mine\n")
    with pytest.raises(PIDGainError, match="gains.toml: not valid TOML"):
        PIDGains.load("mine", bad)


def test_a_run_stopped_at_once_still_has_a_row(params):
    """A run that diverges on its first step keeps its row (status, NaN metrics) in the table."""
    r = glider.simulate("spiral", params=params, dt=3.0, duration=100.0)
    stopped = glider.SimulationResult(**{**vars(r), "t": r.t[:1], "x": r.x[:1], "u": r.u[:1],
                                         "errors": r.errors[:1]})
    with pytest.raises(ValueError, match="metrics need at least two samples"):
        _ = stopped.metrics
    rows = metrics_rows([stopped])
    assert rows[0]["status"] == "diverged" and np.isnan(rows[0]["rms_rho_e"])
    table = markdown_table(rows)
    assert "bc-simplified (diverged)" in table and "nan" in table
