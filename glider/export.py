"""``glider export c``: the controller and the observer as a standalone C99 library for the robot.

The library is assembled from committed generated sources (``generated/export/``, written by
``make generate`` from ``derive/``; installed packages carry a copy): the chosen law, the
measurement-centred velocity observer, the PID baseline and the wrapper, in double or single
precision. Only data is written here, by plain string formatting: the vehicle's parameters and
the gains (``glider_vehicle.c``, and as literals for a baked build in ``glider_robot_config.h``),
golden vectors computed by this package's own compiled functions (``test/golden_vectors.h``) and
the example's steady glide. Nothing here does control arithmetic in C.

The robust law (``--law robust``) has memory: the library keeps it in the instance (the
measurement-centred form of ``derive/robust.py``), its settings in the config, and offers the
two-phase step ``glider_control_step`` / ``glider_control_applied`` so its estimator is fed the input
the actuators applied (``glider_step`` takes the command as applied).

Parameters and gains are passed in a struct by default (``glider_config``; the exported vehicle's
is ``glider_vehicle``, const): one build serves a vehicle whose gains are retuned or whose
parameters are re-identified in the field, without recompiling. ``make BAKED=1`` compiles the same
values in as constants instead (the compiler folds them: fewer instructions; a change needs a new
build).
"""

from __future__ import annotations

import ctypes
import hashlib
import json
import math
import subprocess
from collections.abc import Mapping
from dataclasses import dataclass, replace
from functools import cache
from pathlib import Path

import numpy as np

from . import engines
from ._data import packaged_toml, read_toml
from ._manifest import PACKAGE_DIR, REBUILD, manifest, vector
from ._native import function
from .control import (
    APPLIED_SLACK,
    BacksteppingGains,
    RobustGains,
    resolve_gains,
    resolve_robust_gains,
    robust_period,
)
from .errors import ArgumentError, GliderError, ParameterError, StaleLibraryError, SteadyStateError
from .observer import ObserverGains, check_observer_period
from .outputs import RUN_MANIFEST, OutputDir, read_run_record
from .params import Params, load_params
from .pid import PIDGains

SOURCE_DIRS = (PACKAGE_DIR / "_export", PACKAGE_DIR.parent / "generated" / "export")
"""Where the export's generated sources are: inside an installed package, or in the checkout."""
DEFAULT_DT = 0.02
"""s; the control period of the exported loop (50 Hz)."""
DOUBLE_RTOL = 1e-12
"""The double build against the package: per output block, max |error| <= 1e-12 max |value|."""
FLOAT32_RTOL, FLOAT32_ATOL = 1e-4, 1e-5
"""The float32 build against the package (on the same, float-representable inputs): per output
block, max |error| <= 1e-4 max |value| + 1e-5 (in the block's SI units: m, rad, m/s, kg...), the
flags and the status exactly. Why: the unit roundoff of float is 6e-8, and a law is a chain of
about a thousand operations with divisions by the coefficients f_ij and differences of nearby
terms (zeta = rate + k error nearly cancels once the robot tracks), so errors of 1e-6 relative are
expected. The worst error measured (host and emulated Cortex-M4, golden cases and the 150-period
sequences) uses 7 % of the bound for the exact and simplified laws, 19 % for the robust law (the
zeta of a law case), and 1e-5 in SI units is far below what an actuator resolves (0.01 g of
buoyancy, 10 um of movable mass, 0.6 mdeg of tail)."""
LAW_CASES_PER_SCENARIO = 10
SEQUENCE_PERIODS = 150
NAN_PERIOD = 60
"""The golden sequences hold this many periods (3 s at 50 Hz, from the start: the transient,
with saturated inputs); period 60 has a non-finite measurement."""
SEED = 20261214
SKIP_APPLIED_EVERY = 7
NAN_APPLIED_PERIOD = 89
OUTSIDE_APPLIED_PERIOD = 120
"""The two-phase golden sequence reports the applied input every period but one in
``SKIP_APPLIED_EVERY`` (the next control step then takes the command), a non-finite one at
period ``NAN_APPLIED_PERIOD`` and one beyond the limits at ``OUTSIDE_APPLIED_PERIOD`` (refused:
the same)."""
SPIKE_PERIOD = 140
"""At this period of the PID's golden sequence a gyro spikes (w2 with |w2| dt = 8): the observer
holds."""
MAX_RATE_STEP = 2.0
"""``|w| dt`` beyond which the library's observer holds a measurement (its RK4 step cannot take it;
``glider_robot.c``'s ``rates_steppable``)."""
STATUS_ENOSTEP, STATUS_EINVAL = -5, -1
MEMORY_BLOCKS = (("started", 1), ("d_hat", 3), ("zeta_hat", 3), ("d_pred", 12), ("last", 12),
                 ("m0_shed", 1), ("m0_ratio", 1), ("m0_ref_last", 1),
                 ("bias", 10))
"""The robust law's memory (vector ``robust_local``) as the golden test compares it."""
EXACT_BLOCKS = {"flags", "started", "status", "applied"}
"""The golden test's blocks that must match exactly (the others: within the bound)."""
LAW_BLOCKS = (("u", 3), ("u_raw", 3), ("errors", 5), ("rates", 5), ("zeta", 3), ("lyapunov", 2),
              ("F", 15), ("flags", 8))
"""The blocks of a law case's output (the robust law's add ``x_seen``, its memory and the status)."""
REF_WIDTH = 15
"""A reference row of the golden vectors, as ``glider_reference``: pose[4], pose_dot[4],
pose_ddot[4], u[3] (a law case's row is x[12], then this, then the robust law's memory and the
applied input)."""


@dataclass(frozen=True)
class ExportResult:
    """What :func:`export_c` wrote.

    Attributes
    ----------
    path : Path
        The output folder.
    vehicle : str
        The vehicle's name.
    law : str
        The backstepping law.
    precision : str
        ``double`` or ``float``.
    files : tuple of str
        The files of the library, relative to ``path``.
    """

    path: Path
    vehicle: str
    law: str
    precision: str
    files: tuple[str, ...]


def source_dir() -> Path:
    """The folder of the export's generated sources (``generated/export`` or its installed copy)."""
    for folder in SOURCE_DIRS:
        if (folder / "manifest.json").is_file():
            return folder
    raise GliderError(f"the embedded export's sources are missing (looked in "
                      f"{', '.join(str(d) for d in SOURCE_DIRS)}): reinstall the package, or run "
                      "`make generate` in a checkout")


@cache
def export_manifest() -> dict:
    """The export's manifest, checked against the compiled library and against its files."""
    folder = source_dir()
    text = (folder / "manifest.json").read_text(encoding="ascii")
    expected = manifest().get("export", {}).get("sha256")
    if hashlib.sha256(text.encode("ascii")).hexdigest() != expected:
        raise StaleLibraryError(f"{folder}/manifest.json is not the export the compiled library was "
                                f"generated with; {REBUILD}")
    data = json.loads(text)
    for name, digest in data["files"].items():
        path = folder / name
        if not path.is_file() or hashlib.sha256(path.read_bytes()).hexdigest() != digest:
            raise StaleLibraryError(f"{path} is missing or differs from the export's manifest "
                                    "(edited by hand?): run `make generate`")
    return data


def export_laws() -> list[str]:
    """The backstepping laws the export offers (every law the derivation registers)."""
    return sorted(export_manifest()["laws"])


def _check_vehicle(params: Params) -> None:
    if params.configuration != "paper":
        inputs = ", ".join(params.input_names)
        raise ArgumentError(f"--vehicle {params.name}: a {params.configuration} vehicle (inputs "
                            f"{inputs}); the export has the laws and the observer of the paper "
                            "configuration only (inputs m0, rp1, delta)")


def _c_real(value: float, single: bool) -> str:
    """A C literal of ``value`` (already float-representable for a single-precision build)."""
    if math.isnan(value):
        return "NAN"
    # the shortest decimal that reads back as the same float (or double): 9.81f, not 9.8100004f
    text = str(np.float32(value)) if single else repr(float(value))
    if "e" not in text and "." not in text and "inf" not in text:
        text += ".0"
    text += "f" if single else ""
    return f"({text})" if text.startswith("-") else text


MIN_DT = 1e-3
"""The shortest control period an export takes (s): its golden runs fly every packaged scenario."""


def _c_safe(text: object) -> str:
    """``text`` as it may stand in a C string literal or comment: printable ASCII, no quote or
    backslash, no comment delimiter (a vehicle's name, its file's path, a unit: '?' for the rest)."""
    out = "".join(c if " " <= c <= "~" and c not in '"\\' else "?" for c in str(text))
    return out.replace("*/", "*?").replace("/*", "?*")


def _rounder(single: bool):
    if single:
        def rounded(a):
            with np.errstate(over="ignore"):        # beyond a float: inf, refused by export_c
                return np.asarray(a, dtype=np.float64).astype(np.float32).astype(np.float64)

        return rounded
    return lambda a: np.asarray(a, dtype=np.float64).copy()


def _units(params: Params) -> dict[str, str]:
    """Unit of each parameter and limit, from the vehicle file (documentation only)."""
    try:
        data = read_toml(params.source, ParameterError)
    except ParameterError:
        return {}
    units = {k: str(v.get("unit", "")) for k, v in data.get("parameters", {}).items()
             if isinstance(v, dict)}
    for name, entry in data.get("limits", {}).items():
        if isinstance(entry, dict):
            units[f"{name}_min"] = units[f"{name}_max"] = str(entry.get("unit", ""))
    return units


@dataclass(frozen=True)
class _Constants:
    """The constant vectors of the export, rounded as the library sees them."""

    p: np.ndarray
    gains: np.ndarray
    obs_gains: np.ndarray
    pid_gains: np.ndarray
    dt: float
    robust_gains: np.ndarray | None = None


def _config_values(constants: _Constants) -> list[tuple[str, str, np.ndarray, tuple[str, ...]]]:
    """The config struct's fields in order: name, baked tag, values, entry names."""
    robust = ([("robust_gains", "ROBUST", constants.robust_gains, vector("robust_gains"))]
              if constants.robust_gains is not None else [])
    return [("p", "P", constants.p, vector("params")),
            ("gains", "GAINS", constants.gains, vector("gains")),
            ("obs_gains", "OBS", constants.obs_gains, vector("obs_gains")),
            ("pid_gains", "PID", constants.pid_gains, vector("pid_gains")),
            *robust,
            ("dt", "DT", np.array([constants.dt]), ("dt",))]


def _gain_units() -> dict[str, str]:
    table = packaged_toml("controllers.toml")
    units = {k: v.get("unit", "") for k, v in table["backstepping"].items() if isinstance(v, dict)}
    units.update({k: v.get("unit", "") for k, v in table["observer"].items() if isinstance(v, dict)})
    units.update({k: v.get("unit", "") for k, v in table["robust"].items() if isinstance(v, dict)})
    units["dead_reckoning"] = "0/1"
    units.update({f"{c}_{g}": u for c in ("z_e", "xi", "psi_e")
                  for g, u in (("kp", "per error"), ("ki", "per error s"), ("kd", "per error/s"))})
    units["dt"] = "s"
    return units


def _vehicle_source(params: Params, constants: _Constants, single: bool, what: str) -> str:
    """``glider_vehicle.c``: the exported vehicle's ``glider_config`` (const)."""
    units = {**_units(params), **_gain_units()}
    blocks = []
    for field, _, values, names in _config_values(constants):
        if field == "dt":
            blocks.append(f"    {_c_real(values[0], single)}  /* dt (s) */")
            continue
        rows = [f"        {_c_real(v, single)},  /* {n} ({_c_safe(units.get(n, '-') or '-')}) */"
                for n, v in zip(names, values, strict=True)]
        blocks.append(f"    {{  /* {field} */\n" + "\n".join(rows) + "\n    },")
    return (f"/*\n * glider_vehicle.c - {what}.\n * Written by `glider export c` from the vehicle "
            f"file and the gains (data only; see glider_robot.h for the meaning of each entry).\n"
            " */\n#include \"glider_robot.h\"\n\nconst glider_config glider_vehicle = {\n"
            + "\n".join(blocks) + "\n};\n")


def _config_header(law: str, law_function: str, update_function: str | None, constants: _Constants,
                   single: bool, vehicle: str) -> str:
    """``glider_robot_config.h``: precision, law (and its memory's update), the baked literals."""
    real = "float" if single else "double"
    lines = [
        "/*",
        f" * glider_robot_config.h - this export's build: vehicle {vehicle}, law {law}, {real}.",
        " * Written by `glider export c` (data only). GLIDER_BAKED=1 (make BAKED=1, or -D) compiles",
        " * the GLIDER_BAKED_* values below into the generated functions as constants.",
        " */",
        "#ifndef GLIDER_ROBOT_CONFIG_H", "#define GLIDER_ROBOT_CONFIG_H", "",
        f"#define GLIDER_SINGLE {int(single)}", f"#define GLIDER_REAL {real}",
        f'#define GLIDER_REAL_NAME "{real}"', "#ifndef GLIDER_BAKED", "#define GLIDER_BAKED 0",
        "#endif", f'#define GLIDER_VEHICLE_NAME "{vehicle}"', f'#define GLIDER_LAW_NAME "{law}"',
        f"#define GLIDER_LAW_FN {law_function}", f'#define GLIDER_LAW_HEADER "{law_function}.h"',
        f"#define GLIDER_LAW_SZ_ARG {law_function}_SZ_ARG",
        f"#define GLIDER_LAW_SZ_RES {law_function}_SZ_RES",
        "/* 1: the law has memory (the robust law), advanced after the period by GLIDER_UPDATE_FN */",
        f"#define GLIDER_ROBUST {int(update_function is not None)}"]
    if update_function is not None:
        lines += [f"#define GLIDER_UPDATE_FN {update_function}",
                  f'#define GLIDER_UPDATE_HEADER "{update_function}.h"',
                  f"#define GLIDER_UPDATE_SZ_ARG {update_function}_SZ_ARG",
                  f"#define GLIDER_UPDATE_SZ_RES {update_function}_SZ_RES"]
    lines += ["", "/* The exported vehicle's values as literals (the same as glider_vehicle.c). */"]
    for _, tag, values, names in _config_values(constants):
        lines += [f"#define GLIDER_BAKED_{tag}_{i} {_c_real(v, single)}  /* {n} */"
                  for i, (n, v) in enumerate(zip(names, values, strict=True))]
    lines += ["", "#endif /* GLIDER_ROBOT_CONFIG_H */", ""]
    return "\n".join(lines)


def _table(name: str, rows: list[np.ndarray], comment: str) -> str:
    body = ",\n".join("    {" + ", ".join(_c_real(v, False) for v in row) + "}" for row in rows)
    return (f"/* {comment} */\nstatic const double {name}[{len(rows)}][{len(rows[0])}] = {{\n"
            f"{body}\n}};\n")


def _vector(name: str, values: np.ndarray, comment: str) -> str:
    return (f"/* {comment} */\nstatic const double {name}[{len(values)}] = {{"
            + ", ".join(_c_real(v, False) for v in values) + "};\n")


class _Oracle:
    """The library's calls, composed in Python from the package's own compiled functions in the
    order of ``glider_robot.c`` (the source of the golden vectors). An instance of the library is a
    dict here (``start``); ``control_step`` and ``applied`` mirror ``glider_control_step`` and
    ``glider_control_applied``, with the same status bits."""

    def __init__(self, law_function: str, update_function: str | None, c: _Constants) -> None:
        self.c = c
        self.robust = update_function is not None
        dt = np.array([c.dt])
        if self.robust:
            self.law = function(law_function, p=c.p, gains=c.gains, robust_gains=c.robust_gains,
                                dt=dt)
            self.update = function(update_function, robust_gains=c.robust_gains, p=c.p, dt=dt)
        else:
            self.law = function(law_function, p=c.p, gains=c.gains)
        self.pid = function("glider_pid", gains=c.gains, pid_gains=c.pid_gains, p=c.p, dt=dt)
        self.estimate = function("glider_observer_estimate_local", obs_gains=c.obs_gains)
        self.step = function("glider_observer_step_local", p=c.p, obs_gains=c.obs_gains, h=dt)
        self.flag = vector("flags").index("non_finite")
        self.started = vector("robust_local").index("started")
        limits = np.asarray(c.p)[[vector("params").index(f"{n}_{b}") for n in ("m0", "rp1", "delta")
                                  for b in ("min", "max")]]
        slack = APPLIED_SLACK * (limits[1::2] - limits[0::2])     # what glider_control_applied takes
        self.lower, self.upper = limits[0::2] - slack, limits[1::2] + slack

    def law_outputs(self, x, ref, memory=None) -> dict[str, np.ndarray]:
        """``glider_law`` (``glider_robust_law`` with its memory and the reference's input),
        without the guard; ``ref`` is a reference row (:data:`REF_WIDTH`: pose, pose_dot,
        pose_ddot, u)."""
        extra = {"robust_state": memory, "u_ref": ref[12:15]} if self.robust else {}
        out = self.law.evaluate(x=x, pd=ref[0:4], dpd=ref[4:8], ddpd=ref[8:12], **extra)
        return {k: v.ravel(order="F") for k, v in out.items()}

    def advance(self, memory, x, zeta, table, u, u_ref) -> tuple[np.ndarray, int]:
        """``glider_robust_advance``: the memory after the period and the status bit."""
        nxt = self.update.evaluate(robust_state=memory, x=x, zeta=zeta,
                                   F=np.reshape(table, (3, 5), order="F"), u=u,
                                   u_ref=u_ref)["robust_state_next"]
        return nxt, 0 if nxt[self.started] != 0 else 4

    def start(self, controller: str, init: np.ndarray) -> dict:
        """``glider_init`` from ``init`` = y0[9], v0[3]."""
        return {"controller": controller, "anchor": init[0:3].copy(),
                "r_hat": np.r_[np.zeros(3), init[9:12]],
                "pid_state": np.zeros(len(vector("pid_state"))),
                "robust": np.zeros(len(vector("robust_local"))), "pending": None}

    def applied(self, g: dict, u: np.ndarray) -> int:
        """``glider_control_applied``."""
        if g["pending"] is None:
            return STATUS_ENOSTEP
        lower, upper = self.lower, self.upper
        if not np.isfinite(u).all() or not ((lower <= u) & (u <= upper)).all():
            return STATUS_EINVAL
        y, _, x, zeta, table, u_ref = g["pending"]
        status = 0
        steppable = (np.abs(y[6:9]) * self.c.dt <= MAX_RATE_STEP).all()
        r_next = self.step.evaluate(r_hat=g["r_hat"], anchor=g["anchor"], y=y, u=u)["r_hat_next"]
        if steppable and np.isfinite(r_next).all() and np.isfinite(y[0:3]).all():
            g["r_hat"], g["anchor"] = r_next, y[0:3].copy()
        else:
            status |= 2
        if self.robust and g["controller"] == "bc":
            g["robust"], bit = self.advance(g["robust"], x, zeta, table, u, u_ref)
            status |= bit
        g["pending"] = None
        return status

    def control_step(self, g: dict, y: np.ndarray, ref: np.ndarray) -> tuple[dict, int]:
        """``glider_control_step``: the output (u, x_hat, flags, x_seen...) and the status."""
        status = self.applied(g, g["pending"][1]) if g["pending"] is not None else 0
        x_hat = self.estimate.evaluate(r_hat=g["r_hat"], anchor=g["anchor"], y=y)["x_hat"]
        if g["controller"] == "pid":
            out = self.pid.evaluate(x=x_hat, pd=ref[0:4], dpd=ref[4:8], pid_state=g["pid_state"])
            out.update(x_seen=x_hat, F=np.zeros(15))
        else:
            out = self.law_outputs(x_hat, ref, g["robust"])
        u, flags = out["u"].copy(), out["flags"].copy()
        if flags[self.flag]:
            status |= 1
        if not np.isfinite(u).all():
            u, flags[self.flag], status = np.zeros(3), 1.0, status | 1
        if g["controller"] == "pid":
            if np.isfinite(out["pid_state_next"]).all():
                g["pid_state"] = out["pid_state_next"]
            else:
                status |= 2
        g["pending"] = (y.copy(), u, x_hat, out["zeta"], out["F"], ref[12:15].copy())
        return {**out, "u": u, "flags": flags, "x_hat": x_hat}, status

    def row(self, g: dict, out: dict, status: int, applied: int) -> np.ndarray:
        """One period of a golden sequence (the blocks of :func:`_sequence_blocks`)."""
        parts = [out["u"], out["x_hat"], out["flags"], g["r_hat"], g["anchor"], g["pid_state"],
                 [status], [applied]]
        if self.robust:
            parts += [out.get("x_seen", out["x_hat"]), g["robust"]]
        return np.concatenate(parts)

    def sequence(self, controller: str, init: np.ndarray, ys: np.ndarray, refs: np.ndarray,
                 applied: np.ndarray | None = None) -> list[np.ndarray]:
        """The rows after each period: ``glider_step`` (``applied`` None: status is its return,
        applied 0), or the two-phase step with ``applied[k] = [reported (0/1), u_applied[3]]``
        (status: the control step's return, applied: ``glider_control_applied``'s, 0 if not
        called)."""
        g = self.start(controller, init)
        rows = []
        for k, (y, ref) in enumerate(zip(ys, refs, strict=True)):
            out, status = self.control_step(g, y, ref)
            if applied is None:
                status |= self.applied(g, out["u"])
                rows.append(self.row(g, out, status, 0))
            else:
                done = self.applied(g, applied[k, 1:4]) if applied[k, 0] else 0
                rows.append(self.row(g, out, status, done))
        return rows


def _law_blocks(robust: bool) -> list[tuple[str, int]]:
    """The blocks of a law case's output row (test/test_golden.c reads them in this order)."""
    return [*LAW_BLOCKS, *([("x_seen", 12), *MEMORY_BLOCKS, ("status", 1)] if robust else [])]


def _block_tables(prefix: str, blocks: list[tuple[str, int]]) -> list[str]:
    """C tables of a row's blocks for test/test_golden.c: count, width, names, sizes, exactness."""
    def array(kind: str, name: str, values) -> str:
        return f"static const {kind} golden_{prefix}_{name}[] = {{{', '.join(values)}}};"
    upper = prefix.upper()
    return [f"#define GOLDEN_N_{upper}_BLOCKS {len(blocks)}",
            f"#define GOLDEN_{upper}_WIDTH {sum(size for _, size in blocks)}",
            array("char *const", "names", (f'"{n}"' for n, _ in blocks)),
            array("int", "sizes", (str(s) for _, s in blocks)),
            array("int", "exact", (str(int(n in EXACT_BLOCKS)) for n, _ in blocks))]


def _sequence_blocks(robust: bool) -> list[tuple[str, int]]:
    """The blocks of a golden sequence's row (test/test_golden.c reads them in this order)."""
    blocks = [("u", 3), ("x_hat", 12), ("flags", 8), ("r_hat", 6), ("anchor", 3), ("pid_state", 7),
              ("status", 1), ("applied", 1)]
    return blocks + ([("x_seen", 12), *MEMORY_BLOCKS] if robust else [])


def _runs(params: Params, law: str, gains, obs_gains, pid_gains, robust_gains, dt: float):
    """Closed-loop runs of the package on the vehicle's packaged scenarios (the golden inputs)."""
    from .loops import LoopSpec
    from .prepare import RunOptions, prepare
    from .results import SimulationResult
    from .scenario import load_scenario, packaged_scenarios

    scenarios = packaged_scenarios(params)
    if not scenarios:
        raise ArgumentError(f"--vehicle {params.name}: no packaged scenario fits its inputs")
    shortest = min(load_scenario(name).duration for name in scenarios)
    if SEQUENCE_PERIODS * dt > shortest:
        raise ArgumentError(f"--dt {dt:g}: the golden sequences hold {SEQUENCE_PERIODS} control "
                            f"periods of the golden scenarios, the shortest {shortest:g} s long (dt "
                            f"at most {shortest / SEQUENCE_PERIODS:g} s)")
    runs = {}
    for loop in (LoopSpec("bc", law, "observer"), LoopSpec("pid", None, "observer", pid_gains.name)):
        pid = loop.controller == "pid"
        for name in scenarios[:1] if pid else scenarios:  # the PID's sequence uses the first only
            setup = prepare(name, loop, RunOptions(
                params=params, gains=gains, dt=dt, observer_gains=obs_gains,
                pid_gains=pid_gains if pid else None,
                robust_gains=robust_gains if not pid and law == "robust" else None))
            result = SimulationResult.from_records(setup, *engines.run(setup))
            if result.status != "ok":      # the golden vectors are cut from whole runs
                raise ArgumentError(f"--dt {dt:g}: the closed loop {loop.label} diverges on the "
                                    f"golden scenario {name}: {result.message}")
            runs[loop.controller, name] = (result, setup)
    return scenarios, runs


def _copy_inputs(setup, n: int) -> np.ndarray:
    """The copy's input over the first ``n`` periods of a run (the reference's ``u``)."""
    u = np.asarray(setup.u_copy, dtype=float)
    return np.array(u[:n]) if u.ndim == 2 else np.tile(u, (n, 1))


def _measurements(result, setup, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The first ``n`` periods of a run as the library sees them: measurements, references
    (pose, pose_dot, pose_ddot and the copy's input u) and the first measurement with the first
    velocity estimate."""
    measure, start = function("glider_measure"), function("glider_observer_start")
    b = result.blocks
    ys = np.array([measure.evaluate(x=b["x"][k], noise=setup.noise[k])["y"] for k in range(n)])
    refs = np.concatenate([b["pose"][:n], b["pose_dot"][:n], b["pose_ddot"][:n],
                           _copy_inputs(setup, n)], axis=1)
    z0 = start.evaluate(x=setup.start, noise=setup.noise[0], init_error=setup.init_error)["z_hat"]
    return ys, refs, np.concatenate([ys[0], z0[3:6]])


def _robust_law_cases(oracle: _Oracle, scenarios, runs, rng, q, limits) -> tuple[list, list]:
    """Law cases of the robust law: at seeded periods of each scenario's run, replayed with the
    package's functions so that its memory is the one it had there; the applied input is the
    command or a perturbed one (alternately), and the memory's update is checked with it."""
    law_in, law_out = [], []
    for name in scenarios:
        result, setup = runs["bc", name]
        n = result.blocks["x"].shape[0]
        picks = [0, *sorted(rng.choice(np.arange(1, n), LAW_CASES_PER_SCENARIO - 1, replace=False))]
        ys, refs, init = _measurements(result, setup, picks[-1] + 1)
        g = oracle.start("bc", init)
        for k in range(picks[-1] + 1):
            memory = g["robust"].copy()
            out, _ = oracle.control_step(g, ys[k], refs[k])
            if k in picks:
                u = out["u"]
                if len(law_in) % 2:
                    u = np.clip(u + rng.normal(0, 0.05, 3) * (limits.upper - limits.lower),
                                limits.lower, limits.upper)
                law_in.append(q(np.concatenate([out["x_hat"], refs[k], memory, u])))
            oracle.applied(g, out["u"])
    bad = law_in[1].copy()
    bad[5] = math.nan  # psi: the safe input, and the memory restarts
    law_in.append(bad)
    n_memory = len(vector("robust_local"))
    for row in law_in:
        at = 12 + REF_WIDTH
        x, ref, memory, u = row[0:12], row[12:at], row[at:at + n_memory], row[at + n_memory:at + n_memory + 3]
        out = oracle.law_outputs(x, ref, memory)
        status = 1 if out["flags"][oracle.flag] else 0
        nxt, bit = oracle.advance(memory, x, out["zeta"], out["F"], u, ref[12:15])
        law_out.append(np.concatenate([out[k] for k in ("u", "u_raw", "errors", "rates", "zeta",
                                                        "lyapunov", "F", "flags", "x_seen")]
                                      + [nxt, [status | bit]]))
    return law_in, law_out


def _golden_source(params: Params, law: str, law_function: str, update_function: str | None,
                   c: _Constants, gains, obs_gains, pid_gains, robust_gains, single: bool) -> str:
    """``test/golden_vectors.h``: law cases and three sequences (backstepping and PID with
    ``glider_step``, backstepping with the two-phase step) from the package's functions."""
    from .field import Actuators

    q = _rounder(single)
    oracle = _Oracle(law_function, update_function, c)
    scenarios, runs = _runs(params, law, gains, obs_gains, pid_gains, robust_gains, c.dt)
    rng = np.random.default_rng(SEED)
    if oracle.robust:
        law_in, law_out = _robust_law_cases(oracle, scenarios, runs, rng, q, params.limits)
    else:
        law_in, law_out = [], []
        for name in scenarios:
            result, setup = runs["bc", name]
            b = result.blocks
            n = b["x"].shape[0]
            picks = [0, *sorted(rng.choice(np.arange(1, n), LAW_CASES_PER_SCENARIO - 1,
                                           replace=False))]
            u_copy = _copy_inputs(setup, n)
            for k in picks:
                law_in.append(q(np.concatenate([b["x_hat"][k], b["pose"][k], b["pose_dot"][k],
                                                b["pose_ddot"][k], u_copy[k]])))
        bad = law_in[1].copy()
        bad[5] = math.nan  # psi: the safe input
        law_in.append(bad)
        for row in law_in:
            out = oracle.law_outputs(row[0:12], row[12:12 + REF_WIDTH])
            law_out.append(np.concatenate([out[k] for k in ("u", "u_raw", "errors", "rates", "zeta",
                                                            "lyapunov", "F", "flags")]))
    sequences = {}
    for controller in ("bc", "pid"):
        result, setup = runs[controller, scenarios[0]]
        n = min(SEQUENCE_PERIODS, result.blocks["x"].shape[0])
        ys, refs, init = (q(a) for a in _measurements(result, setup, n))
        ys[NAN_PERIOD, 5 if controller == "bc" else 2] = math.nan
        if controller == "pid":        # (the robust law's filter turns a spike into a transient
            ys[SPIKE_PERIOD, 7] = 8.0 / c.dt     # whose float32 rounding the bound does not cover)
        sequences[controller] = (init, ys, refs, oracle.sequence(controller, init, ys, refs))
    # the two-phase step: the applied input is the command through the vehicle's actuators (rate
    # limits; a lag where it has none), reported every period but some, once non-finite
    init, ys, refs, _ = sequences["bc"]
    actuators = Actuators.of(params)
    if actuators.is_ideal:
        actuators = Actuators(tau=(0.5, 0.5, 0.5))
    actuate = function("glider_actuate", actuators=actuators.array(c.dt), p=params)
    g, applied, rows = oracle.start("bc", init), np.zeros((len(ys), 4)), []
    position = np.clip(0.0, params.limits.lower, params.limits.upper)
    for k, (y, ref) in enumerate(zip(ys, refs, strict=True)):
        out, status = oracle.control_step(g, y, ref)
        position = actuate.evaluate(position=position, command=out["u"])["next"]
        reported = (k % SKIP_APPLIED_EVERY != SKIP_APPLIED_EVERY - 1
                    or k in (NAN_APPLIED_PERIOD, OUTSIDE_APPLIED_PERIOD))   # the refusals are reported
        applied[k] = [float(reported), *q(position)]
        if k == NAN_APPLIED_PERIOD:
            applied[k, 1 + k % 3] = math.nan
        if k == OUTSIDE_APPLIED_PERIOD:
            applied[k, 1] = 1.5 * params.limits.upper[0]
        done = oracle.applied(g, applied[k, 1:4]) if applied[k, 0] else 0
        rows.append(oracle.row(g, out, status, done))
    sequences["two"] = (init, ys, refs, rows)
    rtol, atol = (FLOAT32_RTOL, FLOAT32_ATOL) if single else (DOUBLE_RTOL, 0.0)
    blocks, law_blocks = _sequence_blocks(oracle.robust), _law_blocks(oracle.robust)
    memory = f" robust_state[{len(vector('robust_local'))}] u_applied[3]"
    law_inputs = "x[12] pose[4] pose_dot[4] pose_ddot[4] u_ref[3]" + (memory if oracle.robust else "")
    law_outputs = ("u u_raw errors rates zeta lyapunov F (column-major) flags" + (
        " x_seen robust_state_next status" if oracle.robust else ""))
    parts = [
        "/*", " * golden_vectors.h - what the glider package's own compiled functions give on these",
        f" * inputs (vehicle {_c_safe(params.name)}, law {law}); written by `glider export c`. The "
        "inputs come",
        f" * from the package's closed-loop runs ({', '.join(scenarios)}, with the observer) and are",
        " * " + ("rounded to float, as the library sees them." if single else "doubles."),
        " */", "#ifndef GOLDEN_VECTORS_H", "#define GOLDEN_VECTORS_H", "#include <math.h>", "",
        f"/* The bound: {'float32' if single else 'double'} (glider/export.py). */",
        f"static const double golden_rtol = {rtol!r};", f"static const double golden_atol = {atol!r};",
        f"#define GOLDEN_N_LAW {len(law_in)}",
        f"#define GOLDEN_LAW_MEMORY {12 + REF_WIDTH}  /* a law case's memory: after x[12] and the "
        "reference */",
        f"/* a law case's output row: {' '.join(f'{n}[{s}]' for n, s in law_blocks)} */",
        *_block_tables("law", law_blocks),
        f"/* a sequence's row: {' '.join(f'{n}[{s}]' for n, s in blocks)} */",
        *_block_tables("seq", blocks),
        f"#define GOLDEN_N_BLOCKS_MAX {max(len(blocks), len(law_blocks))}",
        _table("golden_law_in", law_in, f"law cases: {law_inputs}; the last has psi = NaN"),
        _table("golden_law_out", law_out, law_outputs)]
    labels = {"bc": "backstepping, glider_step", "pid": "PID, glider_step",
              "two": "backstepping, glider_control_step + glider_control_applied"}
    for key, label in labels.items():
        init, ys, refs, rows = sequences[key]
        parts += [f"#define GOLDEN_N_{key.upper()} {len(ys)}",
                  _vector(f"golden_{key}_init", init, f"{label}: the first measurement y0[9] "
                          "and the first velocity estimate v0[3]"),
                  _table(f"golden_{key}_y", list(ys), f"{label}: the measurement of each "
                         f"period (period {NAN_PERIOD} has a NaN)"),
                  _table(f"golden_{key}_ref", list(refs), f"{label}: pose[4] pose_dot[4] "
                         "pose_ddot[4] u[3] of each period"),
                  _table(f"golden_{key}_out", rows, f"{label}: the row after each period")]
    parts.append(_table("golden_two_applied", list(applied), "two-phase: reported (0/1) and the "
                        f"applied input [3] of each period (period {NAN_APPLIED_PERIOD}: "
                        "non-finite, refused)"))
    parts.append("#endif\n")
    return "\n".join(parts)


def _example_header(params: Params, single: bool) -> str:
    """``example/example_glide.h``: the vehicle's steady glide, the example's reference."""
    from .model import steady_state

    q = _rounder(single)
    hi = params.limits.upper
    u = np.array([0.5 * hi[0], 0.5 * hi[1], 0.0])
    try:
        s = steady_state(params, u)
        x = s.x
        note = f"the steady glide at m0 = {u[0]:g} kg, rp1 = {u[1]:g} m, delta = 0"
    except SteadyStateError:
        x, note = np.zeros(12), "no steady glide found at half the upper limits: zeros"
    pose = function("glider_pose", p=params).evaluate(x=x, u=u)
    values = {"pose": q(pose["pose"]), "pose_dot": q(pose["pose_dot"]), "input": q(u),
              "velocity": q(x[6:9]),
              "measurement": q(np.concatenate([x[0:6], x[9:12]]))}
    lines = [f"/* example_glide.h - {note} (vehicle {_c_safe(params.name)}); written by "
             "`glider export c`. */",
             "#ifndef EXAMPLE_GLIDE_H", "#define EXAMPLE_GLIDE_H", '#include "glider_robot.h"']
    for name, v in values.items():
        lines.append(f"static const glider_real example_glide_{name}[{len(v)}] = {{"
                     + ", ".join(_c_real(a, single) for a in v) + "};")
    lines += ["#endif", ""]
    return "\n".join(lines)


def _readme(template: str, params: Params, law: str, single: bool, pid_gains: PIDGains) -> str:
    fills = {"@VEHICLE@": params.name, "@VEHICLE_FILE@": params.source, "@LAW@": law,
             "@PRECISION@": "float (single precision)" if single else "double",
             "@PID_GAINS@": pid_gains.name, "@LAWS@": ", ".join(export_laws())}
    for key, value in fills.items():
        template = template.replace(key, value)
    return template


def export_c(out: str | Path, vehicle: str | Path | Params | None = None, law: str = "exact",
             float32: bool = False, pid_gains: str = "paper", dt: float = DEFAULT_DT,
             gains: BacksteppingGains | Mapping[str, float] | None = None,
             observer_gains: ObserverGains | None = None,
             robust_gains: RobustGains | None = None,
             command: list[str] | None = None) -> ExportResult:
    """Write the standalone C library for one vehicle and law into ``out``.

    Parameters
    ----------
    out : str or Path
        The output folder (an :class:`~glider.outputs.OutputDir`: locked, atomic, with a manifest).
    vehicle : str, Path or Params, optional
        A packaged vehicle, a vehicle file or loaded parameters (default: the stand-in). Only the
        paper configuration (inputs m0, rp1, delta) has the exported laws and observer.
    law : str
        A backstepping law the derivation registers (:func:`export_laws`: ``exact``,
        ``simplified``, ``robust``...). The robust law has memory: the library keeps it in the
        instance and offers the two-phase step (``glider_control_step``, then
        ``glider_control_applied`` with the input the actuators applied).
    float32 : bool
        Single precision (for an FPU without doubles, e.g. a Cortex-M4F) instead of double.
    pid_gains : str
        The packaged PID gain set of the PID baseline (``paper`` or ``retuned``).
    dt : float
        The control period (s).
    gains : BacksteppingGains or mapping, optional
        Backstepping gains (default: the packaged ones; a mapping overrides some of them).
    observer_gains : ObserverGains, optional
        Observer gains (default: the packaged ones, x and y measured).
    robust_gains : RobustGains, optional
        The robust law's settings (default: the packaged ones; used by ``law="robust"`` only).
    command : list of str, optional
        The command line, recorded in the folder's manifest.

    Returns
    -------
    ExportResult
    """
    meta = export_manifest()
    laws = meta["laws"]
    if law not in laws:
        raise ArgumentError(f"--law {law!r}: the derivation registers the laws {sorted(laws)}")
    params = vehicle if isinstance(vehicle, Params) else load_params(vehicle)
    _check_vehicle(params)
    if isinstance(dt, bool) or not isinstance(dt, (int, float)) or not (math.isfinite(dt) and dt > 0):
        raise ArgumentError(f"dt must be a positive number of seconds, got {dt!r}")
    check_observer_period(dt)
    if dt < MIN_DT:
        raise ArgumentError(f"dt must be at least {MIN_DT:g} s (the golden runs fly every packaged "
                            f"scenario at it), got {dt!r}")
    gains = resolve_gains(gains).validate()      # as simulate: a set, a mapping of overrides, None
    obs = (observer_gains or ObserverGains.default()).validate()
    pid = PIDGains.load(pid_gains)
    law_function, update_function = laws[law], meta.get("updates", {}).get(law)
    if robust_gains is not None and update_function is None:
        raise ArgumentError(f"robust_gains: the {law} law has no such settings (only the robust law)")
    robust = resolve_robust_gains(robust_gains) if update_function else None
    if robust is not None:
        robust_period(dt, robust)
    single = bool(float32)
    precision = "f32" if single else "f64"
    q = _rounder(single)
    constants = _Constants(q(params.array()), q(gains.array()), q(obs.array()), q(pid.array()),
                           float(q([dt])[0]), None if robust is None else q(robust.array()))
    raw = _Constants(params.array(), gains.array(), obs.array(), pid.array(), float(dt),
                     None if robust is None else robust.array())
    for (field, _, values, names), (_, _, exact, _) in zip(_config_values(constants), _config_values(raw),
                                                          strict=True):
        for name, before, after in zip(names, exact, values, strict=True):
            if math.isfinite(before) and not math.isfinite(after):
                raise ArgumentError(f"{field}.{name} = {before:g} does not fit in a float (at most "
                                    f"{float(np.finfo(np.float32).max):.4g}): export it as double")
    folder = source_dir()
    template = {p.relative_to(folder / "template").as_posix(): p
                for p in sorted((folder / "template").rglob("*")) if p.is_file()}
    generated = [law_function, *([update_function] if update_function else []), *meta["observer"],
                 meta["pid"]]
    what = (f"vehicle {_c_safe(params.name)} ({_c_safe(params.source)}), law {law}, "
            f"{'float' if single else 'double'}")
    texts = {
        "glider_robot_config.h": _config_header(law, law_function, update_function, constants,
                                                single, _c_safe(params.name)),
        "glider_vehicle.c": _vehicle_source(params, constants, single, what),
        "example/example_glide.h": _example_header(params, single),
        "test/golden_vectors.h": _golden_source(params, law, law_function, update_function,
                                                constants, gains, obs, pid, robust, single),
    }
    written = []
    with OutputDir(out, command or ["glider.export.export_c"], {"vehicle": params.source}) as target:
        for relative, path in template.items():
            data = path.read_bytes()
            if relative == "README.md":
                data = _readme(data.decode("utf-8"), params, law, single, pid).encode("utf-8")
            _write_bytes(target.target(relative), data)
            written.append(relative)
        for name in generated:
            for suffix in (".c", ".h"):
                _write_bytes(target.target(name + suffix),
                             (folder / precision / f"{name}{suffix}").read_bytes())
                written.append(name + suffix)
        for relative, text in texts.items():
            _write_bytes(target.target(relative), text.encode("ascii"))
            written.append(relative)
    return ExportResult(Path(out), params.name, law, "float" if single else "double",
                        tuple(sorted(written)))


def _write_bytes(path: Path, data: bytes) -> None:
    from ._io import atomic_path

    with atomic_path(path) as tmp:
        tmp.write_bytes(data)


class HostLibrary:
    """An exported library compiled for this machine (``make shared`` in the export), through
    ctypes: the same calls as the firmware, for software-in-the-loop runs and tests.

    Parameters
    ----------
    path : str or Path
        The export folder (``build/host/libglider_robot.so`` is built there if missing) or the
        shared library itself.
    """

    def __init__(self, path: str | Path) -> None:
        path = Path(path)
        if path.is_dir():
            done = subprocess.run(["make", "-s", "-C", str(path), "shared"], capture_output=True,
                                  text=True)
            if done.returncode:
                last = (done.stderr or done.stdout).strip().splitlines()[-1:]
                raise GliderError(f"`make shared` in {path} failed: {' '.join(last)}")
            path = path / "build" / "host" / "libglider_robot.so"
        self.path = path.resolve()
        # dlopen hands back a library already loaded from the same path, even after a re-export
        # rebuilt it: load a private copy, so that each HostLibrary is the file as it is now
        import shutil
        import tempfile

        with tempfile.TemporaryDirectory(prefix="glider-host-") as scratch:
            private = Path(scratch) / self.path.name
            try:
                shutil.copyfile(self.path, private)
            except OSError as exc:
                raise ArgumentError(f"{self.path} cannot be read: {exc.strerror or exc}") from None
            self._lib = ctypes.CDLL(str(private))       # mapped: the file may go once loaded
        self._lib.glider_build.restype = ctypes.c_char_p
        self.build = self._lib.glider_build().decode("ascii")
        self.law, precision, self.parameters = self.build.split()
        self.robust = hasattr(self._lib, "glider_robust_law")
        real = ctypes.c_float if precision == "float" else ctypes.c_double
        self.dtype = np.float32 if precision == "float" else np.float64
        self.precision = precision
        robust = self.robust

        def arr(kind: str | int):
            return real * (kind if isinstance(kind, int) else len(vector(kind)))

        class Config(ctypes.Structure):
            _fields_ = [("p", arr("params")), ("gains", arr("gains")), ("obs_gains", arr("obs_gains")),
                        ("pid_gains", arr("pid_gains")),
                        *([("robust_gains", arr("robust_gains"))] if robust else []), ("dt", real)]

        class Reference(ctypes.Structure):
            _fields_ = [("pose", arr("pose")), ("pose_dot", arr("pose")), ("pose_ddot", arr("pose")),
                        ("u", arr("input"))]

        class Output(ctypes.Structure):
            _fields_ = [("u", arr("input")), ("u_raw", arr("input")), ("errors", arr("errors")),
                        ("rates", arr("rates")), ("zeta", arr("zeta")), ("lyapunov", arr("lyapunov")),
                        ("F", arr(15)), ("flags", arr("flags")), ("x_hat", arr("state")),
                        *([("x_seen", arr("state"))] if robust else []), ("status", ctypes.c_int)]

        class Instance(ctypes.Structure):
            _fields_ = [("config", ctypes.c_void_p), ("controller", ctypes.c_int),
                        ("r_hat", arr("observer_local")), ("anchor", arr("anchor")),
                        ("pid_state", arr("pid_state")),
                        *([("robust_state", arr("robust_local"))] if robust else []),
                        ("pending", ctypes.c_int), ("y_pending", arr("measurement")),
                        ("u_pending", arr("input")),
                        *([("x_pending", arr("state")), ("zeta_pending", arr("zeta")),
                           ("F_pending", arr(15)), ("u_ref_pending", arr("input"))]
                          if robust else []),
                        ("steps", ctypes.c_ulong)]

        self._lib.glider_sizeof.restype = ctypes.c_size_t
        self._lib.glider_sizeof.argtypes = [ctypes.c_int]
        for which, cls in enumerate((Config, Reference, Output, Instance)):
            if self._lib.glider_sizeof(which) != ctypes.sizeof(cls):
                raise GliderError(f"{self.path}: struct {cls.__name__} has {self._lib.glider_sizeof(which)} "
                                  f"bytes in C, {ctypes.sizeof(cls)} in this binding")
        self.Config, self.Reference, self.Output, self.Instance = Config, Reference, Output, Instance
        self._real = real
        vec, ptr = ctypes.POINTER(real), ctypes.c_void_p
        self._lib.glider_init.argtypes = [ptr, ptr, ctypes.c_int, vec, vec]
        for name in ("glider_step", "glider_control_step"):
            getattr(self._lib, name).argtypes = [ptr, vec, ptr, ptr]
        self._lib.glider_control_applied.argtypes = [ptr, vec]
        if robust:
            self._lib.glider_robust_law.argtypes = [ptr, vec, vec, ptr, ptr]
            self._lib.glider_robust_advance.argtypes = [ptr, vec, vec, vec, vec, vec, vec]
        else:
            self._lib.glider_law.argtypes = [ptr, vec, ptr, ptr]
        self.vehicle = Config.in_dll(self._lib, "glider_vehicle")

    def _vec(self, values, kind: str | int, name: str) -> tuple[np.ndarray, object]:
        """``values`` as a contiguous vector of the library's type and its pointer, checked
        against the length the C side reads (:class:`ArgumentError` naming ``name``)."""
        n = kind if isinstance(kind, int) else len(vector(kind))
        try:
            data = np.ascontiguousarray(values, dtype=self.dtype)
        except (TypeError, ValueError):
            raise ArgumentError(f"{name} must be {n} real numbers, got {values!r}") from None
        if data.shape != (n,):
            raise ArgumentError(f"{name} must have shape ({n},), got {data.shape}")
        return data, data.ctypes.data_as(ctypes.POINTER(self._real))

    def _reference(self, pose, pose_dot, pose_ddot, u_ref=None):
        ref = self.Reference()
        u_ref = np.full(3, math.nan) if u_ref is None else u_ref
        ref.pose[:], ref.pose_dot[:], ref.pose_ddot[:], ref.u[:] = (
            self._vec(a, kind, name)[0].tolist()
            for a, kind, name in ((pose, "pose", "pose"), (pose_dot, "pose", "pose_dot"),
                                  (pose_ddot, "pose", "pose_ddot"), (u_ref, "input", "u_ref")))
        return ref

    def start(self, y0, v0, controller: str = "bc"):
        """A new instance (the exported vehicle's config), started like ``glider_init``.

        Parameters
        ----------
        y0 : array_like (9,)
            The first measurement.
        v0 : array_like (3,)
            The first body-velocity estimate (m/s).
        controller : {"bc", "pid"}
            Backstepping or the PID baseline.
        """
        if controller not in ("bc", "pid"):
            raise ArgumentError(f"controller must be 'bc' or 'pid', got {controller!r}")
        g = self.Instance()
        (_, y), (_, v) = self._vec(y0, "measurement", "y0"), self._vec(v0, 3, "v0")
        status = self._lib.glider_init(ctypes.byref(g), None, 1 if controller == "pid" else 0, y, v)
        if status:
            raise GliderError(f"glider_init returned {status}")
        return g

    def evaluate_law(self, x, pose, pose_dot, pose_ddot, memory=None, u_ref=None):
        """One ``glider_law`` (``glider_robust_law`` for the robust law) with the exported
        vehicle's config: returns the output struct.

        Parameters
        ----------
        x : array_like (12,)
            The state the law is given.
        pose, pose_dot, pose_ddot : array_like (4,)
            The reference.
        memory : array_like (robust_local,), optional
            The robust law's memory (vector ``robust_local``; default zeros, a fresh start).
        u_ref : array_like (3,), optional
            The reference's input (the copy's; default NaN: not known, no buoyancy band).
        """
        ref, out = self._reference(pose, pose_dot, pose_ddot, u_ref), self.Output()
        _, xp = self._vec(x, "state", "x")
        if self.robust:
            _, mp = self._vec(np.zeros(len(vector("robust_local"))) if memory is None else memory,
                              "robust_local", "memory")
            status = self._lib.glider_robust_law(ctypes.addressof(self.vehicle), mp, xp,
                                                 ctypes.byref(ref), ctypes.byref(out))
        elif memory is not None:
            raise ArgumentError(f"memory: the {self.law} law has none")
        else:
            status = self._lib.glider_law(ctypes.addressof(self.vehicle), xp, ctypes.byref(ref),
                                          ctypes.byref(out))
        if status < 0:
            raise GliderError(f"the law returned {status}")
        return out

    def advance(self, memory, x, out, u, u_ref) -> tuple[np.ndarray, int]:
        """``glider_robust_advance``: the robust law's memory after the period and the status.

        Parameters
        ----------
        memory : array_like (robust_local,)
            Its memory before the period.
        x : array_like (12,)
            The state the law was given.
        out : Output
            What the law gave (its zeta and F are used).
        u : array_like (3,)
            The input the actuators applied over the period.
        u_ref : array_like (3,)
            The reference's input the law was given (NaN: not known).
        """
        if not self.robust:
            raise ArgumentError(f"advance: the {self.law} law has no memory")
        (mem, mp), (_, xp) = self._vec(memory, "robust_local", "memory"), self._vec(x, "state", "x")
        (_, up), (_, rp) = self._vec(u, "input", "u"), self._vec(u_ref, "input", "u_ref")
        (_, zp), (_, fp) = self._vec(out.zeta[:], "zeta", "out.zeta"), self._vec(out.F[:], 15, "out.F")
        status = self._lib.glider_robust_advance(ctypes.addressof(self.vehicle), mp, xp, zp, fp, up,
                                                 rp)
        if status < 0:
            raise GliderError(f"glider_robust_advance returned {status}")
        return mem.astype(np.float64), status

    def step(self, g, y, pose, pose_dot, pose_ddot, u_ref=None):
        """One ``glider_step``: returns the output struct (its arrays in the library's type).

        Parameters
        ----------
        g : Instance
            From :meth:`start`.
        y : array_like (9,)
            The measurement.
        pose, pose_dot, pose_ddot : array_like (4,)
            The reference.
        u_ref : array_like (3,), optional
            The reference's input (the copy's; default NaN: not known).
        """
        return self._call("glider_step", g, y, pose, pose_dot, pose_ddot, u_ref)

    def control_step(self, g, y, pose, pose_dot, pose_ddot, u_ref=None):
        """One ``glider_control_step`` (phase 1 of the two-phase step): the output struct.

        Parameters
        ----------
        g : Instance
            From :meth:`start`.
        y : array_like (9,)
            The measurement.
        pose, pose_dot, pose_ddot : array_like (4,)
            The reference.
        u_ref : array_like (3,), optional
            The reference's input (the copy's; default NaN: not known).
        """
        return self._call("glider_control_step", g, y, pose, pose_dot, pose_ddot, u_ref)

    def applied(self, g, u) -> int:
        """``glider_control_applied`` (phase 2): returns its status (negative: an error code).

        Parameters
        ----------
        g : Instance
            From :meth:`start`.
        u : array_like (3,)
            The input the actuators applied over the period.
        """
        self._instance(g)
        _, up = self._vec(u, "input", "u")
        return int(self._lib.glider_control_applied(ctypes.byref(g), up))

    def _instance(self, g) -> None:
        if not isinstance(g, self.Instance):
            raise ArgumentError(f"g must be an instance from this library's start(), got "
                                f"{type(g).__name__}")

    def _call(self, name: str, g, y, pose, pose_dot, pose_ddot, u_ref=None):
        self._instance(g)
        ref, out = self._reference(pose, pose_dot, pose_ddot, u_ref), self.Output()
        _, yp = self._vec(y, "measurement", "y")
        status = getattr(self._lib, name)(ctypes.byref(g), yp, ctypes.byref(ref), ctypes.byref(out))
        if status < 0:
            raise GliderError(f"{name} returned {status}")
        return out


def _exported_vehicle(library: HostLibrary) -> str | None:
    """The vehicle file the export folder's manifest records (``glider-run.json``, inputs), if
    the library is an export folder's build and the file is still there."""
    folder = library.path.parent.parent.parent         # <export>/build/host/libglider_robot.so
    try:
        path = (read_run_record(folder / RUN_MANIFEST) or {})["inputs"]["vehicle"]["path"]
    except (KeyError, TypeError):
        return None
    return path if isinstance(path, str) and Path(path).is_file() else None


def run_in_loop(library: HostLibrary, scenario: str, params: Params | None = None,
                controller: str = "bc", duration: float | None = None, current=None,
                actuators=None, position_offset: float = 0.0,
                heading_turns: int = 0) -> dict[str, np.ndarray]:
    """Software in the loop: the package's plant (RK4, double) and virtual copy, the exported
    library as the controller and observer, with the package's sensor noise, in the order of the
    package's closed loop (so a double export reproduces ``simulate(scenario, "bc-<law>+obs")``,
    with the same ``current`` and ``actuators``).

    With ideal actuators the library runs ``glider_step``; with actuator dynamics the two-phase
    step: ``glider_control_step``, the actuators' positions after the period (the package's
    actuator model, for the plant and the virtual copy as in the package's loop), then
    ``glider_control_applied`` with them.

    Parameters
    ----------
    library : HostLibrary
        The compiled export.
    scenario : str
        A scenario (name or file).
    params : Params, optional
        The vehicle (default: the one the export folder's manifest records, else the stand-in;
        it must be the export's).
    controller : {"bc", "pid"}
        Backstepping or the PID baseline.
    duration : float, optional
        Override the scenario's duration (s).
    current : Current, mapping, sequence or None
        The water's velocity (as :func:`glider.simulate`; default the scenario's, else still).
    actuators : {"ideal", "vehicle"}, Actuators or None
        The plant's actuators (as :func:`glider.simulate`; the copy's are the same).
    position_offset : float
        Metres added to x and y of the robot's and the copy's start (the same run in exact
        arithmetic: the model does not depend on the position), to see single precision far from
        the frame's origin. ``x`` and ``x_copy`` are returned shifted back.
    heading_turns : int
        Whole turns added to the starting heading psi of both (the same run in exact arithmetic),
        to see a heading wound up over a long mission.

    Returns
    -------
    dict of str to ndarray
        ``t``, ``x``, ``x_copy``, ``u`` (applied), ``u_cmd`` (commanded), ``flags``, ``status``
        (of the control step, with the applied report's bits) per period.
    """
    from .loops import LoopSpec
    from .model import RK4Plant
    from .prepare import RunOptions, prepare

    if isinstance(heading_turns, bool) or not isinstance(heading_turns, (int, np.integer)):
        raise ArgumentError(f"heading_turns must be a whole number of turns, got {heading_turns!r}")
    if (isinstance(position_offset, bool) or not isinstance(position_offset, (int, float))
            or not math.isfinite(position_offset)):
        raise ArgumentError(f"position_offset must be a finite number of metres, got {position_offset!r}")
    loop = LoopSpec("bc", library.law, "observer") if controller == "bc" else LoopSpec(
        "pid", None, "observer")
    recorded = _exported_vehicle(library)
    if params is None and recorded is not None:     # the export's own vehicle, as its manifest says
        params = load_params(recorded)
    options = RunOptions(params=params, duration=duration, current=current, actuators=actuators)
    single = library.dtype == np.float32
    if float(_rounder(single)([options.dt])[0]) != float(library.vehicle.dt):   # flown at the export's
        options = replace(options, dt=float(library.vehicle.dt))
    setup = prepare(scenario, loop, options)
    exported = np.array(library.vehicle.p[:], dtype=np.float64)
    if not np.array_equal(exported, _rounder(single)(setup.params.array())):
        raise ArgumentError(f"params: {library.path} was exported for another vehicle than "
                            f"{setup.params.name}" + (f" (its manifest names {recorded}: pass "
                                                      f"params=load_params({str(recorded)!r}))"
                                                      if recorded else ""))
    conditions = setup.conditions
    if not conditions.timing.is_default:
        raise ArgumentError(f"scenario {scenario}: run_in_loop does not model sensor timing "
                            "(its [sensor_timing]); use a scenario without it")
    two_phase = not (conditions.actuators.is_ideal and conditions.copy_actuators.is_ideal)
    field = not conditions.nominal
    pose_fn = function("glider_pose", p=setup.params)
    measure = function("glider_measure")
    copy = RK4Plant(setup.params, setup.dt, 1)
    if field:  # the per-step engine's field pieces: actuators and the plant in a current
        pieces = engines._Field(setup)
        plant, act, copy_act = pieces.rk4, pieces.actuate, pieces.actuate_copy
    else:
        rk4 = RK4Plant(setup.plant_params, setup.dt, 1)
    z0 = function("glider_observer_start").evaluate(x=setup.start, noise=setup.noise[0],
                                                    init_error=setup.init_error)["z_hat"]
    shift = np.r_[position_offset, position_offset, 0, 0, 0, 2 * math.pi * heading_turns, np.zeros(6)]
    x, xc = setup.start + shift, setup.x_copy + shift
    position = copy_position = setup.u_copy[0]
    g = library.start(measure.evaluate(x=x, noise=setup.noise[0])["y"], z0[3:6], controller)
    n = setup.n
    rec = {"t": setup.t, "x": np.zeros((n, 12)), "x_copy": np.zeros((n, 12)), "u": np.zeros((n, 3)),
           "u_cmd": np.zeros((n, 3)), "flags": np.zeros((n, len(vector("flags")))),
           "status": np.zeros(n, dtype=int)}
    for k in range(n):
        u_copy = setup.u_copy[k]
        if field:
            u_copy = copy_position = copy_act.evaluate(position=copy_position, command=u_copy)["next"]
        ref = pose_fn.evaluate(x=xc, u=u_copy)
        y = measure.evaluate(x=x, noise=setup.noise[k])["y"]
        if two_phase:
            out = library.control_step(g, y, ref["pose"], ref["pose_dot"], ref["pose_ddot"], u_copy)
            command = np.array(out.u[:], dtype=np.float64)
            u = position = act.evaluate(position=position, command=command)["next"]
            status = out.status | library.applied(g, u)
        else:
            out = library.step(g, y, ref["pose"], ref["pose_dot"], ref["pose_ddot"], u_copy)
            u = command = np.array(out.u[:], dtype=np.float64)
            status = out.status
        rec["x"][k], rec["x_copy"][k], rec["u"][k], rec["u_cmd"][k] = x - shift, xc - shift, u, command
        rec["flags"][k], rec["status"][k] = out.flags[:], status
        if field:
            x = plant.evaluate(x=x, u=u, t=np.array([k * setup.dt]))["x_next"]
        else:
            x = rk4.advance(x, u)
        xc = copy.advance(xc, u_copy)
    return rec
