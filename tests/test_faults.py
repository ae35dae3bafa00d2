"""The fault suite: misbehaving plug-in planners (tests/data/planners/faulty.py) run through
``run``, ``bench`` and the engine that both front ends drive. Each episode ends with its own
reason; nothing prints a traceback, corrupts ``--json`` output, ends the program or hangs past
the time limit.
"""

from __future__ import annotations

import csv
import json
import signal
from collections.abc import Iterator
from pathlib import Path

import pytest

from game.engine.episode import Episode
from game.engine.guard import Limits, planner_factory
from game.engine.process_planner import ProcessPlanner
from game.engine.session import Session
from intercept.cli import main
from planners.maps.grid import Grid
from planners.maps.scenario import Scenario
from planners.maps.world import World
from planners.registry import PlannerError
from planners.targets import Stationary
from tests.data.planners import faulty

FAULTY = Path(faulty.__file__)
LIMIT = ["--time-limit", "1", "--memory-limit", "1024"]
# A 4 x 2 map with a wall at (1, 0): stepping right from (0, 1) catches the target at (3, 1)
# in 2 moves; from (0, 0) the first step is into the wall.
MAP = "0 0\n1 0\n0 0\n0 0\n"


@pytest.fixture
def world_map(tmp_path: Path) -> Path:
    path = tmp_path / "m.txt"
    path.write_text(MAP)
    return path


@pytest.fixture(autouse=True)
def no_hang() -> Iterator[None]:
    """A test that would hang fails instead (the limits here are 1 s; this is far beyond)."""

    def hung(signum: int, frame: object) -> None:
        raise TimeoutError("hung past the time limit")

    previous = signal.signal(signal.SIGALRM, hung)
    signal.alarm(60)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, previous)


def spec(name: str) -> str:
    return f"{FAULTY}:{name}"


def start_of(name: str) -> str:
    return "0,0" if name == "WritesGrid" else "0,1"


@pytest.mark.parametrize("name", sorted(faulty.REASONS))
def test_run_ends_each_faulty_episode_with_its_reason(
    world_map: Path, capfd: pytest.CaptureFixture[str], name: str
) -> None:
    code = main(["run", "--map", str(world_map), "--robot", start_of(name), "--target", "3,1",
                 "--target-policy", "stationary", "--planner", spec(name), "--json", *LIMIT])
    out, err = capfd.readouterr()
    assert code == 0 and "Traceback" not in err
    (line,) = out.splitlines()  # one JSON object, whatever the planner printed
    assert faulty.REASONS[name] in json.loads(line)["reason"]


@pytest.mark.parametrize("name", sorted(faulty.FAILS_TO_BUILD))
def test_run_refuses_a_planner_that_cannot_be_built_in_one_line(
    world_map: Path, capfd: pytest.CaptureFixture[str], name: str
) -> None:
    code = main(["run", "--map", str(world_map), "--robot", "0,1", "--target", "3,1",
                 "--planner", spec(name), "--json", *LIMIT])
    out, err = capfd.readouterr()
    assert code == 2 and out == ""
    (line,) = err.splitlines()
    assert faulty.FAILS_TO_BUILD[name] in line


def test_bench_records_every_failing_episode_and_goes_on(tmp_path: Path) -> None:
    names = ["Raises", "HardExit", "Spins", "BadConstructor"]
    planners = ",".join(["greedy", *(spec(name) for name in names)])
    assert main(["bench", "--suite", "random", "--size", "6x5", "--count", "1", "--no-oracle",
                 "--planners", planners, "--workers", "2", "--out", str(tmp_path), *LIMIT]) == 0
    with open(tmp_path / "bench.csv", encoding="utf-8", newline="") as handle:
        endings = {row["planner"]: row["ending"] for row in csv.DictReader(handle)}
    assert len(endings) == 1 + len(names)
    expected = {**faulty.REASONS, **faulty.FAILS_TO_BUILD}
    for name in names:
        assert expected[name] in endings[spec(name)]


def world(robot: tuple[int, int] = (0, 0)) -> World:
    return World(Grid.empty(12, 3), robot, (11, 0))


def test_a_waiting_search_hands_control_back_and_stops_at_the_limit() -> None:
    # How a front end drives it: a few expansions per frame, recording events.
    planner = planner_factory(Limits(seconds=0.5))(spec("Sleeps"))
    episode = Episode(world(), planner, Stationary(), time_limit=10.0)
    pending = episode.begin(record=True)
    frames = 0
    while not pending.decided:
        assert pending.step(5) == []  # returns at once, with nothing done yet
        frames += 1
    assert frames > 5 and "too slow: no answer within 0.5 s" in pending.error
    assert episode.commit() is None and episode.ending.reason == pending.error


def test_events_of_a_worker_search_replay_step_by_step() -> None:
    in_process = planner_factory()("limited-astar", n=20)
    isolated = planner_factory(isolate=True)("limited-astar", n=20)
    replays = []
    for planner in (in_process, isolated):
        episode = Episode(world(), planner, Stationary())
        pending = episode.begin(record=True)
        events = []
        while not pending.decided:
            events += pending.step(1)
        replays.append((events, pending.move))
    assert replays[0] == replays[1] and len(replays[0][0]) > 20


def test_rewinding_an_isolated_planner_replays_it_in_a_new_worker() -> None:
    planner = planner_factory(isolate=True)("rtaa", n=5)
    episode = Episode(World(Grid.empty(12, 12), (0, 0), (11, 11)), planner, Stationary())
    for _ in range(4):
        episode.play_round()
    first = [r.robot_after for r in episode.rounds]
    episode.rewind(2)
    episode.play_round()
    episode.play_round()
    assert [r.robot_after for r in episode.rounds] == first


def test_the_session_of_both_front_ends_runs_plug_ins_in_a_worker() -> None:
    scenario = Scenario(world=world((0, 1)), planner=spec("HardExit"))
    session = Session(scenario, make_planner=planner_factory(Limits(seconds=2.0)))
    episode = session.episode()
    assert isinstance(episode.planner, ProcessPlanner)
    assert "planner's process ended (exit code 7)" in episode.run().reason


def test_a_planner_that_cannot_be_built_is_a_planner_error() -> None:
    with pytest.raises(PlannerError, match="could not be built: KeyError"):
        planner_factory()(spec("BadConstructor"))


def test_ctrl_c_during_bench_stops_everything_without_tracebacks(tmp_path: Path) -> None:
    import os
    import subprocess
    import sys
    import time

    root = Path(__file__).resolve().parents[1]
    command = [sys.executable, "-m", "intercept", "bench", "--suite", "random", "--size", "6x5",
               "--count", "2", "--no-oracle", "--planners", f"{spec('Spins')},greedy",
               "--workers", "2", "--time-limit", "100"]
    bench = subprocess.Popen(
        command, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        env={**os.environ, "PYTHONPATH": str(root)}, start_new_session=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    time.sleep(4)  # the spinning planner is running by now (if not, Ctrl+C comes earlier)
    os.killpg(bench.pid, signal.SIGINT)
    out, err = bench.communicate(timeout=30)  # every process holding the pipes has ended
    assert bench.returncode == 130 and err == "intercept: interrupted\n" and out == ""


def test_describing_a_plug_in_runs_its_code_only_in_a_worker(tmp_path: Path, capsys) -> None:
    from game.engine.guard import planner_info

    exits = tmp_path / "exits.py"
    exits.write_text("import os\nos._exit(9)\n")  # at import: would end any process that imports it
    with pytest.raises(PlannerError, match=r"process ended \(exit code 9\)"):
        planner_info(f"{exits}:Planner")
    assert main(["planners", f"{exits}:Planner"]) == 2  # still here, and says why
    assert "process ended (exit code 9)" in capsys.readouterr().err
    info = planner_info(spec("Good"))
    assert info.name == "good" and info.parameters == ()
