"""``intercept tui``: the terminal app on a world from the usual options."""

from __future__ import annotations

import argparse
from pathlib import Path

from intercept.options import OptionError, add_world_arguments, scenario_from_args


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_world_arguments(parser)
    parser.add_argument("--lesson", type=Path, metavar="FILE.md",
                        help="Markdown shown in the narration pane (n toggles it)")


def read_lesson(path: Path | None) -> str | None:
    if path is None:
        return None
    try:
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise OptionError(f"cannot read lesson {path}: {error}") from None


def run(args: argparse.Namespace) -> int:
    from tui.app import InterceptApp

    app = InterceptApp(scenario_from_args(args), lesson=read_lesson(args.lesson))
    app.run()
    return 0
