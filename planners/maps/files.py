"""Reading and writing maps: the course text format, Moving AI ``.map`` and PNG images.

Every reader returns a boolean array indexed ``[x, y]`` (True = obstacle) and raises
:class:`MapError` with one line naming the file, the line where it helps, and the problem.
Writers save atomically (a temporary file renamed over the target), so a failed save never
destroys the previous file.
"""

from __future__ import annotations

import gzip
import os
import zlib
from pathlib import Path

import numpy as np

from planners.errors import InterceptError
from planners.maps.atomic import write_atomically

GZIP_MAGIC = b"\x1f\x8b"
FORMATS = ("course", "movingai", "png")


class MapError(InterceptError):
    """A map that cannot be read or written; the message is one line for the user."""


# -- format detection ------------------------------------------------------------------------


def format_of(path: Path) -> str:
    """The map format a file name asks for: ``.map`` Moving AI, ``.png`` image, else course text."""
    suffixes = [s.lower() for s in path.suffixes]
    if suffixes and suffixes[-1] == ".gz":
        suffixes = suffixes[:-1]
    last = suffixes[-1] if suffixes else ""
    if last == ".map":
        return "movingai"
    if last == ".png":
        return "png"
    if last in ("", ".txt", ".csv", ".dat"):
        return "course"
    raise MapError(f"{path}: unknown map format {last!r} (use .txt[.gz], .map or .png)")


def read_map(path: str | os.PathLike[str]) -> np.ndarray:
    """Read any supported map file into a boolean obstacle array indexed [x, y]."""
    path = Path(path)
    kind = format_of(path)
    data = _read_bytes(path)
    if kind == "png":
        return parse_png(data, str(path))
    text_data = _gunzip(data, path)
    if kind == "movingai":
        return parse_movingai(text_data.decode("latin-1"), str(path))
    return parse_course(text_data, str(path))


def write_map(blocked: np.ndarray, path: str | os.PathLike[str]) -> None:
    """Write ``blocked`` in the format the file name asks for (``.gz`` compresses)."""
    path = Path(path)
    kind = format_of(path)
    if kind == "png":
        data = encode_png(blocked)
    else:
        text = encode_movingai(blocked) if kind == "movingai" else encode_course(blocked)
        data = gzip.compress(text, compresslevel=6, mtime=0) if path.suffix == ".gz" else text
    write_atomically(path, data)


def _read_bytes(path: Path) -> bytes:
    try:
        return path.read_bytes()
    except FileNotFoundError:
        raise MapError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise MapError(f"{path}: is a directory, not a map file") from None
    except OSError as error:
        raise MapError(f"{path}: cannot read: {error.strerror}") from None


def _gunzip(data: bytes, path: Path) -> bytes:
    if not data.startswith(GZIP_MAGIC):
        return data
    try:
        return gzip.decompress(data)
    except (OSError, EOFError, zlib.error):
        raise MapError(f"{path}: damaged gzip data") from None


# -- the course text format ------------------------------------------------------------------

def parse_course(data: bytes, source: str = "<map>") -> np.ndarray:
    """Parse whitespace-separated 0/1 rows; line number = x, column = y.

    The fast path reads single-digit 0/1 cells with numpy (the 50 MB map7 in well under a
    second); anything else (``0.0``, ``1e0``, stray values) goes through the careful path, which
    accepts numeric spellings of 0 and 1 and names the first bad line.
    """
    raw = np.frombuffer(data, dtype=np.uint8)
    is_digit = (raw == 48) | (raw == 49)
    digits = int(np.count_nonzero(is_digit))
    line_ends = np.flatnonzero(raw == 10)
    blanks = sum(int(np.count_nonzero(raw == code)) for code in b" \t\r")
    if not digits or digits + blanks + line_ends.size != raw.size:
        return _parse_course_slowly(data, source)
    if (is_digit[1:] & is_digit[:-1]).any():
        return _parse_course_slowly(data, source)  # multi-digit values such as 10
    regular = _parse_fixed_layout(raw, digits, line_ends)
    if regular is not None:
        return regular
    line_starts = np.concatenate(([0], line_ends + 1))
    line_starts = line_starts[line_starts < raw.size]
    per_line = np.add.reduceat(is_digit, line_starts, dtype=np.int64)
    rows = per_line[per_line > 0]
    if (rows != rows[0]).any():
        _raise_ragged(per_line, source)
    return (raw[is_digit] == 49).reshape(rows.size, int(rows[0]))


def _parse_fixed_layout(raw: np.ndarray, digits: int, line_ends: np.ndarray) -> np.ndarray | None:
    """Files written by one program put every cell at the same column of every line; such a
    file is a 2-D byte array, read without per-line bookkeeping. None if the layout varies."""
    if line_ends.size == 0 or raw.size != line_ends[-1] + 1:
        return None
    line_length = int(line_ends[0]) + 1
    if raw.size % line_length or (np.diff(line_ends) != line_length).any():
        return None
    lines = raw.reshape(-1, line_length)
    columns = np.flatnonzero((lines[0] == 48) | (lines[0] == 49))
    cells = lines[:, columns]
    # Every line has a digit in each of these columns, and there are no other digits.
    if cells.size != digits or not ((cells == 48) | (cells == 49)).all():
        return None
    return cells == 49


def _raise_ragged(per_line: np.ndarray, source: str) -> None:
    lines = np.flatnonzero(per_line > 0)
    expected = int(per_line[lines[0]])
    bad = lines[per_line[lines] != expected][0]
    raise MapError(
        f"{source}:{bad + 1}: row has {per_line[bad]} values, expected {expected} "
        f"like line {lines[0] + 1}"
    )


def _parse_course_slowly(data: bytes, source: str) -> np.ndarray:
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise MapError(f"{source}: not a text map (undecodable bytes)") from None
    rows: list[list[bool]] = []
    first_line = 0
    for number, line in enumerate(text.splitlines(), start=1):
        tokens = line.replace(",", " ").split()
        if not tokens:
            continue
        row = []
        for token in tokens:
            try:
                value = float(token)
            except ValueError:
                raise MapError(f"{source}:{number}: {token!r} is not a number") from None
            if value not in (0.0, 1.0):
                raise MapError(f"{source}:{number}: value {token!r} is not 0 or 1")
            row.append(value == 1.0)
        if rows and len(row) != len(rows[0]):
            raise MapError(
                f"{source}:{number}: row has {len(row)} values, expected {len(rows[0])} "
                f"like line {first_line}"
            )
        if not rows:
            first_line = number
        rows.append(row)
    if not rows:
        raise MapError(f"{source}: empty file")
    return np.array(rows, dtype=bool)


def encode_course(blocked: np.ndarray) -> bytes:
    """One line per x, cells separated by single spaces."""
    width, height = blocked.shape
    out = np.full((width, 2 * height), ord(" "), dtype=np.uint8)
    out[:, 0::2] = np.where(blocked, ord("1"), ord("0"))
    out[:, -1] = ord("\n")
    return out.tobytes()


# -- Moving AI .map ----------------------------------------------------------------------------

_MOVINGAI_FREE = set(".GS")
_MOVINGAI_BLOCKED = set("@OTW")


def parse_movingai(text: str, source: str = "<map>") -> np.ndarray:
    """Parse a Moving AI map. Its first map line is y = 0 and x runs along a line, as in the
    benchmark's scenario files; the array is indexed [x, y] like every map here."""
    lines = text.splitlines()
    if not any(line.strip() for line in lines):
        raise MapError(f"{source}: empty file")
    header: dict[str, str] = {}
    number = 0
    for number, line in enumerate(lines, start=1):
        words = line.split()
        if not words:
            continue
        if words[0].lower() == "map":
            break
        if len(words) != 2:
            raise MapError(f"{source}:{number}: expected 'key value' in the header, got {line!r}")
        header[words[0].lower()] = words[1]
    else:
        raise MapError(f"{source}: no 'map' line: not a Moving AI map")
    if header.get("type", "octile") != "octile":
        raise MapError(f"{source}: map type {header['type']!r} is not 'octile'")
    try:
        height, width = int(header["height"]), int(header["width"])
    except KeyError as missing:
        raise MapError(f"{source}: header has no {missing.args[0]!r} line") from None
    except ValueError:
        raise MapError(f"{source}: height and width must be whole numbers") from None
    body = lines[number : number + height]
    if len(body) < height:
        raise MapError(f"{source}: header says {height} rows, the file has {len(body)}")
    blocked = np.zeros((width, height), dtype=bool)
    for y, row in enumerate(body):
        row = row.rstrip("\r\n")
        line_number = number + y + 1
        if len(row) != width:
            raise MapError(
                f"{source}:{line_number}: row has {len(row)} cells, header says {width}"
            )
        unknown = set(row) - _MOVINGAI_FREE - _MOVINGAI_BLOCKED
        if unknown:
            raise MapError(f"{source}:{line_number}: unknown terrain {sorted(unknown)[0]!r}")
        codes = np.frombuffer(row.encode("latin-1"), dtype=np.uint8)
        blocked[:, y] = np.isin(codes, list(b"@OTW"))
    return blocked


def encode_movingai(blocked: np.ndarray) -> bytes:
    width, height = blocked.shape
    rows = np.where(blocked.T, ord("@"), ord(".")).astype(np.uint8)
    body = b"\n".join(row.tobytes() for row in rows)
    return f"type octile\nheight {height}\nwidth {width}\nmap\n".encode() + body + b"\n"


# -- PNG -------------------------------------------------------------------------------------


def parse_png(data: bytes, source: str = "<map>") -> np.ndarray:
    """Dark pixels (luminance below half) are obstacles; the bottom image row is y = 0, so the
    picture looks like the map drawn with y up."""
    from io import BytesIO

    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(BytesIO(data)) as image:
            grey = np.asarray(image.convert("L"))
    except (UnidentifiedImageError, OSError):
        raise MapError(f"{source}: not a readable PNG image") from None
    # image rows go downwards; [x, y] with y up means transposing and flipping.
    return (grey < 128).T[:, ::-1].copy()


def encode_png(blocked: np.ndarray) -> bytes:
    from io import BytesIO

    from PIL import Image

    pixels = np.where(blocked.T[::-1, :], 0, 255).astype(np.uint8)
    buffer = BytesIO()
    Image.fromarray(pixels).save(buffer, format="PNG")
    return buffer.getvalue()
