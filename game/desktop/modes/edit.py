"""Edit on the desktop: the keys and mouse gestures of the engine's EditController (left drag
draws, or carries the robot or the target; right drag erases; the arrows move the keyboard's
cursor, which Space, R and G act on as the terminal's Space, r and t do)."""

from __future__ import annotations

import pygame

from game.desktop.keys import ARROW_KEYS, Binding, direction_of
from game.desktop.modes.base import ControlledMode
from game.engine.controllers.edit import EditController
from planners.maps.grid import Cell


class EditMode(ControlledMode):
    controller_class = EditController
    hint = ("Left drag draw  Right drag erase  drag robot/target to move  [ ] brush  "
            "arrows cursor  Space wall  R G robot/target  N M O generate  Ctrl+Z undo")
    bindings = (
        Binding((pygame.K_z,), "redo", "Ctrl+Shift+Z", ctrl=True, shift=True),
        Binding((pygame.K_z,), "undo", "Ctrl+Z", ctrl=True),
        Binding((pygame.K_y,), "redo", "Ctrl+Y", ctrl=True),
        Binding((pygame.K_s,), "save", "Ctrl+S", ctrl=True),
        Binding((pygame.K_o,), "load", "Ctrl+O", ctrl=True),
        Binding((pygame.K_r,), "resize", "Ctrl+R", ctrl=True),
        Binding((pygame.K_RIGHTBRACKET,), "bigger_brush", "]"),
        Binding((pygame.K_LEFTBRACKET,), "smaller_brush", "["),
        Binding((pygame.K_c,), "clear", "C"),
        Binding((pygame.K_n,), "random", "N"),
        Binding((pygame.K_PERIOD,), "denser", "."),
        Binding((pygame.K_COMMA,), "sparser", ","),
        Binding((pygame.K_m,), "maze", "M"),
        Binding((pygame.K_o,), "rooms", "O"),
        Binding((pygame.K_SPACE,), "toggle_wall", "Space"),
        Binding((pygame.K_r,), "place_robot", "R"),
        # T is the theme everywhere: G (goal) puts the target down
        Binding((pygame.K_g,), "place_target", "G"),
    )
    extra_help = (
        ("Left drag", "draw obstacles (on the robot or target: move it)"),
        ("Right drag", "erase obstacles"),
        ("Arrows", "move the cursor (the framed cell; a click puts it there too)"),
    )

    @property
    def controller_(self) -> EditController:
        assert isinstance(self.controller, EditController)
        return self.controller

    def handle(self, event: pygame.event.Event) -> bool:
        direction = direction_of(event, ARROW_KEYS)
        if direction is None:
            return super().handle(event)
        self.controller_.move_cursor(direction)
        view, cell = self.ui.view, self.controller_.cursor
        if not view.screen.contains(*view.cell_centre(cell)):  # moved off the screen: follow it
            view.centre_on(cell)
        return True

    def handle_mouse(self, event: pygame.event.Event) -> bool:
        edit = self.controller_
        if event.type == pygame.MOUSEBUTTONDOWN and event.button in (1, 3):
            cell = self.ui.view.cell_at(*event.pos)
            if cell is None:
                return False
            edit.press(cell, erase=event.button == 3)  # the left button always draws
            return True
        if event.type == pygame.MOUSEMOTION and edit.gesture is not None:
            cell = self.ui.view.cell_at(*event.pos)
            if cell is not None:
                edit.drag(cell)
            return True
        if event.type == pygame.MOUSEBUTTONUP and edit.gesture is not None:
            edit.release()
            return True
        return False

    def brush_at(self, cell: Cell) -> tuple[Cell, Cell] | None:
        return self.controller_.brush_at(cell)
