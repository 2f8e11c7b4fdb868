"""Atomic file output: every file is written to a temporary name in its folder and renamed into
place only when complete, so an interrupted run never leaves a final-named file that is partial."""

from __future__ import annotations

import contextlib
import hashlib
import json
import math
import os
import secrets
import signal
import threading
from collections.abc import Iterator
from pathlib import Path

DEFERRED_SIGNALS = (signal.SIGINT, signal.SIGTERM)
"""Held back while a file is written (:func:`atomic_path`), delivered as soon as it is."""

INTERRUPTS: list[int] = []
"""The interrupts the command line's handler received in this command (``glider.cli``). An
interrupt raised where CPython prints and drops exceptions (a weakref callback of importlib, a
``__del__``) does not unwind the run; an output folder then refuses to be committed
(:meth:`glider.outputs.OutputDir.__exit__`) when this is not empty."""


@contextlib.contextmanager
def signal_handlers(handler, keep_ignored: bool = False) -> Iterator[None]:
    """Ctrl-C's and SIGTERM's handlers (:data:`DEFERRED_SIGNALS`) replaced by ``handler`` for the
    block and restored after it, on the main thread (Python runs handlers there and allows none
    to be set elsewhere; off it nothing changes). ``keep_ignored`` leaves a signal the process
    ignores ignored (a background job's SIGINT)."""
    previous = {}
    try:
        if threading.current_thread() is threading.main_thread():
            for s in DEFERRED_SIGNALS:
                if not (keep_ignored and signal.getsignal(s) is signal.SIG_IGN):
                    previous[s] = signal.signal(s, handler)
        yield
    finally:
        for s, old in previous.items():
            signal.signal(s, old)


@contextlib.contextmanager
def signals_deferred() -> Iterator[None]:
    """Hold Ctrl-C and SIGTERM back for the block: their handlers are replaced by one that only
    records the signal, and the first signal recorded is raised again (``signal.raise_signal``)
    with the previous handlers back, once the block is done. Python runs signal handlers in the
    main thread, whichever thread the signal reached; off the main thread nothing changes. Why: an
    interrupt raised inside a writer (NumPy's npz is a zip file) leaves it half-closed, and its
    cleanup then raises a ValueError that hides the interrupt, so a run would report an internal
    error instead of "interrupted"."""
    pending: list[int] = []
    try:
        with signal_handlers(lambda signum, frame: pending.append(signum)):
            yield
    finally:
        if pending:
            signal.raise_signal(pending[0])


@contextlib.contextmanager
def atomic_path(path: Path | str) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success it is flushed and renamed to ``path``,
    on any exception (KeyboardInterrupt included) it is removed. Ctrl-C and SIGTERM are held back
    while the caller writes (:func:`signals_deferred`): an interrupt comes after the write, never
    inside it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{secrets.token_hex(6)}.partial")
    os.close(os.open(tmp, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o666))  # the umask applies
    try:
        with signals_deferred():
            yield tmp
            with open(tmp, "rb+") as handle:
                os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException as exc:
        tmp.unlink(missing_ok=True)
        if isinstance(exc, OSError) and exc.filename is None:   # a write's error (a full disk)
            exc.filename = str(path)                              # names no file: name it
        raise


def write_text(path: Path | str, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    path = Path(path)
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return path


def strict_json(value):
    """``value`` with every non-finite float (NaN, inf; NumPy's included) replaced by None, and
    NumPy scalars and arrays by Python numbers and lists: what JSON can carry (JSON has no NaN)."""
    if isinstance(value, dict):
        return {k: strict_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [strict_json(v) for v in value]
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):   # NumPy scalar or array
        return strict_json(value.tolist())
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def json_text(value, **options) -> str:
    """``value`` as strict JSON (no NaN or Infinity: null instead; :func:`strict_json`), one
    line per item (``indent=1`` unless given), ending in a newline.

    Parameters
    ----------
    value
        Numbers, strings, lists and dicts (NumPy scalars and arrays too).
    **options
        Passed to :func:`json.dumps` (``indent``, ``sort_keys``).
    """
    return json.dumps(strict_json(value), allow_nan=False, **{"indent": 1, **options}) + "\n"


def sha256(path: Path | str) -> str:
    """Hex SHA-256 of a file's bytes."""
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for chunk in iter(lambda: handle.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()
