"""`make bench`: per-call cost of the generated functions (C alone, from Python, CasADi VM).

Each figure is the median of several timed runs after a warm-up, all on this machine in one run.
Prints a markdown table and writes JSON. Not a test: nothing here asserts a speed.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import platform
import statistics
import subprocess
import tempfile
import time
import timeit
from pathlib import Path

import casadi as ca
import numpy as np

import glider
from derive import catalog  # noqa: F401
from derive.registry import REGISTRY
from glider._native import library

HERE = Path(__file__).resolve().parent
REPEATS = 7


def _median_ns(fn, number: int) -> float:
    fn()  # warm-up
    timeit.timeit(fn, number=max(1, number // 10))
    runs = timeit.repeat(fn, number=number, repeat=REPEATS)
    return statistics.median(runs) / number * 1e9


def _c_timer() -> ctypes.CDLL:
    out = Path(tempfile.mkdtemp()) / "timer.so"
    subprocess.run(["cc", "-O2", "-shared", "-fPIC", str(HERE / "timer.c"), "-o", str(out)],
                   check=True)
    lib = ctypes.CDLL(str(out))
    lib.glider_time_calls.restype = ctypes.c_double
    lib.glider_time_calls.argtypes = [ctypes.c_void_p] * 5 + [ctypes.c_longlong]
    return lib


def _sample_inputs(fn, params, p_vec) -> dict:
    state = glider.steady_state(params, [0.05, 0.005, 0.5]).x
    values = {"x": state, "u": np.array([0.05, 0.005, 0.5]), "p": p_vec, "h": np.array([0.02]),
              "z": np.array([0.2, 0.02, 0.02, -0.06, -0.44, -0.15])}
    return {a["name"]: values[a["name"]] for a in fn.signature["inputs"]}


def bench_calls(names: list[str]) -> list[dict]:
    """Per-call cost of each generated function in the four ways it can be called."""
    params = glider.load_params()
    lib = library()
    p_vec = params.vector(lib.vector_names("params"))
    timer = _c_timer()
    model = glider.Model(params)
    rows = []
    for name in names:
        fn = lib.function(name)
        inputs = _sample_inputs(fn, params, p_vec)
        for key, value in inputs.items():
            fn.inputs[key][...] = value
        n_c = 200_000
        c_runs = [timer.glider_time_calls(ctypes.cast(fn._entry, ctypes.c_void_p), *fn._argv[:4],
                                          n_c) / n_c for _ in range(REPEATS)]
        row = {
            "function": name,
            "instructions": fn.n_instructions,
            "c_alone_ns": statistics.median(c_runs),
            "python_buffers_ns": _median_ns(fn.call, 100_000),
            "python_numpy_ns": _median_ns(lambda fn=fn, inputs=inputs: fn(**inputs), 20_000),
        }
        vm = REGISTRY[name].function()
        dm_args = [ca.DM(inputs[a.name]) for a in REGISTRY[name].inputs]
        np_args = [inputs[a.name] for a in REGISTRY[name].inputs]
        row["casadi_vm_dm_ns"] = _median_ns(lambda vm=vm, a=dm_args: vm(*a), 5_000)
        row["casadi_vm_numpy_ns"] = _median_ns(lambda vm=vm, a=np_args: vm(*a), 5_000)
        rows.append(row)
    x, u = inputs_for_model(params)
    rows.append({"function": "Model.rhs (validated API)", "instructions": None,
                 "python_numpy_ns": _median_ns(lambda: model.rhs(x, u), 50_000)})
    return rows


def inputs_for_model(params) -> tuple[np.ndarray, np.ndarray]:
    return glider.steady_state(params, [0.05, 0.005, 0.5]).x, np.array([0.05, 0.005, 0.5])


def _fmt(value) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:,.0f}" if value >= 100 else f"{value:.1f}"
    return str(value)


def table(rows: list[dict]) -> str:
    cols = ["function", "instructions", "c_alone_ns", "python_buffers_ns", "python_numpy_ns",
            "casadi_vm_dm_ns", "casadi_vm_numpy_ns"]
    head = ("| function | CasADi instr. | C alone (ns) | Python, buffers (ns) | Python, NumPy in/out "
            "(ns) | CasADi VM, DM (ns) | CasADi VM, NumPy (ns) |")
    lines = [head, "|---|---:|---:|---:|---:|---:|---:|"]
    for row in rows:
        lines.append("| " + " | ".join(_fmt(row.get(c)) for c in cols) + " |")
    return "\n".join(lines)


def machine() -> str:
    cpu = "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{cpu}, {platform.system()} {platform.machine()}, Python {platform.python_version()}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", type=Path, default=Path("out/bench.json"))
    args = parser.parse_args()
    started = time.time()
    names = [n for n in ("glider_dynamics", "glider_jacobians", "glider_rk4", "glider_controller",
                         "glider_controller_exact") if n in library().manifest["functions"]]
    rows = bench_calls(names)
    print(f"Machine: {machine()}\n")
    print("Per call (median of 7 runs after warm-up):\n")
    print(table(rows))
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps({"machine": machine(), "calls": rows}, indent=1) + "\n")
    print(f"\nwrote {args.json} in {time.time() - started:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
