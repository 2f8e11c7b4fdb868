"""The package's data files (vehicles, scenarios, gains), read once and cached."""

from __future__ import annotations

import tomllib
from functools import cache
from importlib import resources
from pathlib import Path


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
