"""``intercept tui``: the terminal app on a world from the usual options."""

from __future__ import annotations

import argparse
from pathlib import Path

from game.engine.episode import UI_TIME_LIMIT
from intercept.options import (
    OptionError,
    add_limit_arguments,
    add_world_arguments,
    limits_from_args,
    scenario_from_args,
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_world_arguments(parser)
    add_limit_arguments(parser, seconds=UI_TIME_LIMIT)
    parser.add_argument("--lesson", type=Path, metavar="FILE.md",
                        help="Markdown shown in the narration pane (n toggles it)")
    parser.add_argument("--root", type=Path, metavar="DIR",
                        help="load and save only inside DIR, never run a scenario's code and "
                        "show no file contents in errors (what intercept serve uses)")


def read_lesson(path: Path | None) -> str | None:
    if path is None:
        return None
    try:
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise OptionError(f"cannot read lesson {path}: {error}") from None


def run(args: argparse.Namespace) -> int:
    from tui.app import InterceptApp

    if args.root is not None and not args.root.is_dir():
        raise OptionError(f"--root {args.root}: not a folder")
    app = InterceptApp(scenario_from_args(args), lesson=read_lesson(args.lesson),
                       limits=limits_from_args(args), root=args.root)
    app.run()
    return 0
