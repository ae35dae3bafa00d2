"""The desktop's keys as data: each binding names an action of the engine's action table
(:mod:`game.engine.controllers.actions`), which a mode's controller or the app then does; the
same bindings write the help overlay and docs/desktop.md, so the help can never disagree with
what the keys do."""

from __future__ import annotations

from dataclasses import dataclass

import pygame

from game.engine.controllers.actions import ACTIONS
from planners.maps.grid import Cell

CTRL = pygame.KMOD_CTRL | pygame.KMOD_META
SHIFT = pygame.KMOD_SHIFT


@dataclass(frozen=True)
class Binding:
    keys: tuple[int, ...]
    action: str  # an id of the action table (the app's own: its method action_<action>)
    label: str  # how the help names the keys
    help: str = ""  # "": the action table's
    ctrl: bool = False
    shift: bool | None = None  # None: either
    args: tuple[object, ...] = ()  # passed to the action, so one method serves a family of keys

    @property
    def text(self) -> str:
        """What the help says the keys do."""
        return self.help or ACTIONS[self.action].help

    def matches(self, event: pygame.event.Event) -> bool:
        mod = getattr(event, "mod", 0)
        if event.key not in self.keys or bool(mod & CTRL) != self.ctrl:
            return False
        return self.shift is None or bool(mod & SHIFT) == self.shift


def find(bindings: tuple[Binding, ...], event: pygame.event.Event) -> Binding | None:
    """The first binding matching a KEYDOWN event (so specific ones go first)."""
    return next((b for b in bindings if b.matches(event)), None)


def dispatch(app: object, bindings: tuple[Binding, ...], event: pygame.event.Event) -> bool:
    """Do the app's own action a key names (a mode's go to its controller's ``handle``)."""
    binding = find(bindings, event)
    if binding is None:
        return False
    perform(app, binding)
    return True


def perform(owner: object, binding: Binding) -> None:
    """Do a binding's action on its owner's ``action_<action>`` method (the app's, or a mode's
    that has no controller)."""
    getattr(owner, f"action_{binding.action}")(*binding.args)


def direction_of(event: pygame.event.Event, table: dict[int, Cell]) -> Cell | None:
    """The move a plain (no Ctrl) direction key asks for, if it is one."""
    if event.type != pygame.KEYDOWN or event.mod & CTRL:
        return None
    return table.get(event.key)


#: The four moves of the arrows, screen up = +y (Edit's cursor).
ARROW_KEYS: dict[int, Cell] = {
    pygame.K_LEFT: (-1, 0), pygame.K_RIGHT: (1, 0), pygame.K_UP: (0, 1), pygame.K_DOWN: (0, -1),
}

#: The target's four moves for the player in Evade: the arrows and WASD.
TARGET_KEYS: dict[int, Cell] = {
    **ARROW_KEYS, pygame.K_a: (-1, 0), pygame.K_d: (1, 0), pygame.K_w: (0, 1), pygame.K_s: (0, -1),
}

#: The robot's eight moves and "stay" for the player in Race: the letter block and the numpad.
ROBOT_KEYS: dict[int, Cell] = {
    pygame.K_q: (-1, 1), pygame.K_w: (0, 1), pygame.K_e: (1, 1),
    pygame.K_a: (-1, 0), pygame.K_s: (0, 0), pygame.K_d: (1, 0),
    pygame.K_z: (-1, -1), pygame.K_x: (0, -1), pygame.K_c: (1, -1),
    pygame.K_KP7: (-1, 1), pygame.K_KP8: (0, 1), pygame.K_KP9: (1, 1),
    pygame.K_KP4: (-1, 0), pygame.K_KP5: (0, 0), pygame.K_KP6: (1, 0),
    pygame.K_KP1: (-1, -1), pygame.K_KP2: (0, -1), pygame.K_KP3: (1, -1),
}
