"""Watch: the planner's search animated event by event, paced by the engine's Playback."""

from __future__ import annotations

import pygame

from game.desktop.keys import Binding
from game.desktop.modes.base import EpisodeMode, Line
from game.engine.episode import Episode, Round

N_FACTOR = 1.25


class WatchMode(EpisodeMode):
    name = "Watch"
    hint = "Space play/pause  Right event  N move  Left back  Up/Down speed  P planner  [ ] n"
    bindings = (
        Binding((pygame.K_SPACE,), "toggle_play", "Space", "play / pause"),
        Binding((pygame.K_RIGHT,), "step_move", "Shift+Right", "one whole move", shift=True),
        Binding((pygame.K_RIGHT,), "step_event", "Right", "one search event"),
        Binding((pygame.K_n,), "step_move", "N", "one whole move"),
        Binding((pygame.K_LEFT,), "back", "Left", "back one move"),
        Binding((pygame.K_UP,), "faster", "Up", "faster"),
        Binding((pygame.K_DOWN,), "slower", "Down", "slower"),
        Binding((pygame.K_r,), "restart", "R", "restart the episode"),
        Binding((pygame.K_p,), "switch_planner", "P", "next planner", shift=False, args=(1,)),
        Binding((pygame.K_p,), "switch_planner", "Shift+P", "previous planner", shift=True,
                args=(-1,)),
        Binding((pygame.K_RIGHTBRACKET,), "scale_nodes", "]", "larger node limit n",
                args=(N_FACTOR,)),
        Binding((pygame.K_LEFTBRACKET,), "scale_nodes", "[", "smaller node limit n",
                args=(1 / N_FACTOR,)),
    )

    def new_episode(self) -> Episode:
        return self.session.episode(self.session.planner(), self.session.policy())

    @property
    def playing(self) -> bool:
        return self.playback.playing

    def update(self, elapsed_ms: float) -> None:
        if self.playback.advance(elapsed_ms / 1000.0):
            self.changed()

    # -- actions ----------------------------------------------------------------------------

    def action_toggle_play(self) -> None:
        self.playback.toggle_play()

    def action_step_event(self) -> None:
        self.playback.step_event()
        self.changed()

    def action_step_move(self) -> None:
        self.playback.step_move()
        self.changed()

    def action_back(self) -> None:
        self.playback.back()
        self._reported = False
        self.changed()

    def action_faster(self) -> None:
        self.playback.faster()

    def action_slower(self) -> None:
        self.playback.slower()

    def action_switch_planner(self, step: int) -> None:
        self.session.next_planner(step)
        self.rebuild()

    def action_scale_nodes(self, factor: float) -> None:
        n = self.session.node_limit()
        if n is None:
            self.ui.notify(f"{self.session.planner_name} has no node limit n")
            return
        changed = round(n * factor)
        self.session.set_node_limit(changed if changed != n else n + (1 if factor > 1 else -1))
        self.rebuild()

    # -- panel ------------------------------------------------------------------------------

    def this_move(self) -> tuple[int, float]:
        """Expansions and milliseconds of the move being planned, else of the last one."""
        pending = self.episode.pending
        if pending is not None:
            return pending.expansions, pending.seconds * 1000.0
        last: Round | None = self.playback.stepper.last_round
        return (last.expansions, last.seconds * 1000.0) if last else (0, 0.0)

    def panel(self) -> list[Line]:
        session = self.session
        params = self.episode.planner.parameters()
        expansions, ms = self.this_move()
        sizes = self.playback.overlay.sizes()
        state = "playing" if self.playing else "paused"
        lines: list[Line] = [
            ("Planner: " + session.planner_name, "title"),
            *[(f"  {k} = {v}", "text") for k, v in params.items()],
            (f"Target: {session.target_policy}", "text"),
            (f"Speed: {self.playback.speed_label} ({state})", "dim"),
            *self.status_lines(),
            (f"This move: {expansions} expansions, {ms:.2f} ms", "text"),
            (f"OPEN {sizes['open']}   EXPANDED {sizes['expanded']}   OUTER {sizes['outer']}",
             "text"),
        ]
        if self.playback.overlay.learned:
            lines.append((f"Learned h values: {len(self.playback.overlay.learned)}", "text"))
        return lines
