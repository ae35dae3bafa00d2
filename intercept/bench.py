"""``intercept bench``: every planner on every scene of a suite, against the minimax target.

Prints the table (rich on a terminal, Markdown otherwise) and, with ``--out DIR``, writes it as
bench.md and bench.csv (plus one figure per episode with ``--figures``). Peak memory is each
episode's RSS high-water mark above its process's RSS when it started (see intercept.benchrun).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager

from intercept.benchreport import (
    Row,
    build_rows,
    csv_text,
    headers,
    markdown,
    summaries,
    summary_markdown,
)
from intercept.benchrun import (
    EpisodeTask,
    OracleTask,
    episode_failed,
    run_episode,
    run_oracle,
    run_tasks,
)
from intercept.options import OptionError, limits_from_args, positive_float, positive_int
from intercept.suite_options import (
    add_run_arguments,
    add_suite_arguments,
    scenes_from_args,
)
from planners.maps.atomic import write_atomically
from planners.registry import check_spec

DEFAULT_PLANNERS = "greedy,astar,limited-astar,rtaa,lrta"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_suite_arguments(parser)
    add_run_arguments(parser)
    parser.add_argument("--planners", default=DEFAULT_PLANNERS,
                        help=f"comma-separated planner names (default {DEFAULT_PLANNERS})")
    parser.add_argument("--figures", action="store_true",
                        help="also write DIR/figures/SCENE-PLANNER.png for every episode")
    parser.add_argument("--no-oracle", action="store_true", help="leave the optimum column blank")
    parser.add_argument("--oracle-states", type=positive_int, default=100_000_000,
                        help="the oracle gives up past this many joint states")
    parser.add_argument("--oracle-seconds", type=positive_float, default=120.0,
                        help="the oracle gives up after this many seconds")


def run(args: argparse.Namespace) -> int:
    if args.figures and args.out is None:
        raise OptionError("--figures needs --out DIR")
    planners = [name.strip() for name in args.planners.split(",") if name.strip()]
    if not planners:
        raise OptionError(f"--planners names no planner (got {args.planners!r}): give a "
                          "comma-separated list such as greedy,astar")
    for name in planners:
        check_spec(name)  # an unknown name fails here, not in a worker (and runs no code)
    scenes = scenes_from_args(args)
    figures = None
    if args.figures:
        figures = args.out / "figures"
        figures.mkdir(parents=True, exist_ok=True)
    tasks = [
        EpisodeTask(scene, planner, clock=args.clock, max_moves=args.max_moves,
                    time_budget=args.time_budget, limits=limits_from_args(args),
                    figure=None if figures is None else figures / f"{scene.name}-{planner}.png")
        for scene in scenes for planner in planners
    ]
    oracle_tasks = [] if args.no_oracle else [
        OracleTask(scene, args.oracle_states, args.oracle_seconds) for scene in scenes
    ]
    with progress(len(tasks) + len(oracle_tasks), sys.stderr.isatty()) as advance:
        optima = run_tasks(run_oracle, oracle_tasks, args.workers, advance)
        results = run_tasks(run_episode, tasks, args.workers, advance, episode_failed)
    by_scene = {summary.scene: summary for summary in optima}
    rows = build_rows(scenes, results, by_scene)
    summary = "" if args.no_oracle else "\n" + summary_markdown(summaries(results, by_scene))
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        write_atomically(args.out / "bench.md", (markdown(rows) + summary).encode("utf-8"))
        write_atomically(args.out / "bench.csv", csv_text(rows).encode("utf-8"))
    if sys.stdout.isatty():
        print_rich(rows)
        print(summary, end="")
    else:
        print(markdown(rows) + summary, end="")
    if args.out is not None:
        print(f"written to {args.out / 'bench.md'} and {args.out / 'bench.csv'}", file=sys.stderr)
    return 0


@contextmanager
def progress(total: int, enabled: bool) -> Iterator[Callable[[], None] | None]:
    """A rich progress bar over the tasks on a terminal; yields the callback that advances it."""
    if not enabled:
        yield None
        return
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    columns = (TextColumn("bench"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    with Progress(*columns, transient=True) as bar:
        task = bar.add_task("bench", total=total)
        yield lambda: bar.advance(task)


def print_rich(rows: list[Row]) -> None:
    from rich import box
    from rich.console import Console
    from rich.table import Table

    table = Table(box=box.SIMPLE_HEAD)
    for header in headers():
        # Headers over two lines and unwrapped cells keep the 13 columns readable.
        wraps = header == "ending"
        table.add_column(header.replace(" ", "\n").replace("/", "\n/"), no_wrap=not wraps,
                         min_width=24 if wraps else None)
    for row in rows:
        table.add_row(*row.cells())
    Console().print(table)
