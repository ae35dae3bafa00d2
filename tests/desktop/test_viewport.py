"""The viewport's arithmetic: y up, zoom about the mouse, windows a screenful at most."""

from game.desktop.viewport import FIT_MARGIN, MAX_ZOOM, Rect, Viewport


def test_fit_shows_the_whole_map_with_y_up():
    view = Viewport((10, 5), Rect(0, 0, 120, 120))  # 100 x 100 inside a margin of 10
    assert view.zoom == 10
    assert view.cell_at(15, 30) is None  # above the map (it is 50 px tall, centred)
    assert view.cell_at(11, 36) == (0, 4)  # top row on screen is the largest y
    assert view.cell_at(11, 84) == (0, 0)
    assert view.cell_at(5, 84) is None  # the margin left of the map
    assert view.cell_centre((0, 0)) == (15, 80)


def test_zoom_at_keeps_the_point_under_the_mouse():
    view = Viewport((100, 100), Rect(10, 20, 400, 300))
    before = view.to_world(123, 77)
    view.zoom_at(3.0, 123, 77)
    after = view.to_world(123, 77)
    assert abs(before[0] - after[0]) < 1e-9 and abs(before[1] - after[1]) < 1e-9
    view.zoom_at(1000.0, 0, 0)
    assert view.zoom == MAX_ZOOM


def test_pan_moves_the_map_with_the_mouse():
    view = Viewport((100, 100), Rect(0, 0, 200, 200))
    cell = view.cell_at(50, 50)
    view.pan(20, 20)
    assert view.cell_at(70, 70) == cell


def test_window_samples_a_big_map_at_most_once_per_pixel():
    view = Viewport((5000, 5000), Rect(0, 0, 1000, 800))
    x0, y0, x1, y1, step = view.window()
    assert (x0, y0, x1, y1) == (0, 0, 5000, 5000)
    assert step == 8  # 6.25 cells per pixel: the power of two just above
    rect = view.window_rect(view.window())
    assert abs(rect.height - (800 - 2 * FIT_MARGIN)) <= 2


def test_window_zoomed_in_covers_the_visible_cells_only():
    view = Viewport((5000, 5000), Rect(0, 0, 1000, 800))
    view.zoom = 20.0
    view.centre_on((2500, 2500))
    x0, y0, x1, y1, step = view.window()
    assert step == 1
    assert x1 - x0 <= 1000 / 20 + 2 and y1 - y0 <= 800 / 20 + 2
    assert x0 <= 2500 < x1 and y0 <= 2500 < y1
