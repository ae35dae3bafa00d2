"""A bug inside a desktop action is not dressed up as a notice: only the project's own errors
(InterceptError) become one, anything else reaches the command line with its traceback."""

import pytest

from game.desktop.modes.edit import EditMode


def _edit_mode(make_app):
    app = make_app(mode=0)
    assert isinstance(app.mode, EditMode)
    return app


def test_a_bad_size_is_a_notice(make_app):
    app = _edit_mode(make_app)
    app.mode.resize("sixty")
    assert app.toast is not None and app.toast[1] and "WIDTHxHEIGHT" in app.toast[0]


def test_an_internal_value_error_while_resizing_is_not_a_notice(make_app, monkeypatch):
    app = _edit_mode(make_app)

    def broken(width: int, height: int) -> None:
        raise ValueError("bug: operands could not be broadcast")

    monkeypatch.setattr(app.session.editor, "resize", broken)
    with pytest.raises(ValueError, match="bug"):
        app.mode.resize("60x30")
    assert app.toast is None or "bug" not in app.toast[0]


def test_an_internal_value_error_while_rebuilding_is_not_a_notice(make_app, monkeypatch):
    app = make_app(mode=1)

    def broken(*args, **kwargs):
        raise ValueError("bug: too many values to unpack")

    monkeypatch.setattr(app.mode.controller, "_new_playback", broken)
    with pytest.raises(ValueError, match="bug"):
        app.mode.controller.rebuild()
