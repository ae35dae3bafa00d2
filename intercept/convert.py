"""``intercept convert IN OUT``: a map from one format to another, chosen by file name."""

from __future__ import annotations

import argparse
from pathlib import Path

from planners.maps.files import read_map, write_map


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("source", type=Path, help="map to read (.txt[.gz], .map, .png)")
    parser.add_argument("dest", type=Path, help="map to write; the extension picks the format")


def run(args: argparse.Namespace) -> int:
    blocked = read_map(args.source)
    write_map(blocked, args.dest)
    width, height = blocked.shape
    print(f"wrote {args.dest} ({width}x{height}, {int(blocked.sum())} obstacles)")
    return 0
