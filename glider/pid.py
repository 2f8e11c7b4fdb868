"""The PID baseline of Sec. IV: gains as data, and the generated PID as a :class:`Controller`.

The law itself (channels ``z_e -> m0``, ``xi -> rp1``, ``psi_e -> delta``, their signs, clamping
anti-windup, the wrapped derivative of ``psi_e``) is derived once, in ``derive/pid.py``, and
generated; this module holds the gains and the PID's memory between calls.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ._checks import HoldsOneRun, OneRun, as_vector, number_problem, positive_seconds
from ._data import packaged_path, packaged_toml, read_toml
from ._manifest import NamedVector, vector
from ._native import function
from .control import BacksteppingGains, ControlOutput, ReferencePoint, resolve_gains
from .errors import ArgumentTypeError, GainError, GainFileError
from .params import Params, paper_params

CHANNELS = ("z_e", "xi", "psi_e")
"""The error driving each input, in input order [m0, rp1, delta] (the gain file's tables)."""
GAIN_FILES = {"paper": "controllers.toml", "retuned": "pid_retuned.toml"}
"""Packaged PID gain sets and the file each lives in."""


@dataclass(frozen=True)
class PIDChannel:
    """The gains of one channel.

    Attributes
    ----------
    kp, ki, kd : float
        Proportional (input per error), integral (per s) and derivative (s) gains.
    """

    kp: float
    ki: float
    kd: float


@dataclass(frozen=True)
class PIDGains(NamedVector):
    """Gains per channel: ``psi_e`` -> delta, ``xi`` -> rp1, ``z_e`` -> m0.

    Attributes
    ----------
    psi_e, xi, z_e : PIDChannel
        kp, ki, kd of each channel.
    name : str
        The gain set's name (``paper``, ``retuned``, or a user's).
    """

    psi_e: PIDChannel
    xi: PIDChannel
    z_e: PIDChannel
    name: str = "custom"

    VECTOR = "pid_gains"

    def __post_init__(self) -> None:
        """Every gain a finite non-negative number (:class:`GainError` naming it), as in a gain
        file: the channels' signs are the law's (``glider_pid``), a negative gain would turn one."""
        for channel in CHANNELS:
            entry = getattr(self, channel)
            if not isinstance(entry, PIDChannel):
                raise ArgumentTypeError(f"PIDGains {channel} must be a PIDChannel, got "
                                        f"{type(entry).__name__}")
            for key in ("kp", "ki", "kd"):
                value = getattr(entry, key)
                if number_problem(value, non_negative=True):
                    raise GainError(f"PID gain {channel}.{key} must be a finite non-negative number, "
                                    f"got {value!r}")
        if not isinstance(self.name, str):
            raise ArgumentTypeError(f"PIDGains name must be a str, got {type(self.name).__name__}")

    def value(self, name: str) -> float:
        """A gain by its manifest name.

        Parameters
        ----------
        name : str
            E.g. ``z_e_kp``.
        """
        channel, _, gain = name.rpartition("_")
        return float(getattr(getattr(self, channel), gain))

    def matrix(self) -> np.ndarray:
        """(3, 3): rows [m0, rp1, delta] channels, columns [kp, ki, kd]."""
        return np.array([[c.kp, c.ki, c.kd] for c in (self.z_e, self.xi, self.psi_e)])

    @classmethod
    def from_table(cls, table: dict, name: str, where: str = "<memory>") -> PIDGains:
        """Gains from a ``{psi_e: {kp, ki, kd}, xi: ..., z_e: ...}`` table (validated).

        Parameters
        ----------
        table : dict
            The parsed table.
        name : str
            The gain set's name.
        where : str
            The file, for messages.
        """
        channels = {}
        for channel in CHANNELS:
            entry = table.get(channel)
            if not isinstance(entry, dict):
                raise GainFileError(where, f"pid.{name}.{channel}", "missing (needs kp, ki, kd)")
            values = {}
            for key in ("kp", "ki", "kd"):
                value = entry.get(key)
                if number_problem(value, non_negative=True):
                    raise GainFileError(where, f"pid.{name}.{channel}.{key}",
                                        f"must be a finite non-negative number, got {value!r}")
                values[key] = float(value)
            channels[channel] = PIDChannel(**values)
        return cls(name=name, **channels)

    @classmethod
    def load(cls, name: str = "paper", path: str | Path | None = None) -> PIDGains:
        """Named gains from a packaged or a user's file.

        Parameters
        ----------
        name : str
            ``paper`` (packaged), ``retuned`` (packaged, from ``glider tune-pid``), or the
            ``[pid.NAME]`` table of ``path``.
        path : str or Path, optional
            A TOML file.
        """
        if path is None:
            if name not in GAIN_FILES:
                raise GainFileError("<packaged>", f"pid.{name}",
                                    f"no such packaged gain set (have: {sorted(GAIN_FILES)})")
            file = GAIN_FILES[name]
            tables, where = packaged_toml(file).get("pid", {}), str(packaged_path(file))
        else:
            tables, where = read_toml(path, GainFileError).get("pid", {}), str(path)
        if name not in tables:
            raise GainFileError(where, f"pid.{name}", f"no such table (found: {sorted(tables)})")
        return cls.from_table(tables[name], name, where)


class PIDController(HoldsOneRun):
    """The paper's PID baseline, stepped at a fixed rate (generated ``glider_pid``).

    It acts on the backstepping errors z_e, xi and psi_e, so the backstepping gains ``c``, ``eps``
    and ``l`` define two of its inputs. It has memory (integrals, previous errors): one instance
    per run; :meth:`reset` starts over. A second thread that steps it while a first is gets
    :class:`~glider.errors.SharedRunError`; two runs taking turns on one instance without
    overlapping would mix their memories unseen: one instance per run.

    Parameters
    ----------
    params : Params
        The vehicle (its limits saturate the input).
    gains : PIDGains or str, optional
        Gains or a packaged name (default ``"paper"``).
    error_gains : BacksteppingGains or mapping, optional
        Defines the errors the PID sees (default: the packaged backstepping gains).
    """

    def __init__(self, params: Params, gains: PIDGains | str | None = None,
                 error_gains: BacksteppingGains | Mapping[str, float] | None = None) -> None:
        paper_params(params)
        self.params = params
        self.gains = gains if isinstance(gains, PIDGains) else PIDGains.load(gains or "paper")
        self.error_gains = resolve_gains(error_gains)
        self.function = function("glider_pid", p=params, gains=self.error_gains,
                                 pid_gains=self.gains)
        self._lock = OneRun(f"PIDController {self.gains.name!r}")
        self.reset()

    def reset(self) -> None:
        """Zero the integrators and forget the previous error."""
        with self._lock:
            self.state = np.zeros(len(vector("pid_state")))

    def step(self, x: np.ndarray, reference: ReferencePoint, dt: float) -> ControlOutput:
        """Advance by one period.

        Parameters
        ----------
        x : array_like (12,)
            The state seen (SI units).
        reference : ReferencePoint
            The reference pose and its derivatives.
        dt : float
            Control period (s).

        Returns
        -------
        ControlOutput
            Saturated and raw input, the errors and zeta it acted on, flags (saturation).
        """
        dt = positive_seconds(dt, "dt")
        x = as_vector(x, 12, "x")
        if not isinstance(reference, ReferencePoint):     # as the backstepping controller checks it
            raise ArgumentTypeError(f"reference must be a glider.ReferencePoint, got "
                                    f"{type(reference).__name__}")
        pd, dpd = as_vector(reference.pose, 4, "p_d"), as_vector(reference.pose_dot, 4, "dp_d")
        with self._lock:
            out = self.function.evaluate(x=x, pd=pd, dpd=dpd, pid_state=self.state, dt=float(dt))
            self.state = out["pid_state_next"]
        return ControlOutput(u=out["u"], u_raw=out["u_raw"], errors=out["errors"],
                             zeta=out["zeta"], lyapunov=out["lyapunov"],
                             flags={n: bool(v) for n, v in zip(vector("flags"), out["flags"],
                                                               strict=True)})
