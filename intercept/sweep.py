"""``intercept sweep``: the paper's trade-off, moves to catch and time per move against one
planner parameter, one line per scene; writes sweep-PARAM.csv and sweep-PARAM.png into --out."""

from __future__ import annotations

import argparse
import csv
import io
import sys
from pathlib import Path

from game.engine.guard import planner_info
from intercept.bench import progress
from intercept.benchrun import EpisodeResult, EpisodeTask, episode_failed, run_episode, run_tasks
from intercept.options import OptionError, limits_from_args
from intercept.plots import pyplot, save_figure
from intercept.suite_options import (
    add_run_arguments,
    add_suite_arguments,
    scenes_from_args,
)
from planners.maps.atomic import write_atomically
from planners.registry import convert_parameter

CSV_HEADER = ("scene", "planner", "parameter", "value", "caught", "moves", "ms/move mean",
              "ms/move p95", "expansions/move", "ending")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_suite_arguments(parser)
    add_run_arguments(parser)
    parser.add_argument("--planner", default="limited-astar", help="the planner to sweep")
    parser.add_argument("--param", default="n", help="the parameter to vary")
    parser.add_argument("--values", default="10,30,100,300,1000,3000",
                        help="comma-separated values of the parameter")


def run(args: argparse.Namespace) -> int:
    if args.out is None:
        raise OptionError("sweep needs --out DIR for its CSV and plot")
    cls = planner_info(args.planner, limits_from_args(args))
    values = [convert_parameter(cls, args.param, text) for text in args.values.split(",")]
    scenes = scenes_from_args(args)
    tasks = [
        EpisodeTask(scene, args.planner, {args.param: value}, clock=args.clock,
                    max_moves=args.max_moves, time_budget=args.time_budget,
                    limits=limits_from_args(args))
        for scene in scenes for value in values
    ]
    with progress(len(tasks), sys.stderr.isatty()) as advance:
        results = run_tasks(run_episode, tasks, args.workers, advance, episode_failed)
    args.out.mkdir(parents=True, exist_ok=True)
    csv_path = args.out / f"sweep-{args.param}.csv"
    png_path = args.out / f"sweep-{args.param}.png"
    write_atomically(csv_path, sweep_csv(results, args.param).encode("utf-8"))
    plot_sweep(results, args.planner, args.param, png_path)
    print(f"written to {csv_path} and {png_path}")
    return 0


def sweep_csv(results: list[EpisodeResult], param: str) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(CSV_HEADER)
    for r in results:
        writer.writerow([r.scene, r.planner, param, r.params[param], "yes" if r.caught else "no",
                         r.moves, f"{r.ms_mean:.3f}", f"{r.ms_p95:.3f}",
                         f"{r.expansions_mean:.1f}", r.reason])
    return out.getvalue()


def plot_sweep(results: list[EpisodeResult], planner: str, param: str, path: Path) -> None:
    """Left: moves to catch; right: mean ms per move; x: the parameter (log). Episodes that did
    not catch are drawn as crosses at the moves they played."""
    figure, (left, right) = pyplot().subplots(1, 2, figsize=(12, 5))
    for scene in dict.fromkeys(r.scene for r in results):
        own = [r for r in results if r.scene == scene]
        xs = [r.params[param] for r in own]
        (line,) = left.plot(xs, [r.moves for r in own], "o-", label=scene)
        missed = [r for r in own if not r.caught]
        left.plot([r.params[param] for r in missed], [r.moves for r in missed], "x",
                  color=line.get_color(), markersize=10)
        right.plot(xs, [r.ms_mean for r in own], "o-", color=line.get_color(), label=scene)
    for axes, label in ((left, "moves to catch (x: not caught)"), (right, "ms per move (mean)")):
        axes.set_xscale("log")
        axes.set_yscale("log")
        axes.set_xlabel(param)
        axes.set_ylabel(label)
        axes.grid(True, which="both", alpha=0.3)
    left.legend(fontsize=8)
    figure.suptitle(f"{planner}: moves and time per move against {param} (minimax target)")
    save_figure(figure, path)
