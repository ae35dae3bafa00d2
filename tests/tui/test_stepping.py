"""Event-by-event pacing, as the app's s key uses it, shows the whole search."""

from game.engine.episode import Episode, Round
from game.engine.overlay import Stepper
from intercept.options import build_planner, build_policy
from planners.maps.builtin import builtin_scenario


def fresh_stepper() -> Stepper:
    scenario = builtin_scenario()
    return Stepper(Episode(scenario.world, build_planner(scenario), build_policy(scenario)))


def test_stepping_events_reveals_the_same_search_as_a_whole_move() -> None:
    by_event, by_move = fresh_stepper(), fresh_stepper()
    shown = 0
    while not isinstance(by_event.step_event(), Round):
        shown += 1
    by_move.step_move()
    assert shown > 300  # the node limit: at least one event per expansion
    assert by_event.overlay.expanded == by_move.overlay.expanded
    assert by_event.overlay.outer == by_move.overlay.outer
    assert by_event.overlay.path == by_move.overlay.path
    assert by_event.episode.robot == by_move.episode.robot
