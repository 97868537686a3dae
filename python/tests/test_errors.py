# SPDX-License-Identifier: MIT
"""Bad input to triangulate() raises ValueError naming what and where; nothing crashes."""
import numpy as np
import pytest

import sweepcircle as sc


@pytest.mark.parametrize("points,message", [
    ([[0, 0], [1, 0], [np.nan, 1], [1, 1]], r"points\[2\] is not finite: \(nan, 1\.0\)"),
    ([[0, 0], [1, 0], [0, 1], [1, np.inf]], r"points\[3\] is not finite: \(1\.0, inf\)"),
    ([[0, 0], [1, 0], [0, 1], [-np.inf, 0], [np.nan, 0]], r"points\[3\]"),  # the first one
    (np.zeros((5, 3)), r"shape \(n, 2\), got \(5, 3\)"),
    (np.zeros(10), r"shape \(n, 2\), got \(10,\)"),
    (np.zeros((2, 5, 2)), r"shape \(n, 2\), got \(2, 5, 2\)"),
    (5.0, r"shape \(n, 2\), got \(\)"),
    ([[0, 0], [1, 0]], "at least 3 points are needed, got 2"),
    (np.zeros((0, 2)), "at least 3 points are needed, got 0"),
    ([[0, 0], [1, 0], [0]], "not an array of numbers"),
    (np.array([[0, 0], [1, 0], [0, 1]], dtype=complex), "complex128 is not a real number type"),
    (np.array([[0, 0], [1, 0], [0, 1]], dtype=bool), "not a real number type"),
    (np.array([["0", "0"], ["1", "0"], ["0", "1"]]), "not a real number type"),
    (np.array([[0, 0], [1, 0], [0, 1]], dtype=object), "object is not a real number type"),
    (np.array([[0, 0], [1, 0], [0, 1]], dtype=np.longdouble), "does not fit float64 exactly"),
    (np.array([[0, 0], [1, 0], [0, 2**53 + 1]], dtype=np.int64),
     r"points\[2, 1\] = 9007199254740993 is not exactly representable"),
])
def test_bad_points(points, message):
    with pytest.raises(ValueError, match=message):
        sc.triangulate(points)


def test_bad_options():
    p = np.random.default_rng(1).random((10, 2))
    with pytest.raises(ValueError, match="kernel must be one of"):
        sc.triangulate(p, kernel="cgal")
    with pytest.raises(ValueError, match="algorithm must be one of"):
        sc.triangulate(p, algorithm="fast")
    with pytest.raises(TypeError):
        sc.triangulate(p, "exact")  # keyword-only


def test_interpreter_survives_and_the_module_still_works():
    for bad in ([[np.nan, 0]] * 5, np.full((4, 2), np.inf), [[1e308, 1e308], [-1e308, 1e308], [0, -1e308]]):
        try:
            t = sc.triangulate(bad)
        except ValueError:
            continue
        assert t.verify().ok  # huge but finite coordinates are fine: exact predicates
    t = sc.triangulate([[0, 0], [1, 0], [0, 1]])
    assert t.triangles.tolist() in ([[0, 1, 2]], [[1, 2, 0]], [[2, 0, 1]])


def test_the_core_checks_its_own_arguments():
    from sweepcircle import _sweepcircle as core
    with pytest.raises(ValueError):
        core._triangulate(np.zeros((4, 3)), 0, 0, False)
    with pytest.raises(ValueError):
        core._triangulate(np.zeros((4, 2), dtype=np.float32), 0, 0, False)
    with pytest.raises(ValueError):
        core._verify(np.zeros((4, 2)), np.zeros((1, 3), dtype=np.int64), None)
    with pytest.raises(ValueError):
        core._orient2d([np.zeros((3, 2))] * 2, np.empty(3, np.int8))
    with pytest.raises(ValueError):
        core._orient2d([np.zeros((3, 2))] * 3, np.empty(4, np.int8))
