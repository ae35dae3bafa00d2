"""A move's search run off the front end's thread, so planning never stops drawing and keys.

A worker thread steps the :class:`PendingMove` in small chunks of expansions and hands their
events over through a bounded queue; the front end's thread takes them at its own pace and
folds them into its overlay. Nothing else crosses between the threads: the worker only touches
the pending move (its search and its clock), the front end everything else, and the episode
plays the move (on the front end's thread) only once the worker has stopped.

Back-pressure is the pause: a front end that stops taking events (paused, or showing them one
by one) fills the queue and the worker waits, so the search's memory stays bounded and its
planning clock stops. Stopping is cooperative, checked between expansions, because a thread
cannot be killed; a planner stuck inside one expansion needs a worker process (issue 13).
"""

from __future__ import annotations

import gc
import queue
import threading
import time
import weakref
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from game.engine.episode import PendingMove
from planners.events import Event

#: Expansions per chunk handed over: small enough that the front end sees a search grow
#: smoothly, large enough that handing over costs little (a stop is noticed after any one).
CHUNK_EXPANSIONS = 64
#: Chunks waiting for the front end, at most (about 40 000 events of an A* on a grid).
QUEUE_CHUNKS = 64
#: How often a worker waiting on a full queue looks at its stop flag.
STOP_POLL_SECONDS = 0.05
#: How long a stop waits for the worker to finish its expansion.
STOP_WAIT_SECONDS = 1.0

_END = None  # what the worker queues last: the search is over


class _CollectorPause:
    """Python's cyclic collector held off while any background search runs.

    A full collection walks every object of a big search's heap (map7: millions) holding the
    interpreter lock, which froze the window for up to 0.6 s every few seconds; reference
    counting still frees a search's memory (it makes no cycles). When the last search has
    ended the collector runs again, and what lived through the search (the overlay of a
    million cells) is frozen first, or the first collection would walk it all at once."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._searches = 0

    def __enter__(self) -> None:
        with self._lock:
            self._searches += 1
            if self._searches == 1:
                self._was_enabled = gc.isenabled()
                gc.disable()

    def __exit__(self, *exc: object) -> None:
        with self._lock:
            self._searches -= 1
            if self._searches == 0 and self._was_enabled:
                gc.freeze()
                gc.enable()


_COLLECTOR_PAUSE = _CollectorPause()


@dataclass(frozen=True)
class ExpansionEvents:
    """The events of one expansion, with the search's expansions and planning seconds once it
    was done: the front end shows how far the search it draws has got, not how far the worker
    has run ahead."""

    expansions: int
    seconds: float
    events: list[Event]


Chunk = list[ExpansionEvents] | None  # None (_END): the search is over


def _put(chunks: queue.Queue[Chunk], item: Chunk, stop: threading.Event) -> bool:
    """Queue ``item``, waiting while the queue is full; False once asked to stop."""
    while not stop.is_set():
        try:
            chunks.put(item, timeout=STOP_POLL_SECONDS)
            return True
        except queue.Full:
            continue
    return False


def _work(pending: PendingMove, chunks: queue.Queue[Chunk], stop: threading.Event) -> None:
    """The worker: step the search chunk by chunk until it is over or asked to stop."""
    with _COLLECTOR_PAUSE:
        try:
            while not pending.decided and not stop.is_set():
                expansions = []
                for _ in range(CHUNK_EXPANSIONS):
                    events = pending.step(1)
                    if events:  # an expansion may emit nothing: its count goes with the next
                        expansions.append(ExpansionEvents(pending.expansions, pending.seconds,
                                                          events))
                    if pending.decided or stop.is_set():
                        break
                if expansions and not _put(chunks, expansions, stop):
                    break
        except Exception as error:  # the engine's own fault: end the move, keep the window
            pending.error = f"the background search failed: {type(error).__name__}: {error}"
        _put(chunks, _END, stop)


class BackgroundSearch:
    """The search of one pending move, running in a worker thread from construction on.

    Only the front end's thread calls its methods. The planning clock of the move is the
    worker's own CPU time, so the time the front end spends drawing is not charged to the
    planner.
    """

    def __init__(self, pending: PendingMove) -> None:
        self.pending = pending
        #: Expansions and planning seconds of the search as far as its events have been taken.
        self.shown_expansions = 0
        self.shown_seconds = 0.0
        self._chunks: queue.Queue[Chunk] = queue.Queue(maxsize=QUEUE_CHUNKS)
        self._expansions: deque[ExpansionEvents] = deque()
        self._events: deque[Event] = deque()  # the rest of the expansion being shown
        self._ended = False
        self._stop = threading.Event()
        pending.charge_thread_time()
        self._thread = threading.Thread(target=_work, args=(pending, self._chunks, self._stop),
                                        name="intercept-search", daemon=True)
        # A front end that drops its playback without stopping it must not leave a worker
        # waiting on a full queue for ever, holding a big search.
        weakref.finalize(self, self._stop.set)
        self._thread.start()

    @property
    def drained(self) -> bool:
        """The search is over and every one of its events has been taken."""
        return self._ended and not self._events and not self._expansions

    @property
    def step_shown(self) -> bool:
        """Every event of the last expansion taken has been taken too."""
        return not self._events

    @property
    def running(self) -> bool:
        """The worker is still stepping (or stopping) the search."""
        return self._thread.is_alive()

    def take(self, limit: int, deadline: float | None = None) -> list[Event]:
        """Up to ``limit`` events, waiting until ``deadline`` (``time.perf_counter()``; None:
        as long as it takes) while none has arrived and the search is not over."""
        taken: list[Event] = []
        while len(taken) < limit:
            if not self._events:
                if not self._expansions and not self._receive(wait=not taken, deadline=deadline):
                    break
                if not self._expansions:
                    continue  # the end arrived
                expansion = self._expansions.popleft()
                self._events.extend(expansion.events)
                self.shown_expansions, self.shown_seconds = expansion.expansions, expansion.seconds
            count = min(limit - len(taken), len(self._events))
            taken += [self._events.popleft() for _ in range(count)]
        if self.drained:
            self.shown_expansions, self.shown_seconds = self.pending.expansions, \
                self.pending.seconds  # the worker is done: its figures are final
        return taken

    def _receive(self, wait: bool, deadline: float | None) -> bool:
        """Take one chunk off the queue (waiting until ``deadline`` if ``wait``); False when
        there was none, or the search had already ended."""
        if self._ended:
            return False
        try:
            if not wait:
                item = self._chunks.get_nowait()
            elif deadline is None:
                item = self._chunks.get()
            else:
                item = self._chunks.get(timeout=max(0.0, deadline - time.perf_counter()))
        except queue.Empty:
            return False
        if item is _END:
            self._ended = True
        else:
            self._expansions.extend(item)
        return True

    def stop(self) -> bool:
        """Ask the worker to stop and wait a moment for it; True when it has stopped (False:
        the planner is inside one long expansion and will stop after it)."""
        self._stop.set()
        self._thread.join(STOP_WAIT_SECONDS)
        return not self._thread.is_alive()


class BackgroundCall:
    """Any long piece of engine work (a race's comparison runs) in a worker thread: ``work``
    gets a stop flag to look at between its steps, and its result (or the exception it
    raised) waits for the front end to collect it."""

    def __init__(self, work: Callable[[threading.Event], Any]) -> None:
        self._stop = threading.Event()
        self.result: Any = None
        self.error: Exception | None = None
        self._thread = threading.Thread(target=self._run, args=(work,), name="intercept-work",
                                         daemon=True)
        self._thread.start()

    def _run(self, work: Callable[[threading.Event], Any]) -> None:
        try:
            self.result = work(self._stop)
        except Exception as error:  # planner or engine code: reported by the front end
            self.error = error

    @property
    def ended(self) -> bool:
        """The worker thread has ended: ``result`` or ``error`` is there to collect."""
        return not self._thread.is_alive()

    def wait(self, timeout: float | None = None) -> None:
        """Wait for the work to end, at most ``timeout`` seconds (None: however long it
        takes; headless use and tests); a front end polls ``ended``."""
        self._thread.join(timeout)

    def stop(self) -> None:
        """Ask the work to stop at its next look at the flag (it is not waited for)."""
        self._stop.set()
