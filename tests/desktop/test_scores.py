"""Best scores per map survive a restart and only improve."""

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


def test_a_corrupt_file_counts_as_empty(tmp_path):
    path = tmp_path / "scores.json"
    path.write_text("{not json")
    assert ScoreBook(path).best == {}


def test_the_environment_variable_overrides_the_path(tmp_path, monkeypatch):
    monkeypatch.setenv(ENV_VAR, str(tmp_path / "x.json"))
    assert default_path() == tmp_path / "x.json"
