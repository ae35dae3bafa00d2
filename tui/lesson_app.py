"""A guided lesson in the terminal: the lesson's episode on the grid, its page beside it.

The engine's :class:`LessonRun` holds the lesson (the same one the desktop game plays) and its
:class:`LessonController` plays it (runs, step changes, answers, moves, all without waiting for
a planner); this app turns keys, clicks and timer ticks into calls on them and shows the run's
episode, highlights and page. A bug in any of them is told in one line and the app plays on.
"""

from __future__ import annotations

from collections.abc import Callable

from textual import on
from textual.app import App, ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, VerticalScroll
from textual.timer import Timer
from textual.widgets import Button, Footer, Header, Input, Markdown, OptionList

from game.engine.controllers.base import reporting_bugs
from game.engine.controllers.lesson import LessonController
from game.engine.lessons.page import Keys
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
            restart="r", cancel="Esc")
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
        Binding("escape", "lesson('cancel')", "Stop", show=False,
                tooltip="Stop what is being computed: a search, a run finishing, steps replayed"),
        *(Binding(str(d), f"digit('{d}')", "", show=False) for d in range(10)),
        *(Binding(k, f"arrow('{k}')", "", show=False) for k in ARROWS),
        Binding("question_mark,f1", "help", "Help"),
        Binding("q,ctrl+q", "quit", "Quit"),
    ]

    def __init__(self, run: LessonRun, present: bool = False, debug: bool = False) -> None:
        """``debug`` (``--debug``): a bug escapes with its traceback instead of a notice."""
        super().__init__()
        self.lesson = run
        self.present = present
        self.bug_tracebacks = debug  # not `debug`: Textual's own devtools flag
        #: Every message told to the user, in order: (text, error).
        self.messages: list[tuple[str, bool]] = []
        self.pace = LessonController(run, present)
        self._timer: Timer | None = None
        self._shown_question: tuple[int, bool] | None = None
        self._shown_page = ""
        self._tick_bugs: set[str] = set()  # told once: a tick's bug comes back every tick

    def tell(self, text: str, error: bool = False) -> None:
        self.messages.append((text, error))
        self.notify(text, title="Intercept", severity="error" if error else "warning")

    def _guarded(self, work: Callable[[], object]) -> None:
        """Do one key's or click's work on the lesson, then redraw; a bug in it is told."""
        with reporting_bugs(self.tell, self.bug_tracebacks):
            work()
        self._refresh_view()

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
        text = self.pace.page(KEYS, choices=False,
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
        if not self.query(GridView):  # not a last tick while the app closes
            return
        changed = False
        with reporting_bugs(self.tell, self.bug_tracebacks, self._tick_bugs):
            changed = self.pace.tick(1 / TICKS_PER_SECOND)
        if changed:
            self._refresh_view()

    def action_next(self) -> None:
        self._guarded(lambda: self.pace.handle("next_step"))

    def action_back(self) -> None:
        self._guarded(lambda: self.pace.handle("previous_step"))

    def action_space(self) -> None:
        if self.lesson.play_mode == "evade":
            self._press(None)
        else:
            self._guarded(lambda: self.pace.handle("play"))

    def action_lesson(self, action: str) -> None:
        """A watch-mode action on the step's run (one event, one move, back, speed, stop)."""
        self._guarded(lambda: self.pace.handle(action))

    def action_restart_play(self) -> None:
        self._guarded(lambda: self.pace.handle("restart"))

    def _press(self, direction: Cell | None) -> None:
        """A learner's move in a play step; a refusal ("That way is blocked") is told."""
        def press() -> None:
            refusal = self.pace.press(direction)
            if refusal is not None:
                self.tell(refusal)

        self._guarded(press)

    def action_digit(self, digit: str) -> None:
        run = self.lesson
        if run.play_mode == "race":
            self._press(NUMPAD[digit])
        elif run.asking and run.step.question is not None:
            if run.step.question.kind == "choice":
                self._answer(digit)
            elif run.step.question.kind == "number":
                answer = self.query_one("#lesson-answer", Input)
                answer.value += digit
                answer.focus()

    def action_arrow(self, key: str) -> None:
        if self.lesson.play_mode == "evade":
            self._press(ARROWS[key])
        else:
            self.query_one(GridView).action_pan(*ARROWS[key])

    def _answer(self, given: str | Cell) -> None:
        self._guarded(lambda: self.pace.answer(given))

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
            self._guarded(lambda: self.pace.answer(
                lower if lower is not None and self.lesson.accepts(lower) else event.cell))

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
