"""The course's text map format: whitespace-separated 0/1 rows, line number = x, column = y.

Read in two ways that must agree (tests/test_fuzz.py checks it): a fast numpy path for files of
single-digit 0 and 1, and a careful one for any numeric spelling, which names the first bad
line. Both start only once the file's values fit the one cell limit
(planners.maps.limits), counted a slice at a time, so an oversized map is refused before it
costs its memory.
"""

from __future__ import annotations

from io import BytesIO

import numpy as np

from planners.errors import quoted
from planners.maps.limits import MAX_CELLS, MapError, check_size

UTF8_BOM = b"\xef\xbb\xbf"  # as Notepad starts a UTF-8 file
SCAN_BYTES = 1 << 24  # values are counted this many bytes at a time


def parse_course(data: bytes, source: str = "<map>", counted: bool = False) -> np.ndarray:
    """Parse whitespace-separated 0/1 rows; line number = x, column = y.

    The fast path reads single-digit 0/1 cells with numpy (the 50 MB map7 in well under a
    second); anything else (``0.0``, ``1e0``, stray values) goes through the careful path, which
    accepts numeric spellings of 0 and 1 and names the first bad line. Both start only once
    the values of the file fit the cell limit (a leading UTF-8 BOM is skipped); ``counted``:
    they were counted as the file was decompressed.
    """
    data = data.removeprefix(UTF8_BOM)
    if not counted:
        _check_course_size(data, source)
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


def _check_course_size(data: bytes, source: str) -> None:
    """Refuse, before anything is parsed, a file whose values are more than the cell limit."""
    count = ValueCount(source)
    for start in range(0, len(data), SCAN_BYTES):
        count.add(data[start:start + SCAN_BYTES], early=False)
    count.check(at_least=False)


class ValueCount:
    """Counts the values of course text as its bytes arrive (a slice at a time, so counting
    costs little memory) and refuses it once they pass the cell limit: the first row gives
    the width, the number of values the rows (a rectangular map has width x rows values; any
    other is refused later for its ragged row). A .gz is refused this way before the rest of
    it is decompressed."""

    def __init__(self, source: str) -> None:
        self.source, self.values, self.previous = source, 0, False  # previous: inside a value
        self.start = b""  # the text up to its first row

    def add(self, chunk: bytes, early: bool = True) -> None:
        """Count ``chunk``; with ``early``, refuse as soon as the count passes the limit."""
        if not chunk:
            return
        if len(self.start) < SCAN_BYTES:
            self.start += chunk[:SCAN_BYTES]
        inside = np.frombuffer(chunk, dtype=np.uint8)
        inside = (inside > 32) & (inside != 44)  # not a comma, blank or control byte
        self.values += int(inside[0] and not self.previous)
        self.values += int(np.count_nonzero(inside[1:] & ~inside[:-1]))
        self.previous = bool(inside[-1])
        if early:
            self.check(at_least=True)

    def check(self, at_least: bool) -> None:
        """Refuse the text if its values so far are more than the cell limit."""
        if self.values > MAX_CELLS:
            first = next((line for line in BytesIO(self.start)
                          if line.replace(b",", b" ").split()), b"0")
            width = len(first.replace(b",", b" ").split())
            check_size(-(-self.values // width), width, self.source, at_least)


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
    """Row by row into small arrays (not lists of Python values, which cost 30 times the
    memory); a row that does not read names its line and its first bad value."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise MapError(f"{source}: not a text map (undecodable bytes)") from None
    rows: list[np.ndarray] = []
    first_line = 0
    for number, line in enumerate(text.splitlines(), start=1):
        tokens = line.replace(",", " ").split()
        if not tokens:
            continue
        if rows and len(tokens) != rows[0].size:
            raise MapError(
                f"{source}:{number}: row has {len(tokens)} values, expected {rows[0].size} "
                f"like line {first_line}"
            )
        if not rows:
            first_line = number
        rows.append(_course_row(tokens, f"{source}:{number}"))
    if not rows:
        raise MapError(f"{source}: empty file")
    check_size(len(rows), rows[0].size, source)
    return np.stack(rows)


def _course_row(tokens: list[str], where: str) -> np.ndarray:
    try:
        values = np.fromiter(map(float, tokens), dtype=np.float64, count=len(tokens))
    except ValueError:
        bad = next(token for token in tokens if not _is_number(token))
        raise MapError(f"{where}: {quoted(bad)} is not a number") from None
    wrong = (values != 0.0) & (values != 1.0)
    if wrong.any():
        raise MapError(f"{where}: value {quoted(tokens[int(np.argmax(wrong))])} is not 0 or 1")
    return values == 1.0


def _is_number(token: str) -> bool:
    try:
        float(token)
    except ValueError:
        return False
    return True


def encode_course(blocked: np.ndarray) -> bytes:
    """One line per x, cells separated by single spaces."""
    width, height = blocked.shape
    out = np.full((width, 2 * height), ord(" "), dtype=np.uint8)
    out[:, 0::2] = np.where(blocked, ord("1"), ord("0"))
    out[:, -1] = ord("\n")
    return out.tobytes()
