"""The one entry point behind ``make generate``: registry -> C files, header and manifest.

Usage: ``python -m derive.generate [OUTDIR]`` (default ``generated``); the embedded export's
sources go to ``OUTDIR/export`` (:mod:`derive.export`). The output is deterministic:
the same CasADi version gives the same bytes on every run and machine. Every exported function
carries a comment (what it computes, its arguments with shapes and units, its instruction count),
and ``glider.h`` declares them all.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from collections import defaultdict
from pathlib import Path

import casadi as ca

from . import catalog  # noqa: F401  (declares the functions)
from .closed_loop import ALL_VARIANTS, record_layout, size
from .export import EXPORT, generate_export
from .registry import APPENDICES, REGISTRY, Arg, Spec
from .symbols import CONFIGURATIONS, VECTORS

CASADI_VERSION = "3.8.2"
"""The generated code is pinned to this CasADi; any other refuses to generate."""

BANNER = """\
/*
 * GENERATED FILE - DO NOT EDIT BY HAND.
 * Written by `make generate` (python -m derive.generate) from the CasADi expressions in derive/,
 * with CasADi {version}. Edit derive/ and rerun `make generate`; `make check-generated` verifies.
 */
"""
CALL = "(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem)"
HEADER = "glider.h"


def _shape(arg: Arg) -> str:
    return f"[{arg.rows}]" if arg.cols == 1 else f"[{arg.rows}x{arg.cols}]"


def _describe(arg: Arg) -> str:
    kind = f" (vector '{arg.kind}')" if arg.kind else ""
    return f"{arg.name}{_shape(arg)}{kind}: {arg.doc}"


def doc_comment(spec: Spec, function: ca.Function) -> str:
    """The C comment above a generated function: purpose, arguments, cost."""
    lines = [f"{spec.name}: {spec.doc}", "Inputs (arg[i], dense, column-major):"]
    lines += [f"  {i}. {_describe(a)}" for i, a in enumerate(spec.inputs)]
    lines.append("Outputs (res[i]):")
    lines += [f"  {i}. {_describe(a)}" for i, a in enumerate(spec.outputs)]
    lines.append(f"Cost: {int(function.n_instructions())} CasADi instructions. Work: sz_arg "
                 f"{int(function.sz_arg())}, sz_res {int(function.sz_res())}, sz_iw "
                 f"{int(function.sz_iw())}, sz_w {int(function.sz_w())}. Returns 0 on success.")
    return "/*\n" + "\n".join(f" * {line}".rstrip() for line in lines) + "\n */\n"


def _unit_source(unit: str, specs: list[Spec], functions: dict[str, ca.Function]) -> str:
    gen = ca.CodeGenerator(f"{unit}.c", {"with_header": False, "verbose": False})
    for spec in specs:
        gen.add(functions[spec.name])
    text = gen.dump()
    for spec in specs:
        entry = f"CASADI_SYMBOL_EXPORT int {spec.name}{CALL}{{"
        if text.count(entry) != 1:
            raise RuntimeError(f"cannot find the entry point of {spec.name} in the generated C")
        text = text.replace(entry, doc_comment(spec, functions[spec.name]) + entry)
    text = BANNER.format(version=ca.__version__) + text
    if unit in APPENDICES:
        text += APPENDICES[unit]({s.name: functions[s.name] for s in specs})
    return text


def header_source(specs: list[Spec], functions: dict[str, ca.Function]) -> str:
    """``glider.h``: every exported function, with its comment."""
    parts = [BANNER.format(version=ca.__version__),
             "#ifndef GLIDER_GENERATED_H\n#define GLIDER_GENERATED_H\n",
             "#ifndef casadi_real\n#define casadi_real double\n#endif\n",
             "#ifndef casadi_int\n#define casadi_int long long int\n#endif\n",
             "/* Every function below uses CasADi's calling convention: arg[i] points to input i,\n"
             " * res[i] to output i, iw and w are work arrays of the sizes given in the comment\n"
             " * (also from <name>_work), mem is 0. Units are SI. */\n"]
    for spec in specs:
        parts.append(doc_comment(spec, functions[spec.name])
                     + f"int {spec.name}{CALL};\n"
                     f"int {spec.name}_work(casadi_int* sz_arg, casadi_int* sz_res, "
                     "casadi_int* sz_iw, casadi_int* sz_w);\n")
    parts.append("/* Whole runs: see the comment above each definition in glider_closed_loop.c and "
                 "glider_mission.c. */")
    for variant in ALL_VARIANTS:
        constants = ", ".join(f"const casadi_real* {n}" for n, _ in variant.constants)
        parts.append(f"long long int {variant.rollout}(long long int n, casadi_real* s, "
                     f"const casadi_real* u_copy,\n    const casadi_real* noise, {constants},\n"
                     "    casadi_real dt, long long int every, casadi_real* out, casadi_real* w, "
                     "casadi_int* iw, int* reason);")
    parts.append("\n#endif\n")
    return "\n".join(parts)


def _signature(spec: Spec, function: ca.Function) -> dict:
    return {
        "unit": spec.unit,
        "doc": spec.doc,
        "inputs": [a.signature() for a in spec.inputs],
        "outputs": [a.signature() for a in spec.outputs],
        "sz_arg": int(function.sz_arg()),
        "sz_res": int(function.sz_res()),
        "sz_iw": int(function.sz_iw()),
        "sz_w": int(function.sz_w()),
        "n_instructions": int(function.n_instructions()),
    }


def generate(outdir: Path) -> dict:
    """Write every unit's C file, ``glider.h`` and ``manifest.json`` into ``outdir``."""
    if ca.__version__ != CASADI_VERSION:
        raise SystemExit(f"derive/generate.py is pinned to CasADi {CASADI_VERSION}, "
                         f"found {ca.__version__}: install casadi=={CASADI_VERSION}")
    outdir.mkdir(parents=True, exist_ok=True)
    units: dict[str, list[Spec]] = defaultdict(list)
    for spec in REGISTRY.values():
        units[spec.unit].append(spec)

    functions = {name: spec.function() for name, spec in REGISTRY.items()}
    texts = {f"{unit}.c": _unit_source(unit, units[unit], functions) for unit in sorted(units)}
    texts[HEADER] = header_source(list(REGISTRY.values()), functions)
    files = {}
    for name, text in texts.items():
        (outdir / name).write_text(text, encoding="ascii")
        files[name] = hashlib.sha256(text.encode("ascii")).hexdigest()
    export_manifest = generate_export(outdir, functions)

    manifest = {
        "generator": "python -m derive.generate (make generate)",
        "casadi_version": ca.__version__,
        "files": files,
        "export": {"manifest": f"{EXPORT}/manifest.json",
                   "sha256": hashlib.sha256(export_manifest.encode("ascii")).hexdigest()},
        "vectors": {kind: list(names) for kind, names in VECTORS.items()},
        "functions": {name: _signature(spec, functions[name]) for name, spec in REGISTRY.items()},
        "configurations": {
            c.name: {"inputs": c.input_kind, "params": c.params_kind, "prefix": c.prefix,
                     "mass": c.mass, "hydrodynamics": c.hydrodynamics, "movable": c.movable,
                     "steering": c.steering,
                     "record": [list(block) for block in record_layout(c)]}
            for c in CONFIGURATIONS.values()},
        "rollout": {
            "variants": {v.name: {"config": v.config, "law": v.law, "feedback": v.feedback,
                                  "field": v.field, "step": v.step, "rollout": v.rollout,
                                  "constants": [list(c) for c in v.constants],
                                  "n_state": size(v.state_layout),
                                  "state_layout": [list(block) for block in v.state_layout],
                                  "record": [list(block) for block in v.record],
                                  "n_out": size(v.record), "mission": v.mission,
                                  "noise": v.noise_kind}
                         for v in ALL_VARIANTS},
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
    print(f"wrote {len(manifest['files'])} files, {len(manifest['functions'])} functions "
          f"({total} instructions) to {args.outdir}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
