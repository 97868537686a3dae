# SPDX-License-Identifier: MIT
"""The vectorised predicates against an exact oracle: Python's fractions.Fraction."""
import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, strategies as st

import sweepcircle as sc


def sign(x):
    return (x > 0) - (x < 0)


def F(p):
    return [Fraction(v) for v in p]


def orient2d_exact(a, b, c):
    (ax, ay), (bx, by), (cx, cy) = F(a), F(b), F(c)
    return sign((bx - ax) * (cy - ay) - (by - ay) * (cx - ax))


def incircle_exact(a, b, c, d):
    """> 0 when d is inside the circle through counter-clockwise a, b, c."""
    dx, dy = F(d)
    rows = [(x - dx, y - dy) for x, y in (F(a), F(b), F(c))]
    (ax, ay), (bx, by), (cx, cy) = rows
    lift = [x * x + y * y for x, y in rows]
    return sign(lift[0] * (bx * cy - cx * by) + lift[1] * (cx * ay - ax * cy)
                + lift[2] * (ax * by - bx * ay))


def compare_distance_exact(o, p, q):
    (ox, oy), (px, py), (qx, qy) = F(o), F(p), F(q)
    return sign((px - ox) ** 2 + (py - oy) ** 2 - (qx - ox) ** 2 - (qy - oy) ** 2)


def det(m):
    """Exact determinant (Laplace expansion; m is at most 4 x 4)."""
    if len(m) == 1:
        return m[0][0]
    return sum((-1) ** j * m[0][j] * det([row[:j] + row[j + 1:] for row in m[1:]])
               for j in range(len(m)))


def orient3d_exact(a, b, c, d):
    """> 0 when d is below the plane of a, b, c (counter-clockwise seen from above)."""
    D = F(d)
    return sign(det([[x - y for x, y in zip(F(p), D)] for p in (a, b, c)]))


def _insphere_det(a, b, c, d, e):
    E = F(e)
    rows = []
    for p in (a, b, c, d):
        r = [x - y for x, y in zip(F(p), E)]
        rows.append(r + [sum(v * v for v in r)])
    return det(rows)


# The sign convention fixed by the definition: e at the centre of a positively oriented
# tetrahedron's sphere is inside.
_T = ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, -1.0))
assert orient3d_exact(*_T) == 1
_INSPHERE_SIGN = sign(_insphere_det(*_T, (0.5, 0.5, -0.5)))


def insphere_exact(a, b, c, d, e):
    """> 0 when e is inside the sphere through a, b, c, d, given orient3d(a, b, c, d) > 0."""
    return _INSPHERE_SIGN * sign(_insphere_det(a, b, c, d, e))


# ---- strategies: every finite double, small integers at extreme scales, near-degenerate ----

finite = st.floats(allow_nan=False, allow_infinity=False)
small_int = st.integers(-8, 8).map(float)
exponent = st.integers(-1074, 1000)


@st.composite
def scaled_points(draw, dim, count):
    """Points with small integer coordinates times one power of two in [2^-1074, 2^1000]:
    degenerate configurations (collinear, cocircular, coplanar) at extreme exponents."""
    e = draw(exponent)
    return [tuple(math.ldexp(draw(small_int), e) for _ in range(dim)) for _ in range(count)]


def points(dim, count):
    any_point = st.tuples(*[finite] * dim)
    return st.one_of(st.lists(any_point, min_size=count, max_size=count), scaled_points(dim, count))


@st.composite
def nearly_collinear(draw):
    """c on the segment ab, rounded: the hard cases for orient2d's filter."""
    a = draw(st.tuples(finite, finite).filter(lambda p: all(abs(v) < 1e300 for v in p)))
    b = draw(st.tuples(finite, finite).filter(lambda p: all(abs(v) < 1e300 for v in p)))
    t = draw(st.floats(0, 1))
    c = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
    return [a, b, c]


def value(result):
    assert isinstance(result, np.int8)  # single points: an int8 scalar
    return int(result)


@given(st.one_of(points(2, 3), nearly_collinear()))
def test_orient2d_exact(p):
    assert value(sc.orient2d(*p)) == orient2d_exact(*p)


@given(points(2, 4))
def test_incircle_exact(p):
    assert value(sc.incircle(*p)) == incircle_exact(*p)


@given(points(2, 3))
def test_compare_distance_exact(p):
    assert value(sc.compare_distance(*p)) == compare_distance_exact(*p)


@given(points(3, 4))
def test_orient3d_exact(p):
    assert value(sc.orient3d(*p)) == orient3d_exact(*p)


@given(points(3, 5))
def test_insphere_exact(p):
    # insphere's sign is defined for positively oriented a, b, c, d: reorder when negative
    o = orient3d_exact(*p[:4])
    if o < 0:
        p[0], p[1] = p[1], p[0]
    assert value(sc.insphere(*p)) == insphere_exact(*p)


def test_cocircular_at_extreme_scales_is_zero():
    # integer points on x^2 + y^2 = 5^2 scaled by powers of two are exactly cocircular
    pts = [(3, 4), (-4, 3), (-3, -4), (5, 0), (0, -5), (4, -3)]
    for e in (-1074, -1060, -600, 0, 600, 1015):
        s = [tuple(math.ldexp(v, e) for v in p) for p in pts]
        assert value(sc.incircle(s[0], s[1], s[2], s[3])) == 0
        assert (sc.incircle(s[0], s[1], s[2], s[3:]) == 0).all()
        assert value(sc.incircle(s[0], s[1], s[2], (0.0, 0.0))) == 1


@given(st.lists(st.tuples(*[finite] * 6), min_size=1, max_size=50))
def test_vectorised_equals_exact_elementwise(rows):
    p = np.array(rows, dtype=float).reshape(-1, 3, 2)
    got = sc.orient2d(p[:, 0], p[:, 1], p[:, 2])
    assert got.dtype == np.int8 and got.shape == (len(rows),)
    assert got.tolist() == [orient2d_exact(*q) for q in p.tolist()]


def test_broadcasting_like_a_ufunc():
    rng = np.random.default_rng(5)
    a = rng.integers(-3, 4, (5, 1, 2)).astype(float)
    b = rng.integers(-3, 4, (1, 4, 2)).astype(float)
    c = np.array([0.5, 0.25])
    got = sc.orient2d(a, b, c)
    assert got.shape == (5, 4) and got.dtype == np.int8
    for i in range(5):
        for j in range(4):
            assert got[i, j] == orient2d_exact(a[i, 0], b[0, j], c)
    # non-contiguous and Fortran-ordered inputs, a list, int dtype
    big = rng.random((40, 6))
    x, y, z = big[::2, 0:2], np.asfortranarray(big[::2, 2:4]), big[::2, 4:6].tolist()
    ref = [orient2d_exact(*q) for q in zip(x.tolist(), y.tolist(), z)]
    assert sc.orient2d(x, y, z).tolist() == ref
    assert sc.orient2d([0, 0], [1, 0], np.array([[0, 1], [0, -1], [2, 0]])).tolist() == [1, -1, 0]
    # empty broadcast shapes
    assert sc.orient2d(np.zeros((0, 2)), [1, 0], [0, 1]).shape == (0,)
    # 3-D predicates broadcast too
    t = np.array(_T)
    e = np.array([[0.5, 0.5, -0.5], [5, 5, 5], [1, 0, 0]])
    assert sc.insphere(t[0], t[1], t[2], t[3], e).tolist() == [1, -1, 0]
    assert sc.orient3d(t[0], t[1], t[2], e).tolist() == [1, -1, 0]


@pytest.mark.parametrize("call,message", [
    (lambda: sc.orient2d([0, 0], [1, 0], [[0, 1], [np.nan, 1]]), r"c\[1\] is not finite"),
    (lambda: sc.orient2d(np.array([[[0, 0]], [[1, 1]], [[0, np.inf]]]), [1, 0], np.zeros((3, 4, 2))),
     r"a\[2\]\[0\] is not finite: \(0.0, inf\)"),
    (lambda: sc.incircle([0, 0], [1, 0], [0, 1], [-np.inf, 0]), r"d is not finite"),
    (lambda: sc.orient3d([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0]), r"d must have shape \(\.\.\., 3\)"),
    (lambda: sc.orient2d(np.zeros((3, 2)), np.zeros((4, 2)), [0, 0]), "do not broadcast"),
    (lambda: sc.orient2d([True, False], [1, 0], [0, 1]), "not a real number type"),
    (lambda: sc.orient2d([0, 1j], [1, 0], [0, 1]), "not a real number type"),
    (lambda: sc.orient2d(5.0, [1, 0], [0, 1]), r"a must have shape"),
    (lambda: sc.orient2d(np.array([2**53 + 1, 0], dtype=np.int64), [1, 0], [0, 1]),
     "not exactly representable"),
    (lambda: sc.orient2d([[0, 0], [1]], [1, 0], [0, 1]), "not an array of numbers"),
])
def test_bad_arguments_raise_value_error_naming_them(call, message):
    with pytest.raises(ValueError, match=message):
        call()
