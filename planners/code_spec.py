"""Which planner names are Python files: ``path/to/file.py:ClassName`` runs that file.

Kept apart from the registry so that the scenario loader can tell, without importing any
planner, that opening a scenario would run code, and ask first.
"""

from __future__ import annotations

from pathlib import Path


def code_file(spec: str) -> Path | None:
    """The Python file ``spec`` would run, or None for a planner name."""
    if ".py:" not in spec:
        return None
    return Path(spec.rpartition(":")[0])
