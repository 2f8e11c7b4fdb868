"""Campaign stores: a sweep's results in a chunked Zarr store, written as its batches finish,
resumable, and never taken for complete when it is not.

A campaign folder (``glider sweep --out DIR``, ``run_sweep(..., store=DIR)``) holds:

- ``campaign.zarr/``: the store, one chunk per batch along ``case`` (read it with
  :func:`open_store`, or ``xarray.open_zarr(DIR / "campaign.zarr", consolidated=False)``);
- ``glider-run.incomplete`` while the campaign runs or after it was interrupted, and
  ``glider-run.json`` written last (:mod:`glider.outputs`); the folder is locked while a campaign
  runs in it, so a second one is refused.

The store's schema follows the data, not code here:

- coordinates ``case`` (0 .. runs - 1), ``loop`` (the loops' labels), ``input`` (the keys of
  :attr:`glider.batch.Case.inputs`), ``batch``; with trajectories also ``time`` (s) and
  ``signal`` (:data:`glider.batch.TRAJECTORY_SIGNALS`);
- one float64 variable ``(case, loop)`` per key of :func:`glider.batch.case_metrics`, with its
  ``long_name`` and ``units`` (:data:`glider.batch.DESCRIPTIONS`); NaN where not yet computed;
- ``inputs (case, input)``: every case's draws; ``trajectory (case, loop, time, signal)`` if asked
  for; ``batch_done (batch)``: 1 once a batch's chunks are all written (written after them);
- attribute ``glider_campaign``: the sweep, the vehicle, the versions, the batch size, the
  metric and input keys, ``complete`` (false until every batch is stored) and, once complete,
  ``digest``, the SHA-256 of the results (independent of the batch size).

Each chunk file is written atomically by Zarr, and a batch is marked done only after its chunks,
so a campaign killed at any moment resumes by recomputing exactly the batches not marked done.
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import json
import math
import shutil
import time
import uuid
from pathlib import Path

import numpy as np

from ._checks import check_path
from .batch import DESCRIPTIONS, TRAJECTORY_SIGNALS, BatchResult, SweepSpec, library_version
from .errors import ArgumentTypeError, StoreError
from .loops import LoopSpec
from .params import Params

STORE_NAME = "campaign.zarr"
FORMAT = 1
"""Version of the store's layout."""
ATTRIBUTE = "glider_campaign"
UNCHANGING = ("spec", "vehicle", "scenario", "versions", "trajectory_every")
"""What a resumed campaign must share with its store."""


def _jsonable(value):
    """A JSON-able form of a sweep's or vehicle's fields (loops by label, dataclasses by field)."""
    if isinstance(value, LoopSpec):
        return value.label
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: _jsonable(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (tuple, list)):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    return value


def describe(spec: SweepSpec, params: Params, trajectory_every: float | None) -> dict:
    """What a campaign is: its sweep, the nominal vehicle, the versions that make it reproducible.

    Parameters
    ----------
    spec : SweepSpec
        The sweep (every field, so a new field of the spec is recorded without code here).
    params : Params
        The nominal vehicle.
    trajectory_every : float or None
        Seconds between stored trajectory samples.
    """
    from .scenario import load_scenario

    vehicle = {"name": params.name, "configuration": params.configuration,
               "values": dict(params.values),
               "limits": dict(zip(params.limits.names, params.limits.bounds, strict=True)),
               "actuators": params.actuators}
    # the scenario as loaded (a file's content, its profile CSV's too), not only its name or path
    scenario = {k: v for k, v in _jsonable(load_scenario(spec.scenario)).items() if k != "source"}
    return json.loads(json.dumps({"spec": _jsonable(spec), "vehicle": _jsonable(vehicle),
                                  "scenario": scenario,
                                  "versions": library_version(),
                                  "trajectory_every": trajectory_every}))


def _store_path(path: str | Path) -> Path:
    check_path(path, "store")
    path = Path(path)
    return path if path.name.endswith(".zarr") else path / STORE_NAME


def _short(value) -> str:
    text = json.dumps(value, sort_keys=True)
    return text if len(text) <= 100 else text[:97] + "..."


def _difference(stored, asked, key: str) -> tuple[str, object, object]:
    """The first dotted key where two records differ, and both values there."""
    if isinstance(stored, dict) and isinstance(asked, dict):
        for name in sorted(set(stored) | set(asked)):
            if stored.get(name) != asked.get(name):
                return _difference(stored.get(name), asked.get(name), f"{key}.{name}")
    return key, stored, asked


class CampaignStore:
    """The store of a campaign folder, as one campaign run writes it.

    Made by :meth:`prepare`; the Zarr store itself is created when the first batch arrives (its
    schema is that batch's keys), in a temporary folder renamed into place when complete.

    Parameters
    ----------
    folder : Path
        The campaign folder.
    plan : glider.campaign.Plan
        The campaign.
    meta : dict
        :func:`describe` of it.
    """

    def __init__(self, folder: Path, plan, meta: dict) -> None:
        self.folder = Path(folder)
        self.path = self.folder / STORE_NAME
        self.plan = plan
        self.meta = meta
        self._group = None
        self._done = None
        self.replaces = False
        """Whether an earlier store is to be replaced (``overwrite``): :meth:`clear` removes it
        once the folder's manifest is withdrawn."""

    def clear(self) -> None:
        """Remove the earlier store this campaign replaces (moved out of the way at once, then
        deleted: an interrupt leaves debris that the next run removes), and the report of it that
        ``glider report`` wrote into the default ``report/`` (:func:`_remove_report_of`). Called
        after the folder's manifest is withdrawn (:meth:`glider.outputs.OutputDir.start`), so
        that a kill part-way never leaves a manifest claiming a store that is gone."""
        import secrets

        if not self.replaces:
            return
        if self.path.exists():
            debris = self.folder / f".{STORE_NAME}.{secrets.token_hex(6)}.partial"
            self.path.rename(debris)
            shutil.rmtree(debris)
        _remove_report_of(self.folder / "report", self.path)
        self.replaces = False

    @classmethod
    def prepare(cls, folder: str | Path, spec: SweepSpec, params: Params, batch_size: int | None,
                trajectory_every: float | None, resume: bool = False,
                overwrite: bool = False) -> CampaignStore:
        """Check what the (locked) folder holds against the campaign asked for.

        A folder without a store starts a new campaign (``resume`` too: nothing was stored). A
        store is continued with ``resume`` if it is the same campaign (sweep, vehicle, versions,
        trajectories; its batch size is kept), replaced with ``overwrite``, and otherwise left
        alone with :class:`~glider.errors.StoreError`.

        Parameters
        ----------
        folder : str or Path
            The campaign folder.
        spec : SweepSpec
            The sweep.
        params : Params
            The nominal vehicle.
        batch_size : int or None
            Cases per task (None: the store's, or the default).
        trajectory_every : float or None
            Seconds between stored trajectory samples.
        resume, overwrite : bool
            As above.
        """
        from .campaign import Plan, default_batch_size

        folder = Path(folder)
        path = folder / STORE_NAME
        meta = describe(spec, params, trajectory_every)
        if batch_size is not None:
            batch_size = min(batch_size, spec.runs)   # a batch never holds more than the runs
        for debris in folder.glob(f".{STORE_NAME}.*.partial"):  # a removal that was interrupted
            shutil.rmtree(debris, ignore_errors=True)
        replaces = False
        if path.exists():
            record = read_record(path)
            if overwrite:       # removed by clear(), once the folder's manifest is withdrawn
                replaces = True
            elif not resume:
                done = int(_done_flags(path).sum())
                state = "complete" if record.get("complete") else f"{done} of {record['batches']} batches"
                raise StoreError(f"{folder} already holds a campaign ({state}): --resume to continue "
                                 "it, --overwrite to replace it, or choose another folder")
            else:
                for key in UNCHANGING:
                    if record.get(key) != meta[key]:
                        where, was, now = _difference(record.get(key), meta[key], key)
                        hint = ""
                        if key == "vehicle":          # most often: --vehicle not given again
                            hint = (f"; the campaign flies vehicle {record[key].get('name')!r}: "
                                    "resume with the same --vehicle")
                        raise StoreError(f"{folder} holds another campaign: its {where} is "
                                         f"{_short(was)}, asked {_short(now)}{hint} (--overwrite "
                                         "replaces it)")
                if batch_size is not None and batch_size != record["batch_size"]:
                    raise StoreError(f"{folder} is stored in batches of {record['batch_size']} cases, "
                                     f"asked {batch_size}: resume without --batch-size")
                for debris in path.rglob("*.partial"):  # zarr's chunk writes a kill interrupted
                    debris.unlink(missing_ok=True)
                open_store(path, partial=True)     # a damaged store: StoreError, before any work
                store = cls(folder, Plan(spec, params, record["batch_size"], trajectory_every), meta)
                store._open()
                return store
        store = cls(folder, Plan(spec, params, batch_size or default_batch_size(spec),
                                 trajectory_every), meta)
        store.replaces = replaces
        return store

    def _open(self) -> None:
        import zarr

        self._group = zarr.open_group(self.path, mode="r+")
        self._done = self._group["batch_done"]

    def missing(self) -> list[int]:
        """The batches not stored yet (all of them before the first is)."""
        if self._group is None:
            return list(range(self.plan.batches))
        return np.flatnonzero(self._done[:] == 0).tolist()

    def _create(self, first: BatchResult) -> None:
        import xarray as xr
        import zarr

        plan, spec = self.plan, self.plan.spec
        runs, loops, size = spec.runs, len(spec.loops), plan.batch_size
        coords = {"case": np.arange(runs), "loop": np.array([lp.label for lp in spec.loops], object),
                  "batch": np.arange(plan.batches)}
        if first.input_names:
            coords["input"] = np.array(first.input_names, object)
        if first.trajectory is not None:
            coords["time"] = np.arange(first.trajectory.shape[2]) * plan.trajectory_every
            coords["signal"] = np.array(TRAJECTORY_SIGNALS, object)
        record = {"format": FORMAT, **self.meta, "runs": runs, "loops": coords["loop"].tolist(),
                  "batch_size": size, "batches": plan.batches, "metrics": list(first.metrics),
                  "inputs": list(first.input_names), "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
                  "complete": False}
        tmp = self.folder / f".{STORE_NAME}.{uuid.uuid4().hex[:8]}.partial"
        xr.Dataset(coords=coords).to_zarr(tmp, mode="w-", consolidated=False)
        group = zarr.open_group(tmp, mode="r+")
        for key in first.metrics:
            long_name, units = DESCRIPTIONS.get(key, (key, ""))
            group.create_array(key, shape=(runs, loops), chunks=(size, loops), dtype="f8",
                               fill_value=math.nan, dimension_names=("case", "loop"),
                               attributes={"long_name": long_name, "units": units})
        if first.input_names:
            group.create_array("inputs", shape=(runs, len(first.input_names)),
                               chunks=(size, len(first.input_names)), dtype="f8", fill_value=math.nan,
                               dimension_names=("case", "input"),
                               attributes={"long_name": "the case's draws (offset.*: added to the "
                                           "start, state units; factor.*: the plant parameter's "
                                           "factor; current.speed m/s, current.heading rad)"})
        if first.trajectory is not None:
            shape = (runs, loops, *first.trajectory.shape[2:])
            group.create_array("trajectory", shape=shape, chunks=(size, *shape[1:]), dtype="f8",
                               fill_value=math.nan, dimension_names=("case", "loop", "time", "signal"),
                               attributes={"long_name": "position and tracking errors, decimated",
                                           "units": "m"})
        group.create_array("batch_done", shape=(plan.batches,), chunks=(1,), dtype="u1", fill_value=0,
                           dimension_names=("batch",),
                           attributes={"long_name": "1 once the batch's chunks are all written"})
        group.attrs[ATTRIBUTE] = record
        tmp.rename(self.path)
        self._open()

    def write(self, result: BatchResult) -> None:
        """Store one batch: its chunks, then its done flag.

        Parameters
        ----------
        result : BatchResult
            The batch.
        """
        if self._group is None:
            self._create(result)
        record = self._group.attrs[ATTRIBUTE]
        if list(result.metrics) != record["metrics"] or list(result.input_names) != record["inputs"]:
            raise StoreError(f"{self.folder}: this run gives the metrics {list(result.metrics)} and "
                             f"inputs {list(result.input_names)}, the store holds "
                             f"{record['metrics']} and {record['inputs']} (--overwrite to start over)")
        batch, rest = divmod(result.start, self.plan.batch_size)
        if rest or result.stop != self.plan.cases(batch)[1]:
            raise StoreError(f"cases {result.start}..{result.stop - 1} are not a batch of this store")
        rows = slice(result.start, result.stop)
        for key, values in result.metrics.items():
            self._group[key][rows] = values
        if result.input_names:
            self._group["inputs"][rows] = result.inputs
        if result.trajectory is not None:
            self._group["trajectory"][rows] = result.trajectory
        self._done[batch] = 1

    def finish(self) -> dict:
        """Mark the store complete (every batch must be stored) and return its summary for the
        folder's manifest."""
        if self._group is None or self.missing():
            raise StoreError(f"{self.folder}: {len(self.missing())} batches are not stored")
        digest = store_digest(self.path)
        record = dict(self._group.attrs[ATTRIBUTE])
        record.update(complete=True, digest=digest, finished=time.strftime("%Y-%m-%dT%H:%M:%S%z"))
        self._group.attrs[ATTRIBUTE] = record
        return {"store": STORE_NAME, "complete": True, "digest": digest, "runs": record["runs"],
                "loops": record["loops"], "batch_size": record["batch_size"]}


def read_record(path: str | Path) -> dict:
    """The ``glider_campaign`` attribute of a store (or of a campaign folder's store).

    Parameters
    ----------
    path : str or Path
        The campaign folder or its ``campaign.zarr``.
    """
    import zarr

    path = _store_path(path)
    try:
        record = zarr.open_group(path, mode="r").attrs[ATTRIBUTE]
    except (FileNotFoundError, KeyError, ValueError, zarr.errors.GroupNotFoundError):
        raise StoreError(f"{path} is not a glider campaign store") from None
    if record.get("format") != FORMAT:
        raise StoreError(f"{path} has store format {record.get('format')}, this glider reads {FORMAT}")
    return dict(record)


def _done_flags(path: Path) -> np.ndarray:
    import zarr

    return zarr.open_group(path, mode="r")["batch_done"][:] != 0


def store_digest(path: str | Path) -> str:
    """SHA-256 of a store's results: every variable and coordinate but the batch bookkeeping
    (``batch``, ``batch_done``), in name order, read a batch at a time. Two campaigns with the
    same results have the same digest whatever their batch sizes.

    Parameters
    ----------
    path : str or Path
        The campaign folder or its ``campaign.zarr``.
    """
    import zarr

    store = _store_path(path)
    if not (store / "zarr.json").is_file():
        raise StoreError(f"{path} holds no campaign store ({STORE_NAME})")
    try:
        return _digest(zarr.open_group(store, mode="r"))
    except StoreError:
        raise
    except Exception as exc:                 # zarr's errors for a missing or garbled chunk
        raise StoreError(f"{store} is damaged: {type(exc).__name__}: {exc} (rerun the sweep with "
                         "--overwrite)") from None


def _digest(group) -> str:
    """:func:`store_digest` of an open zarr group."""
    digest = hashlib.sha256()
    for name in sorted(group.array_keys()):
        if name in ("batch", "batch_done"):
            continue
        array = group[name]
        digest.update(f"{name}:{array.dtype}:{array.shape};".encode())
        step = max(1, array.chunks[0]) if array.ndim else 1
        for at in range(0, array.shape[0] if array.ndim else 1, step):
            values = np.asarray(array[at:at + step] if array.ndim else array[()])
            if values.dtype.kind in "OTU":
                digest.update("\0".join(map(str, values.ravel())).encode())
            else:
                digest.update(np.ascontiguousarray(values).tobytes())
    return digest.hexdigest()


def _remove_report_of(report: Path, store: Path) -> None:
    """Remove the report ``glider report`` wrote of ``store`` into the folder ``report``: the files
    its manifest lists, then its records; the folder too if nothing else is left in it. A folder
    of anything else (another store's report, another command's output, a user's notes) is left
    as it is."""
    from .outputs import JOURNAL, LOCK, RUN_MANIFEST, read_run_record, remove_listed

    record = read_run_record(report / RUN_MANIFEST) or {}
    try:
        named = Path(record["campaign"]["store"])
    except (KeyError, TypeError):
        return
    # the path as `glider report` was given it, from wherever it ran: this store if it resolves
    # to it, or ends in this campaign's folder and store names
    same = named.resolve() == store.resolve() or (named.name == STORE_NAME
                                                  and named.parent.name == store.parent.name)
    if not same:
        return
    files = record.get("files", {})
    remove_listed(report, list(files) if isinstance(files, (dict, list)) else [])
    for name in (RUN_MANIFEST, JOURNAL, LOCK):
        (report / name).unlink(missing_ok=True)
    for folder in sorted((p for p in report.rglob("*") if p.is_dir()), reverse=True) + [report]:
        with contextlib.suppress(OSError):
            folder.rmdir()


def open_store(path: str | Path, partial: bool = False):
    """A campaign's results as an :class:`xarray.Dataset` (lazily read).

    Parameters
    ----------
    path : str or Path
        The campaign folder or its ``campaign.zarr``.
    partial : bool
        Also open an unfinished store (its missing cases are NaN; :func:`done_cases` says which
        are there). Without it an unfinished store is a :class:`~glider.errors.StoreError`.

    Returns
    -------
    xarray.Dataset
        The metrics ``(case, loop)``, ``inputs (case, input)``, ``trajectory`` if stored,
        ``batch_done``, and ``attrs["glider_campaign"]`` (the sweep, versions, ``complete``).
    """
    import xarray as xr

    try:
        store = _store_path(path)
        if not Path(path).exists():
            raise StoreError(f"{path} does not exist")
        holds = (store / "zarr.json").is_file()
    except OSError as exc:                          # a name too long for the file system
        raise StoreError(f"{path} cannot be read: {exc.strerror or exc}") from None
    if not holds:
        raise StoreError(f"{path} holds no campaign store ({STORE_NAME})")
    record = read_record(store)
    missing = [key for key in RECORD_KEYS if key not in record]
    if missing:
        raise StoreError(f"{store} is damaged: its record lacks {', '.join(missing)} (rerun the sweep "
                         "with --overwrite)")
    for key, kind in RECORD_TYPES.items():          # what the report reads without a check of its own
        value = record[key]
        if not isinstance(value, kind) or isinstance(value, bool) or (
                kind is list and not all(isinstance(v, str) for v in value)):
            raise StoreError(f"{store} is damaged: its record's {key} is {type(value).__name__} "
                             f"{str(value)[:40]!r} (rerun the sweep with --overwrite)")
    for meta in sorted(store.glob("*/zarr.json")):   # before zarr reads them (its failures are noisy)
        try:
            json.loads(meta.read_bytes())
        except (OSError, ValueError) as exc:
            raise StoreError(f"{store} is damaged: {meta.relative_to(store)} cannot be read "
                             f"({type(exc).__name__}: {exc}); rerun the sweep with --overwrite") from None
    try:
        done = _done_flags(store)
    except Exception as exc:                 # zarr's errors for a missing or garbled array
        raise StoreError(f"{store} is damaged: batch_done cannot be read ({type(exc).__name__}: "
                         f"{exc}); rerun the sweep with --overwrite") from None
    if not (record.get("complete") and done.all()) and not partial:
        raise StoreError(f"{path} holds an unfinished campaign ({int(done.sum())} of {done.size} "
                         "batches stored): finish it with `glider sweep --resume`, or read it "
                         "partially (glider report --partial, open_store(..., partial=True))")
    try:
        data = xr.open_dataset(store, engine="zarr", consolidated=False, chunks=None)
        # the done flags before the arrays: a sweep still writing marks a batch done after its
        # cases, so every case read as done is there (read after, a batch finished in between
        # looked lost, and the message advised --overwrite)
        for name in ["batch_done", "inputs", *record["metrics"]]:   # small; the trajectory stays lazy
            if name in data:
                data[name].load()
    except Exception as exc:
        raise StoreError(f"{store} is damaged: {type(exc).__name__}: {exc} (rerun the sweep with "
                         "--overwrite)") from None
    wanted = ["inputs"] if record.get("inputs") else []       # a campaign that draws nothing has none
    absent = [name for name in [*wanted, "batch_done", *record["metrics"]] if name not in data]
    if absent:
        raise StoreError(f"{store} is damaged: its array {absent[0]} is missing ({len(absent)} of the "
                         "record's arrays are; rerun the sweep with --overwrite)")
    _check_complete_cases(data, store, record)
    return data


RECORD_KEYS = ("format", "spec", "vehicle", "runs", "loops", "batch_size", "batches", "metrics")
"""What every store's record holds (:func:`open_store` checks)."""
RECORD_TYPES = {"spec": dict, "vehicle": dict, "runs": int, "loops": list, "batch_size": int,
                "batches": int, "metrics": list}
"""The type of each of those entries (``loops`` and ``metrics`` lists of names)."""


def _check_complete_cases(data, store: Path, record: dict) -> None:
    """:class:`StoreError` if a case its batch marks done reads as missing: its inputs, its
    ``diverged`` flag or, where it did not diverge, its final planar error NaN (a chunk file
    that was lost reads as NaN)."""
    done = done_cases(data)
    checks = []
    if "inputs" in data:
        checks.append(("inputs", np.isnan(np.asarray(data["inputs"].values)).any(axis=1)))
    if "diverged" in data:
        diverged = np.asarray(data["diverged"].values)
        checks.append(("diverged", np.isnan(diverged).any(axis=1)))
        if "final_rho_e" in data:
            checks.append(("final_rho_e", (np.isnan(np.asarray(data["final_rho_e"].values))
                                           & (diverged == 0)).any(axis=1)))
    for name, lost in checks:
        bad = np.flatnonzero(done & lost)
        if bad.size:
            raise StoreError(f"{store} is damaged: {name} of case {int(bad[0])} is missing although "
                             f"its batch is marked done ({bad.size} such cases; rerun the sweep with "
                             "--overwrite)")


def done_cases(data) -> np.ndarray:
    """Which cases of a store are stored (boolean, per case).

    Parameters
    ----------
    data : xarray.Dataset
        From :func:`open_store`.
    """
    if not hasattr(data, "attrs") or ATTRIBUTE not in data.attrs or "batch_done" not in data:
        raise ArgumentTypeError(f"data must be a campaign store from open_store, got "
                                f"{type(data).__name__}")
    record = data.attrs[ATTRIBUTE]
    flags = np.asarray(data["batch_done"].values) != 0
    return np.repeat(flags, record["batch_size"])[:record["runs"]]

