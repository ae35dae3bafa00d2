"""The terminal app's pictures: a PNG of the map, a GIF of the episode (written off the UI
thread), and Textual's SVG screenshot, all in the working directory (the served folder under
``intercept serve``, where the browser downloads a copy too)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from textual import work

from game.engine.controllers.base import EpisodeController
from game.engine.replay import Replay
from planners.errors import InterceptError
from tui.export import export_path, save_episode_gif, save_scene_png, screenshot_directory


class Pictures:
    """The export actions of :class:`tui.app.InterceptApp` (mixed into it)."""

    def action_export_png(self) -> None:
        app: Any = self
        try:
            path = save_scene_png(app.scene(), app.current_theme.dark,
                                  export_path(app.session.map_name, ".png", app.session.root))
        except (OSError, InterceptError) as error:
            app.tell(f"PNG not saved: {self._export_error(error, 'the PNG')}", error=True)
            return
        self._saved(path, "PNG")

    def action_export_gif(self, searches: bool = False) -> None:
        app: Any = self
        control = app.control
        if not isinstance(control, EpisodeController):
            app.tell("GIFs record an episode: switch to watch, evade or race first", error=True)
            return
        try:
            replay = Replay.of(control.episode, searches)
        except (RuntimeError, InterceptError) as error:
            app.tell(f"GIF not saved: {error}", error=True)
            return
        app.tell("Writing the GIF" + (" with each move's search" if searches else "") + "...")
        self._write_gif(replay, export_path(app.session.map_name, ".gif", app.session.root),
                        app.current_theme.dark)

    def action_export_gif_searches(self) -> None:
        self.action_export_gif(True)

    @work(thread=True, group="export")
    def _write_gif(self, replay: Replay, path: Path, dark: bool) -> None:
        """Off the UI thread: a long episode makes up to a couple of hundred pictures (and
        runs its searches again for the searches' GIF)."""
        app: Any = self
        try:
            frames = save_episode_gif(replay, dark, path)
        except (OSError, InterceptError) as error:
            app.call_from_thread(app.tell, f"GIF not saved: {self._export_error(error, path.name)}",
                                 True)
            return
        app.call_from_thread(self._saved, path, "GIF", f" ({frames} frames)")

    def _saved(self, path: Path, kind: str, detail: str = "") -> None:
        """Say where the picture went; in a browser (``intercept serve``) the user is not at
        the server's folder, so the browser downloads a copy too."""
        app: Any = self
        shown = path.relative_to(app.session.root) if app.session.root else path
        app.tell(f"Saved {shown}{detail}")
        if app.is_web:
            app.deliver_binary(path, save_filename=path.name)

    def _export_error(self, error: Exception, name: str) -> str:
        """A picture not written; when served, without the server's folders in it."""
        app: Any = self
        if not app.serving:
            return str(error)
        reason = getattr(error, "strerror", None)
        return f"{name} could not be written" + (f" ({reason})" if reason else "")

    def deliver_screenshot(self, filename: str | None = None, path: str | None = None,
                           time_format: str | None = None) -> str | None:
        """Textual's SVG screenshot, saved in the working directory like the other pictures
        (its default, ~/Downloads, fails when that folder does not exist)."""
        return super().deliver_screenshot(  # type: ignore[misc]
            filename, path or screenshot_directory(), time_format)
