"""The package's data files (vehicles, scenarios, gains), read once and cached."""

from __future__ import annotations

import tomllib
from functools import cache
from importlib import resources
from pathlib import Path

from .errors import DataFileError


def packaged_path(relative: str) -> Path:
    """Path of a packaged data file, e.g. ``"controllers.toml"`` or ``"scenarios/spiral.toml"``."""
    return Path(str(resources.files("glider") / "data" / relative))


@cache
def packaged_text(relative: str) -> str:
    """The text of a packaged data file (read once)."""
    return (resources.files("glider") / "data" / relative).read_text(encoding="utf-8")


@cache
def packaged_toml(relative: str) -> dict:
    """A packaged TOML file, parsed once. Callers must not modify the result."""
    return tomllib.loads(packaged_text(relative))


def read_toml(path: str | Path, error: type[DataFileError]) -> dict:
    """Read and parse a user's TOML file; every problem is an ``error(path, key, problem)``:
    a missing or unreadable file (key ``file``), text that is not UTF-8 or not TOML (``toml``)."""
    path = Path(path)
    try:
        if not path.is_file():
            raise error(path, "file", "does not exist" if not path.exists() else "is not a file")
    except OSError as exc:                          # a name too long for the file system
        raise error(path, "file", f"cannot be read: {exc.strerror or exc}") from None
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise error(path, "file", f"cannot be read: {exc.strerror or exc}") from None
    except UnicodeDecodeError:
        raise error(path, "toml", "is not UTF-8 text") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise error(path, "toml", f"not valid TOML: {exc}") from None
