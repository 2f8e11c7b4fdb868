"""The PID baseline of Sec. IV: one PID per error of ``P_ea`` with clamping anti-windup.

Channels: ``psi_e -> delta``, ``xi -> rp1``, ``z_e -> m0``. The signs that reduce each error on this
model (derived in ``tests/test_pid.py`` from the input coefficients of the dynamics):
``m0 = -PID(z_e)`` (deeper than the reference: less negative buoyancy), ``rp1 = +PID(xi)`` (nose
too high: mass forward), ``delta = +PID(psi_e)`` (a positive tail angle turns to port, reducing
psi). The derivative is a backward difference of the error, wrapped for ``psi_e`` so the +/-pi
seam is never differentiated across.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ._checks import as_vector
from ._data import packaged_path, packaged_toml
from .params import Params

CHANNELS = ("z_e", "xi", "psi_e")
"""Error driving each input, in input order [m0, rp1, delta]."""
SIGNS = np.array([-1.0, 1.0, 1.0])
ERROR_INDEX = np.array([2, 4, 1])
"""Positions of z_e, xi, psi_e in the controller's error vector [rho_e, psi_e, z_e, theta_e, xi]."""


class PIDGainError(ValueError):
    """Invalid PID gains; the message names the file (if any), the channel and the gain."""


@dataclass(frozen=True)
class PIDChannel:
    """Proportional, integral (per s) and derivative (s) gains of one channel."""

    kp: float
    ki: float
    kd: float


@dataclass(frozen=True)
class PIDGains:
    """Gains per channel: ``psi_e`` -> delta, ``xi`` -> rp1, ``z_e`` -> m0."""

    psi_e: PIDChannel
    xi: PIDChannel
    z_e: PIDChannel
    name: str = "custom"

    def matrix(self) -> np.ndarray:
        """(3, 3): rows [m0, rp1, delta] channels, columns [kp, ki, kd]."""
        return np.array([[c.kp, c.ki, c.kd] for c in (self.z_e, self.xi, self.psi_e)])

    def vector(self, order: tuple[str, ...]) -> np.ndarray:
        """The gains in the generated code's order (names such as ``z_e_kp``; the manifest's
        ``pid_gains`` list)."""
        values = []
        for name in order:
            channel, _, gain = name.rpartition("_")
            values.append(getattr(getattr(self, channel), gain))
        return np.array(values, dtype=np.float64)

    @classmethod
    def from_table(cls, table: dict, name: str, where: str = "<memory>") -> PIDGains:
        """Gains from a ``{psi_e: {kp, ki, kd}, xi: ..., z_e: ...}`` table (validated)."""
        channels = {}
        for channel in CHANNELS:
            entry = table.get(channel)
            if not isinstance(entry, dict):
                raise PIDGainError(f"{where}: [{name}.{channel}] missing (needs kp, ki, kd)")
            values = {}
            for key in ("kp", "ki", "kd"):
                value = entry.get(key)
                if isinstance(value, bool) or not isinstance(value, (int, float)) \
                        or not math.isfinite(value) or value < 0:
                    raise PIDGainError(f"{where}: [{name}.{channel}.{key}] must be a finite "
                                       f"non-negative number, got {value!r}")
                values[key] = float(value)
            channels[channel] = PIDChannel(**values)
        return cls(name=name, **channels)

    @classmethod
    def load(cls, name: str = "paper", path: str | Path | None = None) -> PIDGains:
        """Named gains: ``paper`` (packaged), ``retuned`` (packaged, from ``glider tune-pid``), or
        the ``[pid.NAME]`` table of the TOML file ``path``."""
        if path is None:
            file = "pid_retuned.toml" if name == "retuned" else "controllers.toml"
            tables, where = packaged_toml(file).get("pid", {}), str(packaged_path(file))
        else:
            text, where = Path(path).read_text(encoding="utf-8"), str(path)
            try:
                tables = tomllib.loads(text).get("pid", {})
            except tomllib.TOMLDecodeError as exc:
                raise PIDGainError(f"{where}: not valid TOML: {exc}") from None
        if name not in tables:
            raise PIDGainError(f"{where}: no [pid.{name}] table (found: {sorted(tables)})")
        return cls.from_table(tables[name], name, where)


class PIDController:
    """Three decoupled PIDs with clamping anti-windup, stepped at a fixed rate.

    Parameters
    ----------
    params : Params
        The vehicle (its limits saturate the input).
    gains : PIDGains, optional
        Default: the paper's gains.
    """

    def __init__(self, params: Params, gains: PIDGains | None = None) -> None:
        self.params = params
        self.gains = gains or PIDGains.load("paper")
        self._k = self.gains.matrix()
        self._lower, self._upper = params.limits.lower, params.limits.upper
        self.reset()

    def reset(self) -> None:
        """Zero the integrators and forget the previous error."""
        self.integral = np.zeros(3)
        self._previous: np.ndarray | None = None

    def step(self, errors: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """Advance by ``dt`` (s) with the controller errors [rho_e, psi_e, z_e, theta_e, xi].

        Returns the saturated and the unsaturated input [m0 (kg), rp1 (m), delta (rad)].
        """
        if not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
            raise ValueError(f"dt must be a positive number of seconds, got {dt!r}")
        e = as_vector(errors, 5, "errors")[ERROR_INDEX]
        if self._previous is None:
            de = np.zeros(3)
        else:
            de = e - self._previous
            de[2] -= 2 * math.pi * math.floor(de[2] / (2 * math.pi) + 0.5)
            de /= dt
        self._previous = e
        kp, ki, kd = self._k.T
        candidate = self.integral + e * dt
        u_raw = SIGNS * (kp * e + ki * candidate + kd * de)
        # Clamping: integrate only where that does not push a saturated output further out.
        pushes_out = ((u_raw > self._upper) & (SIGNS * e > 0)) | ((u_raw < self._lower) & (SIGNS * e < 0))
        self.integral = np.where(pushes_out, self.integral, candidate)
        u_raw = SIGNS * (kp * e + ki * self.integral + kd * de)
        return np.clip(u_raw, self._lower, self._upper), u_raw
