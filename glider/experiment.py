"""The paper's experiment (Sec. IV): every scenario, every controller, figures, data and a table."""

from __future__ import annotations

import json
import math
import zipfile
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from ._checks import check_path
from ._io import atomic_path, json_text, write_text
from ._manifest import manifest, vector
from .engines import record_kinds
from .errors import ArgumentError, RunFileError
from .loops import LoopSpec, all_loops
from .metrics import COMPONENTS, TRANSIENT
from .outputs import OutputDir
from .params import Params, load_params
from .plots import observer_figure, save_figure, scenario_figure
from .results import SimulationResult
from .scenario import packaged_scenarios
from .simulate import simulate

LOOPS = (
    LoopSpec("bc", "simplified"), LoopSpec("bc", "exact"),
    LoopSpec("pid", pid_gains="paper"), LoopSpec("pid", pid_gains="retuned"),
    LoopSpec("bc", "simplified", "observer"), LoopSpec("bc", "exact", "observer"),
    LoopSpec("pid", pid_gains="paper", feedback="observer"),
    LoopSpec("bc", "exact", "dead-reckoning"),
    LoopSpec("bc", "robust"), LoopSpec("bc", "robust", "observer"),
)
"""Every run of the experiment; observer runs close the loop through the velocity observer with
the packaged sensor noise (seed 0) and a 50 % initial velocity error; dead reckoning also
integrates x and y instead of measuring them. The robust law (docs/robust.md) closes the list."""
FIGURE_LOOPS = LOOPS[:3]
"""The loops of the paper's figure (both laws and the paper-gain PID, full state)."""


def default_loops(params: Params) -> list[LoopSpec]:
    """The experiment's loops for a vehicle: :data:`LOOPS` on the paper's inputs, otherwise every
    generated loop the vehicle can run.

    Parameters
    ----------
    params : Params
        The vehicle.
    """
    if params.configuration == "paper":
        return list(LOOPS)
    variants = manifest()["rollout"]["variants"]
    return [loop for loop in all_loops() if loop.variant_for(params.configuration) in variants]


def save_run(result: SimulationResult, path: Path) -> Path:
    """Write a run as ``.npz`` (plain arrays with their column names; no pickled objects),
    atomically.

    Parameters
    ----------
    result : SimulationResult
        The run.
    path : Path
        Target file.
    """
    check_path(path, "path")
    path = Path(path)
    if path.is_dir():
        raise ArgumentError(f"path {path} is a folder: give the .npz file to write")
    kinds = result.kinds or record_kinds(result.configuration)
    arrays = {f"record_{name}": block for name, block in result.blocks.items()}
    arrays.update({f"columns_{name}": np.array(vector(kinds[name])) for name in result.blocks})
    arrays.update(t=result.t, u_copy=result.reference.u, configuration=np.array(result.configuration),
                  status=np.array(result.status),
                  message=np.array(result.message), scenario=np.array(result.scenario),
                  controller=np.array(result.controller),
                  settings=np.array(json.dumps(result.settings, sort_keys=True)))
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as handle:
            np.savez_compressed(handle, **arrays)
    return path


RUN_KEYS = ("t", "u_copy", "configuration", "status", "message", "scenario", "controller",
            "settings")
"""Entries every saved run has besides its record blocks."""


def load_run(path: Path | str) -> dict[str, np.ndarray]:
    """Read and check a run written by :func:`save_run` (``allow_pickle=False``).

    Parameters
    ----------
    path : str or Path
        The ``.npz`` file.

    Raises
    ------
    RunFileError
        If the file is unreadable, misses an entry, or its blocks disagree in length or width.
    """
    check_path(path, "run file")
    single = False
    try:
        loaded = np.load(path, allow_pickle=False)
        single = not isinstance(loaded, np.lib.npyio.NpzFile)
        if not single:
            with loaded as data:
                run = {k: data[k] for k in data.files}
    except (OSError, ValueError, TypeError, KeyError, NotImplementedError, zipfile.BadZipFile,
            EOFError) as exc:
        raise RunFileError(path, "file", f"is not a readable run file: {type(exc).__name__}: "
                           f"{exc}") from None
    if single:
        raise RunFileError(path, "file", "is a single array (.npy), not a run file (.npz)")
    for key in RUN_KEYS:
        if key not in run:
            raise RunFileError(path, key, "missing")
    n = run["t"].shape[0] if run["t"].ndim == 1 else -1
    if n < 0:
        raise RunFileError(path, "t", f"must be a vector, has shape {run['t'].shape}")
    for key in ("t", "u_copy"):
        if run[key].dtype.kind != "f":
            raise RunFileError(path, key, f"must hold real numbers, holds {run[key].dtype}")
    if n and not (np.isfinite(run["t"]).all() and np.all(np.diff(run["t"]) > 0)):
        raise RunFileError(path, "t", "must be finite and increasing")
    for key in ("configuration", "status", "message", "scenario", "controller", "settings"):
        if run[key].shape != () or run[key].dtype.kind != "U":
            raise RunFileError(path, key, f"must be a text, holds {run[key].dtype} of shape "
                               f"{run[key].shape}")
    if str(run["status"]) not in ("ok", "diverged"):
        raise RunFileError(path, "status", f"must be 'ok' or 'diverged', got {str(run['status'])!r}")
    try:
        settings = json.loads(str(run["settings"]))
    except ValueError as exc:
        raise RunFileError(path, "settings", f"must be a JSON table: {exc}") from None
    if not isinstance(settings, dict):
        raise RunFileError(path, "settings", f"must be a JSON table, got {type(settings).__name__}")
    try:
        kinds = record_kinds(str(run["configuration"]))
    except KeyError:
        raise RunFileError(path, "configuration", f"unknown: {run['configuration']}") from None
    saved = {k[len("record_"):] for k in run if k.startswith("record_")}
    for block in sorted(set(kinds) | saved):      # a field run's extra blocks (u_cmd...) too
        for key in (f"record_{block}", f"columns_{block}"):
            if key not in run:
                raise RunFileError(path, key, "missing")
        given = run[f"columns_{block}"]
        if given.ndim != 1 or given.dtype.kind != "U":
            raise RunFileError(path, f"columns_{block}", f"must be a list of names, holds "
                               f"{given.dtype} of shape {given.shape}")
        columns = list(vector(kinds[block])) if block in kinds else given.tolist()
        if given.tolist() != columns:
            raise RunFileError(path, f"columns_{block}", f"must be {columns}")
        if run[f"record_{block}"].dtype.kind != "f":
            raise RunFileError(path, f"record_{block}", f"must hold real numbers, holds "
                               f"{run[f'record_{block}'].dtype}")
        if run[f"record_{block}"].shape != (n, len(columns)):
            raise RunFileError(path, f"record_{block}", f"has shape {run[f'record_{block}'].shape}, "
                               f"expected {(n, len(columns))}")
    n_u = len(vector(kinds["u"]))
    if run["u_copy"].shape != (n, n_u):
        raise RunFileError(path, "u_copy", f"has shape {run['u_copy'].shape}, expected {(n, n_u)}")
    return run


def metrics_rows(results: Sequence[SimulationResult]) -> list[dict]:
    """One flat row of metrics per run.

    Parameters
    ----------
    results : sequence of SimulationResult
        The runs.
    """
    rows = []
    for r in results:
        row = {"scenario": r.scenario, "controller": r.controller, "status": r.status,
               "inputs": list(r.input_names)}
        m = r.metrics
        for comp in COMPONENTS:
            row[f"rms_{comp}"] = m["rms"][comp]
            row[f"rms_after_{comp}"] = m["rms_after"][comp]
            row[f"final_{comp}"] = m["final"][comp]
        for name in r.input_names:
            row[f"effort_rms_{name}"] = m["effort_rms"][name]
            row[f"saturated_{name}"] = m["saturated_fraction"][name]
            row[f"tv_per_s_{name}"] = m["total_variation_per_s"][name]
        if "velocity_error" in m:
            row.update({f"v_err_{k}": v for k, v in m["velocity_error"].items()})
        rows.append(row)
    return rows


EFFORT = {"m0": ("kg", 1.0, ".3f"), "rp1": ("mm", 1e3, ".2f"), "delta": ("deg", 180 / math.pi, ".1f"),
          "gamma": ("deg", 180 / math.pi, ".1f")}
RATE = {"m0": ("g/s", 1e3, ".2f"), "rp1": ("mm/s", 1e3, ".3f"), "delta": ("deg/s", 180 / math.pi, ".2f"),
        "gamma": ("deg/s", 180 / math.pi, ".2f")}
"""Unit, scale and format of each input's RMS and total variation in the table."""


def _per_input(row: dict, key: str, table: dict) -> str:
    return " / ".join(format(table[n][1] * row[f"{key}_{n}"], table[n][2]) for n in row["inputs"])


def markdown_table(rows: Sequence[dict]) -> str:
    """The comparison table: errors after the transient and over the run, effort, saturation.

    Parameters
    ----------
    rows : sequence of dict
        From :func:`metrics_rows` (runs of vehicles with the same inputs).
    """
    t = f"{TRANSIENT:.0f}"
    inputs = rows[0]["inputs"] if rows else ["m0", "rp1", "delta"]
    names = " / ".join(inputs)
    head = (f"| scenario | controller | rho_e RMS t>{t} s (m) | x_e / y_e RMS t>{t} (m) "
            f"| z_e RMS t>{t} (cm) | theta_e RMS t>{t} (deg) | rho_e RMS all (m) "
            "| final rho_e (m) | RMS " + " / ".join(f"{n} ({EFFORT[n][0]})" for n in inputs)
            + f" | saturated {names} (%) | TV per s "
            + " / ".join(f"{n} ({RATE[n][0]})" for n in inputs) + " |")
    lines = [head, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        saturated = " / ".join(f"{100 * r[f'saturated_{n}']:.1f}" for n in r["inputs"])
        lines.append(
            f"| {r['scenario']} | {r['controller']}"
            f"{'' if r['status'] == 'ok' else ' (' + r['status'] + ')'} | {r['rms_after_rho_e']:.3f} "
            f"| {r['rms_after_x_e']:.3f} / {r['rms_after_y_e']:.3f} | {100 * r['rms_after_z_e']:.2f} "
            f"| {math.degrees(r['rms_after_theta_e']):.2f} | {r['rms_rho_e']:.3f} "
            f"| {abs(r['final_rho_e']):.3f} "
            f"| {_per_input(r, 'effort_rms', EFFORT)} | {saturated} "
            f"| {_per_input(r, 'tv_per_s', RATE)} |")
    observed = [r for r in rows if "v_err_rms_settled" in r]
    if observed:
        settle = f"{observed[0]['v_err_settle_s']:.0f}"
        lines += ["", f"| scenario | controller | v-error RMS t>{settle} s (m/s) "
                  f"| max t>{settle} s (m/s) | last time above 5 % of speed (s) |",
                  "|---|---|---:|---:|---:|"]
        for r in observed:
            lines.append(f"| {r['scenario']} | {r['controller']} | {r['v_err_rms_settled']:.4f} "
                         f"| {r['v_err_max_settled']:.4f} | {r['v_err_last_above_5pct']:.1f} |")
    return "\n".join(lines)


def run_experiment(out: Path | str | OutputDir, scenarios: Sequence[str] | None = None,
                   loops: Sequence[LoopSpec] | None = None, params: Params | None = None,
                   progress: bool = True, prefix: str = "") -> list[SimulationResult]:
    """Run every (scenario, loop) pair; write figures, run data and the metrics table.

    Writes ``OUT/<scenario>.png``, ``OUT/<scenario>_observer.png``,
    ``OUT/runs/<scenario>_<loop>.npz``, ``OUT/metrics.md`` and ``OUT/metrics.json``.

    Parameters
    ----------
    out : str, Path or OutputDir
        Output folder (a path is opened as an :class:`~glider.outputs.OutputDir`: locked, files
        atomic, manifest last).
    scenarios : sequence of str, optional
        Default: the packaged scenarios for the vehicle.
    loops : sequence of LoopSpec, optional
        Default: :data:`LOOPS` for the paper's vehicle, every loop the vehicle can run otherwise.
    params : Params, optional
        The vehicle (default: packaged).
    progress : bool
        Show a progress bar.
    prefix : str
        A sub-folder of ``out`` for every file (``"rogue/"``...).
    """
    if not isinstance(out, OutputDir):
        with OutputDir(out, ["glider.experiment.run_experiment"]) as folder:
            return run_experiment(folder, scenarios, loops, params, progress, prefix)
    params = params or load_params()
    scenarios = list(scenarios or packaged_scenarios(params))
    loops = list(loops or default_loops(params))
    jobs = [(s, loop) for s in scenarios for loop in loops]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(jobs, desc="closed-loop runs", unit="run")
    results = []
    for scenario, loop in jobs:
        if bar is not None:
            bar.set_postfix_str(f"{scenario}/{loop.label}")
        result = simulate(scenario, loop, params=params)
        save_run(result, out.target(f"{prefix}runs/{result.scenario}_{loop.label}.npz"))
        results.append(result)
        if bar is not None:
            bar.update()
    if bar is not None:
        bar.close()
    for scenario in dict.fromkeys(r.scenario for r in results):  # names, as given or from a file
        shown = [r for r in results if r.scenario == scenario and r.loop.feedback == "state"
                 and (r.loop in FIGURE_LOOPS or params.configuration != "paper")]
        if shown:
            title = (f"Scenario '{scenario}': reference vs backstepping (both laws) vs PID"
                     if params.configuration == "paper" else
                     f"Scenario '{scenario}' ({params.name}): reference vs "
                     + ", ".join(r.style["label"] for r in shown))
            save_figure(scenario_figure(shown, title),
                        out.target(f"{prefix}{scenario}.png"))
        observed = [r for r in results if r.scenario == scenario and r.loop.feedback != "state"]
        if observed:
            save_figure(observer_figure(observed), out.target(f"{prefix}{scenario}_observer.png"))
    rows = metrics_rows(results)
    write_text(out.target(f"{prefix}metrics.md"), markdown_table(rows) + "\n")
    write_text(out.target(f"{prefix}metrics.json"), json_text(rows))
    return results


FIELD_CONDITIONS = {
    "current": {"current": (0.0, 0.05, 0.0)},
    "actuators": {"actuators": "vehicle"},
    "both+observer": {"current": (0.0, 0.05, 0.0), "actuators": "vehicle", "feedback": "observer"},
}
"""The field table's conditions: a uniform 5 cm/s current across the copy's initial track (east;
the copy starts heading north), the vehicle file's actuator dynamics, and both with the velocity
observer on noisy measurements."""
FIELD_LOOPS = (LoopSpec("bc", "simplified"), LoopSpec("bc", "exact"), LoopSpec("bc", "robust"),
               LoopSpec("pid", pid_gains="paper"), LoopSpec("pid", pid_gains="retuned"))


def run_field(out: OutputDir, params: Params | None = None, scenarios: Sequence[str] | None = None,
              progress: bool = True) -> list[dict]:
    """The paper's experiment in the field: every scenario and the four controllers, in still water
    with ideal actuators and under each of :data:`FIELD_CONDITIONS`. Writes ``field.md``,
    ``field.json``, ``field.png`` (errors by condition) and ``field_spiral.png``.

    Parameters
    ----------
    out : OutputDir
        The output folder.
    params : Params, optional
        The vehicle (default: packaged; it must have an ``[actuators]`` table).
    scenarios : sequence of str, optional
        Default: the paper's three.
    progress : bool
        Show a progress bar.
    """
    from .plots import field_figure

    params = params or load_params()
    scenarios = list(scenarios or ("sawtooth", "spiral", "arbitrary"))
    conditions = {"still water": {}, **FIELD_CONDITIONS}
    jobs = [(s, c, loop) for s in scenarios for c in conditions for loop in FIELD_LOOPS]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(jobs, desc="field runs", unit="run")
    rows, spiral = [], []
    for scenario, condition, loop in jobs:
        kwargs = dict(conditions[condition])
        run_loop = loop.with_feedback(kwargs.pop("feedback", "state"))
        r = simulate(scenario, run_loop, params=params, **kwargs)
        row = metrics_rows([r])[0]
        row["condition"] = condition
        rows.append(row)
        if scenario == "spiral" and condition == "both+observer":
            spiral.append(r)
        if bar is not None:
            bar.update()
    if bar is not None:
        bar.close()
    write_text(out.target("field.md"), field_table(rows) + "\n")
    write_text(out.target("field.json"), json_text(rows))
    save_figure(field_figure(rows), out.target("field.png"))
    if spiral:
        save_figure(scenario_figure(spiral, "Spiral in the field: 5 cm/s cross current, actuator "
                                            "dynamics, observer with sensor noise"),
                    out.target("field_spiral.png"))
    return rows


def field_table(rows: Sequence[dict]) -> str:
    """The field table: per scenario, condition and controller, the errors after the transient,
    saturation and input activity.

    Parameters
    ----------
    rows : sequence of dict
        :func:`metrics_rows` rows with a ``condition``.
    """
    t = f"{TRANSIENT:.0f}"
    lines = [f"| scenario | condition | controller | rho_e RMS t>{t} s (m) | z_e RMS t>{t} s (cm) "
             f"| theta_e RMS t>{t} s (deg) | final rho_e (m) | saturated m0 / rp1 / delta (%) "
             "| TV per s m0 (g/s) / rp1 (mm/s) / delta (deg/s) |",
             "|---|---|---|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        status = "" if r["status"] == "ok" else f" ({r['status']})"
        saturated = " / ".join(f"{100 * r[f'saturated_{n}']:.1f}" for n in r["inputs"])
        lines.append(f"| {r['scenario']} | {r['condition']} | {r['controller']}{status} "
                     f"| {r['rms_after_rho_e']:.3f} | {100 * r['rms_after_z_e']:.2f} "
                     f"| {math.degrees(r['rms_after_theta_e']):.2f} | {abs(r['final_rho_e']):.3f} "
                     f"| {saturated} | {_per_input(r, 'tv_per_s', RATE)} |")
    return "\n".join(lines)
