"""``intercept convert IN OUT``: a map from one format to another, chosen by file name."""

from __future__ import annotations

import argparse
from pathlib import Path

from planners.errors import shown_path
from planners.maps.files import read_map, write_map


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("source", type=Path, help="map to read (.txt[.gz], .map, .png)")
    parser.add_argument("dest", type=Path, help="map to write; the extension picks the format")
    parser.add_argument("--force", action="store_true",
                        help="replace DEST even if it is read-only")


def run(args: argparse.Namespace) -> int:
    blocked = read_map(args.source)
    write_map(blocked, args.dest, force=args.force)
    width, height = blocked.shape
    print(f"wrote {shown_path(args.dest)} ({width}x{height}, {int(blocked.sum())} obstacles)")
    return 0
