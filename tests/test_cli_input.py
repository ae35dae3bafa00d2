"""Command-line input that used to be misread or crash: each is one line with status 2, and a
scenario's planner code runs only with --allow-code."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from intercept.cli import main
from tests.data.planners import faulty

MAP = "0 0 0 0\n0 0 0 0\n0 0 1 0\n0 0 0 0\n0 0 0 0\n0 0 0 0\n"


@pytest.fixture
def world(tmp_path: Path) -> list[str]:
    (tmp_path / "m.txt").write_text(MAP)
    return ["--map", str(tmp_path / "m.txt"), "--robot", "0,2", "--target", "5,3"]


@pytest.mark.parametrize(
    ("command", "options", "message"),
    [
        ("run", ["--epsilon", "nan"], "argument --epsilon: expected a finite number, got 'nan'"),
        ("run", ["--max-moves", "0"], "argument --max-moves: expected a whole number of at least 1"),
        ("run", ["--time-limit", "-1"], "argument --time-limit: expected a number above 0"),
        ("run", ["--n", "many"], "argument --n: expected a whole number, got 'many'"),
        ("run", ["--param", "epsilon=nan", "--planner", "astar"], "must be a number, got NaN"),
        ("oracle", ["--max-seconds", "nan"], "argument --max-seconds: expected a finite number"),
        ("bench", ["--time-budget", "nan"], "argument --time-budget: expected a finite number"),
        ("bench", ["--workers", "0"], "argument --workers: expected a whole number of at least 1"),
        ("serve", ["--port", "70000"], "a port is 1 to 65535, got 70000"),
        # issue 20: each of these was a traceback or a silent surprise
        ("run", ["--seed", "-1", "--target-policy", "random"],
         "argument --seed: expected a whole number of at least 0, got '-1'"),
        ("run", ["--time-limit", "1e300"], "argument --time-limit: expected at most 604800 s"),
        ("run", ["--memory-limit", "99999999999999999999"],
         "argument --memory-limit: expected at most 16777216 MB"),
        ("run", ["--param", "epsilon=inf", "--planner", "astar"],
         "parameter 'epsilon' of 'astar' must be a finite number, got 'inf'"),
        ("run", ["--plot", "x.txt"], "x.txt: a figure is written as .png, .svg, .pdf"),
        ("run", ["--plot", "/tmp"], "/tmp is a folder; give a file name ending in .png"),
        ("bench", ["--planners", ""], "--planners names no planner (got '')"),
        ("bench", ["--planners", " , "], "--planners names no planner"),
        ("bench", ["--suite", "random", "--size", "30000x30000"],
         "--size: 30000 x 30000 is more than the 50000000 cell limit"),
        ("bench", ["--suite", "random", "--size", "100000x100000"],
         "--size: 100000 x 100000 is more than the 50000000 cell limit"),
        ("oracle", ["--param", "epsilon=inf", "--planner", "astar"], "must be a finite number"),
        ("oracle", ["--planner", "nope"], "unknown planner 'nope'"),
    ],
)
def test_bad_options_are_one_line(world, capsys, command, options, message) -> None:
    argv = [command, *(world if command in ("run", "oracle") else []), *options]
    assert main(argv) == 2
    (line,) = capsys.readouterr().err.splitlines()
    assert line.startswith(f"intercept {command}: error: ") and message in line


def test_a_negative_cell_is_read_as_a_cell(world, capsys) -> None:
    assert main(["run", *world[:2], "--robot", "-1,0", "--target", "5,3"]) == 2
    assert "robot start (-1, 0) is outside the 6x4 map" in capsys.readouterr().err


def test_max_moves_1_plays_exactly_one_move(world, capsys) -> None:
    assert main(["run", *world, "--max-moves", "1", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["moves"] == 1


def test_a_scenarios_code_runs_only_with_allow_code(tmp_path: Path, capsys) -> None:
    (tmp_path / "student.py").write_text(Path(faulty.__file__).read_text())
    scenario = tmp_path / "s.toml"
    scenario.write_text('[map]\ninline = "...."\n[robot]\nstart = [0, 0]\n[target]\n'
                        'start = [3, 0]\npolicy = "stationary"\n'
                        '[planner]\nname = "student.py:Good"\n')
    assert main(["run", "--scenario", str(scenario), "--json"]) == 2
    err = capsys.readouterr().err
    assert f"runs the Python file {tmp_path / 'student.py'}" in err and "--allow-code" in err
    # resolved against the scenario's folder, wherever the command runs
    assert main(["run", "--scenario", str(scenario), "--json", "--allow-code"]) == 0
    assert json.loads(capsys.readouterr().out)["caught"]
    # a planner named on the command line replaces the scenario's: nothing of it runs
    assert main(["run", "--scenario", str(scenario), "--json", "--planner", "greedy"]) == 0


SCENARIO = ('[map]\ninline = "...."\n[robot]\nstart = [0, 0]\n[target]\nstart = [3, 0]\n'
            '{target}[planner]\nname = "{planner}"\n{params}[episode]\nseed = {seed}\n')


@pytest.mark.parametrize(("target", "planner", "params", "seed", "message"), [
    ("", "greedy", "", -1, "s.toml: [episode] seed must be 0 or more, got -1"),
    ('policy = "scripted"\npath = [[1, 0], [[2, 0]]]\n', "greedy", "", 0,
     "s.toml: [target] target policy 'scripted': path cell 2 must be [x, y] with whole "
     "numbers, got '[[2, 0]]'"),
    ("", "astar", "epsilon = inf\n", 0,
     "parameter 'epsilon' of 'astar' must be a finite number, got inf"),
    ("", "astar", "epsilon = nan\n", 0, "parameter 'epsilon' of 'astar' must be a number"),
    ("", "limited-astar", "n = -5\n", 0, "planner 'limited-astar': n must be positive, got -5"),
    ("", "nope", "", 0, "unknown planner 'nope'"),
], ids=["seed", "nested path", "epsilon inf", "epsilon nan", "negative n", "unknown"])
@pytest.mark.parametrize("command", ["run", "oracle"])
def test_a_scenario_is_checked_the_same_way_by_every_command(
        tmp_path: Path, capsys, command: str, target: str, planner: str, params: str,
        seed: int, message: str) -> None:
    path = tmp_path / "s.toml"
    path.write_text(SCENARIO.format(target=target, planner=planner, params=params, seed=seed))
    assert main([command, "--scenario", str(path)]) == 2
    (line,) = capsys.readouterr().err.splitlines()
    assert line.startswith(f"intercept {command}: error: ") and message in line


def test_saving_over_a_read_only_file_needs_force(world, tmp_path: Path, capsys) -> None:
    kept = tmp_path / "kept.txt"
    kept.write_text("0 0\n")
    kept.chmod(0o444)
    assert main(["convert", world[1], str(kept)]) == 2
    assert capsys.readouterr().err == (f"intercept convert: error: {kept}: the file is "
                                       "read-only; not replaced\n")
    assert kept.read_text() == "0 0\n"
    assert main(["convert", world[1], str(kept), "--force"]) == 0
    assert kept.read_text() == MAP and kept.stat().st_mode & 0o777 == 0o444


def test_odd_file_names_are_printed_escaped(tmp_path: Path, capsys) -> None:
    odd = tmp_path / "new\nline\x1b[2J.txt"
    odd.write_text("0 2\n")
    assert main(["convert", str(odd), str(tmp_path / "out.txt")]) == 2
    (line,) = capsys.readouterr().err.splitlines()
    assert "\x1b" not in line and f"{str(odd)!r}:1: value '2' is not 0 or 1" in line
    (tmp_path / "ok.txt").write_text(MAP)
    assert main(["convert", str(tmp_path / "ok.txt"), str(odd)]) == 0
    assert capsys.readouterr().out == f"wrote {str(odd)!r} (6x4, 1 obstacles)\n"


def test_a_long_quoted_value_gives_a_readable_line(tmp_path: Path, capsys) -> None:
    path = tmp_path / "s.toml"
    path.write_text(SCENARIO.format(target="", planner="x" * 100_000, params="", seed=0))
    assert main(["run", "--scenario", str(path)]) == 2
    (line,) = capsys.readouterr().err.splitlines()
    assert len(line) < 1100 and line.endswith("characters)")


RANDOM_SCENE = ["--suite", "random", "--size", "5x5", "--count", "1"]


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        # found by auditing every command with bad input: each was exit 0 or 1, a raw errno, a
        # misleading "does not exist", or a run that went ahead and failed only at its end
        (["planners", "nosuch"], "unknown planner 'nosuch'"),
        (["check", "{d}/missing.py:Planner"], "planner file {d}/missing.py does not exist"),
        (["check", "{d}/folder.py:Planner"], "planner file {d}/folder.py is a folder, not a file"),
        (["run", "--map", "{d}/file.txt", "--robot", "0,0", "--target", "5,3", "--planner",
          "{d}/folder.py:Planner"], "planner file {d}/folder.py is a folder, not a file"),
        (["handout", "{d}/folder.md"], "lesson file {d}/folder.md is a folder, not a file"),
        (["bench", *RANDOM_SCENE, "--out", "{d}/file.txt"],
         "argument --out: {d}/file.txt is a file, not a folder"),
        (["sweep", *RANDOM_SCENE, "--out", "{d}/file.txt/out"],
         "argument --out: {d}/file.txt is a file, not a folder, so {d}/file.txt/out cannot be "
         "made"),
        (["grade", "{d}/subs", "--out", "{d}/file.txt"],
         "argument --out: {d}/file.txt is a file, not a folder"),
        (["grade", "{d}/subs", "--scene-file", "{d}/missing.toml"],
         "{d}/missing.toml: no such file"),
        (["grade", "{d}/subs", "--scene-file", "{d}/folder.md"],
         "{d}/folder.md: is a directory, not a file"),
        (["handout", "{d}/binary.bin"], "{d}/binary.bin: cannot read: not UTF-8 text"),
        (["grade", "{d}/subs", "--scene-file", "{d}/binary.bin"],
         "{d}/binary.bin: not a scenes file: not UTF-8 text"),
        (["sweep", *RANDOM_SCENE, "--planner", "limited-astar", "--param", "n",
          "--values", "3,-5", "--out", "{d}/out"],
         "planner 'limited-astar': n must be positive, got -5"),
        # these drew start pairs for ever
        (["bench", "--suite", "pairs", "--maps", "{d}/tiny.txt", "--count", "1", "--no-oracle"],
         "{d}/tiny.txt: no start pair more than two cells apart in 1000 draws"),
        (["bench", "--suite", "random", "--size", "2x2", "--density", "0.99", "--no-oracle"],
         "no 2x2 map of density 0.99 in 1000 draws had two connected free cells"),
        (["oracle", "--upper-bound-moves", "-1"],
         "argument --upper-bound-moves: expected a whole number of at least 0, got '-1'"),
        (["bench", "--suite", "random", "--size", "-3x4"],
         "--size: expected WIDTHxHEIGHT such as 64x48, or one number for a square, got '-3x4'"),
    ],
)
def test_bad_files_and_values_are_one_line(tmp_path: Path, capsys, argv, message) -> None:
    for folder in ("folder.py", "folder.md", "subs"):
        (tmp_path / folder).mkdir()
    (tmp_path / "subs" / "alice.py").write_text("")
    (tmp_path / "file.txt").write_text(MAP)
    (tmp_path / "tiny.txt").write_text("0 0 0\n0 1 0\n0 0 0\n")
    (tmp_path / "binary.bin").write_bytes(bytes(range(256)) * 4)
    assert main([part.format(d=tmp_path) for part in argv]) == 2
    (line,) = capsys.readouterr().err.splitlines()
    assert line.startswith(f"intercept {argv[0]}: error: ") and message.format(d=tmp_path) in line
    assert not (tmp_path / "out").exists()  # nothing ran


def test_serve_refuses_an_address_it_cannot_listen_on(capsys, monkeypatch) -> None:
    import socket

    def unknown(*_: object, **__: object) -> None:
        raise socket.gaierror(socket.EAI_NONAME, "Name or service not known")

    monkeypatch.setattr(socket, "getaddrinfo", unknown)
    assert main(["serve", "--host", "no.such.host"]) == 2
    assert capsys.readouterr().err == ("intercept serve: error: --host no.such.host: not an "
                                       "address to listen on (Name or service not known)\n")
