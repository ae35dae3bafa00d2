"""Race rules shared by both front ends: the player drives the robot against the minimax
target, and afterwards the planner (and the optimum, when an oracle is registered) run the same
scene, so the player's moves can be set beside theirs."""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass

from game.engine.episode import Episode
from game.engine.players import HumanRobot
from game.engine.session import Session
from planners.maps.grid import Cell
from planners.registry import create_planner, planner_names
from planners.targets import Minimax

ORACLE = "oracle"  # the optimum shown beside the player's result
ORACLE_LABEL = "optimum (oracle)"
COMPARE_MOVE_FACTOR = 10  # the planner gets this many times the player's moves to catch
MIN_COMPARE_MOVES = 1000


@dataclass(frozen=True)
class Result:
    """One chaser's run on the race's scene."""

    label: str
    moves: int
    caught: bool
    reason: str
    trail: tuple[Cell, ...] = ()

    @property
    def outcome(self) -> str:
        return f"{self.moves} moves" if self.caught else self.reason


def race_episode(session: Session, start: tuple[Cell, Cell] | None = None) -> Episode:
    """The player's episode: a keyboard-driven robot against the minimax target (from
    ``start``, the robot's and the target's cells, when given)."""
    return session.episode(HumanRobot(), Minimax(), start=start)


def player_move(episode: Episode, direction: Cell) -> bool:
    """Set the player's next move; False (nothing set) when it would leave the free cells."""
    robot = episode.robot
    if not episode.world.grid.is_legal_robot_move(robot, (robot[0] + direction[0],
                                                          robot[1] + direction[1])):
        return False
    player = episode.planner
    assert isinstance(player, HumanRobot)
    player.direction = direction
    return True


def play_to_end(label: str, episode: Episode, stop: threading.Event | None = None) -> Result | None:
    """Play ``episode`` to its end (None if ``stop`` is set first: a race restarted while
    the comparison runs in a worker thread)."""
    while not episode.finished:
        if stop is not None and stop.is_set():
            return None
        episode.play_round()
    assert episode.ending is not None
    return Result(label, episode.moves, episode.ending.caught, episode.ending.reason,
                  tuple(episode.trail("robot")))


def comparison_runs(session: Session, player_moves: int,
                    report: Callable[[str], None] = lambda _text: None,
                    ) -> list[tuple[str, Episode]]:
    """The episodes to set beside the player's: the planner's on the race's scene, then the
    optimum's when an oracle exists. Built on the caller's thread (they read the session);
    :func:`play_to_end` may then play them anywhere.

    Each gets ``COMPARE_MOVE_FACTOR`` times the player's moves (at least
    ``MIN_COMPARE_MOVES``). An oracle that cannot be built (another engineer's plug-in) is
    ``report``-ed and left out instead of ending the race screen."""
    limit = max(MIN_COMPARE_MOVES, COMPARE_MOVE_FACTOR * player_moves)
    runs = [(session.planner_name,
             session.episode(session.planner(), Minimax(), max_moves=limit))]
    if ORACLE in planner_names():
        try:
            runs.append((ORACLE_LABEL,
                         session.episode(create_planner(ORACLE), Minimax(), max_moves=limit)))
        except Exception as error:  # a plug-in's fault must not take the front end down
            report(f"oracle failed: {type(error).__name__}: {error}")
    return runs

