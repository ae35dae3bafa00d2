"""The terminal app with untrusted files and planners: a scenario's code runs only after the
user says yes (and never when served), served sessions stay inside their folder, ask before
overwriting and show no file contents, and a faulty plug-in never freezes the app."""

from __future__ import annotations

from pathlib import Path

import pytest
from textual.pilot import Pilot

from game.engine import planner_output
from game.engine.guard import Limits
from planners.maps.builtin import builtin_scenario
from tests.data.planners import faulty
from tests.tui.tui_helpers import error_messages, frozen_app, messages, play
from tui.screens import ConfirmScreen

FAULTY = Path(faulty.__file__)
SCENARIO = ('[map]\ninline = """\n......\n......\n"""\n[robot]\nstart = [0, 0]\n'
            '[target]\nstart = [5, 1]\n[planner]\nname = "{spec}"\n')


def test_a_scenario_naming_code_asks_first(tmp_path: Path) -> None:
    path = tmp_path / "s.toml"
    path.write_text(SCENARIO.format(spec=f"{FAULTY}:Good"))
    app = frozen_app(builtin_scenario())

    async def script(pilot: Pilot) -> None:
        app.controllers["edit"].load(str(path))
        await pilot.pause()
        assert isinstance(app.screen, ConfirmScreen)
        await pilot.press("n")
        assert app.session.planner_name == "limited-astar"
        app.controllers["edit"].load(str(path))
        await pilot.pause()
        await pilot.press("y")
        await pilot.pause()
        assert app.session.planner_name == f"{FAULTY}:Good", error_messages(app)

    play(app, script)


def test_a_served_session_stays_in_its_folder(tmp_path: Path) -> None:
    (tmp_path / "served").mkdir()
    root = tmp_path / "served"
    secret = tmp_path / "secret.txt"
    secret.write_text("root:$6$hash:19000:0:99999:7:::\n")
    (root / "bad.txt").write_text("root:$6$hash:19000\n")
    (root / "code.toml").write_text(SCENARIO.format(spec=f"{FAULTY}:Good"))
    (root / "kept.txt").write_text("0 0\n0 0\n")
    app = frozen_app(builtin_scenario(), root=root)

    async def script(pilot: Pilot) -> None:
        for path in (str(secret), "../secret.txt", ".hidden.txt"):
            app.controllers["edit"].load(path)
            app.controllers["edit"].save(path)
        app.controllers["edit"].load("bad.txt")  # inside, but unreadable: the message quotes nothing of it
        app.controllers["edit"].load("code.toml")  # no question for a visitor: refused
        await pilot.pause()
        messages = error_messages(app)
        assert not any("$6$" in m for m in messages)
        assert not any(str(root) in m for m in messages)  # the server's folder is not shown
        assert sum("only files inside" in m for m in messages) == 4
        assert sum("hidden files" in m for m in messages) == 2
        assert any("names planner code" in m for m in messages)
        assert not isinstance(app.screen, ConfirmScreen) and not (root / ".hidden.txt").exists()
        app.controllers["edit"].save("kept.txt")
        await pilot.pause()
        assert isinstance(app.screen, ConfirmScreen)  # overwrite? asks first
        await pilot.press("n")
        assert (root / "kept.txt").read_text() == "0 0\n0 0\n"

    play(app, script)


def test_a_sleeping_plug_in_does_not_freeze_the_app(tmp_path: Path) -> None:
    scenario = builtin_scenario().with_planner(f"{FAULTY}:Sleeps")
    app = frozen_app(scenario, limits=Limits(seconds=0.5))

    async def script(pilot: Pilot) -> None:
        await pilot.press("space")  # play: the timer's ticks return while the worker sleeps
        for _ in range(100):
            await pilot.pause(0.05)
            if app.episode.finished:
                break
        assert "too slow: no answer within 0.5 s" in app.episode.ending.reason

    play(app, script)


def test_a_plug_in_s_prints_go_to_a_log_the_app_names(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capfd: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(planner_output, "_log", None)
    log = planner_output.send_to_log(tmp_path / "planners.log")
    scenario = builtin_scenario().with_planner(f"{FAULTY}:Prints")
    app = frozen_app(scenario, limits=Limits(seconds=5))

    async def script(pilot: Pilot) -> None:
        await pilot.press("space")
        for _ in range(200):
            await pilot.pause(0.05)
            if log.read_text():
                break
        assert f"The plug-in's prints go to {log}" in messages(app)

    play(app, script)
    assert log.read_text().startswith("debug output from the student's planner\n")
    assert "debug output" not in "".join(capfd.readouterr())
