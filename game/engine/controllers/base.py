"""What every mode's controller is, and the part the episode-playing modes share.

A controller owns its mode's state (an episode's :class:`Playback`, the editor's tools),
takes the action ids of :mod:`game.engine.controllers.actions` (:meth:`Controller.handle`),
advances with the front end's clock (:meth:`Controller.tick`) and hands the front end plain
data to draw: a :class:`ModeScene` and panel rows. Every message a user reads about the mode
(an ending, a refusal, a score) is written here once and told to the front end through its
:class:`Host`.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Hashable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from typing import ClassVar, Protocol

from game.engine.controllers.actions import applies
from game.engine.episode import Episode
from game.engine.playback import Playback
from game.engine.scene import Scene
from game.engine.session import Session
from game.engine.speeds import DEFAULT_SPEED, PRESENT_SPEED
from planners.errors import InterceptError, one_line
from planners.maps.grid import Cell

#: A panel row: its text and a style ("title", "text", "dim", "good", "warn") each front end
#: turns into its colours.
Row = tuple[str, str]


def bug_notice(error: Exception) -> str:
    """The one line a front end shows, and keeps running, when an action raised something no
    part of the project raises on purpose (not an InterceptError): a bug, named as one."""
    return (f"internal error (a bug in Intercept): {type(error).__name__}: "
            f"{one_line(str(error))} — run with --debug for the traceback")


@contextmanager
def reporting_bugs(notify: Callable[[str, bool], None], debug: bool,
                   told: set[str] | None = None) -> Iterator[None]:
    """Around every action and tick a front end gives the engine: the project's own error is
    told as its message, anything else as a bug (:func:`bug_notice`), and the front end plays
    on (nothing the user made is lost); with ``debug`` (``--debug``) a bug escapes with its
    traceback. ``told``: what this guard has told already, not told again (a tick's bug would
    come back twenty times a second)."""
    try:
        yield
    except Exception as error:
        if debug and not isinstance(error, InterceptError):
            raise
        text = str(error) if isinstance(error, InterceptError) else bug_notice(error)
        if told is None or text not in told:
            notify(text, True)
        if told is not None:
            told.add(text)


@dataclass(frozen=True)
class Prompt:
    """A line of text asked of the user; ``alternate`` is a second way to submit it (the
    desktop's Shift+Enter), ``choices`` what Up/Down offer. A ``yes_no`` question may be
    asked with two buttons instead: ``on_submit`` then gets "yes" or "no"."""

    label: str
    text: str
    on_submit: Callable[[str], None]
    choices: Sequence[str] = ()
    alternate: Callable[[str], None] | None = None
    yes_no: bool = False


class Host(Protocol):
    """What a controller asks of its front end."""

    present: bool  # projector mode: slower play

    def notify(self, text: str, error: bool = False) -> None: ...

    def ask(self, prompt: Prompt) -> None: ...


@dataclass
class ModeScene(Scene):
    """A mode's picture: the engine's scene plus the race's route (the planner's run of the
    same scene, drawn beside the player's trail), the edit cursor, and ``version``, which
    changes whenever anything drawn may have changed."""

    route: Sequence[Cell] = ()
    version: Hashable = None
    cursor: Cell | None = None  # the keyboard's cell in edit mode (both front ends frame it)


class Controller(ABC):
    """One mode of play."""

    mode: ClassVar[str]  # an id of actions.MODES
    name: ClassVar[str]  # as the mode bar shows it

    def __init__(self, session: Session, host: Host) -> None:
        self.session = session
        self.host = host
        self._changes = 0  # bumped by changed(): part of every version

    def handle(self, action: str, *args: object) -> bool:
        """Do ``action`` (an id of the action table); False when it does not apply here."""
        if not applies(action, self.mode):
            return False
        method = getattr(self, f"do_{action}", None)
        if method is None:
            return False
        method(*args)
        self.changed()
        return True

    def activate(self) -> None:
        """The mode was switched to."""

    def deactivate(self) -> None:
        """Another mode was switched to: whatever this one runs pauses."""

    def tick(self, seconds: float) -> bool:
        """Advance by ``seconds`` of the front end's clock; True when anything changed."""
        return False

    def changed(self) -> None:
        """Something drawn changed: the next version differs."""
        self._changes += 1

    @property
    def playing(self) -> bool:
        """Whether the mode advances by itself (the one answer both front ends show)."""
        return False

    @property
    def version(self) -> Hashable:
        """Changes whenever anything drawn may have changed (front ends redraw on it)."""
        return self._changes

    def values_at(self, cell: Cell) -> tuple[float, float, float] | None:
        """g, h and f of a searched cell, for the readout under the mouse."""
        return None

    def highlights(self) -> list[Cell]:
        """Cells to mark on the map (a lesson points at them)."""
        return []

    @abstractmethod
    def scene(self) -> ModeScene: ...

    @abstractmethod
    def panel(self) -> list[Row]: ...


class EpisodeController(Controller):
    """A mode that plays an episode on the edited world, rebuilt whenever the world or the
    planner changes. Its searches run in the engine's background worker: :meth:`tick` shows
    their events as they come, so no front end waits for a planner."""

    def __init__(self, session: Session, host: Host) -> None:
        super().__init__(session, host)
        self._fingerprint: Hashable = None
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
        self._fingerprint = self.session.episode_fingerprint()
        self._reported = False
        if old is not None:
            return Playback(episode, old.speed)
        return Playback(episode, PRESENT_SPEED if self.host.present else DEFAULT_SPEED)

    @property
    def episode(self) -> Episode:
        return self.playback.episode

    @property
    def playing(self) -> bool:
        return self.playback.playing or self.playback.finishing

    def tick(self, seconds: float) -> bool:
        """Play on; an episode that ended without showing anything new (a planner that
        raised at once) is reported too."""
        if self.playback.advance(seconds) or (self.episode.finished and not self._reported):
            self.changed()
            return True
        return False

    def changed(self) -> None:
        """The episode moved on: report its ending once."""
        super().changed()
        if self.episode.finished and not self._reported:
            self._reported = True
            self.on_finished()

    def on_finished(self) -> None:
        """The episode just ended; say why."""
        ending = self.episode.ending
        assert ending is not None
        self.host.notify(("Caught! " if ending.caught else "Episode ended: ") + ending.reason,
                         error=not ending.caught)

    def activate(self) -> None:
        if self._fingerprint != self.session.episode_fingerprint():  # world or planner changed
            self.rebuild()

    def deactivate(self) -> None:
        self.playback.playing = self.playback.finishing = False

    def rebuild(self, start: tuple[Cell, Cell] | None = None) -> None:
        """A fresh episode from the current world and planner (from ``start`` instead of the
        world's starts when given); a planner that cannot be built (a bad parameter in a
        loaded scenario) is reported and the old episode kept."""
        try:
            self.playback = self._new_playback(start)
        except InterceptError as error:
            self.host.notify(str(error), error=True)
            return
        self.changed()

    def continue_here(self) -> None:
        """A fresh episode with the current planner from the robot's and target's current
        cells: the chase goes on from here instead of from the start."""
        self.rebuild((self.episode.robot, self.episode.target))

    # -- actions every episode mode takes ---------------------------------------------------

    def do_cancel(self) -> None:
        if self.playback.cancel():
            self.host.notify("Search stopped: this move will be planned again")

    def do_back(self) -> None:
        self.playback.back()
        self._reported = False

    def do_restart(self) -> None:
        self.playback.restart()
        self._reported = False

    # -- what is drawn ------------------------------------------------------------------------

    def values_at(self, cell: Cell) -> tuple[float, float, float] | None:
        return self.playback.overlay.values_at(cell)

    @property
    def version(self) -> Hashable:
        episode = self.episode
        return (id(episode), self._changes, episode.moves, episode.robot, episode.target)

    def scene(self) -> ModeScene:
        episode = self.episode
        return ModeScene(
            episode.world.grid, episode.robot, episode.target, self.playback.overlay,
            episode.trail("robot"), episode.trail("target"), version=self.version,
        )

    def status_rows(self) -> list[Row]:
        """Moves so far, how the episode stands, and a search under way."""
        episode = self.episode
        rows: list[Row] = [(f"Moves so far: {episode.moves}", "text")]
        progress = self.playback.progress()
        if progress is not None:
            rows += [(progress, "title"), ("  Esc stops the search", "dim")]
        if episode.ending is None:
            rows.append(("Not caught yet", "dim"))
        elif episode.ending.caught:
            rows.append(("CAUGHT: " + episode.ending.reason, "good"))
        else:
            rows.append(("Ended: " + episode.ending.reason, "warn"))
        return rows
