"""Race on the desktop: the keys of the engine's RaceController."""

from __future__ import annotations

import pygame

from game.desktop.keys import ROBOT_KEYS, Binding, direction_of
from game.desktop.modes.base import BACK, CANCEL, ControlledMode
from game.engine.controllers.race import RaceController


class RaceMode(ControlledMode):
    controller_class = RaceController
    hint = "QWE/AD/ZXC or numpad move, S stay, R restart: catch the target in fewer moves"
    bindings = (CANCEL, BACK, Binding((pygame.K_r,), "restart", "R"))
    extra_help = (("Q W E / A S D / Z X C", "move your robot (S or numpad 5 stays)"),
                  ("Numpad 1-9", "move your robot"))

    def handle(self, event: pygame.event.Event) -> bool:
        direction = direction_of(event, ROBOT_KEYS)
        if direction is not None:
            self.controller.handle("move", direction)
            return True
        return super().handle(event)
