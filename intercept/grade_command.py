"""``intercept grade SUBMISSIONS``: every student's planner on the scenes, resumable, on Dask;
then the leaderboard (Markdown, CSV, HTML with plots) and one feedback file per student.

Results are kept in OUT/results.jsonl as each episode finishes, keyed by the submission's
content hash, the scene's and the settings'; running the command again runs only what is
missing or changed (and rewrites the reports, so new scoring rules need no rerun).
``--check-paper`` adds lesson 11's check against limited-astar (intercept.grade.paper_check).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from intercept.grade.cluster import dask_client
from intercept.grade.grader import (
    BATCH,
    OracleLimits,
    Progress,
    missing_optima,
    optima,
    plan_jobs,
    run_missing,
)
from intercept.grade.html_report import write_html
from intercept.grade.oracle_cache import OracleCache
from intercept.grade.paper_check import CheckJob, check_scenes, plan_checks
from intercept.grade.report import write_reports
from intercept.grade.results import ClassResults
from intercept.grade.scenes import from_bench, read_scene_file
from intercept.grade.scoring import load_scoring
from intercept.grade.settings import Settings
from intercept.grade.store import ResultStore
from intercept.grade.submissions import find_submissions
from intercept.options import OptionError, output_folder, positive_float, positive_int
from intercept.suite_options import add_suite_arguments, scenes_from_args


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("submissions", type=Path,
                        help="a folder with one .py file or one folder per student")
    parser.add_argument("--scene-file", type=Path, metavar="FILE",
                        help="TOML with [[scene]] tables (map, robot, target); default: --suite")
    add_suite_arguments(parser)
    parser.add_argument("--out", type=output_folder, default=Path("grades"), metavar="DIR",
                        help="results, reports and feedback (default: ./grades)")
    runs = parser.add_argument_group("episodes")
    runs.add_argument("--clock", choices=("realtime", "logical"), default="realtime",
                      help="realtime: the course's clock, one target move per started 2 s of "
                      "planning (default); logical: one per move")
    runs.add_argument("--max-moves", type=positive_int, default=Settings.max_moves)
    runs.add_argument("--move-seconds", type=positive_float, default=Settings.move_seconds,
                      help="one planning call's limit (%(default)s s)")
    runs.add_argument("--episode-seconds", type=positive_float,
                      default=Settings.episode_seconds, help="one episode's limit (%(default)s s)")
    runs.add_argument("--memory-limit", type=positive_int, default=Settings.memory_mb,
                      metavar="MB", help="address space of a planner's worker (%(default)s)")
    runs.add_argument("--oracle-states", type=positive_int, default=OracleLimits.max_states)
    runs.add_argument("--oracle-seconds", type=positive_float, default=OracleLimits.max_seconds)
    where = parser.add_argument_group("where episodes run")
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="an existing Dask scheduler (tcp://host:8786); default: a local "
                       "cluster on this machine")
    where.add_argument("--workers", type=positive_int,
                       help="local cluster: workers, one episode each (default: the cores)")
    where.add_argument("--batch", type=positive_int, default=BATCH, metavar="N",
                       help="episodes of one submission per task, sharing one Python start-up "
                       "(%(default)s); every episode still gets a fresh planner worker")
    scoring = parser.add_argument_group("scoring")
    scoring.add_argument("--scoring", type=Path, metavar="FILE.toml",
                         help="caught, moves, slow_ms, slow (see the report's rules)")
    scoring.add_argument("--score", metavar="KEY=VALUE,...", help="override scoring keys")
    parser.add_argument("--check-paper", nargs="?", const="", default=None,
                        metavar="SCENES",
                        help="also check each submission against limited-astar search by search "
                        "(intercept check; lesson 11's skeleton): on all the check's scenes, or "
                        "the comma-separated SCENES (node-limit, map0, map2, map5)")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    scoring = load_scoring(args.scoring, args.score)
    settings = Settings(args.clock, args.max_moves, args.move_seconds, args.episode_seconds,
                        args.memory_limit)
    submissions = find_submissions(args.submissions)
    if args.scene_file is not None:
        scenes = read_scene_file(args.scene_file)
    else:
        scenes = from_bench(scenes_from_args(args), named=bool(args.scenes))
    if args.scheduler and args.workers:
        raise OptionError("--workers sets up a local cluster; with --scheduler, the cluster's "
                          "workers are used")
    jobs = plan_jobs(submissions, scenes, settings)
    checks: list[CheckJob] = []
    if args.check_paper is not None:
        check_scenes_found, notes = check_scenes(args.check_paper)
        for note in notes:
            print(f"note: paper check: {note}", file=sys.stderr)
        checks = plan_checks(submissions, check_scenes_found, settings)
    work = [*jobs, *checks]
    out: Path = args.out
    store = ResultStore(out / "results.jsonl")
    cache = OracleCache(out / "oracle.json")
    limits = OracleLimits(args.oracle_states, args.oracle_seconds)
    try:
        if all(job.key in store for job in work) and not missing_optima(scenes, cache, limits):
            oracle = optima(None, scenes, cache, limits)  # all done before: no cluster needed
            final = Progress(total=len(work), kept=len(work), done=len(work))
        else:
            with dask_client(args.scheduler, args.workers) as client:
                oracle = optima(client, scenes, cache, limits)
                show = _progress_printer(args.quiet)
                final = run_missing(client, work, scenes, store, show, args.batch)
                if sys.stderr.isatty() and not args.quiet:
                    print(file=sys.stderr)  # the bar's line ends
    finally:
        store.close()
    results = ClassResults.of(submissions, [s.name for s in scenes], oracle, jobs,
                              store.results, checks)
    board = write_reports(out, results, scoring, settings)
    write_html(out / "report.html", results, board, scoring, settings)
    print(f"{len(submissions)} submissions x {len(scenes)} scenes: "
          f"{final.done - final.kept} {'episodes and checks' if checks else 'episodes'} run, "
          f"{final.kept} kept from earlier runs, "
          f"{final.failed} failed (run again to retry); leaderboard in "
          f"{out / 'leaderboard.md'}, report in {out / 'report.html'}, feedback in "
          f"{out / 'feedback'}")
    for error in sorted(set(final.errors)):
        print(f"intercept grade: failed (not the students'): {error}", file=sys.stderr)
    return 0 if not final.failed else 1


def _progress_printer(quiet: bool):  # noqa: ANN202  # a small closure
    interactive = sys.stderr.isatty()
    shown = [-1]

    def show(progress: Progress) -> None:
        if quiet:
            return
        total = max(progress.total, 1)
        tenth = (progress.done + progress.failed) * 10 // total
        if not interactive and tenth == shown[0]:
            return
        shown[0] = tenth
        filled = progress.done * 30 // total
        bar = "#" * filled + "." * (30 - filled)
        line = (f"[{bar}] {progress.done}/{progress.total} done, {progress.running} running, "
                f"{progress.failed} failed")
        ending = "" if interactive else "\n"
        print(("\r" if interactive else "") + line, end=ending, file=sys.stderr, flush=True)

    return show
