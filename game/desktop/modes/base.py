"""What the app asks of a mode, and the desktop side of a mode run by an engine controller:
its keys and mouse mapped to the controller's actions, its scene and rows drawn."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Sequence
from typing import Any, ClassVar, Protocol

import pygame

from game.desktop.keys import Binding, dispatch, find, perform
from game.desktop.render import WindowScene
from game.desktop.viewport import Viewport
from game.engine.controllers.base import Controller, Prompt, Row
from game.engine.session import Session
from planners.maps.grid import Cell

#: A panel line: its text and a style the panel turns into a colour.
Line = Row


class UI(Protocol):
    """The services of the app a mode may use."""

    view: Viewport
    present: bool  # projector mode: slower play

    def notify(self, text: str, error: bool = False) -> None: ...

    def ask(self, prompt: Prompt) -> None: ...

    def prompt(self, label: str, text: str, on_submit: Callable[[str], None],
               choices: Sequence[str] = (),
               alternate: Callable[[str], None] | None = None) -> None: ...

    def panel_line_at(self, x: int, y: int) -> str | None:
        """The text of the panel line at a screen point (None outside the panel's lines)."""
        ...


class Mode(ABC):
    name: ClassVar[str]
    hint: ClassVar[str]  # the status bar's reminder of the main keys
    bindings: ClassVar[tuple[Binding, ...]] = ()
    extra_help: ClassVar[tuple[tuple[str, str], ...]] = ()  # keys and mouse outside the table

    def __init__(self, session: Session, ui: UI) -> None:
        self.session = session
        self.ui = ui

    def activate(self) -> None:
        """The mode was switched to."""

    def deactivate(self) -> None:
        """Another mode was switched to."""

    def handle(self, event: pygame.event.Event) -> bool:
        """Handle an input event; True when it was used (a key: the mode's own
        ``action_*`` method its binding names)."""
        if event.type == pygame.KEYDOWN:
            return dispatch(self, self.bindings, event)
        return self.handle_mouse(event)

    @property
    @abstractmethod
    def mode_id(self) -> str:
        """The mode's id in the action table (which of the window's actions apply in it)."""

    def perform(self, binding: Binding) -> None:
        """Do what a key of the mode's bindings does (its key, or the command palette)."""
        perform(self, binding)

    def handle_mouse(self, event: pygame.event.Event) -> bool:
        return False

    def update(self, elapsed_ms: float) -> None:
        """Advance by one frame of ``elapsed_ms``."""

    def values_at(self, cell: Cell) -> tuple[float, float, float] | None:
        return None

    def brush_at(self, cell: Cell) -> tuple[Cell, Cell] | None:
        """The lowest and highest cell a click at ``cell`` would change, for an outline."""
        return None

    def highlights(self) -> list[Cell]:
        """Cells to mark on the map (a lesson points at them)."""
        return []

    @abstractmethod
    def scene(self) -> WindowScene: ...

    @abstractmethod
    def panel(self) -> list[Line]: ...


class ControlledMode(Mode):
    """A mode whose rules are an engine controller's: keys become its action ids, frames its
    ticks; what it draws is its scene and rows. Its attributes (``playback``, ``episode``,
    ...) read through to the controller."""

    controller_class: ClassVar[type[Controller]]

    def __init__(self, session: Session, ui: UI) -> None:
        super().__init__(session, ui)
        self.controller = self.controller_class(session, ui)

    def __getattr__(self, name: str) -> Any:
        if name == "controller":  # not set yet: no recursion
            raise AttributeError(name)
        return getattr(self.controller, name)

    @property
    def name(self) -> str:  # type: ignore[override]
        return self.controller.name

    def handle(self, event: pygame.event.Event) -> bool:
        if event.type == pygame.KEYDOWN:
            binding = find(self.bindings, event)
            if binding is None:
                return False
            self.perform(binding)
            return True
        return self.handle_mouse(event)

    @property
    def mode_id(self) -> str:
        return self.controller.mode

    def perform(self, binding: Binding) -> None:
        self.controller.handle(binding.action, *binding.args)

    def activate(self) -> None:
        self.controller.activate()

    def deactivate(self) -> None:
        self.controller.deactivate()

    def update(self, elapsed_ms: float) -> None:
        self.controller.tick(elapsed_ms / 1000.0)

    def values_at(self, cell: Cell) -> tuple[float, float, float] | None:
        return self.controller.values_at(cell)

    def scene(self) -> WindowScene:
        scene = self.controller.scene()
        return WindowScene(scene.grid, scene.robot, scene.target, scene.overlay,
                           scene.robot_trail, scene.target_trail, other_trail=scene.route,
                           version=scene.version, cursor=scene.cursor)

    def panel(self) -> list[Line]:
        return self.controller.panel()


#: Every episode mode stops a search with Esc (its worker runs between two frames).
CANCEL = Binding((pygame.K_ESCAPE,), "cancel", "Esc")
#: Back one move, in every episode mode.
BACK = Binding((pygame.K_b,), "back", "B")
