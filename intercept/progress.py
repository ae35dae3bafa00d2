"""A progress bar on a terminal for long runs (rich), and nothing otherwise."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager

from game.engine.episode import Episode, Round


@contextmanager
def episode_progress(episode: Episode, enabled: bool) -> Iterator[Callable[[Round], None] | None]:
    """Yield an ``on_round`` callback that advances a bar up to the move limit."""
    if not enabled:
        yield None
        return
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    columns = (TextColumn("moves"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    with Progress(*columns, transient=True) as progress:
        task = progress.add_task("episode", total=episode.max_moves)

        def on_round(played: Round) -> None:
            if played.number % 25 == 0:
                progress.update(task, completed=played.number)

        yield on_round
