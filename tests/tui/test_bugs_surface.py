"""A bug inside a terminal action is not dressed up as a user's mistake: the controllers turn only
the project's own errors (InterceptError) into their messages; anything else reaching the app is
told as a bug in one line while the app plays on, and with --debug escapes with its traceback."""

from __future__ import annotations

import pytest
from textual.pilot import Pilot
from tui_helpers import error_messages, play, until

from planners.maps.builtin import builtin_scenario
from tui.app import InterceptApp


def test_an_internal_value_error_while_resizing_is_not_a_notice(
        app: InterceptApp, monkeypatch: pytest.MonkeyPatch) -> None:
    def broken(width: int, height: int) -> None:
        raise ValueError("bug: operands could not be broadcast")

    escaped: list[BaseException] = []

    async def script(pilot: Pilot) -> None:
        app.controllers["edit"].resize("sixty")
        await pilot.pause()
        assert any("WIDTHxHEIGHT" in m for m in error_messages(app))
        monkeypatch.setattr(app.editor, "resize", broken)
        try:
            app.controllers["edit"].resize("60x30")
        except ValueError as error:
            escaped.append(error)
        await pilot.pause()
        assert not any("bug" in m for m in error_messages(app))

    play(app, script)
    assert len(escaped) == 1 and "bug" in str(escaped[0])


def test_an_internal_value_error_while_loading_is_not_a_notice(
        app: InterceptApp, monkeypatch: pytest.MonkeyPatch, tmp_path) -> None:
    def broken(path, allow_code: bool = False) -> None:
        raise ValueError("bug: invalid literal")

    escaped: list[BaseException] = []

    async def script(pilot: Pilot) -> None:
        monkeypatch.setattr(app.session, "load", broken)
        try:
            app.controllers["edit"].load(str(tmp_path / "map.txt"))
        except ValueError as error:
            escaped.append(error)
        await pilot.pause()
        assert not any("bug" in m for m in error_messages(app))

    play(app, script)
    assert len(escaped) == 1


def _break_handle(app: InterceptApp, monkeypatch: pytest.MonkeyPatch) -> None:
    def broken(action: str, *args: object) -> None:
        raise ValueError("operands could not be broadcast")

    monkeypatch.setattr(app.controllers["watch"], "handle", broken)


def test_a_bug_in_a_key_action_is_shown_as_a_bug_and_the_app_plays_on(
        app: InterceptApp, monkeypatch: pytest.MonkeyPatch) -> None:
    async def script(pilot: Pilot) -> None:
        _break_handle(app, monkeypatch)
        await pilot.press("space")
        await pilot.pause()
        assert error_messages(app)[-1] == (
            "internal error (a bug in Intercept): ValueError: operands could not be "
            "broadcast — run with --debug for the traceback")
        assert app.is_running
        await pilot.press("e")  # and the app still takes keys: edit mode
        await pilot.pause()
        assert app.mode == "edit"

    play(app, script)


def test_with_debug_a_bug_in_a_key_action_escapes_with_its_traceback(
        monkeypatch: pytest.MonkeyPatch) -> None:
    app = InterceptApp(builtin_scenario(), debug=True)
    escaped: list[BaseException] = []

    async def script(pilot: Pilot) -> None:
        _break_handle(app, monkeypatch)
        try:
            app.action_act("play")
        except ValueError as error:
            escaped.append(error)
        assert not any("internal error" in m for m in error_messages(app))

    play(app, script)
    assert len(escaped) == 1 and "broadcast" in str(escaped[0])


def test_a_bug_in_the_timers_tick_is_told_once_and_the_app_plays_on(
        app: InterceptApp, monkeypatch: pytest.MonkeyPatch) -> None:
    def broken(seconds: float) -> bool:
        raise ValueError("operands could not be broadcast")

    async def script(pilot: Pilot) -> None:
        monkeypatch.setattr(app.controllers["watch"], "tick", broken)
        await until(pilot, lambda: bool(error_messages(app)))
        await pilot.pause(0.3)  # several more ticks, each raising
        assert error_messages(app) == [
            "internal error (a bug in Intercept): ValueError: operands could not be "
            "broadcast — run with --debug for the traceback"]
        assert app.is_running
        await pilot.press("e")  # and the app still takes keys: edit mode
        await pilot.pause()
        assert app.mode == "edit"

    play(app, script)
