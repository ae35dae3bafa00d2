"""What an episode of grading is run with; part of every result's key, so changing a limit
reruns exactly the episodes it could change."""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass

from planners.course_rules import MOVE_LIMIT


@dataclass(frozen=True)
class Settings:
    """The course protocol (``realtime``: one target move per started 2 s of planning) and
    the guards: one move, one episode, the worker's address space."""

    clock: str = "realtime"
    max_moves: int = MOVE_LIMIT
    move_seconds: float = 10.0
    episode_seconds: float = 300.0
    memory_mb: int = 2048

    def digest(self) -> str:
        text = json.dumps(asdict(self), sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()[:12]

    def describe(self) -> str:
        return (f"{self.clock} clock, at most {self.max_moves} moves, {self.move_seconds:g} s "
                f"per move, {self.episode_seconds:g} s per episode, {self.memory_mb} MB")
