"""Planners through the course adapter on thin maps (a long corridor, perfect mazes), each in
a fresh process: where the numpy loops of a small map pay per frontier, not per cell.

    PYTHONPATH=. python benchmarks/thin_maps.py [--planners interceptor,chase,astar]

Every map has under 10,000 cells, so a fresh process never loads numba (planners.kernel_choice)
and the kernels run their Python and numpy loops. The loop is benchmarks/course_loop.py's (the
course protocol, real-time clock, minimax target). One JSON line per planner and scene, with
whether the process had loaded numba.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import sys

import numpy as np


def scenes() -> list[tuple[str, np.ndarray, tuple[int, int], tuple[int, int]]]:
    """(name, map, robot, target): a 9999 x 1 corridor, and 99 x 99 mazes corner to corner."""
    from planners.maps.generators import maze

    corridor = np.zeros((9999, 1), bool)
    return [("corridor-9999x1", corridor, (9000, 0), (100, 0))] + [
        (f"maze-99x99-{seed}", maze(99, 99, seed), (0, 0), (98, 98)) for seed in (1, 2)]


def play(task: tuple[str, int]) -> dict:
    planner, number = task
    from course_loop import course_loop

    from planners.to_course import course_planner

    name, blocked, robot, target = scenes()[number]
    result = course_loop(course_planner(planner), blocked.astype(float), robot, target,
                         20_000, real_clock=True)
    return {"planner": planner, "scene": name, **result, "numba": "numba" in sys.modules}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--planners", default="interceptor,chase,astar")
    args = parser.parse_args()
    spawn = multiprocessing.get_context("spawn")  # a fresh interpreter per episode
    for planner in args.planners.split(","):
        for number in range(len(scenes())):
            with spawn.Pool(1) as pool:
                print(json.dumps(pool.apply(play, ((planner, number),))), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
