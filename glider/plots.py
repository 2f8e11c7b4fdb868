"""Figures: the paper's 9-panel figure (Figs. 4-6), the observer's error, a sweep's distribution.

Every function returns a :class:`matplotlib.figure.Figure` built without pyplot, so importing
glider never selects a Matplotlib backend and figures can be made from any thread;
:func:`save_figure` writes one atomically.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from ._io import atomic_path


def save_figure(fig: Figure, path: Path | str, dpi: int = 90) -> Path:
    """Write ``fig`` to ``path`` (format from the suffix) through a temporary file and a rename.

    Parameters
    ----------
    fig : Figure
        The figure.
    path : str or Path
        Target file (``.png``, ``.pdf``, ...).
    dpi : int
        Resolution for raster formats.
    """
    path = Path(path)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi, format=path.suffix.lstrip(".") or "png")
    return path


def scenario_figure(results: Sequence, title: str = "") -> Figure:
    """The 9-panel figure of one scenario: reference against each run.

    Panels: (a) 3D trajectories (z down); (b)-(e) x_e, y_e, z_e, theta_e; (f) pitch vs glide angle
    theta - alpha of the first backstepping run; (g)-(i) rp1, m0, delta.

    Parameters
    ----------
    results : sequence of SimulationResult
        Runs of the same scenario (the first one's reference is drawn).
    title : str
        Figure title (default: the scenario's name).
    """
    fig = Figure(figsize=(15, 11), constrained_layout=True)
    grid = fig.add_gridspec(3, 4)
    ax3d = fig.add_subplot(grid[0:2, 0:2], projection="3d")
    ref = results[0].reference
    ax3d.plot(ref.pose[:, 0], ref.pose[:, 1], ref.pose[:, 2], "k--", lw=1.5, label="reference")
    for r in results:
        ax3d.plot(r.x[:, 0], r.x[:, 1], r.x[:, 2], lw=1, **r.style)
    ax3d.set_xlabel("x (m)")
    ax3d.set_ylabel("y (m)")
    ax3d.set_zlabel("z (m, down)")
    ax3d.invert_zaxis()
    ax3d.set_title("(a) trajectories")
    ax3d.legend(loc="upper left", fontsize=9)

    panels = [
        (grid[0, 2], "(b) x_e = x - x_d", "x_e (m)", lambda r: r.position_error[:, 0]),
        (grid[0, 3], "(c) y_e = y - y_d", "y_e (m)", lambda r: r.position_error[:, 1]),
        (grid[1, 2], "(d) z_e = z - z_d", "z_e (m)", lambda r: r.position_error[:, 2]),
        (grid[1, 3], "(e) theta_e = theta - theta_d", "theta_e (deg)",
         lambda r: np.degrees(r.position_error[:, 3])),
        (grid[2, 1], "(g) movable mass rp1", "rp1 (mm)", lambda r: 1e3 * r.signal("u", "rp1")),
        (grid[2, 2], "(h) net buoyancy m0", "m0 (kg)", lambda r: r.signal("u", "m0")),
        _steering_panel(grid[2, 3], results[0].input_names),
    ]
    for cell, name, ylabel, series in panels:
        ax = fig.add_subplot(cell)
        for r in results:
            ax.plot(r.t, series(r), lw=0.9, **r.style)
        ax.set_title(name, fontsize=10)
        ax.set_xlabel("t (s)")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    ax = fig.add_subplot(grid[2, 0])
    bc = next((r for r in results if r.loop is not None and r.loop.controller == "bc"), results[0])
    alpha = np.arctan2(bc.signal("x", "v3"), bc.signal("x", "v1"))
    theta = bc.signal("x", "theta")
    ax.plot(bc.t, np.degrees(theta), color="tab:blue", lw=1, label="pitch theta")
    ax.plot(bc.t, np.degrees(theta - alpha), color="tab:purple", lw=1, ls="--",
            label="glide angle theta - alpha")
    ax.set_title(f"(f) pitch vs glide angle, {bc.style['label']}", fontsize=10)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("angle (deg)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.suptitle(title or f"Scenario: {results[0].scenario}", fontsize=14)
    return fig


def _steering_panel(cell, inputs: tuple[str, ...]):
    """Panel (i): the steering input (the tail angle delta or the roll angle gamma), or for a
    vehicle without one, the depth of the robot (its reference is dashed in panel (a))."""
    if "delta" in inputs:
        return (cell, "(i) tail angle delta", "delta (deg)",
                lambda r: np.degrees(r.signal("u", "delta")))
    if "gamma" in inputs:
        return (cell, "(i) roll angle gamma", "gamma (deg)",
                lambda r: np.degrees(r.signal("u", "gamma")))
    return (cell, "(i) depth z (no steering input)", "z (m, down)", lambda r: r.signal("x", "z"))


def running_rms(a: np.ndarray, window: int) -> np.ndarray:
    """Centred running RMS of ``a`` over ``window`` samples (shortened for short series).

    Parameters
    ----------
    a : ndarray
        The series.
    window : int
        Samples.
    """
    window = max(1, min(window, a.size))
    kernel = np.ones(window) / window
    return np.sqrt(np.convolve(a**2, kernel, mode="same")) if a.size else a


def observer_figure(results: Sequence) -> Figure:
    """Velocity estimation error of the observer runs of one scenario.

    Left: the relative error |v_hat - v| / |v| as a 2 s running RMS (log scale), per run. Right:
    the components of the first run over the first 30 s (convergence from the initial error).

    Parameters
    ----------
    results : sequence of SimulationResult
        Observer-feedback runs of one scenario.
    """
    fig = Figure(figsize=(13, 4.5), constrained_layout=True)
    axes = fig.subplots(1, 2)
    for r in results:
        if r.t.size < 2:
            continue
        dt = float(r.t[1] - r.t[0])
        with np.errstate(all="ignore"):  # a diverged run's last samples may overflow
            speed = np.maximum(np.linalg.norm(r.x[:, 6:9], axis=1), 1e-12)
            rel = np.linalg.norm(r.velocity_error, axis=1) / speed
        axes[0].semilogy(r.t, running_rms(rel, max(1, round(2.0 / dt))), lw=1.2, **r.style)
    axes[0].axhline(0.05, color="k", ls=":", lw=1, label="5 % of speed")
    axes[0].set_xlabel("t (s)")
    axes[0].set_ylabel("|v_hat - v| / |v|, 2 s running RMS (-)")
    axes[0].set_title("relative velocity estimation error")
    axes[0].grid(alpha=0.3, which="both")
    axes[0].legend(fontsize=8)
    first = results[0]
    early = first.t <= 30.0
    for i, name in enumerate(("v1", "v2", "v3")):
        axes[1].plot(first.t[early], 100 * first.velocity_error[early, i], lw=0.8, alpha=0.8,
                     label=f"{name}_hat - {name}")
    axes[1].set_xlabel("t (s)")
    axes[1].set_ylabel("error (cm/s)")
    axes[1].set_title(f"components, first 30 s, {first.style['label']}")
    axes[1].grid(alpha=0.3)
    axes[1].legend(fontsize=8)
    fig.suptitle(f"Scenario '{first.scenario}': sliding mode velocity observer from a 50 % initial "
                 "error, with sensor noise")
    return fig


def sweep_figure(result) -> Figure:
    """Distribution of the final planar error per loop over a sweep (log-spaced bins).

    Parameters
    ----------
    result : SweepResult
        A finished sweep.
    """
    fig = Figure(figsize=(8, 4.5), constrained_layout=True)
    ax = fig.subplots()
    finals = {loop: v[np.isfinite(v)] for loop, v in result.final_planar_error.items()}
    values = np.concatenate([v for v in finals.values() if v.size] or [np.array([1e-3, 1.0])])
    bins = np.logspace(np.log10(max(values.min(), 1e-4)), np.log10(max(values.max(), 1e-4) * 1.01), 40)
    for loop, v in finals.items():
        style = loop.style
        ax.hist(np.maximum(v, bins[0]), bins=bins, histtype="step", lw=1.5, color=style["color"],
                label=f"{style['label']} (median {np.median(v):.3f} m)" if v.size else style["label"])
    ax.set_xscale("log")
    ax.set_xlabel("final planar error rho_e at the end of the run (m)")
    ax.set_ylabel("runs")
    spec = result.spec
    ax.set_title(f"{spec.runs} perturbed '{spec.scenario}' runs per loop")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=9)
    return fig


def field_figure(rows: Sequence[dict]) -> Figure:
    """Planar and depth RMS after the transient per scenario, condition and controller (log).

    Parameters
    ----------
    rows : sequence of dict
        The field table's rows (``scenario``, ``condition``, ``controller``, metrics).
    """
    from .loops import LoopSpec

    scenarios = list(dict.fromkeys(r["scenario"] for r in rows))
    conditions = list(dict.fromkeys(r["condition"] for r in rows))
    bases = list(dict.fromkeys(r["controller"].split("+")[0] for r in rows))
    fig = Figure(figsize=(15, 7.5), constrained_layout=True)
    axes = fig.subplots(2, len(scenarios), squeeze=False)
    width = 0.8 / len(bases)
    for col, scenario in enumerate(scenarios):
        for row_i, (key, scale, label) in enumerate((("rms_after_rho_e", 1.0, "planar RMS t>150 s (m)"),
                                                     ("rms_after_z_e", 100.0, "z_e RMS t>150 s (cm)"))):
            ax = axes[row_i, col]
            for j, base in enumerate(bases):
                style = LoopSpec.from_label(base).style
                values = []
                for condition in conditions:
                    match = [r for r in rows if r["scenario"] == scenario and r["condition"] == condition
                             and r["controller"].split("+")[0] == base]
                    values.append(max(scale * match[0][key], 1e-4) if match and
                                  np.isfinite(match[0][key]) else np.nan)
                ax.bar(np.arange(len(conditions)) + (j - (len(bases) - 1) / 2) * width, values,
                       width, color=style["color"], label=style["label"])
            ax.set_yscale("log")
            ax.set_xticks(np.arange(len(conditions)), conditions, fontsize=9)
            ax.set_ylabel(label)
            ax.set_title(f"{scenario}: {label.split(' (')[0]}", fontsize=10)
            ax.grid(alpha=0.3, axis="y", which="both")
    handles, labels = axes[0, 0].get_legend_handles_labels()    # outside: it had hidden bars
    fig.legend(handles, labels, loc="outside lower center", ncol=len(bases), fontsize=9)
    fig.suptitle("The paper's experiment in the field: still water vs a 5 cm/s cross current, "
                 "actuator dynamics (5 g/s, 1 mm/s, 2 rad/s), and both with the observer\n"
                 "(log scale; a value below 1e-4 is drawn at 1e-4)", fontsize=12)
    return fig


def mission_figure(result) -> Figure:
    """A mission at a glance: the map, depth against time, the position estimate's error and the
    energy.

    (a) Map (east right, north up; m from the frame's origin): the waypoints with their capture
    circles, the true track and the navigation estimate (dead-reckoned underwater), the GPS
    fixes, the surfacings, and per segment the depth-averaged current reported (red) and the true
    time-mean current (black) as arrows. (b) Depth against time with the yo band, the surface
    waits and the fixes. (c) The estimate's horizontal error against time, with 5 % of the
    distance travelled underwater. (d) The energy used so far by consumer.

    Parameters
    ----------
    result : MissionResult
        A flown mission.
    """
    m = result.mission
    fig = Figure(figsize=(16, 10), constrained_layout=True)
    grid = fig.add_gridspec(3, 2, width_ratios=(1.15, 1))
    ax = fig.add_subplot(grid[:, 0])
    t_min = result.t / 60
    true_n, true_e = result["x.x"], result["x.y"]
    est_n, est_e = result["nav.x_nav"], result["nav.y_nav"]
    for k, (north, east) in enumerate(m.waypoints):
        ax.add_patch(_circle((east, north), m.capture_radius))
        ax.annotate(f"WP{k + 1}", (east, north), xytext=(6, 6), textcoords="offset points",
                    fontsize=11, weight="bold", color="tab:green")
    wp = np.array(m.waypoints)
    ax.plot(wp[:, 1], wp[:, 0], "+", color="tab:green", ms=12, mew=2, label="waypoints (capture circles)")
    ax.plot(true_e, true_n, "-", color="k", lw=1.2, label="true track")
    ax.plot(est_e, est_n, "--", color="tab:blue", lw=1.2, label="estimate (dead-reckoned underwater)")
    fixes = result.fixes
    ax.plot(fixes["east"], fixes["north"], ".", color="tab:orange", ms=4, label="GPS fixes")
    segs = result.segments
    surf_e = [np.interp(s["surface"], result.t, true_e) for s in segs]
    surf_n = [np.interp(s["surface"], result.t, true_n) for s in segs]
    ax.plot(surf_e, surf_n, "^", color="tab:purple", ms=9, label="surfacings")
    ax.plot([m.start[1]], [m.start[0]], "s", color="k", ms=8, label="deployment")
    span = max(np.ptp(true_e), np.ptp(true_n), 1.0)
    scale = 0.15 * span / 0.1            # an arrow of 10 cm/s is 15 % of the map
    tips = []
    for s in segs:
        for (north, east), color in (((s["dac_north"], s["dac_east"]), "tab:red"),
                                     ((s["true_north"], s["true_east"]), "k")):
            tips.append((s["east_uv"] + scale * east, s["north_uv"] + scale * north))
            ax.annotate("", xy=tips[-1], xytext=(s["east_uv"], s["north_uv"]),
                        annotation_clip=False,  # a tip past the map's edge had hidden the whole arrow
                        arrowprops={"arrowstyle": "->", "color": color, "lw": 2 if color == "k" else 1.5,
                                    "alpha": 0.6 if color == "k" else 1.0})
        ax.annotate(str(s["segment"]), (s["east_uv"], s["north_uv"]), xytext=(-12, -12),
                    textcoords="offset points", fontsize=9, color="tab:red")
    if tips:                             # the map holds every arrow's tip
        ax.update_datalim(tips)
        ax.autoscale_view()
    x0, y0 = min(true_e.min(), wp[:, 1].min()), max(true_n.max(), wp[:, 0].max())
    ax.annotate("", xy=(x0 + scale * 0.1, y0 + 0.08 * span), xytext=(x0, y0 + 0.08 * span),
                arrowprops={"arrowstyle": "->", "color": "0.3", "lw": 1.5})
    ax.text(x0, y0 + 0.095 * span, "current: 10 cm/s", fontsize=9, color="0.3")
    ax.plot([], [], color="tab:red", label="DAC reported per segment (numbered)")
    ax.plot([], [], color="k", alpha=0.6, lw=2, label="true time-mean current per segment")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_title(f"(a) map: {m.name}, {result.status}, {result.duration / 3600:.2f} h", fontsize=11)
    ax.grid(alpha=0.3)
    ax.legend(loc="center", fontsize=8, framealpha=0.9)

    surface = result["mission.phase"] == 3
    ax = fig.add_subplot(grid[0, 1])
    ax.plot(t_min, result["x.z"], color="k", lw=0.8, label="depth (true)")
    ax.axhspan(m.min_depth, m.max_depth, color="tab:blue", alpha=0.08, label="yo band")
    ax.axhline(m.abort_depth, color="tab:red", ls=":", lw=1, label="abort depth")
    _shade(ax, t_min, surface, "at the surface")
    ax.plot(fixes["t"] / 60, np.zeros_like(fixes["t"]), "|", color="tab:orange", ms=8, label="GPS fixes")
    ax.set_ylim(m.abort_depth + 1, -1)
    ax.set_xlabel("t (min)")
    ax.set_ylabel("depth (m)")
    ax.set_title("(b) depth against time", fontsize=11)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8, ncol=5)

    ax = fig.add_subplot(grid[1, 1])
    error = np.hypot(true_n - est_n, true_e - est_e)
    ax.semilogy(t_min, np.maximum(error, 1e-3), color="tab:blue", lw=1, label="|true - estimate|")
    bound = 0.05 * result["mission.distance"]
    ax.semilogy(t_min, np.where(surface, np.nan, np.maximum(bound, 1e-3)), color="tab:red", lw=1,
                ls="--", label="5 % of the distance underwater")
    ax.semilogy([s["surface"] / 60 for s in segs], [max(s["error"], 1e-3) for s in segs], "v",
                color="tab:purple", ms=8, label="just before the first fix")
    _shade(ax, t_min, surface, None)
    ax.set_xlabel("t (min)")
    ax.set_ylabel("position error (m)")
    ax.set_title("(c) the navigation estimate's error", fontsize=11)
    ax.grid(alpha=0.3, which="both")
    ax.legend(loc="lower right", fontsize=8, ncol=3)

    ax = fig.add_subplot(grid[2, 1])
    parts = [("pump", "buoyancy pump"), ("mass", "movable mass"), ("tail", "tail"),
             ("hotel", "hotel and surface")]
    ax.stackplot(t_min, *[result[f"mission.energy_{k}"] / 1000 for k, _ in parts],
                 labels=[label for _, label in parts], alpha=0.8)
    _shade(ax, t_min, surface, None)
    ax.set_xlabel("t (min)")
    ax.set_ylabel("energy used (kJ)")
    ax.set_title(f"(d) energy: {result.energy['total'] / 1000:.1f} kJ "
                 "(stand-in coefficients, vehicle file [energy])", fontsize=11)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    return fig


def _circle(center, radius):
    from matplotlib.patches import Circle

    return Circle(center, radius, fill=False, color="tab:green", ls="--", lw=1)


def _shade(ax, t, mask, label) -> None:
    """Shade the spans of ``t`` where ``mask`` holds."""
    edges = np.flatnonzero(np.diff(np.r_[0, mask.astype(int), 0]))
    for k, (a, b) in enumerate(zip(edges[::2], edges[1::2], strict=True)):
        ax.axvspan(t[a], t[min(b, t.size - 1)], color="tab:orange", alpha=0.15,
                   label=label if k == 0 else None, lw=0)
