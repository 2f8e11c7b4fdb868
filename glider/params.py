"""Vehicle files: human-edited TOML, validated into an immutable, typed form.

A vehicle file has

- an optional ``[model]`` table: ``configuration`` (which member of the model family:
  ``"paper"``, the default, the gliding robotic fish's form; ``"glide"``, a glide-only vehicle
  described by its bodies; ``"roll"``, a roll-steered one) and, for the bodies configurations,
  ``hydrodynamics = "dimensional"`` (K V^2, the default) or ``"coefficients"`` (q S C: the file
  then gives ``S`` and ``C_*`` coefficients, converted here with ``K = rho S C / 2``);
- a ``[parameters]`` table of ``name = { value, unit, note }`` (or ``source``) entries: the
  configuration's physical parameters (manifest vector ``params`` / ``params_<config>``);
- a ``[limits]`` table of ``input = { min, max, unit, note }`` entries, one per input;
- free-form ``[provenance]`` and ``[[published]]`` tables (the published steady states the
  vehicle is validated against, :mod:`glider.validation`).

The parameter vector handed to the generated code is built by name in the manifest's order, so a
new vehicle needs no regeneration unless it needs a new configuration.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from ._checks import check_path, number_problem
from ._data import packaged_path, packaged_toml, read_toml
from ._manifest import NamedVector, manifest, vector
from .errors import ArgumentError, ArgumentTypeError, ParameterError

DEFAULT_VEHICLE = "default"
"""The packaged stand-in gliding robotic fish."""

POSITIVE = {
    "paper": ("rho", "g", "S", "m1", "m2", "m3", "J1", "J2", "J3", "mbar", "m_rb"),
    "bodies": ("rho", "g", "volume", "m_h", "mbar"),
}
"""Parameters that must be strictly positive (densities, areas, masses, inertias)."""
NON_NEGATIVE = {
    "paper": ("m_w", "r_w"),
    "bodies": ("J_h1", "J_h2", "J_h3", "J_p1", "J_p2", "J_p3", "m_w", "X_udot", "Y_vdot", "Z_wdot",
               "K_pdot", "M_qdot", "N_rdot", "R_ecc"),
}
"""Parameters that must not be negative (masses, inertias, added masses, eccentricity; for the
paper's form, a negative bottom-heaviness would be top-heavy)."""
COEFFICIENT_NAMES = {
    "C_D0": "K_D0", "C_D_a": "K_D", "C_L0": "K_L0", "C_L_a": "K_a", "C_FS_b": "K_b",
    "C_MR_b": "K_MR", "C_M0": "K_M0", "C_M_a": "K_M", "C_MY_b": "K_MY",
    "K_q1": "K_p", "K_q2": "K_q", "K_q3": "K_r",
}
"""Coefficient-form name -> dimensional name, for a bodies vehicle given as ``q S C``."""
SECTIONS = {"model", "parameters", "limits", "provenance", "published", "actuators", "energy"}
ENERGY_KEYS = {"pump_efficiency": "-", "pump_pressure": "Pa", "mass_energy": "J/m",
               "tail_energy": "J/rad", "hotel_power": "W", "surface_power": "W"}
"""The ``[energy]`` table's entries (the energy account of a mission) and their units."""


@dataclass(frozen=True)
class Limits:
    """Actuator limits per input, in input order; ``limits.m0`` is ``(min, max)``.

    Attributes
    ----------
    names : tuple of str
        The inputs, in the generated code's order.
    bounds : tuple of (float, float)
        ``(min, max)`` of each input (kg, m, rad).
    """

    names: tuple[str, ...]
    bounds: tuple[tuple[float, float], ...]

    def __getattr__(self, name: str) -> tuple[float, float]:
        names = self.__dict__.get("names", ())
        if name in names:
            return self.__dict__["bounds"][names.index(name)]
        raise AttributeError(f"no limits for input {name!r} (inputs: {list(names)})")

    @property
    def lower(self) -> np.ndarray:
        """Lower limits in input order."""
        return np.array([lo for lo, _ in self.bounds])

    @property
    def upper(self) -> np.ndarray:
        """Upper limits in input order."""
        return np.array([hi for _, hi in self.bounds])


@dataclass(frozen=True)
class Params(NamedVector):
    """A validated vehicle: its configuration, every physical parameter and the limits (SI).

    Physical parameters are attributes (``params.m1``, ``params.K_D0``...).

    Attributes
    ----------
    configuration : str
        The member of the model family (``paper``, ``glide``, ``roll``).
    values : tuple of (str, float)
        The physical parameters by name, in the generated code's order.
    limits : Limits
        The actuator limits of each input.
    source : str
        The file the values came from (provenance and notes are there).
    name : str
        The vehicle's name (the packaged name, or the file's stem).
    published : tuple of dict
        Published steady states the vehicle is checked against (from the file).
    actuators : tuple of (float, float) or None
        The file's actuator dynamics, ``(rate, tau)`` per input (units/s, s), or None.
    energy : tuple of (str, float) or None
        The file's energy coefficients (``[energy]``: pump efficiency, the pump's pressure beyond
        the depth's (Pa), movable-mass and tail energy per travel (J/m, J/rad), hotel and surface
        load (W)), or None.
    """

    configuration: str
    values: tuple[tuple[str, float], ...]
    limits: Limits
    source: str = "<memory>"
    name: str = ""
    published: tuple = field(default=(), compare=False, hash=False)
    actuators: tuple | None = None
    energy: tuple | None = None

    def __getattr__(self, name: str) -> float:
        values = self.__dict__.get("values", ())
        for key, value in values:
            if key == name:
                return value
        raise AttributeError(f"vehicle {self.__dict__.get('name', '')!r} has no parameter {name!r}")

    @property
    def VECTOR(self) -> str:  # noqa: N802  (NamedVector's name for the kind)
        """The manifest vector this vehicle's parameters fill (``params``, ``params_glide``...)."""
        return manifest()["configurations"][self.configuration]["params"]

    @property
    def input_names(self) -> tuple[str, ...]:
        """The vehicle's inputs, in the generated code's order."""
        return self.limits.names

    def names(self) -> tuple[str, ...]:
        """The physical parameters' names, in the generated code's order."""
        return tuple(k for k, _ in self.values)

    @classmethod
    def physical_names(cls, configuration: str = "paper") -> tuple[str, ...]:
        """The physical parameters of a configuration.

        Parameters
        ----------
        configuration : str
            ``paper``, ``glide`` or ``roll``.
        """
        kind = manifest()["configurations"][configuration]["params"]
        return tuple(n for n in vector(kind) if not n.endswith(("_min", "_max")))

    def value(self, name: str) -> float:
        """A parameter by its manifest name.

        Parameters
        ----------
        name : str
            A physical parameter's name, or ``<input>_min`` / ``<input>_max`` for a limit.
        """
        head, _, bound = name.rpartition("_")
        if bound in ("min", "max") and head in self.limits.names:
            return getattr(self.limits, head)[0 if bound == "min" else 1]
        return getattr(self, name)

    def replace(self, **changes: float) -> Params:
        """A copy with some physical parameters changed (e.g. a perturbed plant).

        Parameters
        ----------
        **changes : float
            New values by parameter name.
        """
        names = self.names()
        unknown = sorted(set(changes) - set(names))
        if unknown:
            raise ArgumentError(f"vehicle {self.name!r} has no parameter {unknown[0]!r}")
        mass = manifest()["configurations"][self.configuration]["mass"]
        for key, value in changes.items():
            problem = _value_problem(mass, key, value)
            if problem:
                raise ArgumentError(f"{key} {problem}")
        values = tuple((k, float(changes.get(k, v))) for k, v in self.values)
        problem = _rigid_body_problem(dict(values))
        if problem:
            raise ArgumentError(f"{problem}: change m_rb with them")
        return Params(self.configuration, values, self.limits, self.source, self.name,
                      self.published, self.actuators, self.energy)


def _rigid_body_problem(values: Mapping[str, float]) -> str | None:
    """Why the rigid-body mass ``m_rb`` exceeds a total mass (a negative added mass), or None."""
    if "m_rb" in values and values["m_rb"] > min(values["m1"], values["m2"], values["m3"]):
        return (f"m_rb = {values['m_rb']:g} kg exceeds the total mass m1, m2 or m3 ({values['m1']:g}, "
                f"{values['m2']:g}, {values['m3']:g} kg; the rest is added mass)")
    return None


def _value_problem(mass: str, key: str, value: object) -> str | None:
    """Why ``value`` cannot be parameter ``key`` of a vehicle whose masses are ``mass`` (the
    configuration's "totals" or "bodies"): not a finite number, or of the wrong sign
    (:data:`POSITIVE`, :data:`NON_NEGATIVE`); None if it can."""
    group = "paper" if mass == "totals" else "bodies"
    return number_problem(value, positive=key in POSITIVE[group], non_negative=key in NON_NEGATIVE[group])


def paper_params(params: object) -> Params:
    """``params`` if it is a vehicle of the paper configuration (m0, rp1, delta), else
    :class:`ArgumentTypeError` (the PID and the observer are generated for it alone).

    Parameters
    ----------
    params : object
        What the caller gave.
    """
    if not isinstance(params, Params) or params.configuration != "paper":
        raise ArgumentTypeError(f"params must be glider.Params of the paper configuration "
                                f"(m0, rp1, delta), got "
                                f"{getattr(params, 'configuration', type(params).__name__)}")
    return params


NOT_SI = {"g", "mg", "mm", "cm", "km", "deg", "degree", "degrees", "min", "h", "hr", "ms", "mN",
          "kN", "kJ", "Wh", "mW", "kW", "bar", "mbar", "dbar", "kPa", "psi", "lb", "in", "ft", "cc",
          "ml", "mL", "L", "l"}
"""Units a vehicle file may not state (the values are read in SI): a value given in grams or
degrees would be read as kilograms or radians."""


def _entry_number(path: Path, key: str, entry: object, field_name: str) -> float:
    if not isinstance(entry, dict):
        raise ParameterError(path, key, f"must be a table with '{field_name}', 'unit' and 'note'")
    for required in (field_name, "unit"):
        if required not in entry:
            raise ParameterError(path, key, f"has no '{required}'")
    allowed = ("value", "unit", "note", "source") if field_name == "value" else (
        "min", "max", "unit", "note", "source")
    for extra in entry:
        if extra not in allowed:
            raise ParameterError(path, f"{key}.{extra}", f"unknown key (known: {', '.join(allowed)})")
    unit = entry["unit"]
    if not isinstance(unit, str):
        raise ParameterError(path, f"{key}.unit", f"must be a text, got {unit!r}")
    factors = set(re.split(r"[\s*/()^0-9.,+-]+", unit)) - {""}
    other = sorted(factors & NOT_SI)
    if other:                           # the value is read in SI, whatever the unit says
        raise ParameterError(path, f"{key}.unit", f"{unit!r}: values are read in SI units (kg, m, s, "
                             f"rad, N, J, W, Pa); {other[0]!r} is not one: convert the value")
    value = entry[field_name]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParameterError(path, key, f"'{field_name}' must be a number, got {value!r}")
    if not math.isfinite(value):
        raise ParameterError(path, key, f"'{field_name}' must be finite, got {value!r}")
    return float(value)


def _configuration(path: Path, data: dict) -> tuple[str, str]:
    model = data.get("model", {})
    if not isinstance(model, dict):
        raise ParameterError(path, "model", "must be a table")
    for key in model:
        if key not in ("configuration", "hydrodynamics"):
            raise ParameterError(path, f"model.{key}", "unknown key (configuration, hydrodynamics)")
    configs = manifest()["configurations"]
    config = model.get("configuration", "paper")
    if config not in configs:
        raise ParameterError(path, "model.configuration",
                             f"unknown configuration {config!r} (known: {sorted(configs)})")
    default = "coefficients" if configs[config]["mass"] == "totals" else "dimensional"
    hydro = model.get("hydrodynamics", default)
    allowed = ("coefficients",) if configs[config]["mass"] == "totals" else ("dimensional",
                                                                             "coefficients")
    if hydro not in allowed:
        raise ParameterError(path, "model.hydrodynamics",
                             f"must be one of {list(allowed)} for the {config} configuration")
    return config, hydro


ANGLE_INPUTS = ("delta", "gamma")
"""The inputs that are angles (rad): their limits lie within [-pi, pi]."""

PUBLISHED_KEYS = ("case", "note", "inputs", "values", "exact", "exact_values", "tolerance",
                  "inconsistent", "inverse")
"""The keys of a ``[[published]]`` row (``glider.validation`` says what each reading means)."""


def _published(path: Path, rows: object, inputs: tuple[str, ...]) -> list[dict]:
    """The ``[[published]]`` rows, checked: known keys; the inputs (every input of the
    configuration, numbers), the values (known quantities, numbers), the tolerances (known
    quantities or ``<quantity>_rel``, positive), ``inconsistent`` (a list of the row's values)
    and ``inverse`` (``solve``: inputs, ``match``: values)."""
    from .validation import QUANTITIES  # validation imports this module

    if not isinstance(rows, list) or not all(isinstance(row, dict) for row in rows):
        raise ParameterError(path, "published", "must be a list of [[published]] tables")

    def numbers(where: str, table: object, known: Sequence[str], complete: bool) -> None:
        if not isinstance(table, dict) or not table:
            raise ParameterError(path, where, "must be a non-empty table of numbers")
        for key, value in table.items():
            if key not in known:
                raise ParameterError(path, f"{where}.{key}", f"unknown (known: {', '.join(known)})")
            problem = number_problem(value)
            if problem:
                raise ParameterError(path, f"{where}.{key}", problem)
        if complete and set(table) != set(known):
            missing = [k for k in known if k not in table]
            raise ParameterError(path, f"{where}.{missing[0]}", "missing")

    def names(value, known) -> bool:
        return (isinstance(value, (list, tuple)) and bool(value)
                and all(isinstance(n, str) and n in known for n in value))

    quantities = tuple(QUANTITIES)
    for i, row in enumerate(rows):
        at = f"published[{i}]"
        for key in row:
            if key not in PUBLISHED_KEYS:
                raise ParameterError(path, f"{at}.{key}", f"unknown key (known: {', '.join(PUBLISHED_KEYS)})")
        for key in ("case", "inputs", "values"):
            if key not in row:
                raise ParameterError(path, f"{at}.{key}", "missing")
        for key in ("case", "note"):
            if key in row and not (isinstance(row[key], str) and row[key].strip()):
                raise ParameterError(path, f"{at}.{key}", "must be a non-empty string")
        numbers(f"{at}.inputs", row["inputs"], inputs, True)
        numbers(f"{at}.values", row["values"], quantities, False)
        if "exact" in row:
            numbers(f"{at}.exact", row["exact"], inputs, True)
        if "exact_values" in row:
            numbers(f"{at}.exact_values", row["exact_values"], quantities, False)
        if "tolerance" in row:
            numbers(f"{at}.tolerance", row["tolerance"],
                    [*quantities, *(f"{q}_rel" for q in quantities)], False)
            for key, value in row["tolerance"].items():
                if not value > 0:
                    raise ParameterError(path, f"{at}.tolerance.{key}", f"must be positive, got {value}")
        if "exact" in row and "speed" not in row["values"]:
            raise ParameterError(path, f"{at}.values.speed", "missing (the exact reading is checked "
                                 "at the printed speed)")
        listed = row.get("inconsistent", [])
        if not isinstance(listed, (list, tuple)) or not all(
                isinstance(q, str) and q in row["values"] for q in listed):
            raise ParameterError(path, f"{at}.inconsistent",
                                 "must be a list of the row's values (names in its `values`)")
        tolerance = row.get("tolerance", {})
        for key in ("values", "exact_values"):
            for quantity in row.get(key, {}):
                if quantity not in listed and quantity not in tolerance \
                        and f"{quantity}_rel" not in tolerance:     # judged against nan: never ok
                    raise ParameterError(path, f"{at}.tolerance.{quantity}", "missing: every value "
                                         f"the row's readings judge needs one ({quantity} absolute, "
                                         f"or {quantity}_rel), or the value listed as inconsistent")
        if "inverse" in row:
            inverse = row["inverse"]
            if (not isinstance(inverse, dict) or set(inverse) != {"solve", "match"}
                    or not names(inverse["solve"], inputs) or not names(inverse["match"], row["values"])
                    or len(inverse["match"]) != len(inverse["solve"])):
                raise ParameterError(path, f"{at}.inverse",
                                     "must be { solve = [inputs], match = [as many of the row's values] }")
    return rows


def parse_params(data: dict, path: Path | str = "<memory>", name: str = "") -> Params:
    """Validate a parsed vehicle table (as read from TOML) into :class:`Params`.

    Parameters
    ----------
    data : dict
        The vehicle table as parsed from TOML.
    path : str or Path
        The vehicle file, named in error messages.
    name : str
        The vehicle's name (default: the file's stem).

    Raises
    ------
    ParameterError
        On an unknown configuration, a missing or unknown key, a non-numeric or non-finite
        value, a non-positive mass, inertia, density or area, or limits with ``min >= max`` (or,
        for the paper's configuration, not bracketing zero).
    """
    path = Path(path) if not isinstance(path, Path) else path
    for section in ("parameters", "limits"):
        if not isinstance(data.get(section), dict):
            raise ParameterError(path, section, "table is missing")
    unknown_sections = set(data) - SECTIONS
    if unknown_sections:
        raise ParameterError(path, sorted(unknown_sections)[0], "unknown table")
    config, hydro = _configuration(path, data)
    info = manifest()["configurations"][config]
    mass = info["mass"]
    names = Params.physical_names(config)
    table = dict(data["parameters"])
    wanted = set(names)
    if hydro == "coefficients" and mass == "bodies":
        wanted = (wanted - set(COEFFICIENT_NAMES.values())) | set(COEFFICIENT_NAMES) | {"S"}
    for key in table:
        if key not in wanted:
            raise ParameterError(path, f"parameters.{key}", "unknown parameter")
    raw: dict[str, float] = {}
    for key in sorted(wanted, key=lambda k: (k not in names, k)):
        if key not in table:
            raise ParameterError(path, f"parameters.{key}", "missing")
        entry = table[key]
        if isinstance(entry, dict) and "note" not in entry and "source" not in entry:
            raise ParameterError(path, f"parameters.{key}", "needs a 'note' or a 'source'")
        raw[key] = _entry_number(path, f"parameters.{key}", entry, "value")
    if hydro == "coefficients" and mass == "bodies":
        problem = number_problem(raw.get("S"), positive=True)
        if problem:                     # before it scales every coefficient (a negative one flips them)
            raise ParameterError(path, "parameters.S", problem)
        scale = 0.5 * raw["rho"] * raw.pop("S")
        for coefficient, dimensional in COEFFICIENT_NAMES.items():
            raw[dimensional] = scale * raw.pop(coefficient)
    group = "paper" if mass == "totals" else "bodies"
    for key in (*POSITIVE[group], *NON_NEGATIVE[group]):
        problem = _value_problem(mass, key, raw[key]) if key in raw else None
        if problem:
            raise ParameterError(path, f"parameters.{key}", problem)

    inputs = vector(info["inputs"])
    limits_table = data["limits"]
    for key in limits_table:
        if key not in inputs:
            raise ParameterError(path, f"limits.{key}",
                                 f"unknown input (the {config} configuration's: {list(inputs)})")
    bounds = []
    for key in inputs:
        if key not in limits_table:
            raise ParameterError(path, f"limits.{key}", "missing")
        lo = _entry_number(path, f"limits.{key}", limits_table[key], "min")
        hi = _entry_number(path, f"limits.{key}", limits_table[key], "max")
        if not lo < hi:
            raise ParameterError(path, f"limits.{key}", f"min ({lo}) must be below max ({hi})")
        if mass == "totals" and not lo <= 0 <= hi:
            raise ParameterError(path, f"limits.{key}", f"range [{lo}, {hi}] must contain 0")
        if key in ANGLE_INPUTS and not -math.pi <= lo < hi <= math.pi:     # as steady_state takes
            raise ParameterError(path, f"limits.{key}", f"range [{lo}, {hi}] must be within "
                                 "[-pi, pi] (an angle, in rad)")
        bounds.append((lo, hi))
    actuators = _actuators(path, data.get("actuators"), inputs)
    energy = _energy(path, data.get("energy"))
    published = _published(path, data.get("published", []), tuple(inputs))
    problem = _rigid_body_problem(raw)
    if problem:
        raise ParameterError(path, "parameters.m_rb", problem)
    return Params(config, tuple((k, raw[k]) for k in names), Limits(tuple(inputs), tuple(bounds)),
                  str(path), name or path.stem, tuple(published), actuators, energy)


def _energy(path: Path, table: object) -> tuple | None:
    """The ``[energy]`` table as ``(name, value)`` pairs in :data:`ENERGY_KEYS` order, or None
    without the table. The efficiency is in (0, 1]; the rest are non-negative."""
    if table is None:
        return None
    if not isinstance(table, dict):
        raise ParameterError(path, "energy", "must be a table of name = { value, unit, note }")
    for key in table:
        if key not in ENERGY_KEYS:
            raise ParameterError(path, f"energy.{key}", f"unknown entry (allowed: {sorted(ENERGY_KEYS)})")
    out = []
    for key in ENERGY_KEYS:
        if key not in table:
            raise ParameterError(path, f"energy.{key}", "missing")
        value = _entry_number(path, f"energy.{key}", table[key], "value")
        if key == "pump_efficiency" and not 0 < value <= 1:
            raise ParameterError(path, f"energy.{key}", f"must be in (0, 1], got {value}")
        if value < 0:
            raise ParameterError(path, f"energy.{key}", f"must be non-negative, got {value}")
        out.append((key, value))
    return tuple(out)


def _actuators(path: Path, table: object, inputs: tuple[str, ...]) -> tuple | None:
    """``(rate, tau)`` per input from an ``[actuators]`` table (rate > 0 in units/s, inf allowed
    as ``inf``; tau >= 0 s), or None without the table."""
    if table is None:
        return None
    if not isinstance(table, dict):
        raise ParameterError(path, "actuators", "must be a table of input = { rate, tau }")
    for key in table:
        if key not in inputs:
            raise ParameterError(path, f"actuators.{key}", f"unknown input (inputs: {list(inputs)})")
    out = []
    for key in inputs:
        entry = table.get(key)
        if not isinstance(entry, dict):
            raise ParameterError(path, f"actuators.{key}", "missing (needs rate and tau)")
        for extra in entry:
            if extra not in ("rate", "tau", "unit", "note", "source"):
                raise ParameterError(path, f"actuators.{key}.{extra}",
                                     "unknown key (known: rate, tau, unit, note, source)")
        values = []
        for field_name in ("rate", "tau"):
            value = entry.get(field_name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or math.isnan(value):
                raise ParameterError(path, f"actuators.{key}.{field_name}",
                                     f"must be a number, got {value!r}")
            if (field_name == "rate" and not value > 0) or (field_name == "tau" and
                                                            not 0 <= value < math.inf):
                raise ParameterError(path, f"actuators.{key}.{field_name}",
                                     "must be positive" if field_name == "rate"
                                     else "must be finite and non-negative")
            values.append(float(value))
        out.append(tuple(values))
    return tuple(out)


def packaged_vehicles() -> list[str]:
    """Names of the vehicles shipped with the package (``glider/data/vehicles``)."""
    folder = resources.files("glider") / "data" / "vehicles"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".toml"))


def load_params(path: str | Path | None = None) -> Params:
    """Load and validate a vehicle by packaged name or from a file.

    Parameters
    ----------
    path : str or Path, optional
        A packaged vehicle's name (``default``, the stand-in gliding robotic fish; ``rogue``,
        ``slocum-like``, ``seawing``) or a TOML vehicle file. Default: the stand-in.

    Returns
    -------
    Params
        The validated parameters (SI units: kg, m, s, rad).

    Raises
    ------
    ParameterError
        If the file is missing, unreadable or invalid (the message names the file and the key),
        or no packaged vehicle has that name.
    """
    if path is not None:
        check_path(path, "vehicle")
    name = DEFAULT_VEHICLE if path is None else str(path)
    if path is None or (name in packaged_vehicles() and not Path(name).suffix):
        relative = f"vehicles/{name}.toml"
        return parse_params(packaged_toml(relative), packaged_path(relative), name)
    where = Path(path)
    if where.suffix != ".toml" and not where.exists():
        raise ParameterError(where, "name", f"no such vehicle (packaged: {packaged_vehicles()}; "
                             "or give a .toml file)")
    return parse_params(read_toml(where, ParameterError), where)
