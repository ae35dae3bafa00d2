"""What each mode of the terminal app plays and shows, apart from the app's wiring.

watch: the planner chases the chosen target. edit: the world, no episode shown. evade: the
player is the target (the planner chases; the score is the moves survived, best per map in the
ScoreBook). race: the player is the robot against the minimax target; afterwards the planner
and, when registered, the oracle run the same scene for comparison. The rules themselves are
the engine's (:mod:`game.engine.evade`, :mod:`game.engine.race`), shared with the desktop.
"""

from __future__ import annotations

from game.engine.episode import Episode
from game.engine.evade import best_evade, evade_score, record_evade
from game.engine.race import Result, race_episode
from game.engine.session import Session
from planners.maps.grid import Cell
from planners.targets import Steered

MODES = ("watch", "edit", "evade", "race")

#: Keys that move the player's robot in a race: the numpad's layout (digits with Num Lock,
#: Home/PgUp/End/PgDn without it); 5 stays. Arrows move it straight.
ROBOT_KEYS: dict[str, Cell] = {
    "7": (-1, 1), "8": (0, 1), "9": (1, 1),
    "4": (-1, 0), "5": (0, 0), "6": (1, 0),
    "1": (-1, -1), "2": (0, -1), "3": (1, -1),
    "home": (-1, 1), "pageup": (1, 1), "end": (-1, -1), "pagedown": (1, -1),
}


def new_episode(mode: str, session: Session, start: tuple[Cell, Cell] | None = None) -> Episode:
    """The episode a mode plays on the session's world, from the world's starts or from
    ``start`` (the robot's and the target's cells: going on after a change of planner)."""
    if mode == "evade":
        return session.episode(policy=Steered(), start=start)
    if mode == "race":
        return race_episode(session, start)
    return session.episode(start=start)


def evade_ending(session: Session, episode: Episode) -> tuple[str, str] | None:
    """Record an ended evade and say how it went (message, severity); None when the planner
    failed, so the usual ending message applies."""
    result = record_evade(session, episode)
    if result is None:
        return None
    if result.notice is not None:  # the scores file was unusable: say so, keep playing
        return f"Caught after {result.score} moves. {result.notice}", "error"
    news = "a new best!" if result.new_best else f"best on this map {result.best}"
    return f"Caught after {result.score} moves: {news}  (r plays again)", "information"


def mode_rows(mode: str, session: Session, episode: Episode,
              results: list[Result] | None) -> list[tuple[str, str]]:
    """The side panel's rows for the player's modes: the score, or the race's comparison
    (``results`` None while it is being computed)."""
    if mode == "evade":
        best = best_evade(session)
        return [("score", f"{evade_score(episode)} moves survived"),
                ("best here", "-" if best is None else str(best))]
    if mode != "race" or not episode.finished:
        return []
    rows = [("you", f"{episode.moves} moves")]
    if results is None:
        return rows + [("planner", "running the same scene...")]
    return rows + [(result.label, result.outcome) for result in results]
