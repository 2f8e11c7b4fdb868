"""The paper's 9-panel figure (Figs. 4-6) for one scenario: reference vs the controllers."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

STYLE = {
    "bc-simplified": {"color": "tab:blue", "label": "bc (paper's law)"},
    "bc-exact": {"color": "tab:green", "label": "bc (exact law)"},
    "pid-paper": {"color": "tab:red", "label": "PID (paper gains)"},
    "pid-retuned": {"color": "tab:orange", "label": "PID (retuned)"},
}


def _style(label: str) -> dict:
    base, _, obs = label.partition("+")
    style = dict(STYLE.get(base, {"color": None, "label": base}))
    if obs:
        style["label"] += " + observer"
    return style


def scenario_figure(results: Sequence, path: Path | str, title: str = "") -> Path:
    """Write the 9-panel figure of one scenario to ``path`` (PNG; PDF if the suffix says so).

    Panels: (a) 3D trajectories (z down); (b)-(e) x_e, y_e, z_e, theta_e; (f) pitch vs glide angle
    theta - alpha of the first backstepping run; (g)-(i) rp1, m0, delta.
    """
    fig = plt.figure(figsize=(15, 11), constrained_layout=True)
    grid = fig.add_gridspec(3, 4)
    ax3d = fig.add_subplot(grid[0:2, 0:2], projection="3d")
    ref = results[0].reference
    ax3d.plot(ref.pose[:, 0], ref.pose[:, 1], ref.pose[:, 2], "k--", lw=1.5, label="reference")
    for r in results:
        s = _style(r.controller)
        ax3d.plot(r.x[:, 0], r.x[:, 1], r.x[:, 2], color=s["color"], lw=1, label=s["label"])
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
        (grid[2, 1], "(g) movable mass rp1", "rp1 (mm)", lambda r: 1e3 * r.u[:, 1]),
        (grid[2, 2], "(h) net buoyancy m0", "m0 (kg)", lambda r: r.u[:, 0]),
        (grid[2, 3], "(i) tail angle delta", "delta (deg)", lambda r: np.degrees(r.u[:, 2])),
    ]
    for cell, name, ylabel, series in panels:
        ax = fig.add_subplot(cell)
        for r in results:
            s = _style(r.controller)
            ax.plot(r.t, series(r), color=s["color"], lw=0.9, label=s["label"])
        ax.set_title(name, fontsize=10)
        ax.set_xlabel("t (s)")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    ax = fig.add_subplot(grid[2, 0])
    bc = next((r for r in results if r.controller.startswith("bc")), results[0])
    alpha = np.arctan2(bc.x[:, 8], bc.x[:, 6])
    ax.plot(bc.t, np.degrees(bc.x[:, 4]), color="tab:blue", lw=1, label="pitch theta")
    ax.plot(bc.t, np.degrees(bc.x[:, 4] - alpha), color="tab:purple", lw=1, ls="--",
            label="glide angle theta - alpha")
    ax.set_title(f"(f) pitch vs glide angle, {_style(bc.controller)['label']}", fontsize=10)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("angle (deg)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.suptitle(title or f"Scenario: {results[0].scenario}", fontsize=14)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def _running_rms(a: np.ndarray, window: int) -> np.ndarray:
    kernel = np.ones(window) / window
    return np.sqrt(np.convolve(a**2, kernel, mode="same"))


def observer_figure(results: Sequence, path: Path | str) -> Path:
    """Velocity estimation error of the observer runs of one scenario.

    Left: the relative error |v_hat - v| / |v| as a 2 s running RMS (log scale), per run. Right:
    the components of the first run over the first 30 s (convergence from the initial error).
    """
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.5), constrained_layout=True)
    for r in results:
        s = _style(r.controller)
        dt = float(r.t[1] - r.t[0])
        rel = np.linalg.norm(r.velocity_error, axis=1) / np.linalg.norm(r.x[:, 6:9], axis=1)
        axes[0].semilogy(r.t, _running_rms(rel, max(1, round(2.0 / dt))), color=s["color"], lw=1.2,
                         label=s["label"])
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
    axes[1].set_title(f"components, first 30 s, {_style(first.controller)['label']}")
    axes[1].grid(alpha=0.3)
    axes[1].legend(fontsize=8)
    fig.suptitle(f"Scenario '{first.scenario}': sliding mode velocity observer from a 50 % initial "
                 "error, with sensor noise")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def sweep_figure(result, path: Path) -> Path:
    """Distribution of the final planar error per controller over a sweep (log-spaced bins)."""
    fig, ax = plt.subplots(figsize=(8, 4.5), constrained_layout=True)
    finals = {k: v[np.isfinite(v)] for k, v in result.final_planar_error.items()}
    values = np.concatenate([v for v in finals.values() if v.size] or [np.array([1e-3, 1.0])])
    bins = np.logspace(np.log10(max(values.min(), 1e-4)), np.log10(values.max() * 1.01), 40)
    for name, v in finals.items():
        s = _style(name)
        ax.hist(np.maximum(v, bins[0]), bins=bins, histtype="step", lw=1.5, color=s["color"],
                label=f"{s['label']} (median {np.median(v):.3f} m)" if v.size else s["label"])
    ax.set_xscale("log")
    ax.set_xlabel("final planar error rho_e at the end of the run (m)")
    ax.set_ylabel("runs")
    spec = result.spec
    ax.set_title(f"{spec.runs} perturbed '{spec.scenario}' runs per controller "
                 f"({spec.feedback} feedback)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=9)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path
