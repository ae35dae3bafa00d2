"""Lesson: a guided lesson's steps over the map, its page in the panel, answers by keys or mouse.

The engine's :class:`LessonRun` holds the lesson and its :class:`LessonController` plays it
(runs, step changes, answers, moves, all without waiting for a planner); this mode only turns
keys, clicks and frames into calls on them and shows the run's episode, highlights and page.
"""

from __future__ import annotations

import pygame

from game.desktop import palette
from game.desktop.keys import ROBOT_KEYS, TARGET_KEYS, Binding, direction_of
from game.desktop.modes.base import UI, Line, Mode
from game.desktop.narration import CHOICE, markdown_lines
from game.desktop.render import WindowScene
from game.engine.controllers.actions import LESSON
from game.engine.controllers.lesson import LessonController
from game.engine.lessons.page import Keys
from game.engine.lessons.run import LessonRun
from game.engine.session import Session
from planners.maps.grid import Cell, Grid

KEYS = Keys(next="Right or PageDown", back="Left or PageUp", start="Space",
            evade="arrows or WASD, Space waits", race="Q W E / A S D / Z X C",
            restart="R", cancel="Esc")
#: The panel's last lines, which a click on them presses.
NEXT_LABEL = "[ Next step > ]"
BACK_LABEL = "[ < Back ]"
#: The map shown when the lesson's first world is absent.
EMPTY = (12, 8)
#: Keys that can be part of a typed number.
NUMBER_KEYS = "0123456789.-"


class LessonMode(Mode):
    name = "Lesson"
    mode_id = LESSON
    hint = ("Right/PageDown next  Left/PageUp back  Space play/pause  S event  M move  B back  "
            "1-9 answer")
    bindings = (
        Binding((pygame.K_PAGEDOWN,), "next", "PageDown or Right", "next step (or skip the run)"),
        Binding((pygame.K_PAGEUP,), "back", "PageUp or Left", "previous step"),
        Binding((pygame.K_RIGHT,), "next", "PageDown or Right", "next step (or skip the run)"),
        Binding((pygame.K_LEFT,), "back", "PageUp or Left", "previous step"),
        Binding((pygame.K_SPACE,), "play", "Space", "start a run that waits, pause, play on"),
        Binding((pygame.K_s,), "step_event", "S", "one search event"),
        Binding((pygame.K_m,), "step_move", "M", "one whole move"),
        Binding((pygame.K_b,), "back_move", "B", "back one move (its search drawn again)"),
        Binding((pygame.K_UP,), "faster", "Up", "faster"),
        Binding((pygame.K_DOWN,), "slower", "Down", "slower"),
        Binding((pygame.K_r,), "restart", "R", "the step again"),
        Binding((pygame.K_ESCAPE,), "cancel", "Esc",
                "stop what is being computed: a search, a run finishing, steps replayed"),
        Binding((pygame.K_RETURN, pygame.K_KP_ENTER), "enter", "Enter",
                "answer with the number typed, or next step"),
        Binding((pygame.K_BACKSPACE,), "erase", "Backspace", "erase the last digit typed"),
    )
    extra_help = (("1-9", "answer a choice"), ("Digits, Enter", "answer with a number"),
                  ("Click a cell", "answer a 'click the cell' question"),
                  ("Click a choice", "answer with it"))

    def __init__(self, session: Session, ui: UI, run: LessonRun, present: bool = False) -> None:
        super().__init__(session, ui)
        self.run = run
        self.pace = LessonController(run, present)
        self.typed = ""
        self._last_scene: WindowScene | None = None

    # -- input ------------------------------------------------------------------------------

    def handle(self, event: pygame.event.Event) -> bool:
        if event.type != pygame.KEYDOWN:
            return self.handle_mouse(event)
        playing = self.run.play_mode
        if playing is not None:
            return self._play_key(playing, event)
        question = self.run.step.question if self.run.asking else None
        if question is not None and event.unicode and event.unicode in NUMBER_KEYS:
            if question.kind == "choice" and event.unicode.isdigit():
                self._answer(event.unicode)
            elif question.kind == "number":
                self.typed += event.unicode
            return True
        return super().handle(event)

    def _play_key(self, playing: str, event: pygame.event.Event) -> bool:
        if event.key == pygame.K_r:
            self.pace.handle("restart")
            return True
        keys = TARGET_KEYS if playing == "evade" else ROBOT_KEYS
        direction = direction_of(event, keys)
        if direction is not None or (playing == "evade" and event.key == pygame.K_SPACE):
            refusal = self.pace.press(direction)
            if refusal is not None:
                self.ui.notify(refusal)
            return True
        if event.key in (pygame.K_PAGEDOWN, pygame.K_PAGEUP, pygame.K_ESCAPE):
            return super().handle(event)  # arrows are moves here
        return False

    def handle_mouse(self, event: pygame.event.Event) -> bool:
        if event.type != pygame.MOUSEBUTTONDOWN or event.button != 1:
            return False
        line = self.ui.panel_line_at(*event.pos)
        if line == NEXT_LABEL:
            self.action_next()
            return True
        if line == BACK_LABEL:
            self.action_back()
            return True
        question = self.run.step.question if self.run.asking else None
        if question is None:
            return False
        if line is not None:
            choice = CHOICE.match(line)
            if question.kind == "choice" and choice is not None:
                self._answer(choice[1])
                return True
            return False
        cell = self.ui.view.cell_at(*event.pos)
        if question.kind == "cell" and cell is not None:
            self._answer(cell)
            return True
        return False

    def _answer(self, given: str | Cell) -> None:
        self.typed = ""
        self.pace.answer(given)

    # -- actions ----------------------------------------------------------------------------

    def action_next(self) -> None:
        self.typed = ""
        self.pace.handle("next_step")

    def action_back(self) -> None:
        self.typed = ""
        self.pace.handle("previous_step")

    def action_cancel(self) -> None:
        self.pace.handle("cancel")

    def action_play(self) -> None:
        self.pace.handle("play")

    def action_step_event(self) -> None:
        self.pace.handle("step_event")

    def action_step_move(self) -> None:
        self.pace.handle("step_move")

    def action_back_move(self) -> None:
        self.pace.handle("back")

    def action_faster(self) -> None:
        self.pace.handle("faster")

    def action_slower(self) -> None:
        self.pace.handle("slower")

    def action_restart(self) -> None:
        self.pace.handle("restart")

    def action_enter(self) -> None:
        if self.typed:
            self._answer(self.typed)
        else:
            self.action_next()

    def action_erase(self) -> None:
        self.typed = self.typed[:-1]

    # -- the frame --------------------------------------------------------------------------

    def update(self, elapsed_ms: float) -> None:
        self.pace.tick(elapsed_ms / 1000.0)

    def values_at(self, cell: Cell) -> tuple[float, float, float] | None:
        return self.run.stepper.overlay.values_at(cell) if self.run.available else None

    def highlights(self) -> list[Cell]:
        return self.run.highlights()

    def scene(self) -> WindowScene:
        run = self.run
        if not run.available:  # an absent course map: keep showing the last world we had
            return self._last_scene or WindowScene(Grid.empty(*EMPTY), (0, 0), (EMPTY[0] - 1, 0))
        episode = run.episode
        self._last_scene = WindowScene(
            episode.world.grid, episode.robot, episode.target, run.stepper.overlay,
            episode.trail("robot"), episode.trail("target"),
            version=(id(episode), episode.moves, episode.robot, episode.target),
        )
        return self._last_scene

    def panel(self) -> list[Line]:
        lines = markdown_lines(self.pace.page(KEYS, theme=palette.THEME.name))
        if self.run.asking and self.run.step.question is not None \
                and self.run.step.question.kind == "number":
            lines.append((f"Your answer: {self.typed}_", "title"))
        if self.run.available and self.run.step.run is not None and self.run.play_mode is None:
            lines.append((self.pace.speed_line(), "dim"))
        return [*lines, ("", "text"), (NEXT_LABEL, "choice"), (BACK_LABEL, "choice")]
