"""Snapshots of the whole desktop window (map, panel, status bar) in Watch on the built-in
world, at the start, in the middle of the first search and once caught, compared pixel by
pixel with the PNGs in tests/desktop/snapshots/test_window_snapshots/.

The window is the default 1280 x 800 on SDL's dummy driver, text in the shipped DejaVu Sans,
planning timed by a clock that stands still (the panel's "0.00 ms"), the light theme. A pixel
may differ by at most ``TOLERANCE`` in a channel (FreeType's anti-aliasing may round a little
differently elsewhere); a changed colour, layout or text fails, the message saying how many
pixels differ and where. After a change meant to be seen, look at the PNGs and regenerate with
``SDL_VIDEODRIVER=dummy python -m pytest tests/desktop/test_window_snapshots.py
--snapshot-update`` (syrupy's flag, as the terminal's snapshots).
"""

from __future__ import annotations

from collections.abc import Iterator
from io import BytesIO
from pathlib import Path
from typing import Any

import numpy as np
import pygame
import pytest
from syrupy.extensions.image import PNGImageSnapshotExtension

from game.desktop import palette
from game.engine.episode import PlanningTimer
from game.engine.layers import Layer
from tests.desktop.helpers import key

SNAPSHOTS = Path(__file__).resolve().parent / "snapshots"
TOLERANCE = 8  # per channel, out of 255
FROZEN = PlanningTimer(wall=lambda: 0.0, thread=lambda: 0.0)
MID_SEARCH_EVENTS = 740  # the first search's OPEN and EXPANDED cells, before its path
MAX_MOVES = 1000


def _pixels(png: bytes) -> np.ndarray:
    return pygame.surfarray.array3d(pygame.image.load(BytesIO(png), "snapshot.png")).astype(int)


def differences(png: bytes, stored: bytes) -> str:
    """"" when the pictures match within the tolerance, else what differs."""
    new, old = _pixels(png), _pixels(stored)
    if new.shape != old.shape:
        return f"the window is {new.shape[:2]}, the snapshot {old.shape[:2]}"
    off = np.abs(new - old).max(axis=2) > TOLERANCE
    if not off.any():
        return ""
    xs, ys = np.nonzero(off)
    return (f"{int(off.sum())} pixels differ by more than {TOLERANCE}, in x {xs.min()}-{xs.max()}"
            f", y {ys.min()}-{ys.max()}")


class WindowPNG(PNGImageSnapshotExtension):
    """A window's PNG, stored under tests/desktop/snapshots/ and compared by its pixels."""

    @classmethod
    def dirname(cls, *, test_location: Any) -> str:
        return str(SNAPSHOTS / test_location.basename)  # syrupy relates it to its test file

    def serialize(self, data: Any, **kwargs: Any) -> bytes:
        if isinstance(data, bytes):
            return data
        buffer = BytesIO()
        pygame.image.save(data, buffer, "window.png")
        return buffer.getvalue()

    def matches(self, *, serialized_data: Any, snapshot_data: Any) -> bool:
        return not differences(serialized_data, snapshot_data)

    def diff_lines(self, serialized_data: Any, snapshot_data: Any) -> Iterator[str]:
        yield differences(serialized_data, snapshot_data)


@pytest.fixture
def window(make_app) -> Iterator[Any]:
    """Watch on the built-in world, its planning timed by a clock that stands still."""
    palette.use_theme("light")
    app = make_app(mode=1, timer=FROZEN)
    yield app
    palette.use_theme("light")


@pytest.fixture
def window_snapshot(snapshot) -> Any:
    return snapshot.use_extension(WindowPNG)


def _mid_search(app) -> None:
    for _ in range(MID_SEARCH_EVENTS):
        app.handle(key(pygame.K_s))


def _caught(app) -> None:
    for _ in range(MAX_MOVES):
        if app.mode.playback.finished:
            return
        app.handle(key(pygame.K_m))
        app.frame(16)
    raise AssertionError("the robot never caught the target")


def _drawn(app) -> pygame.Surface:
    app.frame(16)
    return app.screen


def test_start(window, window_snapshot) -> None:
    assert window_snapshot == _drawn(window)


def test_mid_search(window, window_snapshot) -> None:
    _mid_search(window)
    assert window_snapshot == _drawn(window)


def test_caught(window, window_snapshot) -> None:
    _caught(window)
    assert window.mode.episode.ending.caught and window.mode.episode.moves == 110
    assert window_snapshot == _drawn(window)


def test_a_layers_colour_changed_a_little_fails_the_comparison(window, make_app,
                                                               monkeypatch) -> None:
    """What the snapshots catch: EXPANDED's blue a shade darker, 740 events into the search
    (while a window drawn again alike matches)."""
    _mid_search(window)
    shown = WindowPNG().serialize(_drawn(window))
    again = make_app(mode=1, timer=FROZEN)
    _mid_search(again)
    assert differences(WindowPNG().serialize(_drawn(again)), shown) == ""
    expanded = np.array(palette.LAYER_COLOURS[Layer.EXPANDED])
    darker = palette.LOOKUP.copy()
    darker[(darker == expanded).all(axis=1)] = np.maximum(expanded - 3 * TOLERANCE, 0)
    monkeypatch.setattr(palette, "LOOKUP", darker)
    found = differences(WindowPNG().serialize(_drawn(again)), shown)
    assert "pixels differ" in found
    assert int(found.split()[0]) > 291 * 100  # EXPANDED's 291 cells, most of their pixels
