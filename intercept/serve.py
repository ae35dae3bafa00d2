"""``intercept serve``: the same terminal app in a browser, for projecting in a classroom.

textual-serve starts one ``intercept tui`` process per browser tab; this command forwards the
world options to it, checked first (a bad --map, --planner or --port fails here, not in every
tab), and adds ``--root``: whoever reaches the page loads and saves only inside that folder (the
working directory by default) and runs no scenario's code.
"""

from __future__ import annotations

import argparse
import ipaddress
import shlex
import sys
from pathlib import Path
from typing import Any

from aiohttp import web
from textual_serve.server import Server

from game.engine.guard import planner_factory
from game.engine.session import build_planner
from intercept import tui_command
from intercept.lesson_files import find_lesson
from intercept.options import OptionError, limits_from_args, scenario_from_args
from tui.present import PRESENT_FONT_SIZE

DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 8000


LOOPBACK = ("localhost", "::1")


def port_number(text: str) -> int:
    """An argparse type: a TCP port, 1 to 65535."""
    try:
        port = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a port number, got {text!r}") from None
    if not 1 <= port <= 65535:
        raise argparse.ArgumentTypeError(f"a port is 1 to 65535, got {port}")
    return port


def add_arguments(parser: argparse.ArgumentParser) -> None:
    tui_command.add_arguments(parser)
    parser.add_argument("--host", default=DEFAULT_HOST, help="address to listen on (127.0.0.1)")
    parser.add_argument("--port", type=port_number, default=DEFAULT_PORT,
                        help="port to listen on (8000)")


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


class LargeFontServer(Server):
    """Projector mode: the page at the plain address has the large font (textual-serve's
    default is 16 unless the address asks, which a class would have to type)."""

    font_size = PRESENT_FONT_SIZE

    async def handle_index(self, request: web.Request) -> Any:
        if "fontsize" not in request.query:
            query = request.rel_url.update_query(fontsize=str(self.font_size))
            request = request.clone(rel_url=query)
        return await super().handle_index(request)


def build_server(args: argparse.Namespace) -> Server:
    kind = LargeFontServer if args.present else Server
    return kind(server_command(args), host=args.host, port=args.port, title="Intercept")


def address(args: argparse.Namespace) -> str:
    """The page to open (in projector mode, the same address gives the large font)."""
    return f"http://{args.host}:{args.port}/"


def check(args: argparse.Namespace) -> None:
    """Everything each tab would fail on, once, before serving."""
    if args.lesson is not None:
        args.lesson = str(find_lesson(args.lesson).resolve())  # each session finds it again
    args.root = (args.root or Path.cwd()).resolve()
    if not args.root.is_dir():
        raise OptionError(f"--root {args.root}: not a folder")
    scenario = scenario_from_args(args)
    planner = build_planner(scenario, planner_factory(limits_from_args(args)))
    close = getattr(planner, "close", None)
    if close is not None:
        close()  # a plug-in's worker, started only to check it


def is_loopback(host: str) -> bool:
    if host in LOOPBACK:
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def run(args: argparse.Namespace) -> int:
    check(args)
    if not is_loopback(args.host):
        print(f"intercept serve: warning: --host {args.host} serves the app to anyone who can "
              f"reach this machine; they can load and save files in {args.root}", file=sys.stderr)
    print(f"Serving Intercept on {address(args)} (Ctrl+C stops)")
    build_server(args).serve()
    return 0
