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
from io import BytesIO
from pathlib import Path

import numpy as np

from planners.errors import quoted, shown_path
from planners.maps.atomic import write_atomically
from planners.maps.course_text import (
    SCAN_BYTES,
    UTF8_BOM,
    ValueCount,
    encode_course,
    parse_course,
)
from planners.maps.limits import MAX_CELLS, MapError, check_size  # noqa: F401  # re-exported

GZIP_MAGIC = b"\x1f\x8b"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
FORMATS = ("course", "movingai", "png")
#: The most bytes read from a file, or decompressed from a .gz (course text needs about 2
#: bytes per cell; map7 is 50 MB).
MAX_BYTES = 256 * 1024 * 1024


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
    raise MapError(f"{shown_path(path)}: unknown map format {quoted(last)} "
                   "(use .txt[.gz], .map or .png)")


def read_map(path: str | os.PathLike[str]) -> np.ndarray:
    """Read any supported map file into a boolean obstacle array indexed [x, y]."""
    path = Path(path)
    kind = format_of(path)
    data = read_limited(path, MAX_BYTES, MapError)
    name = shown_path(path)
    if kind == "png":
        return parse_png(data, name)
    if kind == "movingai":
        return parse_movingai(_gunzip(data, name).removeprefix(UTF8_BOM).decode("latin-1"), name)
    if data.startswith(GZIP_MAGIC):
        return parse_course(_gunzip(data, name, ValueCount(name)), name, counted=True)
    return parse_course(data, name)


def read_limited(path: Path, limit: int, error: type[Exception]) -> bytes:
    """A regular file's bytes, at most ``limit`` of them, else ``error`` with one line.

    The file is opened without blocking and checked with fstat, so a FIFO, a device such as
    /dev/zero or a folder is refused instead of hanging or filling memory.
    """
    name = shown_path(path)
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
    except FileNotFoundError:
        raise error(f"{name}: no such file") from None
    except IsADirectoryError:
        raise error(f"{name}: is a directory, not a file") from None
    except OSError as failure:
        raise error(f"{name}: cannot read: {failure.strerror}") from None
    try:
        status = os.fstat(fd)
        if stat.S_ISDIR(status.st_mode):
            raise error(f"{name}: is a directory, not a file")
        if not stat.S_ISREG(status.st_mode):
            raise error(f"{name}: not a regular file (a device, pipe or socket)")
        if status.st_size > limit:
            raise error(f"{name}: {status.st_size} bytes is more than the {_mb(limit)} limit")
        with os.fdopen(fd, "rb", closefd=False) as handle:
            data = handle.read(limit + 1)
    except OSError as failure:
        raise error(f"{name}: cannot read: {failure.strerror}") from None
    finally:
        os.close(fd)
    if len(data) > limit:
        raise error(f"{name}: more than the {_mb(limit)} limit")
    return data


def _mb(size: int) -> str:
    return f"{size // (1024 * 1024)} MB"


def write_map(blocked: np.ndarray, path: str | os.PathLike[str], force: bool = False) -> None:
    """Write ``blocked`` in the format the file name asks for (``.gz`` compresses); a
    read-only file is replaced only with ``force``."""
    path = Path(path)
    kind = format_of(path)
    if kind == "png":
        data = encode_png(blocked)
    else:
        text = encode_movingai(blocked) if kind == "movingai" else encode_course(blocked)
        data = gzip.compress(text, compresslevel=6, mtime=0) if path.suffix == ".gz" else text
    write_atomically(path, data, force)


def _gunzip(data: bytes, path: str, count: ValueCount | None = None) -> bytes:
    """Decompress gzip data (detected by content), at most MAX_BYTES of it: a small .gz can
    expand to gigabytes. With ``count``, its values are counted as they come."""
    if not data.startswith(GZIP_MAGIC):
        return data
    parts: list[bytes] = []
    size = 0
    try:
        with gzip.GzipFile(fileobj=BytesIO(data)) as stream:
            while size <= MAX_BYTES and (part := stream.read(SCAN_BYTES)):
                parts.append(part)
                size += len(part)
                if count is not None:
                    count.add(part)
    except (OSError, EOFError, zlib.error):
        raise MapError(f"{path}: damaged gzip data") from None
    if size > MAX_BYTES:
        raise MapError(f"{path}: expands to more than the {_mb(MAX_BYTES)} limit")
    return b"".join(parts)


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
            raise MapError(f"{source}:{number}: expected 'key value' in the header, "
                           f"got {quoted(line)}")
        header[words[0].lower()] = words[1]
    else:
        raise MapError(f"{source}: no 'map' line: not a Moving AI map")
    if header.get("type", "octile") != "octile":
        raise MapError(f"{source}: map type {quoted(header['type'])} is not 'octile'")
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
            raise MapError(f"{source}:{line_number}: unknown terrain {quoted(sorted(unknown)[0])}")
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

    from PIL import Image

    pixels = np.where(blocked.T[::-1, :], 0, 255).astype(np.uint8)
    buffer = BytesIO()
    Image.fromarray(pixels).save(buffer, format="PNG")
    return buffer.getvalue()
