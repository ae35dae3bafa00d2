"""Predicted episodes of the interceptor's peers (chase, A* replanned every move) against the
model of the target, so that the interceptor can fall back on the better of them.

Both peers are deterministic functions of (robot, target), and so is a modelled target, so each
peer's whole episode from a state can be simulated ahead of time; the interceptor simulates them
a little per call while its exact search runs, and follows the one that catches sooner when the
search is not done in time. Following a simulated trajectory costs nothing per move.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from planners.astar import first_step
from planners.astar_kernel import compiled_astar
from planners.chase import chase_step
from planners.distances import Reach, around
from planners.joint_search import JointSearch
from planners.maps.grid import Cell, Grid, is_caught
from planners.targets import TargetPolicy

Step = Callable[[Cell, Cell], Cell]

def chase_rule(grid: Grid) -> Step:
    """The chase planner's move (planners.chase): exact breadth-first distances each move."""
    reach = Reach(grid)

    def step(robot: Cell, target: Cell) -> Cell:
        reach.start(target)
        reach.extend(wanted=around(robot))
        return chase_step(grid, robot, target, reach.distance)

    return step


def astar_rule(grid: Grid) -> Step:
    """The astar planner's move: the first step of an A* path to the target's cell."""

    def step(robot: Cell, target: Cell) -> Cell:
        path, _ = compiled_astar(grid, robot, target, 1.0)
        return first_step(path, robot)

    return step


class Rollout:
    """One peer's predicted episode from a root state, extended by :meth:`advance`."""

    def __init__(self, grid: Grid, robot: Cell, target: Cell, step: Step,
                 policy: TargetPolicy, limit: int) -> None:
        self.grid, self.step, self.policy, self.limit = grid, step, policy, limit
        self.robots, self.targets = [robot], [target]
        self.done = False
        self.seconds = 0.0  # spent simulating it

    @property
    def pace(self) -> float:
        """Seconds a simulated move has taken (0 before the first)."""
        return self.seconds / max(len(self.robots) - 1, 1)

    @property
    def caught(self) -> bool:
        return is_caught(self.robots[-1], self.targets[-1])

    def advance(self, deadline: float | None, steps: int) -> None:
        """Simulate up to ``steps`` moves, until the catch, ``limit`` moves, or ``deadline``
        (perf_counter, None: none; it binds only on a slow machine, so that rollouts replay
        exactly). A move is not begun when the time left cannot hold one at the pace so far:
        in numpy one move of a peer on a long corridor takes tens of milliseconds."""
        rng = np.random.default_rng(0)
        began = time.perf_counter()
        for _ in range(steps):
            if self.done or (deadline is not None and time.perf_counter() + self.pace >= deadline):
                break
            robot, target = self.robots[-1], self.targets[-1]
            move = self.step(robot, target)
            self.targets.append(self.policy.next_cell(self.grid, target, robot, rng))
            self.robots.append(move)
            self.done = self.caught or len(self.robots) > self.limit
        self.seconds += time.perf_counter() - began


def advance_all(rollouts: list[Rollout], deadline: float | None, steps: int) -> None:
    """Advance each rollout by up to ``steps`` moves, until ``deadline`` (None: no time
    limit): a first move each, then one at a time, the quickest a move first. Only a finished
    episode bounds what following it costs, and where the time cannot finish them all (numpy's
    loops on a small map) it finishes the cheapest rather than leaving each half done."""
    new = [rollout for rollout in rollouts if not rollout.seconds]
    for rollout in new:
        rollout.advance(deadline, 1)
    for rollout in sorted(rollouts, key=lambda rollout: rollout.pace):
        rollout.advance(deadline, steps - (rollout in new))


def best(rollouts: list[Rollout]) -> Rollout | None:
    """The rollout that catches in the fewest moves (the first on ties), if one is done."""
    caught = [r for r in rollouts if r.done and r.caught]
    return min(caught, key=lambda r: len(r.robots)) if caught else None


def bound_search(search: JointSearch, rollouts: list[Rollout]) -> bool:
    """Tighten ``search`` by the best finished peer's episode from its root (a peer catches in
    that many moves, so the optimum takes no more); whether there was one."""
    peer = best(rollouts)
    if peer is None or (peer.robots[0], peer.targets[0]) != search.root:
        return False
    search.tighten(len(peer.robots) - 1)
    return True
