"""Pictures of a world without any UI library: layer codes through the palette into RGB
arrays, for PNG and GIF files (the terminal app exports with these; no pygame needed).

A picture shows the whole map: a big map is pooled into blocks (as the views are zoomed out),
a small one is scaled up so each cell is several pixels, and then EXPANDED cells get the
paper's x as in the desktop view.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from pathlib import Path

import numpy as np

from game.engine.heat import heat_levels, tint_free
from game.engine.layers import Layer, layer_codes_window
from game.engine.palette import HEAT_LEVELS, SHADE_LEVELS, Theme
from game.engine.replay import Replay, replay_scenes
from game.engine.scene import Scene
from planners.maps.grid import Grid

SIDE = 640  # pixels of a picture's longer side, at most
MAX_CELL_PIXELS = 16
CROSS_PIXELS = 8  # from this many pixels per cell EXPANDED cells get an x
GIF_FRAMES = 200  # at most; long episodes skip moves between frames
GIF_FRAME_MS = 80
#: The first layer code of a free cell tinted by learned h (the layers' codes come first);
#: the terminal's paint table has its own layout (tui.render.HEAT_PAINT_BASE).
HEAT_CODE_BASE = len(Layer)
#: The first code of a zoomed-out block's shade, from free to a solid wall (the desktop view's).
SHADE_CODE_BASE = HEAT_CODE_BASE + HEAT_LEVELS


def colour_table(theme: Theme) -> np.ndarray:
    """Code -> RGB for every code a picture holds."""
    table = np.zeros((256, 3), dtype=np.uint8)
    for layer, rgb in theme.layers.items():
        table[layer] = rgb
    table[HEAT_CODE_BASE:HEAT_CODE_BASE + HEAT_LEVELS] = theme.heat(HEAT_LEVELS)
    table[SHADE_CODE_BASE:SHADE_CODE_BASE + SHADE_LEVELS] = theme.shades(SHADE_LEVELS)
    return table


def _layout(grid: Grid, side: int) -> tuple[int, int]:
    """(cells per block, pixels per block) so the whole map fits in ``side`` pixels."""
    step = 1
    while max(grid.width, grid.height) > side * step:
        step *= 2
    if step > 1:
        return step, 1
    return 1, max(1, min(MAX_CELL_PIXELS, side // max(grid.width, grid.height)))


def _cross_tile(pixels: int) -> np.ndarray:
    inset = max(2, round(pixels * 0.25))
    tile = np.zeros((pixels, pixels), dtype=bool)
    for i in range(inset, pixels - inset):
        tile[i, i] = tile[i, pixels - 1 - i] = True
    return tile


def scene_image(scene: Scene, theme: Theme, side: int = SIDE) -> np.ndarray:
    """The scene as an RGB array (height, width, 3), top row the largest y."""
    grid = scene.grid
    step, pixels = _layout(grid, side)
    window = (0, 0, grid.width, grid.height, step)
    codes = layer_codes_window(grid, scene.robot, scene.target, window, scene.overlay,
                               scene.robot_trail, scene.target_trail)
    if scene.overlay is not None:
        cells, levels = heat_levels(scene.overlay.learned, HEAT_LEVELS)
        tint_free(codes, cells, levels, window, Layer.FREE, HEAT_CODE_BASE)
    rgb = colour_table(theme)[np.kron(codes, np.ones((pixels, pixels), dtype=np.uint8))]
    if pixels >= CROSS_PIXELS:
        crosses = np.kron(codes == Layer.EXPANDED, _cross_tile(pixels))
        rgb[crosses] = theme.marks["cross"]
    return np.ascontiguousarray(rgb[:, ::-1].transpose(1, 0, 2))


def episode_images(replay: Replay, theme: Theme,
                   max_frames: int = GIF_FRAMES) -> Iterator[np.ndarray]:
    """One picture per move of a replayed episode (with each move's search when the replay
    has a planner), the first and the last always included."""
    for _number, scene in replay_scenes(replay, max_frames):
        yield scene_image(scene, theme)


def save_png(image: np.ndarray, path: str | Path) -> None:
    """One RGB picture (height, width, 3) as a PNG."""
    from PIL import Image  # only when exporting: the engine stays light to import

    Image.fromarray(np.ascontiguousarray(image, dtype=np.uint8), "RGB").save(path, format="PNG")


def save_gif(images: Sequence[np.ndarray], path: str | Path,
             frame_ms: int = GIF_FRAME_MS) -> None:
    """The one GIF writer of the project (both front ends): RGB frames in, a looping GIF out."""
    from PIL import Image

    frames = [Image.fromarray(np.ascontiguousarray(image, dtype=np.uint8), "RGB")
              for image in images]
    if not frames:
        raise ValueError("a GIF needs at least one frame")
    frames[0].save(path, format="GIF", save_all=True, append_images=frames[1:],
                   duration=frame_ms, loop=0)
