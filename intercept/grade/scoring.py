"""How a result becomes points: set by ``--scoring FILE.toml`` or ``--score KEY=VALUE,...``,
and stated word for word in every report.

Per scene: ``caught`` points for a catch, plus ``moves`` points times reference / moves (the
reference is the oracle's optimum, or where the oracle gave up the fewest moves any student
caught it in), minus ``slow`` points when the 95th percentile of planning time per move is
over ``slow_ms``. A student's score is the mean over the scenes (0 to caught + moves).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, fields, replace
from pathlib import Path
from typing import Any

from planners.errors import InterceptError


class ScoringError(InterceptError):
    """Scoring rules that cannot be used; the message names the key."""


@dataclass(frozen=True)
class Scoring:
    caught: float = 60.0
    moves: float = 40.0
    slow_ms: float = 2000.0
    slow: float = 10.0

    def scene_points(self, row: dict[str, Any] | None, reference: int | None) -> float:
        if row is None or not row.get("caught"):
            return 0.0
        points = self.caught
        moves = int(row.get("moves") or 0)
        if reference is not None and moves > 0:
            points += self.moves * min(1.0, reference / moves)
        if float(row.get("ms_p95") or 0.0) > self.slow_ms:
            points -= self.slow
        return max(0.0, points)

    def rules(self) -> str:
        return (f"Per scene: {self.caught:g} points for a catch, plus {self.moves:g} x "
                "reference / moves (the reference is the oracle's optimum; where the oracle "
                "gave up, the fewest moves any student caught the target in), minus "
                f"{self.slow:g} if the 95th percentile of planning time per move is over "
                f"{self.slow_ms:g} ms. Not caught (any reason): 0. The score is the mean over "
                "the scenes.")


def load_scoring(path: Path | None, overrides: str | None) -> Scoring:
    """The default rules, then the TOML file's keys, then the ``KEY=VALUE,...`` overrides."""
    values: dict[str, Any] = {}
    if path is not None:
        try:
            values.update(tomllib.loads(path.read_text(encoding="utf-8")))
        except (tomllib.TOMLDecodeError, UnicodeDecodeError) as error:
            raise ScoringError(f"{path}: not a scoring file: {error}") from None
    for part in (overrides or "").split(","):
        if part.strip():
            key, sep, value = part.partition("=")
            if not sep:
                raise ScoringError(f"--score expects KEY=VALUE, got {part.strip()!r}")
            values[key.strip()] = value.strip()
    known = {f.name for f in fields(Scoring)}
    scoring = Scoring()
    for key, value in values.items():
        if key not in known:
            raise ScoringError(f"unknown scoring key {key!r}; keys: {', '.join(sorted(known))}")
        try:
            number = float(value)
        except (TypeError, ValueError):
            raise ScoringError(f"scoring key {key!r} must be a number, got {value!r}") from None
        if not math.isfinite(number) or number < 0:
            raise ScoringError(f"scoring key {key!r} must be a finite number >= 0")
        scoring = replace(scoring, **{key: number})
    return scoring
