"""textual-serve's server, closed to everyone but the person who started it.

A served tab can load and save files, so the server must not be driven by any page that happens
to be open in the same browser, nor by a process that merely finds the port. Three locks, as
notebook servers have them:

- a secret token, made per server and printed at start: the page is served only at
  ``/?token=SECRET`` and the session's WebSocket lives at ``/ws/SECRET``;
- the Origin check: a WebSocket whose ``Origin`` is not the page's own (the address it was
  opened with) is refused, so another site's script cannot open one even with a token;
- a cap on concurrent sessions (each is a terminal app process of its own).

It also answers a plain GET of the WebSocket address with a short 400 instead of a logged
traceback, lists no folder under ``/static/``, and logs without local variables.
"""

from __future__ import annotations

import logging
import secrets
from typing import Any

import aiohttp_jinja2
import jinja2
from aiohttp import web
from textual_serve.server import Server, to_int

DEFAULT_FONT_SIZE = 16  # textual-serve's
DEFAULT_MAX_SESSIONS = 10  # each is a terminal app process of about 64 MB

log = logging.getLogger("intercept.serve")


class GuardedServer(Server):
    """Serves ``command`` (one process per session) behind a token, an Origin check and a cap
    of ``max_sessions`` sessions at once."""

    def __init__(self, command: str, host: str, port: int,
                 max_sessions: int = DEFAULT_MAX_SESSIONS, token: str | None = None,
                 font_size: int | None = None) -> None:
        super().__init__(command, host=host, port=port, title="Intercept")
        self.token = token or secrets.token_urlsafe(24)
        self.font_size = font_size or DEFAULT_FONT_SIZE  # when the address does not ask
        self.max_sessions = max_sessions
        self.sessions = 0

    def application(self) -> web.Application:
        app = web.Application()
        aiohttp_jinja2.setup(app, loader=jinja2.FileSystemLoader(self.templates_path))
        app.add_routes([
            web.get("/", self.page),
            web.get(f"/ws/{self.token}", self.session),
            web.get("/download/{key}", self.handle_download),
            web.static("/static", self.statics_path, show_index=False),
        ])
        return app

    def serve(self, debug: bool = False) -> None:
        """Serve until Ctrl+C (or SIGTERM)."""
        self.debug = debug
        self.initialize_logging()
        web.run_app(self.application(), host=self.host, port=self.port,
                    print=lambda *args: None)

    def initialize_logging(self) -> None:
        """Plain one-line records: no rich traceback with local variables on the console."""
        logging.basicConfig(level=logging.WARNING, format="intercept serve: %(message)s")

    async def page(self, request: web.Request) -> web.StreamResponse:
        """The terminal page, for whoever has the token; its WebSocket on the page's own
        address (so the Origin check holds however the user reached the server)."""
        if not secrets.compare_digest(request.query.get("token", ""), self.token):
            return web.Response(status=403, text="Open the address intercept serve printed when "
                                "it started: it ends with ?token=...\n")
        origin = f"{request.scheme}://{request.host}"
        context: dict[str, Any] = {
            "font_size": to_int(request.query.get("fontsize", ""), self.font_size),
            "app_websocket_url": f"{'wss' if request.secure else 'ws'}://{request.host}"
                                 f"/ws/{self.token}",
            "config": {"static": {"url": f"{origin}/static/"}},
            "application": {"name": self.title},
        }
        return aiohttp_jinja2.render_template("app_index.html", request, context)

    async def session(self, request: web.Request) -> web.StreamResponse:
        """One browser tab's terminal app, if the request is a WebSocket from the page itself
        and a session is free."""
        if request.headers.get("Upgrade", "").lower() != "websocket":
            return web.Response(status=400, text="This address takes a WebSocket.\n")
        origin = request.headers.get("Origin")
        if origin is not None and origin != f"{request.scheme}://{request.host}":
            log.warning("refused a connection from another site's page (Origin %.80r)", origin)
            return web.Response(status=403, text="Connections from other sites are refused.\n")
        if self.sessions >= self.max_sessions:
            log.warning("refused a session: %d are open (--max-sessions)", self.sessions)
            return web.Response(status=503, text=f"{self.sessions} sessions are open already, "
                                "the most this server allows; close one and reload.\n")
        self.sessions += 1
        try:
            return await self.handle_websocket(request)
        finally:
            self.sessions -= 1
