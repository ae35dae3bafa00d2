"""Watch: the planner's search animated event by event, paced by the engine's Stepper."""

from __future__ import annotations

import time

import pygame

from game.desktop.keys import Binding
from game.desktop.modes.base import UI, EpisodeMode, Line
from game.desktop.session import Session
from game.engine.episode import Episode, Round

#: Search events shown per second at each speed setting.
SPEEDS = (1, 2, 5, 10, 25, 50, 100, 250, 500, 1000, 2500, 5000, 10000, 25000, 100000)
DEFAULT_SPEED = 8
MAX_EVENTS_PER_FRAME = 5000  # however long the last frame took
STEP_BUDGET_MS = 10.0  # planner time per frame, at most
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

    def __init__(self, session: Session, ui: UI) -> None:
        self.playing = False
        self.speed = DEFAULT_SPEED
        self._budget = 0.0
        super().__init__(session, ui)

    def new_episode(self) -> Episode:
        return self.session.episode(self.session.planner(), self.session.policy())

    # -- pacing -----------------------------------------------------------------------------

    def update(self, elapsed_ms: float) -> None:
        if not self.playing or self.stepper.finished:
            self._budget = 0.0
            return
        self._budget += SPEEDS[self.speed] * elapsed_ms / 1000.0
        count = min(int(self._budget), MAX_EVENTS_PER_FRAME)
        if count <= 0:
            return
        self._budget -= count
        deadline = time.perf_counter() + STEP_BUDGET_MS / 1000.0
        for _ in range(count):
            if self.stepper.finished or time.perf_counter() > deadline:
                self._budget = 0.0  # a slow planner slows the animation, not the window
                break
            self.stepper.step_event()
        self.changed()
        if self.stepper.finished:
            self.playing = False

    # -- actions ----------------------------------------------------------------------------

    def action_toggle_play(self) -> None:
        self.playing = not self.playing and not self.stepper.finished

    def action_step_event(self) -> None:
        self.playing = False
        self.stepper.step_event()
        self.changed()

    def action_step_move(self) -> None:
        self.playing = False
        self.stepper.step_move()
        self.changed()

    def action_back(self) -> None:
        self.playing = False
        self.stepper.back()
        self._reported = False
        self.changed()

    def action_faster(self) -> None:
        self.speed = min(self.speed + 1, len(SPEEDS) - 1)

    def action_slower(self) -> None:
        self.speed = max(self.speed - 1, 0)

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
        last: Round | None = self.stepper.last_round
        return (last.expansions, last.seconds * 1000.0) if last else (0, 0.0)

    def panel(self) -> list[Line]:
        session = self.session
        params = self.episode.planner.parameters()
        expansions, ms = self.this_move()
        sizes = self.stepper.overlay.sizes()
        state = "playing" if self.playing else "paused"
        lines: list[Line] = [
            ("Planner: " + session.planner_name, "title"),
            *[(f"  {k} = {v}", "text") for k, v in params.items()],
            (f"Target: {session.editor.scenario.target_policy}", "text"),
            (f"Speed: {SPEEDS[self.speed]} events/s ({state})", "dim"),
            *self.status_lines(),
            (f"This move: {expansions} expansions, {ms:.2f} ms", "text"),
            (f"OPEN {sizes['open']}   EXPANDED {sizes['expanded']}   OUTER {sizes['outer']}",
             "text"),
        ]
        if self.stepper.overlay.learned:
            lines.append((f"Learned h values: {len(self.stepper.overlay.learned)}", "text"))
        return lines
