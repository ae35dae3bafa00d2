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
