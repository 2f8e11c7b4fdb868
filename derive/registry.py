"""One registry of generated functions: each is declared once, with its arguments' meanings.

A declaration names the function, the C file it lives in, its inputs and outputs (name, shape,
meaning with units) and a builder that returns the output expressions from the input symbols. The
generator writes the signatures into ``generated/manifest.json``; the runtime reads them back, so
the generator and the loader cannot disagree about an argument's order or size.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import casadi as ca


@dataclass(frozen=True)
class Arg:
    """One input or output of a generated function: name, shape (rows, cols), meaning and units."""

    name: str
    rows: int
    cols: int = 1
    doc: str = ""


@dataclass(frozen=True)
class Spec:
    """A generated function: its C unit, signature and the builder of its output expressions."""

    name: str
    unit: str
    inputs: Sequence[Arg]
    outputs: Sequence[Arg]
    build: Callable[..., Sequence[ca.SX]]
    doc: str = ""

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
"""Hand-templated C appended to a unit (the rollout loops), built from the unit's functions."""


def register(spec: Spec) -> Spec:
    """Add ``spec`` to the registry (names are unique)."""
    if spec.name in REGISTRY:
        raise ValueError(f"generated function {spec.name!r} declared twice")
    REGISTRY[spec.name] = spec
    return spec
