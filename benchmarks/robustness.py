"""The README's robustness figures: inputs tried, crashes, hangs and files lost.

    PYTHONPATH=. python benchmarks/robustness.py [--scale 1.0] [--kills 200]

- maps and scenarios: mutations of a valid file in every format (tests/fuzz_inputs.py), each
  written to disk and read; a *crash* is any exception other than a one-line InterceptError;
- course text: random text, read by the fast and the careful reader; a disagreement counts as a
  crash (a silent misread);
- command lines: random options and values run through ``intercept.cli.main`` in-process; a
  crash is an exception out of main, a status other than 0 or 2, or an error of more than one
  line;
- faulty planners: every class of tests/data/planners/faulty.py through ``intercept run`` (its
  own process each) and one ``intercept bench`` with all of them; a crash is a traceback, a
  status other than 0/2 or an episode without its reason;
- a *hang* is any input that takes more than HANG_SECONDS (SIGALRM in-process, a timeout for
  the subprocesses);
- saves killed: a child process saves a 5 MB map over and over and is killed with SIGKILL at a
  random moment; a file is *lost* when it then does not read as one of the two versions. A
  last save must leave no temporary file behind.
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import gzip
import io
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from intercept.cli import main  # noqa: E402
from planners.maps.course_text import _parse_course_slowly, parse_course  # noqa: E402
from planners.maps.files import MapError, read_map, write_map  # noqa: E402
from tests import fuzz_inputs  # noqa: E402
from tests.data.planners import faulty  # noqa: E402

HANG_SECONDS = 20


class Hang(Exception):
    pass


def _alarm(signum: int, frame: object) -> None:
    raise Hang


def timed(call):  # type: ignore[no-untyped-def]
    """call(), or Hang past HANG_SECONDS."""
    signal.alarm(HANG_SECONDS)
    try:
        return call()
    finally:
        signal.alarm(0)


def files(folder: Path, rng: random.Random, count: int, tally: Counter) -> None:
    for name, seed in fuzz_inputs.SEEDS.items():
        for number in range(count):
            data = fuzz_inputs.mutate(seed, fuzz_inputs.random_edits(rng))
            target = f"f{number}-{name}"
            try:
                result = timed(lambda: fuzz_inputs.outcome(  # noqa: B023
                    lambda: fuzz_inputs.read_file(folder, target, data)))  # noqa: B023
            except Hang:
                result = "hang"
            record(tally, f"file {name}", result, data[:80])
            (folder / target).unlink(missing_ok=True)


def course_text(rng: random.Random, count: int, tally: Counter) -> None:
    pieces = [b"0", b"1", b" ", b"\t", b"\r", b"\n", b"\r\n", b"0.0", b"1e0", b",", b"2", b"00"]
    for _ in range(count):
        data = b"".join(rng.choice(pieces) for _ in range(rng.randrange(80)))
        outcomes = []
        for reader in (parse_course, _parse_course_slowly):
            try:
                outcomes.append(reader(data, "<map>"))
            except MapError:
                outcomes.append(None)
        fast, careful = outcomes
        agree = (fast is None) == (careful is None) and (
            fast is None or np.array_equal(fast, careful))
        record(tally, "course text", "read" if agree else "crash: readers disagree", data)


def command_lines(folder: Path, rng: random.Random, count: int, tally: Counter) -> None:
    fuzz_inputs.write_seed_files(folder)
    for _ in range(count):
        picks = [rng.randrange(1000) for _ in range(rng.randrange(1, 10))]
        argv = fuzz_inputs.command_line(picks, folder)
        err = io.StringIO()
        try:
            with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
                code = timed(lambda: main(list(argv)))  # noqa: B023
            lines = err.getvalue().strip().splitlines()
            if code not in (0, 2) or (code == 2 and len(lines) != 1):
                result = f"crash: status {code}, {len(lines)} error lines"
            else:
                result = "read"
        except Hang:
            result = "hang"
        except BaseException as error:  # noqa: B036  # what is counted: anything out of main
            result = f"crash: {type(error).__name__}: {error}"
        record(tally, "command line", result, argv)


def planners(folder: Path, tally: Counter) -> None:
    (folder / "m.txt").write_text("0 0\n1 0\n0 0\n0 0\n")
    pids = folder / "pids"
    env = {**os.environ, "PYTHONPATH": str(ROOT), "FAULTY_PIDS": str(pids)}
    limits = ["--time-limit", "2", "--memory-limit", "1024"]
    path = Path(faulty.__file__)
    for name, reason in {**faulty.REASONS, **faulty.FAILS_TO_BUILD}.items():
        robot = "0,0" if name == "WritesGrid" else "0,1"
        command = [sys.executable, "-m", "intercept", "run", "--map", str(folder / "m.txt"),
                   "--robot", robot, "--target", "3,1", "--target-policy", "stationary",
                   "--planner", f"{path}:{name}", "--json", *limits]
        try:
            done = subprocess.run(command, capture_output=True, text=True, errors="replace",
                                  env=env, timeout=HANG_SECONDS)
        except subprocess.TimeoutExpired:
            record(tally, "faulty planner (run)", "hang", name)
            continue
        ok = "Traceback" not in done.stderr and done.returncode in (0, 2) and (
            reason in done.stderr if done.returncode == 2
            else reason in json.loads(done.stdout)["reason"])
        left = _still_running(pids)
        result = "read" if ok and not left else f"crash: {done.stderr} (left running: {left})"
        record(tally, "faulty planner (run)", result, name)
    names = ",".join(f"{path}:{name}" for name in {**faulty.REASONS, **faulty.FAILS_TO_BUILD})
    command = [sys.executable, "-m", "intercept", "bench", "--suite", "random", "--size", "6x5",
               "--count", "1", "--no-oracle", "--planners", names, "--workers", "2",
               "--out", str(folder / "bench"), *limits]
    try:
        done = subprocess.run(command, capture_output=True, text=True, errors="replace", env=env,
                              timeout=300)
    except subprocess.TimeoutExpired:
        record(tally, "faulty planner (bench)", "hang", names)
        return
    if done.returncode != 0 or "Traceback" in done.stderr:
        record(tally, "faulty planner (bench)", f"crash: {done.stderr}", names)
        return
    with open(folder / "bench" / "bench.csv", encoding="utf-8", newline="") as handle:
        endings = {row["planner"]: row["ending"] for row in csv.DictReader(handle)}
    for name, reason in {**faulty.REASONS, **faulty.FAILS_TO_BUILD}.items():
        ending = endings.get(f"{path}:{name}", "no row")
        # On the bench's map a planner that keeps the rules ends by that map (off its edge,
        # caught); every other one must end with its own reason.
        if name in faulty.ENDS_BY_WORLD:
            ok = ending != "no row" and not ending.startswith("failed:")
        else:
            ok = reason in ending
        record(tally, "faulty planner (bench)", "read" if ok else f"crash: {ending}", name)


def _still_running(pids: Path) -> list[int]:
    """Processes a faulty planner started that outlived its run (then forgets them)."""
    noted = [int(line) for line in pids.read_text().split()] if pids.exists() else []
    pids.unlink(missing_ok=True)
    running = []
    for pid in noted:
        with contextlib.suppress(OSError):
            if Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()[0] != "Z":
                running.append(pid)
    return running


def hostile(folder: Path, tally: Counter) -> None:
    """Issue 20's inputs: each gets its one-line message (or is read), without a traceback,
    in bounded time; the oversized maps are refused before they are parsed."""
    world = ["--map", str(folder / "m.txt"), "--robot", "0,1", "--target", "3,1"]
    (folder / "bom.txt").write_bytes(b"\xef\xbb\xbf0 0\n0 1\n")
    (folder / "long.txt").write_bytes(b"x" * 10_000_000 + b"\n")
    odd = folder / "odd\nname\x1b[2J.txt"
    odd.write_bytes(b"0 2\n")
    readonly = folder / "readonly.txt"
    readonly.write_text("0 0\n")
    readonly.chmod(0o444)
    for name, row, rows in [("fixed.txt.gz", b"0 " * 11999 + b"0\n", 10600),
                            ("spelled.txt.gz", b"0.0 " * 8399 + b"0.0\n", 6250),
                            ("plain.txt", b"0 " * 7999 + b"0\n", 6260)]:
        with (gzip.open if name.endswith(".gz") else open)(folder / name, "wb") as handle:
            for _ in range(rows):
                handle.write(row)
    cases = [  # (argv, exit status, words the one line must hold)
        *[(["convert", str(folder / name), str(folder / "out.txt")], 2, "cell limit")
          for name in ("fixed.txt.gz", "spelled.txt.gz", "plain.txt")],
        (["bench", "--suite", "random", "--size", "30000x30000"], 2, "cell limit"),
        (["sweep", "--suite", "random", "--size", "100000x100000", "--planner", "rtaa",
          "--param", "n",
          "--values", "1", "--out", str(folder / "sweep")], 2, "cell limit"),
        (["run", *world, "--seed", "-1", "--target-policy", "random"], 2, "at least 0"),
        (["run", *world, "--time-limit", "1e300"], 2, "at most"),
        (["run", *world, "--memory-limit", "99999999999999999999"], 2, "at most"),
        (["run", *world, "--plot", str(folder / "x.txt")], 2, "a figure is written as"),
        (["run", *world, "--plot", str(folder)], 2, "is a folder"),
        (["run", *world, "--planner", "astar", "--param", "epsilon=inf"], 2, "finite"),
        (["bench", "--planners", ""], 2, "names no planner"),
        (["convert", str(folder / "bom.txt"), str(folder / "out.txt")], 0, ""),
        (["convert", str(folder / "long.txt"), str(folder / "out.txt")], 2, "characters)"),
        (["convert", str(odd), str(folder / "out.txt")], 2, "\\n"),
        (["convert", str(folder / "bom.txt"), str(readonly)], 2, "read-only"),
    ]
    for argv, status, words in cases:
        err = io.StringIO()
        try:
            with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
                code = timed(lambda: main(list(argv)))  # noqa: B023
            lines = err.getvalue().splitlines()
            ok = code == status and (status == 0 or (len(lines) == 1 and words in lines[0]))
            result = "refused" if ok else f"crash: status {code}: {err.getvalue()[:200]}"
        except Hang:
            result = "hang"
        except BaseException as error:  # noqa: B036  # what is counted: anything out of main
            result = f"crash: {type(error).__name__}: {error}"
        record(tally, "hostile inputs (issue 20)", result, argv[:3])


def killed_saves(folder: Path, kills: int, rng: random.Random, tally: Counter) -> None:
    """Save over and over in a child; SIGKILL it; the file must read as one of both versions."""
    versions = [np.random.default_rng(seed).random((1500, 1700)) < 0.3 for seed in (1, 2)]
    path = folder / "saved.txt"
    write_map(versions[0], path)
    for _ in range(kills):
        child = os.fork()
        if child == 0:
            number = 0
            while True:
                write_map(versions[number % 2], path)
                number += 1
        time.sleep(rng.uniform(0.05, 0.8))
        os.kill(child, signal.SIGKILL)
        os.waitpid(child, 0)
        try:
            blocked = read_map(path)
            intact = any(np.array_equal(blocked, v) for v in versions)
        except MapError:
            intact = False
        record(tally, "save killed", "read" if intact else "lost", path)
    write_map(versions[0], path)  # cleans up the temporaries of the killed saves
    left = [p.name for p in folder.glob(".saved.txt.*")]
    record(tally, "save killed", "read" if not left else f"lost: {len(left)} temporaries", left)


FAILURES: list[str] = []


def record(tally: Counter, group: str, result: str, example: object) -> None:
    kind = result.split(":")[0]
    tally[(group, kind)] += 1
    if kind not in ("read", "refused"):
        FAILURES.append(f"{group}: {result[:200]} <- {example!r:.200}")


def main_() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scale", type=float, default=1.0, help="multiplies the input counts")
    parser.add_argument("--kills", type=int, default=200)
    parser.add_argument("--seed", type=int, default=13)
    args = parser.parse_args()
    signal.signal(signal.SIGALRM, _alarm)
    rng = random.Random(args.seed)
    tally: Counter = Counter()
    started = time.perf_counter()
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        files(folder, rng, int(1500 * args.scale), tally)
        course_text(rng, int(3000 * args.scale), tally)
        command_lines(folder, rng, int(1500 * args.scale), tally)
        planners(folder, tally)
        hostile(folder, tally)
        killed_saves(folder, args.kills, rng, tally)
    groups = sorted({group for group, _ in tally})
    print("| inputs | tried | read or refused | crashes | hangs | files lost |")
    print("|---|---|---|---|---|---|")
    totals = Counter()
    for group in groups:
        row = {kind: tally[(group, kind)] for kind in ("read", "refused", "crash", "hang", "lost")}
        tried = sum(row.values())
        totals.update(row)
        print(f"| {group} | {tried} | {row['read'] + row['refused']} | {row['crash']} | "
              f"{row['hang']} | {row['lost']} |")
    tried = sum(totals.values())
    print(f"| **all** | {tried} | {totals['read'] + totals['refused']} | {totals['crash']} | "
          f"{totals['hang']} | {totals['lost']} |")
    print(f"\n{time.perf_counter() - started:.0f} s")
    for failure in FAILURES[:30]:
        print(failure)
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main_())
