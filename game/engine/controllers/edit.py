"""Edit: paint obstacles, move the starts, generate, resize, undo, save and load.

All changes go through the engine's WorldEditor (which owns undo and the file formats); the
controller turns gestures and actions into its calls, tells the session the world changed,
and decides what a served session (``intercept serve``) may do with files.
"""

from __future__ import annotations

from collections.abc import Hashable
from pathlib import Path

from game.engine.controllers.actions import EDIT
from game.engine.controllers.base import Controller, Host, ModeScene, Prompt, Row
from game.engine.editor import BRUSHES, DENSITY_STEP, WorldEditor, line_cells, parse_size
from game.engine.session import OutsideRoot, Session
from planners.errors import InterceptError
from planners.maps.grid import Cell
from planners.maps.scenario import CodeNotAllowed

SAVE_FORMATS = ".txt .txt.gz .map .png, or .toml for a scenario"
YES = ("y", "yes")


class Gesture:
    """One press, drag and release on the grid: paint or erase walls with the brush along a
    line between successive points (so a fast drag leaves no gaps), or carry the robot or
    the target. One gesture is one undo step."""

    def __init__(self, editor: WorldEditor, cell: Cell, brush: int, erase: bool | None) -> None:
        """``erase`` True: erase; False: paint, or carry the robot or the target pressed on;
        None: the same, but a press on a wall erases."""
        self.editor = editor
        self.brush = brush
        self.last = cell
        if erase is not True and cell in (editor.robot, editor.target):
            self.kind = "robot" if cell == editor.robot else "target"
        else:
            wall = bool(editor.blocked[cell])
            self.kind = "erase" if (wall if erase is None else erase) else "paint"
            editor.begin_stroke()

    @property
    def carrying(self) -> str | None:
        """"robot" or "target" while one is being dragged."""
        return self.kind if self.kind in ("robot", "target") else None

    def paint(self, a: Cell, b: Cell) -> bool:
        if self.carrying is not None:
            return False
        cells = {c for centre in line_cells(a, b)
                 for c in self.editor.brush_cells(centre, self.brush)}
        return self.editor.paint(cells, obstacle=self.kind == "paint") > 0

    def drag_to(self, cell: Cell) -> bool:
        previous, self.last = self.last, cell
        return self.paint(previous, cell)

    def release(self) -> bool:
        """The button went up; True when the world changed (a start was put down)."""
        if self.carrying is None:
            self.editor.end_stroke()
            return False
        return self.editor.place(self.carrying, self.last)


class EditController(Controller):
    mode = EDIT
    name = "Edit"

    def __init__(self, session: Session, host: Host) -> None:
        super().__init__(session, host)
        self.brush = 0
        self.density = 0.2
        self.generated = 0  # each generation a new seed, the same ones every session
        self.gesture: Gesture | None = None
        self.cursor: Cell = session.editor.robot  # the keyboard's cell (the terminal's)
        self._obstacles = (-1, 0)

    @property
    def editor(self) -> WorldEditor:
        return self.session.editor

    @property
    def serving(self) -> bool:
        """Served to a browser: files only inside the root, overwrites confirmed, no code."""
        return self.session.root is not None

    @property
    def brush_size(self) -> int:
        return BRUSHES[self.brush]

    def obstacles(self) -> int:
        """Obstacle count, counted once per world version (a big map takes a while)."""
        if self._obstacles[0] != self.session.world_version:
            self._obstacles = (self.session.world_version, int(self.editor.blocked.sum()))
        return self._obstacles[1]

    def edited(self, message: str | None = None) -> None:
        self.session.world_edited()
        if not self.editor.in_bounds(self.cursor):
            self.cursor = self.editor.robot
        if message:
            self.host.notify(message)

    def activate(self) -> None:
        self.cursor = self.editor.robot

    # -- the mouse (or a finger): one gesture -------------------------------------------------

    def press(self, cell: Cell, erase: bool | None = None) -> None:
        """A button went down on ``cell`` (``erase``: see :class:`Gesture`)."""
        if not self.editor.in_bounds(cell):
            return
        self.cursor = cell
        self.gesture = Gesture(self.editor, cell, self.brush_size, erase)
        if self.gesture.paint(cell, cell):
            self.edited()
        self.changed()

    def drag(self, cell: Cell) -> None:
        if self.gesture is None or not self.editor.in_bounds(cell):
            return
        self.cursor = cell
        if self.gesture.drag_to(cell):
            self.edited()
        self.changed()

    def release(self) -> None:
        gesture, self.gesture = self.gesture, None
        if gesture is None:
            return
        if gesture.release():
            self.edited()
        elif gesture.carrying and gesture.last is not None:
            refusal = self.editor.refusal(gesture.carrying, gesture.last)
            if refusal is not None:  # put down where it cannot stand: it stays, and says why
                self.host.notify(refusal, error=True)
        self.changed()

    def move_cursor(self, direction: Cell) -> None:
        cell = (self.cursor[0] + direction[0], self.cursor[1] + direction[1])
        if self.editor.in_bounds(cell):
            self.cursor = cell
            self.changed()

    # -- actions ------------------------------------------------------------------------------

    def do_toggle_wall(self, cell: Cell | None = None) -> None:
        cell = self.cursor if cell is None else cell
        if self.editor.paint([cell], obstacle=not self.editor.blocked[cell]):
            self.edited()

    def do_place_robot(self, cell: Cell | None = None) -> None:
        self._place("robot", self.cursor if cell is None else cell)

    def do_place_target(self, cell: Cell | None = None) -> None:
        self._place("target", self.cursor if cell is None else cell)

    def _place(self, who: str, cell: Cell) -> None:
        refusal = self.editor.refusal(who, cell)
        if refusal is not None:
            self.host.notify(refusal, error=True)
        elif self.editor.place(who, cell):
            self.edited()

    def do_undo(self) -> None:
        if self.editor.undo():
            self.edited("undone")

    def do_redo(self) -> None:
        if self.editor.redo():
            self.edited("redone")

    def do_bigger_brush(self) -> None:
        self.brush = min(self.brush + 1, len(BRUSHES) - 1)

    def do_smaller_brush(self) -> None:
        self.brush = max(self.brush - 1, 0)

    def do_denser(self) -> None:
        self._density(DENSITY_STEP)

    def do_sparser(self) -> None:
        self._density(-DENSITY_STEP)

    def _density(self, step: float) -> None:
        self.density = min(1.0, max(0.0, round(self.density + step, 2)))
        self.host.notify(f"random density {self.density:.2f}")

    def do_clear(self) -> None:
        self.editor.clear()
        self.edited("cleared")

    def do_random(self) -> None:
        self._generate("random")

    def do_maze(self) -> None:
        self._generate("maze")

    def do_rooms(self) -> None:
        self._generate("rooms")

    def _generate(self, kind: str) -> None:
        """A generated map, with a new seed each time so repeated presses differ."""
        self.generated += 1
        seed = self.session.scenario.seed + self.generated
        try:
            self.editor.generate(kind, seed=seed, density=self.density)
        except InterceptError as error:
            self.host.notify(str(error), error=True)
            return
        detail = f"density {self.density:.2f}, " if kind == "random" else ""
        self.edited(f"{kind}: {detail}seed {seed}")

    def do_resize(self) -> None:
        width, height = self.editor.shape
        self.host.ask(Prompt("Resize to WIDTHxHEIGHT", f"{width}x{height}", self.resize))

    def resize(self, text: str) -> None:
        try:
            width, height = parse_size(text)
            self.editor.resize(width, height)
        except InterceptError as error:
            self.host.notify(f"cannot resize to {text!r}: {error}", error=True)
            return
        self.cursor = self.editor.robot
        self.edited(f"resized to {width}x{height}")
        self.changed()

    # -- files --------------------------------------------------------------------------------

    def default_path(self) -> str:
        recent = self.editor.recent[0] if self.editor.recent else self.editor.map_path
        return str(recent) if recent is not None else "map.txt"

    def do_save(self) -> None:
        self.host.ask(Prompt(f"Save as ({SAVE_FORMATS})", self.default_path(), self.save,
                             [str(p) for p in self.editor.recent]))

    def save(self, path: str, overwrite: bool = False) -> None:
        path = path.strip()
        try:
            target = self.session.inside_root(path)
        except InterceptError as error:
            self.host.notify(f"not saved: {error}", error=True)
            return
        if self.serving and target.exists() and not overwrite:
            self.host.ask(Prompt(f"{path} exists. Overwrite it? (type yes)", "",
                                 lambda answer: self._overwrite_if_yes(path, answer),
                                 yes_no=True))
            return
        try:
            self.session.save(path)
        except (InterceptError, OSError) as error:
            self.host.notify(f"not saved: {self.error_text(error, path)}", error=True)
            return
        self.host.notify(f"saved {path}")
        self.changed()

    def _overwrite_if_yes(self, path: str, answer: str) -> None:
        if answer.strip().lower() in YES:
            self.save(path, overwrite=True)
        else:
            self.host.notify(f"not saved: {path} kept")

    def do_load(self) -> None:
        self.host.ask(Prompt("Load map or scenario", self.default_path(), self.load,
                             [str(p) for p in self.editor.recent]))

    def load(self, path: str, allow_code: bool = False) -> None:
        """Load a map or a scenario; the current world stays on error, and a scenario whose
        planner cannot be built keeps the current planner and target."""
        path = path.strip()
        before = self.session.scenario
        trouble: list[str] = []
        try:
            self.session.load(path, allow_code=allow_code)
            self.session.planner()
            self.session.policy()
        except CodeNotAllowed as refused:  # ask, naming the file; nothing has run
            self._ask_to_run(path, refused)
            return
        except (InterceptError, OSError) as error:
            message = self.error_text(error, path)
            if self.session.scenario.world is before.world:  # nothing came: the world stays
                self.host.notify(f"not loaded: {message}", error=True)
                return
            self.session.choose(before.planner, before.planner_params,
                                before.target_policy, before.policy_params)
            trouble.append(f"{message}; keeping the current planner and target")
        self.cursor = self.editor.robot
        self.session.world_edited()
        self.host.notify("; ".join((f"loaded {path}", *self.editor.world().notices, *trouble)),
                         error=bool(trouble))
        self.changed()

    def _ask_to_run(self, path: str, refused: CodeNotAllowed) -> None:
        """A scenario that names planner code: ask the user (never a browser's visitor)."""
        name = Path(path).name
        if self.serving:
            self.host.notify(f"not loaded: {name} names planner code ({refused.code.name}), "
                             "which is not run here", error=True)
            return
        self.host.ask(Prompt(f"{name} runs the Python file {refused.code}. Run it? Only if "
                             "you trust it (type yes)", "",
                             lambda answer: self._run_code_if_yes(path, answer), yes_no=True))

    def _run_code_if_yes(self, path: str, answer: str) -> None:
        if answer.strip().lower() in YES:
            self.load(path, allow_code=True)
        else:
            self.host.notify(f"not loaded: {Path(path).name} names planner code")

    def error_text(self, error: Exception, path: str) -> str:
        """The error for the user; when served, without anything read from the file (a
        message may quote the line it could not read)."""
        if not self.serving or isinstance(error, OutsideRoot):
            return str(error)
        return f"{Path(path).name}: not a map or scenario this app can use"

    # -- what is drawn ------------------------------------------------------------------------

    def brush_at(self, cell: Cell) -> tuple[Cell, Cell] | None:
        """The lowest and highest cell a press at ``cell`` would change, for an outline."""
        cells = self.editor.brush_cells(cell, self.brush_size)
        if not cells:
            return None
        xs, ys = [c[0] for c in cells], [c[1] for c in cells]
        return (min(xs), min(ys)), (max(xs), max(ys))

    @property
    def version(self) -> Hashable:
        return (self.session.world_version, self._changes)

    def scene(self) -> ModeScene:
        world = self.session.world()
        robot, target = world.robot, world.target
        gesture = self.gesture
        if gesture is not None and gesture.carrying and world.grid.is_free(gesture.last):
            robot, target = ((gesture.last, target) if gesture.carrying == "robot"
                             else (robot, gesture.last))
        return ModeScene(world.grid, robot, target, version=self.version, cursor=self.cursor)

    def panel(self) -> list[Row]:
        editor = self.editor
        width, height = editor.shape
        size = self.brush_size
        return [
            ("Editing " + (editor.file.name if editor.file is not None else self.session.map_name)
             + (" (unsaved)" if editor.dirty else ""), "title"),
            (f"Size {width} x {height}, {self.obstacles()} obstacles", "text"),
            (f"Robot {editor.robot}   Target {editor.target}", "text"),
            (f"Brush {size} x {size}   Random density {self.density:.2f}", "text"),
            *[(f"  recent: {p.name}", "dim") for p in editor.recent[:3]],
        ]
