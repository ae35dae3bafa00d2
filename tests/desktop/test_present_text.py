"""Projector mode is readable from the back of a hall: on a 1920 x 1080 screen every line of
text the lesson window draws is at least 28 pixels tall."""

from __future__ import annotations

from pathlib import Path

import pygame

from game.desktop.app import App
from game.engine.lessons.format import load_lesson
from game.engine.lessons.run import LessonRun
from game.engine.session import Session
from planners.maps.builtin import builtin_scenario
from tests.desktop.helpers import FakeClock

LESSON = Path(__file__).resolve().parents[2] / "lessons" / "01-astar.md"
MIN_TEXT_PIXELS = 28


def test_projector_text_is_at_least_28_pixels_tall_on_1920_by_1080():
    pygame.display.init()
    screen = pygame.display.set_mode((1920, 1080))
    app = App(Session(builtin_scenario()), screen, clock=FakeClock(),
              lesson=LessonRun(load_lesson(LESSON)), present=True)
    app.frame(16)
    assert app.text.line_height >= MIN_TEXT_PIXELS
    drawn = [text for _, _, text in app.panel.drawn if text.strip()]
    assert drawn, "the panel shows the lesson's text"
    for text in drawn:
        assert app.text.render(text, (0, 0, 0)).get_height() >= MIN_TEXT_PIXELS, text
