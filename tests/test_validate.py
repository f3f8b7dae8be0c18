"""Input checks (randvib._validate): a NaN or infinite value anywhere, in any memory layout, is
an error naming the parameter and the first bad position; huge finite values are finite;
complex values where real ones are wanted are refused; messages show plain numbers."""

import numpy as np
import pytest

from randvib._validate import as_frequency_grid, check_finite_array, check_square_symmetric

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


@pytest.mark.parametrize("f, match", [
    # (numpy dropped the imaginary parts with only a ComplexWarning)
    (np.geomspace(0.1, 100.0, 10) + 0j, r"f: must be real, got complex values"),
    # numbers in messages read as numbers, not numpy reprs ("np.float64(3.0)")
    (np.array([1.0, 3.0, 3.0]), r"f: must be strictly increasing, but f\[1\]=3\.0 and "
                                r"f\[2\]=3\.0$"),
    (np.array([-1.0, 2.0]), r"f: frequencies must be >= 0, got min -1\.0$"),
])
def test_frequency_grid_errors_name_the_value(f, match):
    with pytest.raises((TypeError, ValueError), match=match):
        as_frequency_grid(f)


def test_symmetry_error_reads_plain_numbers():
    with pytest.raises(ValueError, match=r"K\[0,1\]=2\.0 != K\[1,0\]=0\.0$"):
        check_square_symmetric("K", [[1.0, 2.0], [0.0, 1.0]])
