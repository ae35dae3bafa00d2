"""What the app asks of a mode, and the part every episode-playing mode shares."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Hashable, Sequence
from typing import ClassVar, Protocol

import pygame

from game.desktop.keys import Binding, dispatch
from game.desktop.render import WindowScene
from game.desktop.viewport import Viewport
from game.engine.episode import Episode
from game.engine.playback import DEFAULT_SPEED, PRESENT_SPEED, Playback
from game.engine.session import Session
from planners.errors import InterceptError
from planners.maps.grid import Cell

#: A panel line: its text and a style the panel turns into a colour.
Line = tuple[str, str]


class UI(Protocol):
    """The services of the app a mode may use."""

    view: Viewport
    present: bool  # projector mode: slower play

    def notify(self, text: str, error: bool = False) -> None: ...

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

    def handle(self, event: pygame.event.Event) -> bool:
        """Handle an input event; True when it was used."""
        if event.type == pygame.KEYDOWN:
            return dispatch(self, self.bindings, event)
        return self.handle_mouse(event)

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


#: Every episode mode stops a search with Esc (its worker runs between two frames).
CANCEL = Binding((pygame.K_ESCAPE,), "cancel", "Esc", "stop the search being planned")


class EpisodeMode(Mode):
    """A mode that plays an episode on the edited world, rebuilt whenever the world or the
    planner changes. Its searches run in the engine's background worker: the mode's
    ``update`` shows their events as they come, so the window never waits for a planner."""

    def __init__(self, session: Session, ui: UI) -> None:
        super().__init__(session, ui)
        self._setup: Hashable = None
        self._reported = False
        self.playback = self._new_playback()

    @abstractmethod
    def new_episode(self, start: tuple[Cell, Cell] | None = None) -> Episode:
        """A fresh episode; ``start`` (robot, target) continues from other cells than the
        world's starts."""

    def _new_playback(self, start: tuple[Cell, Cell] | None = None) -> Playback:
        episode = self.new_episode(start)
        old = getattr(self, "playback", None)
        if old is not None:
            old.cancel()  # its worker must not go on searching for an episode nobody shows
        self._setup = self.session.episode_fingerprint()
        self._reported = False
        if old is not None:
            return Playback(episode, old.speed)
        return Playback(episode, PRESENT_SPEED if self.ui.present else DEFAULT_SPEED)

    def update(self, elapsed_ms: float) -> None:
        if self.playback.advance(elapsed_ms / 1000.0):
            self.changed()

    def action_cancel(self) -> None:
        if self.playback.cancel():
            self.ui.notify("Search stopped: this move will be planned again")

    @property
    def episode(self) -> Episode:
        return self.playback.episode

    def activate(self) -> None:
        if self._setup != self.session.episode_fingerprint():  # world or planner changed since
            self.rebuild()

    def rebuild(self, start: tuple[Cell, Cell] | None = None) -> None:
        """A fresh episode from the current world and planner (from ``start`` instead of the
        world's starts when given); a planner that cannot be built (a bad parameter in a
        loaded scenario) is reported and the old episode kept."""
        try:
            self.playback = self._new_playback(start)
        except InterceptError as error:
            self.ui.notify(str(error), error=True)
            return
        self.changed()

    def continue_here(self) -> None:
        """A fresh episode with the current planner from the robot's and target's current
        cells: the chase goes on from here instead of from the start."""
        self.rebuild((self.episode.robot, self.episode.target))

    def changed(self) -> None:
        """The episode moved on: report its ending once."""
        if self.episode.finished and not self._reported:
            self._reported = True
            self.finished()

    def finished(self) -> None:
        """The episode just ended; say why."""
        ending = self.episode.ending
        assert ending is not None
        self.ui.notify(ending.reason, error=not ending.caught)

    def action_restart(self) -> None:
        self.playback.restart()
        self._reported = False
        self.changed()

    def values_at(self, cell: Cell) -> tuple[float, float, float] | None:
        return self.playback.overlay.values_at(cell)

    def scene(self) -> WindowScene:
        episode = self.episode
        return WindowScene(
            episode.world.grid, episode.robot, episode.target, self.playback.overlay,
            episode.trail("robot"), episode.trail("target"),
            version=(id(episode), episode.moves, episode.robot, episode.target),
        )

    def status_lines(self) -> list[Line]:
        """Moves so far, how the episode stands, and a search under way."""
        episode = self.episode
        lines: list[Line] = [(f"Moves so far: {episode.moves}", "text")]
        progress = self.playback.progress()
        if progress is not None:
            lines += [(progress, "title"), ("  Esc stops the search", "dim")]
        if episode.ending is None:
            lines.append(("Not caught yet", "dim"))
        elif episode.ending.caught:
            lines.append(("CAUGHT: " + episode.ending.reason, "good"))
        else:
            lines.append(("Ended: " + episode.ending.reason, "warn"))
        return lines
