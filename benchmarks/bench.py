"""`make bench`: per-call cost of the generated functions, whole 300 s runs four ways, batch
throughput, and the instruction-count bound.

Each figure is the median of several timed runs after a warm-up, all on this machine in one run.
Prints markdown tables and writes JSON. Not a test: nothing here asserts a speed.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import math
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
from glider.batch import SweepSpec, run_sweep
from glider.engines import Rollout
from glider.field import Current, SensorTiming
from glider.loops import LoopSpec
from glider.observer import ObserverGains, SensorModel
from glider.pid import PIDGains
from glider.scenario import load_scenario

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
    copy = glider.steady_state(params, [0.05, 0.005, 0.5]).x
    state = copy + load_scenario("spiral").start_offset
    pose = library().function("glider_pose")
    pose.inputs["p"][:] = p_vec
    ref = pose(x=copy, u=np.array([0.05, 0.005, 0.5]))
    gains = glider.BacksteppingGains.default().array()
    values = {"x": state, "u": np.array([0.05, 0.005, 0.5]), "p": p_vec, "h": np.array([0.02]),
              "z": np.array([0.2, 0.02, 0.02, -0.06, -0.44, -0.15]), "pd": ref["pose"],
              "dpd": ref["pose_dot"], "ddpd": ref["pose_ddot"], "gains": gains,
              "z_hat": np.concatenate([state[0:3], 0.5 * state[6:9]]),
              "y": np.concatenate([state[0:6], state[9:12]]),
              "obs_gains": ObserverGains.default().array(),
              "s": np.concatenate([state, copy]),
              "u_copy": np.array([0.05, 0.005, 0.5]), "noise": np.zeros(9), "p_plant": p_vec,
              "pid_gains": PIDGains.load("paper").matrix().ravel(), "dt": np.array([0.02])}
    return {a["name"]: values[a["name"]] for a in fn.signature["inputs"]}


def bench_calls(names: list[str]) -> list[dict]:
    """Per-call cost of each generated function in the four ways it can be called."""
    params = glider.load_params()
    lib = library()
    p_vec = params.array()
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


def _median_s(fn, repeats: int = REPEATS) -> float:
    fn()
    runs = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        runs.append(time.perf_counter() - t0)
    return statistics.median(runs)


def vm_loop(params, duration: float = 300.0) -> float:
    """The per-step loop with every piece evaluated by the CasADi VM, DM in and DM out (the
    fastest way to call the VM from Python: no NumPy conversion between the calls)."""
    p = ca.DM(params.array())
    gains = ca.DM(glider.BacksteppingGains.default().array())
    pose, ctrl, rk4 = (REGISTRY[n].function() for n in ("glider_pose", "glider_controller",
                                                         "glider_rk4"))
    scen = load_scenario("spiral")
    xc0 = glider.steady_state(params, scen.inputs(0.0)).x
    xc, x = ca.DM(xc0), ca.DM(xc0 + scen.start_offset)
    uc, h = ca.DM(scen.inputs(0.0)), ca.DM(0.02)
    for _ in range(int(round(duration / 0.02)) + 1):
        pd, dpd, ddpd = pose(xc, uc, p)
        u = ctrl(x, pd, dpd, ddpd, gains, p)[0]
        x = rk4(x, u, p, h)
        xc = rk4(xc, uc, p, h)
    return float(np.hypot(*np.array(x - xc).ravel()[:2]))


def bench_runs(params) -> dict:
    """One 300 s spiral (paper's law, state feedback), end to end, four ways."""
    from benchmarks import numpy_baseline

    steps = 15001
    python_s = _median_s(lambda: glider.simulate("spiral", params=params, engine="python"), 3)
    vm_s = _median_s(lambda: vm_loop(params), 3)
    short = 15.0
    reference = glider.simulate("spiral", params=params, duration=short).reference
    start = glider.simulate("spiral", params=params, duration=0.02).x[0]
    numpy_short = _median_s(lambda: numpy_baseline.run(reference, params, start), 3)
    numpy_s = numpy_short * (steps - 1) / (reference.t.size - 1)
    check = numpy_baseline.run(reference, params, start)
    fast = glider.simulate("spiral", params=params, duration=short)
    # C alone: the rollout call itself, without Python's preparation and result building
    scen = load_scenario("spiral")
    u_copy = scen.inputs_at(np.arange(steps) * 0.02)
    x_copy = glider.steady_state(params, u_copy[0]).x
    s0 = np.concatenate([x_copy + scen.start_offset, x_copy])
    rollout = Rollout("bc_simplified_state")
    out = np.empty((steps, rollout.n_out))
    p = params.array()
    gains = glider.BacksteppingGains.default().array()
    # End to end and the C call alone, alternated in one loop so both see the same machine state.
    noise, pid, obs = np.zeros((steps, 9)), np.zeros(9), np.zeros(4)
    timings = {"e2e": [], "c": []}
    for i in range(2 * REPEATS + 2):
        t0 = time.perf_counter()
        if i % 2:
            rollout.run(s0, u_copy, noise, 0.02, out=out, p_plant=p, p=p, gains=gains, pid_gains=pid,
                        obs_gains=obs)
        else:
            glider.simulate("spiral", params=params)
        if i >= 2:
            timings["c" if i % 2 else "e2e"].append(time.perf_counter() - t0)
    rollout_s, c_only_s = statistics.median(timings["e2e"]), statistics.median(timings["c"])
    return {
        "steps": steps, "rollout_end_to_end_s": rollout_s, "rollout_c_only_s": c_only_s,
        "python_compiled_loop_s": python_s, "casadi_vm_loop_s": vm_s, "numpy_scipy_s": numpy_s,
        "numpy_scipy_measured_on_s": short,
        "numpy_vs_rollout_max_state_difference_15s": float(np.abs(check - fast.x).max()),
        "step_instructions": rollout.n_instructions,
    }


FIELD_CURRENT = Current(uniform=(0.0, 0.05, 0.0), tide=(0.02, 600.0, 0.0, math.radians(45.0)),
                        profile=((0.0, 0.03, 0.0), (10.0, 0.0, 0.01), (30.0, -0.02, 0.0)))
FIELD_TIMING = SensorTiming(rate={"depth": 10.0, "attitude": 25.0}, latency={"depth": 1, "rate": 1},
                            quantum={"depth": 0.01, "attitude": 1e-3})


def bench_field(params) -> dict:
    """One 300 s spiral, paper's law, with full state and with the observer: still water and ideal
    actuators against a sheared tidal current, the vehicle's actuator dynamics and (observer) slow,
    late, quantised sensors; each pair alternated in one loop so both see the same machine
    state."""
    timed = SensorModel(**{**vars(SensorModel.default()), "timing": FIELD_TIMING})
    out = {}
    for loop in ("bc-simplified", "bc-simplified+obs"):
        field_kwargs = {"current": FIELD_CURRENT, "actuators": "vehicle"}
        if loop.endswith("+obs"):
            field_kwargs["sensors"] = timed
        runs = {"ideal": lambda loop=loop: glider.simulate("spiral", loop, params=params),
                "field": lambda loop=loop, kw=field_kwargs: glider.simulate("spiral", loop,
                                                                             params=params, **kw)}
        variants = {k: fn().settings["variant"] for k, fn in runs.items()}
        timings = {k: [] for k in runs}
        for i in range(2 * REPEATS + 2):
            key = "field" if i % 2 else "ideal"
            t0 = time.perf_counter()
            runs[key]()
            if i >= 2:
                timings[key].append(time.perf_counter() - t0)
        ideal, field = (statistics.median(timings[k]) for k in ("ideal", "field"))
        out[loop] = {"ideal_s": ideal, "field_s": field, "ratio": field / ideal,
                     "variants": variants,
                     "step_instructions": {k: Rollout(v).n_instructions for k, v in variants.items()}}
    return out


def bench_batch(params) -> dict:
    spec = SweepSpec(scenario="spiral", runs=1000, seed=1, loops=(LoopSpec("bc", "simplified"),),
                     start_offset_std={"x": 0.5, "y": 0.5, "z": 0.2, "psi": 0.3},
                     params_rel_std={"m1": 0.05, "C_D0": 0.1},
                     params_follow={"m_rb": "m1"})
    run_sweep(SweepSpec(**{**vars(spec), "runs": 20}), params=params, progress=False)
    two = run_sweep(spec, params=params, workers=2, progress=False).seconds
    one_spec = SweepSpec(**{**vars(spec), "runs": 200})
    one = run_sweep(one_spec, params=params, workers=1, progress=False).seconds
    return {"rollouts_2_threads": 1000, "seconds_2_threads": two,
            "rollouts_per_s_2_threads": 1000 / two, "rollouts_per_s_1_thread": 200 / one}


def bench_mission() -> dict:
    """The two-hour lake survey (glider/data/missions/lake-survey.toml, 20 Hz control) end to end
    through glider.mission.run_mission (preparation, noise, the chunked generated rollout, the
    records), and its rollout's C per period; the same mission at the paper's 50 Hz for
    reference. Medians after a warm-up."""
    from dataclasses import replace

    from glider.mission import load_mission, prepare_mission, run_mission

    mission = load_mission("lake-survey")
    out = {}
    for label, m in (("20 Hz", mission), ("50 Hz", replace(mission, dt=0.02))):
        setup = prepare_mission(m)
        result = run_mission(setup)
        times = []
        for _ in range(REPEATS if label == "20 Hz" else 3):
            t0 = time.perf_counter()
            run_mission(m)
            times.append(time.perf_counter() - t0)
        loop = Rollout(setup.variant)
        noise = setup.noise(np.random.default_rng(0), result.steps)
        records = np.empty((-(-result.steps // setup.every), loop.n_out))
        c_times = []
        for _ in range(3):
            t0 = time.perf_counter()
            loop.run(setup.initial, np.zeros(3), noise, m.dt, out=records, every=setup.every,
                     **setup.arguments)
            c_times.append(time.perf_counter() - t0)
        out[label] = {"dt": m.dt, "mission_hours": result.duration / 3600, "steps": result.steps,
                      "end_to_end_s": statistics.median(times), "c_only_s": statistics.median(c_times),
                      "ns_per_period_c": statistics.median(c_times) / result.steps * 1e9,
                      "step_instructions": loop.n_instructions, "status": result.status}
    return out


def _noop(x):
    return x


def bench_engines(params, runs: int = 600, repeats: int = 3) -> dict:
    """The same campaign (``runs`` spiral rollouts, paper's law) on 2 threads and on a
    LocalCluster of 2 worker processes, alternated, medians; the Dask per-task overhead (no-op
    tasks, and the campaign's wall time against its workers' compute time)."""
    from glider.campaign import MemorySink, close, connect, default_batch_size, run_campaign

    spec = SweepSpec(scenario="spiral", runs=runs, seed=1, loops=(LoopSpec("bc", "simplified"),),
                     start_offset_std={"x": 0.5, "y": 0.5, "z": 0.2, "psi": 0.3},
                     params_rel_std={"m1": 0.05, "C_D0": 0.1},
                     params_follow={"m_rb": "m1"})
    client = connect("local", 2)
    try:
        client.gather(client.map(_noop, range(100), pure=False))
        t0 = time.perf_counter()
        client.gather(client.map(_noop, range(2000), pure=False))
        noop = (time.perf_counter() - t0) / 2000
        timings = {"threads": [], "dask": []}
        compute = []
        for i in range(2 * repeats + 2):
            engine = "dask" if i % 2 else "threads"
            seconds = []
            t0 = time.perf_counter()
            run_campaign(spec, MemorySink(spec), params=params, workers=2, progress=False,
                         client=client if engine == "dask" else None,
                         on_batch=lambda r, s=seconds: s.append(r.seconds))
            if i >= 2:  # the first pair warms both up
                timings[engine].append(time.perf_counter() - t0)
                if engine == "dask":
                    compute.append(sum(seconds))
    finally:
        close(client)
    threads, dask = (statistics.median(timings[k]) for k in ("threads", "dask"))
    batches = -(-runs // default_batch_size(spec))
    return {"runs": runs, "batch_size": default_batch_size(spec), "batches": batches,
            "threads_s": threads, "dask_s": dask, "threads_per_s": runs / threads,
            "dask_per_s": runs / dask, "dask_vs_threads": threads / dask,
            "noop_task_ms": 1e3 * noop,
            "dask_overhead_per_task_ms": 1e3 * (2 * dask - statistics.median(compute)) / batches}


def bench_case_overhead(params, cases: int = 60) -> dict:
    """Python time per rollout around the C call, in a batch: as the sweep did before campaigns
    (prepare everything for every run, summary from the full error arrays) and now
    (glider.batch.CaseRunner: shared schedules and noise, summary on the samples it needs)."""
    from glider.batch import CaseRunner, case_options
    from glider.engines import run_rollout
    from glider.metrics import error_components
    from glider.prepare import prepare
    from glider.results import SimulationResult

    c_time = [0.0]
    original = Rollout.run

    def timed(self, *args, **kwargs):
        t0 = time.perf_counter()
        out = original(self, *args, **kwargs)
        c_time[0] += time.perf_counter() - t0
        return out

    out = {}
    Rollout.run = timed
    try:
        for name, loops in (("state", (LoopSpec("bc", "simplified"),)),
                            ("observer", (LoopSpec("bc", "simplified", "observer"),
                                          LoopSpec("bc", "exact", "observer"),
                                          LoopSpec("pid", None, "observer", "paper")))):
            spec = SweepSpec(scenario="spiral", runs=cases, seed=1, loops=loops,
                             start_offset_std={"x": 0.5}, params_rel_std={"m1": 0.05},
                             params_follow={"m_rb": "m1"})
            runner = CaseRunner(spec, params)

            def before(runner=runner, spec=spec, loops=loops):
                for index in range(cases):
                    case = runner.case(index)
                    for loop in loops:
                        setup = prepare(runner.scenario, loop, case_options(spec, params, case))
                        result = SimulationResult.from_records(setup, run_rollout(setup), "rollout")
                        comps = error_components(result)
                        after = result.t > 150.0
                        [comps[-1, 4], np.sqrt(np.mean(comps[after, 4] ** 2)),
                         np.sqrt(np.mean(comps[after, 2] ** 2))]

            for label, fn in (("before", before), ("now", lambda r=runner: r.batch(0, cases))):
                per_run = []
                fn()
                for _ in range(3):
                    c_time[0] = 0.0
                    t0 = time.perf_counter()
                    fn()
                    per_run.append((time.perf_counter() - t0 - c_time[0]) / (cases * len(loops)))
                out[f"{name}_{label}_ms"] = 1e3 * statistics.median(per_run)
    finally:
        Rollout.run = original
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", type=Path, default=Path("out/bench.json"))
    args = parser.parse_args()
    started = time.time()
    params = glider.load_params()
    names = ["glider_dynamics", "glider_rk4", "glider_controller", "glider_controller_exact",
             "glider_observer_step", "glider_step_bc_simplified_state"]
    calls = bench_calls(names)
    measured = [r for r in calls if r.get("c_alone_ns") and not r["function"].startswith("glider_step")]
    ns_per_instruction = sum(r["c_alone_ns"] for r in measured) / sum(r["instructions"] for r in measured)
    runs = bench_runs(params)
    bound_s = runs["step_instructions"] * ns_per_instruction * 1e-9 * runs["steps"]
    runs.update(ns_per_instruction=ns_per_instruction, bound_s=bound_s)
    field = bench_field(params)
    batch = bench_batch(params)
    missions = bench_mission()
    engines = bench_engines(params)
    overhead = bench_case_overhead(params)

    print(f"Machine: {machine()}\n")
    print("Per call (median of 7 runs after warm-up):\n")
    print(table(calls))
    r = runs
    print(f"\nOne 300 s spiral at 50 Hz ({r['steps']} steps), end to end from Python "
          "(median after warm-up):\n")
    print("| path | time (ms) | vs rollout |\n|---|---:|---:|")
    for label, key in (("generated rollout (glider.simulate)", "rollout_end_to_end_s"),
                       ("  of which the C call", "rollout_c_only_s"),
                       ("per-step loop of compiled calls", "python_compiled_loop_s"),
                       ("per-step loop of CasADi VM calls (DM in/out)", "casadi_vm_loop_s"),
                       (f"NumPy/SciPy (solve_ivp; measured on {r['numpy_scipy_measured_on_s']:.0f} s, "
                        "scaled)", "numpy_scipy_s")):
        print(f"| {label} | {1e3 * r[key]:,.1f} | {r[key] / r['rollout_end_to_end_s']:,.1f}x |")
    print(f"\nBound: {r['step_instructions']} instructions per step x {ns_per_instruction:.3f} ns "
          f"per instruction (C-alone calls above) x {r['steps']} steps = {1e3 * bound_s:.1f} ms; "
          f"the rollout's C call takes {r['rollout_c_only_s'] / bound_s:.2f}x the bound, end to end "
          f"{r['rollout_end_to_end_s'] / bound_s:.2f}x.")
    print("\nField conditions: one 300 s spiral, paper's law, end to end (median after warm-up); "
          "the field run has a sheared tidal current, the vehicle's actuator dynamics and, with the "
          "observer, slow, late, quantised sensors:\n\n| loop | ideal (ms) | field (ms) | field / ideal "
          "| instructions per step ideal / field |\n|---|---:|---:|---:|---:|")
    for loop, f in field.items():
        print(f"| {loop} | {1e3 * f['ideal_s']:.1f} | {1e3 * f['field_s']:.1f} | {f['ratio']:.2f}x "
              f"| {f['step_instructions']['ideal']} / {f['step_instructions']['field']} |")
    print(f"\nBatch: 1000 perturbed spiral rollouts on 2 threads in {batch['seconds_2_threads']:.1f} s "
          f"({batch['rollouts_per_s_2_threads']:.0f}/s; 1 thread: "
          f"{batch['rollouts_per_s_1_thread']:.0f}/s).")
    print("\nMission: the two-hour lake survey (glider/data/missions/lake-survey.toml), end to end "
          "(median after warm-up):\n\n| control rate | mission (h) | periods | end to end (s) | "
          "C rollout (s) | ns per period | instructions per period |\n|---|---:|---:|---:|---:|---:|---:|")
    for label, mm in missions.items():
        print(f"| {label} | {mm['mission_hours']:.2f} | {mm['steps']} | {mm['end_to_end_s']:.2f} | "
              f"{mm['c_only_s']:.2f} | {mm['ns_per_period_c']:,.0f} | {mm['step_instructions']} |")
    e = engines
    print(f"\nEngines: {e['runs']} spiral rollouts in tasks of {e['batch_size']} (median of 3, "
          f"alternated): 2 threads {e['threads_per_s']:.1f}/s, LocalCluster of 2 worker processes "
          f"{e['dask_per_s']:.1f}/s ({100 * e['dask_vs_threads']:.0f} % of threads); Dask overhead "
          f"{e['noop_task_ms']:.2f} ms per no-op task, {e['dask_overhead_per_task_ms']:.0f} ms per "
          "campaign task (wall x workers - compute, start and tail included).")
    o = overhead
    print(f"Python per rollout around the C call: state feedback {o['state_before_ms']:.2f} ms before "
          f"campaigns, {o['state_now_ms']:.2f} ms now; three observer loops {o['observer_before_ms']:.2f}"
          f" -> {o['observer_now_ms']:.2f} ms.")
    print(f"NumPy/SciPy baseline vs rollout over 15 s: max state difference "
          f"{r['numpy_vs_rollout_max_state_difference_15s']:.2e}")
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps({"machine": machine(), "calls": calls, "runs": runs,
                                     "field": field, "batch": batch, "missions": missions,
                                     "engines": engines, "case_overhead": overhead},
                                    indent=1) + "\n")
    print(f"\nwrote {args.json} in {time.time() - started:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
