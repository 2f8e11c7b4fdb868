"""Field conditions as data: ocean currents, actuator dynamics, sensor timing.

- :class:`Current`: a uniform part (north = x, east = y, down = z; m/s), a tidal part
  (amplitude, period, phase, direction) and a depth profile (piecewise linear in depth, from a
  table or a CSV file of depth, east, north), summed. A scenario's ``[current]`` table or
  :func:`glider.simulate`'s ``current=`` gives one.
- :class:`Actuators`: per input, a rate limit and a first-order lag (``ideal()``: neither; the
  vehicle file's ``[actuators]`` table: the vehicle's).
- :class:`SensorTiming`: per sensor (position, depth, attitude, rate): sample rate, latency in
  samples and quantisation step.

Each becomes a vector of the generated code (``current``, ``actuators``, ``sensor_timing``); the
equations are in ``docs/model.md``, section 9, and ``derive/field.py``.
"""

from __future__ import annotations

import csv
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ._checks import number_problem
from ._checks import real_number as _number
from ._manifest import NamedVector, vector
from .errors import ArgumentError, ArgumentTypeError, DataFileError

MIN_KNOT_SPACING = 1e-4
"""m: the closest two depths of a current profile may be (1e-14 m apart, the hinges' slopes had
rounded a 0.1 m/s step to 0.0625; 0.1 mm apart it keeps its value to about 1e-11 m/s)."""

MIN_TIDE_PERIOD = 1.0
"""s: the shortest tide period (1e-320 s had made the current's frequency inf)."""

PROFILE_KNOTS = 16
"""The most knots a depth profile may have (the generated code's fixed size)."""
MAX_LATENCY = 4
"""The longest latency a sensor may have, in its own samples."""
SENSORS = ("position", "depth", "attitude", "rate")


@dataclass(frozen=True)
class Current(NamedVector):
    """The water's velocity, the sum of a uniform, a tidal and a depth-profile part.

    Attributes
    ----------
    uniform : tuple of float
        (north, east, down) in m/s (north = x, east = y, down = z of the inertial frame).
    tide : tuple of float
        (amplitude (m/s), period (s), phase (rad), direction (rad from north toward east)):
        ``amplitude sin(2 pi t / period + phase)`` along ``direction``.
    profile : tuple of (float, float, float)
        (depth (m), east (m/s), north (m/s)) knots, depth increasing; piecewise linear between
        them, constant beyond the ends; at most 16.
    """

    uniform: tuple[float, float, float] = (0.0, 0.0, 0.0)
    tide: tuple[float, float, float, float] = (0.0, 1.0, 0.0, 0.0)
    profile: tuple[tuple[float, float, float], ...] = ()

    VECTOR = "current"

    def __post_init__(self) -> None:
        for name in ("uniform", "tide", "profile"):
            value = getattr(self, name)
            if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)):
                raise ArgumentError(f"current {name} must be a sequence, got {type(value).__name__}")
        if any(isinstance(r, (str, bytes)) or not isinstance(r, (Sequence, np.ndarray))
               for r in self.profile):
            raise ArgumentError("current profile rows must be (depth, east, north)")
        if len(self.uniform) != 3:
            raise ArgumentError("current uniform must be (north, east, down)")
        object.__setattr__(self, "uniform", tuple(_number(v, "current uniform") for v in self.uniform))
        if len(self.tide) != 4:
            raise ArgumentError("current tide must be (amplitude, period, phase, direction)")
        amp, period, phase, direction = self.tide
        object.__setattr__(self, "tide", (_number(amp, "tide amplitude"),
                                          _number(period, "tide period", positive=True),
                                          _number(phase, "tide phase"),
                                          _number(direction, "tide direction")))
        if self.tide[1] < MIN_TIDE_PERIOD:
            raise ArgumentError(f"current tide period must be at least {MIN_TIDE_PERIOD:g} s, got "
                                f"{self.tide[1]:g}")
        rows = tuple(tuple(_number(v, "current profile") for v in row) for row in self.profile)
        if any(len(r) != 3 for r in rows):
            raise ArgumentError("current profile rows must be (depth, east, north)")
        if len(rows) > PROFILE_KNOTS:
            raise ArgumentError(f"current profile has {len(rows)} knots; at most {PROFILE_KNOTS} "
                                "(resample it)")
        if any(b[0] <= a[0] for a, b in zip(rows, rows[1:], strict=False)):
            raise ArgumentError("current profile depths must increase")
        if any(b[0] - a[0] < MIN_KNOT_SPACING for a, b in zip(rows, rows[1:], strict=False)):
            raise ArgumentError(f"current profile depths must be at least {MIN_KNOT_SPACING:g} m apart "
                                "(the profile is a sum of hinges, whose slopes closer knots would "
                                "round away)")
        if rows and rows[0][0] < 0:
            raise ArgumentError(f"current profile depths must be at least 0 m (positive down), got "
                                f"{rows[0][0]:g}")
        object.__setattr__(self, "profile", rows)

    @property
    def is_still(self) -> bool:
        """No current at all."""
        return (not any(self.uniform) and self.tide[0] == 0
                and not any(r[1] or r[2] for r in self.profile))

    def array(self) -> np.ndarray:
        """The generated code's ``current`` vector: the tide as its north and east amplitudes and
        angular frequency, the profile as its first value plus one hinge per knot (the change of
        slope there)."""
        rows = list(self.profile) or [(0.0, 0.0, 0.0)]
        depths = [r[0] for r in rows]
        amp, period, phase, direction = self.tide
        values = {"north": self.uniform[0], "east": self.uniform[1], "down": self.uniform[2],
                  "tide_north": amp * math.cos(direction), "tide_east": amp * math.sin(direction),
                  "tide_frequency": 2 * math.pi / period, "tide_phase": phase,
                  "north_0": rows[0][2], "east_0": rows[0][1]}
        for axis, column in (("north", 2), ("east", 1)):
            slopes = [(rows[i + 1][column] - rows[i][column]) / (depths[i + 1] - depths[i])
                      for i in range(len(rows) - 1)] + [0.0]
            for i in range(PROFILE_KNOTS):
                if i < len(rows):
                    values[f"{axis}_kink_{i}"] = slopes[i] - (slopes[i - 1] if i else 0.0)
                else:
                    values[f"{axis}_kink_{i}"] = 0.0
        for i in range(PROFILE_KNOTS):
            values[f"depth_{i}"] = depths[min(i, len(rows) - 1)]
        return np.array([values[n] for n in vector("current")], dtype=np.float64)

    @classmethod
    def from_table(cls, table: Mapping, where: str = "<memory>") -> Current:
        """A current from a scenario's ``[current]`` table.

        Parameters
        ----------
        table : mapping
            ``uniform = [north, east, down]``, ``tide = { amplitude, period, phase, direction }``
            (phase and direction in degrees), ``profile = [[depth, east, north], ...]`` or
            ``profile_csv = "file.csv"`` (relative to the scenario file).
        where : str
            The file, for messages (and the folder of ``profile_csv``).
        """
        allowed = {"uniform", "tide", "profile", "profile_csv"}
        for key in table:
            if key not in allowed:
                raise DataFileError(where, f"current.{key}", f"unknown key (allowed: {sorted(allowed)})")
        def listed(value) -> bool:      # a TOML array, or from Python a tuple or an ndarray
            return isinstance(value, (Sequence, np.ndarray)) and not isinstance(value, (str, bytes))

        shapes = {"uniform": (listed, "a list [north, east, down] (m/s)"),
                  "tide": (lambda v: isinstance(v, Mapping), "a table { amplitude, period, phase, "
                           "direction }"),
                  "profile": (lambda v: listed(v) and all(listed(r) for r in v),
                              "a list of [depth, east, north] rows"),
                  "profile_csv": (lambda v: isinstance(v, (str, os.PathLike)),
                                  "the path of a CSV file (depth, east, north)")}
        if "profile" in table and "profile_csv" in table:
            raise DataFileError(where, "current.profile_csv", "give either profile or profile_csv, "
                                "not both")
        for key, (fits, what) in shapes.items():
            if key in table and not fits(table[key]):
                raise DataFileError(where, f"current.{key}", f"must be {what}, got "
                                    f"{type(table[key]).__name__} {str(table[key])[:40]!r}")
        try:
            tide = table.get("tide", {})
            unknown = sorted(set(tide) - {"amplitude", "period", "phase", "direction"})
            if unknown:
                raise ArgumentError(f"unknown key {unknown[0]!r}")
            for key, other in (("amplitude", "period"), ("period", "amplitude")):
                if tide and key not in tide:       # a default period of 1 s, or an amplitude of 0
                    raise DataFileError(where, f"current.tide.{key}", f"missing (a tide needs its "
                                        f"amplitude and its period; {other} is given)"
                                        if other in tide else "missing")
            profile = table.get("profile", ())
            if "profile_csv" in table:
                base = Path(where).parent if where != "<memory>" else Path(".")
                profile = read_profile_csv(base / table["profile_csv"])
            for key in ("amplitude", "period", "phase", "direction"):
                problem = number_problem(tide.get(key, 1.0))
                if problem:                   # before radians(): true is not 1 degree
                    raise DataFileError(where, f"current.tide.{key}", problem)
            return cls(tuple(table.get("uniform", (0.0, 0.0, 0.0))),
                       (tide.get("amplitude", 0.0), tide.get("period", 1.0),
                        math.radians(tide.get("phase", 0.0)),
                        math.radians(tide.get("direction", 0.0))),
                       tuple(tuple(r) for r in profile))
        except (ArgumentError, TypeError) as exc:
            raise DataFileError(where, "current", str(exc)) from None


def _is_number(text: str) -> bool:
    try:
        float(text)
    except (TypeError, ValueError):
        return False
    return True


def read_profile_csv(path: str | Path) -> tuple[tuple[float, float, float], ...]:
    """A depth profile from a CSV file with a header naming ``depth``, ``east`` and ``north``
    (m, m/s, m/s; other columns ignored).

    Parameters
    ----------
    path : str or Path
        The file.
    """
    if isinstance(path, bytes) or not isinstance(path, (str, os.PathLike)):
        raise ArgumentTypeError(f"path must be a CSV file's path, got {type(path).__name__}")
    path = Path(path)
    try:
        with open(path, newline="", encoding="utf-8-sig") as handle:   # a BOM too, as spreadsheets write
            reader = csv.DictReader(handle)
            header = reader.fieldnames or []
            names = [str(n).strip().lower() for n in header]   # " East", "Depth": as meant
            reader.fieldnames = names
            rows = list(reader)
    except OSError as exc:
        raise DataFileError(path, "file", f"cannot be read: {exc.strerror or exc}") from None
    except UnicodeDecodeError as exc:
        raise DataFileError(path, "file", f"is not UTF-8 text (byte {exc.start})") from None
    except csv.Error as exc:
        raise DataFileError(path, "file", f"is not CSV: {exc}") from None
    wanted = ("depth", "east", "north")
    if header and all(_is_number(n) for n in header):
        raise DataFileError(path, "row 1", f"is not a header: the first row must name the columns "
                            f"depth, east, north (m, m/s, m/s), got {','.join(header)}")
    twice = sorted({n for n in names if n in wanted and names.count(n) > 1})
    if twice:
        raise DataFileError(path, "row 1", f"the header names {twice[0]!r} twice")
    absent = [n for n in wanted if n not in names]
    if header and absent:
        raise DataFileError(path, "row 1", f"the header must name depth, east and north; it lacks "
                            f"{', '.join(absent)} (got {','.join(header)})")
    if not rows:
        raise DataFileError(path, "file", "has no rows under a header naming depth, east, north")
    out = []
    for i, row in enumerate(rows):
        if None in row:                 # csv.DictReader's key for the fields beyond the header's
            raise DataFileError(path, f"row {i + 2}", f"has {len(row) - 1 + len(row[None])} fields, "
                                f"the header {len(row) - 1}")
        try:
            values = tuple(float(row[k]) for k in ("depth", "east", "north"))
        except (KeyError, TypeError, ValueError):
            raise DataFileError(path, f"row {i + 2}", "needs numbers in columns depth, east, "
                                "north") from None
        if not all(math.isfinite(v) for v in values):
            raise DataFileError(path, f"row {i + 2}", f"must be finite, got {values}")
        if values[0] < 0:
            raise DataFileError(path, f"row {i + 2}", f"depth must be at least 0 m (positive "
                                f"down), got {values[0]:g}")
        if out and values[0] <= out[-1][0]:
            raise DataFileError(path, f"row {i + 2}", f"depths must increase, got {values[0]:g} m "
                                f"after {out[-1][0]:g} m")
        out.append(values)
    if len(out) > PROFILE_KNOTS:
        raise DataFileError(path, "file", f"has {len(out)} rows; at most {PROFILE_KNOTS} (resample "
                            "it)")
    return tuple(out)


@dataclass(frozen=True)
class Actuators:
    """Actuator dynamics: each input follows its command through a first-order lag and a rate
    limit, within its position limits.

    Attributes
    ----------
    rate : tuple of float
        Rate limit of m0 (kg/s), rp1 (m/s), delta (rad/s); ``inf`` for none.
    tau : tuple of float
        Lag time constant of each (s); 0 for none.
    """

    rate: tuple[float, float, float] = (math.inf, math.inf, math.inf)
    tau: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        for name in ("rate", "tau"):
            value = getattr(self, name)
            if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)):
                raise ArgumentError(f"actuator {name} must be a sequence of three (m0, rp1, delta), got "
                                    f"{type(value).__name__}")
        if len(self.rate) != 3 or len(self.tau) != 3:
            raise ArgumentError("actuators need a rate and a tau for each of m0, rp1, delta")
        for r in self.rate:
            if isinstance(r, (bool, np.bool_)) or not isinstance(r, (int, float, np.integer, np.floating)):
                raise ArgumentError(f"actuator rates must be numbers (inf: none), got {r!r}")
            if not r > 0:
                raise ArgumentError(f"actuator rates must be positive (inf: none), got {r!r}")
        object.__setattr__(self, "rate", tuple(float(r) for r in self.rate))   # NumPy's as floats
        object.__setattr__(self, "tau", tuple(_number(t, "actuator tau", non_negative=True)
                                              for t in self.tau))

    @classmethod
    def ideal(cls) -> Actuators:
        """No rate limit, no lag: the command is applied within the period (the paper's)."""
        return cls()

    @classmethod
    def of(cls, params) -> Actuators:
        """The vehicle file's actuators (its ``[actuators]`` table).

        Parameters
        ----------
        params : Params
            The vehicle.
        """
        if not hasattr(params, "actuators") or not hasattr(params, "name"):
            raise ArgumentTypeError(f"params must be glider.Params, got {type(params).__name__}")
        if params.actuators is None:
            raise ArgumentError(f"vehicle {params.name} has no [actuators] table")
        return cls(tuple(r for r, _ in params.actuators), tuple(t for _, t in params.actuators))

    def slower(self, fraction: float) -> Actuators:
        """The same lags with the rate limits times ``fraction`` (the campaign's virtual copy flies
        the vehicle's actuators at a fraction of their rates, ``copy_rate_fraction``).

        Parameters
        ----------
        fraction : float
            The rate limits' factor.
        """
        _number(fraction, "fraction", positive=True)
        return Actuators(tuple(r * fraction for r in self.rate), self.tau)

    @property
    def is_ideal(self) -> bool:
        """Neither rate limits nor lags."""
        return all(math.isinf(r) for r in self.rate) and not any(self.tau)

    def array(self, dt: float) -> np.ndarray:
        """The generated code's ``actuators`` vector for control period ``dt``: per input the
        largest change in one period (``rate dt``) and the fraction of the command error the lag
        keeps after it (``exp(-dt / tau)``).

        Parameters
        ----------
        dt : float
            Control period (s).
        """
        dt = _number(dt, "dt", positive=True)
        values = {}
        for i, name in enumerate(("m0", "rp1", "delta")):
            values[f"step_{name}"] = self.rate[i] * dt
            values[f"keep_{name}"] = math.exp(-dt / self.tau[i]) if self.tau[i] > 0 else 0.0
        return np.array([values[n] for n in vector("actuators")], dtype=np.float64)


@dataclass(frozen=True)
class SensorTiming:
    """When each sensor samples, how late its samples arrive and how finely they are quantised.

    Attributes
    ----------
    rate : dict
        Sample rate per sensor (Hz; ``None`` or absent: every control period).
    latency : dict
        Latency per sensor, in its own samples (0 to 4).
    quantum : dict
        Quantisation step per sensor (m for position and depth, rad, rad/s; 0: none).
    """

    rate: dict = field(default_factory=dict)
    latency: dict = field(default_factory=dict)
    quantum: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        for name in ("rate", "latency", "quantum"):
            if not isinstance(getattr(self, name), Mapping):
                raise ArgumentError(f"sensor timing {name} must be a mapping of sensor to value, got "
                                    f"{type(getattr(self, name)).__name__}")
        for table in (self.rate, self.latency, self.quantum):
            for key in table:
                if key not in SENSORS:
                    raise ArgumentError(f"unknown sensor {key!r} (sensors: {list(SENSORS)})")
        for key, value in self.latency.items():
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) \
                    or not 0 <= value <= MAX_LATENCY:
                raise ArgumentError(f"latency of {key} must be an integer 0..{MAX_LATENCY} samples")
        for key, value in self.quantum.items():
            _number(value, f"quantum of {key}", non_negative=True)
        for key, value in self.rate.items():
            if value is not None:
                _number(value, f"rate of {key}", positive=True)

    @property
    def is_default(self) -> bool:
        """Every sensor every period, without latency or quantisation."""
        return not any(v is not None for v in self.rate.values()) and not any(
            self.latency.values()) and not any(self.quantum.values())

    def array(self, dt: float) -> np.ndarray:
        """The generated code's ``sensor_timing`` vector for control period ``dt``.

        Parameters
        ----------
        dt : float
            Control period (s); each rate must divide 1/dt.
        """
        problem = number_problem(dt, positive=True)
        if problem:
            raise ArgumentError(f"dt {problem}")
        values = {}
        for sensor in SENSORS:
            rate = self.rate.get(sensor)
            every = 1.0
            if rate is not None:
                every = 1.0 / (rate * dt)
                if not math.isfinite(every):
                    raise ArgumentError(f"the {sensor} sensor's rate {rate:g} Hz at dt = {dt:g} s is "
                                        "not a whole number of control periods")
                if abs(every - round(every)) > 1e-9 or round(every) < 1:
                    raise ArgumentError(f"the {sensor} sensor's rate {rate:g} Hz is not the control "
                                        f"rate {1 / dt:g} Hz divided by a whole number")
                every = float(round(every))
            values[f"every_{sensor}"] = every
            values[f"latency_{sensor}"] = float(self.latency.get(sensor, 0))
            values[f"quantum_{sensor}"] = float(self.quantum.get(sensor, 0.0))
        return np.array([values[n] for n in vector("sensor_timing")], dtype=np.float64)

    @classmethod
    def from_table(cls, table: Mapping, where: str = "<memory>") -> SensorTiming:
        """Timing from a ``{sensor: {rate, latency, quantum}}`` table.

        Parameters
        ----------
        table : mapping
            Per sensor (position, depth, attitude, rate): ``rate`` (Hz), ``latency`` (samples),
            ``quantum``.
        where : str
            The file, for messages.
        """
        if not isinstance(table, Mapping):
            raise DataFileError(where, "sensor_timing", f"must be a table of sensors, got "
                                f"{type(table).__name__}")
        rate, latency, quantum = {}, {}, {}
        for sensor, entry in table.items():
            key = f"sensor_timing.{sensor}"
            if not isinstance(entry, Mapping):
                raise DataFileError(where, key, "must be a table")
            for name in entry:
                if name not in ("rate", "latency", "quantum"):
                    raise DataFileError(where, f"{key}.{name}", "unknown key (allowed: rate, "
                                        "latency, quantum)")
            try:
                cls({sensor: entry["rate"]} if "rate" in entry else {},
                    {sensor: entry["latency"]} if "latency" in entry else {},
                    {sensor: entry["quantum"]} if "quantum" in entry else {})
            except ArgumentError as exc:
                raise DataFileError(where, key, str(exc)) from None
            if "rate" in entry:
                rate[sensor] = entry["rate"]
            if "latency" in entry:
                latency[sensor] = entry["latency"]
            if "quantum" in entry:
                quantum[sensor] = entry["quantum"]
        return cls(rate, latency, quantum)


def resolve_actuators(value, params, name: str = "actuators") -> Actuators:
    """``None`` or ``"ideal"``: ideal; ``"vehicle"``: the vehicle file's; an :class:`Actuators`.

    Parameters
    ----------
    value : None, str or Actuators
        What the caller gave.
    params : Params
        The vehicle.
    name : str
        The argument, for messages.
    """
    if value is None or value == "ideal":
        return Actuators.ideal()
    if value == "vehicle":
        return Actuators.of(params)
    if isinstance(value, Actuators):
        return value
    raise ArgumentError(f"{name} must be 'ideal', 'vehicle' or glider.field.Actuators, got {value!r}")


def resolve_current(value) -> Current:
    """``None``: still water; a :class:`Current`; a mapping (a scenario's ``[current]`` table); or
    a (north, east, down) sequence for a uniform current.

    Parameters
    ----------
    value : None, Current, mapping or sequence
        What the caller gave.
    """
    if value is None:
        return Current()
    if isinstance(value, Current):
        return value
    if isinstance(value, Mapping):
        return Current.from_table(value)
    if isinstance(value, Sequence) or isinstance(value, np.ndarray):
        return Current(tuple(value))
    raise ArgumentError(f"current must be a Current, a table or (north, east, down), got {value!r}")
