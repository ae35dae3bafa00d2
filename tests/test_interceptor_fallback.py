"""The interceptor when its first search cannot finish (issue 18): never behind the peers whose
episodes it simulates (astar replanned every move, chase), and still optimal when the search
rooted along its walk gets the later large calls."""

from __future__ import annotations

import time

import numpy as np

from game.engine.episode import Episode
from intercept.suites import random_scenes
from planners.call_budget import GROWTH_SECONDS, CallBudget, hidden_calls
from planners.joint_search import OPTIMAL, SEARCHING, JointSearch
from planners.maps.grid import Grid
from planners.maps.world import World
from planners.registry import create_planner
from planners.rollouts import best
from planners.targets import Minimax

#: Budgets in states only (the seconds cap far away), small enough that the first call cannot
#: finish the search on these maps.
TIGHT = {"call_states": 400, "budget": 200, "lookahead": 4, "call_seconds": 60.0}


def moves(world: World, planner: str, **params: object) -> int | None:
    """Moves to catch the minimax target (logical clock), None if not caught."""
    episode = Episode(world, create_planner(planner, **params), Minimax(), max_moves=2000,
                      rewindable=False)
    episode.run()
    return episode.moves if episode.ending.caught else None


def _within(found: int, best: int) -> bool:
    """The issue's tolerance: 2 % or 2 moves, whichever is larger."""
    return found <= max(best + 2, best * 1.02)


def test_with_a_first_search_too_small_it_is_never_behind_astar_or_chase():
    behind = []
    for scene in random_scenes(32, 32, 0.3, 30, seed=9) + random_scenes(24, 24, 0.25, 20,
                                                                         seed=7):
        world = scene.world()
        peers = [m for m in (moves(world, "astar"), moves(world, "chase")) if m is not None]
        mine = moves(world, "interceptor", **TIGHT)
        if peers:
            assert mine is not None, scene.name
            if mine > min(peers):
                behind.append((scene.name, mine, min(peers)))
    assert not behind


def test_a_first_search_cut_short_still_finds_the_optimum():
    """Scenes whose first call reaches only 30 % of the states the optimum needs (as
    brc000d-3's first call did, 1.5 of 2.3 million): the robot walks along the unfinished
    search while a search rooted on its way runs in the next large calls."""
    results = []
    for scene in random_scenes(100, 100, 0.3, 30, seed=4):
        world = scene.world()
        search = JointSearch(world.grid, world.robot, world.target)
        search.advance()
        if search.status != OPTIMAL or search.lower_bound < 30:
            continue
        mine = moves(world, "interceptor", call_states=int(0.3 * search.count),
                     call_seconds=60.0)
        peers = [m for m in (moves(world, "astar"), moves(world, "chase")) if m is not None]
        results.append((scene.name, mine, search.lower_bound, min(peers)))
    assert len(results) >= 20
    assert all(mine is not None and _within(mine, optimum) and mine <= peer
               for _, mine, optimum, peer in results), results
    assert sum(mine == optimum for _, mine, optimum, _ in results) >= 0.9 * len(results)


def test_slow_calls_stay_above_the_95th_percentile():
    """An episode of n calls hides k slow ones above its (interpolated) 95th percentile
    exactly when k <= hidden_calls(n)."""
    for n in (1, 2, 7, 20, 21, 44, 50, 155, 1279):
        k = hidden_calls(n)
        fast, slow = [0.001] * (n - k), [1.0] * k
        assert np.percentile(fast + slow, 95) == 0.001, n
        if n - k > 0:
            assert np.percentile(fast[1:] + slow + [1.0], 95) > 0.001, n


def test_a_growth_that_does_not_fit_waits_and_the_search_ends_the_same():
    """A timed search stops before a growth of its tables that would pass its deadline (here
    one already passed), and once allowed to grow finds the same optimum and trajectory."""
    for scene in random_scenes(64, 64, 0.25, 10, seed=5):  # one that outgrows its tables
        world = scene.world()
        untimed = JointSearch(world.grid, world.robot, world.target)
        untimed.advance()
        if untimed.status == OPTIMAL and untimed.count > 20_000:
            break
    timed = JointSearch(world.grid, world.robot, world.target)
    size = timed.table.size
    timed.advance(deadline=time.perf_counter() - 1.0)
    assert timed.growth_deferred and timed.status == SEARCHING and timed.table.size == size
    timed.advance()
    assert not timed.growth_deferred
    assert timed.status == OPTIMAL and timed.lower_bound == untimed.lower_bound
    assert timed.trajectory() == untimed.trajectory()


def test_a_first_call_that_follows_its_reset_at_once_counts_the_resets_time():
    """Through the course adapter the reset (loading the compiled kernels on a large map) and
    the first call are one student call: together they must stay under the course's 2 s."""
    budget = CallBudget(budget=1000, call_states=3_000_000, call_seconds=1.0, heavy_calls=16)
    budget.reset(500, 500, reset_seconds=0.7)
    allowance = budget.allowance()
    assert allowance.deadline - allowance.started <= 1.0 - 0.7 + 1e-9
    assert allowance.growth_deadline - allowance.started <= GROWTH_SECONDS - 0.7 + 1e-9

    budget.reset(500, 500, reset_seconds=0.7)
    budget.reset_ended -= 1.0  # the game: the first call comes a second after its reset
    allowance = budget.allowance()
    assert allowance.deadline - allowance.started >= 1.0 - 1e-9

    budget.reset(500, 500, reset_seconds=0.7)
    budget.end_call(heavy=True, seconds=0.3)
    budget.prove(1000)  # a long episode: a second large call is allowed
    allowance = budget.allowance()  # at once after the first: still never pays for the reset
    assert allowance.deadline - allowance.started >= 1.0 - 1e-9


def test_an_ordinary_calls_reach_is_what_its_searches_reached():
    """Where a search is rooted ahead depends on the states ordinary calls reach: their budget
    compiled, a few hundred in numpy's loops (a small map in a fresh process)."""
    budget = CallBudget(budget=1000, call_states=3_000_000, call_seconds=1.0, heavy_calls=16)
    budget.reset(50, 50, reset_seconds=0.0)
    assert budget.light_reach == 1000
    for _ in range(12):
        budget.reached(300)
    assert 300 <= budget.light_reach <= 301
    for _ in range(12):
        budget.reached(5000)  # a call never reaches more than its budget
    assert 999 <= budget.light_reach <= 1000
    budget.reset(50, 50, reset_seconds=0.0)
    assert budget.light_reach == 1000


def test_a_timed_chunk_ends_with_its_level_once_its_time_has_passed():
    """On a corridor a few hundred states span as many levels (in numpy a tenth of a
    millisecond each): a chunk whose time has passed stops at the end of the level it is in."""
    grid = Grid.empty(1, 400)
    late = JointSearch(grid, (0, 0), (0, 300))
    late.advance(250, stop=time.perf_counter() - 1.0)
    on_time = JointSearch(grid, (0, 0), (0, 300))
    on_time.advance(250)
    assert late.status == on_time.status == SEARCHING
    assert late.depth == 1 < on_time.depth


def test_a_finished_peer_bounds_the_search_rooted_where_it_starts():
    """When a peer's simulated episode from a pending search's root is done, that search keeps
    no state that could not catch within the peer's moves, and the episode still catches no
    later than the peers."""
    bounded = 0
    for scene in random_scenes(32, 32, 0.3, 12, seed=9):
        world = scene.world()
        planner = create_planner("interceptor", **TIGHT)
        episode = Episode(world, planner, Minimax(), max_moves=2000, rewindable=False)
        while not episode.finished:
            episode.play_round()
            pending, rollouts = planner._pending, planner._rollouts
            peer = best(rollouts)
            if pending is not None and peer is not None and pending.status == SEARCHING:
                assert pending.bound == len(peer.robots) - 1
                bounded += 1
        peers = [m for m in (moves(world, "astar"), moves(world, "chase")) if m is not None]
        assert episode.ending.caught and episode.moves <= min(peers), scene.name
    assert bounded >= 5
