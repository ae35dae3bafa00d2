"""How much the interceptor may search in one call, so that its calls stay real-time.

The course's clock charges one target move for any call under 2 s, as for an instant one, so a
few calls may think for most of a second. But the 95th percentile of an episode's calls should
stay within a few milliseconds, so at most 5 % of them may be slow. The number of moves is not
known in advance; the joint search proves a lower bound on it (its horizon), and this budget
allows only as many slow calls as that many moves can hide above their 95th percentile. A call
counts as slow when it took longer than SLOW_SECONDS, whatever made it slow (a large search, a
growth of the search's tables, a loaded machine). The other calls search ``budget`` states
within LIGHT_SECONDS.
"""

from __future__ import annotations

import math
import time

from planners.joint_search import SEARCHING, JointSearch
from planners.kernel_choice import is_small

#: A call slower than this counts against the slow calls the 95th percentile can hide.
SLOW_SECONDS = 0.002
#: The search time of an ordinary call (besides its ``budget`` of states): under the 3 ms that
#: its 95th percentile may take, with room for the rest of the call.
LIGHT_SECONDS = 0.001
#: Ordinary calls search in chunks of this many states, the clock read between them.
LIGHT_CHUNK = 250
#: An ordinary call rebuilds its chase's field (planners.target_field) until this long after
#: its start: a rebuild in numpy on a small map takes over a millisecond, and a call past
#: SLOW_SECONDS counts as slow.
REFRESH_SECONDS = 0.0015
#: On small maps (planners.kernel_choice) a call never searches longer than this, so that they
#: stay interactive (their searches are small: a few calls finish them).
SMALL_MAP_SECONDS = 0.075
#: A call that may be slow may grow a search's tables until this long after its start: the
#: growth cannot be split, and on the largest tables it takes longer than a large call's search
#: time (so a cap of ``call_seconds`` would defer it for ever); the call stays under 2 s.
GROWTH_SECONDS = 1.6
#: A first call that starts within this of its reset's end is taken to be paid for together
#: with the reset (the course adapter, ``planners.to_course``, resets inside the student's
#: first call): the reset's time is taken off that call's, so that the two stay under 2 s.
TOGETHER_SECONDS = 0.05
#: The least time a first call searches however long its reset took.
LEAST_SECONDS = 0.05
_PERCENTILE = 0.95
#: A timed search runs in chunks of this many states, the clock read between them.
CHUNK_STATES = 50_000


def hidden_calls(moves: int) -> int:
    """How many calls of an episode of ``moves`` calls can be slow with its 95th percentile
    (numpy's, interpolated) still that of the fast ones: the calls above position
    0.95 * (moves - 1), rounded up, of the sorted times."""
    if moves <= 1:
        return 0
    return moves - 1 - math.ceil(_PERCENTILE * (moves - 1) - 1e-9)


class CallBudget:
    """The slow calls used and allowed in one episode, and each call's :class:`Allowance`."""

    def __init__(self, budget: int, call_states: int, call_seconds: float,
                 heavy_calls: int) -> None:
        self.budget, self.call_states = budget, call_states
        self.call_seconds, self.heavy_calls = call_seconds, heavy_calls
        self.reset(0, 0, 0.0)

    def reset(self, width: int, height: int, reset_seconds: float) -> None:
        """A new episode on a ``width`` x ``height`` map, whose planner's reset has just
        taken ``reset_seconds``."""
        self.small_map = is_small(width, height)
        self.reset_seconds, self.reset_ended = reset_seconds, time.perf_counter()
        self.heavy_used = 0  # large calls made
        self.slow_used = 0  # calls that took longer than SLOW_SECONDS
        self.horizon = 0  # moves the episode is proven to last at least, under the model
        self.calls = 0
        self.light_reach = self.budget  # states an ordinary call's search reaches

    def reached(self, states: int) -> None:
        """An ordinary call's search reached ``states`` before its time or its budget ran out:
        about ``budget`` compiled, a few hundred in numpy (small maps in a fresh process)."""
        self.light_reach = max(1, (self.light_reach + min(states, self.budget)) // 2)

    def prove(self, moves: int) -> None:
        """The episode lasts at least ``moves`` calls in all (a search's lower bound)."""
        self.horizon = max(self.horizon, moves)

    def heavy_allowed(self) -> bool:
        """Whether this call may be large: the first that searches always (on the largest
        maps the first calls only build a distance field); later ones while ``heavy_calls``
        are left and the 95th percentile can hide one more slow call."""
        if self.heavy_used == 0:
            return True
        return (self.heavy_used < self.heavy_calls
                and self.slow_used < hidden_calls(self.horizon))

    def allowance(self) -> Allowance:
        """This call's search: large while heavy calls are left, else ``budget`` states within
        LIGHT_SECONDS; a growth of a search's tables that does not fit in that waits for a
        call that may be slow."""
        if not self.heavy_allowed():
            may_be_slow = self.slow_used < hidden_calls(self.horizon)
            return Allowance(self.budget, LIGHT_SECONDS, LIGHT_CHUNK,
                             GROWTH_SECONDS if may_be_slow else None)
        seconds, chunk = self.call_seconds, CHUNK_STATES
        growth = max(seconds, GROWTH_SECONDS)
        if self.small_map:  # small maps have small tables
            seconds, chunk = min(seconds, SMALL_MAP_SECONDS), CHUNK_STATES // 25
            growth = seconds
        paid = self._paid_with_reset()
        seconds, growth = max(seconds - paid, LEAST_SECONDS), max(growth - paid, LEAST_SECONDS)
        return Allowance(max(self.call_states, self.budget), seconds, chunk, growth)

    def _paid_with_reset(self) -> float:
        """The reset's time, if this is the first call and it follows the reset at once."""
        if self.calls or time.perf_counter() - self.reset_ended > TOGETHER_SECONDS:
            return 0.0
        return self.reset_seconds

    def end_call(self, heavy: bool, seconds: float) -> None:
        """Count a call: large if it searched with a large allowance (``heavy``), slow if it
        took ``seconds`` over SLOW_SECONDS."""
        self.calls += 1
        self.heavy_used += heavy
        self.slow_used += seconds > SLOW_SECONDS


class Allowance:
    """What one planning call may still search: states, and wall-clock time until
    ``deadline`` (None: no time limit); a growth of a search's tables may run until
    ``growth_seconds`` after the start instead, when given (a call allowed to be slow for it)."""

    def __init__(self, states: int, seconds: float | None = None,
                 chunk: int = CHUNK_STATES, growth_seconds: float | None = None) -> None:
        self.states, self.chunk = states, chunk
        self.started = time.perf_counter()
        self.deadline = None if seconds is None else self.started + seconds
        self.growth_deadline = None if growth_seconds is None else self.started + growth_seconds

    def until(self, share: float) -> float | None:
        """The deadline of the first ``share`` of this call's time."""
        if self.deadline is None:
            return None
        return self.started + share * (self.deadline - self.started)

    def spend(self, search: JointSearch, share: float = 1.0) -> None:
        """Advance ``search`` until it ends or this call's allowance (``share`` of its time)
        is used up. A chunk is not started when the last one took longer than the time left:
        compiled, a chunk takes microseconds; in numpy (small maps) most of a millisecond, and
        one begun just before the deadline would overrun it by as much."""
        deadline = self.until(share)
        growth = deadline if self.growth_deadline is None else self.growth_deadline
        last = 0.0  # seconds the last chunk took
        while search.status == SEARCHING and self.states > 0:
            began = time.perf_counter()
            if deadline is not None and began + last >= deadline:
                return
            before = search.count
            search.advance(min(self.states, self.chunk), deadline=growth, stop=deadline)
            if search.growth_deferred:
                return
            self.states -= max(search.count - before, 1)
            last = time.perf_counter() - began
