"""``intercept serve``: the same terminal app in a browser, for projecting in a classroom.

textual-serve starts one ``intercept tui`` process per browser tab; this command forwards the
world options to it unchanged.
"""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path
from typing import Any

from textual_serve.server import Server

from intercept import tui_command
from intercept.lesson_files import find_lesson
from tui.present import PRESENT_FONT_SIZE

DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 8000


def add_arguments(parser: argparse.ArgumentParser) -> None:
    tui_command.add_arguments(parser)
    parser.add_argument("--host", default=DEFAULT_HOST, help="address to listen on (127.0.0.1)")
    parser.add_argument("--port", type=int, default=DEFAULT_PORT, help="port to listen on (8000)")


def _as_text(value: Any) -> str:
    """One option value as the command line spells it; paths made absolute for the sessions."""
    if isinstance(value, tuple):
        return ",".join(str(v) for v in value)
    if isinstance(value, Path):
        return str(value.resolve())
    return str(value)


def tui_arguments(args: argparse.Namespace) -> list[str]:
    """The ``intercept tui`` options that reproduce ``args`` (defaults left out)."""
    parser = argparse.ArgumentParser()
    tui_command.add_arguments(parser)
    argv: list[str] = []
    for action in parser._actions:
        if not action.option_strings or action.dest == "help":
            continue
        value = getattr(args, action.dest, action.default)
        if value == action.default or value is None:
            continue
        flag = action.option_strings[-1]
        if isinstance(action, argparse._StoreTrueAction):
            argv.append(flag)
        elif isinstance(value, list):
            for item in value:
                argv += [flag, _as_text(item)]
        else:
            argv += [flag, _as_text(value)]
    return argv


def server_command(args: argparse.Namespace) -> str:
    """The shell command each browser session runs."""
    return shlex.join([sys.executable, "-m", "intercept", "tui", *tui_arguments(args)])


def build_server(args: argparse.Namespace) -> Server:
    return Server(server_command(args), host=args.host, port=args.port, title="Intercept")


def address(args: argparse.Namespace) -> str:
    """The page to open; in projector mode it asks textual-serve for a large font."""
    query = f"?fontsize={PRESENT_FONT_SIZE}" if args.present else ""
    return f"http://{args.host}:{args.port}/{query}"


def run(args: argparse.Namespace) -> int:
    if args.lesson is not None:
        args.lesson = str(find_lesson(args.lesson).resolve())  # each session finds it again
    print(f"Serving Intercept on {address(args)} (Ctrl+C stops)")
    build_server(args).serve()
    return 0
