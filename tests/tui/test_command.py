"""``intercept tui``: the app opens on the world the options describe; a bad one fails first."""

from __future__ import annotations

from pathlib import Path

import pytest

from intercept.cli import main
from tui.app import InterceptApp


def test_a_given_world_is_opened(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    opened: list[InterceptApp] = []
    monkeypatch.setattr(InterceptApp, "run", lambda self: opened.append(self))
    world = tmp_path / "w.txt"
    world.write_text("0 0 0 0\n0 1 1 0\n0 0 0 0\n")
    assert main(["tui", "--map", str(world), "--robot", "0,0", "--target", "2,3",
                 "--planner", "astar"]) == 0
    [app] = opened
    assert app.episode.world.robot == (0, 0) and app.episode.world.target == (2, 3)
    assert app.episode.world.grid.shape == (3, 4) and app.session.planner_name == "astar"


def test_a_bad_world_fails_before_the_app_runs(monkeypatch: pytest.MonkeyPatch, tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(InterceptApp, "run", lambda self: pytest.fail("the app ran"))
    assert main(["tui", "--map", str(tmp_path / "missing.txt"), "--robot", "0,0",
                 "--target", "1,1"]) == 2
    assert "missing.txt" in capsys.readouterr().err
