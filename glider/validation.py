"""Ground truth: each vehicle's published steady states, recomputed and compared.

A vehicle file lists its published steady glides and spirals as ``[[published]]`` tables: the
inputs as printed, the values as printed, the tolerances, and where the source is known to round
or to be inconsistent, the readings that explain it:

- ``exact`` / ``exact_values``: the source's exact (closed-form) equilibrium, where given;
- ``inverse = { solve = [...], match = [...] }``: the inputs, solved for here, that reproduce some
  printed values exactly (e.g. the glide angle and the speed); they show whether the printed
  inputs are a rounding of the equilibrium the printed outputs describe;
- ``inconsistent = [...]``: printed values that contradict the row's own other values (e.g.
  ``u = V cos(alpha)``), with a ``note``.

:func:`validate` recomputes every reading with the generated model (``steady_state``) and
:func:`table` writes the README's table: vehicle, case, quantity, published, computed,
difference, verdict.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from .errors import GliderError, ParameterError
from .model import SteadyState, steady_state
from .params import Params

QUANTITIES = {
    "speed": ("V (m/s)", lambda s: s.speed),
    "u": ("u (m/s)", lambda s: float(s.x[6])),
    "w": ("w (m/s)", lambda s: float(s.x[8])),
    "alpha_deg": ("alpha (deg)", lambda s: math.degrees(s.alpha)),
    "beta_deg": ("beta (deg)", lambda s: math.degrees(s.beta)),
    "theta_deg": ("theta (deg)", lambda s: math.degrees(s.theta)),
    "phi_deg": ("phi (deg)", lambda s: math.degrees(s.phi)),
    "glide_deg": ("glide angle (deg)", lambda s: math.degrees(s.glide_angle)),
    "turn_rate": ("turn rate dpsi/dt (rad/s)", lambda s: s.turn_rate),
}
"""Published quantity -> (label, its value at a steady state)."""


@dataclass(frozen=True)
class Check:
    """One published number against the model.

    Attributes
    ----------
    vehicle, case, quantity, reading : str
        Where it comes from; ``reading`` is how the inputs were taken (as printed, the exact
        equilibrium, or solved for).
    inputs : dict
        The inputs used.
    published, computed, difference, tolerance : float
        The numbers (``tolerance`` absolute; NaN where the row gives none).
    verdict : str
        ``ok`` (within tolerance), ``outside``, or ``inconsistent in the source``.
    """

    vehicle: str
    case: str
    quantity: str
    reading: str
    inputs: dict
    published: float
    computed: float
    difference: float
    tolerance: float
    verdict: str


def _tolerance(row: dict, quantity: str, published: float) -> float:
    tol = row.get("tolerance", {})
    if quantity in tol:
        return float(tol[quantity])
    if f"{quantity}_rel" in tol:
        return float(tol[f"{quantity}_rel"]) * abs(published)
    return math.nan


def _state(params: Params, inputs: dict) -> SteadyState:
    return steady_state(params, [inputs[n] for n in params.input_names], allow_outside=True)


def _solve(params: Params, row: dict) -> dict:
    """The inputs (those named in ``inverse.solve``) that reproduce ``inverse.match`` exactly."""
    spec = row["inverse"]
    solve, match = list(spec["solve"]), list(spec["match"])
    base = dict(row["inputs"])
    targets = np.array([float(row["values"][q]) for q in match])
    scales = np.array([max(abs(base[n]), 1e-3) for n in solve])

    def residual(z):
        inputs = {**base, **{n: z[i] * scales[i] for i, n in enumerate(solve)}}
        s = _state(params, inputs)
        return np.array([QUANTITIES[q][1](s) for q in match]) - targets

    sol = least_squares(residual, np.array([base[n] for n in solve]) / scales, xtol=1e-14,
                        ftol=1e-14, gtol=1e-14)
    return {**base, **{n: float(sol.x[i] * scales[i]) for i, n in enumerate(solve)}}


def _checks(params: Params, row: dict, reading: str, inputs: dict, values: dict) -> list[Check]:
    s = _state(params, inputs)
    out = []
    inconsistent = set(row.get("inconsistent", []))
    for quantity, published in values.items():
        if quantity not in QUANTITIES:
            raise ParameterError(params.source, f"published.{row['case']}.{quantity}",
                                 f"unknown quantity (known: {sorted(QUANTITIES)})")
        computed = QUANTITIES[quantity][1](s)
        tol = _tolerance(row, quantity, float(published))
        diff = computed - float(published)
        verdict = "inconsistent in the source" if quantity in inconsistent else (
            "ok" if abs(diff) <= tol else "outside")
        out.append(Check(params.name, row["case"], quantity, reading, dict(inputs),
                         float(published), computed, diff, tol, verdict))
    return out


def validate(params: Params) -> list[Check]:
    """Every published number of the vehicle, under every reading its file gives.

    Parameters
    ----------
    params : Params
        A vehicle with ``[[published]]`` rows (:attr:`Params.published`).
    """
    checks = []
    for row in params.published:
        for key in ("case", "inputs", "values"):
            if key not in row:
                raise ParameterError(params.source, f"published.{key}", "missing")
        with _reading(params, row, "inputs"):
            checks += _checks(params, row, "inputs as printed", row["inputs"], row["values"])
        if "exact" in row:
            exact_values = {"speed": row["values"]["speed"], **row.get("exact_values", {})}
            with _reading(params, row, "exact"):
                checks += _checks(params, row, "the source's exact equilibrium", row["exact"],
                                  exact_values)
        if "inverse" in row:
            with _reading(params, row, "inverse"):
                solved = _solve(params, row)
                names = ", ".join(row["inverse"]["match"])
                checks += _checks(params, row, f"inputs solved to match {names}", solved,
                                  row["values"])
    return checks


@contextmanager
def _reading(params: Params, row: dict, key: str) -> Iterator[None]:
    """A row's reading whose inputs have no steady state (or are not inputs) is an error of the
    vehicle file, named by the row's case and the reading's key."""
    try:
        yield
    except ParameterError:
        raise
    except GliderError as e:
        raise ParameterError(params.source, f"published.{row['case']}.{key}", str(e)) from e


def _fmt(value: float) -> str:
    if not math.isfinite(value):
        return "-"
    return f"{value:.4g}" if abs(value) >= 1e-3 or value == 0 else f"{value:.3e}"


def _inputs(inputs: dict) -> str:
    return ", ".join(f"{k} {v:.5g}" for k, v in inputs.items())


def table(checks: list[Check]) -> str:
    """Markdown: vehicle, case, reading (inputs), quantity, published, computed, difference,
    tolerance, verdict.

    Parameters
    ----------
    checks : list of Check
        From :func:`validate`.
    """
    lines = ["| vehicle | case | reading (inputs) | quantity | published | computed | difference "
             "| tolerance | verdict |", "|---|---|---|---|---:|---:|---:|---:|---|"]
    for c in checks:
        lines.append(f"| {c.vehicle} | {c.case} | {c.reading} ({_inputs(c.inputs)}) "
                     f"| {QUANTITIES[c.quantity][0]} | {_fmt(c.published)} | {_fmt(c.computed)} "
                     f"| {c.difference:+.3g} | {_fmt(c.tolerance)} | {c.verdict} |")
    return "\n".join(lines)


MARK = {"ok": "", "outside": " **x**", "inconsistent in the source": " (!)"}


def compact_table(checks: list[Check]) -> str:
    """Markdown, one row per vehicle, case and reading: each published quantity as
    ``published / computed``, marked **x** when outside its tolerance and (!) where the source
    contradicts itself; the last column says whether the reading reproduces the row.

    Parameters
    ----------
    checks : list of Check
        From :func:`validate`.
    """
    order = [q for q in QUANTITIES if any(c.quantity == q for c in checks)]
    head = "| vehicle | case | reading (inputs) | " + " | ".join(QUANTITIES[q][0] for q in order)
    lines = [head + " | reproduced |", "|---|---|---|" + "---:|" * len(order) + "---|"]
    rows: dict[tuple, dict] = {}
    for c in checks:
        rows.setdefault((c.vehicle, c.case, c.reading, _inputs(c.inputs)), {})[c.quantity] = c
    for (vehicle, case, reading, inputs), cells in rows.items():
        text = [f"{_fmt(cells[q].published)} / {_fmt(cells[q].computed)}{MARK[cells[q].verdict]}"
                if q in cells else "" for q in order]
        verdicts = {c.verdict for c in cells.values()}
        done = "yes" if verdicts <= {"ok", "inconsistent in the source"} else "no"
        lines.append(f"| {vehicle} | {case} | {reading} ({inputs}) | " + " | ".join(text)
                     + f" | {done} |")
    return "\n".join(lines)


def notes(params: Params) -> list[str]:
    """The ``note`` of each published row (what the source's ambiguity is).

    Parameters
    ----------
    params : Params
        The vehicle.
    """
    return [f"{params.name}, {row['case']}: {row['note']}" for row in params.published
            if "note" in row]
