"""``intercept serve`` end to end in a real headless browser: the page loads, a key press plays
a move and the grid changes.

Chromium is driven through its own remote debugging protocol (CDP over a websocket, with
aiohttp's client). Without a Chromium this test is skipped with the reason, except under CI
(``CI=true``), where .ci/run installs one and a missing browser is a failure.
"""

from __future__ import annotations

import asyncio
import base64
import contextlib
import io
import itertools
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time
from collections.abc import AsyncIterator, Iterator
from pathlib import Path
from typing import Any

import pytest

aiohttp = pytest.importorskip("aiohttp")
from PIL import Image, ImageChops  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
BROWSERS = ("chromium", "chromium-browser", "google-chrome")
CHROMIUM_FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                  "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--window-size=1280,800")
WAIT = 90.0  # seconds before giving up on the browser or the server (not a speed test)


def _chromium() -> str:
    for name in BROWSERS:
        path = shutil.which(name)
        if path:
            return path
    reason = f"no Chromium found ({', '.join(BROWSERS)}); apt-get install chromium"
    if os.environ.get("CI", "").lower() == "true":
        pytest.fail(reason)
    pytest.skip(reason)


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def _wait_for(check: Any, what: str) -> Any:
    deadline = time.monotonic() + WAIT
    while time.monotonic() < deadline:
        result = check()
        if result:
            return result
        time.sleep(0.2)
    raise AssertionError(f"gave up waiting for {what}")


def _stop(process: subprocess.Popen[bytes]) -> None:
    """End a process this test started, and its children (its own process group)."""
    if process.poll() is None:
        os.killpg(process.pid, signal.SIGTERM)
        try:
            process.wait(10)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()


def _serve(tmp_path: Path, *options: str) -> Iterator[str]:
    """``intercept serve`` in ``tmp_path``; yields the address it printed (with its token)."""
    port = _free_port()
    env = {**os.environ, "PYTHONPATH": str(ROOT), "INTERCEPT_SCORES": str(tmp_path / "s.json")}
    log = open(tmp_path / "serve.log", "wb")  # noqa: SIM115 (closed below)
    process = subprocess.Popen(
        [sys.executable, "-m", "intercept", "serve", "--host", "127.0.0.1", "--port", str(port),
         *options],
        cwd=tmp_path, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)

    def printed_address() -> str | None:
        text = (tmp_path / "serve.log").read_text()
        assert process.poll() is None, text
        with socket.socket() as probe:
            if probe.connect_ex(("127.0.0.1", port)) != 0:
                return None
        found = re.search(r"Serving Intercept on (\S+)", text)
        return found[1] if found else None

    try:
        yield _wait_for(printed_address, "intercept serve to listen")
    finally:
        _stop(process)
        log.close()


@pytest.fixture
def server(tmp_path: Path) -> Iterator[str]:
    yield from _serve(tmp_path)


@pytest.fixture
def devtools(tmp_path: Path) -> Iterator[int]:
    """A headless Chromium with a fresh profile; yields its remote debugging port."""
    binary = _chromium()
    profile = tmp_path / "profile"
    process = subprocess.Popen(
        [binary, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", "--remote-debugging-port=0",
         "about:blank"],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    active = profile / "DevToolsActivePort"
    try:
        port = _wait_for(lambda: active.exists() and active.read_text().split("\n")[0],
                         "Chromium's DevTools port")
        yield int(port)
    finally:
        _stop(process)


class Page:
    """The few DevTools calls this test needs, over one page's websocket."""

    def __init__(self, socket_: Any) -> None:
        self.socket = socket_
        self.ids = itertools.count(1)

    async def call(self, method: str, **params: Any) -> dict[str, Any]:
        number = next(self.ids)
        await self.socket.send_json({"id": number, "method": method, "params": params})
        while True:  # events in between are not needed
            message = await self.socket.receive_json()
            if message.get("id") == number:
                assert "error" not in message, message
                return message.get("result", {})

    async def evaluate(self, expression: str) -> Any:
        result = await self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        return result["result"].get("value")

    async def grid_picture(self) -> Image.Image:
        """The left half of the page, where the grid is."""
        shot = await self.call("Page.captureScreenshot", format="png")
        image = Image.open(io.BytesIO(base64.b64decode(shot["data"]))).convert("RGB")
        return image.crop((0, 40, image.width // 2, image.height - 40))

    async def until(self, check: Any, what: str) -> Any:
        deadline = time.monotonic() + WAIT
        while time.monotonic() < deadline:
            result = await check()
            if result:
                return result
            await asyncio.sleep(0.3)
        raise AssertionError(f"gave up waiting for {what}")

    async def press(self, key: str) -> None:
        code = ord(key.upper())
        for kind in ("keyDown", "keyUp"):
            await self.call("Input.dispatchKeyEvent", type=kind, key=key, text=key,
                            code=f"Key{key.upper()}", windowsVirtualKeyCode=code)


@contextlib.asynccontextmanager
async def _browser_tab(devtools_port: int, url: str) -> AsyncIterator[Page]:
    """Chromium's open tab, driven over its DevTools socket, sent to ``url``."""
    async with aiohttp.ClientSession() as http:
        async with http.get(f"http://127.0.0.1:{devtools_port}/json/list") as response:
            targets = await response.json()
        [page_target] = [t for t in targets if t["type"] == "page"][:1]
        async with http.ws_connect(page_target["webSocketDebuggerUrl"], max_msg_size=0) as ws:
            page = Page(ws)
            await page.call("Page.enable")
            await page.call("Page.navigate", url=url)
            yield page


async def _play_one_move(devtools_port: int, url: str) -> None:
    async with _browser_tab(devtools_port, url) as page:
        await page.until(lambda: page.evaluate(
            "document.body !== null && document.body.classList.contains('-first-byte')"),
            "the app's first bytes in the page")

        async def settled() -> Image.Image | None:
            """The grid once it is drawn (several colours) and no longer changing."""
            first = await page.grid_picture()
            await asyncio.sleep(1.0)
            second = await page.grid_picture()
            drawn = len(second.getcolors(1 << 24)) > 3
            still = ImageChops.difference(first, second).getbbox() is None
            return second if drawn and still else None

        before = await page.until(settled, "the grid to be drawn and still")
        await page.evaluate("document.querySelector('.xterm-helper-textarea')?.focus()")
        await page.press("m")

        async def changed() -> bool:
            after = await page.grid_picture()
            return ImageChops.difference(before, after).getbbox() is not None

        await page.until(changed, "the grid to change after the key m")


def test_serve_in_a_headless_browser_plays_a_move_on_a_key(server: str, devtools: int) -> None:
    asyncio.run(_play_one_move(devtools, server))


# A page of another site (here: another port on the same machine), trying the served WebSocket
# with the token (as if it had leaked), without it, and reading the page without the token.
HOSTILE_PAGE = """<!DOCTYPE html><html><body><script>
function attempt(url) {
  return new Promise(done => {
    const socket = new WebSocket(url);
    socket.onopen = () => { done("open"); socket.close(); };
    socket.onerror = () => done("refused");
  });
}
</script></body></html>
"""


def _page_server(folder: Path) -> Iterator[str]:
    folder.mkdir()
    (folder / "hostile.html").write_text(HOSTILE_PAGE)
    port = _free_port()
    process = subprocess.Popen(
        [sys.executable, "-m", "http.server", str(port), "--bind", "127.0.0.1"], cwd=folder,
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)

    def listening() -> bool:
        with socket.socket() as probe:
            return probe.connect_ex(("127.0.0.1", port)) == 0

    try:
        _wait_for(listening, "the other site's server")
        yield f"http://127.0.0.1:{port}/hostile.html"
    finally:
        _stop(process)


async def _attempts_from(devtools_port: int, page_url: str, sockets: list[str]) -> list[str]:
    async with _browser_tab(devtools_port, page_url) as page:
        await page.until(lambda: page.evaluate("typeof attempt === 'function'"),
                         "the other site's page")
        results = []
        for url in sockets:
            answer = await page.call("Runtime.evaluate", expression=f"attempt({url!r})",
                                     awaitPromise=True, returnByValue=True)
            results.append(answer["result"]["value"])
        return results


def test_a_page_of_another_site_cannot_open_a_session(
        tmp_path: Path, server: str, devtools: int) -> None:
    token = server.split("token=")[1]
    websocket = server.replace("http://", "ws://").split("?")[0]
    hostile = _page_server(tmp_path / "site")
    page_url = next(hostile)
    try:
        results = asyncio.run(_attempts_from(devtools, page_url, [
            f"{websocket}ws/{token}", f"{websocket}ws", f"{websocket}ws/guess"]))
    finally:
        hostile.close()
    assert results == ["refused", "refused", "refused"]
    assert "Traceback" not in (tmp_path / "serve.log").read_text()


@pytest.fixture
def one_session_server(tmp_path: Path) -> Iterator[str]:
    yield from _serve(tmp_path, "--max-sessions", "1")


async def _probe(address: str) -> dict[str, Any]:
    """What a program (not a browser) gets from the server, asking in various ways."""
    base, token = address.split("?token=")
    origin = base.rstrip("/")
    websocket = f"{origin.replace('http://', 'ws://')}/ws/{token}"
    seen: dict[str, Any] = {}
    async with aiohttp.ClientSession() as http:
        for name, url in [("page", address), ("no token", base), ("wrong token", f"{base}?token=x"),
                          ("plain GET of the socket", websocket.replace("ws://", "http://")),
                          ("static listing", f"{origin}/static/")]:
            async with http.get(url) as response:
                seen[name] = response.status
        for name, headers in [("evil origin", {"Origin": "http://evil.example"}),
                              ("another port", {"Origin": "http://127.0.0.1:1"})]:
            try:
                async with http.ws_connect(websocket, headers=headers):
                    seen[name] = "open"
            except aiohttp.WSServerHandshakeError as error:
                seen[name] = error.status
        async with http.ws_connect(f"{websocket}?width=80&height=24",
                                   headers={"Origin": origin}) as first:
            seen["first session"] = "open"
            try:
                async with http.ws_connect(websocket, headers={"Origin": origin}):
                    seen["second session"] = "open"
            except aiohttp.WSServerHandshakeError as error:
                seen["second session"] = error.status
            await first.close()
    return seen


def test_the_server_takes_only_its_own_page_and_caps_sessions(
        tmp_path: Path, one_session_server: str) -> None:
    seen = asyncio.run(_probe(one_session_server))
    assert seen == {"page": 200, "no token": 403, "wrong token": 403,
                    "plain GET of the socket": 400, "static listing": 403,
                    "evil origin": 403, "another port": 403,
                    "first session": "open", "second session": 503}
    log = (tmp_path / "serve.log").read_text()
    assert "Traceback" not in log and "refused a session: 1 are open" in log
