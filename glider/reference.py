"""Reference trajectories from a virtual copy of the vehicle (Sec. IV).

The copy is a second instance of the same model, driven open loop by a scenario's input schedule
(sampled and held at the control rate), started at the steady glide of its first inputs. The pose
``P_d = [x, y, z, theta]`` and its first and second derivatives come from its state and its
dynamics (generated ``glider_pose``: d/dt of ``[R v, theta']`` by differentiation).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._native import library
from .model import RK4Plant, steady_state
from .params import Params
from .scenario import Scenario


@dataclass(frozen=True)
class Reference:
    """Samples of the virtual copy at the control instants ``t`` (s).

    ``x`` (N, 12) its state, ``u`` (N, 3) its held input, ``pose`` (N, 4) = [x_d, y_d, z_d (m),
    theta_d (rad)], ``pose_dot`` and ``pose_ddot`` its time derivatives. ``status`` is ``"ok"``,
    or ``"diverged"`` if the copy went non-finite (the samples stop there; ``message`` says when).
    """

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    pose: np.ndarray
    pose_dot: np.ndarray
    pose_ddot: np.ndarray
    status: str = "ok"
    message: str = ""

    def truncated(self, n: int) -> Reference:
        """The first ``n`` samples."""
        return Reference(self.t[:n], self.x[:n], self.u[:n], self.pose[:n], self.pose_dot[:n],
                         self.pose_ddot[:n], self.status, self.message)


def virtual_copy(scenario: Scenario, params: Params, dt: float = 0.02, substeps: int = 1) -> Reference:
    """Integrate the virtual copy over the scenario with RK4 (``substeps`` per step of ``dt`` s)."""
    lib = library()
    p = params.vector(lib.vector_names("params"))
    plant, pose = RK4Plant(params, dt, substeps), lib.function("glider_pose")
    pose.inputs["p"][:] = p
    n = int(round(scenario.duration / dt)) + 1
    t = np.arange(n) * dt
    xs, us = np.empty((n, 12)), np.empty((n, 3))
    poses = np.empty((3, n, 4))
    us[:] = scenario.inputs_at(t)
    x = steady_state(params, us[0]).x
    for k in range(n):
        u = us[k]
        xs[k] = x
        pose.inputs["x"][:], pose.inputs["u"][:] = x, u
        pose.call()
        poses[0, k], poses[1, k], poses[2, k] = (pose.outputs["pose"], pose.outputs["pose_dot"],
                                                 pose.outputs["pose_ddot"])
        if not (np.isfinite(x).all() and np.isfinite(poses[:, k]).all()):
            message = (f"the virtual copy became non-finite at t = {t[k]:.2f} s (step {k}); "
                       f"the {k} samples before are kept")
            ref = Reference(t, xs, us, poses[0], poses[1], poses[2], "diverged", message)
            return ref.truncated(k)
        x = plant.advance(x, u)
    return Reference(t, xs, us, poses[0], poses[1], poses[2])
