"""The worker process a plug-in planner runs in (the other end of game.engine.process_planner).

It serves one planner over a pipe: create it, reset it on a grid, plan one move at a time. Every
fault of the planner's code, ``sys.exit`` and ``MemoryError`` included, is answered as a
("fault", reason) message instead of ending the worker; what cannot be caught (``os._exit``, a
crash, a kill past the time limit) ends only this process, and the engine reports it. Before
any plug-in code runs, the worker limits its own address space, points its standard output and
error at its owner's output pipe (game.engine.planner_output: never the caller's own
descriptors, so a plug-in's prints cannot corrupt ``--json`` output nor garble a terminal app)
and every other inherited descriptor but its request pipe at /dev/null (a planner writing
garbage everywhere reaches no helper process), marks itself so that every process the plug-in
starts can be found and ended with it (game.engine.process_tree), ignores Ctrl+C (its owner
stops it) and starts a watchdog thread that ends it, and what it started, once its owner is
gone (the worker's parent is a fork server, so the parent's death says nothing).

Answers are reduced to plain values here (two ints, the project's own event classes), so the
parent never unpickles an object of the plug-in's making by accident. This isolates faults, not
malice: the plug-in still runs with the user's rights.
"""

from __future__ import annotations

import contextlib
import os
import resource
import signal
import sys
import threading
import time
from multiprocessing.connection import Connection
from typing import Any

import numpy as np

from game.engine.faults import PlannerFault, answer_cell, planner_fault
from game.engine.process_tree import end_tree, mark_worker
from planners import events
from planners.maps.grid import Grid
from planners.protocol import Planner
from planners.registry import PLAIN, class_info, create_planner, planner_class

EVENT_TYPES = tuple(
    kind for kind in vars(events).values()
    if isinstance(kind, type) and kind.__module__ == events.__name__
)
WATCH_SECONDS = 0.5


def main(connection: Connection, output: Connection, memory_mb: int | None, owner: int,
         tag: str) -> None:
    """Serve requests until the pipe closes or the ``owner`` process ends."""
    _contain(connection, output, memory_mb, owner, tag)
    try:
        _serve(connection, memory_mb)
    finally:
        end_tree(os.getpid(), tag, include_root=False)


def _serve(connection: Connection, memory_mb: int | None) -> None:
    planner: Planner | None = None
    while True:
        try:
            request = connection.recv()
        except (EOFError, OSError):
            return  # the parent closed the pipe or died
        try:
            reply, planner = _handle(request, planner)
        except BaseException as error:  # noqa: B036  # the plug-in's faults, sys.exit included
            reason, where = planner_fault(error)
            if isinstance(error, MemoryError) and memory_mb is not None:
                reason = f"planner ran out of memory (limit {memory_mb} MB)"
            reply = ("fault", reason, where)
        try:
            connection.send(reply)
        except (EOFError, OSError):
            return
        except Exception as error:  # an answer that does not pickle: nothing was sent yet
            connection.send(("fault", f"planner's answer cannot be passed on: {error}", None))


def _contain(connection: Connection, output: Connection, memory_mb: int | None, owner: int,
             tag: str) -> None:
    _redirect(connection.fileno(), output)
    mark_worker(tag)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # multiprocessing ends a daemonic worker with SIGTERM when the process that started it
    # exits: end what the plug-in started first, or a daemon it forked (in a session of its
    # own, found only as this process's descendant) would spin on for ever.
    signal.signal(signal.SIGTERM, lambda signum, frame: _end(tag))
    threading.Thread(target=_watch, args=(owner, tag), daemon=True,
                     name="owner watchdog").start()
    if memory_mb is not None:
        _, hard = resource.getrlimit(resource.RLIMIT_AS)
        limit = memory_mb * 1024 * 1024
        if hard != resource.RLIM_INFINITY:
            limit = min(limit, hard)  # the user's own ulimit is lower still: keep it
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))  # the plug-in cannot raise it


def _redirect(keep: int, output: Connection) -> None:
    """Standard output and error to ``output``, standard input and every other descriptor but
    ``keep`` to /dev/null."""
    null = os.open(os.devnull, os.O_RDWR)
    os.dup2(null, 0)
    os.dup2(output.fileno(), 1)
    os.dup2(output.fileno(), 2)
    output.close()
    sys.stdout = sys.stderr
    for descriptor in _open_descriptors():
        if descriptor > 2 and descriptor not in (keep, null):
            with contextlib.suppress(OSError):  # not open (the listing's own descriptor)
                os.fstat(descriptor)
                os.dup2(null, descriptor)
    if null > 2:
        os.close(null)


def _open_descriptors() -> list[int]:
    try:
        return [int(name) for name in os.listdir("/proc/self/fd")]
    except OSError:  # no /proc (macOS): the usual range
        return list(range(3, 256))


def _watch(owner: int, tag: str) -> None:
    """End this process, and what it started, soon after ``owner`` ends (killed, or Ctrl+C),
    even while the plug-in's code spins in the main thread."""
    while True:
        time.sleep(WATCH_SECONDS)
        try:
            os.kill(owner, 0)
        except (ProcessLookupError, PermissionError):  # gone (or its number reused by another
            _end(tag)  # user's process)


def _end(tag: str) -> None:
    """End every process the plug-in started, then this one."""
    end_tree(os.getpid(), tag, include_root=False)
    os._exit(1)


def _handle(request: tuple[Any, ...],
            planner: Planner | None) -> tuple[tuple[Any, ...], Planner | None]:
    kind = request[0]
    if kind == "hello":
        return ("ok",), planner
    if kind == "info":
        info = class_info(planner_class(request[1]))
        parameters = [(p.name, p.default) for p in info.parameters]
        return ("ok", info.name, info.summary, info.doc, parameters), planner
    if kind == "create":
        _, spec, params = request
        created = create_planner(spec, **params)
        return ("ok", str(getattr(created, "name", spec)), _plain_parameters(created)), created
    if planner is None:
        raise PlannerFault("planner used before it was created")
    if kind == "reset":
        _, blocked, corner_cutting, robot, target = request
        planner.reset(Grid(np.asarray(blocked, dtype=bool), corner_cutting), robot, target)
        return ("ok",), planner
    if kind == "plan":
        _, robot, target, record = request
        return _plan(planner, robot, target, record), planner
    if kind == "learned":
        learned = {answer_cell(cell): float(h) for cell, h in planner.learned_heuristic().items()}
        return ("ok", learned), planner
    raise PlannerFault(f"unknown request {kind!r}")


def _plan(planner: Planner, robot: Any, target: Any, record: bool) -> tuple[Any, ...]:
    """One planning call; with ``record``, the events grouped by the step that emitted them,
    so the parent can replay the search expansion by expansion."""
    search = planner.search(robot, target, record=record)
    if not record:
        move = search.run()
        return ("move", answer_cell(move), [(search.expansions, [])])
    steps: list[tuple[int, list[events.Event]]] = []
    while not search.finished:
        before = search.expansions
        found = [event for event in search.step(1) if isinstance(event, EVENT_TYPES)]
        steps.append((search.expansions - before, found))
    return ("move", answer_cell(search.move), steps)


def _plain_parameters(planner: Planner) -> dict[str, Any]:
    """The planner's parameters, keeping only values that are plain numbers, text or flags."""
    try:
        values = planner.parameters()
    except Exception:
        return {}
    return {str(k): v for k, v in values.items() if type(v) in PLAIN}
