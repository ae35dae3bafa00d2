"""Each kernel's Python loop (small maps) and compiled loop (large maps) give identical results:
which one ran never changes a move (planners.kernel_choice)."""

import copy

import numpy as np
import pytest

from planners import astar_kernel, distance_kernel, joint_search, oracle_kernel, oracle_numpy
from planners.kernel_choice import compiled, is_small
from planners.maps import coarse
from planners.maps.grid import Grid


def random_grids(seed, count, max_side=36):
    """Random maps of every density, with and without corner cutting, and two free cells."""
    rng = np.random.default_rng(seed)
    while count:
        width, height = (int(v) for v in rng.integers(2, max_side, 2))
        grid = Grid(rng.random((width, height)) < rng.random() * 0.5,
                    corner_cutting=bool(rng.integers(2)))
        free = [tuple(int(v) for v in c) for c in np.argwhere(~grid.blocked)]
        if len(free) >= 2:
            count -= 1
            first, second = rng.choice(len(free), 2, replace=False)
            yield rng, grid, free[first], free[second]


def arrays(grid):
    steps = grid.step_offsets()
    return (np.frombuffer(grid.padded_free(), np.uint8),
            *(np.array([s[i] for s in steps], np.int64) for i in (0, 2, 3)))


@pytest.mark.parametrize("seed", range(3))
def test_breadth_first_loops_agree_through_stops_and_resumes(seed):
    for rng, grid, source, _ in random_grids(seed, 60):
        free, offsets, side_a, side_b = arrays(grid)
        wanted_cells = [i for i in rng.choice(free.size, 5, replace=False) if free[i]]
        pops = [int(rng.integers(1, 40)), int(rng.integers(1, 40)), 2**62]
        results = []
        for bfs in (distance_kernel._numpy_bfs, compiled("distance_loops").bfs):
            dist, queue = np.zeros(free.size, np.int32), np.empty(free.size, np.int32)
            dist[grid.index(source)], queue[0] = 1, grid.index(source)
            wanted = np.zeros(free.size, np.uint8)
            wanted[wanted_cells] = 1
            head, tail, steps = 0, 1, []
            for number, max_pops in enumerate(pops):
                remaining = len(wanted_cells) if number == 0 and wanted_cells else -1
                head, tail, left = bfs(free, offsets, side_a, side_b, grid.corner_cutting, dist,
                                       queue, head, tail, max_pops, wanted, remaining)
                steps.append((head, tail, left))
            results.append((steps, dist.tolist(), queue[:tail].tolist()))
        assert results[0] == results[1]


@pytest.mark.parametrize("weight", [0.0, 1.0, 2.5])
def test_astar_loops_agree(weight):
    for _, grid, start, goal in random_grids(int(weight * 10), 80):
        free, offsets, side_a, side_b = arrays(grid)
        costs = np.array([s[1] for s in grid.step_offsets()])
        python = astar_kernel._python_search(grid.padded_free(), grid.stride, grid.index(start),
                                             grid.index(goal), weight, grid.step_offsets(),
                                             not grid.corner_cutting)
        path, expansions = compiled("astar_loops").search(
            free, grid.stride, grid.index(start), grid.index(goal), weight, offsets, costs,
            side_a, side_b, not grid.corner_cutting)
        assert python == (path.tolist(), expansions)


def joint_run(monkeypatch, loops, grid, robot, target, model, limit, preferred, budgets,
              bound=None):
    """Everything a joint search shows, run by ``loops``: states after each budget, then the
    whole search, its trajectory when it ends optimal (tightened to ``bound`` after the first
    budget, when given)."""
    monkeypatch.setattr(oracle_kernel, "_loops", lambda free, stride: loops)
    search = joint_search.JointSearch(grid, robot, target, model, limit, preferred)
    seen = []
    for number, budget in enumerate(budgets):
        if number == 1 and bound is not None:
            search.tighten(bound)
        search.advance(budget)
        seen.append((search.status, search.count, search.index, list(search.bounds)))
    search.advance()
    seen.append((search.status, list(search.bounds), search.robots[:search.count].tolist(),
                 search.targets[:search.count].tolist()))
    if search.status == joint_search.OPTIMAL:
        seen.append(search.trajectory())
    return seen


@pytest.mark.parametrize("seed", range(3))
def test_joint_search_loops_agree_on_states_order_and_trajectory(monkeypatch, seed):
    for rng, grid, robot, target in random_grids(100 + seed, 50):
        model = "stationary" if rng.random() < 0.2 else "minimax"
        limit = int(rng.integers(20, 5000)) if rng.random() < 0.3 else None
        preferred = None
        if rng.random() < 0.3:
            preferred = (robot[0] + int(rng.integers(-1, 2)), robot[1] + int(rng.integers(-1, 2)))
        budgets = [int(rng.integers(1, 300)) for _ in range(3)]
        bound = int(rng.integers(2, 40)) if rng.random() < 0.4 else None
        runs = [joint_run(monkeypatch, loops, grid, robot, target, model, limit, preferred,
                          budgets, bound) for loops in (oracle_numpy, compiled("oracle_loops"))]
        assert runs[0] == runs[1]


@pytest.mark.parametrize("loops", ["numpy", "compiled"])
def test_a_search_tightened_by_a_true_bound_finds_the_same_trajectory_from_fewer_states(
        monkeypatch, loops):
    """A search told that the catch takes at most U moves (U at least the optimum, as a peer's
    simulated episode is), at its start, midway or twice, ends with the optimum and the
    trajectory of the search without a bound, having kept no more states."""
    chosen = oracle_numpy if loops == "numpy" else compiled("oracle_loops")
    monkeypatch.setattr(oracle_kernel, "_loops", lambda free, stride: chosen)
    fewer = 0
    for rng, grid, robot, target in random_grids(31, 60):
        plain = joint_search.JointSearch(grid, robot, target)
        plain.advance()
        if plain.status != joint_search.OPTIMAL:
            continue
        optimum = plain.lower_bound
        for slack, midway in ((0, False), (0, True), (int(rng.integers(1, 6)), False)):
            tight = joint_search.JointSearch(grid, robot, target)
            if midway:
                tight.advance(int(rng.integers(1, 200)))
                tight.tighten(optimum + slack + 3)
            tight.tighten(optimum + slack)
            tight.advance()
            assert (tight.status, tight.lower_bound) == (joint_search.OPTIMAL, optimum)
            assert tight.trajectory() == plain.trajectory()
            assert tight.count <= plain.count
            fewer += tight.count < plain.count
    assert fewer >= 20


@pytest.mark.parametrize("loops", ["numpy", "compiled"])
def test_a_searchs_lower_bound_holds_at_every_level_and_beats_its_depth_far_apart(
        monkeypatch, loops):
    """What an unfinished search proves (the interceptor hides its slow calls behind it) is
    never more than the optimum, never falls as the search goes on, and, where the robot
    starts far from the target, is more than the levels searched."""
    chosen = oracle_numpy if loops == "numpy" else compiled("oracle_loops")
    monkeypatch.setattr(oracle_kernel, "_loops", lambda free, stride: chosen)
    stronger = 0
    for _, grid, robot, target in random_grids(47, 60, max_side=48):
        search = joint_search.JointSearch(grid, robot, target)
        bounds = []
        while search.status == joint_search.SEARCHING:
            bounds.append(search.lower_bound)
            search.advance(one_level=True)
        if search.status != joint_search.OPTIMAL:
            continue
        assert bounds == sorted(bounds) and bounds[-1] <= search.lower_bound
        stronger += any(bound > depth + 1 for depth, bound in enumerate(bounds))
    assert stronger >= 10


def test_numpy_rehash_keeps_every_key_findable():
    rng = np.random.default_rng(3)
    keys = np.unique(rng.integers(0, 10**9, 3000))
    old = np.full(1 << 13, oracle_kernel.EMPTY, np.int64)
    shift = np.uint64(64 - 13 + 3)
    assert all(oracle_kernel.insert(old, shift, key) for key in keys)
    table = np.full(1 << 14, oracle_kernel.EMPTY, np.int64)
    oracle_numpy.rehash(old, table, np.uint64(64 - 14 + 3))
    assert not any(compiled("oracle_loops").insert(table, np.uint64(64 - 14 + 3), key)
                   for key in keys)
    assert np.count_nonzero(table != oracle_kernel.EMPTY) == keys.size


def test_passable_blocks_agree():
    for rng, grid, _, _ in random_grids(7, 40, max_side=60):
        m = int(rng.integers(2, 12))
        compiled_blocks = coarse._compiled()(grid.blocked, m, grid.corner_cutting)
        assert is_small(grid.width, grid.height)
        assert (coarse._passable_blocks(grid.blocked, m, grid.corner_cutting)
                == compiled_blocks).all()


def test_a_numpy_search_keeps_its_loops_when_the_compiled_ones_load_midway(monkeypatch):
    """A search begun in numpy on a small map keeps each state's parent and, where it fits, marks
    its states in a bitset only the numpy loops read; if the process loads the compiled loops
    before it ends (a planner on a large map), it goes on with numpy's and finds what a compiled
    search finds; so does a copy of it, whose bitset is rebuilt from its states."""
    strip = Grid.empty(1, 4000)  # too many cells for a bitset: the hash table, numpy's loops
    cases = [(strip, (0, 10), (0, 60))] + [case[1:] for case in random_grids(7, 12)]
    for grid, robot, target in cases:
        monkeypatch.setattr(oracle_kernel, "_loops", lambda free, stride: oracle_numpy)
        begun = joint_search.JointSearch(grid, robot, target)
        begun.advance(40)
        copied = copy.deepcopy(begun, {id(grid): grid})  # as the game's rewind checkpoints do
        monkeypatch.undo()  # the compiled loops are loaded (tests/conftest.py): they serve now
        whole = joint_search.JointSearch(grid, robot, target)
        whole.advance()
        for search in (begun, copied):
            search.advance()
            assert (search.status, search.bounds) == (whole.status, whole.bounds)
            assert np.array_equal(search.robots[:search.count], whole.robots[:whole.count])
            assert np.array_equal(search.targets[:search.count], whole.targets[:whole.count])
            if whole.status == joint_search.OPTIMAL:
                assert search.trajectory() == whole.trajectory()


def test_the_numpy_bitset_holds_what_the_hash_table_holds():
    rng = np.random.default_rng(5)
    cells = 9604  # a 96 x 96 map, padded
    bits = oracle_numpy.dense_table(cells)
    table = np.full(1 << 15, oracle_kernel.EMPTY, np.int64)
    shift = np.uint64(64 - 15 + 3)
    held: set[int] = set()
    for _ in range(20):
        keys = np.unique(rng.integers(0, cells * cells, 600))
        for store, slots in ((bits, np.uint64(0)), (table, shift)):
            fresh = keys[~oracle_numpy._contains(store, slots, keys)]
            oracle_numpy._add(store, slots, fresh)
        held.update(keys.tolist())
        probes = np.concatenate([keys, rng.integers(0, cells * cells, 600)])
        expected = np.array([key in held for key in probes.tolist()])
        assert np.array_equal(oracle_numpy._contains(bits, np.uint64(0), probes), expected)
        assert np.array_equal(oracle_numpy._contains(table, shift, probes), expected)
    assert oracle_numpy.dense_table(30003) is None  # a 1 x 9999 strip: the hash table serves


def test_numpy_replies_follow_the_course_rule_for_every_nearby_pair():
    """The vectorised minimax reply is the course's rule (planners.targets.minimax_step) for
    every robot cell within four cells of every target cell, walls next to both included."""
    from planners.targets import minimax_step

    rng = np.random.default_rng(7)
    for density in np.linspace(0.1, 0.7, 25):
        grid = Grid(rng.random((12, 11)) < density)
        free, stride = np.frombuffer(grid.padded_free(), np.uint8), grid.stride
        cells = [tuple(int(v) for v in c) for c in np.argwhere(~grid.blocked)]
        pairs = [(robot, target) for target in cells for robot in cells
                 if max(abs(robot[0] - target[0]), abs(robot[1] - target[1])) <= 4]
        robots = np.array([grid.index(robot) for robot, _ in pairs], np.int64)
        targets = np.array([grid.index(target) for _, target in pairs], np.int64)
        answers = oracle_numpy._replies(free, stride, oracle_kernel.MINIMAX, robots, targets,
                                        oracle_numpy._around(free, stride, robots))
        assert [grid.cell(int(a)) for a in answers] == [
            minimax_step(grid, target, robot) for robot, target in pairs]
