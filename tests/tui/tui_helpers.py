"""Helpers of the terminal app tests (no async test plugin: each test runs its own loop)."""

from __future__ import annotations

import asyncio
from collections.abc import Awaitable, Callable

from textual.pilot import Pilot

from tui.app import InterceptApp

SIZE = (100, 34)


def play(app: InterceptApp, script: Callable[[Pilot], Awaitable[None]],
         size: tuple[int, int] = SIZE) -> None:
    """Run the app headless at ``size`` and drive it with ``script``."""

    async def main() -> None:
        async with app.run_test(size=size) as pilot:
            await pilot.pause()
            await script(pilot)

    asyncio.run(main())


def error_messages(app: InterceptApp) -> list[str]:
    return [n.message for n in app._notifications if n.severity == "error"]
