"""docs/features.md names the tests behind every feature: each name must be a real test, so the
table cannot claim a test that was renamed or never written."""

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FEATURES = ROOT / "docs" / "features.md"
PREFIXES = {"d/": "tests/desktop/", "t/": "tests/tui/"}
#: A test file, then tests of it: "d/test_x.py::test_a, ::test_b" (the ``::`` ones after a
#: file belong to it).
REFERENCE = re.compile(r"((?:tests/|d/|t/)[\w/]*\.py)|::(test_\w+)")


def named_tests() -> list[tuple[str, str | None]]:
    """(file, test or None for a whole file) for every reference in the table's test column."""
    found: list[tuple[str, str | None]] = []
    for line in FEATURES.read_text(encoding="utf-8").splitlines():
        if not line.startswith("|"):
            continue
        tests_cell = line.strip().strip("|").split("|")[-1]
        current: str | None = None
        for file, test in REFERENCE.findall(tests_cell):
            if file:
                for short, long in PREFIXES.items():
                    if file.startswith(short):
                        file = long + file[len(short):]
                current = file
                found.append((file, None))
            elif current is not None:
                found.append((current, test))
    return found


def defined_tests(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    return {node.name for node in ast.walk(tree)
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))
            and node.name.startswith("test_")}


def test_every_test_the_features_table_names_exists():
    references = named_tests()
    assert len(references) > 100  # the table was read, not skipped
    missing = []
    for file, test in references:
        path = ROOT / file
        if not path.is_file():
            missing.append(file)
        elif test is not None and test not in defined_tests(path):
            missing.append(f"{file}::{test}")
    assert missing == []
