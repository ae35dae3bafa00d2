"""What a lesson can quote or ask about, computed from the state of its episode.

Each quantity is read from the engine's own objects (the episode, the search overlay, the
world) or computed by the project's own code (a headless episode for ``catch``, the oracle for
``optimum``), so a figure in a lesson is exactly what the program shows and does.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

from game.engine.episode import Episode, make_clock
from game.engine.lessons.figures import Quantity, Value
from game.engine.lessons.paper import paper_moves
from game.engine.lessons.runs import (
    NEED_EVENTS,
    RUN_FIGURES,
    RunRecord,
    each_value,
    record_run,
    run_key,
    variant,
)
from game.engine.overlay import SearchOverlay
from game.engine.session import PlannerFactory
from game.engine.stepper import Stepper
from planners.course_rules import TARGET_PERIOD_SECONDS
from planners.errors import InterceptError
from planners.maps.grid import ROBOT_STEPS, TARGET_STEPS, Cell, GridError, parse_cell, step_cost
from planners.maps.scenario import Scenario
from planners.registry import create_planner
from planners.targets import minimax_step

#: Results of headless runs and oracle searches, shared by every lesson of the process.
HEADLESS_RESULTS: dict[tuple[Any, ...], Any] = {}
#: Places a click question or a highlight may name: one cell each, or None when not defined.
PLACES = ("robot", "target", "frontier", "target_next", "goal")
#: Sets of cells a click question may name: any cell of the set is right. ``least_f`` is the
#: OPEN cells of least f, one of which A* expands next; ``least_f_outer`` the OUTER cells of
#: least f, one of which the paper's planner heads for.
CELL_SETS = ("open", "outer", "expanded", "path", "learned", "least_f", "least_f_outer")


class QuantityError(InterceptError):
    """A quantity the lesson names that does not exist or cannot be computed here."""


@dataclass
class Facts:
    """The state of a lesson at one point, and the figures read from it.

    ``scenario`` is the world the current episode was built from (its starts, planner and
    policy), ``stepper`` the episode with its overlay. Headless runs are cached in ``cache``
    (by default one for the whole process: episodes are deterministic, so a result found once
    holds for every lesson and front end that asks again),
    shared across the steps of a lesson, so going back and forth never runs them again.
    """

    scenario: Scenario
    stepper: Stepper
    make_planner: PlannerFactory = create_planner
    cache: dict[tuple[Any, ...], Any] = field(default_factory=lambda: HEADLESS_RESULTS)

    @property
    def episode(self) -> Episode:
        return self.stepper.episode

    # -- one value --------------------------------------------------------------------------

    def value(self, quantity: Quantity) -> Value:
        """The value of a quantity here; a number written as the quantity is itself."""
        literal = _number(quantity.name)
        if literal is not None:
            return literal
        args = dict(quantity.args)
        simple = self._simple()
        if quantity.name in simple:
            return simple[quantity.name]()
        if quantity.name in ("g", "h", "f"):
            return self._cost(quantity.name, args)
        if quantity.name in RUN_FIGURES:
            return self._run_figure(quantity.name, args)
        if quantity.name == "optimum":
            return self._optimum()
        if quantity.name == "target_moves":
            return self._target_moves(args)
        if quantity.name == "paper_moves":
            found = paper_moves(self.scenario)
            if found is None:
                raise QuantityError("this world is not a scene of the course's SCENES.md")
            return found
        parameters = self.episode.planner.parameters()
        if quantity.name in parameters:
            return parameters[quantity.name]
        raise QuantityError(f"unknown quantity {quantity.name!r}; see lessons/README.md")

    def _simple(self) -> dict[str, Callable[[], Value]]:
        episode, overlay = self.episode, self.stepper.overlay
        ending = episode.ending
        return {
            "moves": lambda: episode.moves,
            "visited": lambda: len(set(episode.trail("robot"))),
            "expansions": self._expansions,
            "open": lambda: len(overlay.open),
            "expanded": lambda: len(overlay.expanded),
            "outer": lambda: len(overlay.outer),
            "full_after": lambda: "none" if overlay.full_after is None else overlay.full_after,
            "coarse_path": lambda: max(0, len(overlay.coarse_path) - 1),
            "coarse_block": lambda: overlay.coarse_block,
            "path": lambda: max(0, len(overlay.path) - 1),
            "learned": lambda: len(episode.planner.learned_heuristic()),
            "caught": lambda: "yes" if ending is not None and ending.caught else "no",
            "max_moves": lambda: episode.max_moves,
            "clock": lambda: self.scenario.clock,
            "target_period": lambda: TARGET_PERIOD_SECONDS,
            "your_moves": self._your_moves,
            "robot_directions": lambda: len(ROBOT_STEPS),
            "target_directions": lambda: len(TARGET_STEPS),
            "diagonal": lambda: step_cost(1, 1),
            **{name: (lambda name=name: self._place_value(name)) for name in PLACES},
        }

    def _expansions(self) -> int:
        """Expansions of the planning call under way (as far as it is shown), else of the
        last move played."""
        episode = self.episode
        planning = self.stepper.planning()  # as far as shown: the worker may be ahead
        if planning is not None:
            return planning[0]
        return episode.rounds[-1].expansions if episode.rounds else 0

    def _your_moves(self) -> Value:
        """The moves of the episode the learner played (evade or race), once it has ended:
        a learner who skipped it has no score to report."""
        if not self.episode.finished:
            raise QuantityError("play the step before this one to its end first (its score "
                                "is what this asks for)")
        return self.episode.moves

    def _place_value(self, name: str) -> Value:
        cell = self.place(name)
        return cell if cell is not None else "none"

    # -- cells ------------------------------------------------------------------------------

    def place(self, name: str) -> Cell | None:
        """The cell a place names here (None when there is none, as a frontier before any)."""
        episode, overlay = self.episode, self.stepper.overlay
        if name == "robot":
            return episode.robot
        if name == "target":
            return episode.target
        if name == "frontier":
            return overlay.frontier
        if name == "goal":
            return overlay.goal
        if name == "target_next":
            return minimax_step(episode.world.grid, episode.target, episode.robot)
        raise QuantityError(f"unknown place {name!r}; use one of {', '.join(PLACES)} or a cell")

    def cells(self, name: str) -> Iterable[Cell]:
        """The cells a click question accepts: one place, or any cell of a set."""
        overlay = self.stepper.overlay
        if name == "least_f":
            return _least_f(overlay.open, overlay)
        if name == "least_f_outer":
            return _least_f(overlay.outer, overlay)
        sets: dict[str, Iterable[Cell]] = {
            "open": overlay.open, "outer": overlay.outer, "expanded": overlay.expanded,
            "path": overlay.path, "learned": overlay.learned,
        }
        if name in sets:
            return sets[name]
        cell = self.place(name)
        return [] if cell is None else [cell]

    def _cell_argument(self, args: dict[str, str]) -> Cell:
        if "cell" not in args:
            raise QuantityError("g, h and f need cell=X,Y (or cell=frontier, a place)")
        text = args["cell"]
        try:
            cell = self.place(text) if text in PLACES else parse_cell(text)
        except GridError as error:
            raise QuantityError(f"cell={text}: {error}") from None
        if cell is None:
            raise QuantityError(f"there is no {text} here")
        return cell

    def _cost(self, name: str, args: dict[str, str]) -> Value:
        cell = self._cell_argument(args)
        values = self.stepper.overlay.values_at(cell)
        if values is None:
            raise QuantityError(f"the search has not seen {cell}, so it has no {name}")
        g, h, f = values
        return round({"g": g, "h": h, "f": f}[name], 6)

    # -- headless runs ----------------------------------------------------------------------

    def _run_figure(self, name: str, args: dict[str, str]) -> Value:
        """A figure of a headless run from this world's starts with any settings changed
        (``planner``, ``policy``, ``max_moves``, ``clock``, any planner parameter); one value
        per value of an argument that lists several (``n=10,30``), quoted as a list."""
        first = int(args["first"]) if "first" in args else None
        values = []
        for one in each_value(args):
            try:
                scenario = variant(self.scenario, one)
            except (TypeError, ValueError) as error:
                raise QuantityError(f"{name}: {error}") from None
            if scenario.clock != "logical":
                raise QuantityError(f"{name} under the {scenario.clock} clock depends on the "
                                    "machine's speed: quote it with clock=logical, or not at all")
            values.append(self.record(scenario, events=name in NEED_EVENTS)
                          .figure(name, first))
        if len(values) == 1:
            return values[0]
        return ", ".join(str(value) for value in values)

    def record(self, scenario: Scenario, events: bool) -> RunRecord:
        """The scenario's headless run, played once per process (a run that recorded its
        events serves every figure)."""
        for recorded in ((True,) if events else (True, False)):
            found = self.cache.get(run_key(scenario, self.make_planner, recorded))
            if found is not None:
                return found
        record = record_run(scenario, self.make_planner, events)
        self.cache[run_key(scenario, self.make_planner, events)] = record
        return record

    def _target_moves(self, args: dict[str, str]) -> Value:
        """The target's moves for one robot move that planned ``seconds`` under ``clock`` (the
        step's own clock by default): the course's rule, deterministic where time is not."""
        try:
            seconds = float(args["seconds"])
        except (KeyError, ValueError):
            raise QuantityError("target_moves needs seconds=S (a number)") from None
        return make_clock(args.get("clock", self.scenario.clock)).movetime(seconds)

    def _optimum(self) -> Value:
        """The oracle's fewest moves to catch the minimax target from this world's start."""
        from planners.oracle import OPTIMAL, UNCATCHABLE, solve

        world = self.scenario.world
        key = ("optimum", world)
        if key not in self.cache:
            result = solve(world.grid, world.robot, world.target)
            if result.status == OPTIMAL:
                self.cache[key] = result.lower_bound
            elif result.status == UNCATCHABLE:
                self.cache[key] = "never"
            else:
                raise QuantityError(f"the oracle gave up: {result.reason}")
        return self.cache[key]


def _number(text: str) -> int | float | None:
    try:
        return int(text)
    except ValueError:
        pass
    try:
        number = float(text)
    except ValueError:
        return None
    return number if math.isfinite(number) else None


def _least_f(cells: Iterable[Cell], overlay: SearchOverlay) -> list[Cell]:
    """The cells of least f = g + h among ``cells``, as the overlay knows them."""
    f = {cell: overlay.g[cell] + overlay.h[cell] for cell in cells}
    if not f:
        return []
    least = min(f.values())
    return [cell for cell, value in f.items() if value <= least + 1e-9]
