"""Edit mode driven by synthetic mouse and key events."""

import numpy as np
import pygame

from game.desktop import palette
from game.desktop.modes.edit import EditMode
from game.engine.editor import line_cells
from tests.desktop.helpers import key, mouse, type_text

CTRL = pygame.KMOD_LCTRL


def _edit(make_app):
    app = make_app(mode=0)
    assert isinstance(app.mode, EditMode)
    return app, app.session.editor


def _free_cell(editor, avoid=()):
    xs, ys = np.nonzero(~editor.blocked)
    return next((int(x), int(y)) for x, y in zip(xs, ys, strict=False)
                if (x, y) not in (editor.robot, editor.target, *avoid))


def test_dragging_draws_a_gapless_stroke_and_one_undo_reverts_it(make_app):
    app, editor = _edit(make_app)
    editor.clear()
    view = app.view
    start, end = view.cell_centre((10, 20)), view.cell_centre((20, 20))
    app.handle(mouse(pygame.MOUSEBUTTONDOWN, start))
    app.handle(mouse(pygame.MOUSEMOTION, end))
    app.handle(mouse(pygame.MOUSEBUTTONUP, end))
    assert all(editor.blocked[x, 20] for x in range(10, 21))
    app.handle(key(pygame.K_z, CTRL))
    assert not editor.blocked.any()
    app.handle(key(pygame.K_y, CTRL))
    assert editor.blocked[15, 20]


def test_right_drag_erases_with_the_chosen_brush(make_app):
    app, editor = _edit(make_app)
    editor.generate("random", density=1.0)
    app.handle(key(pygame.K_RIGHTBRACKET))
    app.handle(key(pygame.K_RIGHTBRACKET))  # brush 3
    pos = app.view.cell_centre((20, 12))
    app.handle(mouse(pygame.MOUSEBUTTONDOWN, pos, button=3))
    app.handle(mouse(pygame.MOUSEBUTTONUP, pos, button=3))
    assert not editor.blocked[19:22, 11:14].any()
    assert editor.blocked[18, 12] and editor.blocked[22, 12]


def test_robot_and_target_are_dragged_to_free_cells(make_app):
    app, editor = _edit(make_app)
    editor.clear()
    app.handle(mouse(pygame.MOUSEBUTTONDOWN, app.view.cell_centre(editor.robot)))
    app.handle(mouse(pygame.MOUSEMOTION, app.view.cell_centre((30, 5))))
    app.handle(mouse(pygame.MOUSEBUTTONUP, app.view.cell_centre((30, 5))))
    assert editor.robot == (30, 5)
    assert not editor.blocked.any()  # moving the robot paints nothing


def test_a_start_dropped_on_a_wall_stays_and_the_window_says_why(make_app):
    app, editor = _edit(make_app)
    editor.clear()
    editor.paint([(30, 5)])
    target = editor.target
    app.handle(mouse(pygame.MOUSEBUTTONDOWN, app.view.cell_centre(target)))
    app.handle(mouse(pygame.MOUSEMOTION, app.view.cell_centre((30, 5))))
    app.handle(mouse(pygame.MOUSEBUTTONUP, app.view.cell_centre((30, 5))))
    assert editor.target == target
    assert app.toast is not None and app.toast[1]  # shown as an error
    assert app.toast[0] == (f"the target cannot stand on an obstacle: (30, 5) is a wall "
                            f"(it stays at {target})")
    app.handle(mouse(pygame.MOUSEBUTTONDOWN, app.view.cell_centre(editor.robot)))
    app.handle(mouse(pygame.MOUSEMOTION, app.view.cell_centre(target)))
    app.handle(mouse(pygame.MOUSEBUTTONUP, app.view.cell_centre(target)))
    assert app.toast[0] == f"{target} is the target's cell: the robot stays at {editor.robot}"


def test_generators_and_density(make_app):
    app, editor = _edit(make_app)
    for _ in range(4):
        app.handle(key(pygame.K_PERIOD))  # density 0.4
    app.handle(key(pygame.K_n))
    assert abs(editor.blocked.mean() - 0.4) < 0.1
    app.handle(key(pygame.K_m))
    maze = editor.blocked.copy()
    app.handle(key(pygame.K_o))
    assert not np.array_equal(maze, editor.blocked)
    app.handle(key(pygame.K_c))
    assert not editor.blocked.any()


def test_resize_through_the_prompt(make_app):
    app, editor = _edit(make_app)
    app.handle(key(pygame.K_r, CTRL))
    assert app.prompting is not None
    app.prompting.text = ""
    type_text(app, "30x20")
    app.handle(key(pygame.K_RETURN))
    assert editor.shape == (30, 20)
    app.frame(16)  # the view follows the drawn world's size
    assert app.view.map_size == (30, 20)


def test_save_and_load_a_scenario_and_pick_it_from_recent_files(make_app, tmp_path):
    app, editor = _edit(make_app)
    path = tmp_path / "mine.toml"
    app.handle(key(pygame.K_s, CTRL))
    app.prompting.text = ""
    type_text(app, str(path))
    app.handle(key(pygame.K_RETURN))
    assert path.exists() and not editor.dirty
    assert app.mode.panel()[0] == ("Editing mine.toml", "title")  # not "built-in" any more
    saved = editor.blocked.copy()
    editor.clear()
    app.handle(key(pygame.K_o, CTRL))
    app.handle(key(pygame.K_DOWN))  # the first recent file
    app.handle(key(pygame.K_RETURN))
    assert np.array_equal(editor.blocked, saved)
    assert app.mode.panel()[0] == ("Editing mine.toml", "title")
    map_file = tmp_path / "other.txt"
    app.session.save(str(map_file))
    editor.clear()
    assert app.mode.panel()[0] == ("Editing other.txt (unsaved)", "title")


def test_a_malformed_map_keeps_the_world_and_shows_the_error(make_app, tmp_path):
    app, editor = _edit(make_app)
    bad = tmp_path / "bad.txt"
    bad.write_text("0 1 0\n0 7\n")
    before = editor.blocked.copy()
    app.handle(key(pygame.K_o, CTRL))
    type_text(app, str(bad))
    app.handle(key(pygame.K_RETURN))
    assert np.array_equal(editor.blocked, before)
    assert app.toast is not None and app.toast[1] and "bad.txt" in app.toast[0]
    app.frame(16)  # the error is drawn in the status bar without trouble


def test_editing_restarts_the_episode_from_the_new_world(make_app):
    app = make_app(mode=1)
    app.handle(key(pygame.K_n))  # a whole move in Watch
    assert app.mode.episode.moves == 1
    app.handle(key(pygame.K_F1))
    editor = app.session.editor
    cell = _free_cell(editor)
    app.handle(mouse(pygame.MOUSEBUTTONDOWN, app.view.cell_centre(cell)))
    app.handle(mouse(pygame.MOUSEBUTTONUP, app.view.cell_centre(cell)))
    app.handle(key(pygame.K_F2))
    assert app.mode.episode.moves == 0
    assert app.mode.episode.world.grid.blocked[cell]


def test_the_brush_under_the_mouse_is_outlined(make_app):
    app, editor = _edit(make_app)
    app.handle(key(pygame.K_RIGHTBRACKET))
    app.handle(key(pygame.K_RIGHTBRACKET))  # brush 3
    assert app.mode.brush_at((10, 10)) == ((9, 9), (11, 11))
    app.handle(mouse(pygame.MOUSEMOTION, app.view.cell_centre((10, 10))))
    app.frame(16)
    left, top = app.view.to_screen(9, 12)
    assert tuple(app.screen.get_at((round(left) + 5, round(top))))[:3] == palette.ACCENT


def test_arrows_space_r_and_g_toggle_a_wall_and_place_the_starts_at_the_cursor(make_app):
    app, editor = _edit(make_app)
    editor.clear()
    robot, target = editor.robot, editor.target
    assert app.mode.cursor == robot  # the cursor opens on the robot, as in the terminal
    for code in (pygame.K_RIGHT, pygame.K_RIGHT, pygame.K_UP, pygame.K_LEFT, pygame.K_UP,
                 pygame.K_DOWN, pygame.K_DOWN, pygame.K_DOWN, pygame.K_RIGHT):
        app.handle(key(code))
    cell = (robot[0] + 2, robot[1] - 1)
    assert app.mode.cursor == cell
    app.handle(key(pygame.K_SPACE))
    assert editor.blocked[cell] and int(editor.blocked.sum()) == 1
    app.handle(key(pygame.K_SPACE))  # again: the wall goes
    assert not editor.blocked.any()
    app.handle(key(pygame.K_SPACE))
    app.handle(key(pygame.K_z, CTRL))  # one key, one undo
    assert not editor.blocked.any()
    app.handle(key(pygame.K_r))
    assert editor.robot == cell and editor.target == target
    app.handle(key(pygame.K_LEFT))
    app.handle(key(pygame.K_g))
    assert editor.target == (cell[0] - 1, cell[1]) and editor.robot == cell
    app.handle(key(pygame.K_r))  # onto the target's cell: the robot stays and says why
    assert editor.robot == cell and app.toast is not None and app.toast[1]
    assert app.toast[0] == f"{editor.target} is the target's cell: the robot stays at {cell}"


def test_the_cursor_is_framed_on_its_cell_and_stays_on_screen(make_app):
    app, editor = _edit(make_app)
    editor.clear()
    app.handle(key(pygame.K_RIGHT))
    cell = app.mode.cursor
    app.frame(16)
    left, top = app.view.to_screen(cell[0], cell[1] + 1)
    middle = round(app.view.zoom / 2)
    assert tuple(app.screen.get_at((round(left) + middle, round(top))))[:3] == palette.CURSOR
    assert tuple(app.screen.get_at((round(left), round(top) + middle)))[:3] == palette.CURSOR
    inside = app.view.cell_centre(cell)
    assert tuple(app.screen.get_at(inside))[:3] != palette.CURSOR  # a frame, not a fill
    for _ in range(4):
        app.handle(key(pygame.K_EQUALS))  # zoomed in until the map's right edge is off screen
    for _ in range(editor.shape[0]):
        app.handle(key(pygame.K_RIGHT))
    assert app.mode.cursor == (editor.shape[0] - 1, cell[1])
    assert app.view.screen.contains(*app.view.cell_centre(app.mode.cursor))


def test_line_cells_has_no_gaps():
    cells = line_cells((0, 0), (5, 2))
    assert cells[0] == (0, 0) and cells[-1] == (5, 2)
    assert all(max(abs(a[0] - b[0]), abs(a[1] - b[1])) == 1 for a, b in zip(cells, cells[1:], strict=False))


def test_loading_a_scenario_takes_its_planner_too(make_app, tmp_path):
    app, editor = _edit(make_app)
    path = tmp_path / "rtaa.toml"
    path.write_text(
        '[map]\ninline = """\n....\n....\n"""\n[robot]\nstart = [0, 0]\n'
        '[target]\nstart = [3, 1]\n[planner]\nname = "rtaa"\nn = 20\n'
    )
    app.mode.load(str(path))
    assert app.session.planner_name == "rtaa" and app.session.planner_params == {"n": 20}
    app.handle(key(pygame.K_F2))
    assert app.mode.episode.planner.name == "rtaa" and app.mode.episode.world.grid.shape == (4, 2)


def test_a_resize_too_big_to_draw_is_refused_with_the_reason(make_app):
    """Defect 3: 60000 x 60000 raised MemoryError inside the drawing code."""
    app, editor = _edit(make_app)
    shape = editor.shape
    app.handle(key(pygame.K_r, CTRL))
    app.prompting.text = ""
    type_text(app, "60000x60000")
    app.handle(key(pygame.K_RETURN))
    assert editor.shape == shape
    assert app.toast is not None and app.toast[1]
    assert "at most 25,000,000" in app.toast[0] and "largest course map" in app.toast[0]
    app.frame(16)
