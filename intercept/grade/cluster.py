"""Where the episodes run: an embedded Dask LocalCluster on this machine's cores (no set-up),
or an existing cluster at ``--scheduler ADDRESS``.

Each Dask worker has one thread and runs one episode at a time; the episode itself runs in a
child process (intercept.grade.jobs), so a student's planner never runs in the worker and
never takes it down. When a worker is lost (its machine, its process), Dask's scheduler runs
its episodes again on another worker: they are not the student's fault, and nothing is
recorded for them until they finish.
"""

from __future__ import annotations

import contextlib
import logging
import os
import signal
import threading
from collections.abc import Iterator

from planners.errors import InterceptError


class ClusterError(InterceptError):
    """A scheduler that cannot be reached; the message names it."""


@contextlib.contextmanager
def dask_client(scheduler: str | None, workers: int | None) -> Iterator[object]:
    """A connected ``distributed.Client``, closed (with its LocalCluster) on the way out."""
    from distributed import Client, LocalCluster

    if scheduler is not None:
        try:
            client = Client(scheduler, timeout=20)
        except (OSError, TimeoutError) as error:
            raise ClusterError(f"cannot reach the Dask scheduler {scheduler}: {error}") from None
        try:
            yield client
        finally:
            client.close()
        return
    count = workers or os.cpu_count() or 1
    with _ctrl_c_ignored():  # by the workers: the grader stops them, without their tracebacks
        cluster = LocalCluster(n_workers=count, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
    client = Client(cluster)
    try:
        yield client
    finally:
        client.close()
        cluster.close()


@contextlib.contextmanager
def _ctrl_c_ignored() -> Iterator[None]:
    """SIGINT ignored while worker processes start: they inherit it, so a terminal's Ctrl+C
    reaches only the grader, which cancels the work and closes the cluster."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
