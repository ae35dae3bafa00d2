"""Pacing an episode for a person, as both front ends' keys and timers use it."""

from game.engine.episode import Round
from game.engine.overlay import SearchOverlay
from game.engine.playback import Playback
from game.engine.session import build_episode
from game.engine.speeds import DEFAULT_SPEED, SPEEDS, Speed
from game.engine.stepper import Stepper
from planners.maps.builtin import builtin_scenario


def fresh_stepper() -> Stepper:
    return Stepper(build_episode(builtin_scenario()))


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


def test_playing_shows_as_many_events_as_the_speed_says() -> None:
    playback = Playback(build_episode(builtin_scenario()), speed=SPEEDS.index(Speed(10, "event")))
    assert not playback.advance(1.0)  # paused: nothing happens
    playback.toggle_play()
    assert playback.advance(1.0)
    assert len(playback.overlay.expanded) + len(playback.overlay.open) > 0
    assert playback.episode.moves == 0  # 10 events are not a whole search


def test_a_move_speed_plays_whole_moves() -> None:
    playback = Playback(build_episode(builtin_scenario()), speed=SPEEDS.index(Speed(2, "move")))
    playback.toggle_play()
    for _ in range(200):  # the 10 ms cap per call spreads a search over calls
        playback.advance(0.5)
        if playback.episode.moves:
            break
    assert playback.episode.moves == 1


def test_keys_pause_and_speed_stays_in_the_table() -> None:
    playback = Playback(build_episode(builtin_scenario()))
    assert playback.speed == DEFAULT_SPEED
    playback.toggle_play()
    playback.step_move()
    assert not playback.playing and playback.episode.moves == 1
    for _ in range(len(SPEEDS) + 2):
        playback.faster()
    assert playback.speed == len(SPEEDS) - 1
    for _ in range(len(SPEEDS) + 2):
        playback.slower()
    assert playback.speed_label == "1 events/s"
    playback.back()
    assert playback.episode.moves == 0


def test_an_ended_episode_does_not_play() -> None:
    playback = Playback(build_episode(builtin_scenario()))
    while not playback.finished:
        playback.step_move()
    playback.toggle_play()
    assert not playback.playing


def _drawn(overlay: SearchOverlay) -> tuple[object, ...]:
    return (set(overlay.expanded), set(overlay.open), set(overlay.outer), overlay.path,
            overlay.frontier, overlay.full_after, overlay.sizes())


def test_going_back_shows_the_search_of_the_move_gone_back_to_exactly() -> None:
    """N, N, Left: the map and the panel show move 1's search as it was, not an empty one."""
    playback = Playback(build_episode(builtin_scenario()))
    playback.step_move()
    playback.wait()
    first = _drawn(playback.overlay)
    first_round = playback.stepper.last_round
    assert first_round is not None and first_round.expansions > 0
    playback.step_move()
    playback.wait()
    playback.back()
    playback.stepper.poll(None)
    assert playback.episode.moves == 1
    assert _drawn(playback.overlay) == first
    assert playback.overlay.sizes()["expanded"] > 0
    assert playback.stepper.searched_round == first_round


def test_going_back_to_a_move_that_followed_a_path_shows_the_search_that_planned_it() -> None:
    """limited-astar follows its path for several moves: going back to one of them shows the
    search of the move that planned the path, as the panel says."""
    playback = Playback(build_episode(builtin_scenario()))
    while True:
        playback.step_move()
        playback.wait()
        last = playback.stepper.last_round
        assert last is not None
        if last.expansions == 0:
            break
    searched = playback.stepper.searched_round
    assert searched is not None and searched.number < last.number
    drawn = _drawn(playback.overlay)
    playback.step_move()
    playback.wait()
    playback.back()
    playback.stepper.poll(None)
    assert playback.stepper.searched_round == searched
    assert _drawn(playback.overlay) == drawn
