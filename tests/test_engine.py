import math
from dataclasses import replace

import numpy as np
import pytest

from game.engine.episode import Episode, LogicalClock, PlanningTimer, RealTimeClock
from game.engine.session import build_episode
from planners.events import Emit
from planners.maps.builtin import builtin_scenario
from planners.maps.grid import Cell, Grid
from planners.maps.world import World, WorldError
from planners.protocol import Planner, SearchSteps
from planners.registry import create_planner
from planners.targets import Minimax, RandomWalk, Scripted, Stationary


class Scripted_Robot(Planner):
    """A test robot that plays a fixed list of moves (or raises, or jumps)."""

    name = "scripted-robot"

    def __init__(self, moves=(), fail_at=None) -> None:
        super().__init__()
        self.moves, self.fail_at, self.calls = list(moves), fail_at, 0

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        yield from ()
        self.calls += 1
        if self.fail_at == self.calls:
            raise RuntimeError("planner broke")
        return self.moves[self.calls - 1] if self.calls <= len(self.moves) else robot


def world(robot=(0, 0), target=(5, 0), size=(8, 3)) -> World:
    return World(Grid.empty(*size), robot, target)


def test_caught_means_within_one_cell_after_both_moved():
    episode = Episode(world(target=(3, 0)), Scripted_Robot([(1, 0), (2, 0)]), Stationary())
    assert episode.run().caught and episode.moves == 2


def test_the_target_sees_the_robot_before_its_move():
    seen = []

    class Recorder(Stationary):
        def next_cell(self, grid, target, robot, rng):
            seen.append(robot)
            return target

    episode = Episode(world(), Scripted_Robot([(1, 0), (2, 1)]), Recorder(), max_moves=2)
    episode.run()
    assert seen == [(0, 0), (1, 0)]


@pytest.mark.parametrize(("move", "why"), [((2, 0), "illegal"), ((-1, 0), "illegal"), ("up", "answered 'up', not a cell")])
def test_an_illegal_move_ends_the_episode_with_its_reason(move, why):
    episode = Episode(world(), Scripted_Robot([move]), Stationary())
    ending = episode.run()
    assert not ending.caught and why in ending.reason and episode.moves == 0


def test_a_planner_exception_ends_the_episode_with_its_reason():
    episode = Episode(world(), Scripted_Robot([(1, 0)], fail_at=2), Stationary())
    ending = episode.run()
    assert ending.reason == "planner raised RuntimeError: planner broke" and episode.moves == 1
    assert "Traceback" in ending.traceback and "in plan" in ending.traceback  # for --debug


def test_an_episode_that_ends_on_its_first_move_can_be_restarted():
    episode = Episode(world(), Scripted_Robot([(1, 0)], fail_at=1), Stationary())
    assert not episode.run().caught and episode.moves == 0
    episode.restart()
    assert episode.ending is None
    episode.planner.fail_at = None  # the restarted planner was reset: it plans from scratch
    assert episode.play_round() is not None and episode.moves == 1


def test_move_limit():
    episode = Episode(world(), Scripted_Robot(), Stationary(), max_moves=7)
    assert episode.run().reason == "move limit of 7 reached" and episode.moves == 7


def test_realtime_clock_is_the_courses_formula():
    clock = RealTimeClock()
    assert [clock.movetime(s) for s in (0.0, 0.5, 2.0, 2.01, 5.9)] == [1, 1, 1, 2, 3]
    assert LogicalClock().movetime(100.0) == 1


def test_slow_planning_under_the_realtime_clock_moves_the_target_more():
    class SlowClock(RealTimeClock):
        def movetime(self, seconds):
            return 3

    episode = Episode(world(target=(4, 1)), Scripted_Robot(), Scripted([(4, 2), (5, 2), (6, 2)]),
                      clock=SlowClock(), max_moves=1)
    episode.run()
    assert episode.rounds[0].movetime == 3 and episode.target == (6, 2)


def test_logical_runs_are_deterministic():
    blocked = np.random.default_rng(5).random((20, 20)) < 0.2
    blocked[0, 0] = blocked[19, 19] = False
    w = World(Grid(blocked), (0, 0), (19, 19))

    def trail():
        episode = Episode(w, create_planner("limited-astar", n=30), RandomWalk(), seed=9)
        episode.run()
        return episode.trail("robot"), episode.trail("target")

    assert trail() == trail()


def positions(rounds):
    return [(r.robot_after, r.target_after, r.expansions) for r in rounds]


@pytest.mark.parametrize("name", ["limited-astar", "rtaa", "lrta"])
def test_rewind_then_replay_gives_the_same_episode(name):
    blocked = np.random.default_rng(1).random((150, 6)) < 0.2
    blocked[0, 0] = blocked[149, 5] = False
    w = World(Grid(blocked), (0, 0), (149, 5))
    episode = Episode(w, create_planner(name, n=20), RandomWalk(), seed=4, max_moves=130)
    episode.run()
    full = list(episode.rounds)
    assert len(full) > 60  # long enough to cross the engine's planner checkpoint at 50
    for keep in (len(full) - 1, 57, 50, 49, 1, 0):
        episode.rewind(keep)
        assert episode.moves == keep and not episode.finished
        assert episode.robot == (full[keep - 1].robot_after if keep else w.robot)
        episode.run()
        assert positions(episode.rounds) == positions(full)


def test_world_rejects_bad_starts():
    grid = Grid(np.array([[False, True], [False, False]]))
    with pytest.raises(WorldError, match=r"robot start \(5, 0\) is outside the 2x2 map"):
        World(grid, (5, 0), (1, 1))
    with pytest.raises(WorldError, match=r"target start \(0, 1\) is on an obstacle"):
        World(grid, (0, 0), (0, 1))
    on_wall = World(grid, (0, 1), (1, 1))  # the course never checks starts (its map7)
    assert on_wall.robot_on_obstacle and "(0, 1) is on an obstacle" in on_wall.notices[0]
    assert World(grid, (0, 0), (1, 1)).notices == ()
    with pytest.raises(WorldError, match="both start on"):
        World(grid, (1, 1), (1, 1))


def test_round_records_time_and_expansions():
    episode = Episode(world(), create_planner("astar"), Minimax(), max_moves=3)
    episode.run()
    assert all(r.seconds >= 0 and r.expansions > 0 for r in episode.rounds)
    assert not math.isnan(sum(r.seconds for r in episode.rounds))


def test_headless_episodes_can_skip_snapshots():
    episode = Episode(world(), create_planner("rtaa", n=5), Minimax(), rewindable=False)
    assert episode.run().caught
    with pytest.raises(RuntimeError, match="keeps no snapshots"):
        episode.rewind()


class Endless(Planner):
    """A test planner whose search never finishes."""

    name = "endless"

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        while True:
            yield


@pytest.mark.parametrize("whole", [True, False])
def test_a_time_limit_stops_a_search_that_never_ends(whole):
    episode = Episode(world(), Endless(), Stationary(), time_limit=0.05)
    pending = episode.begin(record=True)
    while not pending.decided:
        pending.step(None if whole else 1000)
    episode.commit()
    assert episode.ending.reason == ("too slow: over the 0.05 s limit for one move "
                                     "(--time-limit SECONDS raises the limit)")
    assert episode.moves == 0


@pytest.mark.parametrize("time_limit", [None, 60.0])
def test_stepping_runs_exactly_the_expansions_asked_for(time_limit):
    episode = Episode(world(), Endless(), Stationary(), time_limit=time_limit)
    pending = episode.begin()
    pending.step(1000)
    pending.step(300)
    assert pending.expansions == 1300 and not pending.decided


def test_planning_seconds_come_from_the_timer_the_episode_is_given():
    scenario = replace(builtin_scenario(), clock="realtime")
    frozen = build_episode(scenario, time_limit=1e-9,
                           timer=PlanningTimer(wall=lambda: 0.0, thread=lambda: 0.0))
    played = frozen.play_round()
    assert played is not None and played.seconds == 0.0 and played.movetime == 1
    reads = iter(range(0, 10**6, 5))  # every look at the clock: five seconds later
    slow = build_episode(scenario, timer=PlanningTimer(wall=lambda: float(next(reads))))
    played = slow.play_round()
    assert played is not None and played.seconds > 0 and played.seconds % 5 == 0
    assert played.movetime == math.ceil(played.seconds / RealTimeClock().period)
