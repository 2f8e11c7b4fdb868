"""The public API documents every argument (numpydoc), as python-control checks its own."""

from __future__ import annotations

import inspect

import pytest

import glider

PUBLIC = [getattr(glider, name) for name in glider.__all__]
CALLABLES = []
for obj in PUBLIC:
    if inspect.isfunction(obj):
        CALLABLES.append((obj.__name__, obj, obj))
    elif inspect.isclass(obj) and not issubclass(obj, Exception):
        CALLABLES.append((obj.__name__, obj.__init__, obj))
        for name, member in vars(obj).items():
            if inspect.isfunction(member) and not name.startswith("_"):
                CALLABLES.append((f"{obj.__name__}.{name}", member, member))
        if "__call__" in vars(obj):
            CALLABLES.append((f"{obj.__name__}.__call__", obj.__call__, obj.__call__))


@pytest.mark.parametrize("name, function, documented", CALLABLES, ids=[c[0] for c in CALLABLES])
def test_public_callables_document_their_arguments(name, function, documented):
    doc = inspect.getdoc(documented) or ""
    assert doc, f"{name} has no docstring"
    if function is object.__init__:
        return
    params = [p for p in inspect.signature(function).parameters if p not in ("self", "cls")]
    if not params or inspect.isclass(documented) and "Attributes" in doc:
        return
    missing = [p for p in params if p not in doc and p.lstrip("_") not in doc]
    assert not missing, f"{name}: arguments {missing} are not documented"


def test_units_are_stated_in_the_main_entry_points():
    for obj in (glider.Model.rhs, glider.steady_state, glider.simulate, glider.BacksteppingController):
        doc = inspect.getdoc(obj)
        assert any(unit in doc for unit in ("(m", "(kg", "(rad", "(s)", "m/s")), obj
