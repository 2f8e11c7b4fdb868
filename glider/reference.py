"""Reference trajectories from a virtual copy of the vehicle (Sec. IV).

The copy is a second instance of the same model, driven open loop by a scenario's input schedule
(sampled and held at the control rate), started at the steady glide of its first inputs. The pose
``P_d = [x, y, z, theta]`` and its first and second derivatives come from its state and its
dynamics (generated ``glider_pose``: d/dt of ``[R v, theta']`` by differentiation). In a closed
loop the copy is integrated inside the generated step; :func:`virtual_copy` flies it alone.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ._checks import positive_seconds
from ._native import function
from .control import ReferencePoint
from .errors import ArgumentError, ArgumentTypeError
from .model import MAX_RK4_STEP, MAX_SUBSTEPS, RK4Plant, steady_state
from .params import Params
from .scenario import Scenario


@dataclass(frozen=True)
class Reference:
    """Samples of the virtual copy at the control instants.

    Attributes
    ----------
    t : ndarray (N,)
        Time (s).
    x : ndarray (N, 12)
        The copy's state.
    u : ndarray (N, 3)
        Its held input [m0 (kg), rp1 (m), delta (rad)].
    pose, pose_dot, pose_ddot : ndarray (N, 4)
        ``[x_d, y_d, z_d (m), theta_d (rad)]`` and its first and second time derivatives.
    status, message : str
        ``"ok"``, or ``"diverged"`` if the samples stop early (``message`` says when and why).
    """

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    pose: np.ndarray
    pose_dot: np.ndarray
    pose_ddot: np.ndarray
    status: str = "ok"
    message: str = ""

    def at(self, k: int) -> ReferencePoint:
        """The reference at sample ``k``.

        Parameters
        ----------
        k : int
            Sample index.
        """
        return ReferencePoint(self.pose[k], self.pose_dot[k], self.pose_ddot[k], self.u[k])

    def truncated(self, n: int) -> Reference:
        """The first ``n`` samples.

        Parameters
        ----------
        n : int
            Number of samples kept.
        """
        return Reference(self.t[:n], self.x[:n], self.u[:n], self.pose[:n], self.pose_dot[:n],
                         self.pose_ddot[:n], self.status, self.message)


@lru_cache(maxsize=32)
def copy_start(params: Params, u0: tuple[float, float, float]) -> np.ndarray:
    """The virtual copy's start: the steady glide of its first input (cached, read-only)."""
    x = steady_state(params, np.array(u0)).x
    x.setflags(write=False)
    return x


MAX_COPY_STEP = MAX_RK4_STEP
"""The longest RK4 step (s) :func:`virtual_copy` takes (:data:`glider.model.MAX_RK4_STEP`; at a
period of 5 s the copy's pitch reached 516 rad with its status "ok")."""


def virtual_copy(scenario: Scenario, params: Params, dt: float = 0.02, substeps: int = 1) -> Reference:
    """Fly the virtual copy over the scenario with RK4 (``substeps`` per step of ``dt`` s).

    Parameters
    ----------
    scenario : Scenario
        The input schedule and duration.
    params : Params
        The vehicle.
    dt : float
        Sample and hold period (s).
    substeps : int
        RK4 steps per period; ``dt / substeps`` at most :data:`MAX_COPY_STEP`.
    """
    if not isinstance(scenario, Scenario):
        raise ArgumentTypeError(f"scenario must be a glider Scenario, got {type(scenario).__name__}")
    if not isinstance(params, Params):
        raise ArgumentTypeError(f"params must be glider.Params, got {type(params).__name__}")
    dt = positive_seconds(dt, "dt")
    if isinstance(substeps, bool) or not isinstance(substeps, (int, np.integer)) \
            or not 1 <= substeps <= MAX_SUBSTEPS:
        raise ArgumentError(f"substeps must be an integer from 1 to {MAX_SUBSTEPS}, got {substeps!r}")
    if dt / substeps > MAX_COPY_STEP:
        raise ArgumentError(f"dt / substeps = {dt / substeps:g} s is longer than an RK4 step of the "
                            f"vehicle can be ({MAX_COPY_STEP:g} s: its fastest mode is about 14 1/s); "
                            "raise substeps")
    if not scenario.duration / dt < 1e8:
        raise ArgumentError(f"a {scenario.duration:g} s copy at dt = {dt:g} s is more than 1e8 samples")
    plant, pose = RK4Plant(params, dt, substeps), function("glider_pose", p=params)
    n = int(round(scenario.duration / dt)) + 1
    t = np.arange(n) * dt
    xs, us = np.empty((n, 12)), scenario.inputs_at(t)
    poses = np.empty((3, n, 4))
    x = np.array(copy_start(params, tuple(us[0])))
    for k in range(n):
        xs[k] = x
        out = pose.evaluate(x=x, u=us[k])
        poses[:, k] = out["pose"], out["pose_dot"], out["pose_ddot"]
        if not (np.isfinite(x).all() and np.isfinite(poses[:, k]).all()):
            message = (f"the virtual copy became non-finite at t = {t[k]:.2f} s (step {k}); "
                       f"the {k} samples before are kept")
            return Reference(t, xs, us, *poses, "diverged", message).truncated(k)
        x = plant.advance(x, us[k])
    return Reference(t, xs, us, *poses)
