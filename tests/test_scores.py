"""Best scores per map survive a restart and only improve."""

import os
import stat
from pathlib import Path

import numpy as np

from game.engine.scores import ENV_VAR, ScoreBook, default_path, map_key


def test_best_scores_are_kept_per_map(tmp_path):
    path = tmp_path / "scores.json"
    book = ScoreBook(path)
    key = map_key("arena", np.zeros((3, 3), bool))
    assert book.record(key, 10)
    assert not book.record(key, 7)
    assert book.record(key, 12)
    assert ScoreBook(path).best_for(key) == 12


def test_edited_maps_get_their_own_key():
    blocked = np.zeros((3, 3), bool)
    edited = blocked.copy()
    edited[1, 1] = True
    assert map_key("arena", blocked) != map_key("arena", edited)


def test_a_corrupt_file_is_kept_aside_and_the_book_starts_empty(tmp_path):
    path = tmp_path / "scores.json"
    path.write_text("{not json")
    book = ScoreBook(path)
    assert book.best == {} and "not valid JSON" in book.notice
    (aside,) = tmp_path.glob("scores.json.bad-*")
    assert aside.read_text() == "{not json"
    assert book.record("m#1", 5) and ScoreBook(path).best_for("m#1") == 5


def test_an_unwritable_file_keeps_scores_in_memory_and_says_so(tmp_path):
    (tmp_path / "file").write_text("")  # a file where the folder should be (works as root too)
    book = ScoreBook(tmp_path / "file" / "scores.json")
    assert book.record("m#1", 5) and book.best_for("m#1") == 5
    assert book.notice is not None and "scores not saved" in book.notice


def test_a_folder_in_the_files_place_is_left_alone(tmp_path):
    (tmp_path / "scores.json").mkdir()
    book = ScoreBook(tmp_path / "scores.json")
    assert book.record("m#1", 5) and "is not a regular file" in book.notice
    assert (tmp_path / "scores.json").is_dir()


def test_a_device_or_fifo_as_the_scores_file_is_never_renamed_or_written(tmp_path):
    """``--scores /dev/null`` must leave /dev/null alone (it once was set aside as bad)."""
    fifo = tmp_path / "scores.fifo"
    os.mkfifo(fifo)
    book = ScoreBook(fifo)  # reading a FIFO would block: it is not opened at all
    assert book.record("m#1", 5) and "is not a regular file" in book.notice
    assert stat.S_ISFIFO(fifo.stat().st_mode) and list(tmp_path.iterdir()) == [fifo]
    null = ScoreBook(Path(os.devnull))
    assert null.record("m#1", 5) and Path(os.devnull).is_char_device()


def test_an_empty_file_is_an_empty_book(tmp_path):
    (tmp_path / "scores.json").write_text("")
    book = ScoreBook(tmp_path / "scores.json")
    assert book.best == {} and book.notice is None
    assert book.record("m#1", 5) and ScoreBook(tmp_path / "scores.json").best == {"m#1": 5}


def test_the_environment_variable_overrides_the_path(tmp_path, monkeypatch):
    monkeypatch.setenv(ENV_VAR, str(tmp_path / "x.json"))
    assert default_path() == tmp_path / "x.json"
