"""Output folders that are never silently corrupt or mixed.

A command writes into an :class:`OutputDir`:

- it is checked (a folder, writable) and **locked** before any work; a second run into the same
  folder is refused with a clear message instead of interleaving its files;
- the files of an earlier run there (listed in its manifest or its journal) are removed when
  this run names its first file (:meth:`OutputDir.target`, or :meth:`OutputDir.start` for a
  command that writes there otherwise), so a rerun never leaves an earlier run's file looking
  current, and a run that fails before that (a usage error found late, an interrupt while it
  computes) leaves the earlier run as it was;
- every file is written to a temporary name and renamed into place when complete;
- while the run is under way the folder holds ``glider-run.incomplete``, a journal of the files
  written so far; when it finishes, ``glider-run.json`` (command, versions, hashes of the input
  files, and every file with its SHA-256) is written **last** and the journal removed. A folder
  without ``glider-run.json`` is not a finished run.
"""

from __future__ import annotations

import fcntl
import json
import os
import platform
import re
import time
from pathlib import Path, PurePosixPath

from ._checks import safe_name
from ._data import packaged_path
from ._io import INTERRUPTS, sha256, write_text
from ._manifest import manifest
from ._version import __version__
from .errors import ArgumentError, GliderError, OutputBusyError

RUN_MANIFEST = "glider-run.json"
JOURNAL = "glider-run.incomplete"
LOCK = ".glider-run.lock"
TEMPORARY = re.compile(r"\..+\.[0-9a-f]{12}\.partial")
"""The name of a temporary file of :func:`glider._io.atomic_path` (``.<name>.<hex>.partial``)."""


class OutputDir:
    """A locked output folder with atomic files, a journal and a final manifest.

    Use as a context manager; :meth:`target` gives the path to write a file at (register first,
    write atomically through :func:`glider._io.atomic_path`, :func:`glider._io.write_text`,
    ``save_figure`` or ``save_run``). A command that writes into the folder by other means (a
    campaign's store) calls :meth:`start` before it does.

    Parameters
    ----------
    path : str or Path
        The folder (created if needed).
    command : list of str
        The command line (recorded in the manifest).
    inputs : dict of str to path, optional
        Input files whose SHA-256 the manifest records (vehicle, scenario, sweep files). The
        packaged gains (``glider/data/controllers.toml``, the defaults of every law, the robust
        law's settings and the PIDs') are always recorded too, as ``controllers``.
    admit : callable, optional
        Called with the folder once it is locked and before anything in it is removed; raising
        refuses the run and leaves the folder as it was (a campaign store checks what it holds).
    """

    def __init__(self, path: str | Path, command: list[str], inputs: dict | None = None,
                 admit=None) -> None:
        if not str(path).strip():
            raise ArgumentError(f"--out must name a folder, got {str(path)!r}")
        self.path = Path(path)
        self.admit = admit
        self.command = list(command)
        self.inputs = {"controllers": packaged_path("controllers.toml"),
                       **{k: Path(v) for k, v in (inputs or {}).items() if v is not None}}
        self.files: list[str] = []
        self.extra: dict = {}
        """More entries for the manifest (e.g. a campaign store's digest), set while running."""
        self._lock_fd: int | None = None
        self._created = False
        self._started = False

    def __enter__(self) -> OutputDir:
        try:
            exists = self.path.exists()
        except OSError as exc:                   # a name too long, a loop of links
            name = str(self.path) if len(str(self.path)) <= 80 else str(self.path)[:77] + "..."
            raise ArgumentError(f"--out {name} cannot be used: {exc.strerror or exc}") from None
        if exists and not self.path.is_dir():
            raise ArgumentError(f"--out {self.path} exists and is not a folder")
        self._created = not exists
        busy = OutputBusyError(f"another glider run is writing to {self.path}; wait for it to "
                               "finish or choose another --out")
        for _ in range(5):              # again if the lock file was withdrawn while we opened it
            try:
                self.path.mkdir(parents=True, exist_ok=True)
                fd = os.open(self.path / LOCK, os.O_RDWR | os.O_CREAT, 0o644)
            except OSError as exc:
                raise ArgumentError(f"--out {self.path} cannot be written: {exc.strerror or exc}") from None
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                os.close(fd)
                raise busy from None
            if self._holds(fd):
                break
            os.close(fd)                # closing releases the lock on the withdrawn file
        else:
            raise busy
        self._lock_fd = fd
        try:
            self._check_not_inside_another()
            if self.admit is not None:
                self.admit(self.path)
        except BaseException:
            self._release()
            raise
        return self

    def __exit__(self, kind, value, traceback) -> None:
        try:
            if kind is None and not INTERRUPTS:  # (an interrupt dropped where it rose: not done)
                self.start()
                self._finish()
            elif not self.files and self._created:
                self._withdraw()
            if kind is None and INTERRUPTS:
                raise KeyboardInterrupt
        finally:
            self._release()

    def start(self) -> None:
        """Begin writing (once): the earlier run's files are removed and the journal written. Called
        by the first :meth:`target`; a command that writes into the folder otherwise calls it
        first."""
        if self._lock_fd is None:
            raise GliderError(f"output folder {self.path} is not open (use OutputDir as a context manager)")
        if not self._started:
            self._clear_previous()
            self._journal()
            self._started = True

    def _check_not_inside_another(self) -> None:
        """:class:`ArgumentError` if a folder above this one holds a run whose records list a file
        inside it (``glider vehicles --out V`` writes ``V/rogue/``; a run into ``V/rogue`` would
        replace its files, and the outer run's rerun delete the inner's)."""
        here = self.path.resolve()
        for above in here.parents:
            for record in (RUN_MANIFEST, JOURNAL):
                listed = [n for n in _listed_in(above / record) if isinstance(n, str)]
                inside = [n for n in listed if (above / n).resolve().is_relative_to(here)]
                if inside:
                    raise ArgumentError(f"--out {self.path} is inside the output of another run in "
                                        f"{above} (its {record} lists {inside[0]}): choose another "
                                        "folder")

    def _check_not_anothers_file(self, name: str) -> None:
        """:class:`ArgumentError` if a run in a folder inside this one lists ``name`` (the
        other way round from :meth:`_check_not_inside_another`)."""
        parts = PurePosixPath(name).parts
        for depth in range(1, len(parts)):
            below = self.path.joinpath(*parts[:depth])
            rest = "/".join(parts[depth:])
            for record in (RUN_MANIFEST, JOURNAL):
                if rest in _listed_in(below / record):
                    raise ArgumentError(f"{self.path / name} is a file of another run, in {below} "
                                        f"(its {record} lists it): choose another --out")

    def _holds(self, fd: int) -> bool:
        """Whether the locked ``fd`` is still the folder's lock file (:meth:`_withdraw` of another
        run may have removed it, and a third run made a new one, between our open and our lock)."""
        try:
            now = os.stat(self.path / LOCK)
        except OSError:
            return False
        mine = os.fstat(fd)
        return (now.st_dev, now.st_ino) == (mine.st_dev, mine.st_ino)

    def _withdraw(self) -> None:
        """A run that failed (a usage error found late, an interrupt) before it named any file, in
        a folder it created: the folder is removed again, so nothing is left that a later reader
        could take for output."""
        try:
            if {p.name for p in self.path.iterdir()} - {JOURNAL, LOCK}:
                return                  # something was written there all the same (a store): keep
            for name in (JOURNAL, LOCK):
                (self.path / name).unlink(missing_ok=True)
            self.path.rmdir()
        except OSError:                 # something else was put there meanwhile: leave it
            pass

    def target(self, relative: str) -> Path:
        """The path of a file of this run, inside the folder (recorded in the journal first).

        Parameters
        ----------
        relative : str
            A relative path with plain components (see :func:`safe_name`).
        """
        parts = PurePosixPath(relative).parts
        if not parts or PurePosixPath(relative).is_absolute():
            raise ArgumentError(f"output file {relative!r} must be a relative path")
        for part in parts:
            safe_name(part, "output path component")
        name = "/".join(parts)
        self.start()
        if name not in self.files:
            self._check_not_anothers_file(name)
            self.files.append(name)
            self._journal()
        return self.path.joinpath(*parts)

    def _journal(self, files: list[str] | None = None) -> None:
        """The journal: this run's files (or ``files``, the names a rerun is clearing)."""
        write_text(self.path / JOURNAL, json.dumps({"command": self.command, "pid": os.getpid(),
                                                    "started": time.time(),
                                                    "files": self.files if files is None else files},
                                                   indent=1) + "\n")

    def _listed(self, name: str) -> list[str]:
        return _listed_in(self.path / name)

    def _clear_previous(self) -> None:
        """Remove the files an earlier run recorded (finished or not), the temporaries a killed
        one left beside them (``.<name>.<hex>.partial``, :func:`glider._io.atomic_path`). The
        manifest goes first, the names journaled: a run killed (or refused a file) part-way leaves
        a journal, which a rerun clears, never a manifest whose files are gone."""
        names = [n for n in self._listed(RUN_MANIFEST) + self._listed(JOURNAL) if isinstance(n, str)]
        if names:
            self._journal(names)
        (self.path / RUN_MANIFEST).unlink(missing_ok=True)
        folders = {self.path, *remove_listed(self.path, names)}
        for folder in folders:
            for debris in folder.glob(".*.partial"):
                if TEMPORARY.fullmatch(debris.name) and debris.is_file():
                    debris.unlink(missing_ok=True)

    def _finish(self) -> None:
        written = [f for f in self.files if self.path.joinpath(f).is_file()]
        record = {
            "command": self.command, "finished": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
            "versions": {"glider": __version__, "casadi_generated": manifest()["casadi_version"],
                         "python": platform.python_version(), "numpy": _version("numpy"),
                         "matplotlib": _version("matplotlib")},
            "inputs": {k: {"path": str(p), "sha256": sha256(p)} for k, p in self.inputs.items()
                       if p.is_file()},
            "files": {f: sha256(self.path / f) for f in sorted(written)},
            **self.extra,
        }
        write_text(self.path / RUN_MANIFEST, json.dumps(record, indent=1, sort_keys=True) + "\n")
        (self.path / JOURNAL).unlink(missing_ok=True)

    def _release(self) -> None:
        if self._lock_fd is not None:
            fcntl.flock(self._lock_fd, fcntl.LOCK_UN)
            os.close(self._lock_fd)
            self._lock_fd = None


def read_run_record(record: Path) -> dict | None:
    """A run's manifest or journal as a dict (None where there is none or it is not one).

    Parameters
    ----------
    record : Path
        The file (``glider-run.json``, ``glider-run.incomplete``).
    """
    try:
        data = json.loads(record.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def _listed_in(record: Path) -> list:
    """The files a run's manifest or journal lists (empty where there is none or it is not one)."""
    try:
        return list((read_run_record(record) or {})["files"])
    except (KeyError, TypeError):
        return []


def remove_listed(folder: Path, names: list) -> set[Path]:
    """Remove the files ``names`` (a record's, relative to ``folder``; absolute paths and ``..``
    are skipped) and return the folders they were in.

    Parameters
    ----------
    folder : Path
        The run's folder.
    names : list
        What its record lists.
    """
    folders = set()
    for name in names:
        parts = PurePosixPath(name).parts if isinstance(name, str) else ()
        if parts and not PurePosixPath(name).is_absolute() and ".." not in parts:
            folder.joinpath(*parts).unlink(missing_ok=True)
            folders.add(folder.joinpath(*parts).parent)
    return folders


def _version(module: str) -> str:
    import importlib.metadata

    try:
        return importlib.metadata.version(module)
    except importlib.metadata.PackageNotFoundError:
        return "unknown"


def verify(path: str | Path) -> dict:
    """Check a finished output folder against its manifest: every file present with its hash.

    Parameters
    ----------
    path : str or Path
        The folder.

    Returns
    -------
    dict
        The manifest.

    Raises
    ------
    GliderError
        If the run is unfinished (no manifest, or the journal is present) or a file is missing or
        differs from its recorded hash.
    """
    path = Path(path)
    if (path / JOURNAL).exists() or not (path / RUN_MANIFEST).is_file():
        raise GliderError(f"{path} holds no finished glider run (no {RUN_MANIFEST}, or "
                          f"{JOURNAL} present)")
    data = json.loads((path / RUN_MANIFEST).read_text(encoding="utf-8"))
    for name, digest in data["files"].items():
        target = path / name
        if not target.is_file() or sha256(target) != digest:
            raise GliderError(f"{target} is missing or differs from {RUN_MANIFEST}")
    return data
