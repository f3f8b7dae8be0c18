"""BLAS threads of the hot paths (randvib._threads): limited inside, restored outside, the
user's choice respected; checked with threadpoolctl's own report of the BLAS libraries."""

import numpy as np
import pytest
from threadpoolctl import threadpool_info, threadpool_limits

import randvib as rv
from randvib import _threads


def _blas_threads() -> list[int]:
    return [d["num_threads"] for d in threadpool_info() if d["user_api"] == "blas"]


@pytest.fixture
def two_threads():
    with threadpool_limits(2, user_api="blas"):
        old = rv.set_hot_path_threads(1)
        try:
            yield
        finally:
            rv.set_hot_path_threads(old)


def test_hot_path_limits_and_restores(two_threads):
    outside = _blas_threads()
    with _threads.hot_path():
        assert set(_blas_threads()) == {1}
        with _threads.hot_path():                 # nested: still limited
            assert set(_blas_threads()) == {1}
        assert set(_blas_threads()) == {1}        # the inner exit did not restore
    assert _blas_threads() == outside


def test_user_opt_out_leaves_blas_alone(two_threads):
    outside = _blas_threads()
    rv.set_hot_path_threads(None)
    with _threads.hot_path():
        assert _blas_threads() == outside


def test_analysis_runs_limited(two_threads, monkeypatch):
    """The modal evaluation of an analysis sees one BLAS thread."""
    from randvib.vehicle import realmodal

    seen = []
    orig = realmodal.np.matmul

    def spy(*args, **kwargs):
        seen.append(tuple(_blas_threads()))
        return orig(*args, **kwargs)

    monkeypatch.setattr(realmodal.np, "matmul", spy)
    rv.analyze(rv.vehicles.quarter_car(), rv.road.ISO8608("C", n_min=0.011, n_max=2.83),
               20.0, np.geomspace(0.5, 50.0, 500), check_grid=False)
    assert seen and all(set(s) == {1} for s in seen)


@pytest.mark.parametrize("value, error", [(0, ValueError), (-2, ValueError),
                                          (1.5, TypeError), (True, TypeError)])
def test_bad_thread_counts(value, error):
    with pytest.raises(error, match="threads"):
        rv.set_hot_path_threads(value)


@pytest.mark.parametrize("text, expected", [("1", 1), ("3", 3), ("none", None), ("", None)])
def test_environment_variable(text, expected, monkeypatch):
    monkeypatch.setenv("RANDVIB_HOT_PATH_THREADS", text)
    assert _threads._from_environment() == expected


@pytest.mark.parametrize("text", ["zero", "0", "-1"])
def test_bad_environment_variable(text, monkeypatch):
    monkeypatch.setenv("RANDVIB_HOT_PATH_THREADS", text)
    with pytest.raises(ValueError, match="RANDVIB_HOT_PATH_THREADS"):
        _threads._from_environment()
