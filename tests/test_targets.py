import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from planners.maps.grid import Grid
from planners.targets import (
    Flee,
    Minimax,
    PolicyError,
    RandomWalk,
    Scripted,
    Stationary,
    Steered,
    create_policy,
    minimax_step,
)
from tests.strategies import worlds

RNG = np.random.default_rng(0)


def protocol_minimax(blocked: np.ndarray, target, robot):
    """The rule exactly as course-protocol.md words it, written independently."""
    w, h = blocked.shape

    def ok(c):
        return 0 <= c[0] < w and 0 <= c[1] < h and not blocked[c]

    tx, ty = target
    candidates = [c for c in [(tx - 1, ty), (tx, ty - 1), (tx, ty + 1), (tx + 1, ty)] if ok(c)]
    if not candidates:
        return target
    rx, ry = robot
    around = [(rx + dx, ry + dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1) if (dx, dy) != (0, 0)]
    around = [a for a in around if ok(a)]

    def d(c):
        return min([math.dist(c, robot)] + [math.dist(c, a) for a in around])

    best = candidates[0]
    for c in candidates[1:]:
        if d(c) > d(best):
            best = c
    return best


@settings(max_examples=300, deadline=None)
@given(world=worlds())
def test_minimax_follows_its_rule(world):
    grid = world.grid
    assert minimax_step(grid, world.target, world.robot) == protocol_minimax(
        grid.blocked, world.target, world.robot
    )


def test_minimax_ties_go_to_the_first_candidate():
    grid = Grid.empty(5, 5)
    # Robot straight below: left (1,2) and right (3,2) tie; left comes first in the order.
    assert minimax_step(grid, (2, 2), (2, 0)) == (2, 3)
    # Robot far away on the diagonal line x = y: (tx-1, ty) and (tx, ty-1) tie.
    assert minimax_step(Grid.empty(9, 9), (4, 4), (8, 8)) == (3, 4)


def test_walled_in_target_stays():
    blocked = np.ones((3, 3), dtype=bool)
    blocked[1, 1] = False
    assert minimax_step(Grid(blocked), (1, 1), (0, 0)) == (1, 1)


@settings(max_examples=100, deadline=None)
@given(world=worlds(), seed=st.integers(0, 1000))
def test_every_policy_moves_at_most_one_free_step(world, seed):
    grid = world.grid
    rng = np.random.default_rng(seed)
    allowed = {world.target, *grid.target_neighbours(world.target)}
    for policy in (Minimax(), RandomWalk(), Stationary(), Flee()):
        assert policy.next_cell(grid, world.target, world.robot, rng) in allowed


def test_random_walk_is_reproducible_from_its_seed():
    grid = Grid.empty(10, 10)

    def walk(seed):
        rng, cell, out = np.random.default_rng(seed), (5, 5), []
        for _ in range(20):
            cell = RandomWalk().next_cell(grid, cell, (0, 0), rng)
            out.append(cell)
        return out

    assert walk(3) == walk(3) and walk(3) != walk(4)


def test_flee_prefers_the_true_distance_over_the_straight_line():
    # The robot is behind a wall at x = 3 with a gap at the top (y = 4). In straight line (5, 1)
    # is farthest, so minimax goes there; around the wall (4, 0) is 7 robot moves away and
    # (5, 1) only 6, so flee goes down.
    blocked = np.zeros((7, 5), dtype=bool)
    blocked[3, :4] = True
    grid = Grid(blocked)
    assert minimax_step(grid, (4, 1), (2, 1)) == (5, 1)
    assert Flee().next_cell(grid, (4, 1), (2, 1), RNG) == (4, 0)


def test_scripted_and_steered_targets():
    grid = Grid.empty(4, 4)
    scripted = Scripted([(1, 0), (3, 3), (1, 1)])
    cells = [(0, 0)]
    for _ in range(4):
        cells.append(scripted.next_cell(grid, cells[-1], (3, 0), RNG))
    assert cells == [(0, 0), (1, 0), (1, 0), (1, 1), (1, 1)]  # the jump to (3, 3) is skipped
    steered = Steered()
    assert steered.next_cell(grid, (1, 1), (3, 3), RNG) == (1, 1)
    steered.press((0, 1))
    assert steered.next_cell(grid, (1, 1), (3, 3), RNG) == (1, 2)
    steered.press((1, 1))  # not a target move
    assert steered.next_cell(grid, (1, 2), (3, 3), RNG) == (1, 2)


def test_unknown_policy_names_the_choices():
    try:
        create_policy("sneaky")
    except PolicyError as error:
        assert "minimax" in str(error) and "sneaky" in str(error)
    else:
        raise AssertionError("expected a ValueError")
