"""Command line: ``glider run`` (the main job), ``simulate``, ``mission``, ``sweep``, ``report``,
``steady``, ``tune-pid``, ``vehicles``, ``export c`` (the controller and observer as a C library
for the robot).

It answers like a tool: a user's mistake prints one line, ``glider: error: ...``, and exits 2
(usage: bad arguments, files, ``--out``); a failure (a run that diverged, no steady state) exits
1; an interruption (Ctrl-C, SIGTERM) says the output folder is incomplete, and :func:`main`
returns 130 while the process ends by the signal (:func:`run`). ``--debug`` shows the
traceback as well, with the same exit status. ``--out`` is checked and locked before any work
(:mod:`glider.outputs`).
"""

from __future__ import annotations

import argparse
import math
import signal
import sys
import tempfile
import threading
import traceback
import warnings
from collections import namedtuple
from collections.abc import Sequence
from pathlib import Path

from ._data import packaged_path
from ._io import INTERRUPTS, json_text, signal_handlers, write_text
from ._start import release_command_start
from .errors import (
    ArgumentError,
    ArgumentTypeError,
    DataFileError,
    GainError,
    GliderError,
    GliderWarning,
    MissingExtraError,
    OutputBusyError,
    SteadyStateError,
    StoreError,
    UnknownNameError,
)
from .model import steady_state
from .outputs import JOURNAL, OutputDir
from .params import load_params

STEADY_CASES = (
    (0.05, 0.005, 0.0), (0.05, 0.005, 0.5), (-0.05, -0.005, 0.0),
    (0.1, 0.007, 0.0), (0.03, 0.003, -0.3), (0.1, 0.007, 1.0),
)
STEADY_INPUTS = ("m0", "rp1", "delta")
"""The inputs of :data:`STEADY_CASES` (the paper configuration's)."""
INPUT_UNITS = {"m0": ("kg", "{:+.3f}", 1.0), "rp1": ("mm", "{:+.1f}", 1e3),
               "delta": ("rad", "{:+.2f}", 1.0), "gamma": ("rad", "{:+.3f}", 1.0)}
"""Column unit, format and scale of each input in the steady-state table."""
USAGE_ERRORS = (ArgumentError, ArgumentTypeError, DataFileError, GainError, UnknownNameError,
                OutputBusyError, MissingExtraError, StoreError)
"""Exceptions that mean the user asked for something that cannot be done as asked (exit 2)."""
EXIT_USAGE, EXIT_FAILURE, EXIT_INTERRUPTED = 2, 1, 130
Outcome = namedtuple("Outcome", "scenario controller status message")
"""A run's outcome as the exit status counts it (results and field rows alike)."""


def steady_table(params, cases: Sequence[Sequence[float]], allow_outside: bool = False) -> str:
    """A markdown table of steady glides/spirals for the given inputs.

    Parameters
    ----------
    params : Params
        The vehicle.
    cases : sequence of (m0, rp1, delta)
        Constant inputs (kg, m, rad).
    allow_outside : bool
        Accept inputs outside the vehicle's limits.
    """
    names = params.input_names
    head = ("| " + " | ".join(f"{n} ({INPUT_UNITS[n][0]})" for n in names) + " | V (m/s) | alpha "
            "(deg) | beta (deg) | theta (deg) | phi (deg) | turn (rad/s) | radius (m) | glide (deg) "
            "| dz/dt (m/s) |")
    lines = [head, "|" + "---|" * (9 + len(names))]
    for u in cases:
        try:
            s = steady_state(params, u, allow_outside=allow_outside)
        except SteadyStateError as exc:         # the vehicle's physics: name the file
            raise SteadyStateError(f"vehicle {params.name} ({params.source}): {exc}") from None
        radius = "straight" if math.isinf(s.radius) else f"{s.radius:.3f}"
        inputs = " | ".join(INPUT_UNITS[n][1].format(value * INPUT_UNITS[n][2])
                            for n, value in zip(names, u, strict=True))
        lines.append(
            f"| {inputs} | {s.speed:.4f} "
            f"| {math.degrees(s.alpha):+.2f} | {math.degrees(s.beta):+.2f} "
            f"| {math.degrees(s.theta):+.2f} | {math.degrees(s.phi):+.2f} | {s.turn_rate:+.4f} "
            f"| {radius} | {math.degrees(s.glide_angle):+.2f} | {s.descent_rate:+.4f} |")
    return "\n".join(lines)


def _command(argv: Sequence[str] | None) -> list[str]:
    return ["glider", *(sys.argv[1:] if argv is None else argv)]


def _diverged(results, allow: bool) -> int:
    bad = [r for r in results if r.status != "ok"]
    for r in bad:
        print(f"glider: warning: {r.scenario}/{r.controller} diverged: {r.message}", file=sys.stderr)
    if bad and not allow:
        print(f"glider: error: {len(bad)} of {len(results)} runs diverged (--allow-diverged to "
              "exit 0 anyway)", file=sys.stderr)
        return EXIT_FAILURE
    return 0


def _cmd_steady(args: argparse.Namespace) -> int:
    params = load_params(args.params)
    names = params.input_names
    if len(args.u) != len(names):
        raise ArgumentError(f"vehicle {params.name} needs {len(names)} inputs ({', '.join(names)}), "
                            f"got {len(args.u)}")
    u = tuple(args.u)
    print(steady_table(params, [u], allow_outside=args.allow_outside))
    return 0


def _cmd_run(args: argparse.Namespace) -> int:
    from .experiment import default_loops, run_experiment
    from .loops import LoopSpec
    from .scenario import load_scenario, packaged_scenarios

    params = load_params(args.params)
    if params.configuration != "paper":
        raise ArgumentError(f"--params {params.name}: glider run reproduces the paper on its "
                            f"inputs ({', '.join(STEADY_INPUTS)}); vehicle {params.name} has "
                            f"({', '.join(params.input_names)}): use `glider vehicles {params.name}` "
                            "or `glider simulate`")
    scenarios = args.scenario or packaged_scenarios(params)
    _once("--scenario", args.scenario or [])
    named: dict[str, str] = {}
    for given in scenarios:             # outputs are named by the scenario's name, not its file
        name = load_scenario(given).name
        if name in named:
            raise ArgumentError(f"--scenario: {named[name]!r} and {given!r} are both named {name!r} "
                                "(their runs and figures would overwrite each other)")
        named[name] = given
    _once("--loops", args.loops or [])
    try:
        loops = ([LoopSpec.from_label(label) for label in args.loops] if args.loops
                 else default_loops(params))
    except GliderError as exc:
        raise ArgumentError(f"--loops: {exc}") from None
    with OutputDir(args.out, args.command, {"vehicle": params.source}) as out:
        table = steady_table(params, STEADY_CASES)
        write_text(out.target("steady_states.md"), table + "\n")
        print(f"Steady glides and spirals of {params.source}:\n{table}\n")
        results = run_experiment(out, scenarios=scenarios, loops=loops, params=params,
                                 progress=not args.no_progress)
        print((out.path / "metrics.md").read_text())
        if args.field and params.configuration == "paper" and params.actuators is not None:
            from .experiment import run_field

            rows = run_field(out, params, progress=not args.no_progress)
            print((out.path / "field.md").read_text())
            results += [Outcome(r["scenario"], f"{r['controller']} ({r['condition']})",
                                r["status"], "in the field") for r in rows]
    print(f"figures, run data and metrics in {out.path}/")
    return _diverged(results, args.allow_diverged)


def _cmd_simulate(args: argparse.Namespace) -> int:
    from .experiment import markdown_table, metrics_rows, save_run
    from .plots import save_figure, scenario_figure
    from .scenario import load_scenario
    from .simulate import simulate

    params = load_params(args.params)
    scenario = load_scenario(args.scenario)
    _check_controllers(args, params)
    inputs = {"vehicle": params.source, "scenario": scenario.source}
    current = _current(args)
    if current is not None:
        inputs["current_profile"] = args.current_profile
    with OutputDir(args.out, args.command, inputs) as out:
        results = []
        for controller in args.controller:
            result = simulate(scenario, controller, law=args.law or "simplified", params=params,
                              pid_gains=args.pid_gains or "paper", dt=args.dt, substeps=args.substeps,
                              duration=args.duration, feedback=args.feedback or "state",
                              record_every=args.record_every, current=current,
                              actuators=args.actuators,
                              engine="python" if args.substeps > 1 else None,
                              progress=not args.no_progress)
            save_run(result, out.target(f"runs/{result.scenario}_{result.controller}.npz"))
            results.append(result)
        rows = metrics_rows(results)
        write_text(out.target("metrics.json"), json_text(rows))
        write_text(out.target("metrics.md"), markdown_table(rows) + "\n")
        figure = save_figure(scenario_figure(results), out.target(f"{results[0].scenario}.png"))
    print(markdown_table(rows))
    print(f"wrote {figure} and run data in {out.path}/runs/")
    return _diverged(results, args.allow_diverged)


def _once(option: str, values: Sequence[str]) -> None:
    """:class:`ArgumentError` if ``option`` lists a value twice (its outputs would overwrite)."""
    seen = set()
    for value in values:
        if value in seen:
            raise ArgumentError(f"{option}: {value!r} is given twice")
        seen.add(value)


def _check_controllers(args: argparse.Namespace, params) -> None:
    """``simulate --controller``: each loop once, and ``--law`` / ``--feedback`` only where a
    label does not name its own (``bc-exact+obs`` with ``--feedback state`` is a contradiction);
    each loop one the vehicle can run, and the robust law's ``--dt`` within its bound: checked
    before the output folder is touched, so that a later loop's refusal cannot leave an earlier
    run's folder emptied."""
    from .control import resolve_robust_gains, robust_period
    from .loops import LoopSpec, all_loops, variant_on
    from .observer import check_observer_period
    from .simulate import _loop_of

    seen = {}
    for name in args.controller:
        if name in ("bc", "pid"):               # as simulate resolves them
            loop, _ = _loop_of(name, args.law or "simplified", args.feedback or "state",
                               args.pid_gains or "paper")
        else:                                   # a label: it names its own law, feedback, gains
            try:
                loop = LoopSpec.from_label(name)
            except ValueError as exc:
                raise ArgumentError(f"--controller: {exc}") from None
            if args.feedback is not None and loop.feedback != args.feedback:
                other = loop.with_feedback(args.feedback)
                advice = (f"give the label {other.label}" if other in all_loops()
                          else f"loop {loop.label} has no {args.feedback} variant")
                raise ArgumentError(f"--feedback {args.feedback} contradicts --controller {name}, "
                                    f"which names its feedback ({loop.feedback}): {advice}")
            if args.law is not None and loop.law is not None and loop.law != args.law:
                raise ArgumentError(f"--law {args.law} contradicts --controller {name}")
            if args.pid_gains is not None and loop.controller == "pid" and loop.pid_gains != args.pid_gains:
                raise ArgumentError(f"--pid-gains {args.pid_gains} contradicts --controller {name}")
        if loop.label in seen:
            raise ArgumentError(f"--controller: {name!r} is the loop {loop.label!r} of "
                                f"{seen[loop.label][0]!r} again")
        seen[loop.label] = (name, loop)
        try:
            variant_on(loop, params.configuration, f"vehicle {params.name}")
            if loop.law == "robust":
                robust_period(args.dt, resolve_robust_gains(None), "--dt")
            if loop.feedback != "state":
                check_observer_period(args.dt, "--dt")
        except ArgumentError as exc:
            raise ArgumentError(f"--controller {name}: {exc}") from None
    if args.pid_gains is not None and all(loop.controller != "pid" for _, loop in seen.values()):
        raise ArgumentError(f"--pid-gains {args.pid_gains} is for the PID; --controller "
                            f"{' '.join(args.controller)} has none")
    if args.law is not None and all(loop.law is None for _, loop in seen.values()):
        raise ArgumentError(f"--law {args.law} is for the backstepping law; --controller "
                            f"{' '.join(args.controller)} has none")


def _current(args: argparse.Namespace):
    """The ``--current`` / ``--current-profile`` flags as a :class:`~glider.field.Current`
    (None when neither is given)."""
    from .field import Current, read_profile_csv

    if args.current is None and args.current_profile is None:
        return None
    profile = read_profile_csv(args.current_profile) if args.current_profile else ()
    return Current(args.current or (0.0, 0.0, 0.0), profile=profile)


def _cmd_mission(args: argparse.Namespace) -> int:
    from .mission import load_mission, prepare_mission, run_mission
    from .plots import mission_figure, save_figure

    mission = load_mission(args.file)
    from .mission import prior_current_problem

    problem = prior_current_problem(args.prior_current)
    if problem:
        raise ArgumentError(f"--prior-current: {problem}")
    if args.seed is not None or args.prior_current is not None:
        from dataclasses import replace

        mission = replace(mission, seed=mission.seed if args.seed is None else args.seed,
                          prior_current=args.prior_current or mission.prior_current)
    if not args.no_netcdf and not args.compare:
        from .netcdf import _engine, xarray_module

        xarray_module()
        _engine()
    params = load_params(args.params or mission.vehicle or None)
    current = _current(args)
    inputs = {"mission": mission.source, "vehicle": params.source,
              "current_profile": args.current_profile}
    if args.compare:
        from .mission import rules_table, with_rules

        _once("--compare", args.compare)
        variants = {}
        for spec in args.compare:
            try:
                variants[spec] = with_rules(mission, spec)
            except ArgumentError as exc:
                raise ArgumentError(f"--compare: {exc}") from None
        with OutputDir(args.out, args.command, inputs) as out:
            results = {spec: run_mission(prepare_mission(m, params, current=current),
                                         progress=not args.no_progress)
                       for spec, m in variants.items()}
            table = rules_table(results)
            write_text(out.target("surfacing.md"), f"# Surfacing rules: {mission.name}\n\n{table}\n")
        print(table)
        print(f"wrote {out.path}/surfacing.md")
        return 0                     # a rule that does not complete is a result: its row says so
    setup = prepare_mission(mission, params, current=current)
    with OutputDir(args.out, args.command, inputs) as out:
        result = run_mission(setup, progress=not args.no_progress)
        text = [f"# Mission {mission.name}", "", f"{mission.description}", "",
                f"Status: {result.status}; {result.duration / 3600:.2f} h flown in "
                f"{result.seconds:.2f} s; {sum(w['reached'] for w in result.waypoints)} of "
                f"{len(result.waypoints)} waypoints reached; {int(result.last('fixes'))} GPS fixes.",
                "", "## Segments", "", result.segment_table(), "", "## Waypoints", "",
                result.waypoint_table(), "", "## Energy (stand-in coefficients)", "",
                result.energy_table(), ""]
        written = []          # the data first, the summaries that say "complete" last
        if not args.no_netcdf:
            from .netcdf import write_netcdf

            written.append(write_netcdf(result, out.target("mission.nc")))
        written.insert(0, save_figure(mission_figure(result), out.target("mission.png")))
        write_text(out.target("mission.json"), json_text(
            {"summary": result.summary, "segments": result.segments, "waypoints": result.waypoints}))
        write_text(out.target("mission.md"), "\n".join(text))
    print("\n".join(text[4:]))
    print(f"wrote {', '.join(str(p) for p in written)} and mission.md, mission.json in {out.path}/")
    if result.status != "complete":
        what = "missed a waypoint" if result.status.startswith("complete,") else "did not complete"
        print(f"glider: error: mission {mission.name} {what}: {result.status}", file=sys.stderr)
        return EXIT_FAILURE
    return 0


def _cmd_vehicles(args: argparse.Namespace) -> int:
    from .experiment import default_loops, run_experiment
    from .params import packaged_vehicles
    from .scenario import packaged_scenarios
    from .validation import compact_table, notes, validate

    names = list(args.names or ([] if args.params else packaged_vehicles()))
    vehicles = ([load_params(args.params)] if args.params else []) + [load_params(n) for n in names]
    _once("VEHICLE", [v.name for v in vehicles])
    published = [v for v in vehicles if v.published]
    with OutputDir(args.out, args.command, {v.name: v.source for v in vehicles}) as out:
        checks = [c for v in published for c in validate(v)]
        table = compact_table(checks) if checks else (
            f"No published steady states: {', '.join(v.name for v in vehicles)} "
            f"{'has' if len(vehicles) == 1 else 'have'} no [[published]] rows (their format: "
            "glider/data/vehicles/rogue.toml, README \"Real gliders\").")
        text = ["# Published steady states against the model", "", table, ""]
        text += [f"- {line}" for v in published for line in notes(v)]
        write_text(out.target("vehicles.md"), "\n".join(text) + "\n")
        results = []
        for v in vehicles:
            scenarios = [s for s in packaged_scenarios(v) if load_scenario_vehicle(s) == v.name]
            if v.configuration == "paper" or not scenarios:
                continue
            results += run_experiment(out, scenarios=scenarios, loops=default_loops(v), params=v,
                                      progress=not args.no_progress, prefix=f"{v.name}/")
    print(table)
    for r in results:
        m = r.metrics
        print(f"{r.scenario} / {r.controller}: z_e RMS after 150 s {100 * m['rms_after']['z_e']:.3f} cm, "
              f"planar {m['rms_after']['rho_e']:.3f} m")
    print(f"wrote {out.path}/vehicles.md")
    return _diverged(results, args.allow_diverged)


def load_scenario_vehicle(name: str) -> str:
    """The vehicle a packaged scenario is made for ("" if any).

    Parameters
    ----------
    name : str
        The scenario.
    """
    from .scenario import load_scenario

    return load_scenario(name).vehicle


def _cmd_tune(args: argparse.Namespace) -> int:
    from .tune import tune_pid, write_gains

    target = Path(args.write)              # checked before the optimisation, not after it
    try:
        target.stat()
    except (FileNotFoundError, NotADirectoryError):       # the latter is said below
        pass
    except OSError as exc:                 # a name too long for the file system
        raise ArgumentError(f"--write {target} cannot be written: {exc.strerror or exc}") from None
    if target.is_dir():
        raise ArgumentError(f"--write {target} is a folder: give a TOML file")
    if target.is_symlink() or (target.exists() and not target.is_file()):
        raise ArgumentError(f"--write {target} is not a regular file (a link, a pipe or a device): "
                            "give the path of a TOML file, which is replaced atomically")
    above = next(p for p in target.parents if p.exists())  # ends at "." or "/", which exist
    if not above.is_dir():
        raise ArgumentError(f"--write {target} cannot be written: {above} is not a folder")
    try:                                   # a trial file: os.access says yes to root anywhere
        with tempfile.TemporaryFile(dir=above):
            pass
    except OSError as exc:
        raise ArgumentError(f"--write {target} cannot be written: {exc.strerror or exc} in "
                            f"{above}") from None
    gains, report = tune_pid(args.scenario, params=load_params(args.params),
                             max_evaluations=args.evaluations, progress=not args.no_progress)
    from .pid import CHANNELS

    print(json_text({**report, "gains": {c: vars(getattr(gains, c)) for c in CHANNELS}}), end="")
    try:                                # the gains are printed above: not lost if this fails
        path = write_gains(gains, report, args.write)
    except OSError as exc:
        raise GliderError(f"--write {target} cannot be written: {exc.strerror or exc} (the tuned "
                          "gains are printed above)") from None
    print(f"wrote {path}")
    return 0


def _check_not_in_a_store(out) -> None:
    """A sweep's folder holds its store (``campaign.zarr``); a folder inside a zarr store is not one."""
    path = Path(out).resolve()
    for folder in (path, *path.parents):
        try:
            inside = (folder / "zarr.json").is_file() or (folder / ".zgroup").is_file()
        except OSError as exc:                       # a name too long for the file system
            raise ArgumentError(f"--out {out} cannot be used: {exc.strerror or exc}") from None
        if inside:
            raise ArgumentError(f"--out {out} is inside the zarr store {folder}: give the campaign's "
                                f"folder (its store is the campaign.zarr there)")


def _cmd_sweep(args: argparse.Namespace) -> int:
    import time

    from .batch import SweepResult, check_vehicle, load_sweep_spec, trajectory_step
    from .campaign import close, connect, engine_name, run_campaign
    from .prepare import DEFAULT_DT
    from .report import write_report
    from .scenario import load_scenario
    from .store import open_store

    _check_not_in_a_store(args.out)
    spec = load_sweep_spec(args.spec)
    params = load_params(args.params)
    check_vehicle(spec, params, args.spec)
    if args.trajectories is not None:
        trajectory_step(args.trajectories, DEFAULT_DT, "--trajectories")
    computed, summary = [], {}

    def report(out) -> None:
        data = open_store(out.path)
        summary["files"] = write_report(data, out)
        summary["result"] = SweepResult.from_metrics(
            spec, {k: data[k].values for k in data.attrs["glider_campaign"]["metrics"]}, 0.0)

    client = connect(args.scheduler, args.workers) if args.scheduler else None
    try:
        engine = engine_name(client) if client else f"{args.workers} threads"
        started = time.perf_counter()
        run_campaign(spec, args.out, params=params, workers=args.workers, client=client,
                     batch_size=args.batch_size, resume=args.resume, overwrite=args.overwrite,
                     trajectory_every=args.trajectories, progress=not args.no_progress,
                     command=args.command, inputs={"vehicle": params.source, "sweep": args.spec,
                                                   "scenario": load_scenario(spec.scenario).source},
                     report=report, on_batch=lambda r: computed.append(r.stop - r.start))
        seconds = time.perf_counter() - started
    finally:
        if client is not None:
            close(client)
    result = summary["result"]
    n = spec.runs * len(spec.loops)
    done = sum(computed) * len(spec.loops)
    print(result.table())
    print(f"{done} of {n} rollouts computed in {seconds:.1f} s on {engine}"
          f"{'' if done == n else ' (the others were stored already)'}; wrote {args.out}/campaign.zarr "
          f"and {', '.join(p.name for p in summary['files'])}")
    diverged = sum(result.diverged.values())
    if diverged and not args.allow_diverged:
        print(f"glider: error: {diverged} of {n} runs diverged (--allow-diverged to exit 0 "
              "anyway)", file=sys.stderr)
        return EXIT_FAILURE
    return 0


def _cmd_export(args: argparse.Namespace) -> int:
    import shlex

    from .export import export_c

    result = export_c(args.out, vehicle=args.params, law=args.law, float32=args.float32,
                      pid_gains=args.pid_gains, dt=args.dt, command=args.command)
    print(f"wrote the {result.law} law, observer and PID for vehicle {result.vehicle} in "
          f"{result.precision} to {result.path}/ ({len(result.files)} files); check it with "
          f"`make -C {shlex.quote(str(result.path))} test`")
    return 0


def _law_help() -> str:
    """The laws the export offers, for the help text: read from its manifest without checking the
    files' hashes (``glider export c`` checks them; every other command only builds this help)."""
    try:
        import json

        from .export import source_dir

        return ", ".join(sorted(json.loads((source_dir() / "manifest.json").read_text())["laws"]))
    except (GliderError, OSError, ValueError, KeyError):
        return "the laws the derivation registers"


def _cmd_report(args: argparse.Namespace) -> int:
    from pathlib import Path

    from .report import write_report
    from .store import STORE_NAME, open_store, store_digest

    data = open_store(args.store, partial=args.partial)
    folder = Path(args.store)
    folder = folder.parent if folder.name.endswith(".zarr") else folder
    target = folder / "report" if args.out is None else Path(args.out)
    if args.out is not None and not args.out.strip():
        raise ArgumentError(f"--out must name a folder, got {args.out!r}")
    store = (folder / STORE_NAME).resolve()
    if target.resolve() == store or store in target.resolve().parents:
        raise ArgumentError(f"--out {target} is inside the campaign store {folder / STORE_NAME}: "
                            "give a folder outside it")
    if target.resolve() == folder.resolve():
        raise ArgumentError(f"--out {target} is the campaign's folder: its glider-run.json is the "
                            "sweep's record; give another folder (default: the campaign's report/)")
    recorded = data.attrs["glider_campaign"].get("digest")
    if recorded is not None and store_digest(store) != recorded:    # a chunk file lost reads as NaN
        raise StoreError(f"{folder / STORE_NAME} is damaged: its results differ from the digest its "
                         "record holds (a chunk file lost or changed); rerun the sweep with --overwrite")
    with OutputDir(target, args.command, {}) as out:
        out.extra["campaign"] = {"store": str(folder / STORE_NAME), "digest": recorded}
        feasible = None
        if args.feasibility:
            from .feasibility import campaign_feasibility

            feasible = campaign_feasibility(data)
        files = write_report(data, out, feasible=feasible)
    print(files[0].read_text(encoding="utf-8"))
    print(f"wrote {', '.join(p.name for p in files)} in {target}/")
    return 0


def _integer(text: str, least: int = 1) -> int:
    kind = "positive" if least == 1 else "non-negative"
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a {kind} integer, got {text!r}") from None
    if value < least:
        raise argparse.ArgumentTypeError(f"must be a {kind} integer, got {value}")
    return value


def _positive_int(text: str) -> int:
    return _integer(text, 1)


def _seed(text: str) -> int:
    return _integer(text, 0)


def _positive_number(text: str) -> float:
    value = _number(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be positive, got {text!r}")
    return value


def _numbers(text: str, names: str) -> tuple[float, ...]:
    """Comma-separated numbers, as many as ``names`` (e.g. "N,E,D") has."""
    parts, count = text.split(","), len(names.split(","))
    if len(parts) != count:
        words = {2: "two", 3: "three"}
        raise argparse.ArgumentTypeError(f"must be {words[count]} numbers {names}, got {text!r}")
    return tuple(_number(p) for p in parts)


def _vector2(text: str) -> tuple[float, float]:
    return _numbers(text, "N,E")


def _vector3(text: str) -> tuple[float, float, float]:
    return _numbers(text, "N,E,D")


def _given(text: str) -> str:
    """A flag's text, not empty (an empty path or address had been taken as not given)."""
    if not text.strip():
        raise argparse.ArgumentTypeError("must not be empty")
    return text


def _number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be finite, got {text!r}")
    return value


class _Parser(argparse.ArgumentParser):
    """argparse, answering a usage error in one line."""

    def error(self, message: str):
        """Print ``glider: error: message`` and exit 2.

        Parameters
        ----------
        message : str
            What argparse found wrong.
        """
        if "required: command_name" in message:   # the subcommand's dest, a name no user knows
            message = "give a command (run, simulate, mission, sweep, ...)"
        message = message.replace("argument command_name:", "command:")
        self.exit(EXIT_USAGE, f"glider: error: {message} (see `{self.prog} --help`)\n")


def build_parser() -> argparse.ArgumentParser:
    """The ``glider`` command line's argument parser."""
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--params", "--vehicle", dest="params", default=None,
                        help="vehicle: a packaged name (default, rogue, slocum-like, seawing) or a "
                             "TOML file (default: the stand-in)")
    common.add_argument("--no-progress", action="store_true", help="hide progress bars")
    common.add_argument("--debug", action="store_true", default=argparse.SUPPRESS,
                        help="show tracebacks on errors")
    parser = _Parser(prog="glider", description="Trajectory tracking for gliders.")
    parser.add_argument("--debug", action="store_true", help="show tracebacks on errors")
    sub = parser.add_subparsers(dest="command_name", required=True, parser_class=_Parser)

    run = sub.add_parser("run", parents=[common],
                         help="the main job: all scenarios and controllers, figures, table")
    run.add_argument("--out", default="out", help="output folder (default: out)")
    run.add_argument("--scenario", nargs="+", default=None, help="only these scenarios")
    run.add_argument("--loops", nargs="+", default=None, help="only these loops (labels)")
    run.add_argument("--allow-diverged", action="store_true",
                     help="exit 0 even if a run diverged")
    run.add_argument("--no-field", dest="field", action="store_false",
                     help="skip the field table (current, actuator dynamics, sensor noise)")
    run.set_defaults(func=_cmd_run)

    sim = sub.add_parser("simulate", parents=[common],
                         help="one scenario with one or more controllers")
    sim.add_argument("--scenario", required=True, help="packaged name or TOML file")
    sim.add_argument("--controller", nargs="+", default=["bc", "pid"],
                     help="bc, pid, or loop labels such as bc-exact+obs (glider.loops)")
    sim.add_argument("--law", choices=("simplified", "exact", "robust"), default=None,
                     help="the law of 'bc' (default: simplified)")
    sim.add_argument("--pid-gains", default=None, choices=("paper", "retuned"),
                     help="packaged PID gains of 'pid': paper (default) or retuned")
    sim.add_argument("--dt", type=_positive_number, default=0.02, help="control period (s)")
    sim.add_argument("--substeps", type=_positive_int, default=1, help="RK4 steps per period")
    sim.add_argument("--duration", type=_number, default=None, help="override the duration (s)")
    sim.add_argument("--record-every", type=_positive_int, default=1,
                     help="keep one record every N periods (long runs)")
    sim.add_argument("--feedback", choices=("state", "observer", "dead-reckoning"),
                     default=None, help="full state (default), the velocity observer with sensor "
                     "noise, or the observer with x, y dead-reckoned")
    sim.add_argument("--current", type=_vector3, default=None, metavar="N,E,D",
                     help="uniform current (m/s, north,east,down), replacing the scenario's")
    sim.add_argument("--current-profile", default=None, metavar="CSV", type=_given,
                     help="depth profile of the current (CSV with depth, east, north columns)")
    sim.add_argument("--actuators", choices=("ideal", "vehicle"), default="ideal",
                     help="actuator dynamics of plant and copy (default: ideal)")
    sim.add_argument("--out", default="out", help="output folder")
    sim.add_argument("--allow-diverged", action="store_true", help="exit 0 even if a run diverged")
    sim.set_defaults(func=_cmd_simulate)

    mission = sub.add_parser("mission", parents=[common],
                             help="fly a mission file: yo dive cycles between waypoints, GPS at the "
                                  "surface, DAC; NetCDF, figure and tables")
    mission.add_argument("file", metavar="FILE",
                         help="mission TOML file or packaged name (lake-survey, lake-survey-shear)")
    mission.add_argument("--out", default="out/mission", help="output folder (default: out/mission)")
    mission.add_argument("--seed", type=_seed, default=None,
                         help="seed of the sensor and GPS noise (default: the mission's)")
    mission.add_argument("--current", type=_vector3, default=None, metavar="N,E,D",
                         help="uniform current (m/s), replacing the mission's")
    mission.add_argument("--current-profile", default=None, metavar="CSV", type=_given,
                         help="depth profile of the current (CSV with depth, east, north columns)")
    mission.add_argument("--prior-current", type=_vector2, default=None, metavar="N,E",
                         help="a prior of the depth-averaged current (m/s; an ADCP cast, the last "
                              "deployment's DAC), replacing the mission's navigation.prior_current")
    mission.add_argument("--no-netcdf", action="store_true",
                         help="skip the NetCDF file (which needs the 'netcdf' extra)")
    mission.add_argument("--compare", nargs="+", default=None, metavar="RULES",
                         help="fly the mission once per surfacing rule and compare endurance and "
                              "error (surfacing.md): each RULES is '+'-joined every_yos=N, "
                              "every_seconds=T, at_waypoints")
    mission.set_defaults(func=_cmd_mission)

    steady = sub.add_parser("steady", parents=[common],
                            help="steady glide or spiral for one constant input")
    steady.add_argument("u", nargs="+", type=_number, metavar="U",
                        help="the vehicle's inputs in order: m0 (kg), rp1 (m), and delta or gamma "
                             "(rad) where it has one")
    steady.add_argument("--allow-outside", action="store_true",
                        help="solve for an input outside the vehicle's limits")
    steady.set_defaults(func=_cmd_steady)

    sweep = sub.add_parser("sweep", parents=[common],
                           help="a Monte Carlo campaign from a sweep file, stored as it runs "
                                "(threads or Dask), resumable")
    sweep.add_argument("--spec", required=True, help="sweep TOML file (see docs/sweep_spiral.toml)")
    sweep.add_argument("--out", default="results/sweep",
                       help="campaign folder: the store campaign.zarr and the report (default: "
                            "results/sweep)")
    sweep.add_argument("--workers", type=_positive_int, default=2,
                       help="threads, or worker processes with --scheduler local (default: 2)")
    sweep.add_argument("--scheduler", default=None, metavar="local|tcp://HOST:PORT", type=_given,
                       help="run on Dask: 'local' starts a LocalCluster of --workers processes, an "
                            "address uses a running cluster (pip install 'glider[cluster]')")
    sweep.add_argument("--batch-size", type=_positive_int, default=None, metavar="CASES",
                       help="cases per task (default: about 200 rollouts; a resumed store keeps its own)")
    again = sweep.add_mutually_exclusive_group()
    again.add_argument("--resume", action="store_true",
                       help="continue the campaign in --out: compute only its missing batches")
    again.add_argument("--overwrite", action="store_true",
                       help="replace a campaign already in --out")
    sweep.add_argument("--trajectories", type=_positive_number, default=None, metavar="SECONDS",
                       help="also store every run's position and errors every SECONDS (large)")
    sweep.add_argument("--allow-diverged", action="store_true",
                       help="exit 0 even if a run diverged")
    sweep.set_defaults(func=_cmd_sweep)

    report = sub.add_parser("report", help="tables and figures of a stored campaign, without "
                                           "rerunning it")
    report.add_argument("store", metavar="STORE", help="a campaign folder (or its campaign.zarr)")
    report.add_argument("--out", default=None, help="output folder (default: STORE/report)")
    report.add_argument("--partial", action="store_true",
                        help="report an unfinished campaign's stored cases (said so in the titles)")
    report.add_argument("--feasibility", action="store_true",
                        help="decide per case whether the plant can trim to the reference over the "
                             "ground in the case's current (steady-state solver, 0.05-0.4 s a case) "
                             "and give the percentiles of feasible and infeasible cases apart")
    report.add_argument("--debug", action="store_true", default=argparse.SUPPRESS,
                        help="show tracebacks on errors")
    report.set_defaults(func=_cmd_report)

    vehicles = sub.add_parser("vehicles", parents=[common],
                              help="the real vehicles: published steady states against the model, "
                                   "and the laws on their own scenarios")
    vehicles.add_argument("names", nargs="*", default=None, metavar="VEHICLE",
                          help="vehicles (default: every packaged one, or only the --params "
                               "file's)")
    vehicles.add_argument("--out", default="out/vehicles", help="output folder")
    vehicles.add_argument("--allow-diverged", action="store_true",
                          help="exit 0 even if a run diverged")
    vehicles.set_defaults(func=_cmd_vehicles)

    tune = sub.add_parser("tune-pid", parents=[common],
                          help="retune the PID by optimisation on a scenario")
    tune.add_argument("--scenario", default="arbitrary")
    tune.add_argument("--evaluations", type=_positive_int, default=200)
    tune.add_argument("--write", default=str(packaged_path("pid_retuned.toml")),
                      help="where to write the gains (default: the packaged file)")
    tune.set_defaults(func=_cmd_tune)

    export = sub.add_parser("export", parents=[common],
                            help="the controller and observer as a standalone library for the robot")
    export.add_argument("target", choices=("c",), help="c: a C99 library (no malloc, libm only)")
    export.add_argument("--law", required=True, help=f"the backstepping law ({_law_help()})")
    export.add_argument("--out", required=True, help="output folder (the library, its Makefile, "
                                                     "tests and example)")
    export.add_argument("--float32", action="store_true",
                        help="single precision (an FPU without doubles, e.g. a Cortex-M4F)")
    export.add_argument("--pid-gains", default="paper", choices=("paper", "retuned"),
                        help="packaged PID gains: paper or retuned")
    export.add_argument("--dt", type=_positive_number, default=0.02, help="control period (s)")
    export.set_defaults(func=_cmd_export)
    return parser


_received: list[int] = []
"""The signal that interrupted the last :func:`main` (SIGINT or SIGTERM), for :func:`run`."""

_redelivery: list[threading.Timer] = []
"""An interrupt :func:`_interrupt` delivers again, cancelled when :func:`main` returns first."""


def _interrupt(signum, frame):
    """Ctrl-C and SIGTERM both unwind as a KeyboardInterrupt (atomic files, the journal); the
    signal is remembered so that the process can end by it (:func:`run`). Where the interrupt
    lands where CPython prints and drops exceptions (importlib's module-lock weakref callback, a
    ``__del__``: :func:`_dropping`), it is delivered again a moment later instead; should one be
    dropped all the same, the output folder is not committed (``glider._io.INTERRUPTS``)."""
    _received[:] = [signum]
    INTERRUPTS[:] = [signum]
    if _dropping(frame):                # to the main thread: it may be blocked in a wait
        again = threading.Timer(0.05, signal.pthread_kill, (threading.main_thread().ident, signum))
        again.daemon = True
        _redelivery[:] = [again]
        again.start()
        return
    raise KeyboardInterrupt


def _cancel_redelivery() -> None:
    """Cancel an interrupt :func:`_interrupt` was to deliver again (main handles it itself)."""
    for again in _redelivery:
        again.cancel()
    _redelivery.clear()


def _dropping(frame) -> bool:
    """Whether an exception raised at ``frame`` would be printed and dropped by CPython: it runs
    inside importlib's module-lock weakref callback or a ``__del__``."""
    while frame is not None:
        code = frame.f_code
        if code.co_name == "__del__" or (code.co_name == "cb"
                                         and code.co_filename.startswith("<frozen importlib")):
            return True
        frame = frame.f_back
    return False


def _interrupted(exc: BaseException) -> bool:
    """Whether ``exc`` was raised while an interrupt unwound (a cleanup that failed on the way
    and hid the KeyboardInterrupt in its context)."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, KeyboardInterrupt):
            return True
        seen.add(id(exc))
        exc = exc.__cause__ or exc.__context__
    return False


def _say_interrupted(args) -> int:
    """One line: where the output folder is marked incomplete, or that nothing was written to it
    (an interrupt before the run opened its folder, e.g. while the package was loading)."""
    out = getattr(args, "out", None)
    where = ""
    if out and (Path(out) / JOURNAL).is_file():
        where = f"; {out} is incomplete (see {JOURNAL} there)"
        if args.command_name == "sweep":
            where += "; rerun with --resume to compute only what is missing"
    elif out:
        where = f" before anything was written to {out}"
    print(f"glider: interrupted{where}", file=sys.stderr)
    return EXIT_INTERRUPTED


def _one_line_warnings(fallback, debug=lambda: False):
    """A ``warnings.formatwarning`` that gives every warning one line, as the command line says
    its errors: the package's as their message, the others (NumPy's overflow, a library's
    deprecation) with their category and where they rose, without the source line. ``fallback``
    (Python's own format) is kept where ``debug()`` is true (``--debug``). Formatting, not showing:
    ``warnings.catch_warnings(record=True)`` and pytest still record them."""
    def format_warning(message, category, filename, lineno, line=None):
        if issubclass(category, GliderWarning):
            return f"glider: warning: {message}\n"
        if debug():
            return fallback(message, category, filename, lineno, line)
        first = str(message).strip().splitlines()[0] if str(message).strip() else ""
        return f"glider: warning: {category.__name__}: {first} ({Path(filename).name}:{lineno})\n"
    return format_warning


def _one_line(text: str) -> str:
    """``text`` with its control characters escaped (a key or a path may hold a newline): the
    command line answers in one line."""
    return "".join(c if c.isprintable() or c == " " else repr(c)[1:-1] for c in text)


def _status_of(exc: Exception) -> int:
    """The exit status of a command that raised ``exc``: 2 for a usage error, else 1."""
    return EXIT_USAGE if isinstance(exc, USAGE_ERRORS) else EXIT_FAILURE


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line.

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments (default: ``sys.argv[1:]``).
    """
    _received.clear()
    INTERRUPTS.clear()
    args = None                         # an interrupt while the arguments are parsed has none
    formatted = warnings.formatwarning
    try:
        release_command_start()         # the package's start guard: from here on, main's handling
        with signal_handlers(_interrupt, keep_ignored=True):   # unwinds, as Ctrl-C does
            warnings.formatwarning = _one_line_warnings(formatted,
                                                        lambda: bool(getattr(args, "debug", False)))
            args = build_parser().parse_args(argv)
            args.command = _command(argv)
            try:
                status = args.func(args)
            finally:
                _cancel_redelivery()        # with our handler still in place
            if _received:                   # an interrupt dropped where it rose, not re-sent yet
                raise KeyboardInterrupt
            return status
    except KeyboardInterrupt:
        if getattr(args, "debug", False):
            raise
        return _say_interrupted(args)
    except (GliderError, OSError) as exc:
        if getattr(args, "debug", False):
            raise
        if _interrupted(exc):
            return _say_interrupted(args)
        _clear_progress_bars()
        print(f"glider: error: {_one_line(str(exc))}", file=sys.stderr)
        return _status_of(exc)
    except Exception as exc:  # a bug: say so in one line; --debug shows it
        if getattr(args, "debug", False):
            raise
        if _interrupted(exc):                             # a cleanup failed under the interrupt
            return _say_interrupted(args)
        _clear_progress_bars()
        print(f"glider: internal error: {type(exc).__name__}: {_one_line(str(exc))} (rerun with "
              "--debug for the traceback, and please report it)", file=sys.stderr)
        return EXIT_FAILURE
    finally:
        warnings.formatwarning = formatted
        _cancel_redelivery()
        INTERRUPTS.clear()              # for the next output folder, of this process's API too


def _clear_progress_bars() -> None:
    """Take down the progress bars still on screen (an error found once a bar had started), so
    that the error is a line of its own, not the end of the bar's."""
    std = sys.modules.get("tqdm.std")
    for bar in list(getattr(getattr(std, "tqdm", None), "_instances", ())):
        bar.leave = False
        bar.close()


def run() -> None:
    """The ``glider`` command as a process (the console script and ``python -m glider``): exit
    with :func:`main`'s status (with ``--debug``, where :func:`main` raises, the traceback and then
    the same status), except after Ctrl-C or SIGTERM, where the one line is said and the
    process then ends by that signal, as a shell expects of an interrupted program (its status is
    130 or 143 there; a parent in Python sees -2 or -15). Python ends that way after an uncaught
    KeyboardInterrupt too, and did so, unasked, after some caught ones: an interrupt that
    reached an ``eval`` inside an import (``collections.namedtuple``) left CPython 3.11's
    flag set, and the process ended by SIGINT although ``main`` had returned 130."""
    try:
        status = main()
    except KeyboardInterrupt:           # --debug: the traceback, then the signal as without it
        if not _received:
            raise
        traceback.print_exc()
        status = EXIT_INTERRUPTED
    except Exception as exc:            # --debug: the traceback, then the status as without it
        traceback.print_exc()
        status = _status_of(exc)
    if status == EXIT_INTERRUPTED and _received:
        # Ends the process at once, without Python's shutdown: every output is closed by now (the
        # commands unwind their files, locks and Dask clients on the interrupt).
        sys.stdout.flush()
        sys.stderr.flush()
        signal.signal(_received[0], signal.SIG_DFL)
        signal.raise_signal(_received[0])
    sys.exit(status)


if __name__ == "__main__":
    run()
