"""Best scores per map, kept in a small JSON file so a player's record survives restarts.

The file maps a map key to the best score on it. It is rewritten atomically, so a crash while
saving never loses the old records; an unreadable file counts as empty rather than stopping the
game.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

import numpy as np

from planners.maps.atomic import write_atomically

ENV_VAR = "INTERCEPT_SCORES"


def default_path() -> Path:
    """``$INTERCEPT_SCORES``, else the user's data directory."""
    if os.environ.get(ENV_VAR):
        return Path(os.environ[ENV_VAR])
    base = Path(os.environ.get("XDG_DATA_HOME") or Path.home() / ".local" / "share")
    return base / "intercept" / "scores.json"


def map_key(name: str, blocked: np.ndarray) -> str:
    """A key that tells edited versions of the same file apart: name plus a content digest."""
    digest = hashlib.sha1(blocked.tobytes() + str(blocked.shape).encode()).hexdigest()[:10]
    return f"{name}#{digest}"


class ScoreBook:
    """Best scores (higher is better) by map key."""

    def __init__(self, path: Path | None = None) -> None:
        self.path = path if path is not None else default_path()
        self.best: dict[str, int] = self._read()

    def _read(self) -> dict[str, int]:
        try:
            data = json.loads(self.path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return {}
        if not isinstance(data, dict):
            return {}
        return {str(k): int(v) for k, v in data.items() if isinstance(v, int)}

    def best_for(self, key: str) -> int | None:
        return self.best.get(key)

    def record(self, key: str, score: int) -> bool:
        """Keep ``score`` if it beats the stored one; returns whether it is a new best."""
        if key in self.best and self.best[key] >= score:
            return False
        self.best[key] = score
        self.path.parent.mkdir(parents=True, exist_ok=True)
        text = json.dumps(self.best, indent=2, sort_keys=True) + "\n"
        write_atomically(self.path, text.encode("utf-8"))
        return True
