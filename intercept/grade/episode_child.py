"""A batch of one student's graded episodes in their own process (``python -m
intercept.grade.episode_child``), run by intercept.grade.jobs in the submission's temporary
working folder.

It reads the pickled requests on stdin (the planner spec, the grid, the starts, the settings;
never a path to the scenes; with ``--check-paper`` also one request for the paper check),
plays each episode with a fresh guarded worker of the student's planner (a fresh import:
nothing carries over from one episode to the next but files), and writes one JSON line per
episode or check, as it ends, on a private copy of its stdout: the student's prints (and
anything its worker inherits) go to stderr.
"""

from __future__ import annotations

import json
import os
import pickle
import signal
import sys
import threading
import time
from typing import Any

import numpy as np

from game.engine.guard import Limits, planner_factory
from game.engine.session import build_episode
from intercept.grade.paper_check import check_submission
from intercept.grade.settings import Settings
from planners.errors import InterceptError
from planners.maps.grid import Grid
from planners.maps.scenario import Scenario
from planners.maps.world import World

TRACEBACK_CHARS = 2000
WATCH_SECONDS = 0.5


def play(spec: str, blocked: np.ndarray, robot: tuple[int, int], target: tuple[int, int],
         settings: Settings) -> dict[str, Any]:
    """The episode's figures as plain values (``kind``: played, or load if never started)."""
    world = World(Grid(blocked), robot, target)
    scenario = Scenario(world, spec, {}, clock=settings.clock, max_moves=settings.max_moves)
    limits = Limits(settings.move_seconds, settings.memory_mb)
    try:
        episode = build_episode(scenario, rewindable=False, time_limit=settings.move_seconds,
                                make_planner=planner_factory(limits))
    except InterceptError as error:
        return {"kind": "load", "caught": False, "moves": 0, "reason": str(error)}
    started = time.monotonic()
    reason = None
    while not episode.finished:
        episode.play_round()
        spent = time.monotonic() - started
        if spent > settings.episode_seconds and not episode.finished:
            reason = f"episode time limit: {settings.episode_seconds:g} s at move {episode.moves}"
            break
    episode.close()
    ms = np.array([r.seconds * 1000.0 for r in episode.rounds] or [0.0])
    ending = episode.ending
    return {
        "kind": "played",
        "caught": bool(ending and ending.caught),
        "moves": episode.moves,
        "reason": reason or (ending.reason if ending else "not finished"),
        "ms_mean": round(float(ms.mean()), 3),
        "ms_p95": round(float(np.percentile(ms, 95)), 3),
        "ms_max": round(float(ms.max()), 3),
        "lost_moves": int(sum(r.movetime - 1 for r in episode.rounds)),
        "seconds": round(time.monotonic() - started, 3),
        "traceback": (ending.traceback or "")[-TRACEBACK_CHARS:] if ending else "",
    }


def _end_with_parent() -> None:
    """Stop this episode (and its process group) once the process that started it is gone: a
    lost Dask worker's episodes are run again elsewhere, this one is not needed."""
    parent = os.getppid()
    while True:
        time.sleep(WATCH_SECONDS)
        if os.getppid() != parent:
            os.killpg(os.getpgrp(), signal.SIGKILL)


def main() -> None:
    threading.Thread(target=_end_with_parent, daemon=True, name="parent watchdog").start()
    out = os.fdopen(os.dup(1), "w", encoding="utf-8")  # not inherited by the workers
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    for kind, *request in pickle.load(sys.stdin.buffer):
        result = check_submission(*request) if kind == "check" else play(*request)
        out.write(json.dumps(result) + "\n")
        out.flush()


if __name__ == "__main__":
    main()
