"""Reading and writing maps: the course text format, Moving AI ``.map`` and PNG images.

Every reader returns a boolean array indexed ``[x, y]`` (True = obstacle) and raises
:class:`MapError` with one line naming the file, the line where it helps, and the problem.
Writers save atomically (a temporary file renamed over the target), so a failed save never
destroys the previous file.
"""

from __future__ import annotations

import gzip
import os
import stat
import struct
import warnings
import zlib
from pathlib import Path

import numpy as np

from planners.errors import InterceptError
from planners.maps.atomic import write_atomically

GZIP_MAGIC = b"\x1f\x8b"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
FORMATS = ("course", "movingai", "png")
#: The largest map read: twice the course's map7 (5000 x 5000). Sizes are checked before
#: anything of that size is allocated, so a hostile header or image cannot exhaust memory.
MAX_CELLS = 50_000_000
#: The most bytes read from a file, or decompressed from a .gz (course text needs about 2
#: bytes per cell; map7 is 50 MB).
MAX_BYTES = 256 * 1024 * 1024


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
    data = read_limited(path, MAX_BYTES, MapError)
    if kind == "png":
        return parse_png(data, str(path))
    text_data = _gunzip(data, path)
    if kind == "movingai":
        return parse_movingai(text_data.decode("latin-1"), str(path))
    return parse_course(text_data, str(path))


def read_limited(path: Path, limit: int, error: type[Exception]) -> bytes:
    """A regular file's bytes, at most ``limit`` of them, else ``error`` with one line.

    The file is opened without blocking and checked with fstat, so a FIFO, a device such as
    /dev/zero or a folder is refused instead of hanging or filling memory.
    """
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
    except FileNotFoundError:
        raise error(f"{path}: no such file") from None
    except IsADirectoryError:
        raise error(f"{path}: is a directory, not a file") from None
    except OSError as failure:
        raise error(f"{path}: cannot read: {failure.strerror}") from None
    try:
        status = os.fstat(fd)
        if stat.S_ISDIR(status.st_mode):
            raise error(f"{path}: is a directory, not a file")
        if not stat.S_ISREG(status.st_mode):
            raise error(f"{path}: not a regular file (a device, pipe or socket)")
        if status.st_size > limit:
            raise error(f"{path}: {status.st_size} bytes is more than the {_mb(limit)} limit")
        with os.fdopen(fd, "rb", closefd=False) as handle:
            data = handle.read(limit + 1)
    except OSError as failure:
        raise error(f"{path}: cannot read: {failure.strerror}") from None
    finally:
        os.close(fd)
    if len(data) > limit:
        raise error(f"{path}: more than the {_mb(limit)} limit")
    return data


def _mb(size: int) -> str:
    return f"{size // (1024 * 1024)} MB"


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


def _gunzip(data: bytes, path: Path) -> bytes:
    """Decompress gzip data (detected by content), at most MAX_BYTES of it: a small .gz can
    expand to gigabytes."""
    if not data.startswith(GZIP_MAGIC):
        return data
    from io import BytesIO

    try:
        with gzip.GzipFile(fileobj=BytesIO(data)) as stream:
            text = stream.read(MAX_BYTES + 1)
    except (OSError, EOFError, zlib.error):
        raise MapError(f"{path}: damaged gzip data") from None
    if len(text) > MAX_BYTES:
        raise MapError(f"{path}: expands to more than the {_mb(MAX_BYTES)} limit")
    return text


def check_size(width: int, height: int, source: str) -> None:
    """Refuse an empty or oversized map before anything is allocated for it."""
    if width < 1 or height < 1:
        raise MapError(f"{source}: a map needs at least one cell, got {width} x {height}")
    if width * height > MAX_CELLS:
        raise MapError(f"{source}: {width} x {height} is more than the {MAX_CELLS} cell limit")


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
    carriage = np.flatnonzero(raw == 13)
    if carriage.size and (carriage[-1] + 1 >= raw.size or (raw[carriage + 1] != 10).any()):
        return _parse_course_slowly(data, source)  # a lone CR ends a line, as in splitlines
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
    check_size(rows.size, int(rows[0]), source)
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
    if cells.shape[1] == 0:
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
    check_size(len(rows), len(rows[0]), source)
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
    # Lines end at LF (or CRLF) only: splitlines would also split at bytes such as 0x85.
    lines = [line.rstrip("\r") for line in text.removesuffix("\n").split("\n")]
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
    check_size(width, height, source)
    body = lines[number : number + height]
    if len(body) < height:
        raise MapError(f"{source}: header says {height} rows, the file has {len(body)}")
    extra = [line for line in lines[number + height :] if line.strip()]
    if extra:
        raise MapError(f"{source}: header says {height} rows, the file has "
                       f"{height + len(extra)} (line {number + height + 1} and on)")
    blocked = np.zeros((width, height), dtype=bool)
    for y, row in enumerate(body):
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
    """Dark pixels (luminance below half of the image's range) are obstacles; transparent
    pixels show the white page behind them and are free. The bottom image row is y = 0, so the
    picture looks like the map drawn with y up.

    Only PNG is decoded (Pillow would otherwise open whatever format the bytes are, a
    PostScript file through Ghostscript included), and the image's size is checked before its
    pixels are.
    """
    from io import BytesIO

    from PIL import Image

    if not data.startswith(PNG_MAGIC):
        raise MapError(f"{source}: not a PNG image (the name says .png, the content does not)")
    if data[12:16] == b"IHDR" and len(data) >= 24:
        width, height = struct.unpack(">II", data[16:24])
        check_size(width, height, source)  # before Pillow allocates anything
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            with Image.open(BytesIO(data), formats=["PNG"]) as image:
                check_size(image.width, image.height, source)
                dark = _dark_pixels(image)
    except MapError:
        raise
    except Exception:  # Pillow raises many types for damaged data; all mean "bad file"
        raise MapError(f"{source}: not a readable PNG image (damaged or truncated)") from None
    # image rows go downwards; [x, y] with y up means transposing and flipping.
    return dark.T[:, ::-1].copy()


def _dark_pixels(image: object) -> np.ndarray:
    """Obstacles by luminance, in the image's own range (16-bit greys go to 65535)."""
    from PIL import Image

    assert isinstance(image, Image.Image)
    if image.mode in ("I", "I;16", "I;16B", "I;16L", "F"):
        # 16-bit greyscale: convert("L") would clip everything above 255 to white.
        values = np.asarray(image, dtype=np.float64)
        return values < 32768
    has_alpha = image.mode in ("RGBA", "LA", "PA", "La", "RGBa") or "transparency" in image.info
    if has_alpha:
        page = Image.new("RGBA", image.size, (255, 255, 255, 255))
        image = Image.alpha_composite(page, image.convert("RGBA"))
    return np.asarray(image.convert("L")) < 128


def encode_png(blocked: np.ndarray) -> bytes:
    from io import BytesIO

    from PIL import Image

    pixels = np.where(blocked.T[::-1, :], 0, 255).astype(np.uint8)
    buffer = BytesIO()
    Image.fromarray(pixels).save(buffer, format="PNG")
    return buffer.getvalue()
