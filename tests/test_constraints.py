"""Constraints on indices: parsing of every form, masks, and errors that name the input."""

import numpy as np
import pytest

from randvib.constraints import Constraint, parse_constraints


@pytest.mark.parametrize(("spec", "expected"), [
    ("max.dlc <= 0.3", Constraint("max.dlc", None, 0.3)),
    ("max.dlc < 0.3", Constraint("max.dlc", None, 0.3)),
    ("static_sag.FL >= 5e-2", Constraint("static_sag.FL", 0.05, None)),
    ("0.3 >= max.dlc", Constraint("max.dlc", None, 0.3)),
    ("0.9 <= body_frequency.bounce <= 1.4", Constraint("body_frequency.bounce", 0.9, 1.4)),
    ({"static_sag.FL": (None, 0.12)}, Constraint("static_sag.FL", None, 0.12)),
    ({"static_sag.FL": (0.05, None)}, Constraint("static_sag.FL", 0.05, None)),
    ({"max.dlc": 0.3}, Constraint("max.dlc", None, 0.3)),
    (Constraint("x", 1.0, 2.0), Constraint("x", 1.0, 2.0)),
])
def test_every_form_parses(spec, expected):
    assert parse_constraints(spec) == [expected]


def test_mixed_list_and_none():
    assert parse_constraints(None) == []
    out = parse_constraints(["a <= 1", {"b": (0, 2)}])
    assert [str(c) for c in out] == ["a <= 1", "0 <= b <= 2"]


def test_mask_counts_bounds_as_feasible_and_nan_never():
    c = Constraint("x", 0.5, 1.0)
    mask = c.satisfied([0.4, 0.5, 0.75, 1.0, 1.1, np.nan, np.inf])
    assert mask.tolist() == [False, True, True, True, False, False, False]
    assert Constraint("x", upper=1.0).satisfied([-np.inf]).tolist() == [True]


@pytest.mark.parametrize(("spec", "error", "match"), [
    ("max.dlc == 0.3", ValueError, "constraints: cannot read 'max.dlc == 0.3'"),
    ("dlc <= abc", ValueError, "constraints: cannot read"),
    ({"a": (2.0, 1.0)}, ValueError, "constraints: 'a': low 2.0 > high 1.0"),
    ({"a": (None, None)}, ValueError, "constraints: 'a': give at least one bound"),
    ({"a": "x"}, ValueError, "constraints: 'a': expected \\(low, high\\)"),
    ([3.0], TypeError, "constraints: expected strings, dicts or Constraints, got 3.0"),
])
def test_bad_constraints_name_the_input(spec, error, match):
    with pytest.raises(error, match=match):
        parse_constraints(spec)


def test_a_string_range_with_low_above_high_is_refused():
    """It used to be accepted and never satisfied (the dict form was refused)."""
    with pytest.raises(ValueError, match=r"constraints: '0.5 <= max.dlc <= 0.1': low 0.5 > "
                                         r"high 0.1"):
        parse_constraints(["0.5 <= max.dlc <= 0.1"])
