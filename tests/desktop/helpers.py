"""Synthetic input and small worlds for the desktop tests."""

from pathlib import Path

import pygame

from game.desktop.app import App
from game.engine.lessons.format import load_lesson
from game.engine.lessons.run import LessonRun
from game.engine.session import Session
from planners.maps.builtin import builtin_scenario
from planners.maps.grid import Grid
from planners.maps.scenario import Scenario, parse_inline_map
from planners.maps.world import World


class FakeClock:
    """Every frame takes 16 ms; counts the frames."""

    def __init__(self) -> None:
        self.ticks = 0

    def tick(self, framerate: int = 0) -> int:
        self.ticks += 1
        return 16


def small_scenario(picture: str, robot, target, **kwargs) -> Scenario:
    grid = Grid(parse_inline_map(picture))
    return Scenario(world=World(grid, robot, target), **kwargs)


def key(code: int, mod: int = 0, unicode: str = "") -> pygame.event.Event:
    return pygame.event.Event(pygame.KEYDOWN, key=code, mod=mod, unicode=unicode)


def type_text(app, text: str) -> None:
    for character in text:
        app.handle(key(0, unicode=character))


def mouse(kind: int, pos, button: int = 1, rel=(0, 0)) -> pygame.event.Event:
    if kind == pygame.MOUSEMOTION:
        return pygame.event.Event(kind, pos=pos, rel=rel, buttons=(1, 0, 0))
    return pygame.event.Event(kind, pos=pos, button=button)


#: The shipped lessons, in order.
LESSONS = sorted((Path(__file__).resolve().parents[2] / "lessons").glob("[0-9]*.md"))


def paused_lesson_window() -> tuple[App, LessonRun]:
    """A window on lesson 4 (its runs go move by move), its first run started and paused."""
    pygame.display.init()
    screen = pygame.display.set_mode((1280, 800))
    run = LessonRun(load_lesson(LESSONS[3]))
    app = App(Session(builtin_scenario()), screen, clock=FakeClock(), lesson=run)
    if not run.started:
        app.handle(key(pygame.K_SPACE))
    app.handle(key(pygame.K_SPACE))  # pause
    return app, run
