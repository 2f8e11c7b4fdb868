"""One registry of generated functions: each is declared once, with its arguments' meanings.

A declaration names the function, the C file it lives in, its inputs and outputs (name, shape,
meaning with units, and the named vector it carries, if any) and a builder that returns the output
expressions from the input symbols. The generator writes the signatures into
``generated/manifest.json``; the runtime reads them back, so the generator and the loader cannot
disagree about an argument's order, size or meaning.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import casadi as ca

from .symbols import VECTORS


@dataclass(frozen=True)
class Arg:
    """One input or output of a generated function.

    ``kind`` names the vector it carries (a key of :data:`derive.symbols.VECTORS`), which fixes its
    length; otherwise ``rows`` (and ``cols``) give the shape. ``doc`` says what it is, with units.
    """

    name: str
    rows: int = 0
    cols: int = 1
    doc: str = ""
    kind: str | None = None

    def __post_init__(self) -> None:
        if self.kind is not None:
            size = len(VECTORS[self.kind])
            if self.rows not in (0, size) or self.cols != 1:
                raise ValueError(f"argument {self.name}: kind {self.kind} has {size} rows")
            object.__setattr__(self, "rows", size)
        if self.rows <= 0:
            raise ValueError(f"argument {self.name}: needs a kind or a positive number of rows")

    def renamed(self, name: str, doc: str | None = None) -> Arg:
        """The same argument under another name (and doc)."""
        return Arg(name, self.rows, self.cols, self.doc if doc is None else doc, self.kind)

    def signature(self) -> dict:
        """The manifest entry of this argument."""
        return {"name": self.name, "rows": self.rows, "cols": self.cols, "kind": self.kind,
                "doc": self.doc}


@dataclass(frozen=True)
class Spec:
    """A generated function: its C unit, signature and the builder of its output expressions.

    ``law`` names a backstepping law of the paper configuration (``simplified``, ``exact``...) as
    the embedded export (:mod:`derive.export`) offers it: the export offers exactly the laws
    registered with one. A stateless law has one signature; a law with memory (``robust``) names
    in ``update`` the generated function that advances its memory after the period, from the
    input the actuators applied, and has the signature :data:`derive.export.MEMORY_LAW_INPUTS`.
    """

    name: str
    unit: str
    inputs: Sequence[Arg]
    outputs: Sequence[Arg]
    build: Callable[..., Sequence[ca.SX]]
    doc: str = ""
    law: str | None = None
    update: str | None = None

    def function(self) -> ca.Function:
        """The casadi.Function, every output dense so the C buffers are plain column-major arrays."""
        symbols = [ca.SX.sym(a.name, a.rows, a.cols) for a in self.inputs]
        outputs = [ca.densify(ca.SX(e)) for e in self.build(*symbols)]
        for arg, expr in zip(self.outputs, outputs, strict=True):
            if expr.shape != (arg.rows, arg.cols):
                raise ValueError(f"{self.name}: output {arg.name} is {expr.shape}, declared "
                                 f"{(arg.rows, arg.cols)}")
        return ca.Function(self.name, symbols, outputs, [a.name for a in self.inputs],
                           [a.name for a in self.outputs], {"cse": True})


REGISTRY: dict[str, Spec] = {}

APPENDICES: dict[str, Callable[[dict[str, ca.Function]], str]] = {}
"""C appended to a unit from a template file (the rollout loops), built from the unit's functions."""


def register(spec: Spec) -> Spec:
    """Add ``spec`` to the registry (names and laws are unique)."""
    if spec.name in REGISTRY:
        raise ValueError(f"generated function {spec.name!r} declared twice")
    if spec.law is not None and spec.law in laws():
        raise ValueError(f"law {spec.law!r} declared twice ({laws()[spec.law]}, {spec.name})")
    REGISTRY[spec.name] = spec
    return spec


def laws() -> dict[str, str]:
    """Law -> generated function, for every backstepping law of the paper configuration."""
    return {spec.law: spec.name for spec in REGISTRY.values() if spec.law is not None}
