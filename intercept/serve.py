"""``intercept serve``: the same terminal app in a browser, for projecting in a classroom.

textual-serve starts one ``intercept tui`` process per browser tab; this command passes on the
options the user typed (serve's own taken out), checked first (a bad --map, --planner or --port
fails here, not in every tab), and adds ``--root``: whoever reaches the page loads and saves
only inside that folder (the working directory by default) and runs no scenario's code. The
page itself is locked (intercept.serve_guard): a secret token in its address, no connection
from another site's page, at most ``--max-sessions`` tabs.
"""

from __future__ import annotations

import argparse
import ipaddress
import shlex
import socket
import sys
from pathlib import Path

from intercept import tui_command
from intercept.lesson_files import find_lesson
from intercept.options import (
    OptionError,
    check_planner,
    limits_from_args,
    positive_int,
    scenario_from_args,
)
from intercept.serve_guard import DEFAULT_MAX_SESSIONS, GuardedServer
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
    parser.add_argument("--max-sessions", type=positive_int, default=DEFAULT_MAX_SESSIONS,
                        metavar="N", help="browser tabs served at once; more are refused "
                        f"({DEFAULT_MAX_SESSIONS}; each runs a terminal app of its own)")


def _serve_only_parser() -> argparse.ArgumentParser:
    """The options that are serve's own: everything else the user typed goes to each tab."""
    parser = argparse.ArgumentParser(add_help=False)
    for flag in ("--host", "--port", "--max-sessions", "--root"):
        parser.add_argument(flag)
    return parser


def tui_arguments(args: argparse.Namespace) -> list[str]:
    """The ``intercept tui`` options of each tab: the user's own (as typed, serve's removed)
    and the checked, absolute ``--root``."""
    typed = getattr(args, "command_line", [])
    _, passed = _serve_only_parser().parse_known_args(typed)
    root = getattr(args, "root", None)
    return [*passed, *(["--root", str(root)] if root is not None else [])]


def server_command(args: argparse.Namespace) -> str:
    """The shell command each browser session runs."""
    return shlex.join([sys.executable, "-m", "intercept", "tui", *tui_arguments(args)])


def build_server(args: argparse.Namespace) -> GuardedServer:
    """The locked server; in projector mode its page has the large font at the printed address
    (textual-serve's default is 16 unless the address asks, which a class would have to type)."""
    return GuardedServer(server_command(args), host=args.host, port=args.port,
                         max_sessions=args.max_sessions,
                         font_size=PRESENT_FONT_SIZE if args.present else None)


def address(args: argparse.Namespace, server: GuardedServer) -> str:
    """The page to open, with the server's secret."""
    host = f"[{args.host}]" if ":" in args.host else args.host
    return f"http://{host}:{args.port}/?token={server.token}"


def check(args: argparse.Namespace) -> None:
    """Everything each tab would fail on, once, before serving."""
    if args.lesson is not None:
        find_lesson(args.lesson)
    args.root = (args.root or Path.cwd()).resolve()
    if not args.root.is_dir():
        raise OptionError(f"--root {args.root}: not a folder")
    try:
        socket.getaddrinfo(args.host, args.port, type=socket.SOCK_STREAM)
    except (socket.gaierror, UnicodeError) as error:
        raise OptionError(f"--host {args.host}: not an address to listen on "
                          f"({getattr(error, 'strerror', None) or error})") from None
    check_planner(scenario_from_args(args), limits_from_args(args))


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
    server = build_server(args)
    print(f"Serving Intercept on {address(args, server)} (Ctrl+C stops)\n"
          "Open that address, with its secret token: other pages and programs cannot connect.",
          flush=True)
    try:
        server.serve()
    except OSError as error:  # the port taken, an address this machine does not have
        raise OptionError(f"cannot listen on {args.host} port {args.port}: "
                          f"{error.strerror or error}") from None
    return 0
