"""Whole closed-loop runs in generated C: one call per run (``glider_rollout_*``).

The loop itself is generated (``derive/closed_loop.py``) around the generated closed-loop step
(copy pose, observer, law or PID, RK4 of plant and copy); Python prepares the per-step inputs (the
copy's input schedule and the measurement noise) and reads the records back as arrays.
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass

import numpy as np

from ._native import library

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
        n = u_copy.shape[0]
        s = np.array(s0, dtype=np.float64)
        arrays = [np.ascontiguousarray(a, dtype=np.float64) for a in
                  (u_copy, noise, p_plant, p, gains, pid_gains, obs_gains)]
        if s.shape != (self.n_state,) or arrays[0].shape != (n, 3) or arrays[1].shape != (n, 9):
            raise ValueError(f"rollout shapes: s0 {s.shape}, u_copy {arrays[0].shape}, "
                             f"noise {arrays[1].shape} (expected ({self.n_state},), (n, 3), (n, 9))")
        if out is None or out.shape[0] < n:
            out = np.empty((n, self.n_out))
        steps = self._fn(n, s.ctypes.data, *(a.ctypes.data for a in arrays), float(dt),
                         out.ctypes.data, self._w.ctypes.data, self._iw.ctypes.data,
                         ctypes.addressof(self._reason))
        records, at = {}, 0
        for key, size in self.layout:  # views into ``out``: no copies
            records[key] = out[:steps, at:at + size]
            at += size
        return RolloutOutput(records, int(steps), int(self._reason.value), s)
