# SPDX-License-Identifier: MIT
"""Degenerate inputs: grids, cocircular points, duplicates, collinear points and the shared
fixtures verify exactly and give the same triangles whatever the input order; scipy's output
on the same inputs depends on the order."""
import numpy as np
import pytest
from scipy.spatial import Delaunay

import sweepcircle
from conftest import coordinate_triangle_set, fixture_nodes, read_node


def grid(k, tilt=0.0):
    x, y = np.meshgrid(np.arange(k, dtype=float), np.arange(k, dtype=float))
    p = np.column_stack([x.ravel(), y.ravel()])
    if tilt:
        c, s = np.cos(tilt), np.sin(tilt)
        p = p @ np.array([[c, s], [-s, c]])
    return p


def cocircular():
    # the 36 integer points on x^2 + y^2 = 65^2: exactly cocircular, every triangulation of
    # their convex polygon is Delaunay
    r = 65
    pts = {(x, y) for x in range(-r, r + 1) for y in range(-r, r + 1) if x * x + y * y == r * r}
    return np.array(sorted(pts), dtype=float)


def duplicates():
    rng = np.random.default_rng(7)
    base = np.round(rng.random((200, 2)) * 8) / 8  # a lattice: duplicates and cocircular quads
    return np.concatenate([base, base[:50]])


def collinear():
    t = np.arange(20, dtype=float)
    return np.column_stack([t * 0.5, t * 1.5 - 7])  # exactly on one line


CASES = {
    "grid 12x12": grid(12),
    "grid 10x10 tilted 30 degrees": grid(10, np.pi / 6),
    "cocircular": cocircular(),
    "duplicates": duplicates(),
}


def permutations(n, count=4):
    rng = np.random.default_rng(11)
    return [np.arange(n)[::-1]] + [rng.permutation(n) for _ in range(count - 1)]


def check_canonical(p, kernels=("adaptive",)):
    ref = sweepcircle.triangulate(p)
    report = ref.verify()
    assert report.ok, report.summary()
    ref_set = coordinate_triangle_set(p, ref.triangles)
    for perm in permutations(len(p)):
        q = p[perm]
        t = sweepcircle.triangulate(q)
        assert t.verify().ok
        assert coordinate_triangle_set(q, t.triangles) == ref_set
    for kernel in kernels:
        t = sweepcircle.triangulate(p, kernel=kernel)
        assert coordinate_triangle_set(p, t.triangles) == ref_set
    return ref


@pytest.mark.parametrize("name", sorted(CASES))
def test_degenerate_inputs_verified_and_order_independent(name):
    p = CASES[name]
    t = check_canonical(p, kernels=("adaptive", "exact"))
    distinct = len(np.unique(p, axis=0))
    assert len(t.triangles) == 2 * distinct - len(t.hull) - 2


def test_duplicates_merged_into_smallest_index():
    p = duplicates()
    t = sweepcircle.triangulate(p)
    for i in range(len(p)):
        j = t.vertex_of[i]
        assert j <= i and (p[j] == p[i]).all()
        assert j == np.flatnonzero((p == p[i]).all(axis=1))[0]
    assert set(np.unique(t.triangles)) <= set(np.unique(t.vertex_of))


def test_collinear_points_have_no_triangles_and_the_hull_along_the_line():
    p = collinear()[np.random.default_rng(3).permutation(20)]
    t = sweepcircle.triangulate(p)
    assert t.triangles.shape == (0, 3) and t.neighbors.shape == (0, 3)
    assert np.array_equal(p[t.hull], collinear())  # the distinct points in order along the line
    assert t.verify().ok


@pytest.mark.parametrize("path", fixture_nodes(), ids=lambda f: f"{f.parent.name}/{f.stem}")
def test_shared_fixtures_verified_and_order_independent(path):
    check_canonical(read_node(path))


def scipy_sets(p):
    """scipy's coordinate-triangle sets for the input orders of permutations()."""
    return [coordinate_triangle_set(p[perm], Delaunay(p[perm]).simplices)
            for perm in [np.arange(len(p))] + permutations(len(p))]


@pytest.mark.parametrize("name", ["grid 12x12", "cocircular"])
def test_scipy_depends_on_input_order_where_we_do_not(name):
    p = CASES[name]
    sets = scipy_sets(p)
    assert len({frozenset(s) for s in sets}) > 1, "scipy gave the same triangles for every order"
    ours = coordinate_triangle_set(p, sweepcircle.triangulate(p).triangles)
    assert any(s != ours for s in sets)
    # each of scipy's answers is a Delaunay triangulation (cocircular ties broken differently),
    # as our exact verifier confirms; only the canonical one is reproducible
    for perm in permutations(len(p)):
        q = p[perm]
        assert sweepcircle.verify(q, sweepcircle.orient(q, Delaunay(q).simplices)).ok
