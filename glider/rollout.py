"""Whole closed-loop runs in generated C: one call per run (``glider_rollout_*``).

The loop itself is generated (``derive/closed_loop.py``) around the generated closed-loop step
(copy pose, observer, law or PID, RK4 of plant and copy); Python prepares the per-step inputs (the
copy's input schedule and the measurement noise) and reads the records back as arrays.
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ._native import library, vector_names
from .control import BacksteppingGains
from .model import steady_state
from .observer import ObserverGains, measure
from .params import Params
from .pid import PIDGains

REASONS = {
    1: "the law's input became non-finite",
    2: "the plant state became non-finite",
    3: "the virtual copy became non-finite",
    4: "a generated function reported an error",
}


@dataclass
class RolloutOutput:
    """Records of a rollout: ``records[name]`` is (steps, size) for each entry of the layout."""

    records: dict[str, np.ndarray]
    steps: int
    reason: int
    final_state: np.ndarray


@lru_cache(maxsize=32)
def copy_start(params: Params, u0: tuple[float, float, float]) -> np.ndarray:
    """The virtual copy's start, the steady glide of its first input (cached, read-only)."""
    x = steady_state(params, np.array(u0)).x
    x.setflags(write=False)
    return x


def initial_step_state(start: np.ndarray, x_copy: np.ndarray, feedback: str, noise0: np.ndarray,
                       init_error: float) -> np.ndarray:
    """The rollout's step state: plant, copy, zero PID state and the observer's first estimate
    (measured position, ``1 - init_error`` times the true velocity)."""
    z_hat = np.zeros(6)
    if feedback == "observer":
        z_hat = np.concatenate([measure(start, noise0)[0:3], (1 - init_error) * start[6:9]])
    return np.concatenate([start, x_copy, np.zeros(7), z_hat])


def argument_vectors(params: Params, plant_params: Params, gains: BacksteppingGains,
                     pid_gains: PIDGains | None, observer_gains: ObserverGains) -> dict:
    """The constant inputs of a rollout, each in the generated code's order."""
    order = vector_names("params")
    return {
        "p_plant": plant_params.vector(order), "p": params.vector(order),
        "gains": gains.vector(vector_names("gains")),
        "pid_gains": pid_gains.vector(vector_names("pid_gains")) if pid_gains else np.zeros(9),
        "obs_gains": observer_gains.vector(vector_names("obs_gains")),
    }


class Rollout:
    """One generated rollout loop (``variant``: e.g. ``bc_simplified_state``, ``pid_observer``)."""

    def __init__(self, variant: str) -> None:
        lib = library()
        meta = lib.manifest["rollout"]
        name = f"glider_rollout_{variant}"
        if name not in meta["functions"]:
            raise ValueError(f"no generated rollout {variant!r} (have: "
                             f"{sorted(k[15:] for k in meta['functions'])})")
        step = lib.manifest["functions"][meta["functions"][name]]
        self.variant = variant
        self.n_state, self.n_out = meta["n_state"], meta["n_out"]
        self.layout = [(k, n) for k, n in meta["out_layout"]]
        self.n_instructions = int(step["n_instructions"])
        self._w = np.zeros(step["sz_w"] + self.n_state)
        self._iw = np.zeros(max(step["sz_iw"], 1), dtype=np.int64)
        fn = getattr(lib._cdll, name)
        fn.restype = ctypes.c_longlong
        fn.argtypes = [ctypes.c_longlong] + [ctypes.c_void_p] * 8 + [ctypes.c_double] + \
            [ctypes.c_void_p] * 4
        self._fn = fn
        self._reason = ctypes.c_int(0)

    def run(self, s0: np.ndarray, u_copy: np.ndarray, noise: np.ndarray, p_plant: np.ndarray,
            p: np.ndarray, gains: np.ndarray, pid_gains: np.ndarray, obs_gains: np.ndarray,
            dt: float, out: np.ndarray | None = None) -> RolloutOutput:
        """Run ``len(u_copy)`` steps from the step state ``s0``; ``out`` may be a reused
        (n, n_out) buffer. Not thread-safe on one instance: use one Rollout per thread."""
        n = np.shape(u_copy)[0]
        s = np.array(s0, dtype=np.float64)
        arrays = [np.ascontiguousarray(a, dtype=np.float64) for a in
                  (u_copy, noise, p_plant, p, gains, pid_gains, obs_gains)]
        expected = {"s0": (self.n_state,), "u_copy": (n, 3), "noise": (n, 9),
                    "p_plant": (len(vector_names("params")),), "p": (len(vector_names("params")),),
                    "gains": (len(vector_names("gains")),),
                    "pid_gains": (len(vector_names("pid_gains")),),
                    "obs_gains": (len(vector_names("obs_gains")),)}
        for (name, shape), array in zip(expected.items(), [s, *arrays], strict=True):
            if array.shape != shape:
                raise ValueError(f"rollout argument {name} has shape {array.shape}, expected {shape}")
        if out is None:
            out = np.empty((n, self.n_out))
        elif (out.dtype != np.float64 or not out.flags.c_contiguous or out.ndim != 2
              or out.shape[0] < n or out.shape[1] != self.n_out):
            raise ValueError(f"out must be a C-contiguous float64 array of shape (>= {n}, "
                             f"{self.n_out}), got {out.dtype} {out.shape}")
        steps = self._fn(n, s.ctypes.data, *(a.ctypes.data for a in arrays), float(dt),
                         out.ctypes.data, self._w.ctypes.data, self._iw.ctypes.data,
                         ctypes.addressof(self._reason))
        records, at = {}, 0
        for key, size in self.layout:  # views into ``out``: no copies
            records[key] = out[:steps, at:at + size]
            at += size
        return RolloutOutput(records, int(steps), int(self._reason.value), s)
