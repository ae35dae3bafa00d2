"""Modal screens: help, asking for a file path, and yes/no questions (a quit that would lose
edits, running a scenario's planner code, overwriting a file)."""

from __future__ import annotations

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Button, Input, Label, Markdown


class HelpScreen(ModalScreen[None]):
    """Every key of the app, grouped as the app's bindings are."""

    BINDINGS = [Binding("escape,q,question_mark,f1", "dismiss", "Close help")]

    def __init__(self, markdown: str) -> None:
        super().__init__()
        self._markdown = markdown

    def compose(self) -> ComposeResult:
        with VerticalScroll(id="help-box"):
            yield Markdown(self._markdown)
            yield Label("Esc closes this help.", classes="hint")


class PathScreen(ModalScreen[str | None]):
    """Asks for a file path (or another line of text); dismisses with the text, or None when
    cancelled."""

    BINDINGS = [Binding("escape", "dismiss(None)", "Cancel")]

    def __init__(self, prompt: str, value: str = "",
                 placeholder: str = "path/to/map.txt or scenario.toml") -> None:
        super().__init__()
        self._prompt, self._value, self._placeholder = prompt, value, placeholder

    def compose(self) -> ComposeResult:
        with Vertical(id="path-box", classes="dialog"):
            yield Label(self._prompt)
            yield Input(self._value, placeholder=self._placeholder, id="path")
            yield Label("Enter to confirm, Esc to cancel.", classes="hint")

    def on_input_submitted(self, event: Input.Submitted) -> None:
        event.stop()
        self.dismiss(event.value.strip() or None)


class ConfirmScreen(ModalScreen[bool]):
    """A yes/no question (y or n); dismisses with True for yes."""

    BINDINGS = [
        Binding("y", "dismiss(True)", "Yes"),
        Binding("n,escape", "dismiss(False)", "No"),
    ]

    def __init__(self, question: str, yes: str = "Yes", no: str = "No") -> None:
        super().__init__()
        self._question, self._yes, self._no = question, yes, no

    def compose(self) -> ComposeResult:
        with Vertical(classes="dialog confirm-box"):
            yield Label(self._question)
            with Horizontal(classes="buttons"):
                yield Button(f"{self._yes} (y)", variant="error", id="yes")
                yield Button(f"{self._no} (n)", variant="primary", id="no")

    def on_button_pressed(self, event: Button.Pressed) -> None:
        self.dismiss(event.button.id == "yes")


class ConfirmQuitScreen(ConfirmScreen):
    """Quitting with unsaved edits asks first; dismisses with True to quit."""

    def __init__(self) -> None:
        super().__init__("The map has unsaved edits. Quit anyway?", "Quit", "Stay")
