"""The oracle's optimum of each scene, computed once and kept by the scene's content hash and
the oracle's limits (a JSON file beside the results, saved atomically), so a rerun or another
class on the same hidden scenes never searches again. The effort is bounded: a search that
gives up leaves the scene without an optimum, and its rows without a ratio."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from planners.maps.atomic import write_atomically
from planners.maps.grid import Grid


def oracle_key(digest: str, max_states: int, max_seconds: float) -> str:
    return f"{digest}-{max_states}-{max_seconds:g}"


def solve_scene(blocked: np.ndarray, robot: tuple[int, int], target: tuple[int, int],
                max_states: int, max_seconds: float) -> dict[str, Any]:
    """A Dask task: the oracle on one scene (optimum None unless proven)."""
    from planners.oracle import solve

    result = solve(Grid(blocked), robot, target, max_states, max_seconds)
    return {"status": result.status, "optimum": result.optimal_moves,
            "lower_bound": result.lower_bound, "states": result.states,
            "seconds": round(result.seconds, 3)}


class OracleCache:
    def __init__(self, path: Path) -> None:
        self.path = path
        self.entries: dict[str, dict[str, Any]] = {}
        if path.is_file():
            try:
                loaded = json.loads(path.read_text(encoding="utf-8"))
            except (json.JSONDecodeError, UnicodeDecodeError):
                loaded = {}  # unreadable: computed again, and saved whole
            if isinstance(loaded, dict):
                self.entries = loaded

    def get(self, key: str) -> dict[str, Any] | None:
        return self.entries.get(key)

    def put(self, key: str, entry: dict[str, Any]) -> None:
        self.entries[key] = entry
        text = json.dumps(self.entries, indent=1, sort_keys=True)
        write_atomically(self.path, text.encode())
