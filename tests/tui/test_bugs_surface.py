"""A bug inside a terminal action is not dressed up as a notice: only the project's own errors
(InterceptError) become one; anything else escapes with its traceback."""

from __future__ import annotations

import pytest
from textual.pilot import Pilot
from tui_helpers import error_messages, play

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
