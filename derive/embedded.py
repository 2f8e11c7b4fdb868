"""CasADi C for a microcontroller: code-generation options and the text rewrites CasADi cannot do.

CasADi 3.8.2 generates the code (``CodeGenerator`` options :data:`OPTIONS`: ``casadi_real`` float or
double, ``casadi_int`` int, a header per function with the ``_SZ_*`` work sizes, no export macros,
static helpers, no ``main``). Four deterministic rewrites follow, each on the shapes CasADi emits and
each checked afterwards (:func:`check_single_precision`, :func:`check_no_reads`):

1. :func:`single_precision`: with ``casadi_real = float`` CasADi still calls the double math
   functions (``sin``, ``atan2``, ``sqrt``...) and writes double literals (``5.0000000000000000e-01``,
   ``1.``): on a single-precision FPU each is a software double operation plus two conversions.
   Calls become ``sinf``..., literals get an ``f`` suffix. Preprocessor lines, comments and strings
   are left alone.
2. :func:`ternary_minmax`: ``casadi_fmax``/``casadi_fmin`` call C99 ``fmax``/``fmin``, which newlib
   implements out of line; CasADi's own pre-C99 fallback ``x>y ? x : y`` is used instead (the same
   value for every non-NaN argument; a saturation ``fmin(fmax(u, lo), hi)`` of a NaN gives ``lo``
   either way).
3. :func:`constant_reads`: reads of the constant inputs (parameters, gains, the robust law's
   settings, the period),
   ``arg[5]? arg[5][3] : 0``, become ``GLIDER_CONST(arg[5], P, 3)``, which ``glider_gen.h`` expands
   to the same read, or, with ``GLIDER_BAKED``, to the literal ``GLIDER_P_3`` of the exported
   vehicle (the compiler then folds the constant subexpressions).
4. :func:`void_unused_parameters`: ``(void)iw;`` for every parameter a function never uses
   (``-Wextra -Werror``).
"""

from __future__ import annotations

import re

OPTIONS = {"casadi_int": "int", "with_header": True, "with_export": False, "static_aux": True,
           "main": False, "verbose": False}
"""CodeGenerator options (CasADi 3.8.2) of the embedded code; ``casadi_real`` is added per precision."""

REALS = {"f64": "double", "f32": "float"}
"""Precision -> the C type of ``casadi_real``."""

CONSTANT_TAGS = {"p": "P", "gains": "GAINS", "obs_gains": "OBS", "pid_gains": "PID",
                 "robust_gains": "ROBUST", "h": "DT", "dt": "DT"}
"""Inputs that are constant for a vehicle (its parameters and limits, the gains, the control
period) -> the tag of their baked literals ``GLIDER_<TAG>_<i>``."""

MATH_FUNCTIONS = (
    "sin cos tan asin acos atan atan2 sinh cosh tanh asinh acosh atanh exp expm1 exp2 log log1p "
    "log2 log10 sqrt cbrt pow hypot fabs fmin fmax fmod floor ceil round trunc erf erfc copysign "
    "remainder").split()
"""The C99 <math.h> functions that have a float version ``<name>f``."""

_CALL = re.compile(r"(?<![\w.])(" + "|".join(MATH_FUNCTIONS) + r")\s*\(")
_LITERAL = re.compile(r"(?<![\w.])(\d+\.\d*(?:[eE][+-]?\d+)?|\d+[eE][+-]?\d+)(?![\w.])")
_STRING = re.compile(r'("(?:[^"\\]|\\.)*")')
_HEAD = re.compile(r"^(?P<head>[^;{}()#\s][^;{}()]*\b\w+\((?P<params>[^()]*)\))\s*\{\s*$")
_READ = re.compile(r"arg\[(\d+)\]\? arg\[\1\]\[(\d+)\] : 0")


def _code_lines(text: str):
    """(is_code, line) for every line: preprocessor lines and comment lines are not code."""
    for line in text.split("\n"):
        stripped = line.lstrip()
        yield not stripped.startswith(("#", "/*", "*")), line


def _rewrite_code(line: str, rewrite) -> str:
    parts = _STRING.split(line)
    parts[0::2] = [rewrite(part) for part in parts[0::2]]
    return "".join(parts)


def single_precision(text: str) -> str:
    """Float math functions and float literals in every code line of ``text``."""
    def rewrite(part: str) -> str:
        part = _CALL.sub(lambda m: m.group(1) + "f(", part)
        return _LITERAL.sub(lambda m: m.group(1) + "f", part)
    return "\n".join(_rewrite_code(line, rewrite) if code else line for code, line in _code_lines(text))


def check_single_precision(text: str) -> None:
    """Raise ``ValueError`` if a code line of ``text`` calls a double math function or holds a
    floating literal without the ``f`` suffix."""
    for number, (code, line) in enumerate(_code_lines(text), start=1):
        if not code:
            continue
        bare = "".join(_STRING.split(line)[0::2])
        call = _CALL.search(bare)
        literal = _LITERAL.search(bare)
        if call or literal:
            raise ValueError(f"line {number} is not single precision: {line.strip()}")


def ternary_minmax(text: str) -> str:
    """``casadi_fmax``/``casadi_fmin`` as comparisons instead of calls to ``fmax``/``fmin``."""
    text = re.sub(r"return fmaxf?\(x, y\);", "return x>y ? x : y;", text)
    text = re.sub(r"return fminf?\(x, y\);", "return x<y ? x : y;", text)
    if re.search(r"(?<![\w.])f(max|min)f?\s*\(", text):
        raise ValueError("fmax/fmin is still called")
    return text


def constant_reads(text: str, positions: dict[int, str]) -> str:
    """Reads ``arg[k]? arg[k][i] : 0`` of the constant inputs (input index k -> tag) as
    ``GLIDER_CONST(arg[k], TAG, i)``."""
    def read(m: re.Match) -> str:
        k = int(m.group(1))
        return f"GLIDER_CONST(arg[{k}], {positions[k]}, {m.group(2)})" if k in positions else m.group(0)
    return _READ.sub(read, text)


def check_no_reads(text: str, positions: dict[int, str]) -> None:
    """Raise ``ValueError`` if a constant input is still read other than through GLIDER_CONST."""
    for k in positions:
        if re.search(rf"(?<!GLIDER_CONST\()arg\[{k}\]", text):
            raise ValueError(f"input {k} is read outside GLIDER_CONST")


def _parameters(text: str) -> list[str]:
    names = []
    for part in text.split(","):
        m = re.search(r"(\w+)\s*(\[[^\]]*\])?\s*$", part.strip())
        if m and part.strip() not in ("", "void"):
            names.append(m.group(1))
    return names


def void_unused_parameters(text: str) -> str:
    """``(void)name;`` at the top of each function for every parameter its body never mentions."""
    lines, out, i = text.split("\n"), [], 0
    while i < len(lines):
        m = _HEAD.match(lines[i])
        if not m:
            out.append(lines[i])
            i += 1
            continue
        depth, j, body = 1, i + 1, []
        while j < len(lines) and depth > 0:
            depth += lines[j].count("{") - lines[j].count("}")
            body.append(lines[j])
            j += 1
        joined = "\n".join(body)
        unused = [p for p in _parameters(m.group("params")) if not re.search(rf"\b{p}\b", joined)]
        out.append(lines[i])
        if unused:
            out.append("  " + " ".join(f"(void){p};" for p in unused))
        out.extend(body)
        i = j
    return "\n".join(out)
