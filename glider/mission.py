"""Glider missions: yo dive cycles between waypoints, GPS fixes at the surface, dead reckoning and
the depth-averaged current, the whole mission in the generated rollout.

A mission file (TOML, ``glider/data/missions/*.toml``) gives the waypoints (local metres or
lat/lon with the frame's origin), a capture radius, the yo band, a surfacing rule (every N yos,
every T seconds underwater, at each waypoint), the wait and the fixes at the surface, the aborts
(depth, time), the water's current and how to simulate it. :func:`load_mission` validates it
(:class:`~glider.errors.MissionError` names the file and the key), :func:`prepare_mission` turns
it into the generated loop's inputs, :func:`run_mission` runs it (in chunks of the one generated
loop, for a progress bar) and returns a :class:`MissionResult`: the records, the segments (DAC as
gliders report it against the true time-mean current, the position error just before each fix,
the energy), the waypoints, the fixes, a figure and, through :mod:`glider.netcdf`, a NetCDF file.

The equations (guidance, the surface, the navigation filter, the energy account) are in
``docs/model.md``, section 10, and ``derive/mission.py``.
"""

from __future__ import annotations

import math
import re
import time
from dataclasses import dataclass, field, replace
from datetime import UTC, datetime
from importlib import resources
from pathlib import Path

import numpy as np

from ._checks import beside, check_path, number_problem, optional_instance, safe_name
from ._data import packaged_path, packaged_toml, read_toml
from ._manifest import layout_sizes, loop_variant, vector
from ._native import function
from .control import resolve_gains, resolve_robust_gains, robust_period_problem
from .engines import _split, rollout
from .errors import (
    ArgumentError,
    ArgumentTypeError,
    DataFileError,
    GainError,
    GliderError,
    MissionError,
    UnknownNameError,
)
from .field import Current, resolve_actuators, resolve_current
from .model import MAX_RK4_STEP
from .observer import ObserverGains, SensorModel
from .params import Params, load_params
from .prepare import MEMORY_LIMIT_ENV, first_glide, memory_limit

MAX_WAYPOINTS = 16
"""The most waypoints a mission may have (the generated code's fixed size)."""
MAX_RANGE = 20e3
"""The farthest a mission's start or waypoint may be from the frame's origin (m): the local frame
is a tangent plane (about 0.2 m off the ellipsoid's distances at 20 km)."""
PHASES = {1: "ascent", 2: "descent", 3: "surfacing"}
"""The mission's phases by their OceanGliders (OG1) PHASE number."""
STATUS = {0: "running", 1: "complete", 2: "aborted: depth limit", 3: "aborted: time limit"}
"""What the mission's status number means."""
LAWS = {"robust": "mission_bc_robust", "exact": "mission_bc_exact"}
"""The tracking law a mission flies -> its generated loop."""
WGS84_A, WGS84_F = 6378137.0, 1 / 298.257223563
"""The WGS84 ellipsoid: semi-major axis (m) and flattening."""
TOP_LEVEL = {"name", "description", "vehicle", "platform", "start_time", "frame", "start",
             "waypoints", "capture_radius", "yo", "surfacing", "limits", "current", "run",
             "guidance", "navigation", "metadata"}
SECTION_KEYS = {
    "frame": {"lat", "lon"},
    "yo": {"min_depth", "max_depth"},
    "surfacing": {"every_yos", "every_seconds", "check_dive", "at_waypoints", "gps_wait", "gps_interval",
                  "deploy_wait", "gps_noise", "surface_depth"},
    "limits": {"max_depth", "max_time"},
    "run": {"dt", "law", "actuators", "seed", "record_period", "observer_init_error", "robust"},
    "guidance": {"m0", "rp1", "heading_gain", "rate_gain", "delta_max", "inflexion_lead"},
    "navigation": {"gps_sigma", "velocity_sigma", "heading_sigma", "current_q", "surface_q",
                   "position_sigma", "current_sigma", "surface_prior", "shear_sigma",
                   "prior_current", "prior_current_sigma"},
}
"""The keys each table of a mission file may hold."""
NETCDF_COMPUTED = frozenset({
    "Conventions", "Metadata_Conventions", "format_version", "featureType", "cdm_data_type", "id",
    "source", "platform_type", "processing_level", "standard_name_vocabulary", "date_created",
    "date_issued", "date_modified", "history", "time_coverage_start", "time_coverage_end",
    "time_coverage_duration", "time_coverage_resolution", "geospatial_lat_min", "geospatial_lat_max",
    "geospatial_lon_min", "geospatial_lon_max", "geospatial_vertical_min", "geospatial_vertical_max",
    "geospatial_vertical_positive", "geospatial_vertical_units", "mission", "mission_file", "vehicle",
    "mission_status", "local_frame", "current", "navigation_prior", "energy_total_J", "energy_pump_J",
    "energy_mass_J", "energy_tail_J", "energy_hotel_J"})
"""Global attributes of the mission's NetCDF file that it writes from the run: a mission file's
``[metadata]`` may not set them (it may set any other, and override :data:`NETCDF_DESCRIPTIVE`)."""
NETCDF_DESCRIPTIVE = frozenset({"title", "summary", "institution", "naming_authority", "keywords",
                                "keywords_vocabulary", "references", "comment"})
"""The NetCDF file's descriptive global attributes: defaults a ``[metadata]`` table may replace."""


def local_from_geodetic(lat: float, lon: float, origin: tuple[float, float]) -> tuple[float, float]:
    """(north, east) in metres of a point from the frame's ``origin`` (lat, lon in degrees), with
    the WGS84 meridional and prime-vertical radii at the origin (a tangent plane: within 1 cm over
    a few kilometres).

    Parameters
    ----------
    lat, lon : float
        The point (degrees north, east).
    origin : tuple of float
        The frame's origin (degrees north, east).
    """
    meridional, normal = _radii(origin[0])
    north = math.radians(lat - origin[0]) * meridional
    east = math.radians(_wrap_degrees(lon - origin[1])) * normal * math.cos(math.radians(origin[0]))
    return north, east


def geodetic_from_local(north: np.ndarray, east: np.ndarray,
                        origin: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    """(lat, lon) in degrees of points given in metres north and east of ``origin``: the inverse
    of :func:`local_from_geodetic`.

    Parameters
    ----------
    north, east : array_like
        Metres north and east of the origin.
    origin : tuple of float
        The frame's origin (degrees north, east).
    """
    meridional, normal = _radii(origin[0])
    lat = origin[0] + np.degrees(np.asarray(north, dtype=float) / meridional)
    lon = origin[1] + np.degrees(np.asarray(east, dtype=float)
                                 / (normal * math.cos(math.radians(origin[0]))))
    return lat, (lon + 180.0) % 360.0 - 180.0


def _radii(lat: float) -> tuple[float, float]:
    e2 = WGS84_F * (2 - WGS84_F)
    s = math.sin(math.radians(lat)) ** 2
    return WGS84_A * (1 - e2) / (1 - e2 * s) ** 1.5, WGS84_A / math.sqrt(1 - e2 * s)


def _wrap_degrees(d: float) -> float:
    return (d + 180.0) % 360.0 - 180.0


@dataclass(frozen=True)
class Mission:
    """A validated mission (SI units; the local frame's x is north, y east, z depth).

    Attributes
    ----------
    name, description : str
        As in the file.
    waypoints : tuple of (float, float)
        (north, east) of each waypoint (m), in order.
    start : tuple of float
        The deployment point (north, east; m).
    origin : tuple of float
        The local frame's origin (degrees north, east): lat/lon of the outputs.
    capture_radius : float
        A waypoint is reached within this distance (m).
    min_depth, max_depth : float
        The yo band (m).
    every_yos : int
        Surface after this many yos (0: no such rule).
    every_seconds : float
        Surface after this long underwater (s; 0: no such rule).
    check_dive : float
        The deployment's check dive: the first dive surfaces after this long underwater (s; 0:
        none; else at least ``gps_wait``), so that the first long leg flies on a measured
        depth-averaged current. It never fires if the first dive reaches its waypoint sooner.
    at_waypoints : bool
        Surface at each waypoint (the climb starts within half the radius; the fix confirms the
        capture when the filter's position is inside the radius by two standard deviations).
    gps_wait, gps_interval : float
        Time at the surface and between its GPS fixes (s; the wait is a whole number of intervals).
    deploy_wait : float
        Time at the surface at the deployment, before the first dive (s; a whole number of
        intervals; a file's default: its ``gps_wait``). Its fixes give the surface drift, the first dive's
        current prior (``navigation.surface_prior``).
    gps_noise : float
        A fix's error (m, per axis, Gaussian; the simulated truth).
    surface_depth : float
        A climb to the surface ends when the depth sensor reads less than this (m).
    abort_depth, max_time : float
        The aborts: deeper than this (m), longer than this (s); the glider then surfaces and
        ends the mission.
    current : Current
        The water's velocity.
    dt : float
        Control period (s).
    law : {"robust", "exact"}
        The tracking law.
    actuators : {"ideal", "vehicle"}
        Actuator dynamics of the plant and the copy.
    seed : int
        Seeds the sensor and GPS noise.
    record_period : float
        Time between records (s).
    observer_init_error : float
        The velocity observer starts from ``1 - observer_init_error`` times the true velocity.
    robust : dict
        Overrides of the robust law's settings (``w_d``, the filter's ``tau_angle``,
        ``tau_rate``, ``tau_depth``, ``tau_velocity`` and ``k_bias``, ``smooth``,
        ``depth_scale``, the buoyancy governor's ``m0_shed``, ``m0_restore``, ``m0_floor``,
        the buoyancy band's ``m0_band``, centred on guidance's buoyancy times its learned trim
        (``tau_trim``) and run ahead along its ramp (``m0_lead``); default: the packaged ones).
    guidance : dict
        The copy's dive setting and heading loop (``m0``, ``rp1``, ``heading_gain``,
        ``rate_gain``, ``delta_max``, ``inflexion_lead``).
    navigation : dict
        The navigation filter's noise model and its start (``gps_sigma``, ``velocity_sigma``,
        ``heading_sigma``, ``current_q``, ``surface_q``, ``position_sigma``, ``current_sigma``,
        ``surface_prior`` (0/1), ``shear_sigma``, ``prior_current_sigma``).
    prior_current : (float, float) or None
        A pilot's prior of the depth-averaged current (north, east; m/s: an ADCP cast, the last
        deployment's DAC), with ``navigation["prior_current_sigma"]`` per axis; None: zero with
        ``current_sigma``.
    vehicle : str
        The vehicle it is made for ("" for the default).
    platform : str
        The platform's name (the trajectory's id in the outputs).
    start_time : str
        The deployment's UTC time, ISO 8601 (the outputs' time axis).
    source : str
        The file.
    metadata : dict of str to str
        Global attributes for the NetCDF file (``[metadata]``: a team's ``creator_name``,
        ``project``, ``license``, ``wmo_id``...; not those of :data:`NETCDF_COMPUTED`).
    """

    name: str
    description: str
    waypoints: tuple[tuple[float, float], ...]
    start: tuple[float, float] = (0.0, 0.0)
    origin: tuple[float, float] = (0.0, 0.0)
    capture_radius: float = 20.0
    min_depth: float = 1.0
    max_depth: float = 10.0
    every_yos: int = 0
    every_seconds: float = 0.0
    check_dive: float = 0.0
    at_waypoints: bool = True
    gps_wait: float = 120.0
    gps_interval: float = 10.0
    deploy_wait: float = 120.0
    gps_noise: float = 3.0
    surface_depth: float = 0.5
    abort_depth: float = 15.0
    max_time: float = 3 * 3600.0
    current: Current = field(default_factory=Current)
    dt: float = 0.05
    law: str = "robust"
    actuators: str = "ideal"
    seed: int = 0
    record_period: float = 1.0
    observer_init_error: float = 0.5
    robust: dict = field(default_factory=dict)
    guidance: dict = field(default_factory=dict)
    navigation: dict = field(default_factory=dict)
    prior_current: tuple[float, float] | None = None
    vehicle: str = ""
    platform: str = "glider"
    start_time: str = "2025-06-02T08:00:00Z"
    source: str = "<memory>"
    metadata: dict = field(default_factory=dict)

    @property
    def epoch(self) -> float:
        """The deployment's time in seconds since 1970-01-01T00:00:00Z."""
        return _parse_time(self.start_time).timestamp()

    def array(self) -> np.ndarray:
        """The generated code's ``mission`` vector."""
        g = self.guidance
        values = {"n_waypoints": len(self.waypoints), "capture_radius": self.capture_radius,
                  "min_depth": self.min_depth, "max_depth": self.max_depth,
                  "surface_depth": self.surface_depth, "inflexion_lead": g["inflexion_lead"],
                  "every_yos": self.every_yos, "every_seconds": self.every_seconds,
                  "check_dive": self.check_dive,
                  "at_waypoints": float(self.at_waypoints), "gps_wait": self.gps_wait,
                  "gps_interval": self.gps_interval, "deploy_wait": self.deploy_wait,
                  "abort_depth": self.abort_depth,
                  "max_time": self.max_time, "m0_yo": g["m0"], "rp1_yo": g["rp1"],
                  "heading_gain": g["heading_gain"], "rate_gain": g["rate_gain"],
                  "delta_max": g["delta_max"]}
        for i in range(MAX_WAYPOINTS):
            north, east = self.waypoints[min(i, len(self.waypoints) - 1)]
            values[f"wp_north_{i}"], values[f"wp_east_{i}"] = north, east
        return np.array([float(values[n]) for n in vector("mission")])

    def navigation_array(self) -> np.ndarray:
        """The generated code's ``nav_settings`` vector."""
        return np.array([float(self.navigation[n]) for n in vector("nav_settings")])


def _parse_time(text: str | datetime) -> datetime:
    """An ISO 8601 time (a TOML datetime too), in UTC (a time without a zone is read as UTC)."""
    value = text if isinstance(text, datetime) else datetime.fromisoformat(text.replace("Z", "+00:00"))
    return (value if value.tzinfo else value.replace(tzinfo=UTC)).astimezone(UTC)


def _defaults(section: str) -> dict[str, float]:
    table = packaged_toml("controllers.toml")[section]
    return {k: float(v["value"]) for k, v in table.items()}


class _Reader:
    """Typed access to a mission file's tables, every problem a :class:`MissionError`."""

    def __init__(self, path: Path | str) -> None:
        self.path = path

    def fail(self, key: str, problem: str):
        raise MissionError(self.path, key, problem)

    def table(self, data: dict, key: str, required: bool = False) -> dict:
        if key not in data:
            if required:
                self.fail(key, "table is missing")
            return {}
        value = data[key]
        if not isinstance(value, dict):
            self.fail(key, "must be a table")
        allowed = SECTION_KEYS.get(key)
        if allowed is not None:
            for name in value:
                if name not in allowed:
                    self.fail(f"{key}.{name}", f"unknown key (allowed: {sorted(allowed)})")
        return value

    def number(self, table: dict, key: str, where: str, default=None, positive: bool = False,
               non_negative: bool = False) -> float:
        if key not in table:
            if default is None:
                self.fail(where, "missing")
            return float(default)
        value = table[key]
        problem = number_problem(value, positive, non_negative)
        if problem:
            self.fail(where, problem)
        return float(value)

    def point(self, entry: object, where: str, origin: tuple[float, float] | None,
              has_frame: bool) -> tuple[float, float]:
        if not isinstance(entry, dict):
            self.fail(where, "must be a table { north, east } (m) or { lat, lon } (degrees)")
        keys = set(entry)
        if keys == {"north", "east"}:
            return (self.number(entry, "north", f"{where}.north"),
                    self.number(entry, "east", f"{where}.east"))
        if keys == {"lat", "lon"}:
            if not has_frame:
                self.fail(where, "is given in lat/lon: the file needs a [frame] with the origin's "
                          "lat and lon")
            lat = self.number(entry, "lat", f"{where}.lat")
            lon = self.number(entry, "lon", f"{where}.lon")
            if not -90 <= lat <= 90:
                self.fail(f"{where}.lat", f"must be within [-90, 90], got {lat}")
            if not -180 <= lon <= 360:
                self.fail(f"{where}.lon", f"must be within [-180, 360], got {lon}")
            return local_from_geodetic(lat, lon, origin)
        self.fail(where, f"needs either north and east (m) or lat and lon (degrees), got "
                  f"{sorted(keys)}")


def parse_mission(data: dict, path: Path | str = "<memory>") -> Mission:
    """Validate a parsed mission table into a :class:`Mission`.

    Parameters
    ----------
    data : dict
        The mission as parsed from TOML.
    path : str or Path
        The file, named in error messages.

    Raises
    ------
    MissionError
        On a missing or unknown key, a value of the wrong type or out of range, or settings that
        contradict each other (a yo band outside the depth limit, a GPS wait that is not a whole
        number of fix intervals...); the message names the file and the key.
    """
    r = _Reader(path)
    for key in data:
        if key not in TOP_LEVEL:
            r.fail(key, f"unknown key (allowed: {sorted(TOP_LEVEL)})")
    if not isinstance(data.get("name"), str) or not data["name"]:
        r.fail("name", "must be a non-empty string")
    try:
        safe_name(data["name"], "mission name")
    except ArgumentError as exc:
        r.fail("name", str(exc))
    for key in ("description", "vehicle", "platform", "start_time"):
        if key in data and not isinstance(data[key], str) and not (
                key == "start_time" and isinstance(data[key], datetime)):
            r.fail(key, "must be a string")
    vehicle_name = beside(str(path), data.get("vehicle", ""))     # a file: from the mission's folder
    if vehicle_name:
        try:
            vehicle = load_params(vehicle_name)
        except (DataFileError, ArgumentError) as exc:
            r.fail("vehicle", str(exc))
        if vehicle.configuration != "paper":
            r.fail("vehicle", f"missions fly the paper configuration's loops; vehicle {vehicle.name} "
                   f"is {vehicle.configuration}")
        if vehicle.energy is None:
            r.fail("vehicle", f"vehicle {vehicle.name} has no [energy] table, which a mission's "
                   "energy account needs")
    start_time = data.get("start_time", Mission.start_time)
    if isinstance(start_time, datetime):       # an unquoted TOML datetime: as its quoted text
        if start_time.tzinfo is None:
            r.fail("start_time", f"must name its zone (Z for UTC), got {start_time.isoformat()}")
        start_time = start_time.astimezone(UTC).isoformat().replace("+00:00", "Z")
    try:
        year = _parse_time(start_time).year
    except ValueError:
        r.fail("start_time", f"must be an ISO 8601 UTC time such as 2025-06-02T08:00:00Z, got "
               f"{start_time!r}")
    if not 1970 <= year <= 2200:
        r.fail("start_time", f"must be within the years 1970-2200 (the file's times are seconds "
               f"since 1970), got {start_time!r}")
    platform = data.get("platform", data["name"])
    try:
        safe_name(platform, "platform")
    except ArgumentError as exc:
        r.fail("platform", str(exc))

    frame = r.table(data, "frame")
    has_frame = bool(frame)
    origin = (0.0, 0.0)
    if has_frame:
        origin = (r.number(frame, "lat", "frame.lat"), r.number(frame, "lon", "frame.lon"))
        if not -89 <= origin[0] <= 89:
            r.fail("frame.lat", f"must be within [-89, 89], got {origin[0]}")
        if not -180 <= origin[1] <= 360:
            r.fail("frame.lon", f"must be within [-180, 360], got {origin[1]}")
    start = (0.0, 0.0)
    if "start" in data:
        start = r.point(data["start"], "start", origin, has_frame)
    raw = data.get("waypoints")
    if not isinstance(raw, list) or not raw:
        r.fail("waypoints", "must be a non-empty list of [[waypoints]] tables")
    if len(raw) > MAX_WAYPOINTS:                     # before reading a long list
        _cross_check_count(len(raw), r)
    waypoints = tuple(r.point(w, f"waypoints[{i}]", origin, has_frame) for i, w in enumerate(raw))
    capture = r.number(data, "capture_radius", "capture_radius", default=20.0, positive=True)

    yo = r.table(data, "yo", required=True)
    min_depth = r.number(yo, "min_depth", "yo.min_depth", positive=True)
    max_depth = r.number(yo, "max_depth", "yo.max_depth", positive=True)

    surf = r.table(data, "surfacing", required=True)
    every_yos = surf.get("every_yos", 0)
    if isinstance(every_yos, bool) or not isinstance(every_yos, int) or every_yos < 0:
        r.fail("surfacing.every_yos", f"must be a whole number >= 0, got {every_yos!r}")
    every_seconds = r.number(surf, "every_seconds", "surfacing.every_seconds", default=0.0,
                             non_negative=True)
    check_dive = r.number(surf, "check_dive", "surfacing.check_dive", default=0.0, non_negative=True)
    at_waypoints = surf.get("at_waypoints", False)
    if not isinstance(at_waypoints, bool):
        r.fail("surfacing.at_waypoints", f"must be true or false, got {at_waypoints!r}")
    gps_wait = r.number(surf, "gps_wait", "surfacing.gps_wait", default=120.0, positive=True)
    gps_interval = r.number(surf, "gps_interval", "surfacing.gps_interval", default=10.0,
                            positive=True)
    deploy_wait = r.number(surf, "deploy_wait", "surfacing.deploy_wait", default=gps_wait,
                           positive=True)
    gps_noise = r.number(surf, "gps_noise", "surfacing.gps_noise", default=3.0, non_negative=True)
    surface_depth = r.number(surf, "surface_depth", "surfacing.surface_depth", default=0.5,
                             positive=True)

    limits = r.table(data, "limits", required=True)
    abort_depth = r.number(limits, "max_depth", "limits.max_depth", positive=True)
    max_time = r.number(limits, "max_time", "limits.max_time", positive=True)

    current = Current()
    if "current" in data:
        if not isinstance(data["current"], dict):
            r.fail("current", "must be a table")
        try:
            current = Current.from_table(data["current"], str(path))
        except DataFileError as exc:
            raise MissionError(exc.path, exc.key, exc.problem) from None

    run = r.table(data, "run")
    dt = r.number(run, "dt", "run.dt", default=0.05, positive=True)
    law = run.get("law", "robust")
    actuators = run.get("actuators", "ideal")
    seed = run.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        r.fail("run.seed", f"must be a whole number >= 0, got {seed!r}")
    record_period = r.number(run, "record_period", "run.record_period", default=1.0, positive=True)
    init_error = r.number(run, "observer_init_error", "run.observer_init_error", default=0.5)
    robust = run.get("robust", {})
    if not isinstance(robust, dict):
        r.fail("run.robust", "must be a table of the robust law's settings")
    for key in robust:
        if key not in vector("robust_gains"):
            r.fail(f"run.robust.{key}", f"unknown setting (allowed: {list(vector('robust_gains'))})")
    robust = {key: r.number(robust, key, f"run.robust.{key}", non_negative=True) for key in robust}

    guidance = _defaults("guidance")
    table = r.table(data, "guidance")
    for key in table:
        guidance[key] = r.number(table, key, f"guidance.{key}",
                                 non_negative=key not in ("m0", "rp1"))
    navigation = _defaults("navigation")
    navigation["gps_sigma"] = gps_noise if gps_noise > 0 else 0.1
    table = r.table(data, "navigation")
    prior_current = None
    for key in table:
        if key == "prior_current":
            value = table[key]
            if (not isinstance(value, list) or len(value) != 2
                    or any(isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v)
                           for v in value)):
                r.fail("navigation.prior_current", f"must be [north, east] (m/s), got {value!r}")
            prior_current = (float(value[0]), float(value[1]))
        elif key == "surface_prior":
            if not isinstance(table[key], bool):
                r.fail("navigation.surface_prior", f"must be true or false, got {table[key]!r}")
            navigation[key] = float(table[key])
        else:
            navigation[key] = r.number(table, key, f"navigation.{key}",
                                       non_negative=key == "shear_sigma",
                                       positive=key != "shear_sigma")
    metadata = r.table(data, "metadata")
    m = Mission(
        name=data["name"], description=data.get("description", ""), waypoints=waypoints,
        start=start, origin=origin, capture_radius=capture, min_depth=min_depth,
        max_depth=max_depth, every_yos=every_yos, every_seconds=every_seconds,
        check_dive=check_dive, at_waypoints=at_waypoints, gps_wait=gps_wait, gps_interval=gps_interval,
        deploy_wait=deploy_wait,
        gps_noise=gps_noise, surface_depth=surface_depth, abort_depth=abort_depth,
        max_time=max_time, current=current, dt=dt, law=law, actuators=actuators, seed=seed,
        record_period=record_period, observer_init_error=init_error, robust=robust,
        guidance=guidance, prior_current=prior_current,
        navigation=navigation, vehicle=vehicle_name, platform=platform,
        start_time=start_time, source=str(path), metadata=dict(metadata))
    _cross_check(m, r)
    return m


FILE_KEYS = {
    "capture_radius": "capture_radius", "min_depth": "yo.min_depth", "max_depth": "yo.max_depth",
    "every_yos": "surfacing.every_yos", "every_seconds": "surfacing.every_seconds",
    "check_dive": "surfacing.check_dive", "gps_wait": "surfacing.gps_wait",
    "gps_interval": "surfacing.gps_interval", "deploy_wait": "surfacing.deploy_wait",
    "gps_noise": "surfacing.gps_noise", "surface_depth": "surfacing.surface_depth",
    "abort_depth": "limits.max_depth", "max_time": "limits.max_time", "dt": "run.dt",
    "seed": "run.seed", "record_period": "run.record_period",
    "observer_init_error": "run.observer_init_error"}
"""A :class:`Mission`'s numeric fields and the keys of a mission file that give them."""


def check_mission(mission: object) -> Mission:
    """``mission`` if it is a :class:`Mission` whose settings hold together, as a file's must
    (:func:`parse_mission`), else :class:`MissionError` naming the key (of ``mission.source``): a
    Mission made or changed in Python (``dataclasses.replace``, :func:`with_rules`) is checked as
    a file is before it is flown. 17 waypoints had flown the 17th to (0, 0), the generated loop
    having 16 slots.

    Parameters
    ----------
    mission : object
        What the caller gave.
    """
    if not isinstance(mission, Mission):
        raise ArgumentTypeError(f"mission must be a glider.mission.Mission, a packaged name or a file, "
                                f"got {type(mission).__name__}")
    r = _Reader(mission.source)
    for field_name, key in FILE_KEYS.items():
        value = getattr(mission, field_name)
        if field_name in ("every_yos", "seed"):
            if isinstance(value, bool) or not isinstance(value, int) or value < 0:
                r.fail(key, f"must be a whole number >= 0, got {value!r}")
        elif isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            r.fail(key, f"must be a finite number, got {value!r}")
    points = (mission.start, *mission.waypoints) if isinstance(mission.waypoints, tuple) else ()
    for point in points:
        if (not isinstance(point, tuple) or len(point) != 2
                or not all(isinstance(v, (int, float)) and math.isfinite(v) for v in point)):
            r.fail("waypoints", f"every point (and the start) must be a (north, east) pair of finite "
                   f"numbers (m), got {point!r}")
    if not isinstance(mission.current, Current):
        r.fail("current", f"must be a glider.field.Current, got {type(mission.current).__name__}")
    if not isinstance(mission.metadata, dict):
        r.fail("metadata", f"must be a mapping of attribute to text, got {type(mission.metadata).__name__}")
    _cross_check(mission, r)
    return mission


MAX_PRIOR_CURRENT = 2.0


def prior_current_problem(value: tuple[float, float] | None) -> str | None:
    """Why a prior current (north, east; m/s) is out of bounds, or None (None: no prior).

    Parameters
    ----------
    value : (float, float) or None
        The prior.
    """
    if value is not None and any(abs(v) > MAX_PRIOR_CURRENT for v in value):
        return (f"must be within +-{MAX_PRIOR_CURRENT:g} m/s per axis (a glider flies at 0.2-0.5 "
                f"m/s), got {list(value)!r}")
    return None
"""The largest prior current a mission accepts (m/s per axis): a glider flies at 0.2-0.5 m/s."""


def _cross_check_count(n: int, r: _Reader) -> None:
    r.fail("waypoints", f"has {n} waypoints; at most {MAX_WAYPOINTS} (the generated loop's slots)")


def _cross_check(m: Mission, r: _Reader) -> None:
    """The settings of a mission that must hold together; :class:`MissionError` naming the key."""
    if not isinstance(m.waypoints, tuple) or not m.waypoints:
        r.fail("waypoints", "must be a non-empty list of [[waypoints]] tables")
    if len(m.waypoints) > MAX_WAYPOINTS:
        _cross_check_count(len(m.waypoints), r)
    for where, point in (("start", m.start), *((f"waypoints[{k}]", w) for k, w in enumerate(m.waypoints))):
        if math.hypot(*point) > MAX_RANGE:
            r.fail(where, f"is {math.hypot(*point) / 1e3:.1f} km from the frame's origin; at most "
                   f"{MAX_RANGE / 1e3:g} km (the local frame is a tangent plane)")
    for k in range(1, len(m.waypoints)):
        leg = math.dist(m.waypoints[k - 1], m.waypoints[k])
        if leg <= 2 * m.capture_radius:        # a point within the radius of both: one capture,
            r.fail(f"waypoints[{k}]", f"is {leg:.1f} m from waypoints[{k - 1}], not more than twice "
                   f"the capture radius ({m.capture_radius:g} m): capturing one could capture the "
                   "other in the same period")
    if m.max_depth <= m.min_depth + 1.0:
        r.fail("yo.max_depth", f"must be more than 1 m below yo.min_depth ({m.min_depth} m), got "
               f"{m.max_depth}")
    if not (m.every_yos or m.every_seconds or m.at_waypoints):
        r.fail("surfacing", "needs a surfacing rule: every_yos, every_seconds or at_waypoints")
    if 0 < m.every_seconds < m.gps_wait:
        r.fail("surfacing.every_seconds", f"must be 0 (none) or at least surfacing.gps_wait "
               f"({m.gps_wait:g} s): a shorter segment measures less than the wait's own fix noise, "
               f"got {m.every_seconds:g}")
    if 0 < m.check_dive < m.gps_wait:
        r.fail("surfacing.check_dive", f"must be 0 (none) or at least surfacing.gps_wait "
               f"({m.gps_wait:g} s): a shorter dive measures less than the wait's own fix noise, "
               f"got {m.check_dive:g}")
    for key, wait in (("gps_wait", m.gps_wait), ("deploy_wait", m.deploy_wait)):
        if abs(wait / m.gps_interval - round(wait / m.gps_interval)) > 1e-9:
            r.fail(f"surfacing.{key}", f"must be a whole number of gps_interval ({m.gps_interval:g} s), "
                   f"got {wait:g} s")
    if m.surface_depth >= m.min_depth:
        r.fail("surfacing.surface_depth", f"must be shallower than yo.min_depth ({m.min_depth} m), got "
               f"{m.surface_depth}")
    if m.abort_depth <= m.max_depth + 0.5:
        r.fail("limits.max_depth", f"must be more than 0.5 m below yo.max_depth ({m.max_depth} m), "
               f"got {m.abort_depth}")
    if not m.max_time > 0:
        r.fail("limits.max_time", f"must be positive, got {m.max_time}")
    if m.deploy_wait >= m.max_time:
        r.fail("surfacing.deploy_wait", f"must be shorter than limits.max_time ({m.max_time:g} s), got "
               f"{m.deploy_wait:g} s")
    if m.dt > MAX_RK4_STEP:
        r.fail("run.dt", f"must be at most {MAX_RK4_STEP:g} s (the plant's fastest mode is about 14 1/s "
               f"at full buoyancy and movable mass: one RK4 step is stable to {MAX_RK4_STEP:g} s), "
               f"got {m.dt}")
    if m.dt < 1e-3:
        r.fail("run.dt", f"must be at least 0.001 s (a two-hour mission at 1 kHz takes minutes), got {m.dt}")
    if not isinstance(m.law, str) or m.law not in LAWS:
        r.fail("run.law", f"must be one of {sorted(LAWS)}, got {m.law!r}")
    if not isinstance(m.actuators, str) or m.actuators not in ("ideal", "vehicle"):
        r.fail("run.actuators", f"must be 'ideal' or 'vehicle', got {m.actuators!r}")
    if m.record_period < m.dt:
        r.fail("run.record_period", f"must be at least run.dt ({m.dt:g} s), got {m.record_period:g}")
    if m.gps_interval < m.dt:
        r.fail("surfacing.gps_interval", f"must be at least run.dt ({m.dt:g} s), got {m.gps_interval:g}")
    if abs(m.record_period / m.dt - round(m.record_period / m.dt)) > 1e-9:
        r.fail("run.record_period", f"must be a whole number of run.dt ({m.dt:g} s), got "
               f"{m.record_period:g}")
    if m.record_period > m.gps_interval / 2:
        r.fail("run.record_period", f"must not exceed half of surfacing.gps_interval "
               f"({m.gps_interval:g} s), or fixes would be lost between records")
    if abs(m.gps_interval / m.dt - round(m.gps_interval / m.dt)) > 1e-9:
        r.fail("surfacing.gps_interval", f"must be a whole number of run.dt ({m.dt:g} s)")
    if not -1 <= m.observer_init_error <= 1:      # the observer starts from (1 - e) times the velocity
        r.fail("run.observer_init_error", f"must be within [-1, 1] (a fraction of the velocity), "
               f"got {m.observer_init_error:g}")
    if m.law == "robust":
        try:
            problem = robust_period_problem(m.dt, resolve_robust_gains(m.robust or None))
        except GainError as exc:
            r.fail("run.robust", str(exc))
        if problem:
            r.fail("run.dt", problem)
    if m.guidance["m0"] <= 0 or m.guidance["rp1"] <= 0:
        r.fail("guidance", "m0 and rp1 are a dive's setting: both must be positive (a climb uses "
               "their opposites)")
    for key, value in m.metadata.items():
        if not isinstance(key, str) or not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", key):
            r.fail(f"metadata.{key}", "is not a NetCDF attribute name (a letter, then letters, digits "
                   "or underscores)")
        if key in NETCDF_COMPUTED:
            r.fail(f"metadata.{key}", "is written from the run and cannot be set")
        if not isinstance(value, str) or not value.strip():
            r.fail(f"metadata.{key}", f"must be a non-empty string (global attributes are strings), "
                   f"got {value!r}")
    problem = prior_current_problem(m.prior_current)
    if problem:
        r.fail("navigation.prior_current", problem)


def packaged_missions() -> list[str]:
    """Names of the missions shipped with the package (``glider/data/missions``)."""
    folder = resources.files("glider") / "data" / "missions"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".toml"))


def load_mission(name_or_path: str | Path) -> Mission:
    """A mission by packaged name (``lake-survey``, ``lake-survey-shear``) or from a TOML file.

    Parameters
    ----------
    name_or_path : str or Path
        The name or the file.

    Raises
    ------
    MissionError
        If the file is missing, unreadable or invalid (naming the file and the key), or no
        packaged mission has that name.
    """
    check_path(name_or_path, "mission")
    path = Path(name_or_path)
    if path.suffix == ".toml" or path.exists():
        return parse_mission(read_toml(path, MissionError), path)
    name = str(name_or_path)
    if name not in packaged_missions():
        raise MissionError(name, "name", f"no such mission (packaged: {packaged_missions()}; or give "
                           "a .toml file)")
    relative = f"missions/{name}.toml"
    return parse_mission(packaged_toml(relative), packaged_path(relative))


@dataclass(frozen=True)
class MissionSetup:
    """A mission, prepared for the generated loop.

    Attributes
    ----------
    mission : Mission
        The mission.
    params : Params
        The vehicle.
    variant : str
        The generated loop (``mission_bc_robust``, ``mission_bc_exact``).
    steps : int
        The most periods it may run (the time limit, then time to surface and wait).
    every : int
        Periods per record.
    arguments : dict
        The loop's constant vectors by name.
    initial : ndarray
        The loop's state at t = 0.
    sigma : ndarray (11,)
        The noise's standard deviation per channel (measurement, then the fix's north, east).
    sensors : SensorModel
        The sensor model (its biases are added to the noise).
    """

    mission: Mission
    params: Params
    variant: str
    steps: int
    every: int
    arguments: dict
    initial: np.ndarray
    sigma: np.ndarray
    sensors: SensorModel

    def noise(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """The next ``n`` periods of noise from ``rng`` (drawn in order, so chunked draws give the
        same values as one).

        Parameters
        ----------
        rng : numpy.random.Generator
            The mission's generator.
        n : int
            Periods.
        """
        out = rng.standard_normal((n, self.sigma.size))
        out *= self.sigma
        out[:, :9] += self.sensors.bias
        return out


def prepare_mission(mission: Mission | str | Path, params: Params | None = None,
                    sensors: SensorModel | None = None, current: Current | None = None,
                    observer_gains: ObserverGains | None = None) -> MissionSetup:
    """Everything the generated mission loop needs, validated.

    Parameters
    ----------
    mission : Mission, str or Path
        The mission, a packaged name or a file.
    params : Params, optional
        The vehicle (default: the mission's, else the packaged stand-in). It must be of the
        paper's configuration and have an ``[energy]`` table.
    sensors : SensorModel, optional
        Sensor noise (default: the packaged levels; the seed is the mission's).
    current : Current, optional
        Overrides the mission's current.
    observer_gains : ObserverGains, optional
        The velocity observer's gains (default: packaged; dead reckoning is switched on).
    """
    m = check_mission(mission) if isinstance(mission, Mission) else load_mission(mission)
    if current is not None:                     # as simulate takes it: a Current, (n, e, d), a table
        m = replace(m, current=resolve_current(current))
    optional_instance(params, Params, "params", "glider.Params")
    optional_instance(sensors, SensorModel, "sensors", "a glider.observer.SensorModel")
    p = params or load_params(m.vehicle or None)
    if p.configuration != "paper":
        raise ArgumentError(f"missions fly the paper configuration's loops; vehicle {p.name} is "
                            f"{p.configuration}")
    if p.energy is None:
        raise ArgumentError(f"vehicle {p.name} has no [energy] table, which a mission's energy "
                            "account needs (see glider/data/vehicles/default.toml)")
    sensors = sensors or SensorModel.default(seed=m.seed)
    variant = LAWS[m.law]
    dt = m.dt
    acts = resolve_actuators(m.actuators, p)
    timing = sensors.timing
    obs_gains = replace((observer_gains or ObserverGains.default()).validate(), dead_reckoning=True)
    arguments = {
        "p_plant": p.array(), "p": p.array(), "gains": resolve_gains(None).array(),
        "pid_gains": np.zeros(len(vector("pid_gains"))), "obs_gains": obs_gains.array(),
        "robust_gains": resolve_robust_gains(m.robust or None).array(),
        "current": m.current.array(),
        "actuators": acts.array(dt), "copy_actuators": acts.array(dt),
        "sensor_timing": timing.array(dt), "mission": m.array(),
        "navigation": m.navigation_array(),
        "energy": np.array([v for _, v in p.energy], dtype=np.float64),
    }
    meta = loop_variant(variant)
    arguments = {name: arguments[name] for name, _ in meta["constants"]}
    every = int(round(m.record_period / dt))
    glide = _deployment_glide(m, p)
    sink = float((_rotation(*glide[3:6]) @ glide[6:9])[2])    # the copy's dive sink rate (m/s)
    #    the periods beyond max_time: the deployment's wait, and a climb from the depth limit at
    #    half the dive's vertical speed (the time limit comes underwater) and the last wait
    allowance = m.deploy_wait + m.gps_wait + max(900.0, 2 * m.abort_depth / max(abs(sink), 1e-3))
    steps = int(math.ceil((m.max_time + allowance) / dt))
    sigma = np.concatenate([sensors.sigma, [m.gps_noise, m.gps_noise]])
    need, limit = 8 * (-(-steps // every) * meta["n_out"] + steps // 100 * sigma.size), memory_limit()
    if need > limit:                   # the records, and a chunk of noise (run_mission's 100)
        raise MissionError(m.source, "limits.max_time",
                           f"a {m.max_time:g} s mission at run.dt = {dt:g} s needs "
                           f"{need / 2**30:.1f} GiB, more than the {limit / 2**30:.1f} GiB allowed: "
                           f"shorten it, raise run.record_period, or raise {MEMORY_LIMIT_ENV}")
    initial = _initial_state(m, p, meta, sensors, sigma, glide)
    return MissionSetup(m, p, variant, steps, every, arguments, initial, sigma, sensors)


def _deployment_glide(m: Mission, p: Params) -> np.ndarray:
    """The steady dive glide of the guidance's inputs (:func:`glider.prepare.first_glide`)."""
    u0 = np.array([m.guidance["m0"], m.guidance["rp1"], 0.0])
    return np.array(first_glide(p, u0, m.source, "guidance", MissionError,
                                "the vehicle deploys in the steady dive glide of guidance.m0 and "
                                "guidance.rp1", "steady dive glide at guidance.m0 and guidance.rp1"))


def _initial_state(m: Mission, p: Params, meta: dict, sensors: SensorModel,
                   sigma: np.ndarray, glide: np.ndarray) -> np.ndarray:
    """The loop's state at deployment: the copy and the vehicle in the steady dive glide through
    the water at the surface depth, heading for the first waypoint, at the surface (waiting for
    fixes). The vehicle's body velocity is over ground (the plant's form), so it is the glide's
    plus the water's; the observer starts from ``1 - observer_init_error`` times the glide's
    through-water velocity, which is what it estimates."""
    u0 = np.array([m.guidance["m0"], m.guidance["rp1"], 0.0])
    copy = glide.copy()
    copy[0], copy[1], copy[2] = m.start[0], m.start[1], m.surface_depth
    first = m.waypoints[0]
    copy[5] = math.atan2(first[1] - m.start[1], first[0] - m.start[0])
    water = function("glider_water", current=m.current).evaluate(depth=m.surface_depth, t=0.0)["water"]
    x0 = copy.copy()
    x0[6:9] = copy[6:9] + _rotation(copy[3], copy[4], copy[5]).T @ water
    z_hat = np.concatenate([x0[0:3], (1 - m.observer_init_error) * copy[6:9]])
    noise0 = np.zeros(9)
    y0 = function("glider_measure").evaluate(x=x0, noise=noise0)["y"]
    nav = m.navigation
    mean = np.array([m.start[0], m.start[1], 0, 0, 0, 0], dtype=float)
    variances = np.array([nav["position_sigma"] ** 2] * 2 + [nav["current_sigma"] ** 2] * 4)
    if m.prior_current is not None:
        mean[2:4] = m.prior_current
        variances[2:4] = nav["prior_current_sigma"] ** 2
    cov = np.diag(variances)
    upper = [cov[i, j] for i in range(6) for j in range(i, 6)]
    mission_state = dict.fromkeys(vector("mission_state"), 0.0)
    mission_state.update(phase=3.0, dive_north=m.start[0], dive_east=m.start[1],
                         surface_distance=math.hypot(first[0] - m.start[0], first[1] - m.start[1]))
    blocks = {"x": x0, "actuator": u0, "x_copy": copy, "copy_actuator": u0,
              "robust_state": np.zeros(len(vector("robust_state"))), "observer_state": z_hat,
              "sensor_buffer": np.repeat(y0, len(vector("sensor_buffer")) // y0.size),
              "clock": np.zeros(1), "nav_state": np.concatenate([mean, upper]),
              "mission_state": np.array([mission_state[n] for n in vector("mission_state")])}
    return np.concatenate([blocks[name] for name, _ in meta["state_layout"]])


def _rotation(phi: float, theta: float, psi: float) -> np.ndarray:
    """``Rz(psi) Ry(theta) Rx(phi)``: body to inertial."""
    cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta),
                              math.cos(psi), math.sin(psi))
    return np.array([[cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf],
                     [sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf],
                     [-st, ct * sf, ct * cf]])


@dataclass
class MissionResult:
    """A mission as flown: its records and what a glider team reads from them (SI units).

    Attributes
    ----------
    mission : Mission
        The mission.
    params : Params
        The vehicle.
    t : ndarray (N,)
        Time since deployment of each record (s).
    blocks : dict of str to ndarray
        The records by block (the manifest's mission record: ``x`` the true state, ``x_hat`` what
        the law saw, ``x_copy`` the virtual copy, ``u`` the applied input, ``water`` the current at
        the vehicle, ``nav`` the navigation filter, ``mission`` the mission's state...).
    kinds : dict of str to str
        The named vector each block holds.
    final : dict of str to ndarray
        The loop's state blocks after the last period.
    steps : int
        Periods flown.
    reason : int
        Why the loop stopped (5: the mission ended; 0: it ran out of periods; 1-4: non-finite).
    seconds : float
        Wall-clock time of the run (s).
    setup : MissionSetup
        How it was prepared.
    """

    mission: Mission
    params: Params
    t: np.ndarray
    blocks: dict
    kinds: dict
    final: dict
    steps: int
    reason: int
    seconds: float
    setup: MissionSetup

    def signal(self, block: str, name: str) -> np.ndarray:
        """One column of a record block by its name (e.g. ``("mission", "phase")``).

        Parameters
        ----------
        block : str
            The record block.
        name : str
            The column.
        """
        if not isinstance(block, str) or block not in self.kinds:
            raise UnknownNameError(f"no record block {block!r} (have: {sorted(self.kinds)})")
        names = vector(self.kinds[block])
        if name not in names:
            raise UnknownNameError(f"block {block!r} has no column {name!r} (columns: {list(names)})")
        return self.blocks[block][:, names.index(name)]

    def __getitem__(self, key: str) -> np.ndarray:
        """``result["mission.phase"]``: :meth:`signal` by a dotted name."""
        if not isinstance(key, str):
            raise ArgumentTypeError(f"a mission result is indexed by a 'block.column' name, got "
                                    f"{type(key).__name__} {key!r}")
        block, _, name = key.partition(".")
        return self.signal(block, name)

    def last(self, name: str) -> float:
        """The mission state's ``name`` after the last period.

        Parameters
        ----------
        name : str
            A name of the ``mission_state`` vector.
        """
        names = vector("mission_state")
        if name not in names:
            raise UnknownNameError(f"the mission state has no {name!r} (names: {list(names)})")
        return float(self.final["mission_state"][names.index(name)])

    @property
    def status(self) -> str:
        """``complete`` (every waypoint reached: its true distance at the capture within the
        radius), ``complete, waypoint(s) ... missed`` (the plan flown, some captured on an
        estimate that was not true), ``aborted: ...``, ``unfinished: ...`` (the run's periods
        ran out before the vehicle was back at the surface) or ``diverged: ...``."""
        if self.reason in (1, 2, 3, 4):
            from .engines import REASONS

            return f"diverged: {REASONS[self.reason]} at t = {self.steps * self.mission.dt:.1f} s"
        state = STATUS[int(self.last("status"))]
        if self.reason == 0:                     # not ended by the mission (reason 5): out of periods
            return (f"unfinished: out of periods at t = {self.duration:.1f} s, the vehicle not back at "
                    f"the surface (mission status: {state})")
        missed = [str(w["waypoint"]) for w in self.waypoints if not w["reached"]]
        if state == "complete" and missed:
            return f"complete, waypoint{'s' if len(missed) > 1 else ''} {', '.join(missed)} missed"
        return state

    @property
    def duration(self) -> float:
        """The mission's length (s)."""
        return self.steps * self.mission.dt

    @property
    def events(self) -> tuple[np.ndarray, np.ndarray]:
        """The mission state's records with the state after the last period appended (the last
        period, which ends the mission, is not always a recorded one): ``(t, rows)``."""
        rows = np.vstack([self.blocks["mission"], self.final["mission_state"][None, :]])
        return np.append(self.t, self.duration), rows

    def _column(self, name: str) -> np.ndarray:
        return self.events[1][:, vector("mission_state").index(name)]

    def _first_rows(self, counter: str) -> list[int]:
        """Index (into :attr:`events`) of the first row at which the mission counter ``counter``
        takes each new value (row 0 too where it has one already: counted in the first period;
        every counter starts at 0)."""
        values = self._column(counter)
        steps = np.diff(np.concatenate([[0.0], values]))
        if np.any(steps > 1):
            raise GliderError(
                f"the mission's {counter} counter rose by {int(steps.max())} between two records "
                f"(run.record_period = {self.mission.record_period:g} s): the records lost an "
                f"event; set a shorter record_period")
        return [int(i) for i in np.flatnonzero(steps > 0)]

    @property
    def fixes(self) -> dict[str, np.ndarray]:
        """Every GPS fix: ``t`` (s), ``north``, ``east`` (m), and the vehicle's true position then."""
        rows = self._first_rows("fixes")          # the deployment's first fix is at t = 0
        t_fix = self._column("t_fix")[rows]
        return {"t": t_fix, "north": self._column("gps_north")[rows],
                "east": self._column("gps_east")[rows],
                "true_north": np.interp(t_fix, self.t, self["x.x"]),
                "true_east": np.interp(t_fix, self.t, self["x.y"])}

    @property
    def energy(self) -> dict[str, float]:
        """The mission's energy by consumer (J): ``pump``, ``mass``, ``tail``, ``hotel``, ``total``."""
        out = {k: self.last(f"energy_{k}") for k in ("pump", "mass", "tail", "hotel")}
        out["total"] = sum(out.values())
        return out

    def _energy_at(self, t: float) -> dict[str, float]:
        times, rows = self.events          # the state after the last period too: the last
        names = vector("mission_state")    # segment's energy to the mission's end, not its last record
        return {k: float(np.interp(t, times, rows[:, names.index(f"energy_{k}")]))
                for k in ("pump", "mass", "tail", "hotel")}

    @property
    def segments(self) -> list[dict]:
        """One row per underwater segment (dive to surfacing), as reported at its first fix:
        ``dive``, ``surface`` (s), ``duration`` (s underwater), ``distance`` (m, the true path over
        ground), the reported DAC ``dac_north``, ``dac_east`` and the true time-mean current at the
        vehicle ``true_north``, ``true_east`` (m/s), ``dac_error`` (m/s, the vector difference),
        ``error`` (m: true minus estimated position just before the first fix), ``error_percent``
        (of the distance), ``time_uv`` (s), ``north_uv``, ``east_uv`` (m), the energy by consumer
        ``energy_pump``, ``energy_mass``, ``energy_tail``, ``energy_hotel`` (J, from this dive to
        the next, its surfacing included) and ``energy`` (J, their sum)."""
        names = vector("mission_state")
        events = self.events[1]
        out = []
        for i in self._first_rows("segment"):
            m = dict(zip(names, events[i], strict=True))
            dive = 2 * m["time_uv"] - m["t_surface"]
            error = math.hypot(m["error_north"], m["error_east"])
            out.append({
                "segment": int(m["segment"]), "dive": dive, "surface": m["t_surface"],
                "duration": m["t_surface"] - dive, "distance": m["error_distance"],
                "dac_north": m["dac_north"], "dac_east": m["dac_east"],
                "true_north": m["true_dac_north"], "true_east": m["true_dac_east"],
                "dac_error": math.hypot(m["dac_north"] - m["true_dac_north"],
                                        m["dac_east"] - m["true_dac_east"]),
                "error": error,
                "error_percent": 100 * error / m["error_distance"] if m["error_distance"] > 0
                else math.nan,
                "time_uv": m["time_uv"], "north_uv": m["north_uv"], "east_uv": m["east_uv"]})
        dives = [s["dive"] for s in out] + [self.duration]
        for k, row in enumerate(out):
            start, stop = self._energy_at(dives[k]), self._energy_at(dives[k + 1])
            for key in start:
                row[f"energy_{key}"] = stop[key] - start[key]
            row["energy"] = sum(stop.values()) - sum(start.values())
        return out

    @property
    def waypoints(self) -> list[dict]:
        """One row per waypoint: its position (north, east; m), when it was reached (s; NaN if
        not) and the true distance to it then (m)."""
        t_events = self.events[0]
        reached = {}
        for i in self._first_rows("waypoint"):
            index = int(self._column("waypoint")[i]) - 1
            reached[index] = (t_events[i], self._column("capture_distance")[i])
        out = []
        for k, (north, east) in enumerate(self.mission.waypoints):
            t_reached, distance = reached.get(k, (math.nan, math.nan))
            out.append({"waypoint": k + 1, "north": north, "east": east, "t": float(t_reached),
                        "true_distance": float(distance),
                        "reached": bool(np.isfinite(distance)
                                        and distance <= self.mission.capture_radius)})
        return out

    @property
    def summary(self) -> dict:
        """The mission in numbers: status, duration, waypoints reached, segments, the worst DAC
        error after the first segment, the worst position error before a fix (after the first),
        energy, wall time."""
        segs, wps = self.segments, self.waypoints
        later = segs[1:]
        return {
            "mission": self.mission.name, "status": self.status, "duration_s": self.duration,
            "waypoints_reached": sum(w["reached"] for w in wps), "waypoints": len(wps),
            "segments": len(segs), "fixes": int(self.last("fixes")),
            "max_dac_error_after_first_cm_s": 100 * max((s["dac_error"] for s in later), default=math.nan),
            "max_error_percent_after_first": max((s["error_percent"] for s in later), default=math.nan),
            "first_error_percent": segs[0]["error_percent"] if segs else math.nan,
            "energy_J": self.energy, "wall_time_s": self.seconds,
            "current": {"uniform": list(self.mission.current.uniform),
                        "tide": dict(zip(("amplitude", "period", "phase", "direction"),
                                         self.mission.current.tide, strict=True)),
                        "profile": [list(r) for r in self.mission.current.profile]},
        }

    def segment_table(self) -> str:
        """A markdown table: one row per segment (distance, DAC reported and true, the error
        before the fix, energy)."""
        head = ("| segment | underwater (s) | distance (m) | DAC reported N / E (cm/s) | DAC true N / E "
                "(cm/s) | DAC error (cm/s) | error before fix (m) | of distance (%) | energy (J) |")
        lines = [head, "|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
        for s in self.segments:
            lines.append(
                f"| {s['segment']} | {s['duration']:.0f} | {s['distance']:.0f} | "
                f"{100 * s['dac_north']:+.2f} / {100 * s['dac_east']:+.2f} | "
                f"{100 * s['true_north']:+.2f} / {100 * s['true_east']:+.2f} | "
                f"{100 * s['dac_error']:.2f} | {s['error']:.2f} | {s['error_percent']:.2f} | "
                f"{s['energy']:.0f} |")
        return "\n".join(lines)

    def waypoint_table(self) -> str:
        """A markdown table: one row per waypoint (position, when reached, true distance then)."""
        lines = ["| waypoint | north (m) | east (m) | reached at (min) | true distance then (m) | "
                 "within the radius |", "|---:|---:|---:|---:|---:|---|"]
        for w in self.waypoints:
            when = f"{w['t'] / 60:.1f}" if np.isfinite(w["t"]) else "-"
            dist = f"{w['true_distance']:.1f}" if np.isfinite(w["true_distance"]) else "-"
            lines.append(f"| {w['waypoint']} | {w['north']:.0f} | {w['east']:.0f} | {when} | {dist} | "
                         f"{'yes' if w['reached'] else 'no'} |")
        return "\n".join(lines)

    def energy_table(self) -> str:
        """A markdown table of the energy by consumer, per segment and for the mission."""
        lines = ["| segment | pump (J) | movable mass (J) | tail (J) | hotel (J) | total (J) | "
                 "per km (J/km) |", "|---:|---:|---:|---:|---:|---:|---:|"]
        for s in self.segments:
            per_km = 1000 * s["energy"] / s["distance"] if s["distance"] > 0 else math.nan
            lines.append(f"| {s['segment']} | {s['energy_pump']:.0f} | {s['energy_mass']:.0f} | "
                         f"{s['energy_tail']:.0f} | {s['energy_hotel']:.0f} | {s['energy']:.0f} | "
                         f"{per_km:.0f} |")
        e = self.energy
        distance = sum(s["distance"] for s in self.segments)
        lines.append(f"| mission | {e['pump']:.0f} | {e['mass']:.0f} | {e['tail']:.0f} | "
                     f"{e['hotel']:.0f} | {e['total']:.0f} | "
                     f"{1000 * e['total'] / distance if distance else math.nan:.0f} |")
        return "\n".join(lines)

    def figure(self):
        """The mission's figure: map, depth against time, position error, energy
        (:func:`glider.plots.mission_figure`).

        Returns
        -------
        matplotlib.figure.Figure
        """
        from .plots import mission_figure

        return mission_figure(self)


RULE_KEYS = {"every_yos": int, "every_seconds": float, "at_waypoints": bool}
"""The surfacing rules a comparison may set."""


def with_rules(mission: Mission, spec: str) -> Mission:
    """The mission with another surfacing rule: ``spec`` is ``+``-joined rules, each
    ``every_yos=N``, ``every_seconds=T`` or ``at_waypoints`` (the rules not named are off), e.g.
    ``"every_yos=4+at_waypoints"``. The file's check dive (``check_dive``) is kept.

    Parameters
    ----------
    mission : Mission
        The mission.
    spec : str
        The rules.
    """
    if not isinstance(spec, str):
        raise ArgumentError(f"surfacing rules must be a string such as 'every_yos=4+at_waypoints', "
                            f"got {spec!r}")
    rules = {"every_yos": 0, "every_seconds": 0.0, "at_waypoints": False}
    named = set()
    for part in spec.split("+"):
        key, _, value = part.partition("=")
        if not part:
            raise ArgumentError(f"an empty surfacing rule in {spec!r} (rules are joined by one '+')")
        if key not in RULE_KEYS:
            raise ArgumentError(f"unknown surfacing rule {key!r} in {spec!r} (rules: {sorted(RULE_KEYS)})")
        if key in named:
            raise ArgumentError(f"surfacing rule {key!r} is named twice in {spec!r}")
        named.add(key)
        if RULE_KEYS[key] is bool and value:
            raise ArgumentError(f"surfacing rule {part!r} takes no value: {key}")
        try:
            rules[key] = True if RULE_KEYS[key] is bool else RULE_KEYS[key](value)
        except ValueError:
            raise ArgumentError(f"surfacing rule {part!r} needs a number: {key}=N") from None
        if RULE_KEYS[key] is not bool and (not math.isfinite(rules[key]) or rules[key] < 0
                                           or (key == "every_yos" and rules[key] == 0)):
            raise ArgumentError(f"surfacing rule {part!r} must be a positive, finite number")
    if not any(rules.values()):
        raise ArgumentError(f"{spec!r} names no surfacing rule")
    base = check_mission(mission)
    try:
        return check_mission(replace(base, **rules))
    except MissionError as exc:                     # the rule, not the file, is what was given
        raise ArgumentError(f"surfacing rules {spec!r}: {exc.problem} ({exc.key})") from None


def rules_table(results: dict[str, MissionResult]) -> str:
    """A markdown table comparing missions flown with different surfacing rules: endurance
    (time, energy, energy per km) against error (DAC, dead reckoning before the fixes).

    Parameters
    ----------
    results : dict of str to MissionResult
        The runs by their rule.
    """
    lines = ["| surfacing rule | status | time (h) | segments | waypoints | DAC error after the first, "
             "max (cm/s) | error before a fix after the first, max / mean (%) | energy (kJ) | "
             "energy per km (kJ/km) | pump (%) |", "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for rule, r in results.items():
        segs = r.segments
        later = segs[1:]
        distance = sum(s["distance"] for s in segs)
        e = r.energy
        dac = max((s["dac_error"] for s in later), default=math.nan)
        errs = [s["error_percent"] for s in later]
        lines.append(
            f"| {rule} | {r.status} | {r.duration / 3600:.2f} | {len(segs)} | "
            f"{sum(w['reached'] for w in r.waypoints)} / {len(r.waypoints)} | {100 * dac:.2f} | "
            f"{max(errs, default=math.nan):.2f} / {np.mean(errs) if errs else math.nan:.2f} | "
            f"{e['total'] / 1000:.1f} | {e['total'] / distance if distance else math.nan:.1f} | "
            f"{100 * e['pump'] / e['total']:.0f} |")
    return "\n".join(lines)


def run_mission(mission: Mission | MissionSetup | str | Path, params: Params | None = None,
                progress: bool = False, chunks: int = 100, current: Current | None = None,
                sensors: SensorModel | None = None) -> MissionResult:
    """Fly a mission in the generated loop.

    The loop runs in about ``chunks`` calls of the one generated rollout (the state carries from
    one to the next, so the result does not depend on the chunking), stopping when the mission
    ends; ``progress`` shows a bar over them.

    Parameters
    ----------
    mission : Mission, MissionSetup, str or Path
        The mission (a packaged name or file), or a prepared one.
    params : Params, optional
        The vehicle (see :func:`prepare_mission`).
    progress : bool
        Show a progress bar (time flown).
    chunks : int
        Number of rollout calls the run is cut into (>= 1).
    current : Current, optional
        Overrides the mission's current.
    sensors : SensorModel, optional
        Sensor noise (default: packaged levels, the mission's seed).
    """
    setup = mission if isinstance(mission, MissionSetup) else prepare_mission(
        mission, params, sensors=sensors, current=current)
    if isinstance(chunks, bool) or not isinstance(chunks, int) or chunks < 1:
        raise ArgumentError(f"chunks must be a positive integer, got {chunks!r}")
    m = setup.mission
    started = time.perf_counter()
    loop = rollout(setup.variant)
    meta = loop_variant(setup.variant)
    every = setup.every
    per_chunk = every * max(1, -(-setup.steps // (every * chunks)))
    rows = -(-setup.steps // every)
    out = np.empty((rows, loop.n_out))
    rng = np.random.default_rng(m.seed)
    s = setup.initial.copy()
    unused = np.zeros(loop.n_input)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=round(setup.steps * m.dt / 60), desc=f"mission {m.name}", unit="min",
                   leave=False, mininterval=0.2)
    steps, reason = 0, 0
    while steps < setup.steps:
        n = min(per_chunk, setup.steps - steps)
        records, s = loop.run(s, unused, setup.noise(rng, n), m.dt, out=out[steps // every:],
                              every=every, **setup.arguments)
        steps += records.steps
        if bar is not None:
            bar.update(round(steps * m.dt / 60) - bar.n)
        if records.reason:
            reason = records.reason
            break
    if bar is not None:
        bar.close()
    seconds = time.perf_counter() - started
    kept = -(-steps // every)
    blocks = _split(out, kept, meta["record"])
    final, at = {}, 0
    for name, size in layout_sizes(meta["state_layout"]):
        final[name] = s[at:at + size].copy()
        at += size
    t = np.arange(kept) * every * m.dt
    return MissionResult(m, setup.params, t, blocks, dict(meta["record"]),
                         final, steps, reason, seconds, setup)
