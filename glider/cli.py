"""Command line: ``glider run`` (the main job), ``glider steady`` (equilibria)."""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Sequence
from pathlib import Path

from .model import steady_state
from .params import load_params

STEADY_CASES = (
    (0.05, 0.005, 0.0), (0.05, 0.005, 0.5), (-0.05, -0.005, 0.0),
    (0.1, 0.007, 0.0), (0.03, 0.003, -0.3), (0.1, 0.007, 1.0),
)


def steady_table(params, cases: Sequence[Sequence[float]]) -> str:
    """A markdown table of steady glides/spirals for the given inputs."""
    head = ("| m0 (kg) | rp1 (mm) | delta (rad) | V (m/s) | alpha (deg) | beta (deg) | theta (deg) "
            "| phi (deg) | turn (rad/s) | radius (m) | glide (deg) | dz/dt (m/s) |")
    lines = [head, "|" + "---|" * 12]
    for u in cases:
        s = steady_state(params, u)
        radius = "straight" if math.isinf(s.radius) else f"{s.radius:.3f}"
        lines.append(
            f"| {u[0]:+.3f} | {u[1] * 1e3:+.1f} | {u[2]:+.2f} | {s.speed:.4f} "
            f"| {math.degrees(s.alpha):+.2f} | {math.degrees(s.beta):+.2f} "
            f"| {math.degrees(s.theta):+.2f} | {math.degrees(s.phi):+.2f} | {s.turn_rate:+.4f} "
            f"| {radius} | {math.degrees(s.glide_angle):+.2f} | {s.descent_rate:+.4f} |")
    return "\n".join(lines)


def _cmd_steady(args: argparse.Namespace) -> int:
    params = load_params(args.params)
    print(steady_table(params, [args.u]))
    return 0


def _cmd_run(args: argparse.Namespace) -> int:
    params = load_params(args.params)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    table = steady_table(params, STEADY_CASES)
    (out / "steady_states.md").write_text(table + "\n")
    print("Steady glides and spirals of", params.source)
    print(table)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="glider", description="Trajectory tracking for gliders.")
    parser.add_argument("--params", default=None, help="vehicle TOML file (default: packaged)")
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="the main job: equilibria, scenarios, figures and tables")
    run.add_argument("--out", default="out", help="output folder (default: out)")
    run.set_defaults(func=_cmd_run)
    steady = sub.add_parser("steady", help="steady glide or spiral for one constant input")
    steady.add_argument("u", nargs=3, type=float, metavar=("M0", "RP1", "DELTA"),
                        help="m0 (kg), rp1 (m), delta (rad)")
    steady.set_defaults(func=_cmd_steady)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
