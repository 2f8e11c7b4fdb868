"""The embedded export's sources: ``generated/export/``, written by ``make generate``.

For every backstepping law the registry declares (``Spec.law``; for a law with memory, the robust
law, also the update of its memory, ``Spec.update``), the measurement-centred observer and the PID
baseline, the C of both precisions (``f64/``, ``f32/``: CasADi's code generator with the
options of :mod:`derive.embedded`, then its rewrites), and the library around them
(``template/``: the API header with the vector sizes and orders from :mod:`derive.symbols`, the
wrapper, the test harness, the example firmware loop, the Makefile and the Cortex-M4 support files,
from ``derive/templates/export``). ``manifest.json`` lists the laws, the functions and the hash of
every file. ``glider export c`` (the runtime, without CasADi) assembles a library from these and
writes only data next to them: the vehicle's values, the golden vectors, the configuration header.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import tempfile
from pathlib import Path

import casadi as ca

from . import embedded
from .registry import REGISTRY, Arg, Spec, laws
from .symbols import VECTORS

EXPORT = "export"
TEMPLATES = Path(__file__).with_name("templates") / "export"
OBSERVER_FUNCTIONS = ("glider_observer_estimate_local", "glider_observer_step_local")
PID_FUNCTION = "glider_pid"
LAW_INPUTS = ("x", "pd", "dpd", "ddpd", "gains", "p")
LAW_OUTPUTS = ("u", "u_raw", "errors", "rates", "zeta", "lyapunov", "F", "flags")
"""The signature every exported stateless law shares (the wrapper passes its buffers in this
order)."""
MEMORY_LAW_INPUTS = ("x", "pd", "dpd", "ddpd", "u_ref", "gains", "robust_gains", "p", "robust_state",
                     "dt")
MEMORY_LAW_OUTPUTS = (*LAW_OUTPUTS, "x_seen")
UPDATE_INPUTS = ("robust_state", "x", "zeta", "F", "u", "u_ref", "robust_gains", "p", "dt")
UPDATE_OUTPUTS = ("robust_state_next",)
"""The signatures of a law with memory (the robust law: the reference's input, its settings, its
memory and the period in, the state it saw out) and of the update of its memory after the period
(from the state the law was given, its zeta and F, and the input the actuators applied)."""
MEMORY_KIND = "robust_local"
"""The vector a law's memory is (the wrapper's instance holds it)."""

HEADER_VECTORS = ("state", "input", "pose", "measurement", "params", "gains", "obs_gains",
                  "pid_gains", "robust_gains", "pid_state", "observer_local", "anchor",
                  "robust_local", "errors", "rates", "zeta", "lyapunov", "flags")
"""The vectors whose size, order and index names the API header states."""

BANNER = """\
/*
 * GENERATED FILE - DO NOT EDIT BY HAND.
 * Written by `make generate` (derive/export.py) from the CasADi expressions in derive/, with
 * CasADi {version}, for the embedded export (`glider export c`). Precision: {precision}.
 */
"""
CALL = "(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem)"


def updates() -> dict[str, str]:
    """Law -> the generated function that advances its memory, for the laws with memory."""
    return {law: REGISTRY[name].update for law, name in laws().items() if REGISTRY[name].update}


def exported_functions() -> list[str]:
    """Every function the export can contain: the laws (and their memory updates), the observer
    and the PID."""
    return [*laws().values(), *updates().values(), *OBSERVER_FUNCTIONS, PID_FUNCTION]


def _names(args) -> tuple[str, ...]:
    return tuple(a.name for a in args)


def _check_law(spec: Spec) -> None:
    """A law's signature (and its update's) must be one the wrapper passes buffers for."""
    want = (MEMORY_LAW_INPUTS, MEMORY_LAW_OUTPUTS) if spec.update else (LAW_INPUTS, LAW_OUTPUTS)
    got = (_names(spec.inputs), _names(spec.outputs))
    if got != want:
        raise ValueError(f"law {spec.law} ({spec.name}) has the signature {got[0]} -> {got[1]}; "
                         f"the export's wrapper passes {want[0]} -> {want[1]}")
    if spec.update:
        update = REGISTRY.get(spec.update)
        if update is None:
            raise ValueError(f"law {spec.law} ({spec.name}): its update {spec.update} is not "
                             "registered")
        got = (_names(update.inputs), _names(update.outputs))
        if got != (UPDATE_INPUTS, UPDATE_OUTPUTS):
            raise ValueError(f"law {spec.law}: its update {update.name} has the signature {got[0]} "
                             f"-> {got[1]}; the export's wrapper passes {UPDATE_INPUTS} -> "
                             f"{UPDATE_OUTPUTS}")
        kinds = {a.kind for a in (*spec.inputs, *update.inputs, *update.outputs)
                 if a.name.startswith("robust_state")}
        if kinds != {MEMORY_KIND}:
            raise ValueError(f"law {spec.law}: its memory is {sorted(map(str, kinds))}, the "
                             f"wrapper's instance holds a '{MEMORY_KIND}' vector")


def _describe(arg: Arg) -> str:
    shape = f"[{arg.rows}]" if arg.cols == 1 else f"[{arg.rows}x{arg.cols}]"
    return f"{arg.name}{shape}: {arg.doc}"


def _doc(spec: Spec, function: ca.Function, constants: dict[int, str]) -> str:
    lines = [f"{spec.name}: {spec.doc}", "Inputs (arg[i], dense, column-major; SI units):"]
    for i, a in enumerate(spec.inputs):
        baked = (f" [constant: GLIDER_CONST(.., {constants[i]}, ..); baked as GLIDER_BAKED_"
                 f"{constants[i]}_<i>]" if i in constants else "")
        lines.append(f"  {i}. {_describe(a)}{baked}")
    lines.append("Outputs (res[i]):")
    lines += [f"  {i}. {_describe(a)}" for i, a in enumerate(spec.outputs)]
    lines.append(f"Cost: {int(function.n_instructions())} CasADi instructions. No work arrays "
                 "(pass iw = w = 0, mem = 0). Returns 0.")
    return "/*\n" + "\n".join(f" * {line}".rstrip() for line in lines) + "\n */\n"


def _generated(function: ca.Function, precision: str) -> tuple[str, str]:
    """CasADi's .c and .h of ``function`` for ``precision`` (written to a temporary folder)."""
    name = function.name()
    gen = ca.CodeGenerator(f"{name}.c", {**embedded.OPTIONS, "casadi_real": embedded.REALS[precision]})
    gen.add(function)
    with tempfile.TemporaryDirectory() as tmp:
        gen.generate(tmp + "/")
        return ((Path(tmp) / f"{name}.c").read_text(encoding="ascii"),
                (Path(tmp) / f"{name}.h").read_text(encoding="ascii"))


def function_sources(spec: Spec, function: ca.Function, precision: str) -> dict[str, str]:
    """``{name}.c`` and ``{name}.h`` of one exported function in one precision, rewritten."""
    c_text, h_text = _generated(function, precision)
    constants = {i: embedded.CONSTANT_TAGS[a.name] for i, a in enumerate(spec.inputs)
                 if a.name in embedded.CONSTANT_TAGS}
    for size in ("SZ_IW", "SZ_W"):
        if f"#define {spec.name}_{size} 0\n" not in h_text:
            raise RuntimeError(f"{spec.name} needs a work array ({size}): the wrapper passes none")
    if precision == "f32":
        c_text = embedded.single_precision(c_text)
        embedded.check_single_precision(c_text)
    c_text = embedded.ternary_minmax(c_text)
    c_text = embedded.constant_reads(c_text, constants)
    embedded.check_no_reads(c_text, constants)
    c_text = embedded.void_unused_parameters(c_text)
    entry = f"int {spec.name}{CALL}{{"
    if c_text.count(entry) != 1:
        raise RuntimeError(f"cannot find the entry point of {spec.name} in the generated C")
    c_text = c_text.replace(entry, _doc(spec, function, constants) + entry)
    single = int(precision == "f32")
    guard = (f'#include "glider_gen.h"\n#if GLIDER_SINGLE != {single}\n'
             f'#error "{spec.name}.c is the {embedded.REALS[precision]} build: glider_robot_config.h '
             f'must set GLIDER_SINGLE to {single}"\n#endif\n')
    banner = BANNER.format(version=ca.__version__, precision=embedded.REALS[precision])
    return {f"{spec.name}.c": banner + guard + c_text,
            f"{spec.name}.h": banner + '#include "glider_gen.h"\n' + h_text}


def _header_vectors() -> str:
    """The sizes and the index of every entry of the vectors the API header documents."""
    out = []
    for kind in HEADER_VECTORS:
        names = VECTORS[kind]
        upper = kind.upper()
        out.append(f"/* {kind}[{len(names)}]: {' '.join(names)} */")
        out.append(f"#define GLIDER_N_{upper} {len(names)}")
        out.append("enum {\n" + ",\n".join(f"    GLIDER_{upper}_{n} = {i}" for i, n in enumerate(names))
                   + "\n};")
    return "\n".join(out) + "\n"


def template_files() -> dict[str, bytes]:
    """The library around the generated functions, by path inside the export (from
    ``derive/templates/export``; the API header gets the vectors filled in)."""
    files = {}
    for path in sorted(TEMPLATES.rglob("*")):
        if path.is_file():
            relative = path.relative_to(TEMPLATES).as_posix()
            data = path.read_bytes()
            if relative == "glider_robot.h":
                text = data.decode("ascii")
                if text.count("/*@VECTORS@*/\n") != 1:
                    raise RuntimeError("glider_robot.h template has no /*@VECTORS@*/ line")
                data = text.replace("/*@VECTORS@*/\n", _header_vectors()).encode("ascii")
            files[relative] = data
    return files


def signature(spec: Spec, function: ca.Function) -> dict:
    """The export manifest's entry of a function."""
    return {"inputs": [a.signature() for a in spec.inputs],
            "outputs": [a.signature() for a in spec.outputs],
            "constants": {a.name: embedded.CONSTANT_TAGS[a.name] for a in spec.inputs
                          if a.name in embedded.CONSTANT_TAGS},
            "n_instructions": int(function.n_instructions())}


def generate_export(outdir: Path, functions: dict[str, ca.Function]) -> str:
    """Write ``outdir/export/`` (the functions of ``functions`` it needs); returns the text of its
    manifest."""
    root = outdir / EXPORT
    if root.exists():
        shutil.rmtree(root)  # a law or function that is gone leaves no file behind
    for spec in (REGISTRY[name] for name in laws().values()):
        _check_law(spec)
    files: dict[str, bytes] = {}
    for name in exported_functions():
        for precision in embedded.REALS:
            sources = function_sources(REGISTRY[name], functions[name], precision)
            files.update({f"{precision}/{k}": v.encode("ascii") for k, v in sources.items()})
    files.update({f"template/{k}": v for k, v in template_files().items()})
    for relative, data in files.items():
        target = root / relative
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(data)
    manifest = {
        "generator": "python -m derive.generate (make generate), derive/export.py",
        "casadi_version": ca.__version__,
        "laws": laws(),
        "updates": updates(),
        "observer": list(OBSERVER_FUNCTIONS),
        "pid": PID_FUNCTION,
        "precisions": embedded.REALS,
        "constant_tags": embedded.CONSTANT_TAGS,
        "functions": {name: signature(REGISTRY[name], functions[name]) for name in exported_functions()},
        "files": {k: hashlib.sha256(v).hexdigest() for k, v in sorted(files.items())},
    }
    text = json.dumps(manifest, indent=1) + "\n"
    (root / "manifest.json").write_text(text, encoding="ascii")
    return text

