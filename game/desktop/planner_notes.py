"""The desktop's narration (I, the terminal's `n` pane): what the chosen planner does and how
to read the picture, the engine's explanation drawn in the panel after the mode's rows. Mixed
into :class:`game.desktop.app.App`."""

from __future__ import annotations

from collections.abc import Callable

from game.desktop.modes.base import Line
from game.desktop.narration import markdown_lines
from game.engine.explanation import planner_explanation
from game.engine.guard import planner_info
from game.engine.lessons.run import LessonRun
from game.engine.session import Session


class PlannerNotes:
    """Whether the panel explains the planner, and its lines for the planner chosen."""

    narrating = False
    _notes: tuple[str, list[Line]] | None = None  # (planner, its lines): a plug-in is asked once
    session: Session
    lesson: LessonRun | None
    notify: Callable[..., None]  # the window's own, as are the attributes above

    def action_narration(self) -> None:
        if self.lesson is not None:
            self.notify("In a lesson the panel shows the lesson's page")
            return
        self.narrating = not self.narrating

    def narration_lines(self) -> list[Line]:
        """The planner's explanation as panel lines (none while narration is off)."""
        if not self.narrating:
            return []
        name = self.session.planner_name
        if self._notes is None or self._notes[0] != name:
            info = planner_info(name, self.session.limits)
            self._notes = (name, markdown_lines(planner_explanation(info)))
        return [("", "text"), *self._notes[1]]
