"""The settings panel kept in step with the session: a choice made in the panel goes to the
session (and may switch mode), and a choice made elsewhere (a loaded scenario, evade mode)
shows in the panel. Mixed into :class:`tui.app.InterceptApp`."""

from __future__ import annotations

from collections.abc import Hashable
from functools import partial
from typing import Any

from textual.widgets import Markdown

from game.engine.controllers.actions import EVADE, RACE, WATCH
from game.engine.controllers.watch import WatchController
from planners.errors import InterceptError
from tui.panels import SettingsPanel

RACE_POLICY = "minimax"  # what the settings panel shows as the target during a race


class SettingsSync:
    """The settings panel's side of the app (``self`` is the app)."""

    _setup: Hashable

    def on_settings_panel_changed(self, event: SettingsPanel.Changed) -> None:
        """A choice made in the panel (Textual finds the handler by its name: ``@on`` is not
        seen on a mixin)."""
        try:
            self._apply_settings(event.planner, event.params, event.policy)
        except InterceptError as error:
            self.tell(f"Settings not applied: {error}", error=True)
            return
        finally:
            self._show_settings()  # the session's choice, with each planner's own values
        self.action_focus_grid()  # so space plays again instead of reopening the drop-down

    def _apply_settings(self, name: str, params: dict[str, Any], policy_name: str) -> None:
        """The session builds the new planner and policy first, so a bad value changes nothing.
        The keyboard policy means evade mode; the chosen policy waits for its return. A race is
        always against the minimax target: a new planner races on (it is the one compared),
        another target policy goes back to watching."""
        racing_on = self.mode == RACE and policy_name == RACE_POLICY
        policy = None if policy_name == "keyboard" or racing_on else policy_name
        self.session.choose(planner=name, params=params, policy=policy)
        watch = self.controllers[WATCH]
        assert isinstance(watch, WatchController)
        if self.mode == WATCH:
            watch.planner_changed()
            if watch.resume_from is not None:
                self.tell(f"Restarted with {self.session.planner_name}; k goes on from where "
                          f"the chase stood instead (robot {watch.resume_from[0]}, target "
                          f"{watch.resume_from[1]}).")
        if policy_name == "keyboard":
            self.mode = EVADE
        elif self.mode == EVADE or (self.mode == RACE and not racing_on):
            self.mode = WATCH
        self.control.activate()
        self.query_one("#narration-text", Markdown).update(self._narration_text())
        self.refresh_view()

    def _show_settings(self) -> None:
        """Bring the settings panel in line with choices made elsewhere (a file, evade mode)."""
        self._setup = self._choice()
        policy = {EVADE: "keyboard", RACE: RACE_POLICY}.get(self.mode, self.session.target_policy)
        panel, planner = self.query_one(SettingsPanel), self.session.planner_name
        params = self.session.planner_params
        # A callable, not a coroutine: a show cancelled by a newer one is then never created.
        self.run_worker(partial(panel.show, planner, params, policy),
                        group="settings", exclusive=True)

    def _choice(self) -> Hashable:
        """What the settings panel shows."""
        session = self.session
        return session.planner_name, repr(session.planner_params), session.target_policy

    def world_loaded(self) -> None:
        """A scenario came in through edit mode: the panels show its choice."""
        self._show_settings()
        self.query_one("#narration-text", Markdown).update(self._narration_text())

