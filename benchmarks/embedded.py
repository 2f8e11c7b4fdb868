"""`make bench-embedded`: the numbers of the README's "On the robot" section.

For the exported library (``glider export c``), the three laws, double and float32:

1. nanoseconds per call on this machine (``make bench`` in the export: struct and baked);
2. on a Cortex-M4F where the tools exist: flash and stack per function, the example firmware's size
   (``make m4``), and instructions per call on the emulated mps2-an386 (``make m4-count``);
3. float32 in the loop: the float32 library against the float64 one in the package's closed loop
   (plant, copy, sensor noise in double) on the three scenarios: planar RMS difference, flags;
4. why the observer is measurement-centred: the same float32 comparison with the package's
   absolute-position observer (generated here in float32 from derive/) and the centred one, with
   the scenarios shifted 0 m, 1 km and 10 km from the origin;
5. why the robust law's memory is measurement-centred: the float32 comparison with the package's
   absolute memory (glider_controller_robust, glider_robust_update, generated here in float32)
   and the exported one, with the heading wound up 0, 100 and 1000 turns and the scenarios 1 km
   from the origin;
6. the robust law in the loop with the vehicle's actuators (rate limits: the two-phase step, the
   applied input reported): float32 against float64.

Not a test: it asserts nothing. Prints markdown and writes JSON.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import re
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

import glider
from derive import catalog  # noqa: F401  (declares the functions)
from derive.export import function_sources
from derive.registry import REGISTRY
from glider._manifest import manifest
from glider._native import function
from glider.export import HostLibrary, export_c, run_in_loop
from glider.loops import LoopSpec
from glider.model import RK4Plant
from glider.prepare import RunOptions, prepare

SCENARIOS = ("sawtooth", "spiral", "arbitrary")
LAWS = ("exact", "simplified", "robust")
ARM = all(shutil.which(t) for t in ("arm-none-eabi-gcc", "arm-none-eabi-size", "qemu-system-arm"))


def make(folder: Path, *targets: str, **env: str) -> str:
    args = [f"{k}={v}" for k, v in env.items()]
    done = subprocess.run(["make", "-s", "-C", str(folder), *targets, *args], capture_output=True,
                          text=True, check=True)
    return done.stdout


def host_timings(exports: dict, rounds: int = 5) -> dict:
    """ns per call of each build: the median over ``rounds`` runs of each bench binary (each run
    itself a median of 7 x 20000 calls), the builds alternated so that they see the same machine."""
    binaries = {}
    for (law, single), folder in exports.items():
        make(folder, "build/host/bench", "build/host-baked/bench")
        for mode, sub in (("struct", "host"), ("baked", "host-baked")):
            binaries[f"{law} {'float' if single else 'double'} {mode}"] = folder / "build" / sub / "bench"
    runs: dict[str, list[dict]] = {k: [] for k in binaries}
    for _ in range(rounds):
        for key, binary in binaries.items():
            out = subprocess.run([str(binary)], capture_output=True, text=True, check=True).stdout
            runs[key].append({m[0]: float(m[1]) for m in re.findall(r"BENCH (\w+) ([\d.]+)", out)})
    return {key: {name: float(np.median([r[name] for r in rs])) for name in rs[0]}
            for key, rs in runs.items()}


def m4_numbers(folder: Path, baked: bool) -> dict:
    env = {"BAKED": "1"} if baked else {}
    sizes = make(folder, "m4", **env)
    test = make(folder, "m4-test", **env)
    counts = make(folder, "m4-count", **env)
    firmware = re.search(r"^\s*(\d+)\s+(\d+)\s+(\d+)\s+\d+\s+\w+\s+\S*firmware_loop.elf", sizes, re.M)
    return {
        "flash": {k: int(v) for k, v in re.findall(r"SIZE (\w+)(?: \(the config\))? flash (\d+)", sizes)},
        "stack_frames": {k: int(v) for k, v in re.findall(r"STACK (\w+) (\d+)", sizes)},
        "stack_peak_step": int(re.search(r"STACK glider_step (\d+) bytes", test).group(1)),
        "passed": "\nPASS\n" in test,
        "worst": re.findall(r"^(\w[\w ,]*?)\s+pass; worst error / bound: (.*)$", test, re.M),
        "instructions": {g: {"mean": float(m), "min": int(lo), "max": int(hi)}
                         for g, m, lo, hi in re.findall(r"COUNT (\w+) calls \d+ mean ([\d.]+) min "
                                                        r"(\d+) max (\d+)", counts)},
        "firmware": (dict(zip(("text", "data", "bss"), map(int, firmware.groups()), strict=True))
                     if firmware else {}),
    }


def in_the_loop(libraries: dict, actuators=None, laws=LAWS) -> list[dict]:
    rows = []
    for scenario in SCENARIOS:
        for law in laws:
            r64 = run_in_loop(libraries[law, False], scenario, actuators=actuators)
            r32 = run_in_loop(libraries[law, True], scenario, actuators=actuators)
            planar = np.hypot(*(r32["x"][:, 0:2] - r64["x"][:, 0:2]).T)
            names = glider._manifest.vector("flags")
            rows.append({
                "scenario": scenario, "law": law, "actuators": actuators or "ideal",
                "planar_rms_mm": 1e3 * float(np.sqrt(np.mean(planar**2))),
                "planar_max_mm": 1e3 * float(planar.max()),
                "depth_max_mm": 1e3 * float(np.abs(r32["x"][:, 2] - r64["x"][:, 2]).max()),
                "flags_f64": {n: int(c) for n, c in zip(names, r64["flags"].sum(0), strict=True) if c},
                "flags_f32": {n: int(c) for n, c in zip(names, r32["flags"].sum(0), strict=True) if c},
                "periods_flags_differ": int((r32["flags"] != r64["flags"]).any(axis=1).sum()),
                "new_flags": [n for n, a, b in zip(names, r64["flags"].any(0), r32["flags"].any(0),
                                                   strict=True) if b and not a],
                "status_nonzero_f32": int((r32["status"] != 0).sum()),
            })
    return rows


def _signature(name: str) -> tuple[list[int], list[int]]:
    """Sizes of a generated function's inputs and outputs, from the generated manifest."""
    entry = manifest()["functions"][name]
    return ([a["rows"] * a["cols"] for a in entry["inputs"]],
            [a["rows"] * a["cols"] for a in entry["outputs"]])


class _Raw:
    """One generated function of a shared library, called on its own buffers (ctypes); its
    buffers' sizes are the manifest's."""

    def __init__(self, lib, name: str, dtype) -> None:
        sizes_in, sizes_out = _signature(name)
        self.fn, self.dtype = getattr(lib, name), dtype
        self.ins = [np.zeros(n, dtype) for n in sizes_in]
        self.outs = [np.zeros(n, dtype) for n in sizes_out]
        self.arg = (ctypes.c_void_p * len(self.ins))(*[a.ctypes.data for a in self.ins])
        self.res = (ctypes.c_void_p * len(self.outs))(*[a.ctypes.data for a in self.outs])
        self.fn.argtypes = [ctypes.c_void_p] * 4 + [ctypes.c_int]

    def __call__(self, *inputs) -> list[np.ndarray]:
        for buffer, value in zip(self.ins, inputs, strict=True):
            buffer[...] = value
        self.fn(self.arg, self.res, None, None, 0)
        return [o.astype(np.float64) for o in self.outs]


def absolute_observer_library(export: Path, tmp: Path) -> Path:
    """The package's absolute-position observer in float32, with the export's build settings."""
    sources = []
    for name in ("glider_observer_step", "glider_observer_estimate"):
        spec = REGISTRY[name]
        for filename, text in function_sources(spec, spec.function(), "f32").items():
            (tmp / filename).write_text(text)
            if filename.endswith(".c"):
                sources.append(str(tmp / filename))
    so = tmp / "absolute_observer.so"
    subprocess.run(["cc", "-std=c99", "-O2", "-fno-math-errno", "-fPIC", "-shared", "-I", str(export),
                    "-DGLIDER_BAKED=0", *sources, "-lm", "-o", str(so)], check=True)
    return so


def observer_forms(exports: dict, tmp: Path, offsets=(0.0, 1e3, 1e4)) -> list[dict]:
    """float32 against float64 for the two observer forms, scenarios shifted by ``offset`` (m)."""
    single = ctypes.CDLL(str(HostLibrary(exports["exact", True]).path))
    double = ctypes.CDLL(str(HostLibrary(exports["exact", False]).path))
    absolute = ctypes.CDLL(str(absolute_observer_library(exports["exact", True], tmp)))
    rows = []
    for offset in offsets:
        for scenario in SCENARIOS:
            ref = _loop(double, None, np.float64, scenario, "local", offset)
            row = {"offset_m": offset, "scenario": scenario}
            for form in ("absolute", "local"):
                x = _loop(single, absolute, np.float32, scenario, form, offset)
                planar = np.hypot(*(x[:, 0:2] - ref[:, 0:2]).T)
                row[form] = 1e3 * float(np.sqrt(np.mean(planar**2)))
            rows.append(row)
    return rows


def _loop(lib, absolute, dtype, scenario: str, form: str, offset: float) -> np.ndarray:
    """The package's closed loop with the exact law and the observer as raw float32/64 calls."""
    setup = prepare(scenario, LoopSpec("bc", "exact", "observer"), RunOptions())
    a = setup.arguments
    law = _Raw(lib, "glider_controller_exact", dtype)
    if form == "local":
        estimate = _Raw(lib, "glider_observer_estimate_local", dtype)
        step = _Raw(lib, "glider_observer_step_local", dtype)
    else:
        estimate = _Raw(absolute, "glider_observer_estimate", dtype)
        step = _Raw(absolute, "glider_observer_step", dtype)
    pose, measure = function("glider_pose", p=setup.params), function("glider_measure")
    plant, copy = RK4Plant(setup.plant_params, setup.dt, 1), RK4Plant(setup.params, setup.dt, 1)
    shift = np.array([offset, offset, 0.0])
    x, xc = setup.start.copy(), setup.x_copy.copy()
    z = function("glider_observer_start").evaluate(x=x, noise=setup.noise[0],
                                                   init_error=setup.init_error)["z_hat"]
    x[0:3] += shift
    xc[0:3] += shift
    z[0:3] += shift
    anchor, r_hat = z[0:3].astype(dtype).astype(np.float64), np.r_[np.zeros(3), z[3:6]]
    xs = np.zeros((setup.n, 12))
    for k in range(setup.n):
        ref = pose.evaluate(x=xc, u=setup.u_copy[k])
        y = measure.evaluate(x=x, noise=setup.noise[k])["y"]
        if form == "local":
            (x_hat,) = estimate(r_hat, anchor, y, a["obs_gains"])
        else:
            (x_hat,) = estimate(z, y, a["obs_gains"])
        u = law(x_hat, ref["pose"], ref["pose_dot"], ref["pose_ddot"], a["gains"], a["p"])[0]
        xs[k] = x
        if form == "local":
            (r_hat,) = step(r_hat, anchor, y, u, a["p"], a["obs_gains"], setup.dt)
            anchor = y[0:3].astype(dtype).astype(np.float64)
        else:
            (z,) = step(z, y, u, a["p"], a["obs_gains"], setup.dt)
        x, xc = plant.advance(x, u), copy.advance(xc, setup.u_copy[k])
    return xs


def absolute_robust_library(export: Path, tmp: Path, precision: str) -> Path:
    """The package's robust law with its absolute memory, in ``precision``, with the export's
    build settings (and its headers: ``export`` must be of that precision)."""
    sources = []
    sub = tmp / f"robust_{precision}"
    sub.mkdir(exist_ok=True)
    for name in ("glider_controller_robust", "glider_robust_update"):
        spec = REGISTRY[name]
        for filename, text in function_sources(spec, spec.function(), precision).items():
            (sub / filename).write_text(text)
            if filename.endswith(".c"):
                sources.append(str(sub / filename))
    so = sub / "absolute_robust.so"
    subprocess.run(["cc", "-std=c99", "-O2", "-fno-math-errno", "-fPIC", "-shared", "-I", str(export),
                    "-DGLIDER_BAKED=0", *sources, "-lm", "-o", str(so)], check=True)
    return so


def robust_forms(exports: dict, libraries: dict, tmp: Path, turns=(0, 100, 1000),
                 offsets=(1e3,)) -> list[dict]:
    """float32 against float64 (the double export) for the two forms of the robust law's memory,
    the heading wound up by ``turns`` or the scenario moved ``offsets`` (m) from the origin."""
    single = ctypes.CDLL(str(libraries["robust", True].path))
    absolute = ctypes.CDLL(str(absolute_robust_library(exports["robust", True], tmp, "f32")))
    rows = []
    cases = [{"heading_turns": n} for n in turns] + [{"position_offset": d} for d in offsets]
    for case in cases:
        for scenario in SCENARIOS:
            ref = run_in_loop(libraries["robust", False], scenario, **case)["x"]
            row = {"case": case, "scenario": scenario}
            x_abs = _robust_loop(single, absolute, scenario, case)
            x_local = run_in_loop(libraries["robust", True], scenario, **case)["x"]
            for form, x in (("absolute", x_abs), ("local", x_local)):
                planar = np.hypot(*(x[:, 0:2] - ref[:, 0:2]).T)
                row[form] = 1e3 * float(np.sqrt(np.mean(planar**2)))
            rows.append(row)
    return rows


def _robust_loop(lib, absolute, scenario: str, case: dict) -> np.ndarray:
    """The package's closed loop (bc-robust+obs) in float32 with the robust law's absolute memory
    (raw calls; the observer is the export's), shifted like ``run_in_loop``."""
    dtype = np.float32
    setup = prepare(scenario, LoopSpec("bc", "robust", "observer"), RunOptions())
    a = setup.arguments
    n_state = len(glider._manifest.vector("robust_state"))
    law = _Raw(absolute, "glider_controller_robust", dtype)
    update = _Raw(absolute, "glider_robust_update", dtype)
    estimate = _Raw(lib, "glider_observer_estimate_local", dtype)
    step = _Raw(lib, "glider_observer_step_local", dtype)
    pose, measure = function("glider_pose", p=setup.params), function("glider_measure")
    plant, copy = RK4Plant(setup.plant_params, setup.dt, 1), RK4Plant(setup.params, setup.dt, 1)
    offset = case.get("position_offset", 0.0)
    shift = np.r_[offset, offset, 0, 0, 0, 2 * np.pi * case.get("heading_turns", 0), np.zeros(6)]
    x, xc = setup.start + shift, setup.x_copy + shift
    z = function("glider_observer_start").evaluate(x=setup.start, noise=setup.noise[0],
                                                   init_error=setup.init_error)["z_hat"]
    y0 = measure.evaluate(x=x, noise=setup.noise[0])["y"]
    anchor, r_hat = y0[0:3].astype(dtype).astype(np.float64), np.r_[np.zeros(3), z[3:6]]
    memory = np.zeros(n_state)
    xs = np.zeros((setup.n, 12))
    for k in range(setup.n):
        ref = pose.evaluate(x=xc, u=setup.u_copy[k])
        y = measure.evaluate(x=x, noise=setup.noise[k])["y"]
        (x_hat,) = estimate(r_hat, anchor, y, a["obs_gains"])
        out = law(x_hat, ref["pose"], ref["pose_dot"], ref["pose_ddot"], setup.u_copy[k], a["gains"],
                  a["robust_gains"], a["p"], memory, setup.dt)
        u = out[0]
        (memory,) = update(memory, out[8], out[4], out[6], u, setup.u_copy[k], a["robust_gains"],
                           a["p"], setup.dt)
        xs[k] = x - shift
        (r_hat,) = step(r_hat, anchor, y, u, a["p"], a["obs_gains"], setup.dt)
        anchor = y[0:3].astype(dtype).astype(np.float64)
        x, xc = plant.advance(x, u), copy.advance(xc, setup.u_copy[k])
    return xs


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", type=Path, default=Path("out/embedded.json"))
    args = parser.parse_args()
    started = time.time()
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        exports = {(law, single): export_c(tmp / f"{law}_{int(single)}", law=law, float32=single).path
                   for law in LAWS for single in (False, True)}
        libraries = {key: HostLibrary(folder) for key, folder in exports.items()}
        timings = host_timings(exports)
        m4 = {}
        if ARM:
            for (law, single), folder in exports.items():
                for baked in (False, True) if law in ("exact", "robust") else (False,):
                    key = f"{law} {'float' if single else 'double'} {'baked' if baked else 'struct'}"
                    m4[key] = m4_numbers(folder, baked)
        loop = in_the_loop(libraries)
        loop_actuators = in_the_loop(libraries, actuators="vehicle", laws=("robust",))
        forms = observer_forms(exports, tmp)
        robust = robust_forms(exports, libraries, tmp)
    result = {"machine": _machine(), "host_ns_per_call": timings, "m4": m4, "in_the_loop": loop,
              "in_the_loop_actuators": loop_actuators, "observer_forms": forms,
              "robust_forms": robust, "seconds": time.time() - started}
    _print(result)
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(result, indent=1) + "\n")
    print(f"\nwrote {args.json} in {result['seconds']:.0f} s")
    return 0


def _machine() -> str:
    from benchmarks.bench import machine

    return machine()


def _print(r: dict) -> None:
    print(f"Machine: {r['machine']}\n\nHost, ns per call (median over 5 alternated runs, each the "
          "median of 7 x 20000 calls):\n")
    calls = ("glider_step", "glider_law", "glider_robust_advance", "glider_estimate",
             "glider_observe", "glider_pid_law")
    print("| build | " + " | ".join(calls) + " |\n|---|" + "---:|" * len(calls))
    for build, values in r["host_ns_per_call"].items():
        print(f"| {build} | " + " | ".join(f"{values[c]:.0f}" if c in values else "-" for c in calls)
              + " |")
    if r["m4"]:
        print("\nCortex-M4F (emulated mps2-an386): instructions per call (mean, min-max over the "
              "golden cases), flash per function (bytes kept in the linked firmware), stack:\n")
        print("| build | glider_step | glider_law | robust update | PID step | flash law / update / "
              "observer step / estimate / PID / wrapper / config | stack peak glider_step | example "
              "firmware text/data/bss |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|")
        for build, m in r["m4"].items():
            i, f, fw = m["instructions"], m["flash"], m["firmware"]
            law_fn = next(k for k in f if k.startswith("glider_controller"))
            update = f"{f['glider_robust_update_local']:,}" if "glider_robust_update_local" in f else "-"
            advance = f"{i['advance']['mean']:,.0f}" if "advance" in i else "-"
            print(f"| {build} | {i['bc']['mean']:,.0f} ({i['bc']['min']:,}-{i['bc']['max']:,}) | "
                  f"{i['law']['mean']:,.0f} | {advance} | "
                  f"{i['pid']['mean']:,.0f} | {f[law_fn]:,} / {update} / "
                  f"{f['glider_observer_step_local']:,} / {f['glider_observer_estimate_local']:,} / "
                  f"{f['glider_pid']:,} / {f['wrapper']:,} / {f['glider_vehicle']:,} | "
                  f"{m['stack_peak_step']:,} B | {fw.get('text', 0):,} / {fw.get('data', 0)} / "
                  f"{fw.get('bss', 0)} |")
    else:
        print("\nCortex-M4F: skipped (arm-none-eabi-gcc, arm-none-eabi-size or qemu-system-arm "
              "not found)")
    print("\nfloat32 against float64 in the loop (300 s, with the observer and sensor noise):\n")
    print("| scenario | law | planar RMS diff (mm) | planar max (mm) | depth max (mm) | flags raised "
          "(float64) | float32: new flags / periods whose flags differ |\n|---|---|---:|---:|---:|---|---|")
    for row in r["in_the_loop"] + r["in_the_loop_actuators"]:
        raised = ", ".join(f"{k} {v}" for k, v in row["flags_f64"].items())
        law = row["law"] + (", vehicle actuators (two-phase)" if row["actuators"] != "ideal" else "")
        print(f"| {row['scenario']} | {law} | {row['planar_rms_mm']:.4f} | "
              f"{row['planar_max_mm']:.4f} | {row['depth_max_mm']:.4f} | {raised} | "
              f"{', '.join(row['new_flags']) or 'none'} / {row['periods_flags_differ']} |")
    print("\nThe observer's form in float32 (exact law), planar RMS difference to float64 (mm), "
          "scenarios shifted from the origin:\n")
    print("| offset | scenario | absolute position (the package's form) | measurement-centred "
          "(exported) |\n|---:|---|---:|---:|")
    for row in r["observer_forms"]:
        print(f"| {row['offset_m']:,.0f} m | {row['scenario']} | {row['absolute']:.3f} | "
              f"{row['local']:.3f} |")
    print("\nThe robust law's memory in float32, planar RMS difference to float64 (mm), the heading "
          "wound up or the scenario moved from the origin:\n")
    print("| case | scenario | absolute memory (the package's form) | measurement-centred "
          "(exported) |\n|---|---|---:|---:|")
    for row in r["robust_forms"]:
        case = ", ".join(f"{k} {v:g}" for k, v in row["case"].items())
        print(f"| {case} | {row['scenario']} | {row['absolute']:.4f} | {row['local']:.4f} |")


if __name__ == "__main__":
    raise SystemExit(main())
