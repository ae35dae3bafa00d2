"""Shared fixtures: the course maps in ../shared (reference data, read in place, never copied)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

SHARED = Path(__file__).resolve().parents[1].parent / "shared"


@pytest.fixture(scope="session")
def course_maps() -> Path:
    """The course map directory; skipped when absent, except on CI (CI=true), where it fails."""
    directory = SHARED / "maps" / "ece276b"
    if not (directory / "SCENES.md").is_file():
        message = f"course maps not found at {directory} (the shared data directory)"
        if os.environ.get("CI") == "true":
            pytest.fail(message)
        pytest.skip(message)
    return directory
