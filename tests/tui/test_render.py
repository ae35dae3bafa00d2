import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from game.engine.layers import Layer, layer_codes, layer_codes_window
from game.engine.overlay import SearchOverlay
from planners.maps.grid import Grid
from tui.render import HALF_BLOCK, TerminalScene, paint_colour, render_scene, view_frame
from tui.viewport import Viewport


@st.composite
def pictures(draw: st.DrawFn) -> tuple[Grid, SearchOverlay, tuple[int, int], tuple[int, int]]:
    width, height = draw(st.integers(2, 12)), draw(st.integers(2, 12))
    seed = draw(st.integers(0, 1000))
    rng = np.random.default_rng(seed)
    grid = Grid(rng.random((width, height)) < 0.3)
    xs, ys = rng.integers(width, size=20), rng.integers(height, size=20)
    cells = [(int(x), int(y)) for x, y in zip(xs, ys, strict=False)]
    overlay = SearchOverlay(open=set(cells[:6]), expanded=set(cells[6:12]), outer=set(cells[12:15]),
                            frontier=cells[15], path=tuple(cells[16:19]))
    return grid, overlay, cells[19], (0, 0)


@settings(max_examples=60, deadline=None)
@given(pictures(), st.integers(1, 4), st.data())
def test_window_equals_pooled_full_codes(picture, block, data) -> None:
    grid, overlay, robot, target = picture
    x0 = data.draw(st.integers(0, grid.width - 1))
    y0 = data.draw(st.integers(0, grid.height - 1))
    x1 = data.draw(st.integers(x0 + 1, grid.width))
    y1 = data.draw(st.integers(y0 + 1, grid.height))
    trail = [(0, y) for y in range(grid.height)]
    full = layer_codes(grid, robot, target, overlay, trail)[x0:x1, y0:y1]
    window = layer_codes_window(grid, robot, target, (x0, y0, x1, y1, block), overlay, trail)
    for bx in range(window.shape[0]):
        for by in range(window.shape[1]):
            part = full[bx * block:(bx + 1) * block, by * block:(by + 1) * block]
            assert window[bx, by] == part.max()


def test_upper_half_is_the_larger_y() -> None:
    blocked = np.zeros((2, 2), dtype=bool)
    blocked[0, 1] = True  # above the robot
    grid = Grid(blocked)
    [strip] = render_scene(TerminalScene(grid, (0, 0), (1, 0)), Viewport(cols=1, rows=1))
    [segment] = list(strip)
    assert segment.text == HALF_BLOCK
    assert segment.style.color.name == paint_colour("dark", Layer.OBSTACLE + 1)
    assert segment.style.bgcolor.name == paint_colour("dark", Layer.ROBOT + 1)


def test_outside_the_map_is_void_and_runs_share_segments() -> None:
    grid = Grid(np.zeros((4, 4), dtype=bool))
    view = Viewport(cols=8, rows=2, origin=(-2, 0))
    paints = view_frame(TerminalScene(grid, (3, 3), (0, 3)), view).paints
    assert (paints[:2] == 0).all() and (paints[6:] == 0).all()
    strips = render_scene(TerminalScene(grid, (3, 3), (0, 3)), view)
    assert len(strips) == 2 and all(s.cell_length == 8 for s in strips)
    assert len(list(strips[1])) == 3  # void, free map, void


def test_the_interceptors_prediction_and_interception_cell_are_drawn() -> None:
    grid = Grid(np.zeros((3, 2), dtype=bool))
    overlay = SearchOverlay()
    overlay.predicted = ((2, 0), (2, 1))
    overlay.interception = (1, 1)
    [strip] = render_scene(TerminalScene(grid, (0, 0), (2, 0), overlay), Viewport(cols=3, rows=1))
    colours = [(s.style.color.name, s.style.bgcolor.name) for s in strip for _ in s.text]
    assert colours[1][0] == paint_colour("dark", Layer.INTERCEPTION + 1)  # (1, 1): upper half
    assert colours[2] == (paint_colour("dark", Layer.PREDICTED + 1),
                          paint_colour("dark", Layer.TARGET + 1))  # (2, 1) over the target
