"""Atomic saves keep what the user set up: the file's mode, symbolic links; they clean up after
saves that were killed and never leave a half-written file."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from planners.maps.atomic import SaveError, write_atomically


def mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


def test_a_save_keeps_the_files_mode(tmp_path: Path) -> None:
    path = tmp_path / "map.txt"
    path.write_text("old")
    path.chmod(0o640)
    write_atomically(path, b"new")
    assert path.read_bytes() == b"new" and mode(path) == 0o640


def test_a_new_file_gets_the_umask_mode_not_0600(tmp_path: Path) -> None:
    old = os.umask(0o022)
    try:
        write_atomically(tmp_path / "new.txt", b"x")
    finally:
        os.umask(old)
    assert mode(tmp_path / "new.txt") == 0o644


def test_a_save_writes_through_a_symbolic_link(tmp_path: Path) -> None:
    (tmp_path / "real.txt").write_text("old")
    (tmp_path / "link.txt").symlink_to("real.txt")
    write_atomically(tmp_path / "link.txt", b"new")
    assert (tmp_path / "link.txt").is_symlink()
    assert (tmp_path / "real.txt").read_bytes() == b"new"


def test_temporaries_of_killed_saves_are_removed_and_live_ones_kept(tmp_path: Path) -> None:
    dead = tmp_path / ".map.txt.999999999.abc.partial"  # no such process
    live = tmp_path / f".map.txt.{os.getppid()}.def.partial"  # a running process
    other = tmp_path / ".other.txt.999999999.abc.partial"
    for path in (dead, live, other):
        path.write_text("partial")
    write_atomically(tmp_path / "map.txt", b"x")
    assert not dead.exists() and live.exists() and other.exists()


def test_saving_over_a_folder_is_a_one_line_error(tmp_path: Path) -> None:
    (tmp_path / "dir.txt").mkdir()
    with pytest.raises(SaveError, match="not a regular file"):
        write_atomically(tmp_path / "dir.txt", b"x")
