"""A guided lesson in the terminal: the lesson's episode on the grid, its page beside it.

The engine's :class:`LessonRun` holds the lesson (the same one the desktop game plays); this app
turns keys, clicks and timer ticks into calls on it and shows its episode, highlights and page.
"""

from __future__ import annotations

from textual import on
from textual.app import App, ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, VerticalScroll
from textual.timer import Timer
from textual.widgets import Button, Footer, Header, Input, Markdown, OptionList

from game.engine.controllers.lesson import LessonController
from game.engine.lessons.page import Keys, page
from game.engine.lessons.run import LessonRun
from planners.maps.grid import ROBOT_STEPS, Cell
from tui.grid_view import GridView
from tui.panels import Legend
from tui.present import PRESENT_MAGNIFY, PRESENT_THEME
from tui.render import TerminalScene
from tui.screens import HelpScreen

TICKS_PER_SECOND = 20
KEYS = Keys(next="PageDown or n", back="PageUp or p", start="Space",
            evade="arrow keys, Space waits", race="the keys 1-9 as on a numpad (5 stays)",
            restart="r")
#: Race moves on the digits laid out as a numpad: 7 8 9 above, 1 2 3 below.
NUMPAD: dict[str, Cell] = {
    str(digit): step for digit, step in zip((1, 4, 7, 2, 8, 3, 6, 9), ROBOT_STEPS, strict=True)
} | {"5": (0, 0)}
ARROWS = {"up": (0, 1), "down": (0, -1), "left": (-1, 0), "right": (1, 0)}


class LessonApp(App[None]):
    """One lesson, step by step."""

    TITLE = "Intercept lesson"
    CSS_PATH = "app.tcss"

    BINDINGS = [
        Binding("pagedown,n", "next", "Next", tooltip="Next step (or skip to the end of the run)"),
        Binding("pageup,p", "back", "Back", tooltip="Previous step"),
        Binding("space", "space", "Play",
                tooltip="Start a run that waits, pause, play on (wait, in evade)"),
        Binding("s", "lesson('step_event')", "Event", tooltip="One search event"),
        Binding("m", "lesson('step_move')", "Move", tooltip="One whole move"),
        Binding("b", "lesson('back')", "Back a move",
                tooltip="Back one move of the run (its search drawn again)"),
        Binding("left_square_bracket", "lesson('slower')", "Slower", show=False),
        Binding("right_square_bracket", "lesson('faster')", "Faster", show=False),
        Binding("r", "restart_play", "Again", show=False, tooltip="The step again"),
        *(Binding(str(d), f"digit('{d}')", "", show=False) for d in range(10)),
        *(Binding(k, f"arrow('{k}')", "", show=False) for k in ARROWS),
        Binding("question_mark,f1", "help", "Help"),
        Binding("q,ctrl+q", "quit", "Quit"),
    ]

    def __init__(self, run: LessonRun, present: bool = False) -> None:
        super().__init__()
        self.lesson = run
        self.present = present
        self.pace = LessonController(run, present)
        self._timer: Timer | None = None
        self._shown_question: tuple[int, bool] | None = None
        self._shown_page = ""

    def compose(self) -> ComposeResult:
        yield Header()
        with Horizontal(id="body"):
            yield GridView(id="grid")
            with VerticalScroll(id="lesson"):
                yield Markdown(id="lesson-page")
                yield OptionList(id="lesson-choices")
                yield Input(placeholder="your answer, then Enter", id="lesson-answer",
                            restrict=r"-?[0-9]*\.?[0-9]*")
                with Horizontal(id="lesson-buttons"):
                    yield Button("< Back", id="lesson-back", compact=True)
                    yield Button("Next step >", id="lesson-next", variant="primary",
                                 compact=True)
                yield Legend(id="legend")
        yield Footer(compact=True)

    def on_mount(self) -> None:
        if self.present:
            self.theme = PRESENT_THEME
            self.query_one(GridView).magnify = PRESENT_MAGNIFY
            self.query_one("#lesson").add_class("present")
        self.sub_title = self.lesson.lesson.title
        self._timer = self.set_interval(1 / TICKS_PER_SECOND, self._tick)
        self.query_one(GridView).focus()
        self._refresh_view()

    # -- drawing -------------------------------------------------------------------------

    def _scene(self) -> TerminalScene | None:
        run = self.lesson
        if not run.available:
            return None
        episode = run.episode
        return TerminalScene(episode.world.grid, episode.robot, episode.target,
                             run.stepper.overlay, episode.trail("robot"),
                             episode.trail("target"), highlights=run.highlights())

    def _refresh_view(self) -> None:
        scene = self._scene()
        if scene is not None:
            self.query_one(GridView).show(scene)
        self.sub_title = self.pace.speed_line()
        text = page(self.lesson, KEYS, choices=False,
                    theme="dark" if self.current_theme.dark else "light")
        if text != self._shown_page:  # re-laying out Markdown is slow: only when it changed
            self._shown_page = text
            self.query_one("#lesson-page", Markdown).update(text)
        self._show_question()

    def _show_question(self) -> None:
        """The choices as a list to pick from, or the box to type a number in."""
        run = self.lesson
        question = run.step.question if run.asking else None
        shown = (run.index, question is not None)
        choices = self.query_one("#lesson-choices", OptionList)
        answer = self.query_one("#lesson-answer", Input)
        choices.display = question is not None and question.kind == "choice"
        answer.display = question is not None and question.kind == "number"
        if shown == self._shown_question:
            return
        self._shown_question = shown
        choices.clear_options()
        answer.value = ""
        if question is not None and question.kind == "choice":
            choices.add_options([f"{i}. {c}" for i, c in enumerate(question.choices, 1)])
        if question is not None and question.kind == "number":
            answer.focus()
        else:
            self.query_one(GridView).focus()

    # -- the lesson ----------------------------------------------------------------------

    def _tick(self) -> None:
        if self.pace.tick(1 / TICKS_PER_SECOND):
            self._refresh_view()

    def action_next(self) -> None:
        self.lesson.next()
        self._refresh_view()

    def action_back(self) -> None:
        self.lesson.back()
        self._refresh_view()

    def action_space(self) -> None:
        if self.lesson.play_mode == "evade":
            self.lesson.press(None)
        else:
            self.pace.handle("play")
        self._refresh_view()

    def action_lesson(self, action: str) -> None:
        """A watch-mode action on the step's run (one event, one move, back, speed)."""
        if self.pace.handle(action):
            self._refresh_view()

    def action_restart_play(self) -> None:
        self.pace.handle("restart")
        self._refresh_view()

    def action_digit(self, digit: str) -> None:
        run = self.lesson
        if run.play_mode == "race":
            if not run.press(NUMPAD[digit]):
                self.notify("That way is blocked", severity="warning")
        elif run.asking and run.step.question is not None:
            if run.step.question.kind == "choice":
                run.answer(digit)
            elif run.step.question.kind == "number":
                answer = self.query_one("#lesson-answer", Input)
                answer.value += digit
                answer.focus()
        self._refresh_view()

    def action_arrow(self, key: str) -> None:
        if self.lesson.play_mode == "evade":
            self.lesson.press(ARROWS[key])
            self._refresh_view()
        else:
            self.query_one(GridView).action_pan(*ARROWS[key])

    def _answer(self, given: str | Cell) -> None:
        self.lesson.answer(given)
        self._refresh_view()

    @on(Button.Pressed, "#lesson-next")
    def next_pressed(self) -> None:
        self.action_next()

    @on(Button.Pressed, "#lesson-back")
    def back_pressed(self) -> None:
        self.action_back()

    @on(OptionList.OptionSelected, "#lesson-choices")
    def choice_picked(self, event: OptionList.OptionSelected) -> None:
        self._answer(str(event.option_index + 1))

    @on(Input.Submitted, "#lesson-answer")
    def number_typed(self, event: Input.Submitted) -> None:
        event.input.value = ""  # a wrong answer is typed again from scratch
        if event.value.strip():
            self._answer(event.value.strip())

    @on(GridView.CellPressed)
    def cell_pressed(self, event: GridView.CellPressed) -> None:
        question = self.lesson.step.question
        if self.lesson.asking and question is not None and question.kind == "cell":
            # A click cannot tell the two cells of a character apart: either may be meant.
            lower = event.lower
            meant = lower if lower is not None and self.lesson.accepts(lower) else event.cell
            self._answer(meant)

    def action_help(self) -> None:
        lines = [f"# {self.lesson.lesson.title}", "", "| key | what it does |", "|---|---|"]
        for binding in self.BINDINGS:
            if isinstance(binding, Binding) and binding.description:
                keys = binding.key.replace(",", ", ")
                lines.append(f"| `{keys}` | {binding.tooltip or binding.description} |")
        lines += ["", "Questions: press the number of a choice (or click it), type a number and "
                  "press Enter, or click a cell on the map.",
                  f"Evade: {KEYS.evade}. Race: {KEYS.race}."]
        self.push_screen(HelpScreen("\n".join(lines)))
