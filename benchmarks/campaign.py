"""`make bench-campaign`: a 10^5-rollout campaign on the thread engine and on a LocalCluster of
worker processes, on the same machine, one after the other; then the same campaign through
`glider sweep --scheduler local`, killed at a random time and resumed.

Measures the runs per second of each engine, the per-task overhead of the Dask engine (from the
workers' own compute time against the wall time, and from no-op tasks), the driver's time per
stored batch, the memory of the driver and the workers along the campaign, and checks that every
store has the same results (digest). Not a test: nothing here asserts a speed. About 45 minutes on
2 cores for 10^5 runs (--runs for a shorter check).
"""

from __future__ import annotations

import argparse
import json
import os
import random
import shutil
import signal
import statistics
import subprocess
import sys
import time
from pathlib import Path

from glider.batch import load_sweep_spec
from glider.campaign import close, connect, default_batch_size, run_campaign
from glider.params import load_params
from glider.store import STORE_NAME, CampaignStore, read_record, store_digest

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent


def rss_mb(pid: int | None = None) -> float:
    """Resident memory of a process (MB), from /proc."""
    for line in Path(f"/proc/{pid or 'self'}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def system_busy_s() -> float:
    """CPU seconds the whole machine has been busy (all cores, from /proc/stat)."""
    fields = Path("/proc/stat").read_text().splitlines()[0].split()[1:]
    user, nice, system, _idle, _iowait, irq, softirq, steal = (int(v) for v in fields[:8])
    return (user + nice + system + irq + softirq + steal) / os.sysconf("SC_CLK_TCK")


def wait_quiet(limit_s: float = 1800.0, load: float = 0.3) -> float:
    """Wait (up to ``limit_s``) until the 1-minute load average is below ``load``: the machine
    may be shared. Returns the load average when starting."""
    t0 = time.monotonic()
    while os.getloadavg()[0] > load and time.monotonic() - t0 < limit_s:
        time.sleep(10)
    return os.getloadavg()[0]


class Probe:
    """on_batch hook: the workers' compute time, the batches' hosts, memory every 10 %."""

    def __init__(self, batches: int, client=None) -> None:
        self.batches, self.client = batches, client
        self.compute, self.workers, self.memory, self.count = 0.0, set(), [], 0
        self.started = time.perf_counter()

    def __call__(self, result) -> None:
        self.count += 1
        self.compute += result.seconds
        self.workers.add(result.worker)
        if self.count == 1 or self.count % max(1, self.batches // 10) == 0 or self.count == self.batches:
            entry = {"batches": self.count, "seconds": time.perf_counter() - self.started,
                     "driver_mb": rss_mb()}
            if self.client is not None:
                entry["workers_mb"] = sorted(self.client.run(rss_mb).values())
            self.memory.append(entry)


WRITES: list[float] = []
"""Seconds of every CampaignStore.write (the driver's cost per stored batch)."""
_write = CampaignStore.write


def _timed_write(self, result):
    t0 = time.perf_counter()
    _write(self, result)
    WRITES.append(time.perf_counter() - t0)


CampaignStore.write = _timed_write


def engine_run(spec, params, folder: Path, client=None, workers: int = 2) -> dict:
    shutil.rmtree(folder, ignore_errors=True)
    batches = -(-spec.runs // default_batch_size(spec))
    probe = Probe(batches, client)
    WRITES.clear()
    writes = WRITES
    load = wait_quiet()
    busy0, own0 = system_busy_s(), time.process_time()
    workers0 = client.run(time.process_time) if client is not None else {}
    t0 = time.perf_counter()
    run_campaign(spec, folder, params=params, workers=workers, client=client, progress=False,
                 on_batch=probe)
    wall = time.perf_counter() - t0
    driver_cpu = time.process_time() - own0
    workers_cpu = (sum(v - workers0.get(k, 0.0) for k, v in client.run(time.process_time).items())
                   if client is not None else 0.0)
    others = (system_busy_s() - busy0 - driver_cpu - workers_cpu) / wall
    rollouts = spec.runs * len(spec.loops)
    slots = workers if client is None else sum(client.nthreads().values())
    return {"seconds": wall, "rollouts": rollouts, "rollouts_per_s": rollouts / wall,
            "batches": batches, "batch_size": default_batch_size(spec),
            "worker_compute_s": probe.compute, "slots": slots,
            "busy_fraction": probe.compute / (wall * slots),
            "overhead_per_task_s": (wall * slots - probe.compute) / batches,
            "driver_write_ms_median": 1e3 * statistics.median(writes),
            "driver_write_ms_total": 1e3 * sum(writes),
            "memory": probe.memory, "processes": sorted(probe.workers),
            "load_at_start": load, "driver_cpu_s": driver_cpu, "workers_cpu_s": workers_cpu,
            "driver_cpu_ms_per_batch": 1e3 * driver_cpu / batches if client is not None else None,
            "other_processes_cpu_per_s": others,
            "digest": store_digest(folder)}


def noop(x):
    return x


def task_overhead(client, tasks: int = 2000) -> float:
    """Seconds per no-op task through the scheduler (submit to result, on all workers)."""
    client.gather(client.map(noop, range(100), pure=False))
    t0 = time.perf_counter()
    client.gather(client.map(noop, range(tasks), pure=False))
    return (time.perf_counter() - t0) / tasks


def kill_and_resume(spec_file: Path, runs: int, folder: Path, expected_s: float, seed: int) -> dict:
    """`glider sweep --scheduler local` killed (SIGKILL, whole process group) at a random time,
    then `--resume`."""
    shutil.rmtree(folder, ignore_errors=True)
    spec = folder.parent / "kill_spec.toml"
    spec.write_text(spec_file.read_text().replace("runs = 100000", f"runs = {runs}"))
    command = [sys.executable, "-m", "glider", "sweep", "--spec", str(spec), "--out", str(folder),
               "--scheduler", "local", "--workers", "2", "--no-progress"]
    at = random.Random(seed).uniform(0.1, 0.9) * expected_s
    process = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               start_new_session=True)
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < at and process.poll() is None:
        time.sleep(0.2)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    record = read_record(folder)
    stored = int(sum(1 for _ in (folder / STORE_NAME / "batch_done" / "c").glob("[0-9]*")))
    t1 = time.perf_counter()
    resumed = subprocess.run([*command, "--resume"], cwd=ROOT, capture_output=True, text=True)
    return {"killed_after_s": at, "batches_stored_at_kill": stored, "batches": record["batches"],
            "complete_at_kill": record["complete"], "resume_seconds": time.perf_counter() - t1,
            "resume_exit": resumed.returncode, "resume_says": resumed.stdout.strip().splitlines()[-1:],
            "digest": store_digest(folder) if resumed.returncode == 0 else None}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", type=Path, default=HERE / "campaign_spiral.toml")
    parser.add_argument("--runs", type=int, default=None, help="override the spec's runs")
    parser.add_argument("--scratch", type=Path, default=ROOT / "out" / "bench-campaign")
    parser.add_argument("--json", type=Path, default=ROOT / "results" / "bench_campaign.json")
    parser.add_argument("--seed", type=int, default=16, help="seeds the kill time")
    args = parser.parse_args()
    spec = load_sweep_spec(args.spec)
    if args.runs:
        spec = type(spec)(**{**vars(spec), "runs": args.runs})
    params = load_params()
    args.scratch.mkdir(parents=True, exist_ok=True)
    out = {"runs": spec.runs, "loops": [lp.label for lp in spec.loops], "cpus": os.cpu_count()}
    print(f"{spec.runs} runs x {len(spec.loops)} loop(s), batches of {default_batch_size(spec)} cases",
          flush=True)
    out["threads"] = engine_run(spec, params, args.scratch / "threads")
    print(f"threads: {out['threads']['rollouts_per_s']:.1f} rollouts/s", flush=True)
    t0 = time.perf_counter()
    client = connect("local", 2)
    out["cluster_start_s"] = time.perf_counter() - t0
    try:
        out["noop_task_s"] = task_overhead(client)
        out["dask"] = engine_run(spec, params, args.scratch / "dask", client=client)
    finally:
        close(client)
    print(f"dask: {out['dask']['rollouts_per_s']:.1f} rollouts/s", flush=True)
    out["dask_vs_threads"] = out["dask"]["rollouts_per_s"] / out["threads"]["rollouts_per_s"]
    out["same_results"] = out["dask"]["digest"] == out["threads"]["digest"]
    out["kill"] = kill_and_resume(args.spec, spec.runs, args.scratch / "killed",
                                  out["dask"]["seconds"], args.seed)
    out["kill"]["same_results"] = out["kill"]["digest"] == out["threads"]["digest"]
    args.json.parent.mkdir(parents=True, exist_ok=True)
    args.json.write_text(json.dumps(out, indent=1) + "\n")
    t, d, k = out["threads"], out["dask"], out["kill"]
    print("\n| engine | rollouts | wall (s) | rollouts/s | workers busy | overhead per task (ms) | "
          "store write per batch, median wall (ms) | driver CPU per batch (ms) | driver RSS first / "
          "last batch (MB) | other processes (CPU s/s) |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for name, r in (("threads (2)", t), ("LocalCluster (2 processes)", d)):
        cpu = "-" if r["driver_cpu_ms_per_batch"] is None else f"{r['driver_cpu_ms_per_batch']:.1f}"
        print(f"| {name} | {r['rollouts']} | {r['seconds']:.0f} | {r['rollouts_per_s']:.1f} "
              f"| {100 * r['busy_fraction']:.1f} % | {1e3 * r['overhead_per_task_s']:.1f} "
              f"| {r['driver_write_ms_median']:.1f} | {cpu} | {r['memory'][0]['driver_mb']:.0f} / "
              f"{r['memory'][-1]['driver_mb']:.0f} | {r['other_processes_cpu_per_s']:.2f} |")
    print(f"\nLocalCluster / threads: {100 * out['dask_vs_threads']:.1f} %; same results: "
          f"{out['same_results']}; cluster start {out['cluster_start_s']:.1f} s; no-op task "
          f"{1e3 * out['noop_task_s']:.2f} ms")
    print(f"workers' RSS along the campaign (MB): {[m.get('workers_mb') for m in d['memory']]}")
    print(f"killed after {k['killed_after_s']:.0f} s with {k['batches_stored_at_kill']} of {k['batches']} "
          f"batches stored; resume: {k['resume_says']} in {k['resume_seconds']:.0f} s; final store "
          f"equals the uninterrupted one: {k['same_results']}")
    print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
