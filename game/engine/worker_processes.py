"""Where the project's worker processes come from: one fork server per program, started with
Ctrl+C ignored, so every worker forked from it ignores Ctrl+C from its first instruction.

A terminal's Ctrl+C reaches the whole process group. A worker that only starts ignoring it once
its own code runs can be hit while it is still importing and print a traceback; the parent
(bench, a front end) is the one that reacts to Ctrl+C, and ends its workers itself.
"""

from __future__ import annotations

import multiprocessing
import signal
import threading
from multiprocessing.context import BaseContext

#: Imported once by the fork server, so a planner worker starts in about 0.1 s, not 0.7 s.
PRELOAD = ["game.engine.planner_worker"]


def worker_context() -> BaseContext:
    """The fork server's context where there is one (unlike a plain fork it does not copy a
    parent that runs threads, as the terminal app does), else spawn."""
    if "forkserver" not in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("spawn")
    from multiprocessing import forkserver

    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(PRELOAD)
    if threading.current_thread() is not threading.main_thread():  # no signals set there: its
        forkserver.ensure_running()  # workers ignore Ctrl+C once their own code runs
        return context
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)  # inherited by the server
    try:
        forkserver.ensure_running()  # once per program; later calls find it running
    finally:
        signal.signal(signal.SIGINT, previous)
    return context
