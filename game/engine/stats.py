"""Figures of a played episode: the numbers every report, table and side panel shows."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from game.engine.episode import Episode


@dataclass(frozen=True)
class EpisodeStats:
    caught: bool
    moves: int
    reason: str
    ms_mean: float
    ms_p95: float
    ms_max: float
    expansions_mean: float

    @classmethod
    def of(cls, episode: Episode) -> EpisodeStats:
        ms = np.array([r.seconds * 1000.0 for r in episode.rounds] or [0.0])
        expansions = [r.expansions for r in episode.rounds] or [0]
        ending = episode.ending
        return cls(
            caught=bool(ending and ending.caught),
            moves=episode.moves,
            reason=ending.reason if ending else "not finished",
            ms_mean=float(ms.mean()),
            ms_p95=float(np.percentile(ms, 95)),
            ms_max=float(ms.max()),
            expansions_mean=float(np.mean(expansions)),
        )

    def as_json(self) -> dict[str, Any]:
        return {
            "caught": self.caught,
            "moves": self.moves,
            "reason": self.reason,
            "ms_mean": round(self.ms_mean, 4),
            "ms_p95": round(self.ms_p95, 4),
            "ms_max": round(self.ms_max, 4),
            "expansions_mean": round(self.expansions_mean, 2),
        }

    def summary(self) -> str:
        return "\n".join([
            f"caught:          {'yes' if self.caught else 'no'} ({self.reason})",
            f"moves:           {self.moves}",
            f"ms per move:     mean {self.ms_mean:.3f}, max {self.ms_max:.3f}",
            f"expansions/move: {self.expansions_mean:.1f}",
        ])
