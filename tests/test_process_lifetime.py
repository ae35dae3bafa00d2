"""Plug-ins stay inside their box: no process a planner starts outlives its worker or holds the
caller's output open, start-up is bounded by the time limit, and a planner's prints go to the
caller's stderr or to the log a front end chose, never to the caller's stdout.

Each run is a real ``intercept`` process whose pipes the test reads to the end: a leaked child
holding them would make ``communicate`` wait (bounded here, so it fails instead of hanging).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from game.engine import planner_output
from game.engine.guard import Limits, planner_factory
from game.engine.process_planner import ProcessPlanner
from planners.maps.grid import Grid
from planners.registry import PlannerError
from tests.data.planners import faulty

ROOT = Path(__file__).resolve().parents[1]
FAULTY = Path(faulty.__file__)
BOUND = 90  # seconds a run may take before the test gives up (not a speed test)


def _intercept(tmp_path: Path, *argv: str) -> tuple[subprocess.CompletedProcess[str], list[int]]:
    """Run ``intercept`` to the end of its output; also the pids its planners noted."""
    pids = tmp_path / "pids"
    env = {**os.environ, "PYTHONPATH": str(ROOT), "FAULTY_PIDS": str(pids),
           "INTERCEPT_SCORES": str(tmp_path / "scores.json")}
    done = subprocess.run([sys.executable, "-m", "intercept", *argv], cwd=tmp_path, env=env,
                          capture_output=True, text=True, errors="replace", timeout=BOUND)
    noted = [int(line) for line in pids.read_text().split()] if pids.exists() else []
    return done, noted


def _alive(pid: int) -> bool:
    """Running (a zombie waiting for its parent counts as ended)."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.fixture
def world_map(tmp_path: Path) -> Path:
    path = tmp_path / "m.txt"
    path.write_text("0 0\n0 0\n0 0\n0 0\n0 0\n0 0\n")
    return path


pytestmark = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")


@pytest.mark.parametrize("name", faulty.STARTS_PROCESSES)
def test_no_process_a_planner_starts_outlives_the_run(
        tmp_path: Path, world_map: Path, name: str) -> None:
    done, pids = _intercept(
        tmp_path, "run", "--map", str(world_map), "--robot", "0,1", "--target", "5,1",
        "--target-policy", "stationary", "--planner", f"{FAULTY}:{name}", "--json",
        "--time-limit", "5")
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["reason"] == "caught after 4 moves"
    assert len(pids) == 4 and not [pid for pid in pids if _alive(pid)]


def test_bench_output_ends_with_its_table(tmp_path: Path) -> None:
    planners = ",".join(f"{FAULTY}:{name}" for name in ("StartsProcesses", "ForksSpinners"))
    done, pids = _intercept(
        tmp_path, "bench", "--suite", "random", "--size", "6x5", "--count", "1", "--no-oracle",
        "--planners", planners, "--workers", "2", "--out", str(tmp_path / "out"),
        "--time-limit", "5")
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr
    assert pids and not [pid for pid in pids if _alive(pid)]


def test_a_slow_import_is_bounded_by_the_time_limit(tmp_path: Path, world_map: Path) -> None:
    slow = tmp_path / "slow.py"
    slow.write_text("import time\ntime.sleep(3600)\n")
    done, _ = _intercept(
        tmp_path, "run", "--map", str(world_map), "--robot", "0,1", "--target", "5,1",
        "--planner", f"{slow}:Planner", "--time-limit", "1")
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr == ("intercept run: error: too slow to start: importing and building "
                           "the planner took more than 1 s (planner stopped)\n")


def test_reading_a_slow_plugin_is_bounded_by_the_time_limit(tmp_path: Path) -> None:
    slow = tmp_path / "slow.py"
    slow.write_text("import time\ntime.sleep(3600)\n")
    message = "too slow to load: importing the planner took more than 1 s (planner stopped)"
    done, _ = _intercept(
        tmp_path, "sweep", "--suite", "random", "--size", "6x5", "--count", "1",
        "--planner", f"{slow}:Planner", "--param", "n", "--values", "1",
        "--out", str(tmp_path / "out"), "--time-limit", "1")
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr == f"intercept sweep: error: {message}\n"
    done, _ = _intercept(tmp_path, "planners", f"{slow}:Planner", "--time-limit", "1")
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr == f"intercept planners: error: {message}\n"


def test_garbage_on_every_descriptor_ends_the_episode_without_tracebacks(
        tmp_path: Path, world_map: Path) -> None:
    done, _ = _intercept(
        tmp_path, "run", "--map", str(world_map), "--robot", "0,1", "--target", "5,1",
        "--target-policy", "stationary", "--planner", f"{FAULTY}:WritesEverywhere", "--json",
        "--time-limit", "5")
    assert done.returncode == 0 and "Traceback" not in done.stderr and "Error" not in done.stderr
    assert "planner's worker" in json.loads(done.stdout)["reason"]


def test_prints_go_to_the_chosen_log(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                     capfd: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(planner_output, "_log", None)
    log = planner_output.send_to_log(tmp_path / "planners.log")
    planner = planner_factory(Limits(seconds=5))(f"{FAULTY}:Prints")
    assert isinstance(planner, ProcessPlanner)
    planner.reset(Grid.empty(4, 2), (0, 1), (3, 1))
    assert planner.search((0, 1), (3, 1)).run() == (1, 1)
    planner.close()  # the worker and its output pipe end
    deadline = time.monotonic() + BOUND
    while not log.read_text() and time.monotonic() < deadline:
        time.sleep(0.05)  # the relay thread copies it on
    assert log.read_text() == "debug output from the student's planner\n"
    assert capfd.readouterr() == ("", "")


def test_a_constructor_past_the_limit_is_a_planner_error() -> None:
    with pytest.raises(PlannerError, match="too slow to start"):
        planner_factory(Limits(seconds=0.5))(f"{FAULTY}:SlowConstructor")


def _python(tmp_path: Path, code: str) -> str:
    """Run ``code`` in a fresh interpreter (its planner workers see FAULTY_PIDS: a fork server
    started by an earlier test would not); its standard output."""
    env = {**os.environ, "PYTHONPATH": str(ROOT), "FAULTY_PIDS": str(tmp_path / "pids")}
    script = tmp_path / "driver.py"
    script.write_text("if __name__ == '__main__':\n" + "".join(
        f"    {line}\n" for line in code.strip().splitlines()))
    done = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=BOUND)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_a_bench_episode_ends_its_plugins_processes_before_it_returns(tmp_path: Path) -> None:
    """A bench episode's process exits without running finalizers, and its episode may still
    be referenced (here it is kept): the plug-in's worker and every process its code started
    end before ``run_episode`` returns, not half a second later by the worker's watchdog."""
    out = _python(tmp_path, f"""
import numpy as np
from pathlib import Path
from intercept import benchrun
from intercept.suites import BenchScene
from game.engine.guard import Limits
from tests.test_process_lifetime import _alive
kept = []
build = benchrun.build_episode
benchrun.build_episode = lambda *args, **kwargs: kept.append(build(*args, **kwargs)) or kept[-1]
for name in ("StartsProcesses", "ForksSpinners"):
    scene = BenchScene("strip", (0, 1), (5, 1), blocked=np.zeros((6, 3), bool))
    task = benchrun.EpisodeTask(scene, "{FAULTY}:" + name, limits=Limits(seconds=5))
    assert benchrun.run_episode(task).caught
noted = [int(line) for line in Path("pids").read_text().split()]
print(len(kept), len(noted), [pid for pid in noted if _alive(pid)])
""")
    kept, noted, alive = out.split(maxsplit=2)
    assert (kept, alive.strip()) == ("2", "[]") and int(noted) >= 2


def test_a_worker_ended_by_sigterm_ends_the_daemon_its_planner_forked(tmp_path: Path) -> None:
    """multiprocessing ends a daemonic worker with SIGTERM when its parent exits (a bench's
    episode process): a daemon the plug-in forked (fork, setsid, fork: no process group and no
    tag in /proc finds it) ends with the worker instead of spinning a core for ever."""
    out = _python(tmp_path, f"""
import os, signal, time
from pathlib import Path
from game.engine.guard import Limits, planner_factory
from planners.maps.grid import Grid
from tests.test_process_lifetime import _alive
planner = planner_factory(Limits(seconds=5))("{FAULTY}:ForksSpinners")
planner.reset(Grid.empty(6, 3), (0, 1), (5, 1))
planner.search((0, 1), (5, 1)).run()
while not Path("pids").exists():
    time.sleep(0.01)  # the daemon's parent notes it, then exits
spinner = int(Path("pids").read_text().split()[0])
before = _alive(spinner)
worker = planner._worker.process
os.kill(worker.pid, signal.SIGTERM)
worker.join(timeout=60)
print(before, worker.exitcode is not None, _alive(spinner))
""")
    assert out.split() == ["True", "True", "False"]
