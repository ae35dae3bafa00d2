"""The one owner of what is being played: a scenario turned into a planner, a target policy and
an episode.

Both front ends, ``intercept run``, ``bench`` and ``oracle`` build their episodes here, so the
rules of that step (which clock, which move limit, which seed, which time limit) live in one
place. A :class:`Session` adds what an interactive front end needs on top: the world being
edited, the planner chosen so far (with the parameters set for each planner, kept when the
user switches away and back) and the best scores. No pygame, no Textual.
"""

from __future__ import annotations

import tomllib
from collections.abc import Callable, Hashable
from dataclasses import replace
from pathlib import Path
from typing import Any

from game.engine.editor import WorldEditor
from game.engine.episode import (
    UI_TIME_LIMIT,
    WALL_TIMER,
    Episode,
    PlanningTimer,
    make_clock,
)
from game.engine.guard import Limits, move_time_limit, planner_factory, planner_info
from game.engine.scores import ScoreBook, map_key
from planners.errors import InterceptError
from planners.maps.files import MAX_BYTES, read_limited
from planners.maps.grid import Cell
from planners.maps.scenario import Scenario, ScenarioError
from planners.maps.world import World
from planners.protocol import Planner
from planners.registry import (
    convert_parameter,
    create_planner,
    planner_names,
    planner_parameters,
)
from planners.targets import POLICIES, TargetPolicy, create_policy

PlannerFactory = Callable[..., Planner]


class OutsideRoot(InterceptError):
    """A path a served session may not open or save (outside its folder, or hidden)."""
#: Planners a user does not switch to by cycling (the oracle is a yardstick, not a chaser).
NOT_CYCLED = ("oracle",)
#: Target policies a user picks while watching (the keyboard target is evade mode).
TARGET_CHOICES = tuple(name for name in POLICIES if name != "keyboard")


def build_planner(scenario: Scenario, make_planner: PlannerFactory = create_planner) -> Planner:
    """The scenario's planner; a bad name or parameter raises PlannerError."""
    return make_planner(scenario.planner, **scenario.planner_params)


def build_policy(scenario: Scenario) -> TargetPolicy:
    """The scenario's target policy; a bad name or parameter raises PolicyError."""
    return create_policy(scenario.target_policy, **scenario.policy_params)


def build_episode(
    scenario: Scenario,
    *,
    planner: Planner | None = None,
    policy: TargetPolicy | None = None,
    rewindable: bool = True,
    time_limit: float | None = None,
    make_planner: PlannerFactory = create_planner,
    timer: PlanningTimer = WALL_TIMER,
) -> Episode:
    """An episode of the scenario by the course protocol: its world, clock, move limit and
    seed. Headless runs pass ``rewindable=False`` (no snapshots for a UI to rewind to);
    ``timer`` is where planning seconds are read (a test passes one that stands still)."""
    return Episode(
        scenario.world,
        planner if planner is not None else build_planner(scenario, make_planner),
        policy if policy is not None else build_policy(scenario),
        clock=make_clock(scenario.clock),
        max_moves=scenario.max_moves,
        seed=scenario.seed,
        rewindable=rewindable,
        time_limit=time_limit,
        timer=timer,
    )


class Session:
    """A front end's scenario: the world under edit plus the planner and target chosen.

    The world has a version that goes up with every edit, so a mode notices a changed world the
    next time it looks and restarts its episode from it.
    """

    def __init__(
        self,
        scenario: Scenario,
        scores: ScoreBook | None = None,
        make_planner: PlannerFactory | None = None,
        time_limit: float | None = UI_TIME_LIMIT,
        root: Path | None = None,
        timer: PlanningTimer = WALL_TIMER,
    ) -> None:
        """``make_planner`` defaults to built-ins in-process and plug-ins in a worker stopped
        past ``time_limit`` (game.engine.guard). With ``root``, files are loaded and saved only
        inside that folder (``intercept serve``: whoever reaches the page is not trusted).
        ``timer``: where every episode's planning seconds are read."""
        self.editor = WorldEditor(scenario.world, scenario.map_path)
        self.scores = scores
        self.make_planner = make_planner or planner_factory(Limits(seconds=time_limit))
        self.time_limit = time_limit
        self.limits = Limits(seconds=time_limit)
        self.root = root.resolve() if root is not None else None
        self.timer = timer
        self._chosen = scenario  # its world is the editor's starting point, not kept in step
        self._params_by_planner: dict[str, dict[str, Any]] = {
            scenario.planner: dict(scenario.planner_params)
        }
        self.world_version = 0
        self._world: World | None = None

    # -- the scenario as a value -------------------------------------------------------------

    @property
    def scenario(self) -> Scenario:
        """What is played now: the chosen planner and target on the edited world."""
        return replace(self._chosen, world=self.world(), map_path=self.editor.map_path)

    @property
    def planner_name(self) -> str:
        return self._chosen.planner

    @property
    def planner_params(self) -> dict[str, Any]:
        return dict(self._chosen.planner_params)

    @property
    def target_policy(self) -> str:
        return self._chosen.target_policy

    def episode_fingerprint(self) -> Hashable:
        """A value that changes whenever what an episode is built from changes (the world's
        version, the planner and its parameters, the target policy and its settings): a front
        end compares it with the one its episode was built from and restarts when it differs."""
        chosen = self._chosen
        return (self.world_version, chosen.planner, repr(sorted(chosen.planner_params.items())),
                chosen.target_policy, repr(sorted(chosen.policy_params.items())))

    # -- the world ---------------------------------------------------------------------------

    def world_edited(self) -> None:
        """Call after any change to the editor's world."""
        self.world_version += 1
        self._world = None

    def world(self) -> World:
        """The edited world as a value (built once per version: big grids are costly to copy)."""
        if self._world is None:
            self._world = self.editor.world()
        return self._world

    def load(self, path: str | Path, allow_code: bool = False) -> None:
        """Load a map (the planner stays) or a scenario (its planner and target are taken).
        A scenario naming planner code raises CodeNotAllowed unless ``allow_code``."""
        path = self.inside_root(path)
        if self.root is not None:
            self._check_scenario_map(path)
        loaded = self.editor.load(path, allow_code=allow_code)
        if loaded is not None:
            self._chosen = loaded
            self._params_by_planner[loaded.planner] = dict(loaded.planner_params)
        self.world_edited()

    def save(self, path: str | Path) -> None:
        """Save the map, or the whole scenario for ``.toml``."""
        self.editor.save(self.inside_root(path), self.scenario)

    def inside_root(self, path: str | Path) -> Path:
        """``path`` itself, or with a root: resolved, and refused (OutsideRoot) unless it is
        inside the root and not hidden, so no one saves over a dotfile or reads /etc."""
        path = Path(path)
        if self.root is None:
            return path
        resolved = (self.root / path).resolve()
        if not resolved.is_relative_to(self.root):
            raise OutsideRoot(f"{path}: only files inside the served folder can be opened or "
                              "saved here")
        if any(part.startswith(".") for part in resolved.relative_to(self.root).parts):
            raise OutsideRoot(f"{path}: hidden files cannot be opened or saved here")
        return resolved

    def _check_scenario_map(self, path: Path) -> None:
        """A scenario's map file must be inside the root too (checked before it is read)."""
        if path.suffix.lower() != ".toml":
            return
        try:
            tables = tomllib.loads(read_limited(path, MAX_BYTES, ScenarioError).decode("utf-8"))
        except (tomllib.TOMLDecodeError, UnicodeDecodeError):
            return  # the loader reports it
        table = tables.get("map")
        if isinstance(table, dict) and isinstance(table.get("path"), str):
            self.inside_root(path.parent / table["path"])

    @property
    def map_name(self) -> str:
        path = self.editor.map_path
        return path.name if path is not None else "built-in"

    def score_key(self) -> str:
        return map_key(self.map_name, self.editor.blocked)

    # -- choosing the planner and the target ---------------------------------------------------

    def choose(
        self,
        planner: str | None = None,
        params: dict[str, Any] | None = None,
        policy: str | None = None,
        policy_params: dict[str, Any] | None = None,
    ) -> None:
        """Change the planner, its parameters or the target policy. Everything is built once
        first, so a bad name or value raises PlannerError or PolicyError and changes nothing.

        A planner chosen again gets back the parameters it had (``params`` updates them)."""
        name = planner if planner is not None else self._chosen.planner
        remembered = self._params_by_planner.get(name, {})
        info = planner_info(name, self.limits)
        merged = {**remembered, **(params or {})}
        converted = {key: convert_parameter(info, key, value) for key, value in merged.items()}
        policy_name = policy if policy is not None else self._chosen.target_policy
        if policy_params is None:  # the scenario's own policy keeps its settings (a script)
            same = policy_name == self._chosen.target_policy
            policy_params = self._chosen.policy_params if same else {}
        candidate = replace(self._chosen, planner=name, planner_params=converted,
                            target_policy=policy_name, policy_params=policy_params)
        build_planner(candidate, self.make_planner)
        build_policy(candidate)
        self._chosen = candidate
        self._params_by_planner[name] = converted

    def parameters_of(self, name: str) -> dict[str, Any]:
        """Every parameter of planner ``name``: the values set so far, else its defaults."""
        remembered = self._params_by_planner.get(name, {})
        return {p.name: remembered.get(p.name, p.default)
                for p in planner_parameters(planner_info(name, self.limits))}

    def choices(self) -> list[str]:
        """Planners a user can cycle through."""
        return [name for name in planner_names() if name not in NOT_CYCLED]

    def next_planner(self, step: int = 1) -> None:
        names = self.choices()
        index = names.index(self.planner_name) if self.planner_name in names else -1
        self.choose(planner=names[(index + step) % len(names)])

    def next_target(self) -> None:
        """The next of :data:`TARGET_CHOICES`, with its default settings."""
        index = (TARGET_CHOICES.index(self.target_policy)
                 if self.target_policy in TARGET_CHOICES else -1)
        self.choose(policy=TARGET_CHOICES[(index + 1) % len(TARGET_CHOICES)])

    def node_limit(self) -> int | None:
        """The planner's n, if it has one."""
        info = planner_info(self.planner_name, self.limits)
        defaults = {p.name: p.default for p in planner_parameters(info)}
        if "n" not in defaults:
            return None
        return int(self._chosen.planner_params.get("n", defaults["n"]))

    def set_node_limit(self, n: int) -> None:
        self.choose(params={"n": max(1, n)})

    # -- episodes ----------------------------------------------------------------------------

    def planner(self) -> Planner:
        return build_planner(self._chosen, self.make_planner)

    def policy(self) -> TargetPolicy:
        return build_policy(self._chosen)

    def episode(self, planner: Planner | None = None, policy: TargetPolicy | None = None,
                max_moves: int | None = None, start: tuple[Cell, Cell] | None = None) -> Episode:
        """A fresh episode on the edited world (the planner and target chosen, unless given).
        ``start`` (robot, target) begins it from other cells, to continue a chase from where
        it stands with another planner or parameters (a blocked cell raises WorldError)."""
        scenario = self.scenario
        if max_moves is not None:
            scenario = replace(scenario, max_moves=max_moves)
        if start is not None:
            scenario = replace(scenario, world=scenario.world.moved(*start))
        planner = planner or self.planner()
        return build_episode(scenario, planner=planner, policy=policy or self.policy(),
                             time_limit=move_time_limit(planner, self.time_limit),
                             timer=self.timer)
