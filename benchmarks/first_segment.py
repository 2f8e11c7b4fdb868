"""The first segment of the packaged surveys with and without the surface-drift prior (README,
"Missions"): the position error just before the first fix, as a percentage of the distance
travelled underwater, for seeds 1-3, with no prior after a 2 min deployment wait, and with the
deployment's surface drift as the first dive's current after a 2 min and a 10 min wait.

Not a test: it asserts nothing. Prints markdown, writes ``--out`` (.md and .json).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path

from glider._io import write_text
from glider.mission import load_mission, run_mission

ROOT = Path(__file__).resolve().parent.parent
SETTINGS = (("no prior (`surface_prior = false`), 2 min wait", False, 120.0),
            ("surface drift, 2 min wait (13 fixes)", True, 120.0),
            ("surface drift, 10 min wait (61 fixes; the packaged surveys)", True, 600.0))
MISSIONS = (("uniform 10 cm/s", "lake-survey"), ("sheared", "lake-survey-shear"))
SEEDS = (1, 2, 3)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "results" / "missions" / "first_segment")
    args = parser.parse_args()
    rows, data = [], {}
    for label, prior, wait in SETTINGS:
        cells = []
        for column, name in MISSIONS:
            base = load_mission(name)
            values = []
            for seed in SEEDS:
                m = dataclasses.replace(base, seed=seed, deploy_wait=wait,
                                        navigation={**base.navigation, "surface_prior": float(prior)})
                r = run_mission(m)
                first = r.segments[0]
                values.append({"seed": seed, "error_percent": first["error_percent"],
                               "error_m": first["error"], "distance_m": first["distance"],
                               "status": r.status, "later_max_percent": max(
                                   (s["error_percent"] for s in r.segments[1:]), default=None)})
            data.setdefault(label, {})[column] = values
            cells.append(" / ".join(f"{v['error_percent']:.1f}" for v in values))
        rows.append(f"| {label} | " + " | ".join(cells) + " |")
    header = ("| first segment, error before the fix (% of distance; seeds "
              + " / ".join(map(str, SEEDS)) + ") | " + " | ".join(c for c, _ in MISSIONS) + " |\n"
              + "|---|" + "---:|" * len(MISSIONS) + "\n")
    text = header + "\n".join(rows) + "\n"
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_text(args.out.with_suffix(".md"), "# The first segment with and without the surface-drift "
               "prior\n\n" + text)
    write_text(args.out.with_suffix(".json"), json.dumps(data, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
