"""Hostile inputs for the fuzz suite (tests/test_fuzz.py) and the robustness count
(benchmarks/robustness.py): valid seed files in every format, byte-level mutations of them, and
command lines drawn from the options and values that broke things before.

Everything is driven by explicit choices (a list of edits, a list of tokens), so hypothesis can
draw and shrink them and the benchmark can draw them from a seeded ``random.Random``.
"""

from __future__ import annotations

import gzip
import random
from collections.abc import Callable
from io import BytesIO
from pathlib import Path

import numpy as np
import tomli_w
from PIL import Image

from planners.errors import InterceptError
from planners.maps.files import encode_course, encode_movingai, read_map
from planners.maps.scenario import load_scenario

BLOCKED = np.array([[0, 0, 1, 0], [0, 1, 0, 0], [0, 0, 0, 0]], dtype=bool)  # 3 x 4


def _png(mode: str) -> bytes:
    grey = np.where(BLOCKED.T[::-1], 0, 255).astype(np.uint8)
    if mode == "I;16":
        image = Image.fromarray(grey.astype(np.uint16) * 257)
    elif mode == "RGBA":
        rgba = np.dstack([grey, grey, grey, np.full_like(grey, 255)])
        image = Image.fromarray(rgba, "RGBA")
    else:
        image = Image.fromarray(grey).convert(mode)
    out = BytesIO()
    image.save(out, format="PNG")
    return out.getvalue()


def _scenario() -> bytes:
    return tomli_w.dumps({
        "map": {"inline": "..#.\n.#..\n....\n", "corner_cutting": True},
        "robot": {"start": [0, 0]},
        "target": {"start": [3, 2], "policy": "random"},
        "planner": {"name": "rtaa", "n": 20},
        "episode": {"clock": "logical", "seed": 3, "max_moves": 50},
    }).encode()


#: file name -> valid content; the name's suffix picks the reader.
SEEDS: dict[str, bytes] = {
    "map.txt": encode_course(BLOCKED),
    "map.txt.gz": gzip.compress(encode_course(BLOCKED), mtime=0),
    "map.map": encode_movingai(BLOCKED),
    "grey.png": _png("L"),
    "rgba.png": _png("RGBA"),
    "deep.png": _png("I;16"),
    "palette.png": _png("P"),
    "scenario.toml": _scenario(),
}

#: Bytes that mean something to one of the formats: digits, separators, line ends, terrain,
#: TOML punctuation, PNG and gzip magic, NUL and high bytes.
INTERESTING = b"01 \t\r\n,.-e@.TGS#[]=\"'{}\x00\x85\xff\x89\x1f\x8b"

Edit = tuple[int, int, int]  # (kind, position, value)


def mutate(data: bytes, edits: list[Edit]) -> bytes:
    """Apply edits: 0 replace a byte, 1 insert one, 2 delete one, 3 cut the rest, 4 repeat a
    slice (rows that grow), 5 replace a byte with an interesting one."""
    out = bytearray(data)
    for kind, position, value in edits:
        at = position % (len(out) + 1)
        if kind == 0 and at < len(out):
            out[at] = value % 256
        elif kind == 1:
            out.insert(at, value % 256)
        elif kind == 2 and at < len(out):
            del out[at]
        elif kind == 3:
            del out[at:]
        elif kind == 4:
            out[at:at] = out[at : at + 1 + value % 16] * (1 + value % 4)
        elif kind == 5 and at < len(out):
            out[at] = INTERESTING[value % len(INTERESTING)]
    return bytes(out)


def random_edits(rng: random.Random) -> list[Edit]:
    return [(rng.randrange(6), rng.randrange(1 << 16), rng.randrange(1 << 16))
            for _ in range(rng.randrange(1, 6))]


def read_file(folder: Path, name: str, data: bytes) -> object:
    """Write ``data`` as ``name`` and read it with the reader its suffix picks."""
    path = folder / name
    path.write_bytes(data)
    if name.endswith(".toml"):
        return load_scenario(path)
    return read_map(path)


def outcome(call: Callable[[], object]) -> str:
    """"read", "refused" (a one-line InterceptError) or "crash: <type>: <message>"."""
    try:
        result = call()
    except InterceptError as error:
        text = str(error)
        if "\n" in text or not text:
            return f"crash: message of {len(text.splitlines())} lines"
        return "refused"
    except Exception as error:  # what the fuzz suite looks for
        return f"crash: {type(error).__name__}: {error}"
    if isinstance(result, np.ndarray) and (result.ndim != 2 or 0 in result.shape):
        return f"crash: read as an array of shape {result.shape}"
    return "read"


# -- command lines -----------------------------------------------------------------------------

COMMANDS = ("run", "oracle", "planners", "convert")
OPTIONS = (
    "--map", "--robot", "--target", "--scenario", "--planner", "--n", "--epsilon", "--param",
    "--target-policy", "--seed", "--clock", "--max-moves", "--time-limit", "--memory-limit",
    "--max-states", "--max-seconds", "--json", "--no-corner-cutting", "--allow-code",
)
VALUES = (
    "{map}", "{scenario}", "{absent}", "{folder}", "/dev/zero", "0,0", "3,2", "-1,0", "2,2",
    "1e9,0", "x,y", "0", "-5", "nan", "inf", "1e400", "70000", "0.5", "3", "", "limited-astar",
    "astar", "greedy", "oracle", "nope", "n=abc", "n=5", "epsilon=nan", "minimax", "random",
    "teleport", "logical", "realtime", "=", "--", "{folder}/x.py:Cls",
)


def command_line(picks: list[int], folder: Path) -> list[str]:
    """A command line from ``picks``: a command, then options each followed (usually) by a
    value. ``{map}`` and the like name files in ``folder``."""
    if not picks:
        return []
    argv = [COMMANDS[picks[0] % len(COMMANDS)]]
    names = {"{map}": folder / "map.txt", "{scenario}": folder / "scenario.toml",
             "{absent}": folder / "absent.txt", "{folder}": folder}
    for number, pick in enumerate(picks[1:]):
        token = OPTIONS[pick % len(OPTIONS)] if number % 2 == 0 else VALUES[pick % len(VALUES)]
        for placeholder, path in names.items():
            token = token.replace(placeholder, str(path))
        argv.append(token)
    if argv[0] == "run":
        argv += ["--max-moves", "30"]  # bounded episodes: the suite is about input, not play
    if argv[0] == "oracle":
        argv += ["--max-states", "100000", "--upper-bound-moves", "30"]
    if argv[0] == "convert":
        argv += [str(names["{map}"]), str(folder / "out.map")]
    return argv


def write_seed_files(folder: Path) -> None:
    for name in ("map.txt", "scenario.toml"):
        (folder / name).write_bytes(SEEDS[name])
