"""Summaries and figures of a stored campaign, without rerunning it (``glider report STORE``).

- :func:`percentiles`, :func:`percentile_table`: per metric and loop, the stored runs, the
  diverged ones and the 5th ... 99th percentiles and maximum;
- :func:`cdf_figure`: the empirical CDF of each metric per loop;
- :func:`sensitivity`, :func:`sensitivity_table`, :func:`sensitivity_figure`: which perturbed
  input explains each metric: Spearman's rank correlation (a monotone effect and its sign) and a
  first-order variance-based (Sobol) index from the same random sample, by the rank estimator
  of Gamboa, Klein & Lagnoux (2022): sort the runs by the input, then
  ``S = (mean(Y_j Y_next(j)) - mean(Y)^2) / var(Y)`` (about the share of the metric's variance
  that the input alone explains, non-monotone effects included; noise of order 1/sqrt(runs);
  undefined, "-", for an input that no run varies).

Every function reads the metrics the store holds (one variable per key of
:func:`glider.batch.case_metrics`), so a new metric is reported without changes here.
"""

from __future__ import annotations

import math
import textwrap
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from ._io import json_text, write_text
from .errors import ArgumentError
from .loops import LoopSpec
from .plots import save_figure
from .store import ATTRIBUTE, done_cases

PERCENTILES = (5, 25, 50, 75, 90, 99)
FLAG = "diverged"
"""The metric counted, not distributed."""


def _record(data) -> dict:
    return data.attrs[ATTRIBUTE]


def metric_names(data) -> list[str]:
    """The distributed metrics of a store (every :func:`~glider.batch.case_metrics` key but the
    divergence flag).

    Parameters
    ----------
    data : xarray.Dataset
        From :func:`glider.store.open_store`.
    """
    return [k for k in _record(data)["metrics"] if k != FLAG]


def _values(data, key: str, loop: int, done: np.ndarray) -> np.ndarray:
    return np.asarray(data[key].values[:, loop])[done]  # the whole variable: read once, cached


def _label(data, key: str) -> str:
    attrs = data[key].attrs
    unit = attrs.get("units", "")
    return f"{attrs.get('long_name', key)}" + (f" ({unit})" if unit else "")


def _style(label: str) -> dict:
    try:
        style = LoopSpec.from_label(label).style
    except ValueError:
        return {"color": None, "label": label, "linestyle": "-"}
    return {"color": style["color"], "label": f"{style['label']} [{label}]",
            "linestyle": style.get("linestyle", "-")}


def case_mask(data, mask: object, name: str) -> np.ndarray:
    """``mask`` as one bool per case of the store ``data``, or :class:`ArgumentError` naming
    ``name``: indices, numbers and text are refused (cast to bool, case indices had dropped case 0
    and ``"yes"`` had counted every case).

    Parameters
    ----------
    data : xarray.Dataset
        From :func:`glider.store.open_store`.
    mask : array_like of bool
        One value per case.
    name : str
        The argument's name.
    """
    array = np.asarray(mask)
    runs = int(data.sizes["case"])
    if array.dtype != bool or array.shape != (runs,):
        raise ArgumentError(f"{name} must be one bool per case ({runs}), got "
                            f"{array.dtype.name} of shape {array.shape}")
    return array


def percentiles(data, cases: np.ndarray | None = None) -> list[dict]:
    """Per metric and loop: stored runs, diverged runs, percentiles and max of the others.

    Parameters
    ----------
    data : xarray.Dataset
        From :func:`glider.store.open_store` (partial stores: the stored cases only).
    cases : ndarray of bool or None
        Only these cases (e.g. the feasible ones, :func:`glider.feasibility.campaign_feasibility`).
    """
    done = done_cases(data) if cases is None else done_cases(data) & case_mask(data, cases, "cases")
    rows = []
    for key in metric_names(data):
        for j, label in enumerate(data["loop"].values.tolist()):
            values = _values(data, key, j, done)
            finite = values[np.isfinite(values)]
            flags = _values(data, FLAG, j, done) if FLAG in data else np.zeros(values.size)
            row = {"metric": key, "loop": label, "runs": int(values.size),
                   "diverged": int(np.nansum(flags)), "finite": int(finite.size)}
            for p in PERCENTILES:
                row[f"p{p}"] = float(np.percentile(finite, p)) if finite.size else math.nan
            row["max"] = float(finite.max()) if finite.size else math.nan
            rows.append(row)
    return rows


def _fmt(value: float) -> str:
    return "-" if not math.isfinite(value) else f"{value:.4g}"


def percentile_table(data, cases: np.ndarray | None = None, rows: list[dict] | None = None) -> str:
    """Markdown: one table per metric, a row per loop.

    Parameters
    ----------
    data : xarray.Dataset
        From :func:`glider.store.open_store`.
    cases : ndarray of bool or None
        Only these cases.
    rows : list of dict, optional
        :func:`percentiles` of ``data`` over ``cases``, when already computed.
    """
    rows = percentiles(data, cases) if rows is None else rows
    out = []
    for key in metric_names(data):
        out += [f"**{_label(data, key)}**", "",
                "| loop | runs | diverged | " + " | ".join(f"p{p}" for p in PERCENTILES) + " | max |",
                "|---|---:|---:|" + "---:|" * (len(PERCENTILES) + 1)]
        for r in (r for r in rows if r["metric"] == key):
            out.append(f"| {r['loop']} | {r['runs']} | {r['diverged']} | "
                       + " | ".join(_fmt(r[f"p{p}"]) for p in PERCENTILES) + f" | {_fmt(r['max'])} |")
        out.append("")
    return "\n".join(out).rstrip() + "\n"


def _ranks(a: np.ndarray) -> np.ndarray:
    from scipy.stats import rankdata

    return rankdata(a)


def first_order_index(x: np.ndarray, y: np.ndarray) -> float:
    """Rank estimator of the first-order Sobol index of ``y`` on ``x`` (Gamboa et al. 2022).

    Parameters
    ----------
    x, y : ndarray
        The input's and the metric's values over the same runs (finite).

    Returns nan where the index is undefined: fewer than three runs, a constant metric, or a
    constant input (which explains nothing; the estimator would otherwise return the sample's
    serial correlation in run order, noise of order 1/sqrt(runs)). Runs with equal inputs stay in
    run order (a stable sort), so that their neighbours' pairs estimate ``E[E[Y|X]^2]`` within
    the tie.
    """
    if y.size < 3 or np.var(y) == 0 or np.ptp(x) == 0:
        return math.nan
    ordered = y[np.argsort(x, kind="stable")]
    return float((np.mean(ordered[:-1] * ordered[1:]) - np.mean(y) ** 2) / np.var(y))


def sensitivity(data) -> list[dict]:
    """Per metric, loop and perturbed input: Spearman's rank correlation and the first-order index.

    Parameters
    ----------
    data : xarray.Dataset
        From :func:`glider.store.open_store`. Runs where the metric is not finite (diverged) are
        left out.
    """
    if "inputs" not in data:
        return []
    done = done_cases(data)
    inputs = np.asarray(data["inputs"].values)[done]
    names = data["input"].values.tolist()
    rows = []
    for key in metric_names(data):
        for j, label in enumerate(data["loop"].values.tolist()):
            y = _values(data, key, j, done)
            keep = np.isfinite(y)
            y = y[keep]
            ry = _ranks(y) if y.size else y
            for i, name in enumerate(names):
                x = inputs[keep, i]
                rho = math.nan
                if y.size > 2 and np.ptp(x) > 0 and np.ptp(y) > 0:
                    rho = float(np.corrcoef(_ranks(x), ry)[0, 1])
                rows.append({"metric": key, "loop": label, "input": name, "spearman": rho,
                             "first_order": first_order_index(x, y), "runs": int(y.size)})
    return rows


def _ordered_inputs(rows: list[dict], key: str) -> list[str]:
    strength = {}
    for r in rows:
        if r["metric"] == key and math.isfinite(r["spearman"]):
            strength[r["input"]] = max(strength.get(r["input"], 0.0), abs(r["spearman"]))
    names = list(dict.fromkeys(r["input"] for r in rows if r["metric"] == key))
    return sorted(names, key=lambda n: -strength.get(n, 0.0))


def sensitivity_table(data, rows: list[dict] | None = None) -> str:
    """Markdown: per metric, a row per input (strongest first), ``rho / S1`` per loop.

    Parameters
    ----------
    data : xarray.Dataset
        From :func:`glider.store.open_store`.
    rows : list of dict, optional
        :func:`sensitivity` of it (computed if not given).
    """
    rows = sensitivity(data) if rows is None else rows
    if not rows:
        return "No perturbed inputs: nothing to correlate.\n"
    loops = data["loop"].values.tolist()
    out = []
    for key in metric_names(data):
        out += [f"**{_label(data, key)}**: Spearman rho / first-order index S1", "",
                "| input | " + " | ".join(loops) + " |", "|---|" + "---:|" * len(loops)]
        by = {(r["input"], r["loop"]): r for r in rows if r["metric"] == key}
        for name in _ordered_inputs(rows, key):
            cells = [f"{_fmt(by[name, lp]['spearman'])} / {_fmt(by[name, lp]['first_order'])}"
                     for lp in loops]
            out.append(f"| {name} | " + " | ".join(cells) + " |")
        out.append("")
    return "\n".join(out).rstrip() + "\n"


def _title(data) -> str:
    record = _record(data)
    spec = record["spec"]
    done = int(done_cases(data).sum())
    stored = (f"{done} cases" if done == record["runs"]
              else f"PARTIAL STORE: {done} of {record['runs']} cases")
    return f"campaign '{spec['scenario']}', seed {spec['seed']}: {stored} per loop"


def cdf_figure(data, cases: np.ndarray | None = None, what: str = "selected") -> Figure:
    """The empirical CDF of each metric, one panel per metric, a line per loop (log x axis when
    the values span more than two decades), over the runs without a value too (diverged, or a
    metric a run cannot have, such as an RMS after 150 s of a shorter run): they count as above
    every value, so that a line ends below 1 by their share, and the legend counts them (the
    percentile tables leave them out).

    Parameters
    ----------
    data : xarray.Dataset
        From :func:`glider.store.open_store`.
    cases : ndarray of bool or None
        Only these cases (e.g. the feasible ones), said in the title.
    what : str
        What ``cases`` are, for the title (``"feasible"``).
    """
    keys = metric_names(data)
    done = done_cases(data)
    if cases is not None:
        done = done & case_mask(data, cases, "cases")
    cols = min(3, max(1, len(keys)))
    rows = -(-max(1, len(keys)) // cols)
    fig = Figure(figsize=(5.4 * cols, 4.3 * rows), constrained_layout=True)
    axes = np.atleast_1d(fig.subplots(rows, cols)).ravel()
    for ax in axes[len(keys):]:
        ax.set_visible(False)
    for i, (ax, key) in enumerate(zip(axes, keys, strict=False)):
        spans = []
        for j, label in enumerate(data["loop"].values.tolist()):
            values = _values(data, key, j, done)
            finite = np.sort(values[np.isfinite(values)])
            style = _style(label)
            lost = values.size - finite.size
            diverged = (int(np.count_nonzero(_values(data, "diverged", j, done) > 0))
                        if "diverged" in data else 0)
            text = style["label"] + (f", {diverged} diverged" if diverged else "") + (
                f", {lost - diverged} without a value" if lost > diverged else "")
            if finite.size:
                ax.step(finite, np.arange(1, finite.size + 1) / values.size, where="post",
                        color=style["color"], linestyle=style["linestyle"], lw=1.6, label=text)
                spans.append(finite)
        if spans:
            every = np.concatenate(spans)
            positive = every[every > 0]
            if positive.size and positive.max() > 100 * positive.min():
                ax.set_xscale("log")
        for level in (0.5, 0.9):
            ax.axhline(level, color="0.6", lw=0.8, ls=":")
        ax.set_ylim(0, 1.0)
        ax.set_xlabel("\n".join(textwrap.wrap(_label(data, key), 48)))
        ax.set_ylabel("fraction of runs at or below")
        ax.grid(alpha=0.3)
        if spans and i == 0:
            ax.legend(fontsize=8, loc="best")
        elif not spans:
            ax.text(0.5, 0.5, "no run has a value (diverged, or too short)", ha="center",
                    transform=ax.transAxes)
    over = f"; over the {int(done.sum())} {what} cases only" if cases is not None else ""
    fig.suptitle(_title(data) + over + " (dotted: median and 90th percentile)")
    return fig


FIGURE_INPUTS = 12
"""Inputs per metric in the sensitivity figure (the strongest by rank correlation)."""


def sensitivity_figure(data, rows: list[dict] | None = None) -> Figure | None:
    """Which perturbed input explains each metric: per metric (rows of panels), Spearman's rank
    correlation (left) and the first-order index (right) of every input, a bar per loop, inputs
    sorted by their strongest correlation; the tracking errors only (the inputs' total variation,
    ``tv_*``, is in the tables) and at most :data:`FIGURE_INPUTS` inputs per metric, the strongest
    (every input is in :func:`sensitivity_table`). None if nothing was perturbed.

    Parameters
    ----------
    data : xarray.Dataset
        From :func:`glider.store.open_store`.
    rows : list of dict, optional
        :func:`sensitivity` of it (computed if not given).
    """
    rows = sensitivity(data) if rows is None else rows
    if not rows:
        return None
    keys = [k for k in metric_names(data) if not k.startswith("tv_")] or metric_names(data)
    loops = data["loop"].values.tolist()
    n_inputs = min(FIGURE_INPUTS, len({r["input"] for r in rows}))
    fig = Figure(figsize=(13, max(3.0, 0.32 * n_inputs * len(loops) ** 0.5 + 1.2) * len(keys)),
                 constrained_layout=True)
    axes = fig.subplots(len(keys), 2, squeeze=False)
    height = 0.8 / len(loops)
    noise = 2 / math.sqrt(max(1, int(done_cases(data).sum())))
    for row, key in enumerate(keys):
        names = _ordered_inputs(rows, key)[:FIGURE_INPUTS]
        by = {(r["input"], r["loop"]): r for r in rows if r["metric"] == key}
        for col, (stat, xlabel) in enumerate((("spearman", "Spearman rank correlation rho"),
                                              ("first_order", "first-order index S1 (share of variance)"))):
            ax = axes[row, col]
            ax.axvspan(-noise, noise, color="0.88", zorder=0,
                       label=f"noise level (2/sqrt(runs) = {noise:.2f})")
            for j, label in enumerate(loops):
                style = _style(label)
                y = np.arange(len(names)) + (j - (len(loops) - 1) / 2) * height
                ax.barh(y, [by[n, label][stat] for n in names], height=height * 0.95,
                        color=style["color"], label=style["label"])
            ax.set_yticks(np.arange(len(names)), names)
            ax.invert_yaxis()
            ax.axvline(0, color="k", lw=0.8)
            ax.set_xlim(-1, 1) if stat == "spearman" else ax.set_xlim(min(0.0, ax.get_xlim()[0]), 1)
            ax.set_xlabel(xlabel)
            ax.set_title(_label(data, key), fontsize=10)
            ax.grid(alpha=0.3, axis="x")
            if row == 0 and col == 1:  # S1 is mostly small: the right of its panel is free
                ax.legend(fontsize=8, loc="lower right")
    shown = (f"; the {FIGURE_INPUTS} strongest of {len({r['input'] for r in rows})} draws, all in the "
             "tables" if len({r["input"] for r in rows}) > FIGURE_INPUTS else "")
    fig.suptitle(_title(data) + ": which draw explains each metric\n(diverged runs left out"
                 f"{shown}; rho: monotone effect and its sign;\nS1: share of the metric's variance the "
                 "draw alone explains)")
    return fig


def write_report(data, out, prefix: str = "sweep", feasible: np.ndarray | None = None) -> list[Path]:
    """Write ``<prefix>.md`` (percentile and sensitivity tables), ``<prefix>.json`` (the same
    numbers), ``<prefix>_cdf.png`` and ``<prefix>_sensitivity.png`` into an output folder.

    Parameters
    ----------
    data : xarray.Dataset
        From :func:`glider.store.open_store`.
    out : OutputDir
        The (open) output folder.
    prefix : str
        File name prefix.
    feasible : ndarray of bool or None
        Per case, whether the plant can trim to the reference
        (:func:`glider.feasibility.campaign_feasibility`): adds the percentiles over the
        feasible and the infeasible cases apart, and draws the CDFs over the feasible cases (the
        sensitivity, as its table, over all).

    Returns
    -------
    list of Path
        The files written.
    """
    sens = sensitivity(data)
    every = percentiles(data)
    parts = [f"# {_title(data)}", "", "## Percentiles", "", percentile_table(data, rows=every)]
    numbers = {"campaign": _record(data), "percentiles": every}
    if feasible is not None:
        feasible = case_mask(data, feasible, "feasible")
        done = done_cases(data)
        apart = {"feasible": percentiles(data, feasible), "infeasible": percentiles(data, ~feasible)}
        parts += ["## Feasible and infeasible plants", "",
                  f"{int((feasible & done).sum())} of {int(done.sum())} stored cases have a trim within "
                  "the input limits that matches every steady segment of the reference over the "
                  "ground, in the case's current (glider.feasibility); the others are infeasible.", "",
                  "### Over the feasible cases", "", percentile_table(data, rows=apart["feasible"]),
                  "### Over the infeasible cases", "", percentile_table(data, rows=apart["infeasible"])]
        numbers.update(feasible=feasible.tolist(), percentiles_feasible=apart["feasible"],
                       percentiles_infeasible=apart["infeasible"])
    parts += ["## Sensitivity", "", sensitivity_table(data, sens)]
    numbers["sensitivity"] = sens
    text = "\n".join(parts)
    files = [write_text(out.target(f"{prefix}.md"), text),
             write_text(out.target(f"{prefix}.json"), json_text(numbers)),
             save_figure(cdf_figure(data, feasible, "feasible"), out.target(f"{prefix}_cdf.png"))]
    figure = sensitivity_figure(data, sens)
    if figure is not None:
        files.append(save_figure(figure, out.target(f"{prefix}_sensitivity.png")))
    return files
