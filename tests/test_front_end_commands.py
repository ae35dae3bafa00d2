"""``intercept tui`` and ``intercept serve`` parse their options; serve builds the right Server."""

from __future__ import annotations

import shlex
import sys
from pathlib import Path

import pytest

from game.engine.lessons.format import LessonError
from intercept.cli import build_parser, parse_command
from intercept.lesson_files import find_lesson
from intercept.serve import address, build_server, server_command


def test_serve_defaults_to_localhost_port_8000() -> None:
    args = parse_command("serve", [])
    server = build_server(args)
    assert (server.host, server.port, server.max_sessions) == ("127.0.0.1", 8000, 10)
    assert server.command == shlex.join([sys.executable, "-m", "intercept", "tui"])


def test_serve_forwards_the_world_options_to_each_session(tmp_path: Path) -> None:
    lesson = tmp_path / "lesson.md"
    args = parse_command("serve", [
        "--port", "8123", "--host", "0.0.0.0", "--map", "maps/a.txt", "--robot", "1,2",
        "--target", "3,4", "--n", "50", "--param", "goal_test=target-cell", "--no-corner-cutting",
        "--lesson", str(lesson), "--max-sessions=3", "--root", str(tmp_path),
    ])
    server = build_server(args)
    assert (server.host, server.port) == ("0.0.0.0", 8123)
    words = shlex.split(server.command)
    assert words[:4] == [sys.executable, "-m", "intercept", "tui"]
    rest = words[4:]
    assert rest[rest.index("--map") + 1] == "maps/a.txt"  # as typed: tabs run in this folder
    assert rest[rest.index("--robot") + 1] == "1,2"
    assert rest[rest.index("--target") + 1] == "3,4"
    assert rest[rest.index("--n") + 1] == "50"
    assert rest[rest.index("--param") + 1] == "goal_test=target-cell"
    assert rest[rest.index("--lesson") + 1] == str(lesson)
    assert rest[rest.index("--root") + 1] == str(tmp_path)
    assert "--no-corner-cutting" in rest and "--port" not in rest and "--host" not in rest
    assert not any(word.startswith("--max-sessions") for word in rest)
    # The forwarded options parse back to the same world options.
    again = build_parser("tui").parse_args(rest)
    assert again.robot == (1, 2) and again.n == 50 and again.no_corner_cutting


def test_server_command_is_the_tui_command() -> None:
    args = parse_command("serve", ["--planner", "astar", "--epsilon", "2"])
    assert server_command(args).endswith("-m intercept tui --planner astar --epsilon 2")


def test_a_lesson_is_found_by_its_number_or_its_file(tmp_path: Path) -> None:
    assert find_lesson("3").name.startswith("03-")
    lesson = tmp_path / "mine.md"
    lesson.write_text("+++\ntitle = 'mine'\n+++\n## Step\n")
    assert find_lesson(str(lesson)) == lesson
    with pytest.raises(LessonError, match="no lesson 42"):
        find_lesson("42")
    with pytest.raises(LessonError, match="does not exist"):
        find_lesson(str(tmp_path / "absent.md"))


def test_serve_in_projector_mode_links_to_a_large_font() -> None:
    args = parse_command("serve", ["--present", "--lesson", "2"])
    server = build_server(args)
    assert address(args, server) == f"http://127.0.0.1:8000/?token={server.token}"
    assert server.font_size == 28  # the large page at the printed address
    assert "--present" in shlex.split(server_command(args))


@pytest.mark.parametrize(("present", "size"), [(True, 28), (False, 16)])
def test_the_printed_address_serves_the_large_page_in_projector_mode(present, size) -> None:
    """No query string to remember: the plain address of ``serve --present`` has the large font."""
    import asyncio

    from aiohttp.test_utils import TestClient, TestServer

    from intercept.serve import build_server

    args = parse_command("serve", ["--present"] if present else [])
    server = build_server(args)

    async def page() -> str:
        async with TestClient(TestServer(server.application())) as client:
            response = await client.get(f"/?token={server.token}")
            return await response.text()

    assert f'data-font-size="{size}"' in asyncio.run(page())


def test_lesson_check_plays_a_lesson_without_a_window(capsys) -> None:
    from intercept.cli import main

    assert main(["lesson", "2", "--check"]) == 0
    assert "every figure as quoted" in capsys.readouterr().out


def test_tui_lesson_opens_the_lesson_app(monkeypatch) -> None:
    from tui.lesson_app import LessonApp

    opened = []
    monkeypatch.setattr(LessonApp, "run", lambda self: opened.append(self))
    args = build_parser("tui").parse_args(["--lesson", "5", "--present"])
    assert args.handler(args) == 0
    (app,) = opened
    assert app.lesson.lesson.title == "Learning h stops the oscillation" and app.present


def test_serve_checks_its_options_before_serving(tmp_path: Path, capsys, monkeypatch) -> None:
    from intercept.cli import main

    served = []
    monkeypatch.setattr("intercept.serve.GuardedServer.serve", lambda self: served.append(self))
    monkeypatch.chdir(tmp_path)
    for argv, message in [
        (["--port", "70000"], "a port is 1 to 65535, got 70000"),
        (["--planner", "nope"], "unknown planner 'nope'"),
        (["--map", "absent.txt", "--robot", "0,0", "--target", "1,1"], "absent.txt: no such file"),
        (["--root", "nowhere"], "--root"),
        (["--max-sessions", "0"], "expected a whole number of at least 1, got '0'"),
    ]:
        assert main(["serve", *argv]) == 2
        (line,) = capsys.readouterr().err.splitlines()
        assert message in line
    assert not served
    assert main(["serve", "--host", "0.0.0.0"]) == 0
    out, err = capsys.readouterr()
    assert "warning: --host 0.0.0.0 serves the app to anyone" in err
    (server,) = served
    assert f"--root {tmp_path}" in server.command  # each tab stays in the working directory


@pytest.mark.parametrize("debug", [False, True])
def test_debug_reaches_the_terminal_app(monkeypatch: pytest.MonkeyPatch, debug: bool) -> None:
    from tui.app import InterceptApp

    built: list[bool] = []
    monkeypatch.setattr(InterceptApp, "run", lambda self: built.append(self.bug_tracebacks))
    args = parse_command("tui", ["--debug"] if debug else [])
    assert args.handler(args) == 0 and built == [debug]


@pytest.mark.parametrize("debug", [False, True])
def test_debug_reaches_the_desktop_app(monkeypatch: pytest.MonkeyPatch, debug: bool) -> None:
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    from game.desktop.app import App

    built: list[bool] = []
    monkeypatch.setattr(App, "run", lambda self: built.append(self.bug_tracebacks) or 0)
    args = parse_command("play", ["--debug"] if debug else [])
    assert args.handler(args) == 0 and built == [debug]


@pytest.mark.parametrize("debug", [False, True])
def test_debug_reaches_the_terminal_lesson_app(monkeypatch: pytest.MonkeyPatch,
                                               debug: bool) -> None:
    from tui.lesson_app import LessonApp

    built: list[bool] = []
    monkeypatch.setattr(LessonApp, "run", lambda self: built.append(self.bug_tracebacks))
    args = parse_command("tui", ["--lesson", "1", *(["--debug"] if debug else [])])
    assert args.handler(args) == 0 and built == [debug]
