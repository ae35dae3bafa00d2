"""Pictures from the terminal app: PNG and GIF in the working directory, and Textual's SVG
screenshot there too even when ~/Downloads does not exist."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from textual.pilot import Pilot
from tui_helpers import messages, play

from game.engine.layers import Layer
from game.engine.palette import palette
from tests.gif_frames import read_frames, read_image
from tui.app import InterceptApp


def test_png_of_the_whole_map_lands_in_the_working_directory(app: InterceptApp,
                                                             tmp_path: Path) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("m", "p")
        [path] = list(tmp_path.glob("intercept-*.png"))
        assert f"Saved {path}" in messages(app)
        image = read_image(path)
        grid = app.episode.world.grid
        assert image.shape[1] / image.shape[0] == grid.width / grid.height
        dark = palette().theme(True)
        colours = {tuple(int(v) for v in rgb) for rgb in image.reshape(-1, 3)}
        assert dark.layers[Layer.ROBOT] in colours and dark.layers[Layer.EXPANDED] in colours
        assert dark.marks["cross"] in colours  # small map, big cells: the x is drawn
        await pilot.press("p")
        assert len(list(tmp_path.glob("intercept-*.png"))) == 2  # never overwritten

    play(app, script)


def test_gif_of_the_episode_has_a_frame_per_move(app: InterceptApp, tmp_path: Path) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("m", "m", "m", "P")
        await app.workers.wait_for_complete()
        await pilot.pause()
        [path] = list(tmp_path.glob("intercept-*.gif"))
        frames = read_frames(path)
        assert len(frames) == 4  # the start and three moves
        assert not np.array_equal(frames[0], frames[-1])
        assert any(m.startswith(f"Saved {path}") for m in messages(app))

    play(app, script)


def test_svg_screenshot_goes_to_the_working_directory_without_downloads(
        app: InterceptApp, tmp_path: Path, monkeypatch) -> None:
    home = tmp_path / "home"
    home.mkdir()
    monkeypatch.setenv("HOME", str(home))  # no ~/Downloads here
    monkeypatch.setenv("XDG_DOWNLOAD_DIR", str(home / "Downloads"))

    async def script(pilot: Pilot) -> None:
        app.deliver_screenshot()
        await pilot.pause(0.3)
        assert list(tmp_path.glob("*.svg"))
        assert not any(error for _text, error in app.messages)

    play(app, script)


def test_in_a_browser_the_picture_is_also_downloaded(app: InterceptApp, tmp_path: Path,
                                                     monkeypatch) -> None:
    sent: list[Path] = []
    monkeypatch.setattr(InterceptApp, "is_web", property(lambda self: True))
    monkeypatch.setattr(InterceptApp, "deliver_binary",
                        lambda self, path, **options: sent.append(path))

    async def script(pilot: Pilot) -> None:
        await pilot.press("p")
        assert sent == list(tmp_path.glob("intercept-*.png"))

    play(app, script)


def test_gif_with_searches_shows_the_search_of_each_move(app: InterceptApp,
                                                         tmp_path: Path) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("m", "m", "G")
        await app.workers.wait_for_complete()
        await pilot.pause()
        [path] = list(tmp_path.glob("intercept-*.gif"))
        frames = read_frames(path)
        assert len(frames) == 3
        expanded = palette().theme(True).layers[Layer.EXPANDED]
        def has(frame, rgb) -> bool:
            return bool((frame.reshape(-1, 3) == rgb).all(axis=1).any())
        assert not has(frames[0], expanded)  # the start: no search yet
        assert has(frames[1], expanded) and has(frames[2], expanded)
        assert any("Saved" in m and str(path) in m for m in messages(app))

    play(app, script)
