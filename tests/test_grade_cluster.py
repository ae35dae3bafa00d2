"""``intercept grade --scheduler`` on a real Dask cluster: a ``dask scheduler`` and two
``dask worker`` processes started here on 127.0.0.1, and a worker lost mid-run whose episodes
run again on the other one, never counted against the student."""

from __future__ import annotations

import csv
import os
import shutil
import signal
import socket
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from intercept.cli import main
from intercept.grade.cluster import dask_client
from intercept.grade.grader import Progress, plan_jobs, run_missing
from intercept.grade.scenes import read_scene_file
from intercept.grade.settings import Settings
from intercept.grade.store import ResultStore
from intercept.grade.submissions import find_submissions
from tests.data.grade_class import GOOD, HOSTILE, write_scenes

REPOSITORY = Path(__file__).resolve().parents[1]
START_SECONDS = 90


def _free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def _start(arguments: list[str], log: Path) -> subprocess.Popen[bytes]:
    env = dict(os.environ, PYTHONPATH=str(REPOSITORY))
    with open(log, "wb") as out:
        return subprocess.Popen(arguments, env=env, stdout=out, stderr=subprocess.STDOUT,
                                start_new_session=True)


def _stop(process: subprocess.Popen[bytes]) -> None:
    try:
        os.killpg(process.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    process.wait(timeout=30)


@pytest.fixture
def cluster(tmp_path: Path) -> Iterator[tuple[str, list[subprocess.Popen[bytes]]]]:
    dask = shutil.which("dask")
    if dask is None:
        pytest.skip("the dask command is not installed (pip install 'dask[distributed]')")
    address = f"tcp://127.0.0.1:{_free_port()}"
    processes = [_start([dask, "scheduler", "--host", "127.0.0.1", "--port",
                         address.rpartition(":")[2], "--no-dashboard"], tmp_path / "s.log")]
    try:
        processes += [_start([dask, "worker", address, "--nthreads", "1", "--nworkers", "1",
                              "--host", "127.0.0.1", "--no-dashboard"], tmp_path / f"w{n}.log")
                      for n in range(2)]
        from distributed import Client

        deadline = time.monotonic() + START_SECONDS
        while True:  # the scheduler may not listen yet
            try:
                with Client(address, timeout=10) as client:
                    client.wait_for_workers(2, timeout=START_SECONDS)
                break
            except (OSError, TimeoutError):
                if time.monotonic() > deadline:
                    raise
                time.sleep(1)
        yield address, processes[1:]
    finally:
        for process in reversed(processes):
            _stop(process)


def test_grading_on_an_existing_cluster(tmp_path: Path, cluster) -> None:
    address, _ = cluster
    (tmp_path / "class").mkdir()
    (tmp_path / "class" / "alice.py").write_text(GOOD)
    (tmp_path / "class" / "hard_exit.py").write_text(HOSTILE["hard_exit"])
    scenes = write_scenes(tmp_path / "hidden")
    out = tmp_path / "out"
    assert main(["grade", str(tmp_path / "class"), "--scene-file", str(scenes), "--out", str(out),
                 "--clock", "logical", "--scheduler", address, "--quiet"]) == 0
    with open(out / "results.csv", encoding="utf-8") as table:
        found = {(row["student"], row["scene"]): row for row in csv.DictReader(table)}
    assert found[("alice", "open")]["caught"] == found[("alice", "wall")]["caught"] == "True"
    assert "planner's process ended (exit code 0)" in found[("hard_exit", "wall")]["reason"]


def test_a_lost_workers_episodes_run_again_elsewhere(tmp_path: Path, cluster) -> None:
    address, workers = cluster
    slow = GOOD.replace("    best, best_distance", "    import time\n    time.sleep(0.1)\n"
                        "    best, best_distance", 1)
    (tmp_path / "class").mkdir()
    for student in ("ann", "ben", "cat"):
        (tmp_path / "class" / f"{student}.py").write_text(slow + f"# {student}\n")
    scenes = read_scene_file(write_scenes(tmp_path / "hidden"))
    jobs = plan_jobs(find_submissions(tmp_path / "class"), scenes, Settings(clock="logical"))
    store = ResultStore(tmp_path / "results.jsonl")

    lost: list[subprocess.Popen[bytes]] = []
    running: list[int] = []

    def lose_a_worker(progress: Progress) -> None:
        """After the first row, kill (with its nanny) a worker that is running a batch."""
        running.append(progress.running)
        if lost or progress.done < 1:
            return
        busy = [address for address, keys in client.processing().items() if keys]
        if busy:
            pid = client.run(os.getpid, workers=busy[:1])[busy[0]]
            victim = next(w for w in workers if w.pid == os.getpgid(pid))
            _stop(victim)
            lost.append(victim)

    with dask_client(address, None) as client:
        final = run_missing(client, jobs, scenes, store, lose_a_worker, batch=2)
    store.close()
    assert lost  # a worker was lost while it ran a batch
    assert 1 <= max(running) <= len(jobs) and running[-1] == 0
    assert (final.done, final.failed) == (len(jobs), 0)
    assert all(row["caught"] for row in store.results.values())
