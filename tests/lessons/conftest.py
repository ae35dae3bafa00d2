"""Every lesson test starts with the numba kernels compiled (see tests/conftest.py)."""

import pytest


@pytest.fixture(autouse=True)
def _compiled(compiled_kernels: None) -> None:
    return compiled_kernels
