"""``intercept sweep``: the paper's trade-off, moves to catch and time per move against one
planner parameter, one line per scene and one row of plots per planner (several planners that
share the parameter, like n of limited-astar, rtaa and lrta, are compared side by side); other
parameters can be held fixed with ``--set``. Writes sweep-PARAM.csv and sweep-PARAM.png into
--out."""

from __future__ import annotations

import argparse
import csv
import io
import sys
from pathlib import Path

from game.engine.guard import planner_info
from intercept.bench import progress
from intercept.benchrun import EpisodeResult, EpisodeTask, episode_failed, run_episode, run_tasks
from intercept.options import OptionError, check_planner_settings, limits_from_args
from intercept.plots import pyplot, save_figure
from intercept.suite_options import (
    add_run_arguments,
    add_suite_arguments,
    scenes_from_args,
)
from planners.maps.atomic import write_atomically
from planners.registry import convert_parameter

CSV_HEADER = ("scene", "planner", "fixed", "parameter", "value", "caught", "moves",
              "ms/move mean", "ms/move p95", "expansions/move", "peak RSS delta MB", "ending")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_suite_arguments(parser)
    add_run_arguments(parser)
    parser.add_argument("--planner", default="limited-astar",
                        help="the planner to sweep, or several comma-separated (e.g. "
                        "limited-astar,rtaa,lrta)")
    parser.add_argument("--param", default="n", help="the parameter to vary")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="a parameter held fixed for every run (repeatable), e.g. "
                        "inner=astar")
    parser.add_argument("--values", default="10,30,100,300,1000,3000",
                        help="comma-separated values of the parameter")


def run(args: argparse.Namespace) -> int:
    if args.out is None:
        raise OptionError("sweep needs --out DIR for its CSV and plot")
    planners = [name.strip() for name in args.planner.split(",") if name.strip()]
    if not planners:
        raise OptionError(f"--planner names no planner (got {args.planner!r})")
    fixed = fixed_parameters(args.set)
    limits = limits_from_args(args)
    runs = []
    for planner in planners:
        cls = planner_info(planner, limits)
        settings = {key: convert_parameter(cls, key, value) for key, value in fixed.items()}
        values = [convert_parameter(cls, args.param, text) for text in args.values.split(",")]
        runs += [(planner, {**settings, args.param: value}) for value in values]
    for planner, params in runs:
        check_planner_settings(planner, params, limits)
    scenes = scenes_from_args(args)
    tasks = [
        EpisodeTask(scene, planner, params, clock=args.clock, max_moves=args.max_moves,
                    time_budget=args.time_budget, limits=limits)
        for scene in scenes for planner, params in runs
    ]
    with progress(len(tasks), sys.stderr.isatty()) as advance:
        results = run_tasks(run_episode, tasks, args.workers, advance, episode_failed)
    args.out.mkdir(parents=True, exist_ok=True)
    csv_path = args.out / f"sweep-{args.param}.csv"
    png_path = args.out / f"sweep-{args.param}.png"
    write_atomically(csv_path, sweep_csv(results, args.param).encode("utf-8"))
    plot_sweep(results, args.param, png_path, fixed)
    print(f"written to {csv_path} and {png_path}")
    return 0


def fixed_parameters(items: list[str]) -> dict[str, str]:
    """``--set KEY=VALUE`` options as a dictionary (values converted per planner later)."""
    fixed = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise OptionError(f"--set expects KEY=VALUE, got {item!r}")
        fixed[key.strip()] = value.strip()
    return fixed


def sweep_csv(results: list[EpisodeResult], param: str) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(CSV_HEADER)
    for r in results:
        fixed = " ".join(f"{k}={v}" for k, v in r.params.items() if k != param)
        writer.writerow([r.scene, r.planner, fixed, param, r.params[param],
                         "yes" if r.caught else "no", r.moves, f"{r.ms_mean:.3f}",
                         f"{r.ms_p95:.3f}", f"{r.expansions_mean:.1f}", f"{r.peak_rss_mb:.1f}",
                         r.reason])
    return out.getvalue()


def plot_sweep(results: list[EpisodeResult], param: str, path: Path,
               fixed: dict[str, str]) -> None:
    """One row per planner. Left: moves to catch; right: mean ms per move; x: the parameter
    (log). Episodes that did not catch are drawn as crosses at the moves they played; the
    moves axes are shared, so the planners compare at a glance. One legend, beside the top
    row, so that no line hides behind it."""
    planners = list(dict.fromkeys(r.planner for r in results))
    figure, axes = pyplot().subplots(len(planners), 2, figsize=(12, 4.5 * len(planners)),
                                     sharex=True, sharey="col", squeeze=False)
    for (left, right), planner in zip(axes, planners, strict=True):
        for scene in dict.fromkeys(r.scene for r in results):
            own = [r for r in results if r.scene == scene and r.planner == planner]
            xs = [r.params[param] for r in own]
            (line,) = left.plot(xs, [r.moves for r in own], "o-", label=scene)
            missed = [r for r in own if not r.caught]
            left.plot([r.params[param] for r in missed], [r.moves for r in missed], "x",
                      color=line.get_color(), markersize=10)
            right.plot(xs, [r.ms_mean for r in own], "o-", color=line.get_color(), label=scene)
        for side, label in ((left, "moves to catch (x: not caught)"),
                            (right, "ms per move (mean)")):
            side.set_xscale("log")
            side.set_yscale("log")
            side.set_xlabel(param)
            side.set_ylabel(label)
            side.set_title(planner, fontsize=10)
            side.grid(True, which="both", alpha=0.3)
    axes[0][1].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    held = "".join(f", {k} = {v}" for k, v in fixed.items())
    figure.suptitle(f"moves and time per move against {param}{held} (minimax target)")
    save_figure(figure, path)
