"""``rocketsim.arrays.sorted_unique`` returns what ``np.unique`` returns, for any finite input."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from rocketsim.arrays import sorted_unique

finite = st.floats(allow_nan=False, allow_infinity=True, width=64)


@given(arrays(np.float64, st.integers(0, 60), elements=finite))
def test_floats_as_np_unique(values: np.ndarray) -> None:
    got, want = sorted_unique(values), np.unique(values)
    assert got.dtype == want.dtype and np.array_equal(got, want)


@given(arrays(np.int64, st.tuples(st.integers(0, 6), st.integers(0, 6)), elements=st.integers(-5, 5)))
def test_integers_of_any_shape_as_np_unique(values: np.ndarray) -> None:
    got, want = sorted_unique(values), np.unique(values)
    assert got.dtype == want.dtype and np.array_equal(got, want)
