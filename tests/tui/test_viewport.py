from tui.viewport import Viewport


def test_cell_at_draws_y_up_with_two_cells_per_character() -> None:
    view = Viewport(cols=10, rows=5, origin=(100, 200))
    assert view.cell_at(0, 4, upper=False) == (100, 200)  # bottom-left pixel
    assert view.cell_at(0, 4, upper=True) == (100, 201)
    assert view.cell_at(3, 0, upper=True) == (103, 209)  # top row holds the largest y


def test_zoomed_out_pixels_cover_blocks_and_origin_snaps_to_them() -> None:
    view = Viewport(cols=10, rows=5)
    view.set_zoom(4, keep=(50, 50))
    assert view.span == (40, 40)
    assert view.origin[0] % 4 == 0 and view.origin[1] % 4 == 0
    assert view.cell_at(1, 4, upper=False) == (view.origin[0] + 4, view.origin[1])


def test_follow_recentres_only_near_the_edge() -> None:
    view = Viewport(cols=20, rows=10)
    view.centre_on((50, 50))
    assert not view.follow((52, 48))
    assert view.follow((69, 50))
    assert view.centre() == (69, 50)


def test_fit_zoom_shows_the_whole_map() -> None:
    view = Viewport(cols=200, rows=60)
    zoom = view.fit_zoom(5000, 5000)
    assert 200 * zoom >= 5000 and 120 * zoom >= 5000
    assert 120 * (zoom // 2) < 5000
