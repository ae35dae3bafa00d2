"""A planner that runs in a worker process, behind the ordinary Planner protocol.

The engine and both front ends drive it like any planner (``reset``, ``search``, ``step``), so
the same :class:`~game.engine.episode.Episode` and ``PendingMove`` guard it. What it adds is a
hard limit: a planning call that has not answered within ``seconds`` of wall-clock time is
stopped by killing the worker, and the search raises :class:`PlannerFault` ("too slow");
importing and building the planner get the same limit. Stopping a worker also ends every
process its planner started (game.engine.process_tree), and its prints go where
game.engine.planner_output sends them. A worker that dies (``os._exit``, a crash, the memory
limit) is reported the same way. While it waits, the search yields 0, so a front end stepping
it a few expansions per frame stays responsive.

A copy (the episode's rewind checkpoints) starts no process until it is used; it then starts a
fresh worker and replays the calls made since the last reset, so it decides as the original did.
"""

from __future__ import annotations

import contextlib
import os
import secrets
import signal
import sys
import threading
import time
import weakref
from multiprocessing.connection import Connection
from multiprocessing.process import BaseProcess
from typing import Any

from game.engine import planner_output, planner_worker
from game.engine.episode import RAISE_LIMIT
from game.engine.faults import PlannerFault
from game.engine.process_tree import end_tree
from game.engine.worker_processes import worker_context
from planners.code_spec import code_file
from planners.events import Emit
from planners.maps.grid import Cell, Grid
from planners.protocol import Planner, SearchSteps
from planners.registry import Parameter, PlannerError, PlannerInfo

POLL_SECONDS = 0.01  # how long one step of a waiting search blocks
STARTUP_SECONDS = 30.0  # starting the worker (our code, before any of the plug-in's)
REPLY_SECONDS = 30.0  # for the rest of an answer once it has begun, when calls have no limit


class ProcessPlanner(Planner):
    """The planner ``spec`` with ``params``, run in its own process.

    Building it starts the worker and builds the planner there; a planner that cannot be built
    raises PlannerError with the worker's reason.
    """

    summary = "a plug-in planner, run in a worker process with a time and memory limit"

    def __init__(self, spec: str, params: dict[str, Any] | None = None,
                 seconds: float | None = None, memory_mb: int | None = None) -> None:
        super().__init__()
        self.name = spec  # type: ignore[misc]  # per instance: the planner it stands for
        self.spec, self.params = spec, dict(params or {})
        self.seconds, self.memory_mb = seconds, memory_mb
        self._worker: Worker | None = None
        self._reset_args: tuple[Grid, Cell, Cell] | None = None
        self._history: list[tuple[Cell, Cell]] = []  # plan calls since the last reset
        self._values: dict[str, Any] = {}
        self._start()

    # -- the Planner protocol -------------------------------------------------------------

    def parameters(self) -> dict[str, Any]:
        return dict(self._values)

    def reset(self, grid: Grid, robot: Cell, target: Cell) -> None:
        super().reset(grid, robot, target)
        self._reset_args = (grid, robot, target)
        self._history = []
        if self._worker is None or not self._worker.alive:
            self._start()
        else:
            self._worker.call(("reset", grid.blocked, grid.corner_cutting, robot, target),
                              self.seconds)

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        if self._worker is None or not self._worker.alive:
            self._start()
        worker = self._worker
        assert worker is not None
        finished = False
        try:
            worker.send(("plan", robot, target, emit is not None))
            started = time.monotonic()
            while not worker.ready(POLL_SECONDS):
                if self.seconds is not None and time.monotonic() - started > self.seconds:
                    raise worker.too_slow(self.seconds)
                yield 0
            _, move, steps = worker.receive(self.seconds)
            for count, found in steps:
                if emit is not None:
                    for event in found:
                        emit(event)
                yield count
            finished = True
        finally:
            if not finished:
                # Abandoned or failed half-way: the worker is busy or a call ahead of us.
                self.close()
        self._history.append((robot, target))
        return move

    def learned_heuristic(self) -> dict[Cell, float]:
        if self._worker is None or not self._worker.alive:
            return {}
        try:
            return self._worker.call(("learned",), self.seconds)[1]
        except PlannerFault:
            return {}  # for the heat map only; the next move reports the fault

    def close(self) -> None:
        """Stop the worker now (a later call starts a new one and replays the history)."""
        if self._worker is not None:
            self._worker.stop()
        self._worker = None

    def __deepcopy__(self, memo: dict[int, Any]) -> ProcessPlanner:
        copy = ProcessPlanner.__new__(ProcessPlanner)
        copy.__dict__.update(self.__dict__)
        copy._worker = None  # started when first used
        copy._history = list(self._history)
        copy._values = dict(self._values)
        return copy

    def _start(self) -> None:
        """A fresh worker with the planner built, reset and replayed to where this one is."""
        self.close()
        self._worker = worker = Worker(f"planner {self.spec}", self.memory_mb)
        try:
            worker.call(("hello",), STARTUP_SECONDS)
            worker.send(("create", _absolute(self.spec), self.params))
            if not worker.ready(self.seconds):
                worker.stop()
                raise PlannerFault(f"too slow to start: importing and building the planner took "
                                   f"more than {self.seconds:g} s (planner stopped)")
            reply = worker.receive(self.seconds)
        except PlannerFault as fault:
            raise PlannerError(str(fault)) from None
        self.name, self._values = reply[1], reply[2]  # type: ignore[misc]  # the plug-in's name
        if self._reset_args is not None:
            grid, robot, target = self._reset_args
            worker.call(("reset", grid.blocked, grid.corner_cutting, robot, target), self.seconds)
            for robot_before, target_before in self._history:
                worker.call(("plan", robot_before, target_before, False), self.seconds)


class Worker:
    """One worker process (game.engine.planner_worker) and its pipe. Every way talking to it
    can fail (no answer in time, the process gone, bytes that do not unpickle) stops it and is
    raised as a PlannerFault saying so."""

    def __init__(self, name: str, memory_mb: int | None) -> None:
        context = worker_context()
        connection, child = context.Pipe()
        output, output_end = context.Pipe(duplex=False)
        tag = secrets.token_hex(8)
        process = context.Process(target=planner_worker.main, daemon=True, name=name,
                                  args=(child, output_end, memory_mb, os.getpid(), tag))
        # Starting the fork server passes it our stderr's descriptor; a front end that replaces
        # sys.stderr (Textual does) would hand over an invalid one.
        with contextlib.redirect_stderr(sys.__stderr__ or sys.stderr):
            process.start()
        child.close()
        output_end.close()
        planner_output.relay(os.dup(output.fileno()), name)
        output.close()
        self.connection, self.process, self.tag = connection, process, tag
        self.cut_off = False  # set when an answer never arrived whole
        self._stopper = weakref.finalize(self, _stop, process, connection, tag)

    @property
    def alive(self) -> bool:
        """Not stopped yet (a stopped worker is replaced, never reused)."""
        return self._stopper.alive

    def stop(self) -> None:
        self._stopper()

    def call(self, request: tuple[Any, ...], seconds: float | None) -> tuple[Any, ...]:
        """Send a request and wait for its answer, at most ``seconds`` (None: no limit)."""
        self.send(request)
        if not self.ready(seconds):
            raise self.too_slow(seconds)
        return self.receive(seconds)

    def send(self, request: tuple[Any, ...]) -> None:
        try:
            self.connection.send(request)
        except (OSError, EOFError):
            raise self.ended() from None

    def ready(self, seconds: float | None) -> bool:
        return self.connection.poll(seconds)

    def receive(self, seconds: float | None = None) -> tuple[Any, ...]:
        """The answer that ``ready`` announced. It must arrive whole within ``seconds`` (or
        REPLY_SECONDS): a planner that wrote a false length onto the pipe would otherwise keep
        this read waiting for bytes that never come, so past it the worker is killed."""
        deadline = threading.Timer(seconds if seconds is not None else REPLY_SECONDS,
                                   self._cut_off)
        deadline.daemon = True
        deadline.start()
        try:
            reply = self.connection.recv()
        except (OSError, EOFError):
            raise self.ended() from None
        except Exception as error:  # bytes that do not unpickle: a worker writing to its pipe
            self.stop()
            raise PlannerFault(f"planner's worker sent an unreadable answer ({error})") from None
        finally:
            deadline.cancel()
        if reply[0] == "fault":
            raise PlannerFault(str(reply[1]), reply[2])
        return reply

    def _cut_off(self) -> None:
        """End the worker whose answer never arrived whole; ``ended`` then says why."""
        self.cut_off = True
        end_tree(self.process.pid, self.tag)

    def too_slow(self, seconds: float | None) -> PlannerFault:
        self.stop()
        return PlannerFault(f"too slow: no answer within {seconds:g} s (planner stopped; "
                            f"{RAISE_LIMIT})")

    def ended(self) -> PlannerFault:
        self.process.join(timeout=1.0)
        code = self.process.exitcode
        self.stop()
        if code is None or self.cut_off:
            return PlannerFault("planner's worker stopped answering: its pipe was closed or "
                                "written over (planner stopped)")
        if -code in signal.valid_signals():
            how = f"killed by {signal.Signals(-code).name}"
        else:
            how = f"exit code {code}"
        return PlannerFault(f"planner's process ended ({how}): os._exit, a crash or no memory")


def info_in_worker(spec: str, seconds: float | None = None,
                   memory_mb: int | None = None) -> PlannerInfo:
    """What a plug-in's class says about itself (name, summary, parameters), read in a worker,
    so showing a student's planner runs none of its code in this process. Importing it gets
    ``seconds`` (the user's time limit; None: no limit), as building it does."""
    worker = Worker(f"info {spec}", memory_mb)
    try:
        worker.call(("hello",), STARTUP_SECONDS)
        worker.send(("info", _absolute(spec)))
        if not worker.ready(seconds):
            raise PlannerFault(f"too slow to load: importing the planner took more than "
                               f"{seconds:g} s (planner stopped)")
        _, name, summary, doc, parameters = worker.receive(seconds)
    except PlannerFault as fault:
        raise PlannerError(str(fault)) from None
    finally:
        worker.stop()
    return PlannerInfo(name, summary, doc, tuple(
        Parameter(key, default, type(default)) for key, default in parameters))


def _absolute(spec: str) -> str:
    """A planner file as an absolute path: the worker's folder may not be ours."""
    code = code_file(spec)
    return spec if code is None else f"{code.resolve()}:{spec.rpartition(':')[2]}"


def _stop(process: BaseProcess, connection: Connection, tag: str) -> None:
    connection.close()
    if process.pid is not None:
        end_tree(process.pid, tag)
    if process.is_alive():
        process.kill()
    process.join(timeout=5.0)
