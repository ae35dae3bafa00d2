"""The window and its main loop: routes input to the dialogs, the global keys and the active
mode, advances the mode by the clock's elapsed time, and draws map, panel and status bar.

The clock is injected (anything with ``tick(fps) -> milliseconds``) so tests run a fixed number
of frames with a fake one.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Protocol

import pygame

from game.desktop import export, palette
from game.desktop.command_palette import CommandPalette, draw_palette, entries
from game.desktop.dialogs import HelpSection, draw_confirm, draw_help, draw_prompt
from game.desktop.export_actions import ExportActions
from game.desktop.help import help_sections
from game.desktop.keys import Binding, dispatch
from game.desktop.modes.base import Line, Mode
from game.desktop.modes.edit import EditMode
from game.desktop.modes.evade import EvadeMode
from game.desktop.modes.lesson import LessonMode
from game.desktop.modes.race import RaceMode
from game.desktop.modes.watch import WatchMode
from game.desktop.panel import Panel, draw_status
from game.desktop.planner_notes import PlannerNotes
from game.desktop.prompt import Prompt
from game.desktop.render import MapRenderer
from game.desktop.text import TextPainter
from game.desktop.viewport import Rect, Viewport
from game.engine.controllers.base import Prompt as EnginePrompt
from game.engine.controllers.base import reporting_bugs
from game.engine.legend import legend_entries
from game.engine.lessons.run import LessonRun
from game.engine.session import Session
from planners.maps.grid import Cell, Grid

WINDOW_SIZE = (1280, 800)
PRESENT_WINDOW_SIZE = (1920, 1080)
PANEL_WIDTH = 340
STATUS_HEIGHT = 26
TEXT_SIZE = 12  # pixels per em of the shipped DejaVu Sans
#: A lesson's panel holds its narration: wider, a share of the window.
LESSON_PANEL_SHARE = 0.36
#: Projector mode: text readable from the back of a room on 1920 x 1080, and cells at least
#: this many pixels wide (zoomed on the robot when the whole map would be smaller).
PRESENT_TEXT_SIZE = 26  # DejaVu Sans: lines 30 px tall, read from the back of a hall
PRESENT_STATUS_HEIGHT = 44
PRESENT_PANEL_SHARE = 0.42
PRESENT_MIN_CELL = 14.0
FPS = 60
TOAST_MS = 6000
ZOOM_STEP = 1.25
PAN_STEP = 80  # pixels per Ctrl+arrow
MIN_MAP_SIZE = 200
HIGHLIGHT_WIDTH = 3


class FrameClock(Protocol):
    """The window's frame clock (not the episode's target clock): ``tick`` waits for the
    next frame and returns the milliseconds since the last one."""

    def tick(self, framerate: int = 0) -> int: ...


class App(ExportActions, PlannerNotes):
    bindings = (
        Binding((pygame.K_F1,), "mode_edit", "F1"),
        Binding((pygame.K_F2,), "mode_watch", "F2"),
        Binding((pygame.K_F3,), "mode_evade", "F3"),
        Binding((pygame.K_F4,), "mode_race", "F4"),
        Binding((pygame.K_TAB,), "next_mode", "Tab"),
        Binding((pygame.K_h, pygame.K_QUESTION), "help", "H or ?"),
        Binding((pygame.K_SLASH,), "help", "H or ?", shift=True),
        Binding((pygame.K_EQUALS, pygame.K_PLUS, pygame.K_KP_PLUS), "zoom_in", "+"),
        Binding((pygame.K_MINUS, pygame.K_KP_MINUS), "zoom_out", "-"),
        Binding((pygame.K_HOME,), "fit", "Home"),
        Binding((pygame.K_f,), "follow", "F"),
        Binding((pygame.K_LEFT,), "pan", "Ctrl+arrows", ctrl=True, args=(PAN_STEP, 0)),
        Binding((pygame.K_RIGHT,), "pan", "Ctrl+arrows", ctrl=True, args=(-PAN_STEP, 0)),
        Binding((pygame.K_UP,), "pan", "Ctrl+arrows", ctrl=True, args=(0, PAN_STEP)),
        Binding((pygame.K_DOWN,), "pan", "Ctrl+arrows", ctrl=True, args=(0, -PAN_STEP)),
        Binding((pygame.K_F5,), "export_png", "F5", "save a PNG screenshot of the window"),
        Binding((pygame.K_F6,), "export_gif_searches", "Shift+F6", shift=True),
        Binding((pygame.K_F6,), "export_gif", "F6"),
        Binding((pygame.K_t,), "theme", "T"),
        Binding((pygame.K_i,), "narration", "I"),
        Binding((pygame.K_q,), "quit", "Ctrl+Q", ctrl=True),
        Binding((pygame.K_p,), "command_palette", "Ctrl+P", ctrl=True),
    )
    mouse_help = (
        ("Mouse wheel", "zoom at the mouse"),
        ("Middle drag", "pan (right drag too, outside Edit)"),
    )

    def __init__(self, session: Session, screen: pygame.Surface | None = None,
                 clock: FrameClock | None = None, start_mode: int = 1,
                 lesson: LessonRun | None = None, present: bool = False,
                 debug: bool = False) -> None:
        """With a ``lesson`` the window plays it and has no other mode; ``present`` is the
        projector mode (large text and cells, slower runs); with ``debug`` (``--debug``) a bug
        in an action escapes with its traceback instead of becoming a notice."""
        pygame.display.init()  # not pygame.init(): the game has no sound to open
        self.screen = screen if screen is not None else pygame.display.set_mode(
            WINDOW_SIZE, pygame.RESIZABLE)
        pygame.display.set_caption("Intercept")
        self.clock = clock if clock is not None else pygame.time.Clock()
        self.session = session
        self.present = present
        self.lesson = lesson
        self.bug_tracebacks = debug
        self.view = Viewport(session.editor.shape, Rect(0, 0, *WINDOW_SIZE))
        self.lay_out()
        self.text = TextPainter(PRESENT_TEXT_SIZE if present else TEXT_SIZE)
        self.panel = Panel(self.text, legend=not present or lesson is None, contrast=present)
        self.renderer = MapRenderer()
        self.modes: list[Mode]
        if lesson is not None:
            self.modes = [LessonMode(session, self, lesson, present)]
            start_mode = 0
        else:
            self.modes = [EditMode(session, self), WatchMode(session, self),
                          EvadeMode(session, self), RaceMode(session, self)]
        self.active = start_mode
        self.running = True
        self.showing_help = False
        self.confirming_quit = False
        self.prompting: Prompt | None = None
        self.commands: CommandPalette | None = None  # the open command palette
        self.toast: tuple[str, bool, float] | None = None  # text, error, expiry time
        self.now = 0.0  # milliseconds of the injected clock
        self.mouse = (0, 0)
        self.panning = False
        self._screenshot_to: str | None = None
        self.gif: export.GifExport | None = None  # being written in the background
        self._tick_bugs: set[str] = set()  # told once: a frame's bug comes back every frame
        for notice in session.world().notices:
            self.notify(notice)

    @property
    def mode(self) -> Mode:
        return self.modes[self.active]

    def lay_out(self) -> None:
        """Place map, panel and status bar in the window's current size (also after a resize:
        a projector's resolution is rarely the one the window opened with)."""
        width, height = self.screen.get_size()
        share = PRESENT_PANEL_SHARE if self.present else LESSON_PANEL_SHARE
        panel_width = max(PANEL_WIDTH, round(width * share)) if (
            self.present or self.lesson is not None) else PANEL_WIDTH
        status_height = PRESENT_STATUS_HEIGHT if self.present else STATUS_HEIGHT
        map_width = max(MIN_MAP_SIZE, width - panel_width)
        map_height = max(MIN_MAP_SIZE, height - status_height)
        self.map_rect = Rect(0, 0, map_width, map_height)
        self.panel_rect = Rect(map_width, 0, panel_width, map_height)
        self.status_rect = Rect(0, map_height, width, status_height)
        resized = self.view.screen != self.map_rect
        self.view.screen = self.map_rect
        if resized:
            self.fit()

    def fit(self) -> None:
        """Show the whole map; in projector mode never with cells too small to see."""
        self.view.fit()
        if self.present and self.view.zoom < PRESENT_MIN_CELL:
            self.view.zoom = PRESENT_MIN_CELL
            if hasattr(self, "modes"):
                self.view.centre_on(self.mode.scene().robot)

    # -- services for the modes ---------------------------------------------------------------

    def notify(self, text: str, error: bool = False) -> None:
        self.toast = (text, error, self.now + TOAST_MS * (2 if error else 1))

    def ask(self, prompt: EnginePrompt) -> None:
        self.prompt(prompt.label, prompt.text, prompt.on_submit, prompt.choices,
                    prompt.alternate)

    def prompt(self, label: str, text: str, on_submit: Callable[[str], None],
               choices: Sequence[str] = (),
               alternate: Callable[[str], None] | None = None) -> None:
        self.prompting = Prompt(label, text, on_submit, choices, alternate)

    def panel_line_at(self, x: int, y: int) -> str | None:
        if not self.panel_rect.contains(x, y):
            return None
        return self.panel.line_at(y)

    # -- the loop -----------------------------------------------------------------------------

    def run(self, frames: int | None = None) -> int:
        """Run until quit (or for ``frames`` frames); returns the exit status."""
        count = 0
        while self.running and (frames is None or count < frames):
            for event in pygame.event.get():
                self.handle(event)
            self.frame(self.clock.tick(FPS))
            pygame.display.flip()
            count += 1
        return 0

    def frame(self, elapsed_ms: float) -> None:
        """Advance and draw one frame."""
        self.now += elapsed_ms
        if self.gif is not None and self.gif.done:
            self._gif_written(self.gif)
        if not (self.showing_help or self.confirming_quit or self.prompting or self.commands):
            with reporting_bugs(self.notify, self.bug_tracebacks, self._tick_bugs):
                self.mode.update(elapsed_ms)
        self.draw()

    # -- input --------------------------------------------------------------------------------

    def handle(self, event: pygame.event.Event) -> None:
        """Route one event; a bug in the action it starts is told in one line and the window
        plays on (nothing the user made is lost), unless ``debug`` asks for its traceback."""
        with reporting_bugs(self.notify, self.bug_tracebacks):
            self._route(event)

    def _route(self, event: pygame.event.Event) -> None:
        if event.type == pygame.QUIT:
            self.action_quit()
        elif event.type == pygame.VIDEORESIZE:
            self.screen = pygame.display.get_surface() or self.screen
            self.lay_out()
        elif self.confirming_quit:
            if event.type == pygame.KEYDOWN:
                self.running = event.key != pygame.K_y
                self.confirming_quit = False
        elif self.prompting is not None:
            prompt = self.prompting
            prompt.handle(event)
            if not prompt.open and self.prompting is prompt:  # unless submitting opened another
                self.prompting = None
        elif self.commands is not None:
            commands = self.commands
            commands.handle(event)  # Enter runs an action, which may open another dialog
            if not commands.open and self.commands is commands:
                self.commands = None
        elif self.showing_help:
            if event.type == pygame.KEYDOWN:
                self.showing_help = False
        elif event.type == pygame.KEYDOWN:
            if not dispatch(self, self.bindings, event):
                self.mode.handle(event)
        else:
            self._mouse(event)

    def _mouse(self, event: pygame.event.Event) -> None:
        if event.type == pygame.MOUSEMOTION:
            self.mouse = event.pos
            if self.panning:
                self.view.pan(*event.rel)
                return
        if event.type == pygame.MOUSEWHEEL:
            self.view.zoom_at(ZOOM_STEP ** event.y, *self.mouse)
            return
        if self.mode.handle(event):
            return
        if event.type == pygame.MOUSEBUTTONDOWN and event.button in (2, 3):
            self.panning = True
        elif event.type == pygame.MOUSEBUTTONUP and event.button in (2, 3):
            self.panning = False

    # -- global actions -------------------------------------------------------------------------

    def action_switch(self, index: int) -> None:
        self.mode.deactivate()
        self.active = index % len(self.modes)
        self.mode.activate()

    def action_mode_edit(self) -> None:
        self.action_switch(0)

    def action_mode_watch(self) -> None:
        self.action_switch(1)

    def action_mode_evade(self) -> None:
        self.action_switch(2)

    def action_mode_race(self) -> None:
        self.action_switch(3)

    def action_next_mode(self) -> None:
        self.action_switch(self.active + 1)

    def action_help(self) -> None:
        self.showing_help = True

    def action_command_palette(self) -> None:
        self.commands = CommandPalette(entries(self, self.bindings, self.mode))

    def action_zoom_in(self) -> None:
        self.view.zoom_centre(ZOOM_STEP)

    def action_zoom_out(self) -> None:
        self.view.zoom_centre(1 / ZOOM_STEP)

    def action_fit(self) -> None:
        self.fit()

    def action_follow(self) -> None:
        self.view.centre_on(self.mode.scene().robot)

    def action_pan(self, dx: int, dy: int) -> None:
        self.view.pan(dx, dy)

    def action_theme(self) -> None:
        palette.use_theme(palette.other_theme())
        self.notify(f"{palette.THEME.name} theme")

    def action_quit(self) -> None:
        """Quit, but ask first when edits are unsaved."""
        if self.session.editor.dirty:
            self.confirming_quit = True
        else:
            self.running = False

    # -- drawing --------------------------------------------------------------------------------

    def hover(self, grid: Grid) -> tuple[Cell | None, list[Line]]:
        """The cell under the mouse and its readout: what it is, and g/h/f if searched."""
        cell = self.view.cell_at(*self.mouse)
        if cell is None or not grid.in_bounds(cell):
            return None, []
        lines: list[Line] = [(f"Cell {cell}: {'obstacle' if grid.blocked[cell] else 'free'}",
                              "title")]
        values = self.mode.values_at(cell)
        if values is not None:
            g, h, f = values
            lines.append((f"  g {g:.2f}   h {h:.2f}   f {f:.2f}", "text"))
        return cell, lines

    def help_sections(self) -> list[HelpSection]:
        if self.lesson is not None:
            return [section for section in help_sections()
                    if section[0] in ("Everywhere", "Lesson")]
        return [section for section in help_sections() if section[0] != "Lesson"]

    def draw(self) -> None:
        scene = self.mode.scene()
        if scene.grid.shape != self.view.map_size:  # a new world (a lesson's next step)
            self.view.map_size = scene.grid.shape
            self.fit()
        self.renderer.draw(self.screen, self.view, scene)
        for cell in self.mode.highlights():
            self.outline(cell, cell, palette.HIGHLIGHT, HIGHLIGHT_WIDTH)
        cell, hover_lines = self.hover(scene.grid)
        brush = self.mode.brush_at(cell) if cell is not None else None
        if brush is not None:
            self.outline(*brush)
        lines = self.mode.panel() + self.narration_lines() + [("", "text")] + hover_lines
        legend = [] if self.narrating else legend_entries(  # the narration says the colours
            scene, route=bool(scene.other_trail), highlights=bool(self.mode.highlights()),
            shaded=self.view.window()[4] > 1)
        self.panel.draw(self.screen, self.panel_rect, [m.name for m in self.modes], self.active,
                        lines, legend)
        toast = self.toast if self.toast and self.toast[2] > self.now else None
        message, error = (toast[0], toast[1]) if toast else (self.mode.hint, False)
        if self.gif is not None and not error:
            message = self.gif.progress()
        right = f"{self.mode.name}  zoom {self.view.zoom:.2f}px  H help"
        draw_status(self.screen, self.status_rect, self.text, message, error, right)
        if self._screenshot_to is not None:
            self._take_screenshot(self._screenshot_to)
        if self.prompting is not None:
            draw_prompt(self.screen, self.text, self.prompting, self.status_rect.top,
                        self.map_rect.width)
        if self.commands is not None:
            draw_palette(self.screen, self.text, self.commands, self.map_rect.width)
        if self.showing_help:
            draw_help(self.screen, self.text, self.help_sections())
        if self.confirming_quit:
            draw_confirm(self.screen, self.text, "You have unsaved edits. Quit anyway?")

    def outline(self, low: Cell, high: Cell, colour: palette.Colour | None = None,
                width: int = 1) -> None:
        """A frame around the cells from ``low`` to ``high`` (the brush under the mouse)."""
        left, top = self.view.to_screen(low[0], high[1] + 1)
        right, bottom = self.view.to_screen(high[0] + 1, low[1])
        grow = width - 1  # a thick frame stays visible round a cell of a few pixels
        area = pygame.Rect(round(left) - grow, round(top) - grow,
                           max(1, round(right - left)) + 2 * grow,
                           max(1, round(bottom - top)) + 2 * grow)
        self.screen.set_clip(self.map_rect.as_tuple())
        pygame.draw.rect(self.screen, colour or palette.ACCENT, area, width)
        self.screen.set_clip(None)
