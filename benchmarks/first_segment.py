"""The first leg of the packaged surveys with and without a prior of the current (README,
"Missions"): the position error just before the fix that ends the first leg toward the first
waypoint, as a percentage of the distance travelled underwater, for seeds 1-3. Flown without the
check dive (the first segment is that leg): with no prior after a 2 min deployment wait, with the
deployment's surface drift as the first dive's current after a 2 min and a 10 min wait, and with
a pilot's prior from a previous deployment (the mean DAC the same survey reported after its first
segment when flown with seed 100; ``navigation.prior_current``, 1 cm/s per axis) beside the drift
of the 10 min wait. Then the packaged surveys, whose 15 min check dive measures the current
before that leg (the leg is their second segment). A second table compares check-dive lengths
over seeds 1-4: the worst DAC error and position error before a fix after the first segment.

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
SETTINGS = (("no prior (`surface_prior = false`), 2 min wait", False, 120.0, False, 0.0),
            ("surface drift, 2 min wait (13 fixes)", True, 120.0, False, 0.0),
            ("surface drift, 10 min wait (61 fixes)", True, 600.0, False, 0.0),
            ("a previous deployment's DAC (`--prior-current`) and the 10 min drift", True, 600.0, True,
             0.0),
            ("the 10 min drift and a 15 min check dive (the packaged surveys): the leg after it", True,
             600.0, False, 900.0))
PREVIOUS_SEED = 100
MISSIONS = (("uniform 10 cm/s", "lake-survey"), ("sheared", "lake-survey-shear"))
SEEDS = (1, 2, 3)
CHECK_DIVES = (0.0, 300.0, 600.0, 900.0, 1200.0)
CHECK_SEEDS = (1, 2, 3, 4)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "results" / "missions" / "first_segment")
    args = parser.parse_args()
    rows, data = [], {}
    previous = {}
    for _, name in MISSIONS:
        segments = run_mission(dataclasses.replace(load_mission(name), seed=PREVIOUS_SEED)).segments[1:]
        previous[name] = (sum(s["dac_north"] for s in segments) / len(segments),
                          sum(s["dac_east"] for s in segments) / len(segments))
    for label, prior, wait, pilot, check in SETTINGS:
        cells = []
        for column, name in MISSIONS:
            base = load_mission(name)
            values = []
            for seed in SEEDS:
                m = dataclasses.replace(base, seed=seed, deploy_wait=wait, check_dive=check,
                                        navigation={**base.navigation, "surface_prior": float(prior)},
                                        prior_current=previous[name] if pilot else None)
                r = run_mission(m)
                first = r.segments[1 if check else 0]
                values.append({"seed": seed, "error_percent": first["error_percent"],
                               "error_m": first["error"], "distance_m": first["distance"],
                               "status": r.status, "later_max_percent": max(
                                   (s["error_percent"] for s in r.segments[1:]), default=None)})
            data.setdefault(label, {})[column] = values
            cells.append(" / ".join(f"{v['error_percent']:.1f}" for v in values))
        rows.append(f"| {label} | " + " | ".join(cells) + " |")
    header = ("| first leg, error before its fix (% of distance; seeds "
              + " / ".join(map(str, SEEDS)) + ") | " + " | ".join(c for c, _ in MISSIONS) + " |\n"
              + "|---|" + "---:|" * len(MISSIONS) + "\n")
    text = header + "\n".join(rows) + "\n\n" + check_dives(data)
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_text(args.out.with_suffix(".md"), "# The first leg with and without a prior of the current, "
               "and the check dive\n\n" + text)
    data["previous_deployment_dac"] = {name: dict(zip(("north", "east"), v, strict=True))
                                       for name, v in previous.items()}
    write_text(args.out.with_suffix(".json"), json.dumps(data, indent=1) + "\n")
    return 0


def check_dives(data: dict) -> str:
    """The table of check-dive lengths (and its data under ``data["check_dive"]``): per length and
    survey over ``CHECK_SEEDS``, the segments flown, and after the first segment the worst DAC
    error and the worst error before a fix."""
    lines = ["| check dive (s) | " + " | ".join(
        f"{c}: segments, DAC error max (cm/s), error before a fix max (%)" for c, _ in MISSIONS) + " |",
        "|---:|" + "---|" * len(MISSIONS)]
    for check in CHECK_DIVES:
        cells = []
        for column, name in MISSIONS:
            runs = [run_mission(dataclasses.replace(load_mission(name), seed=seed, check_dive=check))
                    for seed in CHECK_SEEDS]
            later = [s for r in runs for s in r.segments[1:]]
            values = {"segments": [len(r.segments) for r in runs],
                      "complete": [r.status == "complete" for r in runs],
                      "dac_error_max_cm_s": 100 * max(s["dac_error"] for s in later),
                      "error_max_percent": max(s["error_percent"] for s in later)}
            data.setdefault("check_dive", {}).setdefault(f"{check:g}", {})[column] = values
            counts = sorted(set(values["segments"]))
            cells.append(f"{'-'.join(map(str, counts))}, {values['dac_error_max_cm_s']:.2f}, "
                         f"{values['error_max_percent']:.2f}"
                         + ("" if all(values["complete"]) else " (not all complete)"))
        lines.append(f"| {check:g} | " + " | ".join(cells) + " |")
    return ("Check-dive lengths (seeds " + ", ".join(map(str, CHECK_SEEDS)) + "; the packaged surveys "
            "fly 900 s):\n\n" + "\n".join(lines) + "\n")


if __name__ == "__main__":
    raise SystemExit(main())
