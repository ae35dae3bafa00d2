"""A move's search in the background: the front end's keys work while it runs, it can be
stopped, a paused search holds little, and a planner's fault ends the move, not the program."""

import gc
import time

import numpy as np

from game.engine import playback as pacing
from game.engine.background import CHUNK_EXPANSIONS, QUEUE_CHUNKS
from game.engine.playback import Playback
from game.engine.session import build_episode
from game.engine.stepper import Stepper
from planners.events import Emit
from planners.maps.builtin import builtin_scenario
from planners.maps.grid import Cell, Grid
from planners.maps.scenario import Scenario
from planners.maps.world import World
from planners.protocol import Planner, SearchSteps
from tests.conftest import FRONT_END_SETTLE


def open_field(side: int, planner: str = "dijkstra") -> Scenario:
    """An empty square with the target in the far corner: a long search for dijkstra."""
    grid = Grid(np.zeros((side, side), dtype=bool))
    return Scenario(world=World(grid, (0, 0), (side - 1, side - 1)), planner=planner)


def test_a_long_move_goes_on_in_the_background_and_esc_stops_it(monkeypatch) -> None:
    monkeypatch.setattr(pacing, "SETTLE_SECONDS", FRONT_END_SETTLE)
    playback = Playback(build_episode(open_field(1500)))
    assert playback.step_move() is None  # a million cells: not planned within the settle time
    assert playback.busy and playback.progress().startswith("searching: ")
    playback.toggle_play()  # Space pauses the move being finished, not plays on
    assert not playback.busy and playback.progress().startswith("paused: ")
    assert playback.cancel()
    assert not playback.busy and playback.progress() is None
    assert playback.episode.pending is None and playback.episode.moves == 0
    assert not playback.overlay.expanded and not playback.episode.finished


def test_a_paused_search_holds_a_bounded_number_of_events() -> None:
    stepper = Stepper(build_episode(open_field(1500)))
    stepper.reveal(1, None)  # the worker starts; nobody takes its events any more
    time.sleep(0.5)
    search = stepper.search
    assert search is not None and search.running
    assert search.pending.expansions <= (QUEUE_CHUNKS + 2) * CHUNK_EXPANSIONS
    stepper.cancel()


def test_stopping_after_the_search_ended_leaves_the_planner_as_before() -> None:
    """limited-astar stores a path at the end of its search: dropping the move (Esc, Left)
    before it is played must forget that path, or the move would be decided differently."""
    fresh = Stepper(build_episode(builtin_scenario()))
    fresh.step_move()
    stepper = Stepper(build_episode(builtin_scenario()))
    stepper.reveal(1, None)
    search = stepper.search
    assert search is not None
    while search.running:  # the whole search runs ahead of what is shown
        time.sleep(0.01)
    stepper.back()
    stepper.step_move()
    assert stepper.overlay.expanded == fresh.overlay.expanded
    assert stepper.episode.robot == fresh.episode.robot


class Raising(Planner):
    """Expands once, then fails: a student's bug."""

    name = "raising"

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        yield
        raise ZeroDivisionError("oops")


def test_a_planner_raising_in_the_worker_ends_the_episode_with_its_reason() -> None:
    episode = build_episode(builtin_scenario(), planner=Raising())
    playback = Playback(episode)
    playback.step_move()
    playback.wait()
    assert episode.finished and "ZeroDivisionError: oops" in episode.ending.reason
    playback.restart()  # ended on its first move: restarts all the same (defect 1)
    assert not episode.finished


def test_the_collector_waits_during_a_search_and_runs_again_after() -> None:
    """A full collection of a big search's heap held the interpreter lock for 0.6 s."""
    stepper = Stepper(build_episode(open_field(1500)))
    stepper.reveal(1, None)  # the worker has produced an event: it is inside its search
    search = stepper.search
    assert search is not None and search.running and not gc.isenabled()
    stepper.cancel()
    assert not search.running and gc.isenabled()
