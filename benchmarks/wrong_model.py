"""The interceptor against targets its (minimax) model does not describe, beside chase.

    PYTHONPATH=. python benchmarks/wrong_model.py [--count 3] [--seeds 3] [--workers 2]
        [--flee-cells N]

Scenes: the course scenes but map7, and the pairs suite (--count start pairs per map, --count
random maps). Targets: a random walk (--seeds seeds per scene; the walk does not depend on the
robot, so both planners meet the same target) and flee (a compiled breadth-first search every
move; --flee-cells limits it to maps with at most that many free cells). Logical clock, 20000
moves. Episodes where the interceptor needs more than chase's moves plus 2 % are listed.
"""

from __future__ import annotations

import argparse
import sys

from intercept.benchrun import run_tasks
from intercept.suites import course_scenes, default_pair_maps, pair_scenes


def play(task: tuple) -> tuple[str, str, int, bool, int, bool, int]:
    """(scene, policy, seed, chase caught, chase moves, interceptor caught, its moves)."""
    scene, policy_name, seed = task
    from game.engine.episode import Episode
    from planners.kernel_warm_up import warm_up
    from planners.registry import create_planner
    from planners.targets import create_policy

    warm_up()  # compiled kernels on every map, whichever scene a worker plays first

    world = scene.world()
    out = []
    for planner in ("chase", "interceptor"):
        episode = Episode(world, create_planner(planner), create_policy(policy_name),
                          seed=seed, rewindable=False)
        episode.run()
        assert episode.ending is not None
        out += [episode.ending.caught, episode.moves]
    return (scene.name, policy_name, seed, *out)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=3)
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--flee-cells", type=int, default=None)
    args = parser.parse_args()
    scenes = [s for s in course_scenes() if s.name != "map7"]
    scenes += pair_scenes(default_pair_maps(), args.count, 0, args.count, (64, 64), 0.25)
    tasks = [(scene, "random", seed) for scene in scenes for seed in range(args.seeds)]
    tasks += [(scene, "flee", 0) for scene in scenes
              if args.flee_cells is None
              or int((~scene.world().grid.blocked).sum()) <= args.flee_cells]
    results = run_tasks(play, tasks, args.workers)
    print("| target | episodes | chase caught | interceptor caught too | chase moves "
          "| interceptor moves | ratio | worst episode ratio |")
    print("|---|---|---|---|---|---|---|---|")
    for policy in ("random", "flee"):
        rows = [r for r in results if r[1] == policy]
        caught = [r for r in rows if r[3]]
        both = [r for r in caught if r[5]]
        chase_moves = sum(r[4] for r in caught)
        own_moves = sum(r[6] for r in both)
        worst = max((r[6] / r[4] for r in both), default=float("nan"))
        print(f"| {policy} | {len(rows)} | {len(caught)} | {len(both)} | {chase_moves} "
              f"| {own_moves} | {own_moves / max(chase_moves, 1):.4f} | {worst:.3f} |")
    for scene, policy, seed, chased, chase_moves, caught, own_moves in results:
        if chased and (not caught or own_moves > 1.02 * chase_moves):
            print(f"over chase + 2 %: {scene} {policy} seed {seed}: chase {chase_moves}, "
                  f"interceptor {own_moves if caught else 'not caught'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
