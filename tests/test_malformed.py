"""The corpus of malformed files (tests/data/malformed): each gets its exact one-line message,
from the reader and from `intercept run`, and the files that used to be misread read right.

Special files that cannot live in a repository (a FIFO, /dev/zero, a folder) are made here.
"""

from __future__ import annotations

import gzip
import os
import tomllib
from pathlib import Path

import numpy as np
import pytest

from intercept.cli import main
from planners.maps.files import MapError, read_map
from planners.maps.scenario import ScenarioError, load_scenario

CORPUS = Path(__file__).resolve().parent / "data" / "malformed"
EXPECTED = tomllib.loads((CORPUS / "expected.toml").read_text(encoding="utf-8"))


def expected(table: str, name: str) -> str:
    return EXPECTED[table][name].replace("{dir}", str(CORPUS))


@pytest.fixture
def in_corpus(monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.chdir(CORPUS)
    return CORPUS


def test_every_corpus_file_is_listed() -> None:
    listed = set(EXPECTED["maps"]) | set(EXPECTED["scenarios"]) | set(READ_RIGHT)
    present = {p.name for p in CORPUS.iterdir()} - {"expected.toml", "make_corpus.py"}
    assert present == listed


@pytest.mark.parametrize("name", sorted(EXPECTED["maps"]))
def test_malformed_maps_get_their_message(in_corpus: Path, name: str) -> None:
    with pytest.raises(MapError) as raised:
        read_map(name)
    assert str(raised.value) == expected("maps", name)


@pytest.mark.parametrize("name", sorted(EXPECTED["scenarios"]))
def test_malformed_scenarios_get_their_message(in_corpus: Path, name: str) -> None:
    with pytest.raises(ScenarioError) as raised:
        load_scenario(name)
    assert str(raised.value) == expected("scenarios", name)


@pytest.mark.parametrize(
    ("table", "name"),
    [("maps", name) for name in sorted(EXPECTED["maps"])]
    + [("scenarios", name) for name in sorted(EXPECTED["scenarios"])],
)
def test_the_cli_reports_the_same_line(in_corpus: Path, capsys: pytest.CaptureFixture[str],
                                       table: str, name: str) -> None:
    world = ["--map", name, "--robot", "0,0", "--target", "1,0"] if table == "maps" else [
        "--scenario", name]
    assert main(["run", *world]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err == f"intercept run: error: {expected(table, name)}\n"


READ_RIGHT = {
    # file -> obstacles [x][y]
    "grey16_dark.png": [[0, 1], [0, 0], [0, 0]],  # 16-bit grey: the dark pixel is a wall
    "transparent.png": [[0, 0], [0, 0], [1, 0]],  # transparent pixels are free
    "lone_cr.txt": [[0, 0, 1], [0, 0, 0]],  # CR alone ends a line, in the fast reader too
}


@pytest.mark.parametrize("name", sorted(READ_RIGHT))
def test_files_once_misread_read_right(name: str) -> None:
    assert read_map(CORPUS / name).astype(int).tolist() == READ_RIGHT[name]


def test_special_files_are_refused_without_hanging(tmp_path: Path) -> None:
    fifo = tmp_path / "pipe.txt"
    os.mkfifo(fifo)
    for path in (fifo, Path("/dev/zero")):
        with pytest.raises(MapError, match="not a regular file"):
            read_map(path)
        with pytest.raises(ScenarioError, match="not a regular file"):
            load_scenario(path)
    with pytest.raises(MapError, match="is a directory"):
        read_map(tmp_path)


def test_a_big_plain_file_is_refused_before_it_is_read(tmp_path: Path) -> None:
    big = tmp_path / "big.txt"
    with open(big, "wb") as handle:
        handle.truncate(300 * 1024 * 1024)  # sparse: no disk used
    with pytest.raises(MapError, match="more than the 256 MB limit"):
        read_map(big)


def test_the_fast_and_careful_course_readers_agree_on_line_endings() -> None:
    from planners.maps.course_text import _parse_course_slowly, parse_course

    for data in (b"0 1\r\n1 0\r\n", b"0 1\r1 0\r", b"0 1\n1 0\r", b"0 1\r\r\n1 0\n"):
        assert np.array_equal(parse_course(data), _parse_course_slowly(data, "<map>")), data


def _gzip_rows(path: Path, row: bytes, rows: int) -> Path:
    with gzip.open(path, "wb", compresslevel=1) as handle:
        for _ in range(rows):
            handle.write(row)
    return path


@pytest.mark.parametrize(("name", "row", "rows", "message"), [
    # the fixed-layout fast path once skipped the check (127 million cells, 1.3 GB)
    ("fixed.txt.gz", b"0 " * 11999 + b"0\n", 10600, "at least 4195 x 12000"),
    # the careful reader once parsed all of it first (13-20 s, 1.3 GB)
    ("spelled.txt.gz", b"0.0 " * 8399 + b"0.0\n", 6250, "at least 5992 x 8400"),
    ("plain.txt", b"0 " * 7999 + b"0\n", 6260, "6260 x 8000"),
], ids=["fixed layout .gz", "spelled .gz", "plain"])
def test_oversized_course_text_is_refused_from_its_first_rows(
        tmp_path: Path, name: str, row: bytes, rows: int, message: str) -> None:
    path = tmp_path / name
    if name.endswith(".gz"):
        _gzip_rows(path, row, rows)
    else:
        path.write_bytes(row * rows)
    with pytest.raises(MapError) as raised:
        read_map(path)
    assert str(raised.value) == f"{path}: {message} is more than the 50000000 cell limit"


def test_a_utf8_bom_is_skipped_in_every_text_format(tmp_path: Path) -> None:
    bom = b"\xef\xbb\xbf"
    (tmp_path / "n.txt").write_bytes(bom + b"0 0\n0 1\n")
    (tmp_path / "s.txt").write_bytes(bom + b"0.0 0\n0 1.0\n")
    (tmp_path / "m.map").write_bytes(bom + b"type octile\nheight 1\nwidth 2\nmap\n.@\n")
    for name in ("n.txt", "s.txt"):
        assert read_map(tmp_path / name).astype(int).tolist() == [[0, 0], [0, 1]]
    assert read_map(tmp_path / "m.map").astype(int).tolist() == [[0], [1]]


def test_quoted_input_is_cut_and_file_names_are_escaped(tmp_path: Path) -> None:
    long_line = tmp_path / "long.txt"
    long_line.write_bytes(b"x" * 10_000_000 + b"\n")
    with pytest.raises(MapError) as raised:
        read_map(long_line)
    assert str(raised.value) == (f"{long_line}:1: {'x' * 60!r}... (10000000 characters) "
                                 "is not a number")
    odd = tmp_path / "a\nb\x1b[31m.txt"
    odd.write_bytes(b"0 2\n")
    with pytest.raises(MapError) as raised:
        read_map(odd)
    assert str(raised.value) == f"{str(odd)!r}:1: value '2' is not 0 or 1"
    assert "\n" not in str(raised.value) and "\x1b" not in str(raised.value)
