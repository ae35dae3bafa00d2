import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from game.engine.cell_sets import CellSet

cells = st.tuples(st.integers(0, 20), st.integers(0, 20))
operations = st.lists(st.tuples(st.sampled_from(["add", "discard", "clear", "read"]), cells),
                      max_size=200)


@given(operations)
def test_a_cell_set_is_a_set_and_its_array_holds_exactly_its_cells(ops) -> None:
    model: set[tuple[int, int]] = set()
    drawn = CellSet()
    for op, cell in ops:
        if op == "add":
            model.add(cell)
            drawn.add(cell)
        elif op == "discard":
            model.discard(cell)
            drawn.discard(cell)
        elif op == "clear":
            model.clear()
            drawn.clear()
        else:
            np.asarray(drawn)
        assert drawn == model and len(drawn) == len(model)
    array = np.asarray(drawn)
    assert array.shape == (len(model), 2)
    assert {tuple(int(v) for v in row) for row in array} == model
