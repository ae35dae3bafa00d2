"""Writes the malformed files beside this script (run it again to rebuild them).

Each file is one way a map or scenario file was found to be misread or to crash the reader
(issue 13). tests/data/malformed/expected.toml holds the exact message each must get, and
tests/test_malformed.py checks them. Run from the repository root:

    PYTHONPATH=. python tests/data/malformed/make_corpus.py
"""

from __future__ import annotations

import gzip
import struct
import zlib
from io import BytesIO
from pathlib import Path

import numpy as np
from PIL import Image

HERE = Path(__file__).resolve().parent


def chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png(image: Image.Image) -> bytes:
    out = BytesIO()
    image.save(out, format="PNG")
    return out.getvalue()


def main() -> None:
    files: dict[str, bytes] = {}
    # -- PNG --------------------------------------------------------------------------------
    small = png(Image.fromarray(np.array([[0, 255], [255, 255]], dtype=np.uint8)))
    broken = bytearray(small)
    broken[small.index(b"IDAT") + 6] ^= 0xFF  # damage the compressed pixels
    files["broken_chunk.png"] = bytes(broken)
    files["truncated.png"] = small[:45]
    # Read right, not refused: a 16-bit grey image with one dark pixel, a transparent one.
    deep = np.full((2, 3), 65535, dtype=np.uint16)
    deep[0, 0] = 1000
    files["grey16_dark.png"] = png(Image.fromarray(deep))
    clear = np.zeros((2, 3, 4), dtype=np.uint8)  # transparent black everywhere ...
    clear[1, 2] = (0, 0, 0, 255)  # ... but one opaque black pixel
    files["transparent.png"] = png(Image.fromarray(clear, "RGBA"))
    header = struct.pack(">IIBBBBB", 20000, 20000, 1, 0, 0, 0, 0)
    files["bomb.png"] = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
                         + chunk(b"IDAT", zlib.compress(b"\0" * 2501)) + chunk(b"IEND", b""))
    bmp = BytesIO()
    Image.new("L", (2, 2), 0).save(bmp, format="BMP")
    files["bmp_named.png"] = bmp.getvalue()
    files["postscript.png"] = b"%!PS-Adobe-3.0 EPSF-3.0\n%%BoundingBox: 0 0 10 10\nshowpage\n"
    # -- Moving AI --------------------------------------------------------------------------
    files["extra_rows.map"] = b"type octile\nheight 1\nwidth 3\nmap\n...\n@@@\n"
    files["zero_size.map"] = b"type octile\nheight 0\nwidth 0\nmap\n"
    files["negative.map"] = b"type octile\nheight -3\nwidth 4\nmap\n"
    files["huge_header.map"] = b"type octile\nheight 1000000\nwidth 1000000\nmap\n"
    files["not_number.map"] = b"type octile\nheight two\nwidth 4\nmap\n"
    files["no_map_line.map"] = b"type octile\nheight 1\nwidth 1\n"
    files["bad_terrain.map"] = b"type octile\nheight 1\nwidth 3\nmap\n.X.\n"
    # -- course text ------------------------------------------------------------------------
    files["lone_cr.txt"] = b"0 0 1\r0 0 0\r"  # two rows, old Mac line endings
    files["empty.txt"] = b""
    files["blank_lines.txt"] = b"\n \n\t\n"
    files["ragged.txt"] = b"0 0 0\n0 0\n"
    files["not_binary.txt"] = b"0 0 2\n"
    files["words.txt"] = b"0 zero 1\n"
    files["undecodable.txt"] = b"0 0 \xff\n"
    files["bomb.txt.gz"] = gzip.compress(b"0" * (260 * 1024 * 1024), compresslevel=9, mtime=0)
    files["damaged.txt.gz"] = gzip.compress(b"0 0\n0 0\n", mtime=0)[:-6]
    # -- scenarios --------------------------------------------------------------------------
    start = '[map]\ninline = "..."\n[robot]\nstart = [0, 0]\n[target]\nstart = [2, 0]\n'
    files["target_unknown_key.toml"] = (start + 'colour = "red"\n').encode()
    files["episode_text.toml"] = ('episode = "x"\n' + start).encode()
    files["planner_list.toml"] = ('planner = [1, 2]\n' + start).encode()
    files["corner_text.toml"] = start.replace('"..."', '"..."\ncorner_cutting = "false"').encode()
    files["seed_text.toml"] = (start + '[episode]\nseed = "7"\n').encode()
    files["max_moves_zero.toml"] = (start + '[episode]\nmax_moves = 0\n').encode()
    files["unknown_table.toml"] = (start + '[robots]\nstart = [0, 0]\n').encode()
    files["policy_unknown.toml"] = (start + 'policy = "teleport"\n').encode()
    files["code_named.toml"] = (start + '[planner]\nname = "student.py:Mine"\n').encode()
    files["not_toml.toml"] = b"[map\n"
    files["map_missing.toml"] = b'[map]\npath = "absent.txt"\n[robot]\nstart = [0, 0]\n'
    for name, data in files.items():
        (HERE / name).write_bytes(data)


if __name__ == "__main__":
    main()
