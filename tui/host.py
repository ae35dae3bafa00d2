"""What the engine's controllers ask of the terminal app (their :class:`Host`): messages,
and prompts as the app's screens (a yes/no question with two buttons, a line of text)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from game.engine.controllers.base import Prompt
from tui.screens import ConfirmScreen, PathScreen

if TYPE_CHECKING:
    from tui.app import InterceptApp


class TerminalHost:
    """The terminal app as a controller's host."""

    def __init__(self, app: InterceptApp) -> None:
        self.app = app
        self.present = app.present

    def notify(self, text: str, error: bool = False) -> None:
        self.app.tell(text, error)

    def ask(self, prompt: Prompt) -> None:
        if prompt.yes_no:
            question = prompt.label.removesuffix(" (type yes)")
            self.app.push_screen(ConfirmScreen(question),
                                 lambda yes: self._submit(prompt, "yes" if yes else "no"))
            return
        self.app.push_screen(PathScreen(prompt.label, prompt.text, placeholder=""),
                             lambda text: self._submit(prompt, text) if text is not None else None)

    def _submit(self, prompt: Prompt, text: str) -> None:
        with self.app.reporting_bugs():
            prompt.on_submit(text)
