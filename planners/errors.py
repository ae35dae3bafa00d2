"""The one base class of the errors this project raises on purpose.

Each says in one line what the user gave that cannot be used (a map, a scenario, a planner
name, an option). The command line catches this class (and OSError) and prints the line;
anything else is a bug and keeps its traceback.
"""


class InterceptError(ValueError):
    """A problem with what the user gave; the message is one line that names it.

    It is a ValueError too, so code that validates values can keep catching ValueError.
    """
