# SPDX-License-Identifier: MIT
"""triangulate(): outputs, conventions, ownership, kernels and algorithms, scipy as an oracle."""
import numpy as np
import pytest
from scipy.spatial import Delaunay

import sweepcircle
from sweepcircle import _sweepcircle as core
from conftest import triangle_set


def uniform(n, seed):
    return np.random.default_rng(seed).random((n, 2))


def gaussian(n, seed):
    return np.random.default_rng(seed).normal(size=(n, 2))


def clusters(n, seed):
    rng = np.random.default_rng(seed)
    centres = rng.random((10, 2))
    return centres[rng.integers(0, 10, n)] + 0.01 * rng.normal(size=(n, 2))


def test_output_arrays_shapes_dtypes_and_orientation():
    p = uniform(500, 1)
    t = sweepcircle.triangulate(p)
    m = len(t.triangles)
    assert m == 2 * 500 - len(t.hull) - 2
    assert t.triangles.shape == (m, 3) and t.triangles.dtype == np.int32
    assert t.halfedges.shape == (3 * m,) and t.halfedges.dtype == np.int32
    assert t.neighbors.shape == (m, 3) and t.neighbors.dtype == np.int32
    assert t.hull.dtype == np.int32 and t.vertex_of.dtype == np.int32
    assert np.array_equal(t.vertex_of, np.arange(500))
    assert t.points.dtype == np.float64 and np.array_equal(t.points, p)
    tri = t.triangles
    assert (sweepcircle.orient2d(p[tri[:, 0]], p[tri[:, 1]], p[tri[:, 2]]) == 1).all()
    h = t.hull
    assert (sweepcircle.orient2d(p[h], p[np.roll(h, -1)], p[np.roll(h, -2)]) >= 0).all()
    assert t.stats is None and len(t) == m
    assert t.verify().ok


def test_halfedges_and_neighbors_agree():
    t = sweepcircle.triangulate(uniform(300, 2))
    he, tri = t.halfedges, t.triangles.ravel()
    inner = np.flatnonzero(he >= 0)
    assert np.array_equal(he[he[inner]], inner)               # symmetric
    nxt = lambda e: np.where(e % 3 == 2, e - 2, e + 1)
    assert np.array_equal(tri[he[inner]], tri[nxt(inner)])    # same edge, other way
    hull_edges = np.count_nonzero(he < 0)
    assert hull_edges == len(t.hull)
    # neighbors[t, j] is across the edge opposite vertex j, i.e. half-edge 3t + (j + 1) % 3
    m = len(t.triangles)
    for j in range(3):
        e = 3 * np.arange(m) + (j + 1) % 3
        expect = np.where(he[e] < 0, -1, he[e] // 3)
        assert np.array_equal(t.neighbors[:, j], expect)


def test_outputs_are_read_only_views_of_the_cpp_buffers():
    p = uniform(100, 3)
    t = sweepcircle.triangulate(p)
    for name in ("points", "triangles", "halfedges", "hull", "vertex_of", "neighbors"):
        a = getattr(t, name)
        assert not a.flags.owndata and not a.flags.writeable, name
        assert type(a.base).__name__ == "PyCapsule", name  # owned by the C++ result, not copied
        with pytest.raises(ValueError):
            a[0] = 0
    p[0] = [5.0, 5.0]  # the result holds its own copy of the input
    assert not np.array_equal(t.points[0], p[0]) and t.verify().ok


def test_gil_released_while_cpp_runs():
    p = uniform(1000, 4)
    t = sweepcircle.triangulate(p)
    assert core._last_gil_released()
    t.verify()
    assert core._last_gil_released()
    sweepcircle.verify(p, t.triangles)
    assert core._last_gil_released()


def test_array_likes_are_converted():
    pts = [[0, 0], [1, 0], [0, 1], [1, 1]]
    for value in (pts, tuple(map(tuple, pts)), np.array(pts, dtype=np.int32),
                  np.array(pts, dtype=np.float32), np.asfortranarray(np.array(pts, float)),
                  np.repeat(np.array(pts, float), 2, axis=0)[::2]):
        t = sweepcircle.triangulate(value)
        assert len(t.triangles) == 2 and t.verify().ok


@pytest.mark.parametrize("kernel", ["adaptive", "exact", "float"])
@pytest.mark.parametrize("algorithm", ["auto", "sweep", "incremental"])
def test_kernels_and_algorithms_give_the_same_triangles(kernel, algorithm):
    p = uniform(2000, 5)
    ref = sweepcircle.triangulate(p)
    t = sweepcircle.triangulate(p, kernel=kernel, algorithm=algorithm, stats=True)
    assert triangle_set(t.triangles) == triangle_set(ref.triangles)  # the same set, any order
    assert t.kernel == kernel and t.algorithm == algorithm and t.verify().ok
    s = t.stats
    assert s["sites"] == 2000 and s["incircle_tests"] > 0
    expected = {"auto": "sweep", "sweep": "sweep", "incremental": "incremental"}[algorithm]
    assert s["algorithm_used"] == expected  # uniform points: the sweep stays within its budget
    assert s["switched_after_sites"] == 0 and s["switch_reason"] == ""
    assert (s["walk_steps"] > 0) == (algorithm == "incremental")
    assert s["frontier_samples"].ndim == 2 and s["frontier_samples"].shape[1] == 2


def test_auto_reports_its_switch_to_incremental_insertion():
    # the only non-collinear triple has the smallest subnormal as its height: no double lies
    # strictly inside it, so the sweep has no pole and every site is inserted incrementally
    p = [(float(i), 0.0) for i in range(51)] + [(100.0, 5e-324)] + [(i * 7 + 0.5, 0.0) for i in range(20)]
    t = sweepcircle.triangulate(p, stats=True)
    assert t.stats["algorithm_used"] == "incremental"
    assert "no pole" in t.stats["switch_reason"]
    assert len(t.hull) == len(p) and t.verify().ok
    assert triangle_set(t.triangles) == triangle_set(sweepcircle.triangulate(p, kernel="exact").triangles)


@pytest.mark.parametrize("make", [uniform, gaussian, clusters])
@pytest.mark.parametrize("n,seed", [(3, 1), (10, 2), (100, 3), (5000, 4), (50000, 5)])
def test_same_triangles_as_scipy_in_general_position(make, n, seed):
    p = make(n, seed)
    ours = sweepcircle.triangulate(p)
    theirs = Delaunay(p)
    assert len(theirs.coplanar) == 0  # general position: scipy keeps every point
    assert triangle_set(ours.triangles) == triangle_set(theirs.simplices)
    # neighbors in scipy's convention: compare as (triangle, opposite vertex) -> neighbour triangle
    def neighbour_map(tri, nb):
        key = lambda i: tuple(sorted(tri[i]))
        return {(key(i), int(tri[i, j])): (key(nb[i, j]) if nb[i, j] >= 0 else None)
                for i in range(len(tri)) for j in range(3)}
    if n <= 5000:
        assert neighbour_map(ours.triangles, ours.neighbors) == \
            neighbour_map(theirs.simplices, theirs.neighbors)
    assert sweepcircle.verify(p, theirs.simplices).ok


def test_concurrent_calls_from_threads_agree():
    from concurrent.futures import ThreadPoolExecutor
    p = uniform(20000, 6)
    ref = sweepcircle.triangulate(p)
    with ThreadPoolExecutor(4) as pool:
        results = list(pool.map(lambda k: sweepcircle.triangulate(p, kernel=("adaptive", "exact")[k % 2]),
                                range(8)))
        signs = list(pool.map(lambda k: sweepcircle.orient2d(p[:-2], p[1:-1], p[2:]), range(4)))
    assert all(np.array_equal(r.triangles, ref.triangles) for r in results)
    assert all(np.array_equal(s, signs[0]) for s in signs)
