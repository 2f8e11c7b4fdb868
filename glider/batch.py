"""Batch runs: many rollouts over perturbed starts and plant parameters, on both cores.

Each rollout is one call into generated C, which releases the GIL, so a thread per core runs them
in parallel. The perturbations come from a sweep file (TOML, data only)::

    scenario = "spiral"
    runs = 1000
    seed = 1
    controllers = ["bc-simplified", "bc-exact", "pid-paper"]
    feedback = "state"            # or "observer" (packaged sensor noise, seeded per run)
    [start_offset_std]            # Gaussian, added to the scenario's start offset (state units)
    x = 0.5
    [params_rel_std]              # log-normal factor exp(N(0, s)) on the plant's parameters;
    m1 = 0.05                     # the law, the observer and the copy keep the nominal ones
"""

from __future__ import annotations

import dataclasses
import math
import threading
import time
import tomllib
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ._native import library, vector_names
from .control import BacksteppingGains
from .metrics import TRANSIENT
from .observer import ObserverGains, SensorModel
from .params import Params, load_params
from .pid import PIDGains
from .rollout import Rollout, argument_vectors, copy_start, initial_step_state
from .scenario import load_scenario
from .simulate import DEFAULT_DT, DEFAULT_OBSERVER_INIT_ERROR

CONTROLLERS = {"bc-simplified": ("bc_simplified", None), "bc-exact": ("bc_exact", None),
               "pid-paper": ("pid", "paper"), "pid-retuned": ("pid", "retuned")}
SPEC_FIELDS = {"scenario", "runs", "seed", "duration", "controllers", "feedback",
               "start_offset_std", "params_rel_std"}


class SweepSpecError(ValueError):
    """An invalid sweep file; the message names the file and the field."""


@dataclass(frozen=True)
class SweepSpec:
    """What to perturb and how much (see the module docstring for the file format)."""

    scenario: str
    runs: int
    seed: int = 0
    duration: float | None = None
    controllers: tuple[str, ...] = ("bc-simplified", "bc-exact", "pid-paper")
    feedback: str = "state"
    start_offset_std: dict[str, float] = field(default_factory=dict)
    params_rel_std: dict[str, float] = field(default_factory=dict)


def parse_sweep_spec(data: dict, where: str = "<memory>") -> SweepSpec:
    """Validate a parsed sweep table (:class:`SweepSpecError` names the file and field)."""
    def fail(key, problem):
        raise SweepSpecError(f"{where}: {key}: {problem}")

    for key in sorted(set(data) - SPEC_FIELDS):
        fail(key, f"unknown field (allowed: {sorted(SPEC_FIELDS)})")
    for key in ("scenario", "runs"):
        if key not in data:
            fail(key, "missing")
    runs = data["runs"]
    if isinstance(runs, bool) or not isinstance(runs, int) or runs < 1:
        fail("runs", f"must be a positive integer, got {runs!r}")
    seed = data.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        fail("seed", f"must be a non-negative integer, got {seed!r}")
    duration = data.get("duration")
    if duration is not None and not (isinstance(duration, (int, float)) and duration > 0):
        fail("duration", f"must be a positive number of seconds, got {duration!r}")
    controllers = data.get("controllers", list(SweepSpec.controllers))
    if not isinstance(controllers, list) or not controllers:
        fail("controllers", f"must be a non-empty list of names, got {controllers!r}")
    controllers = tuple(controllers)
    for name in controllers:
        if name not in CONTROLLERS:
            fail("controllers", f"unknown controller {name!r} (known: {sorted(CONTROLLERS)})")
    feedback = data.get("feedback", "state")
    if feedback not in ("state", "observer"):
        fail("feedback", f"must be 'state' or 'observer', got {feedback!r}")
    tables = {}
    for key, names in (("start_offset_std", vector_names("state")),
                       ("params_rel_std", Params.physical_names())):
        table = data.get(key, {})
        if not isinstance(table, dict):
            fail(key, "must be a table")
        for name, value in table.items():
            if name not in names:
                fail(f"{key}.{name}", f"unknown {'state' if key[0] == 's' else 'parameter'}")
            if isinstance(value, bool) or not isinstance(value, (int, float)) \
                    or not math.isfinite(value) or value < 0:
                fail(f"{key}.{name}", f"must be non-negative and finite, got {value!r}")
        tables[key] = {k: float(v) for k, v in table.items()}
    return SweepSpec(str(data["scenario"]), runs, seed, None if duration is None else float(duration),
                     controllers, feedback, tables["start_offset_std"], tables["params_rel_std"])


def load_sweep_spec(path: str | Path) -> SweepSpec:
    """Read and validate a sweep file."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise SweepSpecError(f"{path}: toml: not valid TOML: {exc}") from None
    return parse_sweep_spec(data, str(path))


@dataclass(frozen=True)
class Case:
    """One perturbed run: the robot's start and the plant's parameters."""

    index: int
    start: np.ndarray
    plant_params: Params


def make_cases(spec: SweepSpec, params: Params) -> tuple[list[Case], np.ndarray, np.ndarray]:
    """The perturbed cases (seeded), the copy's input schedule and its start."""
    scen = load_scenario(spec.scenario)
    duration = spec.duration or scen.duration
    t = np.arange(int(round(duration / DEFAULT_DT)) + 1) * DEFAULT_DT
    u_copy = scen.inputs_at(t)
    x_copy = copy_start(params, tuple(u_copy[0]))
    rng = np.random.default_rng(spec.seed)
    cases = []
    for i in range(spec.runs):
        start = x_copy + scen.start_offset
        for name, std in spec.start_offset_std.items():
            start[vector_names("state").index(name)] += std * rng.standard_normal()
        factors = {name: math.exp(std * rng.standard_normal())
                   for name, std in spec.params_rel_std.items()}
        plant = dataclasses.replace(params, **{k: getattr(params, k) * f for k, f in factors.items()})
        cases.append(Case(i, start, plant))
    return cases, u_copy, x_copy


@dataclass
class SweepResult:
    """Per controller: final planar error and RMS of rho_e, z_e after the transient, per case."""

    spec: SweepSpec
    cases: list[Case]
    final_planar_error: dict[str, np.ndarray]
    rms_planar_after: dict[str, np.ndarray]
    rms_depth_after: dict[str, np.ndarray]
    diverged: dict[str, int]
    seconds: float

    def table(self) -> str:
        """Markdown table of the distributions (median, 90th percentile, max)."""
        lines = ["| controller | runs | diverged | final rho_e median / p90 / max (m) "
                 "| rho_e RMS t>150 s median / p90 (m) | z_e RMS t>150 s median / p90 (cm) |",
                 "|---|---:|---:|---:|---:|---:|"]
        for name, final in self.final_planar_error.items():
            rms, depth = self.rms_planar_after[name], self.rms_depth_after[name]
            def q(a, p):
                return float(np.nanpercentile(a, p)) if np.isfinite(a).any() else math.nan

            lines.append(f"| {name} | {final.size} | {self.diverged[name]} "
                         f"| {q(final, 50):.3f} / {q(final, 90):.3f} / {q(final, 100):.3f} "
                         f"| {q(rms, 50):.3f} / {q(rms, 90):.3f} "
                         f"| {100 * q(depth, 50):.2f} / {100 * q(depth, 90):.2f} |")
        return "\n".join(lines)

    def figure(self, path: str | Path) -> Path:
        """Histogram of the final planar error per controller (log scale)."""
        from .plots import sweep_figure

        return sweep_figure(self, Path(path))


def run_sweep(spec: SweepSpec, params: Params | None = None, workers: int = 2,
              progress: bool = True) -> SweepResult:
    """Run every (controller, case) rollout, ``workers`` threads in parallel."""
    params = params or load_params()
    lib = library()
    cases, u_copy, x_copy = make_cases(spec, params)
    n = u_copy.shape[0]
    after = np.arange(n) * DEFAULT_DT > TRANSIENT
    arguments = {  # per controller: the constant inputs in the generated code's order
        c: argument_vectors(params, params, BacksteppingGains.default(),
                            PIDGains.load(CONTROLLERS[c][1]) if CONTROLLERS[c][1] else None,
                            ObserverGains.default())
        for c in spec.controllers}
    order = vector_names("params")
    plant_vectors = [case.plant_params.vector(order) for case in cases]
    local = threading.local()
    offsets = {}
    at = 0
    for key, size in lib.manifest["rollout"]["out_layout"]:
        offsets[key] = at
        at += size

    def one(controller: str, case: Case):
        variant = f"{CONTROLLERS[controller][0]}_{spec.feedback}"
        cache = getattr(local, "rollouts", None)
        if cache is None:
            cache = local.rollouts = {}
            local.out = np.empty((n, lib.manifest["rollout"]["n_out"]))
        if variant not in cache:
            cache[variant] = Rollout(variant)
        noise = np.zeros((n, 9))
        if spec.feedback == "observer":
            noise = SensorModel.default(seed=spec.seed * 100_003 + case.index).noise(n)
        s0 = initial_step_state(case.start, x_copy, spec.feedback, noise[0],
                                DEFAULT_OBSERVER_INIT_ERROR)
        run = cache[variant].run(s0, u_copy, noise, dt=DEFAULT_DT, out=local.out,
                                 **{**arguments[controller], "p_plant": plant_vectors[case.index]})
        if run.reason:
            return controller, case.index, math.nan, math.nan, math.nan
        rho = local.out[:, offsets["errors"]]
        z_e = local.out[:, offsets["errors"] + 2]
        if not after.any():
            return controller, case.index, float(rho[-1]), math.nan, math.nan
        return (controller, case.index, float(rho[-1]), float(np.sqrt(np.mean(rho[after] ** 2))),
                float(np.sqrt(np.mean(z_e[after] ** 2))))

    final = {c: np.full(spec.runs, math.nan) for c in spec.controllers}
    rms = {c: np.full(spec.runs, math.nan) for c in spec.controllers}
    depth = {c: np.full(spec.runs, math.nan) for c in spec.controllers}
    jobs = [(c, case) for c in spec.controllers for case in cases]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(jobs), desc=f"sweep {spec.scenario}", unit="run")
    started = time.perf_counter()
    with ThreadPoolExecutor(max_workers=workers) as pool:
        for future in as_completed([pool.submit(one, c, case) for c, case in jobs]):
            controller, index, f, r, d = future.result()
            final[controller][index], rms[controller][index], depth[controller][index] = f, r, d
            if bar is not None:
                bar.update()
    seconds = time.perf_counter() - started
    if bar is not None:
        bar.close()
    diverged = {c: int(np.isnan(final[c]).sum()) for c in spec.controllers}
    return SweepResult(spec, cases, final, rms, depth, diverged, seconds)
