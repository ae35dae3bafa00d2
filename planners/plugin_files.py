"""A planner file as the course would run it: its folder first on the import path (sibling
modules import as under ``python main.py`` in that folder), the entry chosen by name or found,
and anything that is not a planner refused with what was found and what is expected.

Everything here runs a student's code, so it is called in a planner's worker process.
"""

from __future__ import annotations

import contextlib
import importlib.util
import inspect
import sys
from collections.abc import Callable
from pathlib import Path
from types import ModuleType
from typing import Any

from planners.errors import InterceptError
from planners.protocol import Planner

COURSE_SIGNATURE = "robotplanner(envmap, robotpos, targetpos)"
EXPECTED = f"a function {COURSE_SIGNATURE}, a class whose robotplanner method takes those " \
           "three and that is built without arguments, or a Planner subclass"


class PlannerError(InterceptError):
    """A planner name, file or parameter that cannot be used; the message says why."""


def import_file(path: Path) -> ModuleType:
    """Run the file as a module, with its folder on ``sys.path`` for good (its functions may
    import siblings when first called). Its prints go to stderr."""
    folder = str(path.resolve().parent)
    if folder not in sys.path:
        sys.path.insert(0, folder)
    name = f"intercept_plugin_{path.stem}"
    module_spec = importlib.util.spec_from_file_location(name, path)
    if module_spec is None or module_spec.loader is None:
        raise PlannerError(f"cannot import planner file {path}")
    module = importlib.util.module_from_spec(module_spec)
    sys.modules[name] = module  # dataclasses and pickling look their module up there
    try:
        with contextlib.redirect_stdout(sys.stderr):
            module_spec.loader.exec_module(module)
    except ModuleNotFoundError as error:
        raise PlannerError(f"{path}: {missing_module(error)}") from error
    except (Exception, SystemExit) as error:  # the user's file: report, never crash or exit
        raise PlannerError(f"{path}: {type(error).__name__}: {error}") from error
    return module


def missing_module(error: ModuleNotFoundError) -> str:
    """Words for an import of a module that is not installed: the submission's dependency."""
    return (f"the submission imports {error.name!r}, which is not installed here: a dependency "
            "of the submission, not of Intercept")


def find_entry(module: ModuleType, name: str, path: Path) -> Any:
    """The object ``name`` of the module, or with no name the one planner it defines
    (``robotplanner``, else its one Planner class, its one ``robotplanner...`` function, its
    one class with a ``robotplanner`` method)."""
    if name:
        if not hasattr(module, name):
            raise PlannerError(f"{path} has no {name!r}; {_defines(module)}; expected {EXPECTED}")
        return getattr(module, name)
    if callable(getattr(module, "robotplanner", None)):
        return module.robotplanner
    own = [obj for obj in vars(module).values()
           if getattr(obj, "__module__", "") == module.__name__]
    for kind in (_planner_class, _course_named_function, _course_class):
        found = [obj for obj in own if kind(obj)]
        if len(found) == 1:
            return found[0]
    raise PlannerError(f"{path}: no planner found ({_defines(module)}); expected {EXPECTED}, "
                       "or name one with path.py:NAME")


def _planner_class(obj: object) -> bool:
    return inspect.isclass(obj) and issubclass(obj, Planner) and not inspect.isabstract(obj)


def _course_named_function(obj: object) -> bool:
    return inspect.isfunction(obj) and obj.__name__.startswith("robotplanner")


def _course_class(obj: object) -> bool:
    return inspect.isclass(obj) and callable(getattr(obj, "robotplanner", None))


def _defines(module: ModuleType) -> str:
    own = {key: obj for key, obj in vars(module).items()
           if not key.startswith("_") and getattr(obj, "__module__", "") == module.__name__}
    functions = sorted(key for key, obj in own.items() if inspect.isfunction(obj))
    classes = sorted(key for key, obj in own.items() if inspect.isclass(obj))
    if not functions and not classes:
        return "it defines no function or class"
    parts = [f"functions {', '.join(functions)}" if functions else "",
             f"classes {', '.join(classes)}" if classes else ""]
    return "it defines " + " and ".join(part for part in parts if part)


def planner_from_object(obj: Any, spec: str,
                        course: Callable[..., type[Planner]]) -> type[Planner]:
    """A Planner class for ``obj``: itself, or a course-style function or class wrapped by
    ``course(kind, obj, spec)``; refused (PlannerError) with what it is and what is expected,
    before any episode runs."""
    if inspect.isclass(obj) and issubclass(obj, Planner):
        if inspect.isabstract(obj):
            missing = ", ".join(sorted(obj.__abstractmethods__))
            raise PlannerError(f"{spec!r} is abstract: it does not implement {missing}")
        return obj
    if inspect.isclass(obj):
        return course("method", _course_class_checked(obj, spec), spec)
    if callable(obj):
        _takes_course_arguments(obj, f"{spec!r}", drop_self=False)
        return course("function", obj, spec)
    raise PlannerError(f"{spec!r} is a {type(obj).__name__}, not a planner; expected {EXPECTED}")


def _course_class_checked(cls: type, spec: str) -> type:
    method = getattr(cls, "robotplanner", None)
    if not callable(method):
        methods = sorted(k for k, v in vars(cls).items() if callable(v) and not k.startswith("_"))
        raise PlannerError(f"{spec!r} is a class with no robotplanner method (it has: "
                           f"{', '.join(methods) or 'none'}); expected {EXPECTED}")
    try:
        inspect.signature(cls).bind()
    except TypeError:
        raise PlannerError(
            f"{spec!r} is a class whose robotplanner method plans, but building it needs "
            f"{cls.__name__}{_signature(cls)}; expected {EXPECTED} (write a function "
            f"{COURSE_SIGNATURE} that builds it)") from None
    except ValueError:
        pass  # no signature to read: let the episode try
    _takes_course_arguments(method, f"{spec!r}.robotplanner", drop_self=True)
    return cls


def _takes_course_arguments(function: Callable[..., Any], what: str, drop_self: bool) -> None:
    try:
        signature = inspect.signature(function)
    except (TypeError, ValueError):
        return  # a builtin or an odd callable: the first move will tell
    arguments = (None, 0, 0, 0) if drop_self else (0, 0, 0)
    try:
        signature.bind(*arguments)
    except TypeError:
        raise PlannerError(f"{what} is {getattr(function, '__name__', 'it')}{signature}; the "
                           f"course calls {COURSE_SIGNATURE} with three arguments") from None


def _signature(obj: Any) -> str:
    try:
        return str(inspect.signature(obj))
    except (TypeError, ValueError):
        return "(...)"
