"""The paper's two pictures of an episode, and other figures, drawn with matplotlib (Agg)."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from game.engine.episode import Episode
from planners.errors import shown_path
from planners.maps.files import MapError

FIGURE_SUFFIXES = (".png", ".svg", ".pdf")


def figure_path(text: str) -> Path:
    """An argparse type: a file a figure can be written to, checked before the run it shows
    (matplotlib would refuse other suffixes only at the end, and quietly add .png to none)."""
    path = Path(text)
    if path.is_dir():
        raise argparse.ArgumentTypeError(f"{shown_path(path)} is a folder; give a file name "
                                         f"ending in {', '.join(FIGURE_SUFFIXES)}")
    if path.suffix.lower() not in FIGURE_SUFFIXES:
        raise argparse.ArgumentTypeError(f"{shown_path(path)}: a figure is written as "
                                         f"{', '.join(FIGURE_SUFFIXES)} (by its name's ending)")
    return path


def pyplot():
    """matplotlib's pyplot on the Agg backend (files only: no window, works without a display)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_episode(episode: Episode, path: Path) -> None:
    """Left: the final map with robot and target. Right: both trails over the map (robot blue,
    target red, target start green). Drawn like the course: envmap.T with origin='lower'."""
    plt = pyplot()
    grid = episode.world.grid
    robot, target = np.array(episode.trail("robot")), np.array(episode.trail("target"))
    figure, (left, right) = plt.subplots(1, 2, figsize=(12, 6))
    for axes in (left, right):
        axes.imshow(grid.blocked.T, origin="lower", cmap="Greys", interpolation="nearest")
        axes.set_xlabel("x")
        axes.set_ylabel("y")
    left.plot(*robot[-1], "bs", markersize=8, label="robot")
    left.plot(*target[-1], "rs", markersize=8, label="target")
    ending = episode.ending
    left.set_title(f"{'caught' if ending and ending.caught else 'not caught'} after "
                   f"{episode.moves} moves")
    right.plot(robot[:, 0], robot[:, 1], "b-", linewidth=1.2, label="robot")
    right.plot(target[:, 0], target[:, 1], "r-", linewidth=1.2, label="target")
    right.plot(*target[0], "go", markersize=7, label="target start")
    right.plot(*robot[0], "bo", markersize=7, label="robot start")
    right.set_title("trails")
    for axes in (left, right):
        axes.legend(loc="best", fontsize=8, framealpha=0.8)
    save_figure(figure, path)


def save_figure(figure, path: Path) -> None:
    """Write the figure as PNG and free it; an unwritable path is a one-line error."""
    figure.tight_layout()
    try:
        figure.savefig(path, dpi=110)
    except OSError as error:
        raise MapError(f"{path}: cannot write the plot: {error.strerror}") from None
    finally:
        pyplot().close(figure)
