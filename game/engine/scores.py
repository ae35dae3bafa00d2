"""Best scores per map, kept in a small JSON file so a player's record survives restarts.

The file maps a map key to the best score on it. It is rewritten atomically, so a crash while
saving never loses the old records. Scores never stop the game: a file that cannot be read or
parsed is renamed aside (``scores.json.bad-<time>``, so nothing is lost) and the book starts
empty; a file that cannot be written keeps the scores in memory. Either way ``notice`` says
what happened, for the front end to show.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from pathlib import Path

import numpy as np

from planners.maps.atomic import SaveError, write_atomically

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
        self.notice: str | None = None  # the last problem with the file, in one line
        self._can_save = True
        self.best: dict[str, int] = self._read()

    def _read(self) -> dict[str, int]:
        if self.path.exists() and not self.path.is_file():
            # A folder, a device (/dev/null), a FIFO: never read, renamed or written over.
            self._refuse("is not a regular file")
            return {}
        try:
            text = self.path.read_text(encoding="utf-8")
        except (FileNotFoundError, NotADirectoryError):
            return {}  # no scores yet (saving will say if the folder cannot be made)
        except UnicodeDecodeError:
            self._set_aside("not UTF-8 text")
            return {}
        except OSError as error:
            self._set_aside(f"cannot read: {error.strerror}")
            return {}
        if not text.strip():
            return {}  # an empty file: no scores yet
        try:
            data = json.loads(text)
        except ValueError as error:
            self._set_aside(f"not valid JSON: {error}")
            return {}
        if not isinstance(data, dict):
            self._set_aside("not a table of scores")
            return {}
        return {str(k): v for k, v in data.items() if type(v) is int}

    def _set_aside(self, why: str) -> None:
        """Move the bad file out of the way, so saving a new best does not destroy it."""
        aside = self.path.with_name(f"{self.path.name}.bad-{time.strftime('%Y%m%d-%H%M%S')}")
        try:
            os.replace(self.path, aside)
        except OSError as error:
            self._refuse(f"{why}; it could not be set aside: {error.strerror}")
            return
        self.notice = f"scores file {self.path} was unusable ({why}); kept as {aside.name}"

    def _refuse(self, why: str) -> None:
        self._can_save = False
        self.notice = f"scores file {self.path} {why}; scores are not saved this time"

    def best_for(self, key: str) -> int | None:
        return self.best.get(key)

    def record(self, key: str, score: int) -> bool:
        """Keep ``score`` if it beats the stored one; returns whether it is a new best."""
        if key in self.best and self.best[key] >= score:
            return False
        self.best[key] = score
        if self._can_save:
            self._save()
        return True

    def _save(self) -> None:
        text = json.dumps(self.best, indent=2, sort_keys=True) + "\n"
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            write_atomically(self.path, text.encode("utf-8"))
        except SaveError as error:
            self.notice = f"scores not saved: {error}"
        except OSError as error:
            self.notice = f"scores not saved: {self.path.parent}: {error.strerror}"
