"""Argument validation shared by the public API: types, shapes and finiteness, named in the error."""

from __future__ import annotations

import math
import os
import threading

import numpy as np

from .errors import ArgumentError, ArgumentTypeError, SharedRunError


def check_path(value: object, what: str) -> None:
    """:class:`ArgumentTypeError` unless ``value`` is a name or a path (``str`` or a path-like
    object; not bytes, not a number): Python's own ``TypeError`` from :class:`pathlib.Path` names
    nothing."""
    if isinstance(value, bytes) or not isinstance(value, (str, os.PathLike)):
        raise ArgumentTypeError(f"{what} must be a name or a file path (str or Path), got "
                                f"{type(value).__name__} {value!r:.60}")
    if isinstance(value, str) and not value.strip():
        raise ArgumentError(f"{what} must be a name or a file path, got {value!r}")


def as_vector(value: object, size: int, name: str) -> np.ndarray:
    """``value`` as a finite float64 vector of length ``size``, or :class:`ArgumentError` naming
    ``name``. Real numbers only: complex, boolean, string and object arrays are refused (a
    conversion would silently drop an imaginary part or turn True into 1.0)."""
    raw = np.asarray(value) if not isinstance(value, np.ndarray) else value
    if raw.dtype.kind not in "iuf":
        raise ArgumentError(f"{name} must be a vector of {size} real numbers, got "
                            f"{'an array of ' + raw.dtype.name if raw.dtype.kind != 'O' else 'objects'}"
                            f" ({value!r:.80})")
    array = np.asarray(raw, dtype=np.float64)
    if array.shape != (size,):
        raise ArgumentError(f"{name} must have shape ({size},), got {array.shape}")
    if not np.isfinite(array).all():
        bad = np.flatnonzero(~np.isfinite(array)).tolist()
        raise ArgumentError(f"{name} must be finite; entries {bad} are not")
    return array


def safe_name(name: str, what: str = "name") -> str:
    """``name`` if it is a plain file-name component (letters, digits, ``.``, ``_``, ``-``, not
    starting with ``.``), else :class:`ArgumentError`: nothing derived from it can leave the
    output folder.

    Parameters
    ----------
    name : str
        The candidate.
    what : str
        What it names, for the message.
    """
    if (not isinstance(name, str) or not name or name[0] == "." or len(name) > 120
            or any(not (c.isalnum() or c in "._-+") for c in name)):
        raise ArgumentError(f"{what} {name!r} cannot be part of a file name: use letters, digits, "
                            "'.', '_', '-', '+' (not starting with '.')")
    return name


def number_problem(value: object, positive: bool = False, non_negative: bool = False) -> str | None:
    """Why ``value`` is not an acceptable real number, as the end of an error message ("must be a
    number, got ...", "must be finite", "must be positive", "must be non-negative"), or None if it
    is one. Booleans are refused (TOML's ``true`` is not 1); NumPy scalars are accepted. Each
    caller raises its own error, naming the argument or the file and key."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        return f"must be a number, got {value!r}"
    shown = float(value) if isinstance(value, (np.integer, np.floating)) else value
    if not math.isfinite(value):
        return f"must be finite, got {shown!r}"
    if positive and value <= 0:
        return f"must be positive, got {shown!r}"
    if non_negative and value < 0:
        return f"must be non-negative, got {shown!r}"
    return None


def beside(where: str, value: str) -> str:
    """``value`` (a name or a path from the file ``where``) resolved as a path relative to that
    file's folder when it names a file there (as a scenario's ``profile_csv`` is), else unchanged
    (a packaged name, an absolute path, or a path from the working directory, as before)."""
    if not isinstance(value, str) or not (value.endswith(".toml") or "/" in value or os.sep in value):
        return value
    if os.path.isabs(value) or where in ("", "<memory>") or not os.path.isfile(where):
        return value
    near = os.path.abspath(os.path.join(os.path.dirname(where), value))
    return near if os.path.isfile(near) else value


def real_number(value: object, name: str, positive: bool = False, non_negative: bool = False) -> float:
    """``value`` as a float, or :class:`ArgumentError` ``"<name> <problem>"``
    (:func:`number_problem`).

    Parameters
    ----------
    value : object
        What was given.
    name : str
        What it is, for the message.
    positive, non_negative : bool
        As :func:`number_problem`.
    """
    problem = number_problem(value, positive, non_negative)
    if problem:
        raise ArgumentError(f"{name} {problem}")
    return float(value)


def optional_instance(value: object, cls: type, name: str, what: str) -> object:
    """``value`` if it is None or a ``cls``, else :class:`ArgumentTypeError`
    ``"<name> must be <what>, got <type>"``.

    Parameters
    ----------
    value : object
        What was given.
    cls : type
        The class it must be.
    name, what : str
        The argument's name and what it must be, for the message.
    """
    if value is not None and not isinstance(value, cls):
        raise ArgumentTypeError(f"{name} must be {what}, got {type(value).__name__}")
    return value


def positive_seconds(value: object, name: str) -> float:
    """``value`` as a positive, finite number of seconds, or :class:`ArgumentError` naming it.

    Parameters
    ----------
    value : object
        What was given.
    name : str
        The argument's name.
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer,
                                                                     np.floating)):
        raise ArgumentError(f"{name} must be a positive, finite number of seconds, got {value!r}")
    value = float(value)
    if not (math.isfinite(value) and value > 0):
        raise ArgumentError(f"{name} must be a positive, finite number of seconds, got {value!r}")
    return value


class OneRun:
    """The guard of an object that holds one run's memory: a second thread that enters while a
    first is inside gets :class:`SharedRunError` at once instead of waiting its turn (taking
    turns, two runs' memories would mix silently). Runs handed from one thread to another one
    step at a time are not refused; two runs taking turns on one object from two threads that
    never overlap are not seen: one instance per run.

    Parameters
    ----------
    what : str
        The object, for the message.
    """

    def __init__(self, what: str) -> None:
        self.what = what
        self._lock = threading.Lock()

    def __enter__(self) -> None:
        if not self._lock.acquire(blocking=False):
            raise SharedRunError(f"{self.what} is being stepped by another thread: it holds one run's "
                                 "memory, and two runs on it would mix; make one instance per run "
                                 "(or per thread)")

    def __exit__(self, *exc) -> None:
        self._lock.release()

    def __copy__(self) -> OneRun:
        return OneRun(self.what)          # a copy is another run: a guard of its own

    def __deepcopy__(self, memo) -> OneRun:
        return OneRun(self.what)


class HoldsOneRun:
    """Of an object guarded by a :class:`OneRun` in ``self._lock``: ``copy.copy`` gives the copy
    a guard of its own (a shallow copy had shared it, and two threads stepping the original and
    its copy were refused as one run). The run's memory is rebound, never written in place, so
    the copy's and the original's runs do not mix."""

    def __copy__(self):
        new = self.__class__.__new__(self.__class__)
        new.__dict__.update(self.__dict__)
        new._lock = OneRun(self._lock.what)
        return new

    def __deepcopy__(self, memo):
        """As :meth:`__copy__`, with the arrays copied: the compiled functions (their buffers
        under their own locks, which cannot be copied) stay shared, as between threads."""
        new = self.__copy__()
        for key, value in new.__dict__.items():
            if isinstance(value, np.ndarray):
                new.__dict__[key] = value.copy()
        return new
