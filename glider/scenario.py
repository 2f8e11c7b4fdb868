"""Scenario files: the virtual copy's input schedule, the run's length and the robot's start.

A scenario is data (TOML), never executed. See ``glider/data/scenarios/*.toml`` for the format: a
``name``, a ``duration`` (s), a ``[start_offset]`` table (robot start = copy's initial state plus
this, by state name) and a list of ``[[segments]]``, each holding its inputs from ``start`` (s)
until the next segment. An input is a number or a sine table ``{amplitude, period, phase, offset}``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np

from ._checks import check_path, number_problem, real_number, safe_name
from ._data import packaged_path, packaged_toml, read_toml
from ._manifest import manifest, vector
from .errors import ArgumentError, DataFileError, ScenarioError
from .field import Current, SensorTiming

TOP_LEVEL = {"name", "description", "duration", "start_offset", "segments", "vehicle", "current",
             "sensor_timing"}
SINE_KEYS = {"amplitude", "period", "phase", "offset"}

@dataclass(frozen=True)
class Sine:
    """``offset + amplitude sin(2 pi t / period + phase)``.

    Attributes
    ----------
    amplitude, offset : float
        In the input's units.
    period : float
        s.
    phase : float
        rad.
    """

    amplitude: float
    period: float
    phase: float = 0.0
    offset: float = 0.0

    def __post_init__(self) -> None:
        for name in ("amplitude", "period", "phase", "offset"):
            real_number(getattr(self, name), f"Sine {name}", positive=name == "period")

    def __call__(self, t: float) -> float:
        """The value at time ``t``.

        Parameters
        ----------
        t : float
            Time (s).
        """
        return self.offset + self.amplitude * math.sin(2 * math.pi * t / self.period + self.phase)


@dataclass(frozen=True)
class Segment:
    """A piece of the copy's input schedule.

    Attributes
    ----------
    start : float
        When it begins (s); it holds until the next segment.
    inputs : tuple
        One value per input of the scenario (e.g. [m0 (kg), rp1 (m), delta (rad)]), each a number
        or a :class:`Sine`.
    """

    start: float
    inputs: tuple[float | Sine, ...]

    def at_times(self, t: np.ndarray) -> np.ndarray:
        """(len(t), n_inputs) inputs at the times ``t``, vectorised.

        Parameters
        ----------
        t : ndarray
            Times (s).
        """
        cols = []
        for v in self.inputs:
            if isinstance(v, Sine):
                cols.append(v.offset + v.amplitude * np.sin(2 * np.pi * t / v.period + v.phase))
            else:
                cols.append(np.full(t.shape, v))
        return np.column_stack(cols)


@dataclass(frozen=True)
class Scenario:
    """A reference scenario: the virtual copy's schedule, the duration and the robot's start.

    Attributes
    ----------
    name, description : str
        As in the file.
    duration : float
        s.
    start_offset : ndarray (12,)
        Robot start minus the copy's start (state units).
    segments : tuple of Segment
        The input schedule.
    source : str
        The file.
    input_names : tuple of str
        The inputs the segments schedule, in the vehicle's order (the paper's m0, rp1, delta; or
        another configuration's).
    vehicle : str
        The vehicle the scenario is made for ("" for any vehicle with its inputs); flown on
        another, a run warns (:class:`~glider.GliderWarning`).
    current : Current or None
        The scenario's ``[current]`` (None: still water unless the run gives one).
    sensor_timing : SensorTiming or None
        The scenario's ``[sensor_timing]``: per sensor (position, depth, attitude, rate) a
        ``rate`` (Hz), ``latency`` (samples) and ``quantum``, for observer runs (None: every
        period, no latency or quantisation, unless the run's sensor model has its own).
    """

    name: str
    description: str
    duration: float
    start_offset: np.ndarray
    segments: tuple[Segment, ...]
    source: str = "<memory>"
    input_names: tuple[str, ...] = ("m0", "rp1", "delta")
    vehicle: str = ""
    current: Current | None = None
    sensor_timing: SensorTiming | None = None

    def inputs(self, t: float) -> np.ndarray:
        """The virtual copy's input (in :attr:`input_names` order) at one time.

        Parameters
        ----------
        t : float
            Time (s).
        """
        return self.inputs_at(np.array([t]))[0]

    def inputs_at(self, t: np.ndarray) -> np.ndarray:
        """(len(t), n_inputs) copy inputs: :meth:`inputs`, vectorised.

        Parameters
        ----------
        t : array_like
            Times (s).
        """
        t = np.asarray(t, dtype=float).ravel()
        if not self.segments:
            raise ArgumentError(f"scenario {self.name!r} has no input segments")
        starts = np.array([s.start for s in self.segments])
        early = ~(t >= starts[0])                       # nan too
        if early.any():
            raise ArgumentError(f"t = {t[early][0]:g} s is not within scenario {self.name!r}'s "
                                f"schedule, which starts at {starts[0]:g} s")
        which = np.searchsorted(starts, t, side="right") - 1
        out = np.empty((t.size, len(self.input_names)))
        for i, segment in enumerate(self.segments):
            mask = which == i
            if mask.any():
                out[mask] = segment.at_times(t[mask])
        return out


def _number(path, field, value, positive=False) -> float:
    problem = number_problem(value, positive)
    if problem:
        raise ScenarioError(path, field, problem)
    return float(value)


def _input(path, field, value) -> float | Sine:
    if isinstance(value, dict):
        unknown = sorted(set(value) - SINE_KEYS)
        if unknown:
            raise ScenarioError(path, f"{field}.{unknown[0]}", f"unknown key (allowed: {sorted(SINE_KEYS)})")
        for key in ("amplitude", "period"):
            if key not in value:
                raise ScenarioError(path, f"{field}.{key}", "missing")
        return Sine(
            amplitude=_number(path, f"{field}.amplitude", value["amplitude"]),
            period=_number(path, f"{field}.period", value["period"], positive=True),
            phase=_number(path, f"{field}.phase", value.get("phase", 0.0)),
            offset=_number(path, f"{field}.offset", value.get("offset", 0.0)),
        )
    return _number(path, field, value)


def parse_scenario(data: dict, path: Path | str = "<memory>") -> Scenario:
    """Validate a parsed scenario table into a :class:`Scenario` (:class:`ScenarioError` if not).

    Parameters
    ----------
    data : dict
        The scenario table as parsed from TOML.
    path : str or Path
        The scenario file, named in error messages.
    """
    unknown = sorted(set(data) - TOP_LEVEL)
    if unknown:
        raise ScenarioError(path, unknown[0], f"unknown field (allowed: {sorted(TOP_LEVEL)})")
    for key in ("name", "duration", "segments"):
        if key not in data:
            raise ScenarioError(path, key, "missing")
    if not isinstance(data["name"], str) or not data["name"]:
        raise ScenarioError(path, "name", "must be a non-empty string")
    try:
        safe_name(data["name"], "scenario name")
    except ArgumentError as exc:
        raise ScenarioError(path, "name", str(exc)) from None
    duration = _number(path, "duration", data["duration"], positive=True)

    state_names = vector("state")
    offset = np.zeros(len(state_names))
    table = data.get("start_offset", {})
    if not isinstance(table, dict):
        raise ScenarioError(path, "start_offset", "must be a table of state names")
    for key, value in table.items():
        if key not in state_names:
            raise ScenarioError(path, f"start_offset.{key}",
                                f"unknown state (allowed: {list(state_names)})")
        offset[state_names.index(key)] = _number(path, f"start_offset.{key}", value)

    raw = data["segments"]
    if not isinstance(raw, list) or not raw:
        raise ScenarioError(path, "segments", "must be a non-empty list of [[segments]] tables")
    segments = []
    input_sets = {tuple(vector(c["inputs"])) for c in manifest()["configurations"].values()}
    inputs: tuple[str, ...] = ()
    for i, seg in enumerate(raw):
        where = f"segments[{i}]"
        if not isinstance(seg, dict):
            raise ScenarioError(path, where, "must be a table")
        if i == 0:
            keys = set(seg) - {"start"}
            inputs = next((s for s in sorted(input_sets) if set(s) == keys),
                          next((s for s in sorted(input_sets, key=len, reverse=True)
                                if set(s) <= keys), ("m0", "rp1", "delta")))
        extra = sorted(set(seg) - {"start", *inputs})
        if extra:
            raise ScenarioError(path, f"{where}.{extra[0]}", "unknown field")
        for key in ("start", *inputs):
            if key not in seg:
                raise ScenarioError(path, f"{where}.{key}", "missing")
        start = _number(path, f"{where}.start", seg["start"])
        if i == 0 and start != 0:
            raise ScenarioError(path, f"{where}.start", f"the first segment must start at 0, got {start}")
        if i > 0 and start <= segments[-1].start:
            raise ScenarioError(path, f"{where}.start", "segments must start in increasing order")
        if start >= duration:
            raise ScenarioError(path, f"{where}.start", f"starts at or after the end ({duration} s)")
        segments.append(Segment(start, tuple(_input(path, f"{where}.{key}", seg[key])
                                             for key in inputs)))
    offset.setflags(write=False)
    vehicle = data.get("vehicle", "")
    if not isinstance(vehicle, str):
        raise ScenarioError(path, "vehicle", "must be a vehicle's name")
    current = _field_table(path, data, "current", Current.from_table)
    timing = _field_table(path, data, "sensor_timing", SensorTiming.from_table)
    return Scenario(data["name"], str(data.get("description", "")), duration, offset,
                    tuple(segments), str(path), inputs, vehicle, current, timing)


def _field_table(path, data: dict, key: str, parse):
    """The scenario's optional ``[key]`` table parsed by ``parse(table, where)``, its problems as
    :class:`ScenarioError`."""
    if key not in data:
        return None
    if not isinstance(data[key], dict):
        raise ScenarioError(path, key, "must be a table")
    try:
        return parse(data[key], str(path))
    except DataFileError as exc:
        raise ScenarioError(exc.path, exc.key, exc.problem) from None


def packaged_scenarios(vehicle=None) -> list[str]:
    """Names of the scenarios shipped with the package.

    Parameters
    ----------
    vehicle : Params, optional
        Only the scenarios for this vehicle: made for it by name, or for any vehicle with its
        inputs.
    """
    folder = resources.files("glider") / "data" / "scenarios"
    names = sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".toml"))
    if vehicle is None:
        return names
    fits = []
    for name in names:
        s = load_scenario(name)
        if s.vehicle == vehicle.name or (not s.vehicle and s.input_names == vehicle.input_names):
            fits.append(name)
    return fits


def load_scenario(name_or_path: str | Path) -> Scenario:
    """A scenario by packaged name (``sawtooth``, ``spiral``, ``arbitrary``) or by file path.

    Parameters
    ----------
    name_or_path : str or Path
        The name or the TOML file.

    Raises
    ------
    ScenarioError
        If the file is invalid (naming the file and field) or no such scenario exists.
    """
    check_path(name_or_path, "scenario")
    path = Path(name_or_path)
    if path.suffix == ".toml" or path.exists():
        return parse_scenario(read_toml(path, ScenarioError), path)
    name = str(name_or_path)
    if name not in packaged_scenarios():
        raise ScenarioError(name, "name", f"no such scenario (packaged: {packaged_scenarios()})")
    relative = f"scenarios/{name}.toml"
    return parse_scenario(packaged_toml(relative), packaged_path(relative))
