# SPDX-License-Identifier: MIT
"""verify(points, triangles): exact checks of any triangulation, saying what is wrong and where."""
import numpy as np
import pytest
from scipy.spatial import Delaunay

import sweepcircle as sc
from conftest import fixtures_dir, read_node


def valid(n=200, seed=1):
    p = np.random.default_rng(seed).random((n, 2))
    return p, sc.triangulate(p)


def kinds(report):
    return set(report.counts)


def test_valid_triangulations_pass():
    p, t = valid()
    r = sc.verify(p, t.triangles)
    assert r.ok and bool(r) and r.counts == {} and r.violations == [] and r.summary() == "ok"
    assert sc.verify(p, t.triangles, t.halfedges).ok
    assert sc.verify(p, Delaunay(p).simplices).ok
    assert sc.verify(p.tolist(), t.triangles.astype(np.int64).tolist()).ok


def flip_one_edge(p, t):
    """The triangles with one interior edge of a convex quadrilateral flipped, and the two
    triangles' indices."""
    tri, he = t.triangles.copy(), t.halfedges
    for e in np.flatnonzero(he >= 0):
        f = he[e]
        t1, t2 = e // 3, f // 3
        a, b = tri[t1, e % 3], tri[t1, (e % 3 + 1) % 3]
        c, d = tri[t1, (e % 3 + 2) % 3], tri[t2, (f % 3 + 2) % 3]
        if sc.orient2d(p[c], p[d], p[a]) * sc.orient2d(p[c], p[d], p[b]) < 0:  # convex
            tri[t1], tri[t2] = (a, d, c), (d, b, c)
            return tri, (t1, t2)
    raise AssertionError("no flippable edge")


def test_a_flipped_edge_is_not_delaunay_and_named():
    p, t = valid()
    tri, (t1, t2) = flip_one_edge(p, t)
    r = sc.verify(p, tri)
    assert not r and kinds(r) == {"not_delaunay"} and r.counts["not_delaunay"] == 1
    v = r.violations[0]
    assert v.kind == "not_delaunay" and "inside the circle" in v.message
    assert set(v.indices) == {t1, t2}  # the two triangles of the edge
    assert "not_delaunay" in r.summary() and "VerifyReport(not ok" in repr(r)


def test_clockwise_and_degenerate_triangles_named():
    p, t = valid()
    tri = t.triangles.copy()
    tri[7] = tri[7, ::-1]
    r = sc.verify(p, tri)
    assert "clockwise_triangle" in kinds(r)
    assert any(v.kind == "clockwise_triangle" and 7 in v.indices for v in r.violations)
    assert sc.verify(p, sc.orient(p, tri)).ok  # orient() repairs it
    tri = t.triangles.copy()
    tri[3, 2] = tri[3, 1]
    assert "degenerate_triangle" in kinds(sc.verify(p, tri))


def test_missing_triangle_missing_vertex_and_bad_index():
    p, t = valid()
    r = sc.verify(p, t.triangles[1:])
    assert not r.ok and kinds(r) & {"boundary_not_closed", "boundary_not_convex", "wrong_triangle_count",
                                    "area_mismatch", "point_outside"}
    extra = np.vstack([p, [[0.5, 0.5000001]]])  # a point no triangle uses
    r = sc.verify(extra, t.triangles)
    assert any(v.kind == "missing_vertex" and 200 in v.indices for v in r.violations)
    tri = t.triangles.copy()
    tri[0, 0] = 200
    r = sc.verify(p, tri)
    assert any(v.kind == "bad_index" and "200" in v.message for v in r.violations)


def test_wrong_halfedges_named():
    p, t = valid()
    he = t.halfedges.copy()
    inner = np.flatnonzero(he >= 0)
    he[inner[0]] = he[inner[1]]
    assert "halfedge_mismatch" in kinds(sc.verify(p, t.triangles, he))
    with pytest.raises(ValueError, match=r"halfedges\[0\] = 4294967296 is not a half-edge index"):
        sc.verify(p, t.triangles, np.full(len(he), 2**32))
    with pytest.raises(ValueError, match="halfedges must be a 1-D integer array"):
        sc.verify(p, t.triangles, he[:-1])


def test_non_finite_points_reported_not_raised():
    p, t = valid()
    p = p.copy()
    p[5] = [np.nan, 0]
    r = sc.verify(p, t.triangles)
    assert any(v.kind == "non_finite_point" and 5 in v.indices for v in r.violations)


@pytest.mark.parametrize("points,triangles,message", [
    (np.zeros((4, 3)), [[0, 1, 2]], r"points must have shape \(n, 2\)"),
    (np.zeros((4, 2)), [[0, 1]], r"triangles must have shape \(m, 3\)"),
    (np.zeros((4, 2)), [[0.0, 1.0, 2.0]], "not an integer type"),
    (np.zeros((4, 2)), [[0, 1, 2], [0, -1, 2]], r"triangles\[1, 1\] = -1 is not a point index"),
    (np.zeros((4, 2)), [[0, 1, 2**40]], r"triangles\[0, 2\]"),
    (["a", "b"], [[0, 1, 2]], "not a real number type"),
])
def test_bad_arguments_raise_value_error(points, triangles, message):
    with pytest.raises(ValueError, match=message):
        sc.verify(points, triangles)


# scipy.spatial.Delaunay (Qhull) on the shared fixtures: points dropped ("coplanar"), right
# turns on the boundary, non-Delaunay edges. Ours on the same points verifies.
SCIPY_WRONG = {
    "delaunator/robustness1": "missing_vertex",
    "delaunator/robustness2": "missing_vertex",
    "delaunator/issue13": "not_delaunay",
    "delaunator/robustness4": "boundary_not_convex",
}


@pytest.mark.parametrize("name", sorted(SCIPY_WRONG))
def test_verify_finds_what_is_wrong_with_scipy_on_the_fixtures(name):
    p = read_node(fixtures_dir() / f"{name}.node")
    report = sc.verify(p, sc.orient(p, Delaunay(p).simplices))
    assert SCIPY_WRONG[name] in report.counts, report.summary()
    assert all(v.message and v.indices for v in report.violations)
    assert sc.triangulate(p).verify().ok


def test_scipy_wrong_on_14_of_the_fixtures():
    """The README's figure (Debian 12's SciPy 1.10.1); other versions: at least the four above."""
    import scipy
    from conftest import fixture_nodes
    wrong = []
    for path in fixture_nodes():
        p = read_node(path)
        if not sc.verify(p, sc.orient(p, Delaunay(p).simplices)).ok:
            wrong.append(f"{path.parent.name}/{path.stem}")
        assert sc.triangulate(p).verify().ok
    assert set(SCIPY_WRONG) <= set(wrong)
    if scipy.__version__ == "1.10.1":
        assert len(wrong) == 14, wrong
