"""Synthetic input and small worlds for the desktop tests."""

import pygame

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
