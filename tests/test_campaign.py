"""Campaigns: the engines agree bitwise (threads, LocalCluster worker processes, batch sizes), the
store's schema follows case_metrics, a killed campaign resumes to the uninterrupted store, an
unfinished store is never read as finished, and the report's sensitivity estimators are right."""

from __future__ import annotations

import dataclasses
import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import glider
import glider.batch as batch
from glider._data import packaged_path
from glider.batch import CaseRunner, SweepSpec, case_options, make_case, nominal_start, run_sweep
from glider.campaign import MemorySink, run_campaign
from glider.cli import main as cli_main
from glider.errors import OutputBusyError, StoreError
from glider.field import Current
from glider.loops import LoopSpec
from glider.metrics import error_components, tracking_summary
from glider.outputs import JOURNAL, RUN_MANIFEST, OutputDir
from glider.scenario import load_scenario
from glider.store import STORE_NAME, done_cases, open_store, read_record, store_digest

ROOT = Path(__file__).resolve().parents[1]
LOOPS = (LoopSpec("bc", "exact"), LoopSpec("bc", "exact", "observer"),
         LoopSpec("pid", None, "observer", "paper"))
SPEC = SweepSpec(scenario="spiral", runs=14, seed=11, duration=160.0, loops=LOOPS,
                 start_offset_std={"x": 0.5, "psi": 0.2}, params_rel_std={"m1": 0.05, "m3": 0.05},
                 params_follow={"m_rb": "m1"}, actuators="vehicle", current_speed=(0.0, 0.05))
"""Small, but through every path: state and observer feedback (two observer loops share a case's
noise), the field loop (random current, actuator dynamics), perturbed starts and plant."""
SPEC_TOML = """scenario = "spiral"
runs = {runs}
seed = 5
duration = 160.0
controllers = ["bc-exact", "pid-paper"]
[start_offset_std]
x = 0.5
[params_rel_std]
m3 = 0.05
"""


def _arrays(folder) -> dict:
    data = open_store(folder)
    return {name: data[name].values for name in data.variables if name not in ("batch", "batch_done")}


def _assert_same(a: dict, b: dict) -> None:
    assert a.keys() == b.keys()
    for name in a:
        assert a[name].dtype == b[name].dtype, name
        np.testing.assert_array_equal(a[name], b[name], err_msg=name)


@pytest.fixture(scope="module")
def reference_store(tmp_path_factory, params):
    """SPEC on two threads, batches of 4 cases, with trajectories."""
    folder = tmp_path_factory.mktemp("campaign") / "threads"
    run_sweep(SPEC, params=params, workers=2, progress=False, store=folder, batch_size=4,
              trajectory_every=2.0)
    return folder


@pytest.fixture(scope="module")
def cluster():
    pytest.importorskip("distributed")
    from glider.campaign import close, connect

    client = connect("local", workers=2)       # real worker processes
    yield client
    close(client)


def test_case_inputs_record_every_draw(params):
    scen = load_scenario("spiral")
    x_start = nominal_start(params, scen)
    case = make_case(SPEC, params, x_start, 3)
    assert list(case.inputs) == ["offset.x", "offset.psi", "factor.m1", "factor.m3", "current.speed",
                                 "current.heading"]
    assert case.start[0] == x_start[0] + case.inputs["offset.x"]
    assert case.start[5] == x_start[5] + case.inputs["offset.psi"]
    assert case.plant_params.m3 == params.m3 * case.inputs["factor.m3"]
    speed, heading = case.inputs["current.speed"], case.inputs["current.heading"]
    assert 0 <= speed <= 0.05 and 0 <= heading < 2 * math.pi
    assert case.current == Current((speed * math.cos(heading), speed * math.sin(heading), 0.0))
    again = make_case(SPEC, params, x_start, 3)
    assert again.inputs == case.inputs
    assert make_case(SPEC, params, x_start, 4).inputs != case.inputs


def test_tracking_summary_is_the_error_components_formula(params):
    """The sweep's summary, computed on the samples it needs, equals the full-array formula
    bitwise: state and observer runs, a run shorter than the transient, a diverged run."""
    runs = [glider.simulate("spiral", "bc-exact", params=params, duration=170.0),
            glider.simulate("arbitrary", "pid-paper+obs", params=params, duration=200.0),
            glider.simulate("spiral", "bc-simplified", params=params, duration=20.0),
            glider.simulate("spiral", "bc-exact", params=params, duration=170.0,
                            plant_params=params.replace(J2=params.J2 * 1e-3))]
    for result in runs:
        comps = error_components(result)
        after = result.t > 150.0
        expected = {"final_rho_e": float(comps[-1, 4]),
                    "rms_after_rho_e": float(np.sqrt(np.mean(comps[after, 4] ** 2))) if after.any()
                    else math.nan,
                    "rms_after_z_e": float(np.sqrt(np.mean(comps[after, 2] ** 2))) if after.any()
                    else math.nan}
        got = tracking_summary(result)
        for key, value in expected.items():
            assert got[key] == value or (math.isnan(got[key]) and math.isnan(value)), (key, result.status)
    assert runs[3].status == "diverged" or np.isfinite(tracking_summary(runs[3])["final_rho_e"])


def test_batches_equal_single_simulations(params):
    """The batch runner (shared schedules, a case's noise shared by its observer loops) gives
    each run's metrics bitwise as glider.simulate does for that case alone."""
    runner = CaseRunner(SPEC, params)
    result = runner.batch(5, 8)
    for row, index in enumerate(range(5, 8)):
        case = runner.case(index)
        options = case_options(SPEC, params, case)
        for col, loop in enumerate(LOOPS):
            single = glider.simulate("spiral", loop, params=params, duration=SPEC.duration,
                                     plant_params=case.plant_params, start=case.start,
                                     current=case.current, actuators="vehicle",
                                     sensors=options.sensors)
            expected = batch.case_metrics(case, single)
            for key, value in expected.items():
                assert result.metrics[key][row, col] == value, (index, loop.label, key)
    assert result.metrics["final_rho_e"][0, 1] != result.metrics["final_rho_e"][0, 0]


def test_engines_agree_bitwise(reference_store, cluster, tmp_path, params):
    """Threads (1 or 2, any batch size, in memory or stored) and a LocalCluster of two worker
    processes give the same results, bitwise, trajectories included."""
    reference = _arrays(reference_store)
    assert np.isfinite(reference["final_rho_e"]).all()
    assert np.isfinite(reference["trajectory"]).all()
    run_sweep(SPEC, params=params, workers=1, progress=False, store=tmp_path / "one", batch_size=14,
              trajectory_every=2.0)
    run_sweep(SPEC, params=params, progress=False, store=tmp_path / "dask", client=cluster,
              batch_size=3, trajectory_every=2.0)
    for other in ("one", "dask"):
        _assert_same(reference, _arrays(tmp_path / other))
        assert store_digest(tmp_path / other) == store_digest(reference_store)
    memory = run_sweep(SPEC, params=params, workers=2, progress=False, batch_size=5)
    on_cluster = run_sweep(SPEC, params=params, progress=False, client=cluster, batch_size=1)
    for key in batch.METRICS:
        for j, loop in enumerate(LOOPS):
            np.testing.assert_array_equal(memory.metrics[key][loop], reference[key][:, j])
            np.testing.assert_array_equal(on_cluster.metrics[key][loop], reference[key][:, j])
    workers = set(cluster.run(os.getpid).values())
    assert os.getpid() not in workers and len(workers) == 2


def test_a_killed_worker_process_is_replaced_and_the_results_do_not_change(reference_store, cluster,
                                                                          tmp_path, params):
    pids = list(cluster.run(os.getpid).values())
    killed = []

    def kill_one(result):
        if not killed:
            os.kill(pids[0], signal.SIGKILL)
            killed.append(pids[0])

    run_campaign(SPEC, tmp_path / "survivor", params=params, client=cluster, batch_size=2,
                 trajectory_every=2.0, progress=False, on_batch=kill_one)
    assert killed
    assert store_digest(tmp_path / "survivor") == store_digest(reference_store)


def test_store_schema(reference_store, params):
    data = open_store(reference_store)
    record = data.attrs["glider_campaign"]
    metrics = list(batch.METRICS)
    assert record["metrics"] == metrics and record["complete"] is True
    assert record["inputs"] == list(make_case(SPEC, params, nominal_start(params, load_scenario("spiral")),
                                              0).inputs)
    assert record["batch_size"] == 4 and record["batches"] == 4 and record["runs"] == 14
    assert record["loops"] == [lp.label for lp in LOOPS]
    assert record["spec"]["params_rel_std"] == {"m1": 0.05, "m3": 0.05}
    assert record["vehicle"]["values"]["m3"] == params.m3
    assert set(record["versions"]) == {"glider", "code", "numpy", "generated"}
    assert record["digest"] == store_digest(reference_store)
    for key in metrics:
        assert data[key].dims == ("case", "loop") and data[key].dtype == np.float64
        assert data[key].attrs["long_name"] == batch.METRICS[key][0]
    assert data["inputs"].dims == ("case", "input")
    assert data["input"].values.tolist() == record["inputs"]
    assert data["trajectory"].dims == ("case", "loop", "time", "signal")
    assert data["signal"].values.tolist() == list(batch.TRAJECTORY_SIGNALS)
    np.testing.assert_array_equal(data["time"].values, np.arange(81) * 2.0)
    assert data["loop"].values.tolist() == record["loops"]
    assert (data["batch_done"].values == 1).all()
    # plain xarray reads the same store, with labels
    plain = xr.open_zarr(reference_store / STORE_NAME, consolidated=False)
    np.testing.assert_array_equal(plain["final_rho_e"].sel(loop="bc-exact+obs").values,
                                  data["final_rho_e"].values[:, 1])
    assert float(plain["inputs"].sel(case=3, input="factor.m3")) == \
        make_case(SPEC, params, nominal_start(params, load_scenario("spiral")), 3).inputs["factor.m3"]
    manifest = json.loads((reference_store / RUN_MANIFEST).read_text())
    assert manifest["campaign"]["digest"] == record["digest"]


def test_the_schema_follows_case_metrics(monkeypatch, tmp_path, params, capsys):
    """A new metric key reaches the store and the report without schema code."""
    original = batch.case_metrics

    def more(case, result):
        return {**original(case, result), "max_abs_z_e": float(np.nanmax(np.abs(result.errors[:, 2])))}

    monkeypatch.setattr(batch, "case_metrics", more)
    spec = dataclasses.replace(SPEC, runs=3, loops=LOOPS[:1])
    run_sweep(spec, params=params, progress=False, store=tmp_path / "more")
    data = open_store(tmp_path / "more")
    assert data.attrs["glider_campaign"]["metrics"] == [*batch.METRICS, "max_abs_z_e"]
    assert np.isfinite(data["max_abs_z_e"].values).all()
    assert cli_main(["report", str(tmp_path / "more")]) == 0
    assert "max_abs_z_e" in (tmp_path / "more" / "report" / "sweep.md").read_text()


def _stored_batches(folder: Path) -> int:
    """The batches whose done flag is written: its chunk file, ``c/<batch>``; not the temporary file
    (``c/<batch>.<hex>.partial``) that zarr writes it through, which a kill can leave behind."""
    return sum(1 for f in (folder / STORE_NAME / "batch_done" / "c").glob("[0-9]*") if f.name.isdigit())


def test_resume_after_the_campaign_process_is_killed(tmp_path, params, capsys):
    """SIGKILL the running `glider sweep` once some batches are stored: the folder reads as
    unfinished everywhere; --resume computes only the missing batches; the final store equals an
    uninterrupted campaign's (and the report is the same)."""
    spec_file = tmp_path / "spec.toml"
    spec_file.write_text(SPEC_TOML.format(runs=160))
    folder = tmp_path / "killed"
    command = [sys.executable, "-m", "glider", "sweep", "--spec", str(spec_file), "--out", str(folder),
               "--batch-size", "4", "--no-progress"]
    process = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while not (folder / STORE_NAME).is_dir() or _stored_batches(folder) < 3:
        assert process.poll() is None and time.monotonic() < deadline, process.communicate()
        time.sleep(0.01)
    process.send_signal(signal.SIGKILL)
    process.wait()
    stored = _stored_batches(folder)
    assert 3 <= stored < 40, stored
    assert (folder / JOURNAL).is_file() and not (folder / RUN_MANIFEST).exists()
    assert read_record(folder)["complete"] is False
    with pytest.raises(StoreError, match="unfinished campaign"):
        open_store(folder)
    capsys.readouterr()
    assert cli_main(["report", str(folder)]) == 2
    assert "unfinished campaign" in capsys.readouterr().err
    assert cli_main(["report", str(folder), "--partial", "--out", str(tmp_path / "partial")]) == 0
    assert "PARTIAL STORE" in (tmp_path / "partial" / "sweep.md").read_text()
    assert cli_main(["sweep", "--spec", str(spec_file), "--out", str(folder), "--no-progress"]) == 2
    assert "--resume to continue" in capsys.readouterr().err
    stored = _stored_batches(folder)
    assert cli_main(["sweep", "--spec", str(spec_file), "--out", str(folder), "--resume",
                     "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert f"{(40 - stored) * 4 * 2} of {160 * 2} rollouts computed" in out
    assert not list((folder / STORE_NAME).rglob("*.partial"))
    assert not (folder / JOURNAL).exists() and (folder / RUN_MANIFEST).is_file()
    uninterrupted = tmp_path / "uninterrupted"
    assert cli_main(["sweep", "--spec", str(spec_file), "--out", str(uninterrupted), "--batch-size", "7",
                     "--no-progress"]) == 0
    assert store_digest(folder) == store_digest(uninterrupted)
    _assert_same(_arrays(folder), _arrays(uninterrupted))
    assert (folder / "sweep.md").read_text() == (uninterrupted / "sweep.md").read_text()


def test_a_terminals_ctrl_c_on_a_dask_sweep_is_one_line(tmp_path):
    """Ctrl-C from a terminal reaches the whole process group, the LocalCluster's workers too, each
    of which printed its traceback (some sixty lines) before the command's one line: the workers
    ignore SIGINT (glider._dask_worker), and the command alone says it was interrupted."""
    pytest.importorskip("distributed")
    spec = tmp_path / "s.toml"
    spec.write_text('scenario = "spiral"\nruns = 400\nseed = 3\ncontrollers = ["bc-simplified"]\n'
                    'duration = 60.0\n[start_offset_std]\nx = 0.5\n')
    out = tmp_path / "o"
    proc = subprocess.Popen([sys.executable, "-m", "glider", "sweep", "--spec", str(spec), "--out",
                             str(out), "--batch-size", "2", "--scheduler", "local", "--no-progress"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 120
    while not (out / STORE_NAME / "batch_done").exists() and time.monotonic() < deadline \
            and proc.poll() is None:
        time.sleep(0.1)
    assert proc.poll() is None, proc.communicate()
    os.killpg(proc.pid, signal.SIGINT)                   # as a terminal's Ctrl-C: every process
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == -signal.SIGINT, err
    assert err.strip().splitlines() == [f"glider: interrupted; {out} is incomplete (see {JOURNAL} there); "
                                        "rerun with --resume to compute only what is missing"], err


def _interrupted_campaign(folder: Path, params, batches: int):
    """A one-loop campaign in batches of 3, interrupted after ``batches`` batches: its spec and
    the batches stored."""
    spec = dataclasses.replace(SPEC, loops=LOOPS[:1])
    count = []

    def stop(result):
        count.append(result)
        if len(count) == batches:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_campaign(spec, folder, params=params, batch_size=3, progress=False, on_batch=stop)
    return spec, count


def test_an_interrupted_campaign_is_unfinished_and_resumes(tmp_path, params):
    folder = tmp_path / "c"
    spec, count = _interrupted_campaign(folder, params, 2)
    assert read_record(folder)["complete"] is False and (folder / JOURNAL).is_file()
    partial = open_store(folder, partial=True)
    assert int(partial["batch_done"].sum()) == 2
    stored = done_cases(partial)
    assert stored.sum() == 6 and set(np.flatnonzero(stored) // 3) == {r.start // 3 for r in count}
    assert np.isnan(partial["final_rho_e"].values[~stored]).all()
    assert np.isfinite(partial["final_rho_e"].values[stored]).all()
    # What a kill during zarr's write of a chunk leaves: the temporary file it writes through, named
    # like the chunk ("c/<batch>.<hex>.partial"); resuming removes it, the chunk is written again.
    leftover = folder / STORE_NAME / "batch_done" / "c" / "4.0123abcd.partial"
    leftover.write_bytes(b"\x01")
    computed = []
    run_campaign(spec, folder, params=params, resume=True, progress=False,
                 on_batch=lambda r: computed.append(r.start))
    assert len(computed) == 3 and set(computed).isdisjoint(r.start for r in count)
    assert not list((folder / STORE_NAME).rglob("*.partial"))
    complete = run_sweep(spec, params=params, progress=False, batch_size=3)
    np.testing.assert_array_equal(open_store(folder)["final_rho_e"].values[:, 0],
                                  complete.final_planar_error[LOOPS[0]])


def test_a_partial_read_while_a_batch_is_marked_done_sees_a_consistent_store(tmp_path, params,
                                                                               monkeypatch):
    """A report reading a store a sweep is still writing: a batch whose done flag is set after the
    reader took the arrays (here, the moment the last array is read) is not taken as done with
    its cases missing ('damaged ... rerun with --overwrite', which would destroy good results):
    the flags are read first."""
    import xarray as xr
    import zarr

    folder = tmp_path / "c"
    _, count = _interrupted_campaign(folder, params, 1)
    record = read_record(folder)
    later = next(b for b in range(record["batches"]) if b != count[0].start // 3)
    load = xr.DataArray.load

    def load_then_finish(self, **kwargs):
        out = load(self, **kwargs)
        if self.name == record["metrics"][-1]:           # the sweep marks a batch done meanwhile
            zarr.open_group(folder / STORE_NAME, mode="r+")["batch_done"][later] = 1
        return out

    monkeypatch.setattr(xr.DataArray, "load", load_then_finish)
    partial = open_store(folder, partial=True)
    assert done_cases(partial).sum() == 3 and int(partial["batch_done"].sum()) == 1


def test_a_store_is_not_mixed_with_another_campaign(tmp_path, params):
    spec = dataclasses.replace(SPEC, runs=4, loops=LOOPS[:1])
    folder = tmp_path / "c"
    run_campaign(spec, folder, params=params, batch_size=2, progress=False)
    before = store_digest(folder)
    with pytest.raises(StoreError, match="already holds a campaign"):
        run_campaign(spec, folder, params=params, progress=False)
    with pytest.raises(StoreError, match=r"its spec\.seed is 11, asked 12"):
        run_campaign(dataclasses.replace(spec, seed=12), folder, params=params, resume=True,
                     progress=False)
    with pytest.raises(StoreError, match=r"its vehicle\.values\.m1 is .*; the campaign flies vehicle "
                                         r"'default': resume with the same --vehicle"):
        run_campaign(spec, folder, params=params.replace(m1=params.m1 * 1.01), resume=True,
                     progress=False)
    with pytest.raises(StoreError, match="batches of 2 cases"):
        run_campaign(spec, folder, params=params, resume=True, batch_size=3, progress=False)
    with pytest.raises(StoreError, match="trajectory_every"):
        run_campaign(spec, folder, params=params, resume=True, trajectory_every=1.0, progress=False)
    assert store_digest(folder) == before and (folder / RUN_MANIFEST).is_file()
    # a scenario file edited between the runs: its content is recorded, not only its path
    own = tmp_path / "own.toml"
    text = packaged_path("scenarios/spiral.toml").read_text()
    own.write_text(text)
    mine = dataclasses.replace(spec, scenario=str(own))
    run_campaign(mine, tmp_path / "d", params=params, batch_size=2, progress=False)
    own.write_text(text.replace('description = "', 'description = "edited: ', 1))
    with pytest.raises(StoreError, match=r"its scenario\.description is"):
        run_campaign(mine, tmp_path / "d", params=params, resume=True, progress=False)
    with OutputDir(folder, ["holder"]) as _, pytest.raises(OutputBusyError, match="another glider run"):
        run_campaign(spec, folder, params=params, resume=True, progress=False)
    run_campaign(dataclasses.replace(spec, seed=12), folder, params=params, overwrite=True, progress=False)
    assert read_record(folder)["spec"]["seed"] == 12 and store_digest(folder) != before


def test_an_overwrite_stopped_part_way_leaves_no_claim_of_the_old_campaign(tmp_path, params,
                                                                            monkeypatch):
    """--overwrite withdraws the folder's manifest before the old store goes (it was deleted while
    the manifest still claimed it complete), and removes the old campaign's report in the default
    report/ (it described the old store and verified), the files its manifest lists and no
    others; an overwrite interrupted before its first batch leaves neither store nor manifest."""
    import glider.campaign as campaign

    spec = dataclasses.replace(SPEC, runs=4, loops=LOOPS[:1])
    folder = tmp_path / "c"
    run_campaign(spec, folder, params=params, batch_size=2, progress=False)
    assert cli_main(["report", str(folder)]) == 0 and (folder / "report" / RUN_MANIFEST).is_file()
    (folder / "report" / "my-notes.txt").write_text("kept")         # not the report's: stays
    other = tmp_path / "other"
    run_campaign(spec, other, params=params, batch_size=2, progress=False)
    assert cli_main(["report", str(other), "--out", str(other / "report")]) == 0
    (other / "report").rename(folder / "elsewhere")                  # not in report/: stays

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(campaign, "execute", interrupted)
    with pytest.raises(KeyboardInterrupt):
        run_campaign(dataclasses.replace(spec, seed=12), folder, params=params, overwrite=True,
                     progress=False)
    assert not (folder / RUN_MANIFEST).exists() and not (folder / STORE_NAME).exists()
    assert [p.name for p in (folder / "report").iterdir()] == ["my-notes.txt"]
    assert not list(folder.glob(".*.partial")) and (folder / "elsewhere" / RUN_MANIFEST).is_file()
    monkeypatch.undo()
    run_campaign(dataclasses.replace(spec, seed=12), folder, params=params, overwrite=True, progress=False)
    assert read_record(folder)["spec"]["seed"] == 12 and (folder / RUN_MANIFEST).is_file()


def test_memory_stays_flat(params):
    """The threads engine keeps a few batches in flight, whatever the campaign's length: the
    cases are made inside the tasks (none in this process) and only metrics come back."""
    spec = dataclasses.replace(SPEC, runs=40, duration=2.0, loops=LOOPS[:1], current_speed=None)
    sink = MemorySink(spec)
    seen, alive = [], []
    import gc

    def watch(result):
        gc.collect()
        alive.append(sum(isinstance(o, batch.BatchResult) for o in gc.get_objects()))
        seen.append(result.stop - result.start)

    run_campaign(spec, sink, params=params, workers=2, batch_size=1, progress=False, on_batch=watch)
    assert sum(seen) == 40 and max(alive) <= 2 * 2 + 1


def test_sensitivity_estimators_on_a_known_function():
    """Y = X1 + 0.5 X2 + 0.8 cos(2 pi X3) on uniform inputs: Spearman sees X1 and X2 (not the
    non-monotone X3); the first-order index gives each its share of the variance, also to an
    input with ties (X1 rounded down to fifths: the variance of its five bins' means), and is
    undefined for an input that no run varies."""
    from glider.report import sensitivity, sensitivity_table

    rng = np.random.default_rng(7)
    n = 20_000
    x = rng.uniform(size=(n, 4))
    y = x[:, 0] + 0.5 * x[:, 1] + 0.8 * np.cos(2 * np.pi * x[:, 2])
    var = np.array([1 / 12, 0.25 / 12, 0.64 / 2, 0.0])
    x = np.column_stack([x, np.floor(5 * x[:, 0]) / 5, np.ones(n)])
    binned = (1 / 12) * (1 - 1 / 25) / var.sum()
    data = xr.Dataset({"y": (("case", "loop"), y[:, None]), "diverged": (("case", "loop"), np.zeros((n, 1))),
                       "inputs": (("case", "input"), x), "batch_done": ("batch", np.ones(1, np.uint8))},
                      coords={"loop": ["bc-exact"], "input": ["a", "b", "c", "d", "e", "f"]},
                      attrs={"glider_campaign": {"metrics": ["y", "diverged"], "batch_size": n, "runs": n,
                                                 "spec": {"scenario": "synthetic", "seed": 7}}})
    rows = {r["input"]: r for r in sensitivity(data)}
    for name, share in zip("abcd", var / var.sum(), strict=True):
        assert abs(rows[name]["first_order"] - share) < 0.03, (name, rows[name], share)
    assert abs(rows["e"]["first_order"] - binned) < 0.03, (rows["e"], binned)
    assert math.isnan(rows["f"]["first_order"]) and math.isnan(rows["f"]["spearman"])
    assert rows["a"]["spearman"] > rows["b"]["spearman"] > 0.1
    assert abs(rows["c"]["spearman"]) < 0.03 and abs(rows["d"]["spearman"]) < 0.03
    table = sensitivity_table(data)
    assert table.index("| a |") < table.index("| b |")


def test_report_files(reference_store, tmp_path):
    assert cli_main(["report", str(reference_store), "--out", str(tmp_path / "r")]) == 0
    text = (tmp_path / "r" / "sweep.md").read_text()
    for word in ("final planar error rho_e", "depth error z_e RMS", "factor.m3", "current.heading", "p99"):
        assert word in text
    summary = json.loads((tmp_path / "r" / "sweep.json").read_text())
    assert summary["campaign"]["digest"] == store_digest(reference_store)
    for name in ("sweep_cdf.png", "sweep_sensitivity.png"):
        assert (tmp_path / "r" / name).stat().st_size > 20_000
    manifest = json.loads((tmp_path / "r" / RUN_MANIFEST).read_text())
    assert manifest["campaign"]["digest"] == summary["campaign"]["digest"]


@pytest.mark.parametrize("args, message", [
    (["sweep", "--spec", "docs/sweep_spiral.toml", "--scheduler", "nowhere"],
     "--scheduler must be 'local' or an address"),
    (["sweep", "--spec", "docs/sweep_spiral.toml", "--trajectories", "0"],
     "--trajectories: must be positive"),
    (["sweep", "--spec", "docs/sweep_spiral.toml", "--trajectories", "0.03", "--out", "{tmp}/o"],
     "--trajectories must be a positive multiple of the control period"),
    (["sweep", "--spec", "docs/sweep_spiral.toml", "--resume", "--overwrite"], "not allowed with"),
    (["sweep", "--spec", "docs/sweep_spiral.toml", "--batch-size", "0"], "--batch-size: must be a positive"),
    (["report", "{tmp}"], "holds no campaign store"),
])
def test_campaign_usage_errors_are_one_line(args, message, tmp_path, capsys):
    try:
        code = cli_main([a.replace("{tmp}", str(tmp_path)) for a in args])
    except SystemExit as exc:      # argparse's own checks
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2 and message in err and err.count("\n") == 1, err


def test_a_sweep_into_a_campaign_store_is_refused(reference_store, capsys):
    """--out names the campaign's folder; a folder inside its zarr store (the store itself, or a
    folder in it) is refused in one line before anything is written there."""
    from glider.store import STORE_NAME

    before = store_digest(reference_store)
    for out in (reference_store / STORE_NAME, reference_store / STORE_NAME / "more"):
        assert cli_main(["sweep", "--spec", "docs/sweep_spiral.toml", "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert "is inside the zarr store" in err and err.count("\n") == 1, err
    assert not (reference_store / STORE_NAME / "more").exists()
    assert store_digest(reference_store) == before


def test_without_dask_the_threads_engine_works_and_scheduler_says_what_to_install(tmp_path):
    """The package without the cluster extra: sweeps run on threads; --scheduler is one line."""
    spec = tmp_path / "s.toml"
    spec.write_text(SPEC_TOML.format(runs=2))
    script = ("import sys; sys.modules['distributed'] = None; sys.modules['dask'] = None\n"
              "from glider.cli import main\n"
              f"assert main(['sweep', '--spec', {str(spec)!r}, '--out', {str(tmp_path / 'a')!r}, "
              "'--no-progress']) == 0\n"
              f"sys.exit(main(['sweep', '--spec', {str(spec)!r}, '--out', {str(tmp_path / 'b')!r}, "
              "'--scheduler', 'local']))\n")
    done = subprocess.run([sys.executable, "-c", script], cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 2, done.stderr
    assert done.stderr.strip() == ("glider: error: --scheduler local needs Dask: pip install "
                                   "'glider[cluster]'")
    assert (tmp_path / "a" / RUN_MANIFEST).is_file() and not (tmp_path / "b").exists()


def test_report_refuses_a_damaged_store_and_the_sweeps_own_folder(reference_store, tmp_path, capsys):
    """A chunk file of a metric lost from a finished store (it would read as NaN, and the
    percentiles would come from the other cases) is found by the record's digest; a report into
    the campaign's own folder, which would replace the sweep's record, is refused."""
    import shutil

    from glider.store import STORE_NAME

    copy = tmp_path / "copy"
    shutil.copytree(reference_store, copy)
    assert cli_main(["report", str(copy), "--out", str(copy)]) == 2
    assert "is the campaign's folder" in capsys.readouterr().err
    chunk = sorted((copy / STORE_NAME / "tv_m0" / "c").rglob("*"))
    chunk = [c for c in chunk if c.is_file()][0]
    chunk.unlink()
    assert cli_main(["report", str(copy), "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err
    assert "differ from the digest its record holds" in err and err.count("\n") == 1, err
    assert not (tmp_path / "r").exists()


def test_sensor_seeds_are_distinct_across_seeds_and_kept_below_the_stride():
    """seed * 100003 + index made seed 0's case 100003 seed 1's case 0 (the same noise in two
    campaigns that the runs limit tells a user to split by seed); cases from the stride on get
    their own stream, and every case below it keeps the seed it had (the stored campaigns')."""
    from glider.batch import SEED_STRIDE, case_seed, sensor_seed

    assert sensor_seed(3, 4) == 3 * 100_003 + 4 and sensor_seed(0, SEED_STRIDE - 1) == SEED_STRIDE - 1
    pairs = [(s, i) for s in range(3) for i in (0, 1, SEED_STRIDE - 1, SEED_STRIDE, SEED_STRIDE + 1,
                                                 2 * SEED_STRIDE)]
    seeds = [sensor_seed(s, i) for s, i in pairs]
    assert len(set(seeds)) == len(pairs)
    assert all(sensor_seed(s, i) > 2**64 for s, i in pairs if i >= SEED_STRIDE or s == i == 0)
    # seed 0's case 0: its sensor stream is not its perturbation draw's (it was, bitwise)
    drawn = np.random.default_rng(case_seed(0, 0)).standard_normal(4)
    assert not np.array_equal(np.random.default_rng(sensor_seed(0, 0)).standard_normal(4), drawn)
    assert np.array_equal(np.random.default_rng(0).standard_normal(4), drawn)


def test_a_case_mask_must_be_one_bool_per_case(tmp_path, params):
    """percentiles' cases and write_report's feasible are one bool per case: case indices had
    been cast to bool (dropping case 0) and "yes" or nan counted every case as feasible."""
    from glider.report import percentiles, write_report

    spec = dataclasses.replace(SPEC, runs=4, loops=LOOPS[:1])
    run_campaign(spec, tmp_path / "c", params=params, batch_size=2, progress=False)
    data = open_store(tmp_path / "c")
    for bad in (np.arange(4), ["yes"] * 4, [math.nan] * 4, np.ones(3, bool)):
        with pytest.raises(glider.ArgumentError, match="cases must be one bool per case"):
            percentiles(data, bad)
    with pytest.raises(glider.ArgumentError, match="feasible must be one bool per case"):
        with OutputDir(tmp_path / "r", ["test"]) as out:
            write_report(data, out, feasible="yes")
    some = np.array([True, False, True, True])
    assert percentiles(data, some)[0]["runs"] == 3


def test_the_store_functions_name_what_they_were_given(tmp_path):
    """store_digest of a folder without a store is a StoreError (FileNotFoundError), open_store of
    a number names the argument (TypeError), done_cases of a path names what it needs
    (AttributeError)."""
    from glider.errors import ArgumentTypeError

    with pytest.raises(StoreError, match="holds no campaign store"):
        store_digest(tmp_path)
    with pytest.raises(ArgumentTypeError, match="store must be a name or a file path"):
        open_store(5)
    with pytest.raises(ArgumentTypeError, match="data must be a campaign store from open_store"):
        done_cases(str(tmp_path))
