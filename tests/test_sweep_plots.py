"""Plots of trade studies: carpets over more than two parameters, Pareto fronts."""

import matplotlib
import numpy as np
import pytest

import randvib as rv
from randvib.sweep_plots import plot_pareto, plot_sweep
from randvib.sweep_result import SweepResult

matplotlib.use("Agg")

ROAD = rv.road.ISO8608("C", n_min=0.011, n_max=2.83)
GRID = {"csf": [800.0, 1290.0, 2000.0], "csr": [1000.0, 1620.0, 2500.0],
        "ksf": [15e3, 19960.0, 30e3]}


@pytest.fixture(scope="module")
def study():
    return rv.sweep("passenger_car", GRID, ROAD, 22.0,
                    indices=["weighted_accel_rms", "max.dlc", "static_sag.FL"], progress=False)


@pytest.mark.parametrize(("reduce", "pick"), [("min", np.min), ("max", np.max),
                                              ("mean", np.mean)])
def test_line_reduces_the_other_parameters(reduce, pick):
    """J = a + 10 b + 100 c on a 2 x 3 x 4 grid: the line over a is pick over (b, c)."""
    import matplotlib.pyplot as plt

    a, b, c = np.meshgrid([1.0, 2.0], [1.0, 2.0, 3.0], [1.0, 2.0, 3.0, 4.0], indexing="ij")
    J = a + 10 * b + 100 * c
    res = SweepResult(["a", "b", "c"], ["J"], {"J": J.ravel()},
                      {"a": [1, 2], "b": [1, 2, 3], "c": [1, 2, 3, 4]})
    fig, ax = plt.subplots()
    line = plot_sweep(res, "J", ax=ax, x="a", reduce=reduce)
    np.testing.assert_allclose(line.get_ydata(), pick(J, axis=(1, 2)), rtol=1e-15)
    assert ax.get_title() == f"J ({reduce} over b, c)"
    plt.close(fig)


def test_plots_of_three_parameters_and_pareto(study):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    art = study.plot("weighted_accel_rms", ax=ax, x="csf", y="ksf")
    assert "min over csr" in ax.get_title()
    assert art.levels.size > 2
    drawn = plot_pareto(study, "weighted_accel_rms", "max.dlc", where="static_sag.FL <= 0.2",
                        ax=ax)
    xy = drawn["front"].get_xydata()
    front = study.pareto("weighted_accel_rms", "max.dlc", where="static_sag.FL <= 0.2")
    assert len(xy) == len(front)
    plt.close(fig)
    with pytest.raises(ValueError, match="reduce: must be one of"):
        study.plot("max.dlc", reduce="median")


def test_plot_refuses_design_lists_and_unknown_axes(study):
    with pytest.raises(ValueError, match="plot: needs a grid study"):
        plot_sweep(study.where("max.dlc <= 1"), "max.dlc")
    with pytest.raises(ValueError, match="plot: 'zz' is not a parameter"):
        plot_sweep(study, "max.dlc", x="zz")
