"""The one base class of the errors this project raises on purpose.

Each says in one line what the user gave that cannot be used (a map, a scenario, a planner
name, an option). The command line catches this class (and OSError) and prints the line;
anything else is a bug and keeps its traceback.
"""


class InterceptError(Exception):
    """A problem with what the user gave; the message is one line that names it.

    It is not a ValueError, so ``except InterceptError`` (the user's mistakes, shown as a
    notice) never hides a ValueError from a bug. Where a library's ValueError means bad input
    (``int("x")``), it is turned into an InterceptError where it happens.
    """


QUOTE_LIMIT = 60  # characters of the user's input an error quotes


def quoted(text: str, limit: int = QUOTE_LIMIT) -> str:
    """``text`` as an error quotes it: repr'd (so newlines and escape sequences show as
    escapes, not as a broken line or a recoloured terminal) and cut to ``limit`` characters."""
    if len(text) <= limit:
        return repr(text)
    return f"{text[:limit]!r}... ({len(text)} characters)"


def shown_path(path: object) -> str:
    """A file name as messages print it: as is, or quoted if it holds control characters."""
    text = str(path)
    return text if text.isprintable() else repr(text)


LINE_LIMIT = 1000  # characters of one error line; past them it is cut


def one_line(text: str) -> str:
    """A message as one line: control characters (a newline, an escape sequence) from a file
    name or a file's content shown as escapes, so nothing breaks or recolours the terminal;
    cut to LINE_LIMIT characters where something quoted more than ``quoted`` would."""
    line = "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)
    if len(line) <= LINE_LIMIT:
        return line
    return f"{line[:LINE_LIMIT]}... ({len(line)} characters)"
