"""Reliability: results are never silently wrong, corrupt or mixed. One block per finding of the
reliability review (numbered as there)."""

from __future__ import annotations

import dataclasses
import json
import math
import os
import re
import signal
import subprocess
import sys
import threading
import time
import warnings
from pathlib import Path

import numpy as np
import pytest

import glider
from glider.batch import parse_sweep_spec, run_sweep
from glider.cli import main as cli_main
from glider.experiment import load_run
from glider.outputs import JOURNAL, RUN_MANIFEST, OutputDir, verify

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_VEHICLE = ROOT / "glider" / "data" / "vehicles" / "default.toml"


def _default_sigint() -> None:
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.fixture(autouse=True)
def _sigint_delivered():
    """Ctrl-C as a terminal delivers it, whatever the test run inherited: a shell without job
    control starts background commands with SIGINT ignored, and an ignored SIGINT interrupts
    nothing (the tests below would then see their runs finish)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


def _glider(*args, **kwargs) -> subprocess.Popen:
    """``glider`` in a subprocess, with SIGINT at its default disposition (see above)."""
    return subprocess.Popen([sys.executable, "-m", "glider", *args], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=_default_sigint, **kwargs)


def _edited(source: Path, path: Path, old: str, new: str, count: int = -1) -> Path:
    """``source`` copied to ``path`` with ``old`` (which must be there) replaced by ``new``."""
    text = source.read_text()
    assert old in text
    path.write_text(text.replace(old, new, count))
    return path


def _vehicle(tmp_path, old: str, new: str) -> Path:
    return _edited(DEFAULT_VEHICLE, tmp_path / "vehicle.toml", old, new)


def _wait_for_journal(out: Path, proc: subprocess.Popen, timeout: float) -> None:
    """Poll until the run ``proc`` has opened ``out`` (its journal exists) or has ended; a loaded
    machine takes longer than any fixed delay to get there."""
    deadline = time.monotonic() + timeout
    while not (out / JOURNAL).exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)


def _strict_json(path: Path):
    """The file's JSON, refusing NaN and Infinity (which Python writes but JSON has not)."""
    def refuse(constant):
        raise AssertionError(f"{path} has {constant}, which is not JSON")
    return json.loads(path.read_text(), parse_constant=refuse)


def _complete_files(folder: Path) -> list[Path]:
    """Every final-named file in the folder, checked to be whole (npz loads, PNG ends in IEND)."""
    files = [p for p in folder.rglob("*") if p.is_file() and not p.name.startswith(".")]
    for path in files:
        if path.suffix == ".npz":
            load_run(path)
        elif path.suffix == ".png":
            data = path.read_bytes()
            assert data.startswith(b"\x89PNG") and data.endswith(b"IEND\xaeB`\x82"), path
        elif path.suffix == ".json":
            _strict_json(path)
    return files


# 1. Interrupted or concurrent runs -------------------------------------------------------------

_INTERRUPT_AT_NUMPY = """import os, signal, sys
class Hook:                    # Ctrl-C while the package imports NumPy, its first heavy import
    def find_spec(self, name, path=None, target=None):
        if name == "numpy":
            os.kill(os.getpid(), signal.SIGINT)
sys.meta_path.insert(0, Hook())
from glider.cli import run
run()
"""


def test_1_the_commands_main_takes_over_from_the_start_guard(tmp_path):
    """In the `glider` process the guard is in place once the package is imported, and gone for
    good once `main` starts: what follows is `main`'s handling, then Python's handler again."""
    script = tmp_path / "glider"
    script.write_text("import signal\nimport glider\nfrom glider._start import _interrupted_starting\n"
                      "from glider.cli import main\n"
                      "print(signal.getsignal(signal.SIGINT) is _interrupted_starting)\n"
                      "print(main(['report', 'no-such-folder']))\n"
                      "print(signal.getsignal(signal.SIGINT) is signal.default_int_handler)\n")
    done = subprocess.run([sys.executable, str(script)], cwd=ROOT, capture_output=True, text=True,
                          timeout=120, preexec_fn=_default_sigint)
    assert done.stdout.split() == ["True", "2", "True"], done.stderr


@pytest.mark.parametrize("name, first", [("glider", []), ("other.py", []),
                                         ("other.py", ["-m", "glider"])])
def test_1_interrupted_while_the_command_starts_says_one_line(tmp_path, name, first):
    """Ctrl-C while the `glider` command imports the package (before its own handlers are in
    place): one line and the end by SIGINT, not Python's traceback, and nothing written. A
    script of another name that imports the package keeps Python's KeyboardInterrupt, even
    with `-m glider` among its own arguments."""
    script = tmp_path / name
    script.write_text(_INTERRUPT_AT_NUMPY)
    proc = subprocess.Popen([sys.executable, str(script), *first, "simulate", "--scenario", "spiral",
                             "--duration", "5", "--no-progress", "--out", str(tmp_path / "out")],
                            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=_default_sigint)
    _, err = proc.communicate(timeout=120)
    assert not (tmp_path / "out").exists()
    if name == "glider":
        assert proc.returncode == -signal.SIGINT, err
        assert err == "glider: interrupted while starting, before anything was written\n", err
    else:
        assert "Traceback" in err and err.strip().endswith("KeyboardInterrupt"), err


@pytest.mark.parametrize("delay", [1.0, 2.2, 3.4])
def test_1_interrupted_run_leaves_no_partial_file_and_says_so(tmp_path, delay):
    """SIGINT at several moments of `glider run`: one line, then the process ends by SIGINT (the
    shell's status 130), every final-named file whole, no manifest, the journal present (the
    folder is marked incomplete)."""
    out = tmp_path / "out"
    proc = _glider("run", "--scenario", "spiral", "arbitrary", "--out", str(out), "--no-progress")
    time.sleep(delay)
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=120)
    if proc.returncode == 0:
        pytest.skip("the run finished before the signal")
    if stderr.rstrip().endswith("KeyboardInterrupt") and ", in main\n" not in stderr:
        pytest.skip("a loaded machine: the signal came in Python's own start, before the package's "
                    "first line (Python's traceback; the README says so)")
    assert proc.returncode == -signal.SIGINT, stderr
    if not (out / JOURNAL).is_file():     # a loaded machine: the signal came before the folder opened
        assert stderr.strip().splitlines() in ([f"glider: interrupted before anything was written to {out}"],
                                               ["glider: interrupted"],    # (while parsing the arguments)
                                               # (while the package imports: glider/_start.py)
                                               ["glider: interrupted while starting, before anything "
                                                "was written"])
        assert not out.exists() or not _complete_files(out)
        return
    assert stderr.strip().splitlines() == [f"glider: interrupted; {out} is incomplete (see {JOURNAL} there)"]
    _complete_files(out)
    assert not (out / RUN_MANIFEST).exists()
    with pytest.raises(glider.GliderError, match="no finished glider run"):
        verify(out)


@pytest.mark.parametrize("signum, inside", [(signal.SIGINT, "eval"), (signal.SIGTERM, "eval"),
                                            (signal.SIGINT, "call")])
def test_1_the_process_ends_by_the_signal_that_interrupted_it(tmp_path, signum, inside):
    """The `glider` process says its one line and then ends by the signal it got, SIGINT or
    SIGTERM, also where the interrupt reached an ``eval`` inside an import (what
    ``collections.namedtuple`` does while matplotlib loads). There CPython 3.11 set a flag that
    ended the process by SIGINT after `main` had returned 130, whatever the signal (seen as a rare
    failure of the test above); here the signal is raised inside an ``eval`` on purpose (and,
    for SIGINT, outside one too, where the process used to exit 130)."""
    out = tmp_path / "out"
    raised = f"__import__('signal').raise_signal({int(signum)})"
    command = f'eval("{raised}")' if inside == "eval" else raised
    (tmp_path / "interrupted.py").write_text(   # run with -m, as `python -m glider` is (not -c)
        "import sys, glider.cli as cli\n"
        f"cli._cmd_run = lambda args: {command}\n"
        f"sys.argv = ['glider', 'run', '--out', {str(out)!r}]\n"
        "cli.run()\n")
    proc = subprocess.run([sys.executable, "-m", "interrupted"], cwd=tmp_path, capture_output=True,
                          text=True, preexec_fn=_default_sigint, timeout=120)
    assert proc.returncode == -signum, proc.stderr
    assert proc.stderr.strip().splitlines() == [f"glider: interrupted before anything was written to {out}"]


@pytest.mark.parametrize("where", ["callback", "dropped"])
def test_1_an_interrupt_inside_a_dropping_callback_still_stops_the_run(tmp_path, where):
    """Ctrl-C that lands in importlib's module-lock weakref callback, where CPython prints the
    KeyboardInterrupt and drops it: the run went on to a finished, verified folder and exit 0 with
    a traceback on screen. Now the interrupt is delivered again a moment later ("callback"); and
    should one be dropped all the same ("dropped": raised from a profile hook inside the callback,
    whose frame the handler cannot see), the folder is not committed: one line, the signal."""
    out = tmp_path / "out"
    hook_raises = "os.kill(os.getpid(), signal.SIGINT)" if where == "dropped" else (
        "cli._interrupt(signal.SIGINT, frame)")
    (tmp_path / "interrupted.py").write_text(
        "import os, signal, sys, glider.cli as cli\n"
        "fired = []\n"
        "def hook(frame, event, arg):\n"
        "    if (not fired and event == 'call' and frame.f_code.co_name == 'cb'\n"
        "            and frame.f_code.co_filename.startswith('<frozen importlib')\n"
        "            and signal.getsignal(signal.SIGINT) is cli._interrupt):\n"
        "        fired.append(1)\n"
        f"        {hook_raises}\n"
        "sys.setprofile(hook)\n"
        "sys.argv = ['glider', 'simulate', '--scenario', 'spiral', '--duration', '5',\n"
        f"            '--out', {str(out)!r}]\n"
        "cli.run()\n")
    proc = subprocess.run([sys.executable, "-m", "interrupted"], cwd=tmp_path, capture_output=True,
                          text=True, preexec_fn=_default_sigint, timeout=120)
    assert proc.returncode == -signal.SIGINT, proc.stderr
    assert proc.stderr.strip().splitlines()[-1].startswith("glider: interrupted"), proc.stderr
    if where == "callback":
        assert "Exception ignored" not in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert not (out / RUN_MANIFEST).exists()


def test_1_an_interrupt_dropped_at_a_commands_end_is_not_lost(tmp_path, capsys, monkeypatch):
    """An interrupt dropped in a __del__ as a command ends (no output folder left to refuse its
    commit) makes main answer 'interrupted', not 0; and main leaves nothing behind for the
    process's next output folder (glider._io.INTERRUPTS stayed set, and every later API run's
    folder was left uncommitted)."""
    import glider.cli as cli
    from glider._io import INTERRUPTS

    class Late:
        def __del__(self):
            cli._interrupt(signal.SIGINT, sys._getframe())

    def steady(args):
        Late()                                            # dropped: __del__ runs, returns
        return 0

    monkeypatch.setattr(cli, "_cmd_steady", steady)
    parser = cli.build_parser
    monkeypatch.setattr(cli, "build_parser", lambda: _with_func(parser(), "steady", steady))
    assert cli.main(["steady", "0.05", "0.005", "0.5"]) == cli.EXIT_INTERRUPTED
    assert capsys.readouterr().err == "glider: interrupted\n"
    assert not INTERRUPTS and not cli._redelivery
    with OutputDir(tmp_path / "api", ["api"]) as out:
        glider._io.write_text(out.target("x.txt"), "x")
    assert list(verify(tmp_path / "api")["files"]) == ["x.txt"]


def _with_func(parser, command: str, func):
    """``parser`` with the subcommand ``command`` running ``func``."""
    for action in parser._subparsers._group_actions:
        action.choices[command].set_defaults(func=func)
    return parser


def test_1_the_interrupt_line_says_whether_the_folder_was_opened(tmp_path, capsys):
    """The one line after an interrupt names the journal only where it exists; before the run
    opened its folder it says that nothing was written (and a sweep's --resume hint needs one)."""
    from types import SimpleNamespace

    from glider.cli import EXIT_INTERRUPTED, _say_interrupted

    out = tmp_path / "out"
    for name in ("run", "sweep"):
        assert _say_interrupted(SimpleNamespace(out=str(out), command_name=name)) == EXIT_INTERRUPTED
        assert capsys.readouterr().err == f"glider: interrupted before anything was written to {out}\n"
    out.mkdir()
    (out / JOURNAL).write_text("{}")
    _say_interrupted(None)                                  # the arguments not parsed yet
    assert capsys.readouterr().err == "glider: interrupted\n"
    _say_interrupted(SimpleNamespace(out=str(out), command_name="sweep"))
    assert capsys.readouterr().err == (f"glider: interrupted; {out} is incomplete (see {JOURNAL} there); "
                                       "rerun with --resume to compute only what is missing\n")


def test_1_an_interrupt_during_a_write_comes_after_it(tmp_path):
    """Ctrl-C while an npz is being written (the zip file NumPy writes): the interrupt is held
    back until the write is done, then raised; no partial file is left and the final-named file,
    if there, is whole. Raised inside the write it left the zip half-closed, whose cleanup raised a
    ValueError that hid the interrupt (an 'internal error' from `glider run`, seen in CI)."""
    from glider._io import atomic_path

    path, finished = tmp_path / "run.npz", []
    with pytest.raises(KeyboardInterrupt):
        with atomic_path(path) as tmp:
            os.kill(os.getpid(), signal.SIGINT)
            with open(tmp, "wb") as handle:
                np.savez(handle, x=np.arange(200_000))
            finished.append(True)
    assert finished
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".partial")]
    if path.exists():
        assert np.load(path)["x"].size == 200_000


def test_1_a_cleanup_error_under_an_interrupt_is_reported_as_the_interrupt(monkeypatch, capsys,
                                                                            tmp_path):
    """A command whose cleanup fails while an interrupt unwinds (the error's context is the
    KeyboardInterrupt): `glider` says "interrupted" in one line and exits 130, not an internal
    error."""
    import glider.cli as cli

    def broken(args):
        try:
            raise KeyboardInterrupt
        except KeyboardInterrupt:
            raise ValueError("Can't close the ZIP file while there is an open writing handle") from None

    monkeypatch.setattr(cli, "_cmd_run", broken)
    assert cli_main(["run", "--out", str(tmp_path / "out"), "--no-progress"]) == 130
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("glider: interrupted"), err


def test_1_rerun_never_leaves_an_earlier_runs_files_looking_current(tmp_path):
    """A finished run, then an interrupted rerun into the same folder with another vehicle: none
    of the first run's files is left beside the second's."""
    out = tmp_path / "out"
    assert cli_main(["run", "--scenario", "spiral", "--loops", "bc-exact", "pid-paper",
                     "--out", str(out), "--no-progress"]) == 0
    first = verify(out)
    assert "metrics.md" in first["files"] and "runs/spiral_bc-exact.npz" in first["files"]
    heavy = _vehicle(tmp_path, "value = 5.2,", "value = 5.6,")
    proc = _glider("run", "--params", str(heavy), "--out", str(out), "--no-progress")
    _wait_for_journal(out, proc, timeout=60.0)     # interrupt once the rerun has opened the folder
    time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    proc.communicate(timeout=120)
    assert proc.returncode == -signal.SIGINT
    journal = json.loads((out / JOURNAL).read_text())
    assert str(heavy) in journal["command"]
    present = {str(p.relative_to(out)) for p in _complete_files(out)} - {JOURNAL}
    assert present <= set(journal["files"])            # only the second run's files are there
    assert not (out / RUN_MANIFEST).exists()
    assert not present & (set(first["files"]) - set(journal["files"]))


def test_1_a_rerun_that_fails_before_writing_leaves_the_earlier_run_as_it_was(tmp_path, capsys):
    """A usage error that a command finds only once its folder is open (simulate's duration, a
    loop the scenario cannot run), or any failure before the rerun names its first file, leaves
    the earlier finished run whole: its manifest verifies and no journal says it is incomplete."""
    out = tmp_path / "out"
    assert cli_main(["simulate", "--scenario", "spiral", "--duration", "2", "--out", str(out)]) == 0
    first = verify(out)
    for argv in (["--duration", "0"], ["--controller", "bc-vertical"],
                 ["--controller", "bc", "bc-robust", "--dt", "0.5", "--substeps", "3"],  # the 2nd
                 ["--controller", "bc", "bc-vertical"],                               # refused
                 ["--controller", "bc", "bc-exact+obs", "--dt", "0.3", "--substeps", "2"]):
        assert cli_main(["simulate", "--scenario", "spiral", *argv, "--out", str(out)]) == 2
        assert verify(out) == first and not (out / JOURNAL).exists()
    capsys.readouterr()
    with pytest.raises(RuntimeError), OutputDir(out, ["test"]):
        raise RuntimeError("found late")
    assert verify(out) == first
    with OutputDir(out, ["test"]) as again:                 # the first file replaces the run
        glider._io.write_text(again.target("a.txt"), "new")
        assert not (out / RUN_MANIFEST).exists() and (out / JOURNAL).exists()
    assert set(verify(out)["files"]) == {"a.txt"}
    assert not any((out / name).exists() for name in first["files"])


def test_1_concurrent_runs_into_one_folder_are_refused(tmp_path):
    """A second run into a folder another run is writing to is refused at once (exit 2, one
    line); the first finishes with a verified manifest."""
    out = tmp_path / "out"
    first = _glider("run", "--scenario", "spiral", "--out", str(out), "--no-progress")
    _wait_for_journal(out, first, timeout=5.0)
    started = time.perf_counter()
    second = _glider("run", "--scenario", "spiral", "--out", str(out), "--no-progress")
    _, err = second.communicate(timeout=60)
    assert time.perf_counter() - started < 20
    assert second.returncode == 2 and "another glider run is writing to" in err
    assert len(err.strip().splitlines()) == 1
    assert first.wait(timeout=120) == 0
    verify(out)


def test_1_output_dir_records_inputs_and_hashes(tmp_path):
    with OutputDir(tmp_path / "o", ["test"], {"vehicle": DEFAULT_VEHICLE}) as out:
        glider._io.write_text(out.target("a/b.txt"), "hello")
        assert (out.path / JOURNAL).exists()
    data = verify(tmp_path / "o")
    assert data["files"] == {"a/b.txt": glider._io.sha256(tmp_path / "o" / "a" / "b.txt")}
    assert data["inputs"]["vehicle"]["sha256"] == glider._io.sha256(DEFAULT_VEHICLE)
    gains = glider._data.packaged_path("controllers.toml")     # the packaged gains, always
    assert data["inputs"]["controllers"] == {"path": str(gains), "sha256": glider._io.sha256(gains)}
    (tmp_path / "o" / "a" / "b.txt").write_text("changed")
    with pytest.raises(glider.GliderError, match="differs from"):
        verify(tmp_path / "o")


# 2. Early divergence ---------------------------------------------------------------------------

@pytest.mark.parametrize("old, new", [("value = 0.02,", "value = 2e-5,"),
                                      ("value = -0.3,   unit = \"m s/rad\", note = \"roll",
                                       "value = 3.0,   unit = \"m s/rad\", note = \"roll")])
def test_2_runs_that_diverge_early_still_give_every_output(tmp_path, capsys, old, new):
    """J1 = 2e-5 (or K_q1 = 3) makes runs diverge within steps: `glider run` still writes every
    figure, table and run file, finishes its manifest, and exits 1 naming the diverged runs."""
    vehicle = _vehicle(tmp_path, old, new)
    out = tmp_path / "out"
    code = cli_main(["run", "--params", str(vehicle), "--scenario", "spiral", "--out", str(out),
                     "--no-progress"])
    err = capsys.readouterr().err
    assert code == 1 and "runs diverged" in err
    data = verify(out)
    assert {"metrics.md", "spiral.png", "spiral_observer.png"} <= set(data["files"])
    assert "(diverged)" in (out / "metrics.md").read_text()
    rows = _strict_json(out / "metrics.json")             # a diverged run's errors are null, not NaN
    assert any(value is None for row in rows for value in row.values())
    assert cli_main(["run", "--params", str(vehicle), "--scenario", "spiral", "--out", str(out),
                     "--no-progress", "--allow-diverged"]) == 0


# 3. Thread safety ------------------------------------------------------------------------------

def _in_threads(fn, items, n=4):
    results = [None] * len(items)

    def work(k):
        for i in range(k, len(items), n):
            results[i] = fn(items[i])

    threads = [threading.Thread(target=work, args=(k,)) for k in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return results


def test_3_shared_objects_give_serial_results_from_four_threads(params, rng):
    """Model, both backstepping laws, steady_state and simulate shared by 4 threads: every result
    equals the serial one bitwise (the finding: 643 of 20,000 rhs results wrong)."""
    from tests.conftest import random_input, random_state
    from tests.samplers import random_reference

    model = glider.Model(params)
    laws = [glider.BacksteppingController(params, law=law) for law in ("simplified", "exact")]
    items = [(random_state(rng), random_input(rng, params)) for _ in range(4000)]
    refs = [glider.ReferencePoint(*random_reference(rng, x)) for x, _ in items]

    def evaluate(i):
        x, u = items[i]
        return (model.rhs(x, u), model.jacobians(x, u)[0], *(c.step(x, refs[i]).u for c in laws))

    serial = [evaluate(i) for i in range(len(items))]
    threaded = _in_threads(evaluate, list(range(len(items))))
    for a, b in zip(serial, threaded, strict=True):
        for p, q in zip(a, b, strict=True):
            assert np.array_equal(p, q)
    inputs = [(0.05, 0.005, d) for d in np.linspace(-0.9, 0.9, 8)]
    assert [s.x.tolist() for s in _in_threads(lambda u: glider.steady_state(params, u), inputs)] \
        == [glider.steady_state(params, u).x.tolist() for u in inputs]
    loops = ["bc-exact", "pid-paper+obs", "bc-simplified+dr", "pid-retuned"]
    runs = _in_threads(lambda lab: glider.simulate("arbitrary", lab, params=params, duration=40.0).x,
                       loops)
    for label, x in zip(loops, runs, strict=True):
        assert np.array_equal(x, glider.simulate("arbitrary", label, params=params, duration=40.0).x)


def test_3_an_object_with_a_runs_memory_refuses_a_second_thread(params):
    """The robust law (the vertical law by the same guard), the PID and the observer hold one
    run's memory: a second thread stepping one while a first is inside gets SharedRunError at once
    (they took turns on a lock and mixed their runs silently: 0 of 4 threads matched the serial
    run). A run handed from one thread to another between steps goes on."""
    from glider.observer import VelocityObserver

    s = glider.steady_state(params, [0.05, 0.005, 0.0])
    xd = glider.Model(params).rhs(s.x, s.u)
    ref = glider.ReferencePoint.of(np.r_[s.x[:3], s.x[4]], np.r_[xd[:3], xd[4]], np.zeros(4), u=s.u)
    y = np.r_[s.x[:6], s.x[9:]]
    observer = VelocityObserver(params)
    observer.start(s.x, np.zeros(9), 0.0)
    objects = {"robust": (glider.BacksteppingController(params, law="robust"),
                          lambda o: o.step(s.x, ref, 0.02)),
               "pid": (glider.PIDController(params), lambda o: o.step(s.x, ref, 0.02)),
               "observer": (observer, lambda o: o.step(y, s.u, 0.02))}
    for name, (obj, call) in objects.items():
        _second_thread_refused(obj, "step_fn" if name == "observer" else "function", call)
    import copy

    for name, (obj, call) in objects.items():    # a copy is another run, with a guard of its own
        for copier in (copy.copy, copy.deepcopy):            # (deepcopy had been a TypeError)
            clone = copier(obj)
            assert clone._lock is not obj._lock
            with obj._lock:                      # the original inside a step: the copy is not refused
                call(clone)
            call(obj)                            # the same run from the same memory: the same step
            arrays = [k for k, v in vars(obj).items() if isinstance(v, np.ndarray)]
            assert arrays, name
            for key in arrays:                   # the memory after it, and the copy's its own
                np.testing.assert_array_equal(vars(clone)[key], vars(obj)[key], err_msg=f"{name} {key}")
                assert vars(clone)[key] is not vars(obj)[key] or copier is copy.copy


def _second_thread_refused(obj, attribute: str, call) -> None:
    """``call(obj)`` from a second thread while a first waits inside its compiled function:
    SharedRunError; then a step from a third thread, once the first is done, goes on."""
    from glider.errors import SharedRunError

    inside, release, done = threading.Event(), threading.Event(), []
    compiled = getattr(obj, attribute)

    class Held:                                       # the first thread waits inside its step
        def evaluate(self, **kwargs):
            inside.set()
            release.wait(10)
            return compiled.evaluate(**kwargs)

    setattr(obj, attribute, Held())
    first = threading.Thread(target=lambda: done.append(call(obj)))
    first.start()
    assert inside.wait(10)
    with pytest.raises(SharedRunError, match="is being stepped by another thread"):
        call(obj)
    release.set()
    first.join()
    setattr(obj, attribute, compiled)
    handed = threading.Thread(target=lambda: done.append(call(obj)))
    handed.start()
    handed.join()
    assert len(done) == 2                             # the first step and the handed-over one
    call(obj)


# 4. Output names -------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["../../X", "/abs/path", "a/b", ".hidden", "", "x y"])
def test_4_unsafe_scenario_names_are_refused(name):
    table = {"name": name, "duration": 10.0, "segments": [{"start": 0, "m0": 0.05, "rp1": 0.005,
                                                            "delta": 0}]}
    with pytest.raises(glider.ScenarioError, match=r"s.toml: \[name\]"):
        glider.scenario.parse_scenario(table, "s.toml")


def test_4_nothing_is_written_outside_the_output_folder(tmp_path):
    with OutputDir(tmp_path / "o", ["test"]) as out:
        for bad in ("../escape.txt", "/tmp/escape.txt", "a/../../b"):
            with pytest.raises(glider.ArgumentError):
                out.target(bad)
    assert not (tmp_path / "escape.txt").exists()


# 5. A command line that answers like a tool ----------------------------------------------------

@pytest.mark.parametrize("argv, match", [
    (["simulate", "--scenario", "loop-the-loop", "--out", "{tmp}/o"], "no such scenario"),
    (["run", "--params", "{tmp}/absent.toml", "--out", "{tmp}/o"], "absent.toml: [file] does not exist"),
    (["run", "--params", "{tmp}/bad.toml", "--out", "{tmp}/o"], "bad.toml: [toml] not valid TOML"),
    (["run", "--out", "{tmp}/a_file"], "exists and is not a folder"),
    (["run", "--out", "/proc/glider-out"], "cannot be written"),
    (["sweep", "--spec", "{tmp}/bad.toml", "--out", "{tmp}/o"], "bad.toml: [toml] not valid TOML"),
    (["sweep", "--spec", "docs/sweep_spiral.toml", "--workers", "0"], "--workers: must be a positive"),
    (["steady", "0.05", "0.005"], "vehicle default needs 3 inputs (m0, rp1, delta), got 2"),
    (["steady"], "the following arguments are required: U"),
    (["steady", "0.05", "0.005", "10"], "outside the vehicle's limits"),
    (["simulate", "--scenario", "spiral", "--dt", "nan", "--out", "{tmp}/o"], "must be finite"),
    (["simulate", "--scenario", "spiral", "--duration", "0.001", "--out", "{tmp}/o"],
     "must be at least one control period"),
    (["nonsense"], "invalid choice"),
    (["simulate", "--scenario", "spiral", "--current", "0,x,0", "--out", "{tmp}/o"],
     "argument --current: must be a number"),
    (["simulate", "--scenario", "spiral", "--current", "0,0", "--out", "{tmp}/o"],
     "must be three numbers N,E,D"),
    (["simulate", "--scenario", "spiral", "--current-profile", "{tmp}/bad.toml", "--out", "{tmp}/o"],
     "bad.toml: [row 1] the header must name depth, east and north"),
    (["simulate", "--scenario", "spiral", "--actuators", "fast", "--out", "{tmp}/o"],
     "invalid choice"),
    (["simulate", "--scenario", "spiral", "--controller", "bc", "pid", "--dt", "1.0", "--out", "{tmp}/o"],
     "dt / substeps = 1 s is longer than the longest RK4 step of the vehicle, 0.2 s"),
    (["simulate", "--scenario", "spiral", "--controller", "bc-exact+obs", "--dt", "0.5", "--substeps",
      "3", "--out", "{tmp}/o"], "dt = 0.5 s is longer than the observer's longest period"),
    (["simulate", "--scenario", "rogue-sawtooth", "--params", "rogue", "--controller", "bc-vertical",
      "--feedback", "observer", "--out", "{tmp}/o"], "loop bc-vertical has no observer variant"),
    (["simulate", "--scenario", "spiral", "--current-profile", "", "--out", "{tmp}/o"],
     "argument --current-profile: must not be empty"),                      # had been still water
    (["sweep", "--spec", "docs/sweep_spiral.toml", "--scheduler", "", "--out", "{tmp}/o"],
     "argument --scheduler: must not be empty"),                            # had been threads
    (["sweep", "--spec", "docs/sweep_spiral.toml", "--scheduler", "tcp://localhost", "--out", "{tmp}/o"],
     "--scheduler tcp://localhost: cannot connect (missing port"),          # an internal error
    (["steady", "0.05", "0.005", "0", "--params", "{tmp}/" + "a" * 300 + ".toml"],
     ".toml: [file] cannot be read: File name too long"),                   # a raw errno, exit 1
    (["report", "{tmp}/" + "a" * 300, "--out", "{tmp}/o"], "cannot be read: File name too long"),
    (["sweep", "--spec", "docs/sweep_spiral.toml", "--out", "{tmp}/" + "a" * 300],
     "cannot be used: File name too long"),
    (["tune-pid", "--scenario", "spiral", "--write", "{tmp}/" + "a" * 300 + ".toml"],
     "cannot be written: File name too long"),
    (["simulate", "--scenario", "{tmp}/newline.toml", "--out", "{tmp}/o"],
     "newline.toml: [bad\\nkey] unknown field"),                            # three lines had
])
def test_5_user_errors_are_one_line_and_exit_2(tmp_path, capsys, argv, match):
    (tmp_path / "bad.toml").write_text("name = [")
    (tmp_path / "newline.toml").write_text('"bad\\nkey" = 1\n')   # a TOML escape: a newline in the key
    (tmp_path / "a_file").write_text("")
    argv = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    try:
        code = cli_main(argv)
    except SystemExit as exc:  # argparse's own exit path
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("glider: error: ") and match in lines[0], err
    assert "Traceback" not in err


def test_5_out_is_checked_before_any_work(tmp_path, capsys):
    """A bad --out is refused before the simulations start (well under the run's time)."""
    (tmp_path / "f").write_text("")
    started = time.perf_counter()
    assert cli_main(["run", "--out", str(tmp_path / "f")]) == 2
    assert time.perf_counter() - started < 1.0


def test_5_debug_shows_the_traceback(tmp_path):
    """--debug adds the traceback and keeps the exit status (2 for a usage error; it was 1,
    Python's for an uncaught exception)."""
    proc = _glider("--debug", "steady", "0.05", "0.005", "10")
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 2 and "Traceback" in err and "ArgumentError" in err


# 6. No silent full dive ------------------------------------------------------------------------

def _law_outputs(params):
    return [glider.BacksteppingController(params, law="simplified"),
            glider.BacksteppingController(params, law="exact"), glider.PIDController(params)]


def test_6_a_non_finite_command_gives_the_flag_and_the_safe_input(params):
    """A reference 1e160 m away makes the raw command non-finite: every law raises non_finite
    and applies the neutral trim (0, 0, 0), never the lower limits (the finding's full dive)."""
    x = glider.steady_state(params, [0.05, 0.005, 0.0]).x
    ref = glider.ReferencePoint.of([1e160, 1e160, 0.5, -0.4], np.zeros(4), np.zeros(4))
    for ctrl in _law_outputs(params):
        out = ctrl.step(x, ref, 0.02)
        assert out.flags["non_finite"], type(ctrl).__name__
        assert not np.isfinite(out.u_raw).all() or not np.isfinite(out.errors).all()
        np.testing.assert_array_equal(out.u, [0.0, 0.0, 0.0])


def test_6_fuzz_extreme_inputs(params):
    """10^5 extreme states and references (positions to 1e150 m, rates to 1e200) through both laws
    and the PID: the command is always finite and within limits, and whenever an intermediate is
    not finite the flag is raised and the safe input applied."""
    rng = np.random.default_rng(6)
    lower, upper = params.limits.lower, params.limits.upper
    fns = {law: glider._native.function(name, p=params, gains=glider.BacksteppingGains.default())
           for law, name in (("simplified", "glider_controller"), ("exact", "glider_controller_exact"))}
    pid = glider._native.function("glider_pid", p=params, gains=glider.BacksteppingGains.default(),
                                  pid_gains=glider.PIDGains.load("paper"), dt=0.02)
    flag = glider._manifest.vector("flags").index("non_finite")
    raised = 0
    for i in range(100_000):
        scale = 10.0 ** rng.uniform(-3, 200, 4)
        x = rng.standard_normal(12) * np.repeat(scale[:3], [3, 3, 6])
        x[3:6] = rng.uniform(-4, 4, 3)
        ref = [rng.standard_normal(4) * 10.0 ** rng.uniform(-3, 150) for _ in range(3)]
        if i % 3 == 2:
            out = pid.evaluate(x=x, pd=ref[0], dpd=ref[1], pid_state=np.r_[rng.standard_normal(6), 1])
        else:
            out = fns["simplified" if i % 3 == 0 else "exact"].evaluate(x=x, pd=ref[0], dpd=ref[1],
                                                                         ddpd=ref[2])
        u = out["u"]
        assert np.isfinite(u).all() and np.all(u >= lower) and np.all(u <= upper), (i, u)
        inner = [out["u_raw"], out["errors"], out["zeta"]] + ([out["F"]] if "F" in out else [])
        bad = not all(np.isfinite(v).all() for v in inner)
        assert bool(out["flags"][flag]) == bad, i
        if bad:
            raised += 1
            np.testing.assert_array_equal(u, np.zeros(3))
    assert raised > 1000        # the fuzz does reach the non-finite branch


def test_6_the_rollout_agrees(params):
    """In a closed loop the same case stops the run with reason 'non-finite input' (nothing
    applied), in both engines."""
    far = glider.scenario.Scenario("far", "", 1.0, np.r_[1e160, np.zeros(11)],
                                   glider.scenario.load_scenario("spiral").segments)
    for engine in ("rollout", "python"):
        r = glider.simulate(far, "bc", law="exact", params=params, engine=engine)
        assert r.status == "diverged" and "law's input became non-finite" in r.message


# 7. Physical steady states only ----------------------------------------------------------------

def test_7_non_physical_and_outside_inputs_are_errors(params):
    with pytest.raises(glider.SteadyStateError, match=r"m0 = -0.05.*flies backwards.*alpha"):
        glider.steady_state(params, [-0.05, 0.005, 0.0])
    with pytest.raises(glider.ArgumentError, match="m0 = 5 is outside the vehicle's limits"):
        glider.steady_state(params, [5, 0.5, 0])
    with pytest.raises(glider.SteadyStateError, match=r"theta\| = 96.5 deg"):
        glider.steady_state(params, [5, 0.5, 0], allow_outside=True)
    with pytest.raises(glider.ArgumentError, match="delta = 10 is outside"):
        glider.steady_state(params, [0.05, 0.005, 10.0])
    s = glider.steady_state(params, [0.1, 0.007, 1.0])          # the envelope's corner still solves
    assert s.radius == pytest.approx(0.390, abs=1e-3)


# 8. Smaller findings ---------------------------------------------------------------------------

def test_8_finite_huge_inputs_warn(params):
    model = glider.Model(params)
    x = np.zeros(12)
    x[6:9] = 1e200
    with pytest.warns(glider.errors.NonFiniteWarning, match="overflowed"):
        model.rhs(x, [0.05, 0, 0])


def test_8_numpy_scalars_are_accepted(params):
    r = glider.simulate("spiral", params=params, dt=np.float32(0.02), substeps=np.int64(2),
                        duration=np.float64(1.0))
    assert r.t.size == 51 and r.settings["substeps"] == 2


def test_8_duration_below_dt_and_memory_hungry_runs_are_refused(params, monkeypatch):
    with pytest.raises(glider.ArgumentError, match="at least one control period"):
        glider.simulate("spiral", params=params, duration=0.01)
    started = time.perf_counter()
    with pytest.raises(glider.ArgumentError, match=r"needs \d+\.\d GiB.*record_every"):
        glider.simulate("spiral", params=params, duration=1e9)
    assert time.perf_counter() - started < 1.0                      # refused before allocating
    monkeypatch.setenv("GLIDER_MEMORY_LIMIT_GB", "0.001")
    with pytest.raises(glider.ArgumentError, match="more than the 0.0 GiB allowed"):
        glider.simulate("spiral", params=params)
    for text in ("nan", "inf", "-1", "0"):          # nan and inf had switched the guard off
        monkeypatch.setenv("GLIDER_MEMORY_LIMIT_GB", text)
        with pytest.raises(glider.ArgumentError, match="must be a positive, finite number of GiB"):
            glider.simulate("spiral", params=params, duration=1e9)


@pytest.mark.parametrize("engine", ["rollout", "python"])
def test_8_record_every_keeps_every_nth_record(params, engine):
    full = glider.simulate("arbitrary", "bc-exact+obs", params=params, duration=30.0)
    thin = glider.simulate("arbitrary", "bc-exact+obs", params=params, duration=30.0,
                           record_every=7, engine=engine)
    np.testing.assert_array_equal(thin.t, full.t[::7])
    np.testing.assert_allclose(thin.x, full.x[::7], rtol=0, atol=1e-9)
    np.testing.assert_array_equal(thin.reference.u, full.reference.u[::7])
    with pytest.raises(glider.ArgumentError, match="record_every must be a positive integer"):
        glider.simulate("spiral", params=params, record_every=0)


def test_8_singular_warning_once_per_call_site(params):
    model = glider.Model(params)
    x = np.zeros(12)
    x[4], x[6] = math.pi / 2, 0.2
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("default")
        for _ in range(50):
            model.rhs(x + np.r_[np.zeros(4), 1e-9 * _, np.zeros(7)], [0.05, 0, 0])
    assert len([w for w in caught if issubclass(w.category, glider.SingularConfigurationWarning)]) == 1


def test_8_load_run_checks_keys_and_shapes(params, tmp_path):
    r = glider.simulate("spiral", params=params, duration=2.0)
    path = r.save(tmp_path / "run.npz")
    data = load_run(path)
    for drop, match in (("record_u", r"\[record_u\] missing"), ("settings", r"\[settings\] missing")):
        np.savez(tmp_path / "bad.npz", **{k: v for k, v in data.items() if k != drop})
        with pytest.raises(glider.errors.RunFileError, match=match):
            load_run(tmp_path / "bad.npz")
    np.savez(tmp_path / "bad.npz", **{**data, "record_x": data["record_x"][:-1]})
    with pytest.raises(glider.errors.RunFileError, match=r"\[record_x\] has shape"):
        load_run(tmp_path / "bad.npz")
    (tmp_path / "junk.npz").write_bytes(b"not a zip")
    with pytest.raises(glider.errors.RunFileError, match=r"\[file\] is not a readable run file"):
        load_run(tmp_path / "junk.npz")


def test_8_a_huge_sweep_is_refused_before_any_case_is_made(params):
    from glider.batch import SweepSpec, run_sweep

    spec = SweepSpec(scenario="spiral", runs=100_000_000)
    started = time.perf_counter()
    with pytest.raises(glider.ArgumentError, match="GiB of metrics"):
        run_sweep(spec, params=params, progress=False)
    assert time.perf_counter() - started < 1.0


def test_8_a_sweep_that_diverges_exits_non_zero(tmp_path, capsys):
    spec = tmp_path / "s.toml"
    spec.write_text('scenario = "spiral"\nruns = 2\nduration = 20.0\ncontrollers = ["bc-exact"]\n')
    vehicle = _vehicle(tmp_path, "value = 0.02,", "value = 2e-5,")
    code = cli_main(["sweep", "--spec", str(spec), "--params", str(vehicle), "--out",
                     str(tmp_path / "o"), "--no-progress"])
    assert code == 1 and "2 of 2 runs diverged" in capsys.readouterr().err


def test_8_the_stale_build_message_names_a_real_make_target():
    from glider._manifest import REBUILD

    targets = {line.split(":")[0] for line in (ROOT / "Makefile").read_text().splitlines()
               if line and not line[0].isspace() and ":" in line}
    assert "make setup" in REBUILD and "setup" in targets


def test_8_output_files_keep_the_umask(tmp_path):
    glider._io.write_text(tmp_path / "x.txt", "x")
    mode = os.stat(tmp_path / "x.txt").st_mode & 0o777
    umask = os.umask(0)
    os.umask(umask)
    assert mode == 0o666 & ~umask


def test_8_a_vehicle_file_that_is_not_utf8_is_a_data_file_error(tmp_path):
    bad = tmp_path / "v.toml"
    bad.write_bytes(b"\xff\xfe\x00")
    with pytest.raises(glider.ParameterError, match=r"v.toml: \[toml\] is not UTF-8"):
        glider.load_params(bad)
    assert dataclasses.is_dataclass(glider.load_params())


# 9. The second review of the command line: bad input that reached an internal error, exited 0
# or did not name its file ------------------------------------------------------------------

def _lake(tmp_path, old: str, new: str) -> Path:
    return _edited(ROOT / "glider" / "data" / "missions" / "lake-survey.toml",
                   tmp_path / "mission.toml", old, new, 1)


def _spiral(tmp_path, old: str, new: str) -> Path:
    return _edited(ROOT / "glider" / "data" / "scenarios" / "spiral.toml",
                   tmp_path / "scenario.toml", old, new, 1)


@pytest.mark.parametrize("argv, files, match", [
    (["simulate", "--scenario", "spiral", "--duration", "1e308", "--out", "{tmp}/o"], {},
     "inf control periods, more than the 1e+12"),
    (["simulate", "--scenario", "spiral", "--dt", "5e-324", "--out", "{tmp}/o"], {},
     "control periods, more than the 1e+12"),
    (["simulate", "--scenario", "spiral", "--substeps", "100000", "--out", "{tmp}/o"], {},
     "substeps must be at most 10000"),
    (["simulate", "--scenario", "spiral", "--controller", "bc", "bc", "--out", "{tmp}/o"], {},
     "'bc' is the loop 'bc-simplified' of 'bc' again"),
    (["simulate", "--scenario", "spiral", "--controller", "bc-exact+obs", "--feedback", "state",
      "--out", "{tmp}/o"], {}, "contradicts --controller bc-exact+obs"),
    (["simulate", "--scenario", "spiral", "--controller", "bc-exact", "--law", "simplified",
      "--out", "{tmp}/o"], {}, "--law simplified contradicts --controller bc-exact"),
    (["simulate", "--scenario", "spiral", "--controller", "pid", "--law", "exact", "--out", "{tmp}/o"], {},
     "--law exact is for the backstepping law; --controller pid has none"),
    (["simulate", "--scenario", "spiral", "--controller", "bc", "--pid-gains", "retuned", "--out", "{tmp}/o"],
     {}, "--pid-gains retuned is for the PID; --controller bc has none"),
    (["simulate", "--scenario", "spiral", "--controller", "pid-retuned", "--pid-gains", "paper",
      "--out", "{tmp}/o"], {}, "--pid-gains paper contradicts --controller pid-retuned"),
    (["simulate", "--scenario", "spiral", "--out", ""], {}, "--out must name a folder"),
    (["simulate", "--scenario", "{tmp}/scenario.toml", "--out", "{tmp}/o"],
     {"scenario": ("m0 = 0.05", "m0 = 5")},
     "scenario.toml: [segments[0].m0] 5 is outside vehicle default's limits"),
    (["simulate", "--scenario", "spiral", "--current-profile", "{tmp}/p.csv", "--out", "{tmp}/o"],
     {"p.csv": b"\xff\xfe"}, "p.csv: [file] is not UTF-8 text"),
    (["simulate", "--scenario", "spiral", "--current-profile", "{tmp}/p.csv", "--out", "{tmp}/o"],
     {"p.csv": b"depth,east,north\n5,0.1,0\n-1,0,0\n"}, "p.csv: [row 3] depth must be at least 0 m"),
    (["simulate", "--scenario", "spiral", "--current-profile", "{tmp}/p.csv", "--out", "{tmp}/o"],
     {"p.csv": b"depth,east,north\n5,0.1,0\n2,0,0\n"}, "p.csv: [row 3] depths must increase"),
    (["simulate", "--scenario", "spiral", "--current-profile", "{tmp}/p.csv", "--out", "{tmp}/o"],
     {"p.csv": b"depth,east,north\n5,0.1,0,7\n"}, "p.csv: [row 2] has 4 fields, the header 3"),
    (["run", "--params", "rogue", "--out", "{tmp}/o"], {}, "use `glider vehicles rogue`"),
    (["simulate", "--scenario", "spiral", "--controller", "pid", "--pid-gains", "nosuch", "--out", "{tmp}/o"],
     {}, "argument --pid-gains: invalid choice: 'nosuch'"),
    (["simulate", "--scenario", "spiral", "--dt", "0", "--out", "{tmp}/o"], {},
     "argument --dt: must be positive"),
    (["run", "--loops", "nosuch", "--out", "{tmp}/o"], {}, "--loops: unknown loop 'nosuch'"),
    (["mission", "lake-survey", "--compare", "foo", "--out", "{tmp}/o"], {},
     "--compare: unknown surfacing rule"),
    (["mission", "lake-survey", "--compare", "at_waypoints+at_waypoints", "--out", "{tmp}/o"], {},
     "--compare: surfacing rule 'at_waypoints' is named twice"),
    (["mission", "lake-survey", "--compare", "every_yos=2+", "--out", "{tmp}/o"], {},
     "--compare: an empty surfacing rule in 'every_yos=2+'"),
    ([], {}, "give a command (run, simulate"),
    (["simulate", "--scenario", "{tmp}/scenario.toml", "--out", "{tmp}/o"],
     {"scenario": ("duration = 300.0", "duration = 300.0\n[current]\nprofile = 5")},
     "scenario.toml: [current.profile] must be a list of [depth, east, north] rows"),
    (["simulate", "--scenario", "{tmp}/scenario.toml", "--out", "{tmp}/o"],
     {"scenario": ("duration = 300.0", "duration = 300.0\n[current]\nprofile_csv = 5")},
     "scenario.toml: [current.profile_csv] must be the path of a CSV file"),
    (["simulate", "--scenario", "{tmp}/scenario.toml", "--out", "{tmp}/o"],
     {"scenario": ("m0 = 0.05", "m0 = 0.0")},
     "scenario.toml: [segments[0]] the copy starts in the steady glide of its first inputs: m0 must be"),
    (["mission", "{tmp}/mission.toml", "--out", "{tmp}/o"],
     {"mission": ("[run]", "[guidance]\nm0 = 5.0\n[run]")},
     "mission.toml: [guidance] the vehicle deploys in the steady dive glide of guidance.m0 and"),
    (["sweep", "--spec", "{tmp}/s.toml", "--out", "{tmp}/o"],
     {"s.toml": b'scenario = "spiral"\nruns = 2\nduration = 1e12\n'},
     "s.toml: [duration] must be from one control period"),
    (["run", "--scenario", "spiral", "spiral", "--out", "{tmp}/o"], {},
     "--scenario: 'spiral' is given twice"),
    (["run", "--no-field", "--scenario", "spiral", "{tmp}/scenario.toml", "--out", "{tmp}/o"],
     {"scenario": ("duration = 300.0", "duration = 20.0")}, "are both named 'spiral'"),
    (["sweep", "--spec", "{tmp}/s.toml", "--out", "{tmp}/o"], {"s.toml": b'scenario = 5\nruns = 2\n'},
     "s.toml: [scenario] must be a packaged scenario's name"),
    (["sweep", "--spec", "{tmp}/s.toml", "--out", "{tmp}/o"], {"s.toml": b'scenario = "spirl"\nruns = 2\n'},
     "s.toml: [scenario] spirl: [name] no such scenario"),
    (["sweep", "--spec", "{tmp}/s.toml", "--out", "{tmp}/o"],
     {"s.toml": b'scenario = "spiral"\nruns = 2\n[params_rel_std]\nvolume = 0.1\n'},
     "s.toml: [params_rel_std.volume] vehicle default has no such parameter"),
    (["sweep", "--spec", "{tmp}/s.toml", "--out", "{tmp}/o"],
     {"s.toml": b'scenario = "spiral"\nruns = 2\n[params_rel_std]\nm1 = 0.1\n[params_follow]\nK_D = "m1"\n'},
     "s.toml: [params_follow.K_D] vehicle default has no such parameter"),
    (["sweep", "--spec", "{tmp}/s.toml", "--out", "{tmp}/o"],
     {"s.toml": b'scenario = "spiral"\nruns = 1000000000000\n'}, "s.toml: [runs] must be at most"),
    (["sweep", "--spec", "{tmp}/s.toml", "--out", "{tmp}/o"],
     {"s.toml": b'scenario = "spiral"\nruns = 2\ncontrollers = ["bc-exact", "bc-exact"]\n'},
     "s.toml: [controllers] 'bc-exact' is the loop 'bc-exact' a second time"),
    (["sweep", "--spec", "{tmp}/s.toml", "--out", "{tmp}/o"],
     {"s.toml": b'scenario = "spiral"\nruns = 2\n[current]\nrandom_speed = [false, true]\n'},
     "s.toml: [current.random_speed] must be [min, max]"),
    (["sweep", "--spec", "{tmp}/s.toml", "--out", "{tmp}/o"],
     {"s.toml": b'scenario = "spiral"\nruns = 2\nfeedback = "dead-reckoning"\n'
                b'controllers = ["bc-exact+obs"]\n'},
     "s.toml: [feedback] 'dead-reckoning' contradicts the loop 'bc-exact+obs'"),
    (["sweep", "--spec", "docs/sweep_spiral.toml", "--trajectories", "1e308", "--out", "{tmp}/o"], {},
     "--trajectories must be a positive multiple"),
    (["mission", "{tmp}/mission.toml", "--out", "{tmp}/o"], {"mission": ("vehicle = \"default\"",
                                                                      "vehicle = \"defualt\"")},
     "mission.toml: [vehicle] defualt: [name] no such vehicle"),
    (["mission", "{tmp}/mission.toml", "--out", "{tmp}/o"], {"mission": ("vehicle = \"default\"",
                                                                      "vehicle = \"rogue\"")},
     "mission.toml: [vehicle] missions fly the paper configuration's loops"),
    (["mission", "{tmp}/mission.toml", "--out", "{tmp}/o"], {"mission": ("max_time = ", "max_time = 1e12 #")},
     "mission.toml: [limits.max_time] a 1e+12 s mission at run.dt = 0.05 s needs"),
    (["mission", "{tmp}/mission.toml", "--out", "{tmp}/o"],
     {"mission": ("[run]", "[run]\nobserver_init_error = 1e300")},
     "mission.toml: [run.observer_init_error] must be within [-1, 1]"),
    (["mission", "{tmp}/mission.toml", "--out", "{tmp}/o"], {"mission": ("lon = 6.60", "lon = 600")},
     "mission.toml: [frame.lon] must be within [-180, 360], got 600"),
    (["mission", "lake-survey", "--compare", "at_waypoints", "at_waypoints", "--out", "{tmp}/o"], {},
     "--compare: 'at_waypoints' is given twice"),
    (["vehicles", "--params", "{tmp}/bad.toml", "--out", "{tmp}/o"], {"bad.toml": b"x = [\n"},
     "bad.toml: [toml] not valid TOML"),
    (["vehicles", "rogue", "rogue", "--out", "{tmp}/o"], {}, "VEHICLE: 'rogue' is given twice"),
    (["tune-pid", "--write", "{tmp}", "--evaluations", "1"], {}, "is a folder: give a TOML file"),
    (["tune-pid", "--write", "{tmp}/a_file/g.toml", "--evaluations", "1"], {"a_file": b""},
     "a_file is not a folder"),
    (["tune-pid", "--write", "/proc/glider-gains.toml", "--evaluations", "1"], {},
     "--write /proc/glider-gains.toml cannot be written"),
    (["steady", "0.05", "0.005", "0", "--params", "{tmp}/vehicle.toml"],
     {"vehicle": ("m_rb   = { value = 4.5,", "m_rb   = { value = -4.5,")},
     "vehicle.toml: [parameters.m_rb] must be positive, got -4.5"),
    (["report", "{tmp}/absent"], {}, "absent does not exist"),
    (["simulate", "--scenario", "", "--out", "{tmp}/o"], {},
     "scenario must be a name or a file path, got ''"),
    (["simulate", "--scenario", "spiral", "--params", " ", "--out", "{tmp}/o"], {},
     "vehicle must be a name or a file path, got ' '"),
    (["simulate", "--scenario", "{tmp}/scenario.toml", "--controller", "bc-robust+obs", "--duration", "2",
      "--out", "{tmp}/o"],
     {"scenario": ("duration = 300.0", "duration = 300.0\n[sensor_timing]\ndepth = { rate = 1e9 }")},
     "scenario.toml: [sensor_timing] the depth sensor's rate 1e+09 Hz is not the control rate"),
])
def test_9_bad_input_is_one_line_naming_it_and_exit_2(tmp_path, capsys, argv, files, match):
    for name, content in files.items():
        if name == "scenario":
            _spiral(tmp_path, *content)
        elif name == "mission":
            _lake(tmp_path, *content)
        elif name == "vehicle":
            _vehicle(tmp_path, *content)
        else:
            (tmp_path / name).write_bytes(content)
    argv = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    started = time.perf_counter()
    try:
        code = cli_main(argv)
    except SystemExit as exc:
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("glider: error: ") and match in lines[0], err
    assert time.perf_counter() - started < 30      # refused before any long work
    assert not (tmp_path / "o").exists()           # nothing left that could pass for output


def test_9_every_warning_is_one_line(capsys):
    """NumPy's and the libraries' warnings printed their source line under the message."""
    from glider.cli import _one_line_warnings

    text = _one_line_warnings(warnings.formatwarning)(RuntimeWarning("overflow encountered in exp\nmore"),
                                                      RuntimeWarning, "/x/numeric.py", 12, "y = exp(x)")
    assert text == "glider: warning: RuntimeWarning: overflow encountered in exp (numeric.py:12)\n"


def test_9_tune_pid_writes_only_a_regular_file_and_fails_loudly(tmp_path, capsys):
    """--write replaced a link, a pipe or a device node with a regular file (exit 0), and a tuning
    whose every run diverged wrote its gains with cost inf (exit 0)."""
    short = _spiral(tmp_path, "duration = 300.0", "duration = 10.0")
    os.mkfifo(tmp_path / "pipe")
    (tmp_path / "link.toml").symlink_to(tmp_path / "elsewhere.toml")
    for target in ("pipe", "link.toml"):
        code = cli_main(["tune-pid", "--scenario", str(short), "--evaluations", "1", "--no-progress",
                         "--write", str(tmp_path / target)])
        lines = capsys.readouterr().err.strip().splitlines()
        assert code == 2 and len(lines) == 1 and "is not a regular file" in lines[0], lines
    assert (tmp_path / "pipe").is_fifo() and not (tmp_path / "elsewhere.toml").exists()
    lost = _edited(short, tmp_path / "lost.toml", "x = -1.0", "x = 1e300")
    code = cli_main(["tune-pid", "--scenario", str(lost), "--evaluations", "2", "--no-progress",
                     "--write", str(tmp_path / "g.toml")])
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 1 and len(lines) == 1 and "every one of the" in lines[0], lines
    assert not (tmp_path / "g.toml").exists()


@pytest.mark.parametrize("old, new, match", [
    ("inputs = { m0 = 0.36, rp1 = 0.0041 }", "inputs = { m0 = 0.36 }",
     r"\[published\[0\].inputs.rp1\] missing"),
    ("values = { glide_deg = -30.0,", 'values = { glide_deg = "a",',
     r"\[published\[0\].values.glide_deg\] must be a number"),
    ("inputs = { m0 = 0.36, rp1 = 0.0041 }", 'inputs = { m0 = "x", rp1 = 0.0041 }',
     r"\[published\[0\].inputs.m0\] must be a number"),
    ('inconsistent = ["u"]', 'inconsistent = ["zz"]', r"\[published\[0\].inconsistent\] must be a list"),
    ('inconsistent = ["u"]', 'inconsistent = "u"', r"\[published\[0\].inconsistent\] must be a list"),
    ('inconsistent = ["u"]', 'inconsistent = ["u"]\ncolour = 5', r"\[published\[0\].colour\] unknown key"),
    ('case = "glide -30 deg"', "case = 5", r"\[published\[0\].case\] must be a non-empty string"),
    ("tolerance = { speed = 0.005,", "tolerance = { speed = -0.005,",
     r"\[published\[0\].tolerance.speed\] must be positive"),
    ('m0  = { min', 'm0  = { mx = 0.05, min', r"\[limits.m0.mx\] unknown key"),
    ('inconsistent = ["u"]', 'inconsistent = [["u"]]', r"\[published\[0\].inconsistent\] must be a list"),
    ("speed = 0.30, u = 0.29,", "u = 0.29,", r"\[published\[0\].values.speed\] missing"),
    ("tolerance = { speed = 0.005, ", "tolerance = { ", r"\[published\[0\].tolerance.speed\] missing"),
])
def test_9_a_vehicle_file_is_checked_to_its_published_rows(tmp_path, old, new, match):
    """A [[published]] row missing an input was a KeyError, a string value a ValueError, an
    unhashable name in `inconsistent` a TypeError, an `exact` reading without the printed speed a
    KeyError in `glider vehicles` (internal errors); unknown keys, a misspelled limit field or a
    negative tolerance passed, and a value without a tolerance was judged "outside" whatever it
    computed to."""
    path = _edited(ROOT / "glider" / "data" / "vehicles" / "rogue.toml", tmp_path / "v.toml", old, new, 1)
    with pytest.raises(glider.ParameterError, match=r"v.toml: " + match):
        glider.load_params(path)


def test_9_an_angle_inputs_limits_lie_within_pi(tmp_path):
    """A tail limit of +-100 rad was accepted (and flown), while steady_state refuses |delta| > pi."""
    path = _edited(DEFAULT_VEHICLE, tmp_path / "v.toml", "delta = { min = -1.0471975511965976, "
                   "max = 1.0471975511965976,", "delta = { min = -100.0, max = 100.0,", 1)
    with pytest.raises(glider.ParameterError, match=r"\[limits.delta\] range \[-100.0, 100.0\] must be "
                       r"within \[-pi, pi\]"):
        glider.load_params(path)


def test_9_a_vehicle_without_the_scenarios_first_glide_is_a_steady_state_error(tmp_path, capsys):
    """The vehicle's physics, not only the file: the error keeps its type (exit 1) and names the
    scenario's first segment and the vehicle."""
    weak = _vehicle(tmp_path, "C_MY_b = { value = 1.0, ", "C_MY_b = { value = 0.01,")
    with pytest.raises(glider.SteadyStateError, match=r"spiral.toml: \[segments\[0\]\] vehicle vehicle "
                       "has no steady glide at the scenario's first inputs"):
        glider.simulate("spiral", params=glider.load_params(weak), duration=1.0)
    assert cli_main(["simulate", "--params", str(weak), "--scenario", "spiral", "--out",
                     str(tmp_path / "o")]) == 1
    assert len(capsys.readouterr().err.strip().splitlines()) == 1 and not (tmp_path / "o").exists()
    # run's steady-state table and a sweep's nominal start name the vehicle file (and the scenario)
    assert cli_main(["run", "--params", str(weak), "--out", str(tmp_path / "o"), "--no-progress"]) == 1
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and f"vehicle vehicle ({weak})" in err, err
    assert cli_main(["sweep", "--spec", "docs/sweep_spiral.toml", "--params", str(weak), "--out",
                     str(tmp_path / "s"), "--no-progress"]) == 1
    err = capsys.readouterr().err
    assert "spiral.toml: [segments[0]] vehicle vehicle has no steady glide" in err, err


def test_9_a_withdrawn_lock_file_is_not_held(tmp_path):
    """A run that withdraws its folder removes its lock file: a run that had opened that file
    before, and locks it after, must not take it for the folder's lock."""
    out = tmp_path / "o"
    first = OutputDir(out, ["first"]).__enter__()
    stale = os.open(out / ".glider-run.lock", os.O_RDWR)
    first.__exit__(KeyboardInterrupt, KeyboardInterrupt(), None)
    assert not out.exists()
    with OutputDir(out, ["second"]) as second:
        assert not second._holds(stale) and second._holds(second._lock_fd)
        with pytest.raises(glider.errors.OutputBusyError):
            OutputDir(out, ["third"]).__enter__()
    os.close(stale)


def test_9_run_draws_the_figure_of_a_scenario_given_as_a_file(tmp_path):
    """Figures were matched by the name given (a path), results by the scenario's name: none drawn."""
    short = _edited(ROOT / "glider" / "data" / "scenarios" / "spiral.toml", tmp_path / "mine.toml",
                    'name = "spiral"', 'name = "mine"')
    _edited(short, short, "duration = 300.0", "duration = 20.0")
    assert cli_main(["run", "--no-field", "--no-progress", "--scenario", str(short), "--loops",
                     "bc-simplified", "--out", str(tmp_path / "o")]) == 0
    assert (tmp_path / "o" / "mine.png").is_file()


def test_9_a_current_from_python_takes_arrays_and_paths(tmp_path):
    table = {"uniform": np.array([0.01, 0.02, 0.0]), "profile": np.array([[0, 0.01, 0], [10, 0, 0]])}
    current = glider.field.Current.from_table(table)
    assert current.uniform == (0.01, 0.02, 0.0) and current.profile[1] == (10.0, 0.0, 0.0)
    (tmp_path / "p.csv").write_text("depth,east,north\n0,0.1,0\n5,0,0\n")
    assert glider.field.Current.from_table({"profile_csv": tmp_path / "p.csv"}).profile[0] == (0, 0.1, 0)


def test_9_an_actuator_entry_with_an_unknown_key_is_refused(tmp_path):
    path = _vehicle(tmp_path, "m0    = { rate = 0.005,", "m0    = { rat = 1, rate = 0.005,")
    with pytest.raises(glider.ParameterError, match=r"\[actuators.m0.rat\] unknown key"):
        glider.load_params(path)


def _small_store(tmp_path) -> Path:
    spec = tmp_path / "s.toml"
    spec.write_text('scenario = "spiral"\nruns = 4\nseed = 3\nduration = 20.0\n'
                    'controllers = ["bc-exact"]\n[start_offset_std]\nx = 0.5\n')
    out = tmp_path / "c"
    assert cli_main(["sweep", "--spec", str(spec), "--out", str(out), "--no-progress",
                     "--batch-size", "1000000000"]) == 0   # clipped to the runs
    return out


def _damage(store: Path, how: str) -> None:
    zarr_dir = store / "campaign.zarr"
    if how == "truncated chunk":
        chunk = sorted((zarr_dir / "final_rho_e" / "c").rglob("*"))
        next(p for p in chunk if p.is_file()).write_bytes(b"\x00\x01")
    elif how == "lost chunk":
        next(p for p in sorted((zarr_dir / "final_rho_e" / "c").rglob("*")) if p.is_file()).unlink()
    elif how == "lost array":
        import shutil

        shutil.rmtree(zarr_dir / "batch_done")
    elif how == "lost metric array":
        import shutil

        shutil.rmtree(zarr_dir / "final_rho_e")
    elif how == "garbled metadata":
        (zarr_dir / "tv_m0" / "zarr.json").write_text("{garbage")
    elif how == "record without spec":
        meta = json.loads((zarr_dir / "zarr.json").read_text())
        del meta["attributes"]["glider_campaign"]["spec"]
        (zarr_dir / "zarr.json").write_text(json.dumps(meta))


@pytest.mark.parametrize("how, match", [
    ("truncated chunk", "is damaged: RuntimeError"),
    ("lost chunk", "final_rho_e of case 0 is missing although its batch is marked done"),
    ("lost array", "is damaged: batch_done cannot be read"),
    ("garbled metadata", "is damaged: tv_m0/zarr.json cannot be read"),
    ("record without spec", "is damaged: its record lacks spec"),
    ("lost metric array", "is damaged: its array final_rho_e is missing"),
])
def test_9_a_damaged_store_is_reported_in_one_line(tmp_path, capsys, how, match):
    store = _small_store(tmp_path)
    record = json.loads((store / "campaign.zarr" / "zarr.json").read_text())
    assert record["attributes"]["glider_campaign"]["batch_size"] == 4
    capsys.readouterr()
    _damage(store, how)
    code = cli_main(["report", str(store), "--out", str(tmp_path / "r")])
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and match in lines[0], err


@pytest.mark.parametrize("how, match", [
    ("truncated chunk", "is damaged: RuntimeError"),
    ("lost metric array", "is damaged: its array final_rho_e is missing"),
    ("garbled metadata", "is damaged: tv_m0/zarr.json cannot be read"),
])
def test_9_a_damaged_store_is_not_resumed(tmp_path, capsys, how, match):
    """--resume checks the store before it computes or writes anything (it said a KeyError, or
    zarr's decompression error, as an internal error)."""
    store = _small_store(tmp_path)
    _damage(store, how)
    capsys.readouterr()
    code = cli_main(["sweep", "--spec", str(tmp_path / "s.toml"), "--out", str(store), "--resume",
                     "--no-progress"])
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and match in lines[0] and "--overwrite" in lines[0], lines


def test_9_report_refuses_to_write_into_the_store(tmp_path, capsys):
    store = _small_store(tmp_path)
    capsys.readouterr()
    for target in (store / "campaign.zarr", store / "campaign.zarr" / "x"):
        assert cli_main(["report", str(store), "--out", str(target)]) == 2
        assert "is inside the campaign store" in capsys.readouterr().err
    assert not (store / "campaign.zarr" / "sweep.md").exists()
    for empty in ("", " "):
        assert cli_main(["report", str(store), "--out", empty]) == 2
        assert "--out must name a folder" in capsys.readouterr().err
    assert not (store / "report").exists()


def test_9_a_rerun_removes_the_temporaries_a_killed_run_left(tmp_path):
    out = tmp_path / "o"
    with OutputDir(out, ["test"]) as first:
        glider._io.write_text(first.target("a.txt"), "a")
        glider._io.write_text(first.target("runs/b.txt"), "b")
    left = [out / ".a.txt.0123456789ab.partial", out / "runs" / ".b.txt.abcdef012345.partial"]
    kept = out / ".notes.partial"                     # not a temporary of ours: left alone
    for path in [*left, kept]:
        path.write_text("half")
    with OutputDir(out, ["test"]) as second:
        glider._io.write_text(second.target("a.txt"), "a")
    assert not any(p.exists() for p in left) and kept.exists()
    assert list(verify(out)["files"]) == ["a.txt"]


def test_9_a_rerun_stopped_while_clearing_leaves_no_manifest_without_its_files(tmp_path, monkeypatch):
    """A rerun into a finished folder that stops while removing the earlier run's files (a file it
    may not remove; a kill) leaves a journal naming them, not the earlier manifest whose files are
    partly gone (it was removed last); the next run clears them."""
    out = tmp_path / "o"
    with OutputDir(out, ["test"]) as first:
        for name in ("a.txt", "b.txt"):
            glider._io.write_text(first.target(name), name)
    unlink = Path.unlink

    def refuse_b(self, missing_ok=False):
        if self.name == "b.txt":
            raise PermissionError(1, "Operation not permitted", str(self))
        return unlink(self, missing_ok=missing_ok)

    monkeypatch.setattr(Path, "unlink", refuse_b)
    with pytest.raises(PermissionError), OutputDir(out, ["test"]) as second:
        second.start()
    monkeypatch.setattr(Path, "unlink", unlink)
    assert not (out / RUN_MANIFEST).exists() and not (out / "a.txt").exists()
    assert json.loads((out / JOURNAL).read_text())["files"] == ["a.txt", "b.txt"]
    with pytest.raises(glider.GliderError):
        verify(out)
    with OutputDir(out, ["test"]) as third:
        glider._io.write_text(third.target("c.txt"), "c")
    assert not (out / "b.txt").exists() and list(verify(out)["files"]) == ["c.txt"]


def test_9_a_run_into_the_files_of_another_run_is_refused(tmp_path):
    """Output folders may nest (`make run` writes results/ and results/missions/...), but not into
    each other's files: `glider vehicles --out V` writes V/rogue/..., and a run into V/rogue
    replaced them (V no longer verified) and V's rerun deleted the inner run's files. A run into
    a folder that an outer run's records list files in is refused, and so is a file that an inner
    run's records list; a nested run beside the outer's files is fine."""
    out = tmp_path / "V"
    with OutputDir(out, ["outer"]) as outer:
        glider._io.write_text(outer.target("rogue/metrics.json"), "{}")
        glider._io.write_text(outer.target("vehicles.md"), "x")
    with pytest.raises(glider.ArgumentError, match=r"--out .*V/rogue is inside the output of another "
                                                   r"run in .*V \(its glider-run.json lists rogue/"):
        with OutputDir(out / "rogue", ["inner"]) as inner:
            glider._io.write_text(inner.target("metrics.json"), "{}")
    assert list(verify(out)["files"]) == ["rogue/metrics.json", "vehicles.md"]
    with OutputDir(out / "missions", ["beside"]) as beside:
        glider._io.write_text(beside.target("mission.md"), "m")
    with pytest.raises(glider.ArgumentError, match=r"missions/mission.md is a file of another run"):
        with OutputDir(out, ["outer"]) as outer:
            glider._io.write_text(outer.target("missions/mission.md"), "y")
    assert (out / "missions" / "mission.md").read_text() == "m" and verify(out / "missions")


def test_9_a_name_too_long_and_a_full_disk_are_named(tmp_path, capsys, monkeypatch):
    """--out with a 300-character component is a usage error naming --out (it was a raw
    '[Errno 36]' and exit 1); a write that fails without naming its file (a full disk) says
    which file it was writing."""
    import errno

    long_name = str(tmp_path / ("a" * 300))
    assert cli_main(["simulate", "--scenario", "spiral", "--duration", "5", "--out", long_name,
                     "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("glider: error: --out ") and "cannot be used: File name too long" in err

    def full(self, text, encoding=None):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(Path, "write_text", full)
    with pytest.raises(OSError, match=r"No space left on device: '.*x.txt'"):
        glider._io.write_text(tmp_path / "x.txt", "x")
    assert not list(tmp_path.glob(".x.txt.*"))


# 10. The review of the Python API: a crash, a hang and silent nonsense --------------------------

def test_10_a_record_every_beyond_a_c_integer_is_refused(params):
    """2**64 + 1 wrapped to 1 in the call and the loop wrote past its one-row buffer (a crash)."""
    for every in (2**64 + 1, 2**63, 10**13):
        with pytest.raises(glider.ArgumentError, match="record_every must be at most"):
            glider.simulate("sawtooth", params=params, duration=1.0, record_every=every)


def test_10_steady_state_refuses_what_it_cannot_mean(params):
    with pytest.raises(glider.ArgumentError, match="beyond any steering angle"):
        glider.steady_state(params, [0.05, 0.005, 1e6], allow_outside=True)   # was a hang
    for tol in (math.inf, 1e3, 0.0, math.nan, "x", None):
        with pytest.raises(glider.ArgumentError, match="tol must be"):
            glider.steady_state(params, [0.05, 0.005, 0.0], tol=tol)
    for max_iter in (0, 1.5, None, "x"):
        with pytest.raises(glider.ArgumentError, match="max_iter must be"):
            glider.steady_state(params, [0.05, 0.005, 0.0], max_iter=max_iter)


def test_10_params_replace_and_the_objects_built_on_params_check_them(params):
    for value, match in ((math.nan, "finite"), (-1.0, "positive"), (0.0, "positive"), ("x", "number"),
                         (True, "number")):
        with pytest.raises(glider.ArgumentError, match=f"m1 must be .*{match}"):
            params.replace(m1=value)
    assert params.replace(m1=5.3).array()[list(params.names()).index("m1")] == 5.3
    from glider.observer import VelocityObserver

    for cls in (glider.PIDController, VelocityObserver):
        with pytest.raises(glider.GliderError, match="params must be glider.Params of the paper"):
            cls(None)
        with pytest.raises(glider.GliderError, match="params must be glider.Params of the paper"):
            cls(glider.load_params("slocum-like"))


def test_10_sensor_models_and_observer_starts_are_checked(params):
    from glider.observer import SensorModel, VelocityObserver

    for bad in ({"angle_noise": math.nan}, {"rate_noise": -1.0}, {"depth_noise": "a"},
                {"seed": -1}, {"seed": 1.5}, {"bias": np.zeros(3)}, {"timing": None}):
        kwargs = {"angle_noise": 0.01, "rate_noise": 0.01, "depth_noise": 0.01, **bad}
        with pytest.raises(glider.ArgumentError, match="SensorModel"):
            SensorModel(**kwargs)
    observer = VelocityObserver(params)
    with pytest.raises(glider.ArgumentError, match="init_error must be a finite number"):
        observer.start(np.r_[np.zeros(6), 0.2, 0.0, 0.02, np.zeros(3)], np.zeros(9), math.nan)


def test_10_feasibility_does_not_take_a_wrong_argument_for_an_infeasible_plant(params):
    from glider.feasibility import feasible

    slocum = glider.load_params("slocum-like")
    with pytest.raises(glider.ArgumentError, match="u must have shape"):
        feasible(slocum, slocum, "sawtooth")
    with pytest.raises(glider.ArgumentError, match="current must be finite"):
        feasible(params, params, "sawtooth", (math.nan, 0.0))
    with pytest.raises(glider.GliderError, match="plant must be glider.Params"):
        feasible(None, params, "sawtooth")
    ok, trims = feasible(params, params, "sawtooth", (0.0, 0.0))
    assert ok and trims                                 # the nominal plant holds its own copy


def test_10_mission_settings_and_rules_refuse_nonsense(tmp_path):
    from glider.errors import MissionError
    from glider.mission import load_mission, with_rules

    mission = load_mission("lake-survey")
    for spec in ("every_seconds=nan", "every_seconds=inf", "every_yos=-1"):
        with pytest.raises(glider.ArgumentError, match="must be a positive, finite number"):
            with_rules(mission, spec)
    with pytest.raises(glider.ArgumentError, match="must be a string"):
        with_rules(mission, None)
    for old, new, match in (("dt = 0.05", "dt = 1e-310", r"\[run.dt\] must be at least 0.001 s"),
                            ("record_period = ", "record_period = 1e-320 #",
                             r"\[run.record_period\] must be at least run.dt")):
        path = _lake(tmp_path, old, new)
        with pytest.raises(MissionError, match=match):
            load_mission(path)


def test_10_sweep_specs_refuse_factors_that_overflow():
    from glider.batch import parse_sweep_spec

    with pytest.raises(glider.SweepSpecError, match=r"\[params_rel_std.m1\] must be at most 3"):
        parse_sweep_spec({"scenario": "spiral", "runs": 2, "params_rel_std": {"m1": 1e308}})
    with pytest.raises(glider.SweepSpecError, match=r"\[params_follow.m2\] must name a parameter"):
        parse_sweep_spec({"scenario": "spiral", "runs": 2, "params_rel_std": {"m1": 0.1},
                          "params_follow": {"m2": ["m1"]}})


def test_10_names_and_paths_of_the_wrong_type_are_argument_errors():
    from glider.batch import load_sweep_spec
    from glider.experiment import load_run
    from glider.mission import load_mission

    for call, what in ((lambda v: glider.simulate(v), "scenario"), (glider.load_params, "vehicle"),
                       (load_mission, "mission"), (load_sweep_spec, "sweep file"),
                       (load_run, "run file")):
        for value in (123, b"sawtooth", {}):
            with pytest.raises(glider.GliderError, match=f"{what} must be a name or a file path"):
                call(value)


# 11. Left alone by the reviews, mended later ------------------------------------------------------

def test_11_a_scenario_made_for_another_vehicle_is_flown_with_a_warning(tmp_path):
    """A scenario whose `vehicle` key names another vehicle than the one flown (ROGUE's sawtooth
    on the Slocum-like glider: the same inputs, within its limits, its m0 saturated nearly
    throughout) runs, with a GliderWarning naming the file, the key and both vehicles; the command
    line says it in one line. The scenario's own vehicle flies it without one."""
    slocum = glider.load_params("slocum-like")
    with pytest.warns(glider.GliderWarning, match=r"rogue-sawtooth.toml: vehicle: scenario "
                      r"rogue-sawtooth is made for vehicle rogue, flown on slocum-like"):
        glider.simulate("rogue-sawtooth", "bc-vertical", params=slocum, duration=2.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error", glider.GliderWarning)
        glider.simulate("rogue-sawtooth", "bc-vertical", params=glider.load_params("rogue"), duration=2.0)
    with warnings.catch_warnings(record=True) as caught:      # the command line records it too
        warnings.simplefilter("always")
        assert cli_main(["simulate", "--scenario", "rogue-sawtooth", "--vehicle", "slocum-like",
                         "--controller", "bc-vertical", "--duration", "2", "--no-progress",
                         "--out", str(tmp_path / "a")]) == 0
    assert [w.category for w in caught] == [glider.GliderWarning]
    proc = _glider("simulate", "--scenario", "rogue-sawtooth", "--vehicle", "slocum-like",
                   "--controller", "bc-vertical", "--duration", "2", "--no-progress",
                   "--out", str(tmp_path / "b"))
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err
    err = err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("glider: warning: ") and "flown on slocum-like" in err[0], err


def test_11_a_dask_campaign_says_the_vehicle_warning_once_in_one_line(tmp_path):
    """A campaign on a LocalCluster flies a scenario made for another vehicle: the command line
    says so once, in its one-line form; the worker processes (which print their warnings in
    Python's own format) say nothing, nor does each run."""
    pytest.importorskip("distributed")
    spec = tmp_path / "s.toml"
    spec.write_text('scenario = "rogue-sawtooth"\nruns = 4\nseed = 1\nduration = 5.0\n'
                    'controllers = ["bc-vertical"]\n')
    proc = _glider("sweep", "--spec", str(spec), "--out", str(tmp_path / "out"), "--vehicle",
                   "slocum-like", "--scheduler", "local", "--workers", "2", "--no-progress")
    _, err = proc.communicate(timeout=300)
    assert proc.returncode == 0, err
    said = [line for line in err.splitlines() if "made for vehicle" in line]
    assert len(said) == 1 and said[0].startswith("glider: warning: "), err
    assert "flown on slocum-like" in said[0] and "GliderWarning" not in err, err
    with warnings.catch_warnings(record=True) as caught:     # threads: the same, in this process
        warnings.simplefilter("always")
        run_sweep(parse_sweep_spec(
            {"scenario": "rogue-sawtooth", "runs": 3, "seed": 1, "duration": 5.0,
             "controllers": ["bc-vertical"]}), params=glider.load_params("slocum-like"))
    assert [str(w.message).count("made for vehicle rogue") for w in caught] == [1], caught


def test_11_a_sweep_shorter_than_the_transient_says_so_in_its_table():
    """Runs that end before the 150 s transient have no error after it: the table says '-' and
    why, not 'nan'."""
    result = run_sweep(parse_sweep_spec({"scenario": "spiral", "runs": 2, "seed": 1,
                                         "duration": 5.0, "controllers": ["bc-exact"]}))
    table = result.table()
    assert "nan" not in table and "| - / - | - / - |" in table, table
    assert table.endswith("('-' after 150 s: the runs end at 5 s.)"), table
    longer = run_sweep(parse_sweep_spec({"scenario": "spiral", "runs": 2, "seed": 1,
                                         "duration": 160.0, "controllers": ["bc-exact"]})).table()
    assert "- / -" not in longer and "runs end" not in longer, longer


def test_11_export_refuses_a_control_period_its_golden_runs_cannot_hold(tmp_path):
    """`export c --dt` longer than the observer's period (the golden sequences' 150 periods of
    300 s scenarios allowed 2 s), and a vehicle on which the closed loop diverges, named with the
    loop and the scenario: both reached an internal error (a sample larger than the diverged run)
    or spoke of a duration not asked for. Nothing is written."""
    from glider.export import export_c

    for dt in (1e300, 2.5, 0.5):
        with pytest.raises(glider.ArgumentError, match=re.escape(f"dt = {dt:g} s is longer than the "
                                                                 "observer's longest period, 0.2 s")):
            export_c(tmp_path / "lib", law="exact", dt=dt)
        assert not (tmp_path / "lib").exists()
    weak = glider.load_params().replace(J1=2e-5)            # diverges within three periods
    with pytest.raises(glider.ArgumentError, match=r"--dt 0.02: the closed loop bc-exact\+obs "
                       r"diverges on the golden scenario \w+: stopped at t = "):
        export_c(tmp_path / "lib", weak, law="exact")
    assert not (tmp_path / "lib").exists()


def test_11_a_sweep_spec_that_is_not_a_table_is_an_argument_error():
    from glider.batch import parse_sweep_spec
    from glider.errors import ArgumentTypeError

    for data in ([1], "spiral", None):
        with pytest.raises(ArgumentTypeError, match="<memory>: a sweep spec must be a table"):
            parse_sweep_spec(data)


def test_11_a_controller_class_for_an_instance_is_an_argument_error():
    """A controller class where an object is expected (its reset and step are unbound) is refused
    by name; it raised a TypeError from inside the engine."""
    from glider.errors import ArgumentTypeError

    for cls in (glider.BacksteppingController, glider.PIDController):
        with pytest.raises(ArgumentTypeError, match=f"got the class {cls.__name__}"):
            glider.simulate("spiral", cls, duration=1.0)


def test_11_main_keeps_an_ignored_sigint_and_runs_off_the_main_thread(monkeypatch):
    """`main` installs its interrupt handlers only where a signal is not ignored (a background
    job's SIGINT stays ignored) and only on the main thread (off it Python allows none: `main`
    still runs)."""
    import glider.cli as cli

    seen = {}

    def command(args):
        seen["sigint"] = signal.getsignal(signal.SIGINT)
        return 0

    monkeypatch.setattr(cli, "_cmd_steady", command)
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        assert cli_main(["steady", "0.05", "0.005", "0.5"]) == 0
    finally:
        signal.signal(signal.SIGINT, previous)
    assert seen["sigint"] is signal.SIG_IGN
    result = {}
    worker = threading.Thread(target=lambda: result.update(code=cli_main(["steady", "0.05", "0.005", "0.5"])))
    worker.start()
    worker.join(60)
    assert result == {"code": 0}


def test_9_paths_in_a_file_are_read_from_its_folder(tmp_path, monkeypatch):
    """A sweep spec's scenario file and a mission's vehicle file, given relative to the file that
    names them, are found from that file's folder whatever the working directory (as a scenario's
    profile CSV is); a packaged name stays a name."""
    from glider._data import packaged_path
    from glider.batch import load_sweep_spec
    from glider.mission import load_mission

    (tmp_path / "specs" / "scenarios").mkdir(parents=True)
    (tmp_path / "specs" / "scenarios" / "mine.toml").write_text(
        packaged_path("scenarios/spiral.toml").read_text())
    (tmp_path / "specs" / "s.toml").write_text(
        'scenario = "scenarios/mine.toml"\nruns = 2\ncontrollers = ["bc-robust"]\n')
    (tmp_path / "elsewhere").mkdir()
    monkeypatch.chdir(tmp_path / "elsewhere")
    spec = load_sweep_spec(tmp_path / "specs" / "s.toml")
    assert Path(spec.scenario).resolve() == (tmp_path / "specs" / "scenarios" / "mine.toml").resolve()
    (tmp_path / "specs" / "v.toml").write_text(DEFAULT_VEHICLE.read_text())
    mission = packaged_path("missions/lake-survey.toml").read_text().replace(
        'vehicle = "default"', 'vehicle = "v.toml"')
    (tmp_path / "specs" / "m.toml").write_text(mission)
    loaded = load_mission(tmp_path / "specs" / "m.toml")
    assert Path(loaded.vehicle).resolve() == (tmp_path / "specs" / "v.toml").resolve()
    assert load_mission(packaged_path("missions/lake-survey.toml")).vehicle == "default"


def test_12_the_api_refuses_what_it_would_misread(params, tmp_path):
    """Found by a review of the simulation API: a subclass of our controller runs its own step
    (it became the generated loop, its override ignored); gains given beside a controller object
    that carries its own are refused (they were ignored); a SensorModel keeps its own bias (the
    caller's array changed its noise); save_run, load_run, result[...], VelocityObserver, bool
    gains and the rollout's dt and read-only buffer are refused by name."""
    from glider.engines import rollout
    from glider.errors import ArgumentError, ArgumentTypeError, GainError, RunFileError
    from glider.experiment import save_run

    class Counted(glider.BacksteppingController):
        calls = 0

        def step(self, x, reference, dt):
            Counted.calls += 1
            return super().step(x, reference, dt)

    own = glider.simulate("spiral", Counted(params), duration=1.0)
    assert Counted.calls == own.t.size and own.settings["engine"] == "python"      # every period
    with pytest.raises(ArgumentError, match="gains: the BacksteppingController object carries its own"):
        glider.simulate("spiral", glider.BacksteppingController(params), gains={"k1": 5.0}, duration=1.0)

    bias = np.zeros(9)
    model = glider.observer.SensorModel(0.01, 0.01, 0.01, bias=bias)
    bias[2] = 5.0
    assert model.bias[2] == 0.0 and not model.bias.flags.writeable

    run = glider.simulate("spiral", "bc-exact", duration=1.0)
    with pytest.raises(ArgumentTypeError, match="path must be a name or a file path"):
        save_run(run, 3)
    with pytest.raises(ArgumentError, match="is a folder"):
        run.save(tmp_path)
    np.save(tmp_path / "a.npy", np.zeros(3))
    with pytest.raises(RunFileError, match=r"single array \(\.npy\)"):
        load_run(tmp_path / "a.npy")
    good = run.save(tmp_path / "r.npz")
    data = dict(np.load(good))
    for change, key in ((dict(status=np.array("42")), "status"),
                        (dict(record_evil=np.zeros((1, 1))), "columns_evil"),
                        (dict(settings=np.array("{not json")), "settings"),
                        (dict(t=data["t"][::-1]), "t"), (dict(columns_x=np.array("x")), "columns_x")):
        np.savez(tmp_path / "bad.npz", **{**data, **change})
        with pytest.raises(RunFileError, match=rf"\[{key}\]"):
            load_run(tmp_path / "bad.npz")
    with pytest.raises(ArgumentTypeError, match="named 'block.name'"):
        run[0]
    with pytest.raises(ArgumentTypeError, match="gains must be ObserverGains"):
        glider.observer.VelocityObserver(params, "x")
    pid = glider.PIDController(params)
    with pytest.raises(ArgumentTypeError, match="reference must be a glider.ReferencePoint"):
        pid.step(np.zeros(12), None, 0.02)
    with pytest.raises(ArgumentError, match=r"p_d must have shape \(4,\)"):
        pid.step(np.zeros(12), glider.ReferencePoint(np.zeros(3), np.zeros(4), np.zeros(4)), 0.02)
    with pytest.raises(GainError, match="gain c must be a finite number, got True"):
        dataclasses.replace(glider.BacksteppingGains.default(), c=True).validate()

    setup = glider.prepare.prepare("spiral", glider.loops.LoopSpec.from_label("bc-exact"),
                                   glider.prepare.RunOptions(duration=1.0))
    fn = rollout(setup.variant)
    frozen = np.zeros((51, fn.n_out))
    frozen.setflags(write=False)
    with pytest.raises(ArgumentError, match="out must be a writeable"):
        glider.engines.run_rollout(setup, out=frozen)
    with pytest.raises(ArgumentError, match="rollout dt must be a positive number"):
        fn.run(setup.initial_state(), setup.u_copy, setup.noise, dt=0.0,
               **{k: setup.arguments[k] for k in fn.constants})
