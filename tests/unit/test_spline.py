"""The NumPy clamped cubic spline (`kinematics.spline`) against SciPy's, the reference.

The robot stage uses its own spline only so that starting the chat does not import
`scipy.interpolate`; these tests hold it to SciPy's `CubicSpline(bc_type="clamped")`
on the shapes the timing sees (2 knots, a few, hundreds; uneven spacing; 6 joints)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import CubicSpline

from extract_chat.kinematics.spline import clamped_cubic


@pytest.mark.parametrize("n", [2, 3, 5, 40, 300])
def test_coefficients_and_knot_derivatives_match_scipy(n):
    rng = np.random.default_rng(n)
    knots = np.r_[0.0, np.cumsum(rng.uniform(0.01, 0.5, n - 1))]
    values = rng.normal(size=(n, 6))
    ours = clamped_cubic(knots, values)
    ref = CubicSpline(knots, values, bc_type="clamped")
    np.testing.assert_allclose(ours.coefficients, ref.c, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(ours.at_knots(1), ref(knots, 1), rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(ours.at_knots(2), ref(knots, 2), rtol=1e-9, atol=1e-9)


def test_it_is_at_rest_at_both_ends_and_passes_through_the_values():
    knots = np.array([0.0, 0.3, 0.5, 1.2])
    values = np.array([[0.0], [1.0], [0.5], [2.0]])
    spline = clamped_cubic(knots, values)
    v = spline.at_knots(1)
    assert v[0, 0] == pytest.approx(0.0, abs=1e-12) and v[-1, 0] == pytest.approx(0.0, abs=1e-12)
    c, h = spline.coefficients, np.diff(knots)
    ends = c[0] * h[:, None] ** 3 + c[1] * h[:, None] ** 2 + c[2] * h[:, None] + c[3]
    np.testing.assert_allclose(ends, values[1:], atol=1e-12)


@pytest.mark.parametrize("knots, values", [
    (np.array([0.0]), np.zeros((1, 2))),          # one knot
    (np.array([0.0, 0.0, 1.0]), np.zeros((3, 2))),  # not increasing
    (np.array([0.0, 1.0]), np.zeros(2)),          # values not (N, nq)
])
def test_bad_input_is_a_value_error(knots, values):
    with pytest.raises(ValueError):
        clamped_cubic(knots, values)
