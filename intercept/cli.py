"""``intercept``: one entry point, one module per subcommand, each imported only when used.

A subcommand module defines ``add_arguments(parser)`` and ``run(args) -> int``. Errors the user
can fix (a bad map, an unknown planner, a start on an obstacle: the project's InterceptError, and
OSError) print one line and exit 2; ``--debug`` shows their traceback too. Any other exception is
a bug in Intercept and keeps its traceback.
"""

from __future__ import annotations

import argparse
import importlib
import re
import sys
from typing import NoReturn

from planners.errors import InterceptError, one_line

#: name -> (module, one-line help). Loading is lazy so ``intercept run`` never imports pygame.
COMMANDS: dict[str, tuple[str, str]] = {
    "play": ("intercept.play", "open the desktop game (the default with no command)"),
    "run": ("intercept.run", "play one episode without a window and report the result"),
    "lesson": ("intercept.lesson_command", "open a guided lesson in the desktop game"),
    "tui": ("intercept.tui_command", "open the terminal app"),
    "serve": ("intercept.serve", "serve the terminal app in a browser on localhost"),
    "oracle": ("intercept.oracle_command", "the exact fewest moves to catch the minimax target"),
    "bench": ("intercept.bench", "run planners on a suite of scenes and tabulate the results"),
    "sweep": ("intercept.sweep", "moves and time per move against one planner parameter"),
    "grade": ("intercept.grade_command", "grade a class's planners on hidden scenes (Dask)"),
    "planners": ("intercept.planners_command", "list the planners and their parameters"),
    "handout": ("intercept.handout_command", "a lesson's printable handout (HTML or PDF)"),
    "check": ("intercept.check_command", "check a student's planner against the paper's, "
              "search by search"),
    "convert": ("intercept.convert", "convert a map between formats"),
}

USER_ERRORS = (InterceptError, OSError)


NEGATIVE = re.compile(r"-\d[\d.,x\s-]*")  # a number, a cell or a size such as -3x4


class UsageError(InterceptError):
    """Options argparse cannot read; reported in one line like every other user error."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        raise UsageError(f"{message} (see --help)")


def build_parser(command: str) -> argparse.ArgumentParser:
    module_name, help_text = COMMANDS[command]
    module = importlib.import_module(module_name)
    parser = _Parser(prog=f"intercept {command}", description=help_text)
    module.add_arguments(parser)
    parser.add_argument("--debug", action="store_true",
                        help="show tracebacks: of an error, and of a planner that raised")
    parser.set_defaults(handler=module.run)
    return parser


def _attach_negative_values(argv: list[str]) -> list[str]:
    """``--robot -1,0`` as ``--robot=-1,0``: argparse takes a value that starts with a dash
    and is not a plain number for an option, and would report a missing value instead of the
    cell's real problem (outside the map)."""
    joined: list[str] = []
    for token in argv:
        previous = joined[-1] if joined else ""
        if previous.startswith("--") and "=" not in previous and NEGATIVE.fullmatch(token):
            joined[-1] = f"{previous}={token}"
        else:
            joined.append(token)
    return joined


def parse_command(command: str, argv: list[str]) -> argparse.Namespace:
    """``command``'s options; ``command_line`` keeps them as typed (serve passes them on)."""
    typed = _attach_negative_values(argv)
    args = build_parser(command).parse_args(typed)
    args.command_line = typed
    return args


def overview() -> str:
    width = max(map(len, COMMANDS))
    lines = ["usage: intercept [COMMAND] [OPTIONS]", "", "Catch a moving target on a grid.", "",
             "commands:"]
    lines += [f"  {name:<{width}}  {help_text}" for name, (_, help_text) in COMMANDS.items()]
    lines += ["", "Run 'intercept COMMAND --help' for a command's options."]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] in ("-h", "--help"):
        print(overview())
        return 0
    command = argv.pop(0) if argv and not argv[0].startswith("-") else "play"
    if command not in COMMANDS:
        print(f"intercept: error: unknown command {command!r}\n\n{overview()}", file=sys.stderr)
        return 2
    args = None
    try:
        args = parse_command(command, argv)
        return int(args.handler(args) or 0)
    except KeyboardInterrupt:
        print("intercept: interrupted", file=sys.stderr)
        return 130
    except USER_ERRORS as error:
        if args is not None and args.debug:
            raise
        print(f"intercept {command}: error: {one_line(str(error))}", file=sys.stderr)
        return 2
