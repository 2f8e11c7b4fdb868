"""Dask's preload for the worker processes of :func:`glider.campaign.connect`'s LocalCluster.

A terminal's Ctrl-C reaches every process of its group: the workers too, each of which printed
its traceback (some sixty lines) before the command's one line. The command stops the cluster
itself on the interrupt, so the workers ignore SIGINT from their start (SIGTERM still ends them).
"""

from __future__ import annotations

import signal
import threading


def dask_setup(worker) -> None:
    """Called by Dask in the worker process as it starts.

    Parameters
    ----------
    worker : distributed.Worker
        The worker (unused).
    """
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)
