"""Every desktop test runs headless: SDL's dummy video and audio drivers, chosen before pygame
opens anything."""

import os

os.environ["SDL_VIDEODRIVER"] = "dummy"
os.environ["SDL_AUDIODRIVER"] = "dummy"

from collections.abc import Callable  # noqa: E402

import pygame  # noqa: E402
import pytest  # noqa: E402

from game.desktop.app import App  # noqa: E402
from game.engine.scores import ScoreBook  # noqa: E402
from game.engine.session import Session  # noqa: E402
from planners.maps.builtin import builtin_scenario  # noqa: E402
from planners.maps.scenario import Scenario  # noqa: E402
from tests.desktop.helpers import FakeClock  # noqa: E402


@pytest.fixture
def make_app(tmp_path) -> Callable[..., App]:
    """An app in an off-screen 1280x800 window; scores go to tmp_path."""

    def build(scenario: Scenario | None = None, mode: int = 1, **session_options) -> App:
        session = Session(scenario or builtin_scenario(), ScoreBook(tmp_path / "scores.json"),
                          **session_options)
        pygame.display.init()
        screen = pygame.display.set_mode((1280, 800))
        return App(session, screen, clock=FakeClock(), start_mode=mode)

    return build
