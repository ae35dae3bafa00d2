"""``intercept tui`` and ``intercept serve`` parse their options; serve builds the right Server."""

from __future__ import annotations

import shlex
import sys
from pathlib import Path

import pytest

from intercept.cli import build_parser
from intercept.serve import build_server, server_command
from intercept.tui_command import read_lesson


def test_serve_defaults_to_localhost_port_8000() -> None:
    args = build_parser("serve").parse_args([])
    server = build_server(args)
    assert (server.host, server.port) == ("127.0.0.1", 8000)
    assert server.command == shlex.join([sys.executable, "-m", "intercept", "tui"])


def test_serve_forwards_the_world_options_to_each_session(tmp_path: Path) -> None:
    lesson = tmp_path / "lesson.md"
    args = build_parser("serve").parse_args([
        "--port", "8123", "--host", "0.0.0.0", "--map", "maps/a.txt", "--robot", "1,2",
        "--target", "3,4", "--n", "50", "--param", "goal_radius=1", "--no-corner-cutting",
        "--lesson", str(lesson),
    ])
    server = build_server(args)
    assert (server.host, server.port) == ("0.0.0.0", 8123)
    words = shlex.split(server.command)
    assert words[:4] == [sys.executable, "-m", "intercept", "tui"]
    rest = words[4:]
    assert rest[rest.index("--map") + 1] == str(Path("maps/a.txt").resolve())
    assert rest[rest.index("--robot") + 1] == "1,2"
    assert rest[rest.index("--target") + 1] == "3,4"
    assert rest[rest.index("--n") + 1] == "50"
    assert rest[rest.index("--param") + 1] == "goal_radius=1"
    assert rest[rest.index("--lesson") + 1] == str(lesson.resolve())
    assert "--no-corner-cutting" in rest and "--port" not in rest and "--host" not in rest
    # The forwarded options parse back to the same world options.
    again = build_parser("tui").parse_args(rest)
    assert again.robot == (1, 2) and again.n == 50 and again.no_corner_cutting


def test_server_command_is_the_tui_command() -> None:
    args = build_parser("serve").parse_args(["--planner", "astar", "--epsilon", "2"])
    assert server_command(args).endswith("-m intercept tui --planner astar --epsilon 2.0")


def test_unreadable_lesson_is_a_user_error(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="cannot read lesson"):
        read_lesson(tmp_path / "absent.md")
    assert read_lesson(None) is None


def test_serve_checks_its_options_before_serving(tmp_path: Path, capsys, monkeypatch) -> None:
    from intercept.cli import main

    served = []
    monkeypatch.setattr("intercept.serve.Server.serve", lambda self: served.append(self))
    monkeypatch.chdir(tmp_path)
    for argv, message in [
        (["--port", "70000"], "a port is 1 to 65535, got 70000"),
        (["--planner", "nope"], "unknown planner 'nope'"),
        (["--map", "absent.txt", "--robot", "0,0", "--target", "1,1"], "absent.txt: no such file"),
        (["--root", "nowhere"], "--root"),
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
