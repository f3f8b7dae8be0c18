"""Input checks (randvib._validate): a NaN or infinite value anywhere, in any memory layout, is
an error naming the parameter and the first bad position; huge finite values are finite."""

import numpy as np
import pytest

from randvib._validate import check_finite_array

LARGE = (20_000, 7)          # the size of a time-domain load


@pytest.mark.parametrize("shape", [LARGE, (50,)])
@pytest.mark.parametrize("position", ["first", "middle", "last"])
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_a_bad_value_anywhere_is_named(shape, position, bad):
    arr = np.random.default_rng(1).normal(size=shape)
    flat = {"first": 0, "middle": arr.size // 2 + 3, "last": arr.size - 1}[position]
    arr.reshape(-1)[flat] = bad
    with pytest.raises(ValueError, match=rf"load: contains NaN or infinite values "
                                         rf"\(first at flat index {flat}\)"):
        check_finite_array("load", arr)


@pytest.mark.parametrize("layout", ["C", "transposed", "strided"])
def test_large_finite_arrays_pass_in_any_layout(layout):
    arr = np.random.default_rng(2).normal(size=(2 * LARGE[0], LARGE[1]))
    arr = {"C": arr, "transposed": arr.T, "strided": arr[::2]}[layout]
    out = check_finite_array("load", arr)
    assert out is arr or np.shares_memory(out, arr)


def test_values_whose_squares_overflow_are_still_finite():
    """1e200 is finite (its square is not): no error and no RuntimeWarning (pytest makes one
    an error)."""
    arr = np.full(LARGE, 1e200)
    assert check_finite_array("load", arr) is arr


@pytest.mark.parametrize("layout", ["transposed", "strided"])
def test_non_contiguous_arrays_are_checked_too(layout):
    arr = np.ones((2 * LARGE[0], LARGE[1]))
    arr[-2, 3] = np.nan
    view = {"transposed": arr.T, "strided": arr[::2]}[layout]
    with pytest.raises(ValueError, match="load: contains NaN or infinite values"):
        check_finite_array("load", view)
