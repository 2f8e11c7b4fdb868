"""The first segment of the packaged surveys with and without a prior of the current (README,
"Missions"): the position error just before the first fix, as a percentage of the distance
travelled underwater, for seeds 1-3, with no prior after a 2 min deployment wait, with the
deployment's surface drift as the first dive's current after a 2 min and a 10 min wait, and with
a pilot's prior from a previous deployment: the mean DAC the same survey reported after its first
segment when flown with seed 100 (``navigation.prior_current``, 1 cm/s per axis), beside the
drift of the 10 min wait.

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
SETTINGS = (("no prior (`surface_prior = false`), 2 min wait", False, 120.0, False),
            ("surface drift, 2 min wait (13 fixes)", True, 120.0, False),
            ("surface drift, 10 min wait (61 fixes; the packaged surveys)", True, 600.0, False),
            ("a previous deployment's DAC (`--prior-current`) and the 10 min drift", True, 600.0, True))
PREVIOUS_SEED = 100
MISSIONS = (("uniform 10 cm/s", "lake-survey"), ("sheared", "lake-survey-shear"))
SEEDS = (1, 2, 3)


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
    for label, prior, wait, pilot in SETTINGS:
        cells = []
        for column, name in MISSIONS:
            base = load_mission(name)
            values = []
            for seed in SEEDS:
                m = dataclasses.replace(base, seed=seed, deploy_wait=wait,
                                        navigation={**base.navigation, "surface_prior": float(prior)},
                                        prior_current=previous[name] if pilot else None)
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
    data["previous_deployment_dac"] = {name: dict(zip(("north", "east"), v, strict=True))
                                       for name, v in previous.items()}
    write_text(args.out.with_suffix(".json"), json.dumps(data, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
