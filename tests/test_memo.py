"""The value-keyed cache: equal values share an entry, changed values do not, bounds hold."""

import threading

import numpy as np
import pytest

import randvib as rv
from randvib._memo import ValueCache, value_key


@pytest.mark.parametrize(("a", "b", "equal"), [
    (1.0, np.float64(1.0), True),
    (np.arange(3.0), np.arange(3.0), True),
    (np.arange(3.0), np.arange(3.0) + 1e-15, False),
    (np.arange(3.0), np.arange(3), False),          # dtype is part of the value
    ({"a": 1, "b": 2}, {"b": 2, "a": 1}, True),
    ([1.0, 2.0], (1.0, 2.0), False),
    (rv.road.ISO8608("C"), rv.road.ISO8608("C"), True),
    (rv.road.ISO8608("C"), rv.road.ISO8608("D"), False),
    (rv.road.Uncorrelated(), rv.road.Uncorrelated(same_track=0.01), False),
])
def test_keys_compare_values(a, b, equal):
    assert (value_key(a) == value_key(b)) is equal


def test_functions_are_keyed_by_identity():
    def f():
        return 1

    def g():
        return 1

    assert value_key(f) == value_key(f) and value_key(f) != value_key(g)


def test_too_deep_nesting_is_refused():
    deep: list = []
    for _ in range(25):
        deep = [deep]
    with pytest.raises(ValueError, match="value_key: the object nests more than 20 levels"):
        value_key(deep)


def test_lru_eviction_by_count_and_bytes():
    cache = ValueCache(max_entries=2, max_bytes=1e6)
    for k in range(3):
        cache.get(("k", k), lambda k=k: np.full(10, float(k)))
    assert len(cache) == 2 and cache.misses == 3
    cache.get(("k", 0), lambda: np.zeros(10))           # evicted: recomputed
    assert cache.misses == 4
    big = ValueCache(max_entries=10, max_bytes=1000)
    out = big.get("x", lambda: np.zeros(1000))          # 8000 bytes: computed, not kept
    assert out.size == 1000 and len(big) == 0
    for k in range(3):
        big.get(k, lambda: np.zeros(50))                 # 400 bytes each: two fit
    assert len(big) == 2 and big.nbytes == 800


def test_threads_share_one_entry():
    cache = ValueCache()
    out = []
    threads = [threading.Thread(target=lambda: out.append(cache.get("a", lambda: [1.0])))
               for _ in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert out == [[1.0]] * 8 and len(cache) == 1 and cache.hits + cache.misses == 8
    cache.clear()
    assert len(cache) == 0
