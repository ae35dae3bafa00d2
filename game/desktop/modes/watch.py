"""Watch on the desktop: the keys of the engine's WatchController."""

from __future__ import annotations

import pygame

from game.desktop.keys import Binding
from game.desktop.modes.base import CANCEL, ControlledMode
from game.engine.controllers.watch import WatchController

#: The pacing keys, the same in a lesson's runs.
PACING = (
    CANCEL,
    Binding((pygame.K_SPACE,), "play", "Space"),
    Binding((pygame.K_RIGHT,), "step_move", "Shift+Right", shift=True),
    Binding((pygame.K_RIGHT,), "step_event", "Right or S"),
    Binding((pygame.K_s,), "step_event", "Right or S"),
    Binding((pygame.K_m, pygame.K_n), "step_move", "M or N"),
    Binding((pygame.K_LEFT,), "back", "Left or B"),
    Binding((pygame.K_b,), "back", "Left or B"),
    Binding((pygame.K_UP,), "faster", "Up"),
    Binding((pygame.K_DOWN,), "slower", "Down"),
    Binding((pygame.K_r,), "restart", "R"),
)


class WatchMode(ControlledMode):
    controller_class = WatchController
    hint = "Space play/pause  S event  M move  B back  Up/Down speed  E planner  [ ] n"
    bindings = (
        *PACING,
        Binding((pygame.K_p, pygame.K_PERIOD), "next_planner", "P or .", shift=False),
        Binding((pygame.K_p,), "previous_planner", "Shift+P or ,", shift=True),
        Binding((pygame.K_COMMA,), "previous_planner", "Shift+P or ,", shift=False),
        Binding((pygame.K_RIGHTBRACKET,), "larger_n", "] or }"),  # Shift too: } on US keys
        Binding((pygame.K_LEFTBRACKET,), "smaller_n", "[ or {"),
        Binding((pygame.K_o,), "next_target", "O"),
        Binding((pygame.K_e,), "edit_planner", "E"),
        Binding((pygame.K_k,), "resume", "K"),
    )
    extra_help = (("E, then Enter", "apply and restart"),
                  ("E, then Shift+Enter", "apply and go on from the current cells"))
