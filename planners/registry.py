"""Planners by name: the built-ins, plug-ins from the ``intercept.planners`` entry-point group,
and classes or course-style functions loaded from ``path/to/file.py:NAME`` (``file.py:`` with
no name: the one planner the file defines; see planners.plugin_files).

Parameters are the planner's keyword arguments; values given as text (from the command line or a
UI input) are converted with the type of the argument's default.
"""

from __future__ import annotations

import importlib
import inspect
import math
from dataclasses import dataclass
from importlib.metadata import entry_points
from pathlib import Path
from typing import Any

from planners.code_spec import code_file
from planners.plugin_files import PlannerError, find_entry, import_file, planner_from_object
from planners.protocol import Planner

ENTRY_POINT_GROUP = "intercept.planners"


# The built-in planners: name -> "module:Class". Classes are imported when first asked for,
# so listing names costs nothing and the planners do not import the registry.
BUILTIN: dict[str, str] = {
    "astar": "planners.astar:AStar",
    "chase": "planners.chase:Chase",
    "desized": "planners.desized:Desized",
    "dijkstra": "planners.astar:Dijkstra",
    "greedy": "planners.greedy:Greedy",
    "interceptor": "planners.interceptor:Interceptor",
    "limited-astar": "planners.astar:LimitedAStar",
    "lrta": "planners.learning:LSSLRTAStar",
    "oracle": "planners.oracle:Oracle",
    "rtaa": "planners.learning:RTAAStar",
}


def _plugins() -> dict[str, Any]:
    return {ep.name: ep for ep in entry_points(group=ENTRY_POINT_GROUP)}


def planner_names() -> list[str]:
    """Every name :func:`planner_class` accepts (file paths aside): built-ins, then plug-ins,
    each alphabetically."""
    return sorted(BUILTIN) + sorted(set(_plugins()) - set(BUILTIN))


def is_builtin(spec: str) -> bool:
    """Whether ``spec`` names one of this project's own planners (trusted, run in-process)."""
    return spec in BUILTIN


def check_spec(spec: str) -> None:
    """Raise PlannerError unless ``spec`` is a known name or an existing file, without
    importing anything: for checking a list of planners before starting a long run."""
    if spec in BUILTIN or spec in _plugins():
        return
    code = code_file(spec)
    if code is None:
        planner_class(spec)  # raises the "unknown planner" message
    elif not code.is_file():
        raise _not_a_file(code)


def planner_class(spec: str) -> type[Planner]:
    """Resolve a registry name, an entry-point name or ``path/to/file.py:ClassName``.

    A file is imported once per process (and again only when it changes), so asking for the
    same planner several times does not run the student's module several times.
    """
    if spec in BUILTIN:
        module_name, _, class_name = BUILTIN[spec].partition(":")
        return getattr(importlib.import_module(module_name), class_name)
    plugins = _plugins()
    if spec in plugins:
        return _checked(plugins[spec].load(), spec)
    if ".py:" in spec:
        return _load_from_file(spec)
    raise PlannerError(
        f"unknown planner {spec!r}; choose one of {', '.join(planner_names())} "
        "or give path/to/file.py:ClassName"
    )


# (resolved path, class name, mtime_ns, size) -> the class loaded from it
_FILE_CLASSES: dict[tuple[str, str, int, int], type[Planner]] = {}


def _load_from_file(spec: str) -> type[Planner]:
    path_text, _, class_name = spec.rpartition(":")
    path = Path(path_text)
    if not path.is_file():
        raise _not_a_file(path)
    status = path.stat()
    key = (str(path.resolve()), class_name, status.st_mtime_ns, status.st_size)
    if key not in _FILE_CLASSES:
        _FILE_CLASSES[key] = _import_class(path, class_name, spec)
    return _FILE_CLASSES[key]


def _not_a_file(path: Path) -> PlannerError:
    what = "is a folder, not a file" if path.is_dir() else "does not exist"
    return PlannerError(f"planner file {path} {what}")


def _import_class(path: Path, name: str, spec: str) -> type[Planner]:
    return _checked(find_entry(import_file(path), name, path), spec)


def _checked(obj: Any, spec: str) -> type[Planner]:
    return planner_from_object(obj, spec, _course_planner)


def _course_planner(kind: str, obj: Any, spec: str) -> type[Planner]:
    """Wrap a course-style function (``kind`` "function") or class ("method")."""
    from planners.from_course import course_function_planner, course_method_planner

    if kind == "method":
        return course_method_planner(obj, "robotplanner", spec)
    return course_function_planner(obj, spec)


@dataclass(frozen=True)
class Parameter:
    """One tunable setting of a planner, as the UIs and the CLI show it."""

    name: str
    default: Any
    kind: type


#: Parameter values that cross to and from a planner's worker process as they are.
PLAIN = (int, float, str, bool, type(None))


@dataclass(frozen=True)
class PlannerInfo:
    """What the command line and the UIs show of a planner: its name, summary, docstring and
    parameters. Read from the class in-process, or for a plug-in by its worker process
    (game.engine.guard.planner_info), so that showing it runs none of its code here."""

    name: str
    summary: str
    doc: str
    parameters: tuple[Parameter, ...]


def class_info(cls: type[Planner]) -> PlannerInfo:
    """A planner class's info (its plain-valued parameters only: they must cross a pipe)."""
    plain = tuple(p for p in planner_parameters(cls) if type(p.default) in PLAIN)
    return PlannerInfo(str(cls.name), str(cls.summary), inspect.getdoc(cls) or "", plain)


def planner_parameters(cls: type[Planner] | PlannerInfo) -> list[Parameter]:
    """The planner's keyword arguments with their defaults."""
    if isinstance(cls, PlannerInfo):
        return list(cls.parameters)
    params = []
    for p in inspect.signature(cls.__init__).parameters.values():
        if p.name == "self" or p.default is inspect.Parameter.empty:
            continue
        params.append(Parameter(p.name, p.default, type(p.default)))
    return params


def convert_parameter(cls: type[Planner] | PlannerInfo, name: str, value: Any) -> Any:
    """Convert ``value`` (often text) to the type of the parameter's default."""
    known = {p.name: p for p in planner_parameters(cls)}
    if name not in known:
        choices = ", ".join(known) or "none"
        raise PlannerError(f"planner {cls.name!r} has no parameter {name!r} (it takes: {choices})")
    kind, default = known[name].kind, known[name].default
    number = _float_or(value) if kind is float and isinstance(value, int | float | str) else 0.0
    if math.isnan(number):
        raise PlannerError(f"parameter {name!r} of {cls.name!r} must be a number, got NaN")
    if math.isinf(number) and math.isfinite(default):  # only a budget may be unlimited
        raise PlannerError(
            f"parameter {name!r} of {cls.name!r} must be a finite number, got {value!r}")
    if isinstance(value, kind) and not (kind is int and isinstance(value, bool)):
        return value
    text = str(value).strip()
    try:
        if kind is bool:
            if text.lower() in ("1", "true", "yes", "on"):
                return True
            if text.lower() in ("0", "false", "no", "off"):
                return False
            raise ValueError(text)
        if kind is int:
            return int(text)
        return kind(text)
    except ValueError:
        raise PlannerError(
            f"parameter {name!r} of {cls.name!r} must be {kind.__name__}, got {value!r}"
        ) from None


def _float_or(value: int | float | str) -> float:
    try:
        return float(value)
    except ValueError:
        return 0.0  # not a number at all: the conversion below says so


def create_planner(spec: str, **params: Any) -> Planner:
    """Build a planner from its name and parameters (text values are converted)."""
    cls = planner_class(spec)
    converted = {name: convert_parameter(cls, name, value) for name, value in params.items()}
    try:
        return cls(**converted)
    except ValueError as error:
        raise PlannerError(f"planner {spec!r}: {error}") from error
    except Exception as error:  # plug-in code: any fault in its constructor is reported
        raise PlannerError(f"planner {spec!r} could not be built: "
                           f"{type(error).__name__}: {error}") from error


def warm_up(spec: str, **params: Any) -> None:
    """Plan once with a throwaway planner on a tiny grid and load the compiled kernels, so that
    one-off costs (imports, numba) are not timed as the first move of a measured episode nor
    counted in its memory; once loaded, the kernels run compiled on small maps too
    (planners.kernel_choice). A planner that fails here is left for the episode itself to
    report."""
    from planners.kernel_warm_up import warm_up as load_kernels
    from planners.maps.grid import Grid

    planner = create_planner(spec, **params)
    load_kernels()
    try:
        planner.reset(Grid.empty(3, 3), (0, 0), (2, 2))
        planner.next_move((0, 0), (2, 2))
    except Exception:  # plug-in code: the measured episode will end with its reason
        return
