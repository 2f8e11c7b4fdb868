"""Campaigns: a sweep's cases in batches, on local threads or a Dask cluster, stored as they finish.

A campaign is cut into batches of consecutive cases (``batch_size`` of them, every loop on each),
one task each, sized to seconds of work so that a scheduler's per-task cost is negligible. A task
is :func:`run_batch`: pure, seeded by the cases' indices, and run by the process's cached
:class:`~glider.batch.CaseRunner` (the compiled library, the scenario and the nominal start are
loaded once per process). Its result comes back to this process, which hands it to a sink: the
in-memory arrays of :func:`glider.batch.run_sweep`, or a store (:mod:`glider.store`) written as
the batches finish, so memory does not grow with the campaign and an interrupted campaign resumes
where it stopped.

Engines:

- local threads (the default): the rollouts release the GIL;
- Dask distributed (``pip install glider[cluster]``): ``client=`` a ``distributed.Client``;
  :func:`connect` makes one from ``"local"`` (a LocalCluster of worker processes) or a scheduler
  address. Each task carries the campaign's plan (about 1.5 kB: the sweep and the vehicle) and
  each worker process keeps one runner per campaign; at most a few tasks per worker thread are in
  flight; a worker that dies has its tasks rerun elsewhere by the scheduler.

The results are the same bitwise whatever the engine, the number of workers and the batch size
(tests/test_campaign.py).
"""

from __future__ import annotations

import contextlib
import itertools
import logging
import math
import signal
import threading
import uuid
from collections import OrderedDict
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .batch import BatchResult, CaseRunner, SweepSpec, check_vehicle, library_version, trajectory_step
from .errors import ArgumentError, GliderError
from .params import Params, load_params
from .prepare import DEFAULT_DT, warn_if_made_for_another
from .scenario import load_scenario

TASK_ROLLOUTS = 200
"""Rollouts per task by default: about 3 s of work at 15 ms per 300 s rollout, against a
measured Dask overhead of about 2 ms per task (README, Campaigns)."""
MIN_TASKS = 8
"""A small campaign is still cut into at least this many tasks, so every core gets work."""
IN_FLIGHT = 2
"""Tasks in flight per worker thread: enough to keep each busy, few enough to bound memory."""


def default_batch_size(spec: SweepSpec) -> int:
    """Cases per task: :data:`TASK_ROLLOUTS` rollouts (every loop on each case), but at least
    :data:`MIN_TASKS` tasks in all. A function of the spec alone, so a campaign's layout does not
    depend on the machine.

    Parameters
    ----------
    spec : SweepSpec
        The sweep.
    """
    return max(1, min(math.ceil(TASK_ROLLOUTS / len(spec.loops)), math.ceil(spec.runs / MIN_TASKS)))


@dataclass(frozen=True, eq=False)
class Plan:
    """What every task of a campaign needs (sent once to each Dask worker).

    Attributes
    ----------
    spec : SweepSpec
        The sweep.
    params : Params
        The nominal vehicle.
    batch_size : int
        Cases per task.
    trajectory_every : float or None
        Seconds between stored trajectory samples (None: metrics only).
    token : str
        Names the campaign run: a process keeps one runner per token.
    """

    spec: SweepSpec
    params: Params
    batch_size: int
    trajectory_every: float | None = None
    token: str = field(default_factory=lambda: uuid.uuid4().hex)

    @property
    def batches(self) -> int:
        """Number of batches."""
        return -(-self.spec.runs // self.batch_size)

    def cases(self, batch: int) -> tuple[int, int]:
        """``(start, stop)``: the cases of batch ``batch``.

        Parameters
        ----------
        batch : int
            The batch.
        """
        start = batch * self.batch_size
        return start, min(start + self.batch_size, self.spec.runs)

    def rollouts(self, batch: int) -> int:
        """Rollouts in batch ``batch`` (cases times loops).

        Parameters
        ----------
        batch : int
            The batch.
        """
        start, stop = self.cases(batch)
        return (stop - start) * len(self.spec.loops)


_RUNNERS: OrderedDict[str, CaseRunner] = OrderedDict()
_RUNNERS_LOCK = threading.Lock()


def _runner(plan: Plan) -> CaseRunner:
    """This process's runner of ``plan`` (made on its first task here, kept for the next ones)."""
    with _RUNNERS_LOCK:
        runner = _RUNNERS.get(plan.token)
        if runner is None:
            runner = _RUNNERS[plan.token] = CaseRunner(plan.spec, plan.params, plan.trajectory_every,
                                                        warned=True)
            while len(_RUNNERS) > 2:
                _RUNNERS.popitem(last=False)
        return runner


def run_batch(plan: Plan, batch: int, cancel: threading.Event | None = None) -> BatchResult:
    """Batch ``batch`` of ``plan``: every loop on its cases (one engine task). It does not warn
    of a scenario made for another vehicle: :func:`run_campaign` does, once, in its process.

    Parameters
    ----------
    plan : Plan
        The campaign.
    batch : int
        The batch.
    cancel : threading.Event, optional
        Stops the batch between runs when set (threads engine).
    """
    start, stop = plan.cases(batch)
    return _runner(plan).batch(start, stop, cancel)


class MemorySink:
    """Collects the metrics of a campaign in memory (:func:`glider.batch.run_sweep` without a store).

    Parameters
    ----------
    spec : SweepSpec
        The sweep.
    """

    def __init__(self, spec: SweepSpec) -> None:
        self.spec = spec
        self.metrics: dict[str, np.ndarray] = {}

    def write(self, result: BatchResult) -> None:
        """Keep a batch's metrics.

        Parameters
        ----------
        result : BatchResult
            The batch.
        """
        for key, values in result.metrics.items():
            if key not in self.metrics:
                self.metrics[key] = np.full((self.spec.runs, len(self.spec.loops)), math.nan)
            self.metrics[key][result.start:result.stop] = values


def _threads(plan: Plan, batches: Iterable[int], workers: int) -> Iterator[BatchResult]:
    cancel = threading.Event()
    pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="glider-batch")
    pending: set = set()
    todo = iter(batches)
    try:
        while True:
            for batch in itertools.islice(todo, IN_FLIGHT * workers - len(pending)):
                pending.add(pool.submit(run_batch, plan, batch, cancel))
            if not pending:
                return
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                yield future.result()
    finally:
        cancel.set()
        pool.shutdown(wait=True, cancel_futures=True)


def _dask(plan: Plan, batches: Iterable[int], client) -> Iterator[BatchResult]:
    from distributed import as_completed

    todo = iter(batches)
    running = as_completed()
    futures = set()

    def top_up() -> None:
        """Keep IN_FLIGHT tasks per worker thread submitted (workers may join or leave)."""
        threads = max(1, sum(client.nthreads().values()))
        for batch in itertools.islice(todo, max(0, IN_FLIGHT * threads - len(futures))):
            future = client.submit(run_batch, plan, batch, key=f"glider-batch-{plan.token}-{batch}",
                                   pure=False, retries=1)
            futures.add(future)
            running.add(future)

    try:
        top_up()
        for future in running:
            result = future.result()
            futures.discard(future)
            future.release()
            top_up()
            yield result
    finally:
        if futures:
            client.cancel(list(futures))


def execute(plan: Plan, batches: Iterable[int], write: Callable[[BatchResult], None],
            workers: int = 2, client=None, progress: bool = False,
            on_batch: Callable[[BatchResult], None] | None = None) -> None:
    """Run ``batches`` of ``plan`` and hand each result to ``write`` in this thread, as they finish.

    Parameters
    ----------
    plan : Plan
        The campaign.
    batches : iterable of int
        The batches to run (consumed lazily).
    write : callable
        Called with each :class:`~glider.batch.BatchResult`.
    workers : int
        Threads (without ``client``).
    client : distributed.Client, optional
        The Dask cluster to run on.
    progress : bool
        Show a progress bar (in rollouts).
    on_batch : callable, optional
        Called after each written batch (tests, progress hooks).
    """
    batches = list(batches)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=sum(plan.rollouts(b) for b in batches), unit="run",
                   desc=f"campaign {plan.spec.scenario}")
    mine = library_version()
    results = _threads(plan, batches, workers) if client is None else _dask(plan, batches, client)
    try:
        for result in results:
            if result.versions != mine:
                raise GliderError(f"worker {result.worker} runs {result.versions}, this process "
                                  f"{mine}: results would not be reproducible; install the same "
                                  "glider (and NumPy) everywhere")
            write(result)
            if bar is not None:
                bar.update((result.stop - result.start) * len(plan.spec.loops))
            if on_batch is not None:
                on_batch(result)
    finally:
        with contextlib.suppress(Exception):
            results.close()
        if bar is not None:
            bar.close()


def connect(scheduler: str, workers: int = 2):
    """A Dask client: ``"local"`` starts a LocalCluster of ``workers`` single-threaded worker
    processes; anything else is the address of a running scheduler (``tcp://host:8786``).

    Parameters
    ----------
    scheduler : str
        ``"local"`` or a scheduler address.
    workers : int
        Worker processes of a LocalCluster.

    Returns
    -------
    distributed.Client
        Close it when done (a LocalCluster closes with its client).
    """
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise ArgumentError(f"--scheduler {scheduler} needs Dask: pip install 'glider[cluster]'") from None
    if scheduler == "local":
        # A terminal's Ctrl-C reaches the whole process group: the workers ignore it from their
        # start (the preload; each printed its traceback), and this process holds it while the
        # cluster starts, then raises it with the cluster closed (it leaked semaphores)
        held = threading.current_thread() is threading.main_thread()
        if held:
            previous = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
        client = cluster = None
        try:
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                   dashboard_address=":0", silence_logs=logging.ERROR,  # its
                                   # workers' warnings while an interrupt stops them are not the
                                   # command line's one line
                                   preload=["glider._dask_worker"])   # ":0": its HTTP server
            # on a free port (None still took 8787, and a second sweep warned it was in use)
            client = Client(cluster)
            client.close_cluster = True
            if held:
                held = False
                signal.pthread_sigmask(signal.SIG_SETMASK, previous)
                signal.getsignal(signal.SIGINT)     # a Ctrl-C held meanwhile is raised here
        except BaseException:
            try:                            # closed first: a Ctrl-C held meanwhile comes after
                if client is not None:
                    close(client)
                elif cluster is not None:
                    cluster.close()
            finally:
                if held:
                    signal.pthread_sigmask(signal.SIG_SETMASK, previous)
            raise
        return client
    if "://" not in scheduler:
        raise ArgumentError(f"--scheduler must be 'local' or an address like tcp://host:8786, got "
                            f"{scheduler!r}")
    try:
        return Client(scheduler, timeout=30)
    except (OSError, TimeoutError, ValueError) as exc:     # ValueError: a malformed address
        raise ArgumentError(f"--scheduler {scheduler}: cannot connect ({exc})") from None


def close(client) -> None:
    """Close a client from :func:`connect` (and its LocalCluster).

    Parameters
    ----------
    client : distributed.Client
        The client.
    """
    cluster = getattr(client, "cluster", None) if getattr(client, "close_cluster", False) else None
    client.close()
    if cluster is not None:
        cluster.close()


def run_campaign(spec: SweepSpec, store, params: Params | None = None, workers: int = 2,
                 client=None, batch_size: int | None = None, resume: bool = False,
                 overwrite: bool = False, trajectory_every: float | None = None,
                 progress: bool = True, command: list[str] | None = None, inputs: dict | None = None,
                 report: Callable | None = None,
                 on_batch: Callable[[BatchResult], None] | None = None):
    """Run a campaign into a campaign folder (:mod:`glider.store`) or a :class:`MemorySink`.

    Parameters
    ----------
    spec : SweepSpec
        The sweep.
    store : str, Path or MemorySink
        Where the results go. A folder is locked while the campaign runs; what it holds already is
        checked first (:meth:`glider.store.CampaignStore.prepare`).
    params : Params, optional
        The nominal vehicle (default: packaged).
    workers : int
        Threads (without ``client``).
    client : distributed.Client, optional
        Run on this Dask cluster.
    batch_size : int, optional
        Cases per task (default :func:`default_batch_size`; a resumed store keeps its own).
    resume : bool
        Continue the campaign in ``store``: only its missing batches are run.
    overwrite : bool
        Replace a campaign already in ``store``.
    trajectory_every : float, optional
        Also store each run's position and errors every this many seconds.
    progress : bool
        Show a progress bar.
    command : list of str, optional
        The command line, for the folder's manifest.
    inputs : dict of str to path, optional
        Input files whose hashes the manifest records (default: the vehicle file).
    report : callable, optional
        ``report(out)`` with the open :class:`~glider.outputs.OutputDir`, once the store is
        complete: writes report files into the folder before its manifest.
    on_batch : callable, optional
        Called with each batch's result after it is stored.

    Returns
    -------
    Path or MemorySink
        The campaign folder (finished: :func:`glider.store.open_store` reads it), or the sink.
    """
    from .outputs import OutputDir
    from .store import CampaignStore

    params = params or load_params()
    check_vehicle(spec, params)
    # said here, in this process, once: the runners (in worker processes too) do not say it again
    warn_if_made_for_another(load_scenario(spec.scenario), params)
    if batch_size is not None and (isinstance(batch_size, bool) or not isinstance(batch_size, int)
                                   or batch_size < 1):
        raise ArgumentError(f"batch_size must be a positive integer, got {batch_size!r}")
    if trajectory_every is not None:
        trajectory_step(trajectory_every, DEFAULT_DT)
    if isinstance(store, MemorySink):
        if resume or overwrite or trajectory_every is not None or report is not None:
            raise ArgumentError("resume, overwrite, trajectory_every and report need a store")
        plan = Plan(spec, params, batch_size or default_batch_size(spec))
        execute(plan, range(plan.batches), store.write, workers, client, progress, on_batch)
        return store
    admitted = []

    def admit(folder: Path) -> None:
        admitted.append(CampaignStore.prepare(folder, spec, params, batch_size, trajectory_every,
                                              resume=resume, overwrite=overwrite))

    with OutputDir(store, command or ["glider.campaign.run_campaign"],
                   inputs if inputs is not None else {"vehicle": params.source}, admit=admit) as out:
        out.start()                     # before the store is written: the earlier run's manifest goes
        campaign = admitted[0]
        campaign.clear()                # then an earlier store --overwrite replaces, and its report
        execute(campaign.plan, campaign.missing(), campaign.write, workers, client, progress,
                on_batch)
        out.extra["campaign"] = campaign.finish()
        if report is not None:
            report(out)
    return Path(out.path)


def engine_name(client) -> str:
    """A short description of the engine, for messages.

    Parameters
    ----------
    client : distributed.Client or None
        The Dask client, if any.
    """
    if client is None:
        return "threads"
    return f"Dask ({len(client.nthreads())} workers)"

