"""Ctrl-C while the ``glider`` command starts. Imported first by the package, before anything
heavy (hence only the standard library's lightest modules here): an interrupt while Python
imports NumPy, SciPy or Matplotlib would otherwise end the command with a traceback."""

from __future__ import annotations

import os
import signal
import sys
import threading


def _interrupted_starting(signum, frame) -> None:
    print("glider: interrupted while starting, before anything was written", file=sys.stderr)
    sys.stderr.flush()
    signal.signal(signum, signal.SIG_DFL)
    signal.raise_signal(signum)          # ends the process by the signal, as the command does


def _is_the_command() -> bool:
    """Is this process the ``glider`` command: its console script, or ``python -m glider``?"""
    script = getattr(sys.modules.get("__main__"), "__file__", None) or ""
    if os.path.basename(script) == "glider":
        return True
    # python -m glider: while Python locates the module, sys.argv[0] is "-m"; the interpreter's
    # own -m is the first in its command line (a later one is the program's: pytest -m glider)
    argv = getattr(sys, "orig_argv", [])
    return sys.argv[:1] == ["-m"] and "-m" in argv and argv[argv.index("-m") + 1:][:1] == ["glider"]


def guard_command_start() -> None:
    """While the ``glider`` command imports the package (0.3-0.5 s, before its own handlers
    are in place), Ctrl-C says one line and ends the process by SIGINT instead of Python's
    traceback. Only in that process, on its main thread, over Python's default handler (an
    ignored SIGINT stays ignored); an ``import glider`` anywhere else changes nothing.
    :func:`release_command_start` (called first by the command's ``main``) puts Python's
    handler back."""
    if (_is_the_command() and threading.current_thread() is threading.main_thread()
            and signal.getsignal(signal.SIGINT) is signal.default_int_handler):
        signal.signal(signal.SIGINT, _interrupted_starting)


def release_command_start() -> None:
    """Python's own SIGINT handler back, if :func:`guard_command_start` had replaced it."""
    if (threading.current_thread() is threading.main_thread()
            and signal.getsignal(signal.SIGINT) is _interrupted_starting):
        signal.signal(signal.SIGINT, signal.default_int_handler)
