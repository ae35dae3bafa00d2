"""Command-line options of benchmark runs (the suite, episode limits, workers), shared by
``bench`` and ``sweep``."""

from __future__ import annotations

import argparse
from pathlib import Path

from game.engine.editor import SizeError, parse_size
from intercept.options import (
    add_limit_arguments,
    finite_float,
    output_folder,
    positive_float,
    positive_int,
)
from intercept.suites import (
    BenchScene,
    SuiteError,
    course_scenes,
    default_pair_maps,
    movingai_scenes,
    pair_scenes,
    random_scenes,
    select,
)
from planners.course_rules import MOVE_LIMIT
from planners.maps.limits import check_size

SUITES = ("course", "random", "movingai", "pairs")


def add_suite_arguments(parser: argparse.ArgumentParser) -> None:
    suite = parser.add_argument_group("suite")
    suite.add_argument("--suite", choices=SUITES, default="course",
                       help="course: the 11 course scenes; random: seeded random maps; "
                       "movingai: Moving AI .map files given with --maps; pairs: random start "
                       "pairs on map files (default: the course maps but map7 and the Moving AI "
                       "maps in ../shared) and --count random maps")
    suite.add_argument("--maps", type=Path, nargs="+", metavar="PATH",
                       help="course: the map directory (default ../shared/maps/ece276b); "
                       "movingai, pairs: the map files")
    suite.add_argument("--scenes", help="only these scenes, comma-separated (e.g. map0,map4)")
    suite.add_argument("--size", default="16x16", metavar="WxH", help="random map size")
    suite.add_argument("--density", type=finite_float, default=0.2,
                       help="random obstacle density")
    suite.add_argument("--count", type=positive_int, default=5,
                       help="random: number of maps; movingai, pairs: start pairs per map "
                       "(pairs: also the number of random maps)")
    suite.add_argument("--seed", type=int, default=0, help="seed of random maps and starts")


def add_run_arguments(parser: argparse.ArgumentParser) -> None:
    runs = parser.add_argument_group("episodes")
    runs.add_argument("--clock", choices=("logical", "realtime"), default="logical",
                      help="logical: one target move per robot move (default); realtime: "
                      "one target move per started 2 s of planning")
    runs.add_argument("--max-moves", type=positive_int, default=MOVE_LIMIT,
                      help="move limit per episode (%(default)s)")
    runs.add_argument("--time-budget", type=positive_float, default=600.0, metavar="SECONDS",
                      help="end an episode after this much time, reported as gave up "
                      "(default 600: A* on map7 takes about a minute per move)")
    runs.add_argument("--workers", type=positive_int, default=1, help="episodes run in parallel")
    runs.add_argument("--out", type=output_folder, metavar="DIR",
                      help="write the results here")
    add_limit_arguments(parser)


def scenes_from_args(args: argparse.Namespace) -> list[BenchScene]:
    names = [name.strip() for name in args.scenes.split(",")] if args.scenes else None
    if args.suite == "course":
        if args.maps is not None and len(args.maps) != 1:
            raise SuiteError("the course suite takes one --maps DIR")
        return course_scenes(args.maps[0] if args.maps else None, names)
    if args.suite == "random":
        width, height = size_option(args.size)
        return select(random_scenes(width, height, args.density, args.count, args.seed), names)
    if args.suite == "pairs":
        maps = args.maps or default_pair_maps()
        scenes = pair_scenes(maps, args.count, args.seed, args.count, size_option(args.size),
                             args.density)
        return select(scenes, names)
    return select(movingai_scenes(args.maps or [], args.count, args.seed), names)


def size_option(text: str) -> tuple[int, int]:
    """``--size``: the editors' size grammar (game.engine.editor.parse_size)."""
    try:
        width, height = parse_size(text)
    except SizeError as error:
        raise SuiteError(f"--size: {error}") from None
    check_size(width, height, "--size")  # before a map of that size is made
    return width, height
