"""Edit: paint obstacles, move the starts, generate, resize, undo, save and load.

All changes go through the engine's WorldEditor (which owns undo and the file formats); this
controller only turns mouse drags and keys into its calls and tells the session the world
changed.
"""

from __future__ import annotations

from pathlib import Path

import pygame

from game.desktop.keys import Binding
from game.desktop.modes.base import UI, Line, Mode
from game.desktop.render import WindowScene
from game.engine.editor import BRUSHES, DENSITY_STEP, WorldEditor, line_cells, parse_size
from game.engine.session import Session
from planners.errors import InterceptError
from planners.maps.grid import Cell
from planners.maps.scenario import CodeNotAllowed

SAVE_FORMATS = ".txt .txt.gz .map .png, or .toml for a scenario"


class EditMode(Mode):
    name = "Edit"
    hint = ("Left drag draw  Right drag erase  drag robot/target to move  [ ] brush  "
            "N M O generate  Ctrl+Z undo  Ctrl+S save")
    bindings = (
        Binding((pygame.K_z,), "redo", "Ctrl+Shift+Z", "redo", ctrl=True, shift=True),
        Binding((pygame.K_z,), "undo", "Ctrl+Z", "undo", ctrl=True),
        Binding((pygame.K_y,), "redo", "Ctrl+Y", "redo", ctrl=True),
        Binding((pygame.K_s,), "save", "Ctrl+S", "save the map or scenario", ctrl=True),
        Binding((pygame.K_o,), "load", "Ctrl+O", "load a map or scenario", ctrl=True),
        Binding((pygame.K_r,), "resize", "Ctrl+R", "resize the grid", ctrl=True),
        Binding((pygame.K_RIGHTBRACKET,), "brush", "]", "bigger brush", args=(1,)),
        Binding((pygame.K_LEFTBRACKET,), "brush", "[", "smaller brush", args=(-1,)),
        Binding((pygame.K_c,), "clear", "C", "clear all obstacles"),
        Binding((pygame.K_n,), "generate", "N", "random obstacles (a new seed each time)",
                args=("random",)),
        Binding((pygame.K_PERIOD,), "density", ".", "higher random density",
                args=(DENSITY_STEP,)),
        Binding((pygame.K_COMMA,), "density", ",", "lower random density",
                args=(-DENSITY_STEP,)),
        Binding((pygame.K_m,), "generate", "M", "generate a maze", args=("maze",)),
        Binding((pygame.K_o,), "generate", "O", "generate rooms", args=("rooms",)),
    )
    extra_help = (
        ("Left drag", "draw obstacles (on the robot or target: move it)"),
        ("Right drag", "erase obstacles"),
    )

    def __init__(self, session: Session, ui: UI) -> None:
        super().__init__(session, ui)
        self.brush = 0
        self.density = 0.2
        self.seed = 0
        self.drag: str | None = None  # "paint", "erase", "robot" or "target"
        self.last_cell: Cell | None = None
        self._obstacles = (-1, 0)

    @property
    def editor(self) -> WorldEditor:
        return self.session.editor

    def obstacles(self) -> int:
        """Obstacle count, counted once per world version (a big map takes a while)."""
        if self._obstacles[0] != self.session.world_version:
            self._obstacles = (self.session.world_version, int(self.editor.blocked.sum()))
        return self._obstacles[1]

    def edited(self, message: str | None = None) -> None:
        self.session.world_edited()
        self.ui.view.resize_map(self.editor.shape)
        if message:
            self.ui.notify(message)

    # -- mouse ------------------------------------------------------------------------------

    def handle_mouse(self, event: pygame.event.Event) -> bool:
        if event.type == pygame.MOUSEBUTTONDOWN and event.button in (1, 3):
            cell = self.ui.view.cell_at(*event.pos)
            if cell is None:
                return False
            if event.button == 1 and cell in (self.editor.robot, self.editor.target):
                self.drag = "robot" if cell == self.editor.robot else "target"
            else:
                self.drag = "paint" if event.button == 1 else "erase"
                self.editor.begin_stroke()
                self._paint(cell, cell)
            self.last_cell = cell
            return True
        if event.type == pygame.MOUSEMOTION and self.drag is not None:
            cell = self.ui.view.cell_at(*event.pos)
            if cell is not None and self.last_cell is not None and self.drag in ("paint", "erase"):
                self._paint(self.last_cell, cell)
            if cell is not None:
                self.last_cell = cell
            return True
        if event.type == pygame.MOUSEBUTTONUP and self.drag is not None:
            if self.drag in ("robot", "target") and self.last_cell is not None:
                self._drop(self.drag, self.last_cell)
            else:
                self.editor.end_stroke()
            self.drag = None
            return True
        return False

    def _drop(self, who: str, cell: Cell) -> None:
        """Put a dragged start down, or say why it stays where it was."""
        refusal = self.editor.refusal(who, cell)
        if refusal is not None:
            self.ui.notify(refusal, error=True)
        elif self.editor.place(who, cell):
            self.edited()

    def _paint(self, a: Cell, b: Cell) -> None:
        size = BRUSHES[self.brush]
        cells = {c for centre in line_cells(a, b) for c in self.editor.brush_cells(centre, size)}
        if self.editor.paint(cells, obstacle=self.drag == "paint"):
            self.edited()

    # -- keys -------------------------------------------------------------------------------

    def action_undo(self) -> None:
        if self.editor.undo():
            self.edited("undone")

    def action_redo(self) -> None:
        if self.editor.redo():
            self.edited("redone")

    def action_brush(self, step: int) -> None:
        self.brush = min(max(self.brush + step, 0), len(BRUSHES) - 1)

    def action_clear(self) -> None:
        self.editor.clear()
        self.edited("cleared")

    def action_density(self, step: float) -> None:
        self.density = min(1.0, max(0.0, round(self.density + step, 2)))
        self.ui.notify(f"random density {self.density:.2f} (N to generate)")

    def action_generate(self, kind: str) -> None:
        """A generated map, with a new seed each time so repeated presses differ."""
        self.seed += 1
        try:
            self.editor.generate(kind, seed=self.seed, density=self.density)
        except InterceptError as error:
            self.ui.notify(str(error), error=True)
            return
        detail = f"density {self.density:.2f}, " if kind == "random" else ""
        self.edited(f"{kind}: {detail}seed {self.seed}")

    def action_save(self) -> None:
        path = self.editor.map_path
        default = str(self.editor.recent[0]) if self.editor.recent else (path.name if path else "")
        self.ui.prompt(f"Save as ({SAVE_FORMATS})", default, self.save,
                       [str(p) for p in self.editor.recent])

    def save(self, path: str) -> None:
        try:
            self.session.save(path.strip())
        except (InterceptError, OSError) as error:
            self.ui.notify(str(error), error=True)
            return
        self.ui.notify(f"saved {path.strip()}")

    def action_load(self) -> None:
        self.ui.prompt("Load map or scenario", "", self.load, [str(p) for p in self.editor.recent])

    def load(self, path: str, allow_code: bool = False) -> None:
        try:
            self.session.load(path.strip(), allow_code=allow_code)
        except CodeNotAllowed as refused:  # ask, naming the file; nothing has run
            self.ui.prompt(f"{Path(path.strip()).name} runs {refused.code}. Type yes to run it",
                           "", lambda answer: self._run_code_if_yes(path, answer))
            return
        except (InterceptError, OSError) as error:  # the current world stays
            self.ui.notify(str(error), error=True)
            return
        self.edited("; ".join((f"loaded {path.strip()}", *self.editor.world().notices)))

    def _run_code_if_yes(self, path: str, answer: str) -> None:
        if answer.strip().lower() in ("y", "yes"):
            self.load(path, allow_code=True)
        else:
            self.ui.notify(f"not loaded: {Path(path.strip()).name} names planner code")

    def action_resize(self) -> None:
        width, height = self.editor.shape
        self.ui.prompt("Resize to WIDTHxHEIGHT", f"{width}x{height}", self.resize)

    def resize(self, text: str) -> None:
        try:
            width, height = parse_size(text)
            self.editor.resize(width, height)
        except InterceptError as error:
            self.ui.notify(f"cannot resize to {text!r}: {error}", error=True)
            return
        self.edited(f"resized to {width}x{height}")

    # -- drawing ----------------------------------------------------------------------------

    def brush_at(self, cell: Cell) -> tuple[Cell, Cell] | None:
        cells = self.editor.brush_cells(cell, BRUSHES[self.brush])
        if not cells:
            return None
        xs, ys = [c[0] for c in cells], [c[1] for c in cells]
        return (min(xs), min(ys)), (max(xs), max(ys))

    def scene(self) -> WindowScene:
        world = self.session.world()
        robot, target = world.robot, world.target
        cell = self.last_cell
        if self.drag in ("robot", "target") and cell is not None and world.grid.is_free(cell):
            robot, target = (cell, target) if self.drag == "robot" else (robot, cell)
        return WindowScene(world.grid, robot, target, version=self.session.world_version)

    def panel(self) -> list[Line]:
        editor = self.editor
        width, height = editor.shape
        return [
            ("Editing " + (editor.file.name if editor.file is not None else "built-in")
             + (" (unsaved)" if editor.dirty else ""), "title"),
            (f"Size {width} x {height}, {self.obstacles()} obstacles", "text"),
            (f"Robot {editor.robot}   Target {editor.target}", "text"),
            (f"Brush {BRUSHES[self.brush]}   Random density {self.density:.2f}", "text"),
            *[(f"  recent: {p.name}", "dim") for p in editor.recent[:3]],
        ]
