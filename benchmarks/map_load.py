"""Time to load the course maps with planners.maps.files.read_map (best of --repeat runs), beside
numpy.loadtxt for comparison. Usage: python benchmarks/map_load.py [--repeat 5] [--loadtxt]"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
COURSE = ROOT.parent / "shared" / "maps" / "ece276b"

from planners.maps.files import read_map  # noqa: E402


def best_of(repeat: int, load) -> float:
    times = []
    for _ in range(repeat):
        started = time.perf_counter()
        load()
        times.append(time.perf_counter() - started)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--loadtxt", action="store_true", help="also time numpy.loadtxt (slow)")
    args = parser.parse_args()
    print("| map | size | read_map s | np.loadtxt s |")
    print("|---|---|---|---|")
    for path in sorted(COURSE.glob("map*.txt.gz")):
        shape = read_map(path).shape
        ours = best_of(args.repeat, lambda path=path: read_map(path))
        theirs = f"{best_of(1, lambda path=path: np.loadtxt(path)):.2f}" if args.loadtxt else "-"
        print(f"| {path.name} | {shape[0]}x{shape[1]} | {ours:.3f} | {theirs} |", flush=True)


if __name__ == "__main__":
    main()
