"""Finished results, kept as they complete: an append-only JSON-lines file, one line per
episode, flushed and fsynced before the next is written, so Ctrl+C, a killed grader or a lost
worker loses nothing finished. A torn last line (a crash mid-write) is ignored and written
again by the rerun; a later line for the same key wins.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any


class ResultStore:
    """Results by key (submission hash, scene hash, settings hash)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.results: dict[str, dict[str, Any]] = {}
        if path.is_file():
            for line in path.read_text(encoding="utf-8", errors="replace").splitlines():
                try:
                    row = json.loads(line)
                except json.JSONDecodeError:
                    continue  # a torn line from a crash: that episode runs again
                if isinstance(row, dict) and isinstance(row.get("key"), str):
                    self.results[row["key"]] = row
        path.parent.mkdir(parents=True, exist_ok=True)
        self._file = open(path, "a", encoding="utf-8")  # noqa: SIM115  # open for the run
        if self._file.tell() and not path.read_bytes().endswith(b"\n"):
            self._file.write("\n")  # after a torn line, start a fresh one

    def __contains__(self, key: str) -> bool:
        return key in self.results

    def add(self, row: dict[str, Any]) -> None:
        """Keep ``row`` for good before returning."""
        self._file.write(json.dumps(row, sort_keys=True) + "\n")
        self._file.flush()
        os.fsync(self._file.fileno())
        self.results[row["key"]] = row

    def close(self) -> None:
        self._file.close()
