"""The evade score, the same in both front ends: the moves the player (the target) survived.

Only an episode the planner won fairly counts: caught, or the move limit reached. An episode
ended by the planner's own failure (an exception, too slow) scores nothing, so a broken planner
cannot hand out records.
"""

from __future__ import annotations

from dataclasses import dataclass

from game.engine.episode import Episode
from game.engine.session import Session


@dataclass(frozen=True)
class EvadeResult:
    score: int
    best: int | None  # the best on this map before or including this score
    new_best: bool
    notice: str | None = None  # the scores file was unusable (ScoreBook.notice): say so


def evade_score(episode: Episode) -> int:
    return episode.moves


def scores(episode: Episode) -> bool:
    """Whether the ended episode earns a score."""
    ending = episode.ending
    return ending is not None and (ending.caught or "move limit" in ending.reason)


def record_evade(session: Session, episode: Episode) -> EvadeResult | None:
    """Record the ended episode's score in the session's ScoreBook; None when it scores nothing
    (or the session keeps no scores)."""
    if session.scores is None or not scores(episode):
        return None
    key = session.score_key()
    score = evade_score(episode)
    new_best = session.scores.record(key, score)
    return EvadeResult(score, session.scores.best_for(key), new_best, session.scores.notice)


def best_evade(session: Session) -> int | None:
    """The best evade score on the edited map, if any."""
    return None if session.scores is None else session.scores.best_for(session.score_key())
