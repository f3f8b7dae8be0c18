"""Pareto fronts against a brute-force non-dominance check on random design sets."""

import numpy as np
import pytest

from randvib.pareto import pareto_mask


def brute_force(v):
    """Design i is on the front iff no j has v_j <= v_i everywhere and < somewhere."""
    n = len(v)
    out = np.ones(n, dtype=bool)
    for i in range(n):
        if np.isnan(v[i]).any():
            out[i] = False
            continue
        for j in range(n):
            if j != i and not np.isnan(v[j]).any() and np.all(v[j] <= v[i]) \
                    and np.any(v[j] < v[i]):
                out[i] = False
                break
    return out


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("k", [2, 3, 4])
def test_front_equals_brute_force(seed, k):
    rng = np.random.default_rng(seed)
    v = rng.random((300, k))
    v[rng.random(300) < 0.1] = v[0]                      # exact duplicates
    v[:, 0] = np.round(v[:, 0], 1)                       # ties in one objective
    v[rng.integers(0, 300, 5), rng.integers(0, k, 5)] = np.nan
    np.testing.assert_array_equal(pareto_mask(v), brute_force(v))


def test_anticorrelated_objectives_are_all_on_the_front():
    x = np.linspace(0.0, 1.0, 50)
    assert pareto_mask(np.column_stack([x, 1 - x])).all()
    assert pareto_mask(np.column_stack([x, x])).tolist() == [True] + [False] * 49


def test_infinite_values_are_dominated_not_dropped():
    v = np.array([[1.0, np.inf], [2.0, 1.0], [np.inf, 0.5]])
    assert pareto_mask(v).tolist() == [True, True, True]
    assert pareto_mask(np.array([[1.0, np.inf], [1.0, 1.0]])).tolist() == [False, True]


def test_bad_shape():
    with pytest.raises(ValueError, match="values: expected a \\(designs, objectives\\) array"):
        pareto_mask([1.0, 2.0])
