"""The public API documents every argument and field (numpydoc), as python-control checks."""

from __future__ import annotations

import dataclasses
import inspect
import re

import pytest

import glider

HEADER = re.compile(r"^\s*([\w*][\w*, ]*?)\s+:(?:\s|$)", re.M)


def documented_names(doc: str) -> set[str]:
    """Names that head a numpydoc entry (``name : type`` or ``a, b : type`` lines)."""
    return {n.strip().lstrip("*") for m in HEADER.finditer(doc) for n in m.group(1).split(",")}


PUBLIC = [getattr(glider, name) for name in glider.__all__]
CALLABLES = []
for obj in PUBLIC:
    if inspect.isfunction(obj):
        CALLABLES.append((obj.__name__, obj, obj))
    elif inspect.isclass(obj) and not issubclass(obj, Exception):
        if not dataclasses.is_dataclass(obj):
            CALLABLES.append((obj.__name__, obj.__init__, obj))
        for name, member in vars(obj).items():
            if inspect.isfunction(member) and (not name.startswith("_") or name == "__call__"):
                CALLABLES.append((f"{obj.__name__}.{name}", member, member))
DATACLASSES = [obj for obj in PUBLIC if inspect.isclass(obj) and dataclasses.is_dataclass(obj)]


@pytest.mark.parametrize("name, function, documented", CALLABLES, ids=[c[0] for c in CALLABLES])
def test_public_callables_document_their_arguments(name, function, documented):
    doc = inspect.getdoc(documented) or ""
    assert doc, f"{name} has no docstring"
    params = [p for p in inspect.signature(function).parameters if p not in ("self", "cls")]
    missing = [p for p in params if p not in documented_names(doc)]
    assert not missing, f"{name}: arguments {missing} have no numpydoc entry"


@pytest.mark.parametrize("cls", DATACLASSES, ids=[c.__name__ for c in DATACLASSES])
def test_public_dataclasses_document_their_fields(cls):
    doc = inspect.getdoc(cls) or ""
    missing = [f.name for f in dataclasses.fields(cls) if f.name not in documented_names(doc)]
    assert not missing, f"{cls.__name__}: fields {missing} have no numpydoc entry"


def test_the_checker_sees_a_missing_entry():
    def f(alpha, beta):
        """Parameters
        ----------
        alpha : float
            Mentions beta in prose only.
        """
    assert documented_names(inspect.getdoc(f)) == {"alpha"}


def test_units_are_stated_in_the_main_entry_points():
    for obj in (glider.Model.rhs, glider.steady_state, glider.simulate, glider.BacksteppingController):
        doc = inspect.getdoc(obj)
        assert any(unit in doc for unit in ("(m", "(kg", "(rad", "(s)", "m/s")), obj
