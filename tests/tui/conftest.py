"""Shared set-up of the terminal app tests: a fixed size, the built-in world, no wall clock
(the app is given a frozen planning timer: tui_helpers.frozen_app)."""

from __future__ import annotations

import pytest
from tui_helpers import frozen_app

from planners.maps.builtin import builtin_scenario
from tui.app import InterceptApp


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
    return frozen_app(builtin_scenario())
