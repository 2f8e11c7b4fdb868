"""The one entry point behind ``make generate``: registry -> C files + manifest in ``generated/``.

Usage: ``python -m derive.generate [OUTDIR]`` (default ``generated``). The output is deterministic:
the same CasADi version gives the same bytes on every run and machine.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from collections import defaultdict
from pathlib import Path

import casadi as ca

from . import (
    catalog,  # noqa: F401  (declares the functions)
    observer,
    symbols,
    tracking,
)
from .closed_loop import N_OUT, N_STATE, OUT_LAYOUT, PID_GAINS, STATE_LAYOUT
from .registry import APPENDICES, REGISTRY, Spec

CASADI_VERSION = "3.8.2"
"""The generated code is pinned to this CasADi; any other refuses to generate."""

BANNER = """\
/*
 * GENERATED FILE - DO NOT EDIT BY HAND.
 * Written by `make generate` (python -m derive.generate) from the CasADi expressions in derive/,
 * with CasADi {version}. Edit derive/ and rerun `make generate`; `make check-generated` verifies.
 */
"""


def _unit_source(unit: str, specs: list[Spec], functions: dict[str, ca.Function]) -> str:
    gen = ca.CodeGenerator(f"{unit}.c", {"with_header": False, "verbose": False})
    for spec in specs:
        gen.add(functions[spec.name])
    text = BANNER.format(version=ca.__version__) + gen.dump()
    if unit in APPENDICES:
        text += APPENDICES[unit]({s.name: functions[s.name] for s in specs})
    return text


def _signature(spec: Spec, function: ca.Function) -> dict:
    def args(seq):
        return [{"name": a.name, "rows": a.rows, "cols": a.cols, "doc": a.doc} for a in seq]

    return {
        "unit": spec.unit,
        "doc": spec.doc,
        "inputs": args(spec.inputs),
        "outputs": args(spec.outputs),
        "sz_arg": int(function.sz_arg()),
        "sz_res": int(function.sz_res()),
        "sz_iw": int(function.sz_iw()),
        "sz_w": int(function.sz_w()),
        "n_instructions": int(function.n_instructions()),
    }


def generate(outdir: Path) -> dict:
    """Write every unit's C file and ``manifest.json`` into ``outdir``; return the manifest."""
    if ca.__version__ != CASADI_VERSION:
        raise SystemExit(f"derive/generate.py is pinned to CasADi {CASADI_VERSION}, "
                         f"found {ca.__version__}: install casadi=={CASADI_VERSION}")
    outdir.mkdir(parents=True, exist_ok=True)
    units: dict[str, list[Spec]] = defaultdict(list)
    for spec in REGISTRY.values():
        units[spec.unit].append(spec)

    functions = {name: spec.function() for name, spec in REGISTRY.items()}
    files = {}
    for unit in sorted(units):
        text = _unit_source(unit, units[unit], functions)
        path = outdir / f"{unit}.c"
        path.write_text(text, encoding="ascii")
        files[path.name] = hashlib.sha256(text.encode("ascii")).hexdigest()

    manifest = {
        "generator": "python -m derive.generate (make generate)",
        "casadi_version": ca.__version__,
        "files": files,
        "vectors": {
            "state": list(symbols.STATE),
            "input": list(symbols.INPUT),
            "params": list(symbols.PARAMS),
            "pose": list(symbols.POSE),
            "gains": list(symbols.GAINS),
            "steady": list(symbols.STEADY),
            "errors": list(tracking.ERRORS),
            "flags": list(tracking.FLAGS),
            "measurement": list(observer.MEASUREMENT),
            "obs_gains": list(observer.OBSERVER_GAINS),
            "pid_gains": list(PID_GAINS),
        },
        "functions": {name: _signature(spec, functions[name]) for name, spec in REGISTRY.items()},
        "rollout": {
            "state_layout": [list(x) for x in STATE_LAYOUT], "out_layout": [list(x) for x in OUT_LAYOUT],
            "n_state": N_STATE, "n_out": N_OUT,
            "functions": {n.replace("glider_step_", "glider_rollout_"): n
                          for n in REGISTRY if n.startswith("glider_step_")},
        },
    }
    (outdir / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n", encoding="ascii")
    return manifest


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("outdir", nargs="?", default="generated", type=Path)
    args = parser.parse_args(argv)
    manifest = generate(args.outdir)
    total = sum(f["n_instructions"] for f in manifest["functions"].values())
    print(f"wrote {len(manifest['files'])} C files, {len(manifest['functions'])} functions "
          f"({total} instructions) to {args.outdir}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
