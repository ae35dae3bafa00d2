"""The window as a whole: the main loop, quitting, help, exports, and the play command."""

import argparse
import threading

import numpy as np
import pygame

from game.desktop import palette as desktop_palette
from game.engine.layers import Layer
from game.engine.palette import palette
from intercept import cli
from intercept import play as command
from tests.desktop.helpers import key, type_text
from tests.gif_frames import read_frames


def test_the_main_loop_runs_a_given_number_of_frames(make_app):
    app = make_app()
    assert app.run(frames=5) == 0
    assert app.clock.ticks == 5 and app.running


def test_closing_without_edits_quits(make_app):
    app = make_app()
    pygame.event.post(pygame.event.Event(pygame.QUIT))
    app.run(frames=10)
    assert not app.running and app.clock.ticks == 1


def test_closing_with_unsaved_edits_asks_first(make_app):
    app = make_app(mode=0)
    app.session.editor.clear()
    assert app.session.editor.dirty
    app.handle(pygame.event.Event(pygame.QUIT))
    assert app.running and app.confirming_quit
    app.frame(16)  # the question is drawn
    app.handle(key(pygame.K_n))
    assert app.running and not app.confirming_quit
    app.handle(key(pygame.K_q, pygame.KMOD_LCTRL))
    app.handle(key(pygame.K_y))
    assert not app.running


def test_help_lists_every_binding_and_any_key_closes_it(make_app):
    app = make_app()
    app.handle(key(pygame.K_h))
    assert app.showing_help
    app.frame(16)
    labels = {label for _, rows in app.help_sections() for label, _ in rows}
    for mode in app.modes:
        assert {b.label for b in mode.bindings} <= labels
    app.handle(key(pygame.K_x))
    assert not app.showing_help


def test_tab_and_function_keys_switch_modes(make_app):
    app = make_app(mode=1)
    app.handle(key(pygame.K_TAB))
    assert app.mode.name == "Evade"
    app.handle(key(pygame.K_F1))
    assert app.mode.name == "Edit"
    for name in ("Watch", "Evade", "Race", "Edit"):
        app.handle(key(pygame.K_TAB))
        app.frame(16)
        assert app.mode.name == name


def test_a_resized_window_is_laid_out_again(make_app):
    app = make_app()
    pygame.display.set_mode((1000, 700))
    app.handle(pygame.event.Event(pygame.VIDEORESIZE, size=(1000, 700), w=1000, h=700))
    assert app.view.screen.width == 1000 - 340 and app.status_rect.top == 700 - 26
    app.frame(16)


def test_zoom_and_pan_keys_move_the_view(make_app):
    app = make_app()
    zoom = app.view.zoom
    app.handle(key(pygame.K_EQUALS))
    assert app.view.zoom > zoom
    centre = app.view.centre
    app.handle(key(pygame.K_RIGHT, pygame.KMOD_LCTRL))
    assert app.view.centre[0] > centre[0]
    app.handle(pygame.event.Event(pygame.MOUSEWHEEL, x=0, y=-1))
    app.handle(key(pygame.K_HOME))
    assert app.view.zoom == app.view.fit_zoom()


def test_screenshot_and_gif_exports(make_app, tmp_path):
    app = make_app(mode=1)
    for _ in range(3):
        app.handle(key(pygame.K_n))
    png, gif = tmp_path / "shot.png", tmp_path / "run.gif"
    app.handle(key(pygame.K_F5))
    app.prompting.text = ""
    type_text(app, str(png))
    app.handle(key(pygame.K_RETURN))
    app.frame(16)
    assert pygame.image.load(str(png)).get_size() == (1280, 800)
    app.handle(key(pygame.K_F6))
    app.prompting.text = str(gif)
    app.handle(key(pygame.K_RETURN))
    _written(app)
    assert read_frames(gif).shape[0] == 4  # the start and three moves
    assert app.toast[0] == f"saved {gif} (4 frames)"


def _written(app) -> None:
    """Wait for the GIF being written in the background; the next frame reports it."""
    assert app.gif is not None
    app.gif.wait()
    app.frame(16)
    assert app.gif is None


def test_a_gif_is_written_in_the_background_while_the_window_plays_on(make_app, tmp_path,
                                                                      monkeypatch):
    from game.desktop import export

    gate, writing = threading.Event(), threading.Event()
    real_save = export.save_gif

    def held_save(images, path):  # a slow disk: the writer waits until the test lets it go
        writing.set()
        gate.wait(10)
        real_save(images, path)

    monkeypatch.setattr(export, "save_gif", held_save)
    app = make_app(mode=1)
    for _ in range(3):
        app.handle(key(pygame.K_n))
    gif = tmp_path / "run.gif"
    app.handle(key(pygame.K_F6))
    app.prompting.text = str(gif)
    app.handle(key(pygame.K_RETURN))  # returns at once: the writing goes on meanwhile
    assert writing.wait(10) and not gif.exists()
    app.handle(key(pygame.K_n))  # the window answers keys and draws frames meanwhile
    app.run(frames=3)
    assert app.mode.episode.moves == 4
    assert app.gif is not None and app.gif.progress() == "writing run.gif: move 3 of 3"
    app.handle(key(pygame.K_F6))  # one GIF at a time
    assert app.prompting is None and app.toast[0] == "wait: writing run.gif: move 3 of 3"
    gate.set()
    _written(app)
    assert read_frames(gif).shape[0] == 4  # the episode as it was when asked
    assert app.toast[0] == f"saved {gif} (4 frames)"


def test_a_gif_that_cannot_be_written_says_why(make_app, tmp_path):
    app = make_app(mode=1)
    app.handle(key(pygame.K_n))
    app.handle(key(pygame.K_F6))
    app.prompting.text = str(tmp_path / "no-such-folder" / "run.gif")
    app.handle(key(pygame.K_RETURN))
    _written(app)
    assert app.toast[1] and app.toast[0].startswith(f"cannot save {tmp_path / 'no-such-folder'}")


def _play_args(*argv: str) -> argparse.Namespace:
    return cli.parse_command("play", list(argv))


def test_no_display_says_so_in_one_line(monkeypatch, capsys):
    pygame.display.quit()
    monkeypatch.setenv("SDL_VIDEODRIVER", "no-such-driver")
    assert command.run(_play_args()) == 2
    message = capsys.readouterr().err.strip()
    assert "\n" not in message and "intercept tui" in message


def test_falling_back_to_an_offscreen_driver_counts_as_no_display(monkeypatch, capsys):
    pygame.display.quit()
    monkeypatch.setattr(pygame.display, "get_driver", lambda: "offscreen")
    assert command.run(_play_args()) == 2
    assert "no display found" in capsys.readouterr().err


def test_intercept_alone_opens_the_game_on_the_built_in_world(monkeypatch, tmp_path):
    seen = {}

    def fake_run(self, frames=None):
        seen["map"] = self.session.map_name
        seen["planner"] = self.session.planner_name
        seen["mode"] = self.mode.name
        return 0

    monkeypatch.setattr("game.desktop.app.App.run", fake_run)
    monkeypatch.setenv("INTERCEPT_SCORES", str(tmp_path / "scores.json"))
    assert cli.main([]) == 0
    assert seen == {"map": "built-in", "planner": "limited-astar", "mode": "Watch"}


def test_a_given_world_is_opened(monkeypatch, tmp_path):
    map_file = tmp_path / "tiny.txt"
    map_file.write_text("0 0 0\n0 1 0\n0 0 0\n")
    seen = {}
    monkeypatch.setattr("game.desktop.app.App.run",
                        lambda self, frames=None: seen.update(world=self.session.world()) or 0)
    args = _play_args("--map", str(map_file), "--robot", "0,0", "--target", "2,2",
                      "--scores", str(tmp_path / "s.json"))
    assert command.run(args) == 0
    assert seen["world"].grid.shape == (3, 3) and seen["world"].target == (2, 2)


def test_a_bad_world_fails_before_a_window_opens(capsys):
    pygame.display.quit()
    assert cli.main(["play", "--map", "missing.txt", "--robot", "0,0", "--target", "1,1"]) == 2
    assert "missing.txt: no such file" in capsys.readouterr().err
    assert not pygame.display.get_init()


def _count(surface_or_frame, colour) -> int:
    pixels = surface_or_frame if isinstance(surface_or_frame, np.ndarray) else \
        pygame.surfarray.array3d(surface_or_frame)
    return int(np.all(pixels[..., :3] == np.array(colour), axis=-1).sum())


def test_t_switches_map_legend_and_panel_to_the_dark_theme(make_app):
    light, dark = palette().themes["light"], palette().themes["dark"]
    app = make_app(mode=1)
    app.handle(key(pygame.K_n))
    try:
        app.frame(16)
        panel = app.screen.subsurface(app.panel_rect.as_tuple())
        assert _count(app.screen, light.layers[Layer.FREE]) > 0
        assert _count(panel, dark.layers[Layer.OPEN]) == 0
        app.handle(key(pygame.K_t))
        app.frame(16)
        assert _count(app.screen, light.layers[Layer.FREE]) == 0
        assert _count(app.screen, dark.layers[Layer.FREE]) > 0  # the map
        assert _count(panel, dark.layers[Layer.OPEN]) > 0  # the legend's swatch
        assert app.toast is not None and "dark theme" in app.toast[0]
    finally:
        desktop_palette.use_theme("light")


def test_shift_f6_gifs_show_each_moves_search(make_app, tmp_path):
    app = make_app(mode=1)
    for _ in range(2):
        app.handle(key(pygame.K_n))
    expanded = palette().themes["light"].layers[Layer.EXPANDED]
    for name, mod in (("trails.gif", 0), ("searches.gif", pygame.KMOD_LSHIFT)):
        app.handle(key(pygame.K_F6, mod))
        app.prompting.text = str(tmp_path / name)
        app.handle(key(pygame.K_RETURN))
        _written(app)
    trails = read_frames(tmp_path / "trails.gif")
    searches = read_frames(tmp_path / "searches.gif")
    assert len(trails) == len(searches) == 3
    assert _count(trails[1], expanded) == 0
    assert _count(searches[1], expanded) > 0  # move 1's search, drawn in the palette's blue


def test_a_robot_start_on_a_wall_is_a_notice_not_an_error(make_app):
    from planners.maps.grid import Grid
    from planners.maps.scenario import Scenario
    from planners.maps.world import World

    blocked = np.zeros((8, 8), dtype=bool)
    blocked[0, 0] = True
    app = make_app(Scenario(world=World(Grid(blocked), (0, 0), (7, 7))))
    assert app.toast is not None and "is on an obstacle" in app.toast[0]
    assert app.run(frames=3) == 0


def test_in_a_narrow_window_the_status_hint_stops_before_the_mode_and_zoom(make_app,
                                                                             monkeypatch):
    app = make_app(mode=0)  # Edit: the longest hint
    pygame.display.set_mode((700, 500))
    app.handle(pygame.event.Event(pygame.VIDEORESIZE, size=(700, 500), w=700, h=500))
    drawn: list[tuple[int, str]] = []
    real_draw = app.text.draw

    def recording_draw(surface, text, colour, x, y):
        if app.status_rect.top <= y < app.status_rect.top + app.status_rect.height:
            drawn.append((x, text))
        return real_draw(surface, text, colour, x, y)

    monkeypatch.setattr(app.text, "draw", recording_draw)
    app.frame(16)
    (hint_x, hint), (right_x, right) = sorted(drawn)
    assert hint.endswith("…") and "Edit" in right
    assert hint_x + app.text.width(hint) < right_x
