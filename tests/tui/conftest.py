"""Shared set-up of the terminal app tests: a fixed size, the built-in world, no wall clock."""

from __future__ import annotations

import pytest

from planners.maps.builtin import builtin_scenario
from tui.app import InterceptApp


class FrozenTime:
    """Stands in for the ``time`` module inside the engine: planning always takes 0 s."""

    @staticmethod
    def perf_counter() -> float:
        return 0.0

    thread_time = perf_counter  # a background search's clock


@pytest.fixture(autouse=True)
def frozen_planning_time(monkeypatch: pytest.MonkeyPatch) -> None:
    """Make the ms figures shown by the app deterministic."""
    monkeypatch.setattr("game.engine.episode.time", FrozenTime)


@pytest.fixture(autouse=True)
def scores_in_tmp(monkeypatch: pytest.MonkeyPatch, tmp_path) -> None:
    """Best scores go to a file of the test's own, never the user's."""
    monkeypatch.setenv("INTERCEPT_SCORES", str(tmp_path / "scores.json"))


@pytest.fixture(autouse=True)
def exports_in_tmp(monkeypatch: pytest.MonkeyPatch, tmp_path) -> None:
    """The app saves pictures in the working directory: make it the test's own."""
    monkeypatch.chdir(tmp_path)


@pytest.fixture
def app() -> InterceptApp:
    return InterceptApp(builtin_scenario())
