"""The command palette's entries: one per app action, taken from the app's own bindings.

Deriving the entries from ``BINDINGS`` keeps the palette, the footer and the help screen in
agreement; an entry is offered only when its action makes sense in the current mode.
"""

from __future__ import annotations

from collections.abc import Iterator
from functools import partial

from textual.binding import Binding
from textual.command import DiscoveryHit, Hit, Hits, Provider

from tui.keys import key_display

#: Actions Textual's own palette entries already offer (Quit, Theme).
SYSTEM_ACTIONS = {"quit", "change_theme"}


class InterceptCommands(Provider):
    """Every action of the Intercept app, searchable by its description."""

    def _bindings(self) -> Iterator[Binding]:
        seen: set[str] = set()
        for binding in self.app.BINDINGS:
            if not isinstance(binding, Binding) or binding.action in seen:
                continue
            seen.add(binding.action)
            name, _, arguments = binding.action.partition("(")
            parameters = (arguments.strip("')"),) if name == "act" else ()  # act('step_move')
            if (binding.description and name not in SYSTEM_ACTIONS
                    and self.app.check_action(name, parameters)):
                yield binding

    def _title(self, binding: Binding) -> str:
        return f"{binding.description} ({key_display(binding.key.split(',')[0])})"

    def _run(self, action: str) -> None:
        self.app.call_later(self.app.run_action, action)

    async def discover(self) -> Hits:
        for binding in self._bindings():
            yield DiscoveryHit(self._title(binding), partial(self._run, binding.action),
                               help=binding.tooltip or None)

    async def search(self, query: str) -> Hits:
        matcher = self.matcher(query)
        for binding in self._bindings():
            title = self._title(binding)
            score = matcher.match(title)
            if score > 0:
                yield Hit(score, matcher.highlight(title), partial(self._run, binding.action),
                          help=binding.tooltip or None)
