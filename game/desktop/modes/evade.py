"""Evade on the desktop: the keys of the engine's EvadeController."""

from __future__ import annotations

import pygame

from game.desktop.keys import TARGET_KEYS, Binding, direction_of
from game.desktop.modes.base import BACK, CANCEL, ControlledMode
from game.engine.controllers.evade import EvadeController


class EvadeMode(ControlledMode):
    controller_class = EvadeController
    hint = "Arrows or WASD run  Space wait  R restart: survive as many moves as you can"
    bindings = (
        CANCEL,
        BACK,
        Binding((pygame.K_SPACE,), "wait", "Space"),
        Binding((pygame.K_r,), "restart", "R"),
    )
    extra_help = (("Arrows / WASD", "move the target one cell (4 directions)"),)

    def handle(self, event: pygame.event.Event) -> bool:
        direction = direction_of(event, TARGET_KEYS)
        if direction is not None:
            self.controller.handle("move", direction)
            return True
        return super().handle(event)
