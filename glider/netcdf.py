"""A mission as a NetCDF file a glider team can use, written with xarray (the optional extra:
``pip install 'glider[netcdf]'``, which brings xarray and netCDF4).

The file follows the U.S. IOOS National Glider Data Assembly Center's NetCDF format (version 2:
``trajectory``, ``time``, ``lat``, ``lon``, ``depth``, ``pressure``, ``profile_id``, the depth-averaged
current ``u``, ``v`` with ``time_uv``, ``lat_uv``, ``lon_uv``, ``platform``, and a ``<name>_qc`` flag
variable per measurement with IOOS's flag values and meanings), and the OceanGliders OG1 format
where IOOS has no variable (``phase``, numbered by OG1's phase vocabulary; the GPS fixes on their own
dimension, OG1's LATITUDE_GPS, LONGITUDE_GPS, TIME_GPS). It is one file per mission (OG1's
granularity), so the per-segment variables (IOOS: one profile's scalars) are on a ``segment``
dimension, and IOOS's per-profile ``profile_time``, ``profile_lat``, ``profile_lon`` (the record
nearest each profile's mid-point) on a ``profile`` dimension. Positions are the glider's own
estimate (dead-reckoned underwater, flagged by ``dead_reckoning``); the simulation's truth is there
too, as ``*_true`` variables.

Checked with the IOOS compliance-checker (6.1.0; README, "Missions"): CF-1.8, no issue; ACDD-1.3,
every variable with its ``coverage_content_type``, the recommended global attributes that only a
team can give (creator, publisher, licence) taken from the mission file's ``[metadata]``; the
glider DAC's own checker asks besides for what a simulation does not have (a CTD, an accepted
``platform_type``, ``observation_type = "measured"``). As IOOS's format prescribes, the flags'
standard names use the ``status_flag`` modifier (which CF has since deprecated), ``time`` has no
fill value and ``trajectory`` is a character array on ``traj_strlen``.
"""

from __future__ import annotations

import math
from datetime import UTC, datetime
from pathlib import Path

import numpy as np

from ._checks import check_path
from ._io import atomic_path
from ._version import __version__
from .errors import ArgumentError, ArgumentTypeError, MissingExtraError
from .mission import PHASES, MissionResult, geodetic_from_local

QC_VALUES = np.arange(10, dtype=np.int8)
QC_MEANINGS = ("no_qc_performed good_data probably_good_data bad_data_that_are_potentially_correctable "
               "bad_data value_changed not_used not_used interpolated_value missing_value")
"""IOOS's quality flags (its NetCDF template's ``flag_values`` and ``flag_meanings``)."""
GOOD, PROBABLY_GOOD, CORRECTABLE, BAD = 1, 2, 3, 4
FILL = -999.0
TIME_UNITS = "seconds since 1970-01-01T00:00:00Z"
DAC_COMMENT = ("The depth-averaged current is an estimate of the net current measured while the glider "
               "is underwater. The value is calculated over the entire underwater segment, which may "
               "consist of 1 or more dives: (position at the surfacing - position at the dive - "
               "through-water displacement) / time underwater, the two positions from the "
               "least-squares line through the fixes of each surface wait.")
STANDARD_NAME_VOCABULARY = "CF Standard Name Table v93"
"""The table the file's standard names were checked against (compliance-checker 6.1's)."""
KEYWORDS = ("AUVS > Autonomous Underwater Vehicles, Oceans > Ocean Circulation > Ocean Currents, "
            "Oceans > Ocean Pressure > Water Pressure")
REFERENCES = ("Coleman and Tan, Backstepping Control of Gliding Robotic Fish for Trajectory Tracking "
              "in 3D Space (the tracking law)")
DAC_MAX_EXPECTED_ERROR = 0.005
"""m/s; a segment whose DAC's expected error from the GPS noise alone exceeds this is flagged 3
(bad data that are potentially correctable: a longer segment or more fixes would do)."""


def xarray_module():
    """The ``xarray`` module, or :class:`~glider.errors.MissingExtraError` saying how to get it."""
    try:
        import xarray
    except ImportError:
        raise MissingExtraError("writing NetCDF needs xarray and netCDF4, the 'netcdf' extra: "
                                "pip install 'glider[netcdf]' (or pass --no-netcdf)") from None
    return xarray


def _engine() -> str:
    for module, engine in (("netCDF4", "netcdf4"), ("h5netcdf", "h5netcdf")):
        try:
            __import__(module)
            return engine
        except ImportError:
            continue
    raise MissingExtraError("writing NetCDF needs netCDF4 (or h5netcdf) beside xarray, the 'netcdf' "
                            "extra: pip install 'glider[netcdf]' (or pass --no-netcdf)")


def _qc(name: str, standard_name: str | None) -> dict:
    attrs = {"flag_meanings": QC_MEANINGS, "flag_values": QC_VALUES, "long_name": f"{name} Quality Flag",
             "valid_min": np.int8(0), "valid_max": np.int8(9)}
    if standard_name:
        attrs["standard_name"] = f"{standard_name} status_flag"
    return attrs


def _range_qc(values: np.ndarray, low: float, high: float, otherwise: int = GOOD) -> np.ndarray:
    ok = np.isfinite(values) & (values >= low) & (values <= high)
    return np.where(ok, otherwise, BAD).astype(np.int8)


def _iso(seconds: float) -> str:
    return datetime.fromtimestamp(seconds, tz=UTC).strftime("%Y-%m-%dT%H:%M:%SZ")


def mission_dataset(result: MissionResult):
    """The mission as an :class:`xarray.Dataset` (the variables and attributes of the module
    docstring).

    Parameters
    ----------
    result : MissionResult
        A flown mission.
    """
    xr = xarray_module()
    if not isinstance(result, MissionResult):
        raise ArgumentTypeError(f"result must be a glider.mission.MissionResult (a flown mission), got "
                                f"{type(result).__name__}")
    if result.t.size == 0:
        raise ArgumentError("result: the mission has no records to write")
    m = result.mission
    epoch = m.epoch
    origin = m.origin
    time_s = epoch + result.t
    lat, lon = geodetic_from_local(result["nav.x_nav"], result["nav.y_nav"], origin)
    lat_true, lon_true = geodetic_from_local(result["x.x"], result["x.y"], origin)
    phase = result["mission.phase"].astype(np.int8)
    surface = phase == 3
    depth = result["x_hat.z"]
    rho, g = result.params.rho, result.params.g
    pressure_scale = rho * g / 1e4                        # dbar per m
    pressure = pressure_scale * depth
    profile = result["mission.profile"].astype(np.int32)
    profile = np.where(surface | (profile < 1), -999, profile).astype(np.int32)
    # IOOS's deployment name, glider-YYYYmmddTHHMM
    trajectory = f"{m.platform}-{datetime.fromtimestamp(epoch, tz=UTC):%Y%m%dT%H%M}"
    sensors = result.setup.sensors
    depth_quantum = float(sensors.timing.quantum.get("depth") or 0.0)
    depth_sensor = {"accuracy": float(sensors.depth_noise), "precision": float(sensors.depth_noise),
                    "resolution": depth_quantum, "instrument": "instrument_depth"}

    data = {
        "time": ("time", time_s, {
            "ancillary_variables": "time_qc", "calendar": "gregorian", "long_name": "Time",
            "comment": "Time at each point of the time series (the simulation's record times)",
            "observation_type": "simulated", "standard_name": "time", "units": TIME_UNITS,
            "axis": "T"}),
        "lat": ("time", lat, {
            "ancillary_variables": "lat_qc dead_reckoning", "long_name": "Latitude",
            "comment": "The glider's navigation estimate: dead-reckoned underwater (through-water "
                       "velocity plus the estimated depth-averaged current), fused with the GPS "
                       "fixes at the surface (see dead_reckoning; lat_true is the truth)",
            "coordinate_reference_frame": "urn:ogc:crs:EPSG::4326", "observation_type": "calculated",
            "platform": "platform", "reference": "WGS84", "standard_name": "latitude",
            "units": "degrees_north", "valid_max": 90.0, "valid_min": -90.0}),
        "lon": ("time", lon, {
            "ancillary_variables": "lon_qc dead_reckoning", "long_name": "Longitude",
            "comment": "The glider's navigation estimate (see lat)",
            "coordinate_reference_frame": "urn:ogc:crs:EPSG::4326", "observation_type": "calculated",
            "platform": "platform", "reference": "WGS84", "standard_name": "longitude",
            "units": "degrees_east", "valid_max": 180.0, "valid_min": -180.0}),
        "depth": ("time", depth, {
            "ancillary_variables": "depth_qc", "long_name": "Depth", "positive": "down",
            "comment": "The depth the glider knows (the depth sensor through the law's filter)",
            "observation_type": "calculated", "platform": "platform",
            "reference_datum": "sea-surface", "standard_name": "depth", "units": "m",
            "valid_max": 2000.0, "valid_min": 0.0, **depth_sensor}),
        "pressure": ("time", pressure, {
            "ancillary_variables": "pressure_qc", "long_name": "Pressure", "positive": "down",
            "comment": f"rho g depth with rho = {rho:g} kg/m^3 (the vehicle file's water)",
            "observation_type": "calculated", "platform": "platform",
            "reference_datum": "sea-surface", "standard_name": "sea_water_pressure",
            "units": "dbar", "valid_max": 2000.0, "valid_min": 0.0,
            **depth_sensor, **{k: depth_sensor[k] * pressure_scale
                               for k in ("accuracy", "precision", "resolution")}}),
        "profile_id": ("time", profile, {
            "comment": "Sequential profile number within the trajectory: each descent and each "
                       "ascent is one profile (fill value at the surface)",
            "long_name": "Profile ID", "units": "1", "valid_max": np.int32(2147483647),
            "valid_min": np.int32(1)}),
        "phase": ("time", phase, {
            "long_name": "behaviour of the glider at sea",
            "comment": "OceanGliders OG1 phase vocabulary",
            "flag_values": np.array(sorted(PHASES), dtype=np.int8),
            "flag_meanings": " ".join(PHASES[k] for k in sorted(PHASES))}),
        "dead_reckoning": ("time", (~surface).astype(np.int8), {
            "long_name": "Dead-reckoning flag of lat and lon",
            "comment": "1: the position is dead-reckoned (underwater, no fix since the dive); 0: at "
                       "the surface, fused with the GPS fixes",
            "flag_values": np.array([0, 1], dtype=np.int8),
            "flag_meanings": "gps_fused dead_reckoned"}),
        "heading": ("time", np.degrees(result["x_hat.psi"]) % 360.0, {
            "long_name": "Heading", "standard_name": "platform_yaw", "units": "degree",
            "comment": "Compass heading, clockwise from north"}),
        "pitch": ("time", np.degrees(result["x_hat.theta"]), {
            "long_name": "Pitch", "standard_name": "platform_pitch", "units": "degree",
            "comment": "Positive nose up"}),
        "roll": ("time", np.degrees(result["x_hat.phi"]), {
            "long_name": "Roll", "standard_name": "platform_roll", "units": "degree",
            "comment": "Positive starboard down"}),
        "buoyancy": ("time", result["u.m0"], {
            "long_name": "Net negative buoyancy m0 (applied)", "units": "kg"}),
        "movable_mass_position": ("time", result["u.rp1"], {
            "long_name": "Movable-mass position rp1 (applied)", "units": "m"}),
        "tail_angle": ("time", np.degrees(result["u.delta"]), {
            "long_name": "Tail angle delta (applied; positive turns to port)", "units": "degree"}),
        "energy_used": ("time", sum(result[f"mission.energy_{k}"] for k in ("pump", "mass", "tail",
                                                                             "hotel")), {
            "long_name": "Energy used since the deployment (pump, movable mass, tail, hotel)",
            "units": "J", "comment": "Stand-in coefficients: the vehicle file's [energy] table"}),
        "lat_true": ("time", lat_true, {
            "long_name": "Latitude (simulation truth)", "standard_name": "latitude",
            "units": "degrees_north", "observation_type": "simulated"}),
        "lon_true": ("time", lon_true, {
            "long_name": "Longitude (simulation truth)", "standard_name": "longitude",
            "units": "degrees_east", "observation_type": "simulated"}),
        "depth_true": ("time", result["x.z"], {
            "long_name": "Depth (simulation truth)", "standard_name": "depth", "units": "m",
            "positive": "down", "observation_type": "simulated"}),
        "current_east_true": ("time", result["water.water_east"], {
            "long_name": "Eastward water velocity at the glider (simulation truth)",
            "standard_name": "eastward_sea_water_velocity", "units": "m s-1",
            "observation_type": "simulated"}),
        "current_north_true": ("time", result["water.water_north"], {
            "long_name": "Northward water velocity at the glider (simulation truth)",
            "standard_name": "northward_sea_water_velocity", "units": "m s-1",
            "observation_type": "simulated"}),
    }
    data["time_qc"] = ("time", np.full(time_s.size, GOOD, dtype=np.int8), _qc("time", "time"))
    position_flag = np.where(surface, GOOD, PROBABLY_GOOD)
    for name, values, low, high, standard in (("lat", lat, -90, 90, "latitude"),
                                              ("lon", lon, -180, 180, "longitude")):
        flags = np.where(_range_qc(values, low, high) == BAD, BAD, position_flag).astype(np.int8)
        attrs = _qc(name, standard)
        attrs["comment"] = ("1: at the surface, fused with GPS fixes; 2: dead-reckoned (its error "
                            "grows with the time underwater); 4: outside the valid range")
        data[f"{name}_qc"] = ("time", flags, attrs)
    for name, values, standard in (("depth", depth, "depth"), ("pressure", pressure, "sea_water_pressure")):
        attrs = _qc(name, standard)
        attrs["comment"] = "gross range test: 1 within [valid_min, valid_max], 4 outside"
        data[f"{name}_qc"] = ("time", _range_qc(values, 0.0, 2000.0), attrs)

    segments = result.segments
    seg = {k: np.array([s[k] for s in segments], dtype=float) for k in (
        "dac_north", "dac_east", "true_north", "true_east", "time_uv", "north_uv", "east_uv",
        "dive", "surface", "duration", "distance", "error", "error_percent", "energy_pump",
        "energy_mass", "energy_tail", "energy_hotel", "energy")} if segments else {}
    n_seg = len(segments)

    def column(key):
        return seg[key] if n_seg else np.zeros(0)

    lat_uv, lon_uv = geodetic_from_local(column("north_uv"), column("east_uv"), origin)
    fixes_per_wait = int(round(m.gps_wait / m.gps_interval)) + 1
    endpoint = m.gps_noise * math.sqrt((4 * fixes_per_wait - 2) / (fixes_per_wait * (fixes_per_wait + 1)))
    expected = math.sqrt(2) * endpoint / np.maximum(column("duration"), 1.0)
    dac_flag = np.where(expected > DAC_MAX_EXPECTED_ERROR, CORRECTABLE, GOOD)
    for key, values, standard, long_name in (
            ("u", column("dac_east"), "eastward_sea_water_velocity",
             "Depth-Averaged Eastward Sea Water Velocity"),
            ("v", column("dac_north"), "northward_sea_water_velocity",
             "Depth-Averaged Northward Sea Water Velocity")):
        data[key] = ("segment", values, {
            "ancillary_variables": f"{key}_qc", "comment": DAC_COMMENT, "long_name": long_name,
            "observation_type": "calculated", "platform": "platform", "standard_name": standard,
            "units": "m s-1", "valid_max": 10.0, "valid_min": -10.0})
        flags = np.where(_range_qc(values, -10, 10) == BAD, BAD, dac_flag).astype(np.int8)
        attrs = _qc(key, standard)
        attrs["comment"] = (f"1: within the valid range; 3: the segment is too short for its fixes "
                            f"(expected error from the GPS noise above {100 * DAC_MAX_EXPECTED_ERROR:g} "
                            "cm/s); 4: outside the valid range")
        data[f"{key}_qc"] = ("segment", flags, attrs)
    data["time_uv"] = ("segment", epoch + column("time_uv"), {
        "ancillary_variables": "time_uv_qc", "calendar": "gregorian", "comment": DAC_COMMENT,
        "long_name": "Depth-Averaged Time", "observation_type": "calculated",
        "standard_name": "time", "units": TIME_UNITS})
    data["lat_uv"] = ("segment", lat_uv, {
        "ancillary_variables": "lat_uv_qc", "comment": DAC_COMMENT, "long_name": "Depth-Averaged Latitude",
        "observation_type": "calculated", "platform": "platform", "standard_name": "latitude",
        "units": "degrees_north", "valid_max": 90.0, "valid_min": -90.0})
    data["lon_uv"] = ("segment", lon_uv, {
        "ancillary_variables": "lon_uv_qc", "comment": DAC_COMMENT, "long_name": "Depth-Averaged Longitude",
        "observation_type": "calculated", "platform": "platform", "standard_name": "longitude",
        "units": "degrees_east", "valid_max": 180.0, "valid_min": -180.0})
    for key, standard in (("time_uv", "time"), ("lat_uv", "latitude"), ("lon_uv", "longitude")):
        data[f"{key}_qc"] = ("segment", np.full(n_seg, GOOD, dtype=np.int8), _qc(key, standard))
    data["u_true"] = ("segment", column("true_east"), {
        "standard_name": "eastward_sea_water_velocity",
        "long_name": "True time-mean eastward water velocity at the glider over the segment "
                     "(simulation truth)", "units": "m s-1", "observation_type": "simulated"})
    data["v_true"] = ("segment", column("true_north"), {
        "standard_name": "northward_sea_water_velocity",
        "long_name": "True time-mean northward water velocity at the glider over the segment "
                     "(simulation truth)", "units": "m s-1", "observation_type": "simulated"})
    data["segment_dive_time"] = ("segment", epoch + column("dive"), {
        "long_name": "Time of the dive (the end of the surface wait before the segment)",
        "units": TIME_UNITS, "calendar": "gregorian", "standard_name": "time"})
    data["segment_surface_time"] = ("segment", epoch + column("surface"), {
        "long_name": "Time of the surfacing that ends the segment", "units": TIME_UNITS,
        "calendar": "gregorian", "standard_name": "time"})
    data["segment_distance"] = ("segment", column("distance"), {
        "long_name": "Distance travelled underwater over ground (simulation truth)", "units": "m"})
    data["position_error_before_fix"] = ("segment", column("error"), {
        "long_name": "Horizontal error of the navigation estimate just before the segment's first "
                     "fix (simulation truth minus estimate)", "units": "m"})
    data["position_error_percent"] = ("segment", column("error_percent"), {
        "long_name": "position_error_before_fix as a percentage of segment_distance", "units": "percent"})
    for key, what in (("pump", "buoyancy pump"), ("mass", "movable mass"), ("tail", "tail"),
                      ("hotel", "hotel and surface load")):
        data[f"segment_energy_{key}"] = ("segment", column(f"energy_{key}"), {
            "long_name": f"Energy of the {what} from the segment's dive to the next dive", "units": "J"})
    data["segment_energy"] = ("segment", column("energy"), {
        "long_name": "Energy from the segment's dive to the next dive", "units": "J"})

    fixes = result.fixes
    lat_gps, lon_gps = geodetic_from_local(fixes["north"], fixes["east"], origin)
    data["time_gps"] = ("gps", epoch + fixes["t"], {
        "long_name": "time of each GPS location (OG1 TIME_GPS)", "calendar": "gregorian",
        "standard_name": "time", "units": TIME_UNITS, "ancillary_variables": "time_gps_qc"})
    data["lat_gps"] = ("gps", lat_gps, {
        "long_name": "latitude of each GPS location (OG1 LATITUDE_GPS)", "standard_name": "latitude",
        "units": "degrees_north", "valid_min": -90.0, "valid_max": 90.0,
        "ancillary_variables": "lat_gps_qc"})
    data["lon_gps"] = ("gps", lon_gps, {
        "long_name": "longitude of each GPS location (OG1 LONGITUDE_GPS)", "standard_name": "longitude",
        "units": "degrees_east", "valid_min": -180.0, "valid_max": 180.0,
        "ancillary_variables": "lon_gps_qc"})
    for key, standard in (("time_gps", "time"), ("lat_gps", "latitude"), ("lon_gps", "longitude")):
        data[f"{key}_qc"] = ("gps", np.full(fixes["t"].size, GOOD, dtype=np.int8), _qc(key, standard))

    wps = result.waypoints
    wp_lat, wp_lon = geodetic_from_local(np.array([w["north"] for w in wps]),
                                         np.array([w["east"] for w in wps]), origin)
    data["waypoint_lat"] = ("waypoint", wp_lat, {"long_name": "Waypoint latitude",
                                                 "standard_name": "latitude", "units": "degrees_north"})
    data["waypoint_lon"] = ("waypoint", wp_lon, {"long_name": "Waypoint longitude",
                                                 "standard_name": "longitude", "units": "degrees_east"})
    data["waypoint_time_reached"] = ("waypoint", epoch + np.array([w["t"] for w in wps]), {
        "long_name": "Time the mission took the waypoint as reached (NaN: never)",
        "comment": "Confirmed by a fix at the surface (at_waypoints), or the dead-reckoned estimate "
                   "within the capture radius underwater; waypoint_reached says whether the "
                   "vehicle truly was",
        "units": TIME_UNITS, "calendar": "gregorian", "standard_name": "time"})
    data["waypoint_distance_true"] = ("waypoint", np.array([w["true_distance"] for w in wps]), {
        "long_name": "True distance to the waypoint when the mission took it as reached", "units": "m"})
    data["waypoint_reached"] = ("waypoint", np.array([w["reached"] for w in wps], dtype=np.int8), {
        "long_name": "Waypoint truly reached (its true distance then within the capture radius)",
        "flag_values": np.array([0, 1], dtype=np.int8), "flag_meanings": "missed reached"})
    ids = np.unique(profile[profile >= 1])
    mid = np.empty(ids.size, dtype=int)
    for i, p in enumerate(ids):
        where = np.flatnonzero(profile == p)
        middle = 0.5 * (time_s[where[0]] + time_s[where[-1]])
        mid[i] = where[np.argmin(np.abs(time_s[where] - middle))]
    data["profile"] = ("profile", ids.astype(np.int32), {
        "long_name": "Profile ID (as profile_id)", "comment": "One entry per descent or ascent"})
    data["profile_time"] = ("profile", time_s[mid], {
        "ancillary_variables": "profile_time_qc", "calendar": "gregorian",
        "comment": "Timestamp of the record nearest the mid-point of the profile",
        "long_name": "Profile Center Time", "observation_type": "calculated", "platform": "platform",
        "standard_name": "time", "units": TIME_UNITS})
    data["profile_lat"] = ("profile", lat[mid], {
        "ancillary_variables": "profile_lat_qc", "comment": "The navigation estimate at profile_time",
        "long_name": "Profile Center Latitude", "observation_type": "calculated", "platform": "platform",
        "standard_name": "latitude", "units": "degrees_north", "valid_max": 90.0, "valid_min": -90.0})
    data["profile_lon"] = ("profile", lon[mid], {
        "ancillary_variables": "profile_lon_qc", "comment": "The navigation estimate at profile_time",
        "long_name": "Profile Center Longitude", "observation_type": "calculated", "platform": "platform",
        "standard_name": "longitude", "units": "degrees_east", "valid_max": 180.0, "valid_min": -180.0})
    for key, standard, flags in (("profile_time", "time", np.full(ids.size, GOOD, dtype=np.int8)),
                                 ("profile_lat", "latitude", data["lat_qc"][1][mid]),
                                 ("profile_lon", "longitude", data["lon_qc"][1][mid])):
        data[f"{key}_qc"] = ("profile", flags, _qc(key, standard))
    data["trajectory"] = ((), trajectory, {
        "cf_role": "trajectory_id", "long_name": "Trajectory/Deployment Name",
        "comment": "A trajectory is a single deployment of a glider: <platform>_<deployment time>"})
    data["platform"] = ((), np.int32(0), {
        "comment": f"{result.params.name}: {m.description or m.name}", "id": m.platform,
        "long_name": m.platform, "type": "platform", "wmo_id": m.metadata.get("wmo_id", " "),
        "instrument": "instrument_depth"})
    timing = sensors.timing
    rate = timing.rate.get("depth")
    sampled = "every control period" if rate is None else f"at {rate:g} Hz"
    data["instrument_depth"] = ((), np.int32(0), {
        "long_name": "Depth sensor (simulated)", "type": "instrument", "platform": "platform",
        "make_model": "simulated", "serial_number": " ", "calibration_date": " ",
        "factory_calibrated": " ", "calibration_report": " ",
        "comment": (f"Gaussian noise of standard deviation {sensors.depth_noise:g} m (accuracy and "
                    f"precision of depth), quantum {depth_quantum:g} m (resolution; 0: none), "
                    f"sampled {sampled}, "
                    f"{int(timing.latency.get('depth') or 0)} samples late; the depth variable is "
                    "this sensor through the tracking law's filter")})

    for name, (_, _, attrs) in data.items():
        attrs["coverage_content_type"] = _coverage(name)
    ds = xr.Dataset({k: xr.Variable(*v) for k, v in data.items()})
    e = result.energy
    lat_all, lon_all = np.r_[lat_true, lat], np.r_[lon_true, lon]
    depth_all = np.r_[result["x.z"], depth]
    created = datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
    ds.attrs = {
        "Conventions": "CF-1.8, ACDD-1.3",
        "Metadata_Conventions": "Unidata Dataset Discovery v1.0",
        "format_version": "IOOS_Glider_NetCDF_v2.0.nc",
        "standard_name_vocabulary": STANDARD_NAME_VOCABULARY,
        "keywords": KEYWORDS, "keywords_vocabulary": "GCMD Science Keywords",
        "references": REFERENCES,
        "featureType": "trajectory", "cdm_data_type": "Trajectory",
        "title": f"Simulated glider mission {m.name}",
        "summary": (f"{m.description or m.name}. Simulated by the glider toolchain "
                    f"(version {__version__}): the vehicle {result.params.name}, the {m.law} "
                    "backstepping law on a dead-reckoned estimate, GPS fixes at the surface, a "
                    "navigation filter of position and current. Not observations."),
        "id": trajectory, "naming_authority": "glider (simulation)",
        "source": "Simulated glider mission (numerical model, not observations)",
        "platform_type": "Gliding robotic fish (simulated stand-in)",
        "processing_level": "simulated", "institution": "glider toolchain",
        "date_created": created, "date_issued": created, "date_modified": created,
        "history": f"glider {__version__}: glider mission {m.source}",
        "time_coverage_start": _iso(time_s[0]), "time_coverage_end": _iso(epoch + result.duration),
        "time_coverage_duration": f"PT{round(result.duration - result.t[0]):d}S",
        "time_coverage_resolution": f"PT{m.record_period:g}S",
        "geospatial_lat_min": float(np.nanmin(lat_all)), "geospatial_lat_max": float(np.nanmax(lat_all)),
        "geospatial_lon_min": float(np.nanmin(lon_all)), "geospatial_lon_max": float(np.nanmax(lon_all)),
        "geospatial_vertical_min": float(np.nanmin(depth_all)),
        "geospatial_vertical_max": float(np.nanmax(depth_all)),
        "geospatial_vertical_positive": "down", "geospatial_vertical_units": "m",
        "mission": m.name, "mission_file": m.source, "vehicle": result.params.source,
        "mission_status": result.status,
        "local_frame": (f"x north, y east (m) from lat {origin[0]:g}, lon {origin[1]:g} (WGS84 "
                        "tangent plane)"),
        "current": (f"uniform (north, east, down) {list(m.current.uniform)} m/s; tide "
                    f"(amplitude m/s, period s, phase rad, direction rad from north) "
                    f"{list(m.current.tide)}; profile (depth, east, north) "
                    f"{[list(r) for r in m.current.profile]}"),
        "navigation_prior": _prior_text(m),
        "energy_total_J": float(e["total"]), "energy_pump_J": float(e["pump"]),
        "energy_mass_J": float(e["mass"]), "energy_tail_J": float(e["tail"]),
        "energy_hotel_J": float(e["hotel"]),
        "comment": ("At the surface the simulated flight is paused and the glider drifts with the "
                    "water while it takes GPS fixes (docs/model.md, section 10)."),
    }
    ds.attrs.update(m.metadata)
    return ds


QUALITY = {"dead_reckoning"}
COORDINATES = {"time", "lat", "lon", "depth", "profile", "profile_time", "profile_lat", "profile_lon",
               "time_uv", "lat_uv", "lon_uv"}
MEASURED = {"pressure", "heading", "pitch", "roll", "u", "v", "time_gps", "lat_gps", "lon_gps"}
TRUTH = {"lat_true", "lon_true", "depth_true", "current_east_true", "current_north_true", "u_true",
         "v_true", "segment_distance", "position_error_before_fix", "position_error_percent",
         "waypoint_distance_true"}


def _coverage(name: str) -> str:
    """ACDD's ``coverage_content_type`` of a variable: flags are quality information, the
    simulation's truth a model result, the rest what a glider's own file would call it."""
    if name.endswith("_qc") or name in QUALITY:
        return "qualityInformation"
    if name in COORDINATES:
        return "coordinate"
    if name in MEASURED:
        return "physicalMeasurement"
    if name in TRUTH:
        return "modelResult"
    if name == "trajectory":
        return "referenceInformation"
    return "auxiliaryInformation"


def _prior_text(m) -> str:
    """What the navigation filter knew of the current before the first dive (the first segment's
    error rests on it)."""
    nav = m.navigation
    pilot = ("none (0 +- {:g} m/s)".format(nav["current_sigma"]) if m.prior_current is None else
             "north {:g}, east {:g} +- {:g} m/s".format(*m.prior_current, nav["prior_current_sigma"]))
    drift = (f"fused, with {nav['shear_sigma']:g} m/s for the shear" if nav["surface_prior"] > 0.5
             else "not used")
    return (f"depth-averaged current before the first dive: pilot's prior {pilot}; surface drift of "
            f"the {m.deploy_wait:g} s deployment wait {drift}")


def write_netcdf(result: MissionResult, path: Path | str) -> Path:
    """Write the mission's NetCDF file atomically (NetCDF-4 through netCDF4, or h5netcdf).

    Parameters
    ----------
    result : MissionResult
        A flown mission.
    path : str or Path
        The file.
    """
    check_path(path, "path")
    ds = mission_dataset(result)
    engine = _engine()
    encoding = {"time": {"_FillValue": None}, "profile": {"_FillValue": None},
                "time_gps": {"_FillValue": None},   # a fix always has its time (not an IOOS variable)
                "trajectory": {"dtype": "S1", "char_dim_name": "traj_strlen"}}
    for name, var in ds.variables.items():
        if name in encoding:
            continue
        if var.dtype.kind == "f":       # time_uv and profile_time too, as IOOS's format gives them
            encoding[name] = {"_FillValue": FILL}
        elif var.dtype == np.int8:
            encoding[name] = {"_FillValue": np.int8(-127)}
        elif name in ("profile_id", "platform", "instrument_depth"):
            encoding[name] = {"_FillValue": np.int32(-999)}
    path = Path(path)
    with atomic_path(path) as tmp:
        ds.to_netcdf(tmp, engine=engine, format="NETCDF4", encoding=encoding)
    return path
