"""What every mode shares: the world being edited, the chosen planner and the scores.

No pygame here. The world has a version that goes up with every edit, so a mode notices a
changed world the next time it looks and restarts its episode from it.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from typing import Any

from game.engine.editor import WorldEditor
from game.engine.episode import UI_TIME_LIMIT, Episode, make_clock
from game.engine.scores import ScoreBook, map_key
from planners.maps.scenario import Scenario
from planners.maps.world import World
from planners.protocol import Planner
from planners.registry import create_planner, planner_class, planner_names, planner_parameters
from planners.targets import TargetPolicy, create_policy

PlannerFactory = Callable[..., Planner]
ORACLE = "oracle"


class Session:
    def __init__(
        self,
        scenario: Scenario,
        scores: ScoreBook,
        make_planner: PlannerFactory = create_planner,
        time_limit: float | None = UI_TIME_LIMIT,
    ) -> None:
        self.editor = WorldEditor(scenario)
        self.scores = scores
        self.make_planner = make_planner
        self.time_limit = time_limit
        self.planner_name = scenario.planner
        self.planner_params: dict[str, Any] = dict(scenario.planner_params)
        self.world_version = 0
        self._world: World | None = None

    # -- the world --------------------------------------------------------------------------

    def world_edited(self) -> None:
        """Call after any change to the editor's world."""
        self.world_version += 1
        self._world = None

    def world(self) -> World:
        """The edited world as a value (built once per version: big grids are costly to copy)."""
        if self._world is None:
            self._world = self.editor.world()
        return self._world

    def setup(self) -> Hashable:
        """What an episode is built from; when it changes, the modes restart theirs."""
        return (self.world_version, self.planner_name, repr(sorted(self.planner_params.items())))

    def adopt_loaded_scenario(self) -> None:
        """After loading a scenario file, take its planner too."""
        scenario = self.editor.scenario
        self.planner_name = scenario.planner
        self.planner_params = dict(scenario.planner_params)
        self.world_edited()

    def synced_scenario(self) -> Scenario:
        """The editor's scenario with the planner chosen here, for saving."""
        scenario = self.editor.scenario
        scenario.planner, scenario.planner_params = self.planner_name, dict(self.planner_params)
        return scenario

    @property
    def map_name(self) -> str:
        path = self.editor.scenario.map_path
        return path.name if path is not None else "built-in"

    def score_key(self) -> str:
        return map_key(self.map_name, self.editor.blocked)

    # -- planners ---------------------------------------------------------------------------

    def planner(self) -> Planner:
        return self.make_planner(self.planner_name, **self.planner_params)

    def choices(self) -> list[str]:
        """Planners a user can switch to (the oracle is a yardstick, not a chaser to watch)."""
        return [name for name in planner_names() if name != ORACLE]

    def next_planner(self, step: int = 1) -> None:
        names = self.choices()
        index = names.index(self.planner_name) if self.planner_name in names else -1
        self.planner_name = names[(index + step) % len(names)]
        self.planner_params = {}

    def node_limit(self) -> int | None:
        """The planner's n, if it has one."""
        try:
            parameters = planner_parameters(planner_class(self.planner_name))
        except ValueError:
            return None
        params = {p.name: p.default for p in parameters}
        if "n" not in params:
            return None
        return int(self.planner_params.get("n", params["n"]))

    def set_node_limit(self, n: int) -> None:
        self.planner_params["n"] = max(1, n)

    # -- episodes ---------------------------------------------------------------------------

    def policy(self) -> TargetPolicy:
        scenario = self.editor.scenario
        return create_policy(scenario.target_policy, **scenario.policy_params)

    def episode(self, planner: Planner, policy: TargetPolicy,
                max_moves: int | None = None) -> Episode:
        scenario = self.editor.scenario
        return Episode(
            self.world(), planner, policy,
            clock=make_clock(scenario.clock),
            max_moves=max_moves or scenario.max_moves,
            seed=scenario.seed,
            time_limit=self.time_limit,
        )
