# SPDX-License-Identifier: MIT
"""triangulate_constrained(): domains (holes, exterior rules), segments as edges, crossings,
regions, canonical order independence, outputs and ownership, bad input."""
import gc

import numpy as np
import pytest

import sweepcircle as sc
from sweepcircle import _sweepcircle as core
from conftest import coordinate_triangle_set, triangle_set


def square(lo, hi):
    return [[lo, lo], [hi, lo], [hi, hi], [lo, hi]]


def loop(first, count):
    return [[first + i, first + (i + 1) % count] for i in range(count)]


def area(points, triangles):
    p = np.asarray(points)[np.asarray(triangles)]
    return 0.5 * ((p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1])
                  - (p[:, 1, 1] - p[:, 0, 1]) * (p[:, 2, 0] - p[:, 0, 0]))


def centroids(t):
    return t.points[t.triangles].mean(axis=1)


def next_edge(e):
    return np.where(e % 3 == 2, e - 2, e + 1)


def check_constrained_delaunay(t):
    """Independent of the C++ verifier: counter-clockwise triangles, half-edges paired, every
    unconstrained interior edge locally Delaunay (exact incircle from the package)."""
    p, tri, he = t.points, t.triangles.ravel(), t.halfedges
    assert (sc.orient2d(p[t.triangles[:, 0]], p[t.triangles[:, 1]], p[t.triangles[:, 2]]) == 1).all()
    inner = np.flatnonzero(he >= 0)
    assert np.array_equal(he[he[inner]], inner)
    assert np.array_equal(tri[he[inner]], tri[next_edge(inner)])
    assert np.array_equal(t.segment_of_halfedge[inner], t.segment_of_halfedge[he[inner]])
    free = inner[t.segment_of_halfedge[inner] < 0]
    if free.size:
        k = free // 3
        opposite = tri[3 * (he[free] // 3) + (he[free] % 3 + 2) % 3]
        s = sc.incircle(p[t.triangles[k, 0]], p[t.triangles[k, 1]], p[t.triangles[k, 2]], p[opposite])
        assert (s <= 0).all(), f"edges {free[s > 0][:5]} are not locally Delaunay"


def check_segments_are_edges(t, segments):
    """Every input segment a - b (not zero-length) is a chain of output edges marked with the
    smallest index of the segments it overlaps, collinear with a - b, from a to b."""
    p = t.points
    edges = t.constrained_edges()
    segments = np.asarray(segments)
    for s, (a, b) in enumerate(segments):
        a, b = t.vertex_of[a], t.vertex_of[b]
        if a == b:
            continue
        # the edges collinear with a - b and within its extent
        on = (sc.orient2d(p[a], p[b], p[edges[:, 0]]) == 0) & (sc.orient2d(p[a], p[b], p[edges[:, 1]]) == 0)
        lo, hi = np.minimum(p[a], p[b]), np.maximum(p[a], p[b])
        inside = lambda q: ((q >= lo) & (q <= hi)).all(axis=1)
        chain = edges[on & inside(p[edges[:, 0]]) & inside(p[edges[:, 1]])]
        assert len(chain), f"segment {s} ({a}, {b}) has no edge"
        # the chain's marks: segments overlapping s, at most s
        assert (chain[:, 2] <= s).all()
        # a path from a to b: a and b of degree 1, the others 2
        degree = np.bincount(chain[:, :2].ravel(), minlength=len(p))
        ends = set(np.flatnonzero(degree == 1).tolist())
        assert ends == {a, b}, f"segment {s}: chain ends {ends}"
        assert set(np.unique(degree[degree > 0]).tolist()) <= {1, 2}


# ---- a square with a square hole ----------------------------------------------------------

def ring_with_points(seed, inner_points):
    rng = np.random.default_rng(seed)
    q = rng.uniform(0, 10, (4000, 2))
    ring = q[((q < 3.5) | (q > 6.5)).any(axis=1)][:300]
    hole = rng.uniform(4.2, 5.8, (inner_points, 2))  # vertices inside the hole: never used
    pts = np.vstack([square(0, 10), square(4, 6), ring, hole])
    return pts, loop(0, 4) + loop(4, 4), len(pts) - inner_points


@pytest.mark.parametrize("exterior", ["keep", "remove", "even_odd"])
@pytest.mark.parametrize("kernel", ["adaptive", "exact", "float"])
def test_square_with_a_hole(exterior, kernel):
    pts, seg, used = ring_with_points(1, 20)
    holes = [[5, 5]] if exterior != "even_odd" else None  # even-odd needs no seed
    t = sc.triangulate_constrained(pts, seg, holes=holes, exterior=exterior, kernel=kernel)
    c = centroids(t)
    assert not ((c > 4) & (c < 6)).all(axis=1).any(), "a triangle in the hole"
    assert np.isclose(area(t.points, t.triangles).sum(), 100 - 4, rtol=1e-12)
    assert (area(t.points, t.triangles) > 0).all()
    assert t.triangles.max() < used  # the points in the hole are in no triangle
    assert np.array_equal(np.unique(t.triangles), np.arange(used))
    # the domain's boundary: the two squares' 8 edges
    boundary = np.flatnonzero(t.halfedges < 0)
    assert len(boundary) == 8 and (t.segment_of_halfedge[boundary] >= 0).all()
    report = t.verify()
    assert report.ok, report.summary()
    check_constrained_delaunay(t)
    check_segments_are_edges(t, seg)


def test_a_hole_seed_eats_only_its_own_region():
    pts, seg, _ = ring_with_points(2, 0)
    whole = sc.triangulate_constrained(pts, seg)
    assert np.isclose(area(whole.points, whole.triangles).sum(), 100)
    outside = sc.triangulate_constrained(pts, seg, holes=[[20, 20], [-1, 5]])  # outside every triangle
    assert triangle_set(outside.triangles) == triangle_set(whole.triangles)
    ring = sc.triangulate_constrained(pts, seg, holes=[[1, 1]])  # the ring is eaten, the hole stays
    assert np.isclose(area(ring.points, ring.triangles).sum(), 4)
    c = centroids(ring)
    assert ((c > 4) & (c < 6)).all()
    assert ring.verify().ok
    # the triangles kept are exactly those of the whole triangulation inside the hole
    keep = ((centroids(whole) > 4) & (centroids(whole) < 6)).all(axis=1)
    assert triangle_set(ring.triangles) == triangle_set(whole.triangles[keep])


def test_exterior_rules_on_nested_outlines():
    pts = np.array(square(0, 8) + square(2, 6) + square(3, 5) + [[-4, 4], [12, 4], [4, -4], [4, 12]], float)
    seg = loop(0, 4) + loop(4, 4) + loop(8, 4)
    keep = sc.triangulate_constrained(pts, seg)
    remove = sc.triangulate_constrained(pts, seg, exterior="remove")
    even_odd = sc.triangulate_constrained(pts, seg, exterior="even_odd")
    total = lambda t: area(t.points, t.triangles).sum()
    hull_area = 2 * 8 * 8  # the diamond through the 4 far points (diagonals 16 and 16)
    assert np.isclose(total(keep), hull_area)
    assert np.isclose(total(remove), 64)
    assert np.isclose(total(even_odd), 64 - 16 + 4)  # depth 1 (the outer ring) and 3 (the core)
    c = centroids(even_odd)
    in_middle_ring = ((c > 2) & (c < 6)).all(axis=1) & ~((c > 3) & (c < 5)).all(axis=1)
    assert not in_middle_ring.any()
    for t in (keep, remove, even_odd):
        assert t.verify().ok, t.verify().summary()
        check_constrained_delaunay(t)
        check_segments_are_edges(t, seg)
    # removing from a subset of the hull's triangles: remove's triangles are among keep's
    assert triangle_set(remove.triangles) <= triangle_set(keep.triangles)
    assert triangle_set(even_odd.triangles) <= triangle_set(remove.triangles)


# ---- segments ----------------------------------------------------------------------------

def star_polygon(n, seed):
    """A simple polygon (vertices sorted by angle around the centre, random radii) and random
    points inside its bounding box."""
    rng = np.random.default_rng(seed)
    angle = np.sort(rng.uniform(0, 2 * np.pi, n))
    radius = rng.uniform(0.3, 1.0, n)
    poly = np.stack([radius * np.cos(angle), radius * np.sin(angle)], axis=1)
    return np.vstack([poly, rng.uniform(-1, 1, (5 * n, 2))]), loop(0, n)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_segments_are_edges_of_the_result(seed):
    pts, seg = star_polygon(60, seed)
    plain = sc.triangulate(pts)
    t = sc.triangulate_constrained(pts, seg)
    # most of these segments are not Delaunay edges: the test would be empty otherwise
    plain_edges = {tuple(sorted(e)) for tri in plain.triangles.tolist() for e in zip(tri, tri[1:] + tri[:1])}
    assert sum(tuple(sorted(s)) not in plain_edges for s in seg) > 5
    edges = {(a, b): s for a, b, s in t.constrained_edges().tolist()}
    for s, (a, b) in enumerate(seg):
        assert edges.get((min(a, b), max(a, b))) == s
    assert len(edges) == len(seg)
    check_segments_are_edges(t, seg)
    check_constrained_delaunay(t)
    assert t.verify().ok
    removed = sc.triangulate_constrained(pts, seg, exterior="remove")
    c = centroids(removed)
    # every centroid inside the polygon: its angle's sector has the polygon's edge beyond it
    assert np.isclose(area(removed.points, removed.triangles).sum(),
                      area(pts, [[0, i, i + 1] for i in range(1, 59)]).sum())
    assert removed.verify().ok and len(c) < len(t)


def test_no_segments_is_the_delaunay_triangulation():
    pts = np.random.default_rng(5).random((500, 2))
    t = sc.triangulate_constrained(pts, np.zeros((0, 2), int))
    assert triangle_set(t.triangles) == triangle_set(sc.triangulate(pts).triangles)
    assert (t.segment_of_halfedge == -1).all() and (t.region == -1).all()
    t2 = sc.triangulate_constrained(pts, [])
    assert np.array_equal(t2.triangles, t.triangles)


def test_points_on_segments_duplicates_overlaps_and_zero_length():
    pts = np.array([[0, 0], [4, 0], [2, 3], [2, 0], [1, 0], [4, 0], [3, -2]], float)
    # segment 0 runs through points 4 and 3; segment 1 overlaps it; 2 is zero-length (5 is a
    # duplicate of 1); 3 ends at the duplicate
    seg = [[0, 1], [3, 4], [1, 5], [2, 5]]
    t = sc.triangulate_constrained(pts, seg)
    assert t.vertex_of.tolist() == [0, 1, 2, 3, 4, 1, 6]
    edges = {(a, b): s for a, b, s in t.constrained_edges().tolist()}
    assert edges == {(0, 4): 0, (3, 4): 0, (1, 3): 0, (1, 2): 3}
    assert 5 not in t.triangles
    check_segments_are_edges(t, seg)
    assert t.verify().ok


# ---- crossings ---------------------------------------------------------------------------

def test_crossing_segments_are_rejected_naming_both():
    pts = [[0, 0], [2, 2], [0, 2], [2, 0], [5, 5], [5, 0]]
    seg = [[4, 5], [0, 1], [3, 2]]
    with pytest.raises(sc.SegmentCrossingError, match="segments 1 and 2 cross") as e:
        sc.triangulate_constrained(pts, seg)
    assert e.value.segments == (1, 2) and isinstance(e.value, ValueError)
    # one segment through another's end point is not a crossing: the end point splits it
    t = sc.triangulate_constrained([[0, 0], [2, 0], [1, 0], [1, 2]], [[0, 1], [2, 3]])
    assert t.verify().ok and len(t.points) == 4
    assert {(a, b) for a, b, _ in t.constrained_edges().tolist()} == {(0, 2), (1, 2), (2, 3)}


def test_crossing_segments_split_at_their_exact_crossing():
    pts = [[0, 0], [2, 2], [0, 2], [2, 0], [5, 5], [5, 0]]
    seg = [[4, 5], [0, 1], [3, 2]]
    t = sc.triangulate_constrained(pts, seg, crossing="split", stats=True)
    assert len(t.points) == 7 and t.points[6].tolist() == [1.0, 1.0]  # exact here
    assert np.array_equal(t.points[:6], pts) and len(t.vertex_of) == 6
    assert t.stats["added_vertices"] == 1 and t.stats["vertices"] == 7
    edges = {(a, b): s for a, b, s in t.constrained_edges().tolist()}
    assert edges == {(4, 5): 0, (0, 6): 1, (1, 6): 1, (3, 6): 2, (2, 6): 2}
    assert t.verify().ok
    check_constrained_delaunay(t)


def test_split_of_many_random_crossings_verifies():
    rng = np.random.default_rng(7)
    pts = rng.random((40, 2))
    seg = rng.integers(0, 40, (25, 2))
    with pytest.raises(sc.SegmentCrossingError) as e:
        sc.triangulate_constrained(pts, seg)
    i, j = e.value.segments
    assert i < j < 25
    # the two named segments do cross: their ends on strictly opposite sides of each other
    a, b, c, d = pts[seg[i, 0]], pts[seg[i, 1]], pts[seg[j, 0]], pts[seg[j, 1]]
    assert sc.orient2d(a, b, c) * sc.orient2d(a, b, d) <= 0 and sc.orient2d(c, d, a) * sc.orient2d(c, d, b) <= 0
    t = sc.triangulate_constrained(pts, seg, crossing="split")
    assert len(t.points) > 40 and np.array_equal(t.points[:40], pts)
    assert t.verify().ok, t.verify().summary()
    check_constrained_delaunay(t)
    # every added vertex is on the boundary of at least two segments' chains
    marks = t.segment_of_halfedge
    tri = t.triangles.ravel()
    for v in range(40, len(t.points)):
        at = np.flatnonzero((tri == v) & (marks >= 0))
        back = np.flatnonzero((tri[next_edge(np.arange(len(tri)))] == v) & (marks >= 0))
        assert len(set(marks[at].tolist()) | set(marks[back].tolist())) >= 2


# ---- regions ----------------------------------------------------------------------------

def test_region_attributes_propagate_between_segments():
    rng = np.random.default_rng(3)
    pts = np.vstack([square(0, 4), [[0, 2], [4, 2]], rng.uniform(0.1, 3.9, (100, 2))])
    seg = loop(0, 4) + [[4, 5]]  # the square cut in two halves by y = 2
    regions = [[1, 1, 10.0], [3, 3, 20.0, 0.5], [2, 3.5, 30.0]]  # the third overrides the second
    t = sc.triangulate_constrained(pts, seg, regions=regions)
    c = centroids(t)
    below = c[:, 1] < 2
    assert (t.region[below] == 0).all() and (t.region[~below] == 2).all()
    assert (t.attribute[below] == 10).all() and (t.attribute[~below] == 30).all()
    assert t.attribute.dtype == np.float64 and t.region.dtype == np.int32
    assert t.verify().ok
    # no seed in the upper half: -1 and attribute 0 there; a seed outside does nothing
    t = sc.triangulate_constrained(pts, seg, regions=np.array([[1, 1, 10.0, 0], [9, 9, 5, 0]]))
    c = centroids(t)
    assert (t.region[c[:, 1] > 2] == -1).all() and (t.attribute[c[:, 1] > 2] == 0).all()
    assert (t.region[c[:, 1] < 2] == 0).all()
    # a single seed as a flat row
    t1 = sc.triangulate_constrained(pts, seg, regions=[1, 1, 10.0])
    assert np.array_equal(t1.region, t.region)


def test_regions_with_holes_and_removed_exterior():
    pts, seg, _ = ring_with_points(4, 0)
    t = sc.triangulate_constrained(pts, seg, holes=[[5, 5]], exterior="remove", regions=[[0.5, 0.5, 7]])
    assert (t.region == 0).all() and (t.attribute == 7).all()
    assert t.verify().ok


# ---- canonical -----------------------------------------------------------------------------

def permuted(pts, seg, regions, seed):
    """The same input with the points permuted, the segments shuffled and some reversed."""
    rng = np.random.default_rng(seed)
    n = len(pts)
    perm = rng.permutation(n)  # new point i is old point perm[i]
    inverse = np.empty(n, int)
    inverse[perm] = np.arange(n)
    s = inverse[np.asarray(seg)]
    flip = rng.random(len(s)) < 0.5
    s[flip] = s[flip][:, ::-1]
    order = rng.permutation(len(s))
    return pts[perm], s[order], order


def constrained_edge_coordinates(t):
    return {tuple(sorted((tuple(t.points[a]), tuple(t.points[b])))) for a, b, _ in t.constrained_edges().tolist()}


@pytest.mark.parametrize("exterior", ["keep", "remove"])
def test_permuted_input_gives_the_same_triangles(exterior):
    # a grid: cocircular ties everywhere, a diagonal segment, a hole made of grid cells
    g = np.arange(8, dtype=float)
    grid = np.stack(np.meshgrid(g, g), axis=-1).reshape(-1, 2)
    idx = lambda x, y: int(y * 8 + x)
    seg = [[idx(0, 0), idx(7, 0)], [idx(7, 0), idx(7, 7)], [idx(7, 7), idx(0, 7)], [idx(0, 7), idx(0, 0)],
           [idx(1, 1), idx(6, 6)], [idx(2, 4), idx(3, 4)], [idx(3, 4), idx(3, 5)], [idx(3, 5), idx(2, 5)],
           [idx(2, 5), idx(2, 4)], [idx(5, 1), idx(5, 3)]]
    pts = np.vstack([grid, grid[:5]])  # and duplicates
    regions = [[6.5, 0.5, 1.0], [0.5, 6.5, 2.0]]
    kw = dict(holes=[[2.5, 4.5]], regions=regions, exterior=exterior)
    t = sc.triangulate_constrained(pts, seg, **kw)
    assert t.verify().ok
    reference = coordinate_triangle_set(t.points, t.triangles)
    attrs = {tuple(sorted(map(tuple, t.points[k].tolist()))): a for k, a in zip(t.triangles, t.attribute)}
    for seed in range(4):
        p2, s2, _ = permuted(pts, seg, regions, seed)
        u = sc.triangulate_constrained(p2, s2, **kw)
        assert u.verify().ok
        assert coordinate_triangle_set(u.points, u.triangles) == reference
        assert constrained_edge_coordinates(u) == constrained_edge_coordinates(t)
        for k, a in zip(u.triangles, u.attribute):
            assert attrs[tuple(sorted(map(tuple, u.points[k].tolist())))] == a
    # the input-index triples too, mapped back through vertex_of: with the identity permutation
    # and only the segments reordered, the very same index triples
    rng = np.random.default_rng(9)
    order = rng.permutation(len(seg))
    u = sc.triangulate_constrained(pts, np.asarray(seg)[order], **kw)
    assert triangle_set(u.triangles) == triangle_set(t.triangles)


# ---- outputs, ownership, GIL ------------------------------------------------------------

def test_output_arrays_and_conventions():
    pts, seg = star_polygon(30, 11)
    t = sc.triangulate_constrained(pts, seg, exterior="remove", stats=True)
    m = len(t.triangles)
    for name in ("triangles", "halfedges", "hull", "vertex_of", "segment_of_halfedge", "region", "neighbors"):
        a = getattr(t, name)
        assert a.dtype == np.int32, name
        assert not a.flags.writeable, name
        with pytest.raises(ValueError):
            a[...] = 0
    assert t.triangles.shape == (m, 3) and t.halfedges.shape == (3 * m,)
    assert t.segment_of_halfedge.shape == (3 * m,) and t.segment_of is t.segment_of_halfedge
    assert t.neighbors.shape == (m, 3) and t.region.shape == (m,) and t.attribute.shape == (m,)
    assert t.points.dtype == np.float64 and np.array_equal(t.points, pts)
    assert t.segments.tolist() == seg and len(t) == m
    for j in range(3):
        e = 3 * np.arange(m) + (j + 1) % 3
        assert np.array_equal(t.neighbors[:, j], np.where(t.halfedges[e] < 0, -1, t.halfedges[e] // 3))
    # with the exterior removed the boundary is the polygon: its 30 segments
    boundary = np.flatnonzero(t.halfedges < 0)
    assert sorted(t.segment_of_halfedge[boundary].tolist()) == list(range(30))
    assert t.hull.tolist() == sc.triangulate(pts).hull.tolist()
    assert t.stats["input_points"] == len(pts) and t.stats["segments"] == 30
    assert t.stats["triangles"] == m and t.stats["sites"] == len(pts)
    assert sc.triangulate_constrained(pts, seg).stats is None
    assert "ConstrainedTriangulation(" in repr(t)


def test_arrays_own_the_cpp_buffers_and_outlive_the_result():
    gc.collect()
    live = core._live_results()
    pts, seg = star_polygon(30, 12)
    t = sc.triangulate_constrained(pts, seg)
    assert core._last_gil_released()
    assert core._live_results() == live + 1
    tri, marks, expect = t.triangles, t.segment_of_halfedge, t.triangles.tolist()
    assert tri.base is not None and not tri.flags.owndata  # a view, not a copy
    del t
    gc.collect()
    assert core._live_results() == live + 1  # kept alive by the arrays
    assert tri.tolist() == expect and marks.max() == 29
    del tri, marks
    gc.collect()
    assert core._live_results() == live


def test_verify_releases_the_gil_and_reports():
    pts, seg = star_polygon(20, 13)
    t = sc.triangulate_constrained(pts, seg)
    r = t.verify()
    assert core._last_gil_released()
    assert isinstance(r, sc.VerifyReport) and r and r.summary() == "ok" and r.counts == {}


# ---- bad input -------------------------------------------------------------------------

PTS = square(0, 4) + [[2, 2]]


@pytest.mark.parametrize("kwargs,message", [
    (dict(segments=[[0, 5]]), r"segments\[0\] = \(0, 5\): 5 is not a point index \(there are 5 points\)"),
    (dict(segments=[[0, 1], [2, -1]]), r"segments\[1\] = \(2, -1\): -1 is not a point index"),
    (dict(segments=[[0, 1], [2, 2**40]]), r"segments\[1\] = \(2, 1099511627776\)"),
    (dict(segments=[[0, 1.5]]), "segments: dtype float64 is not an integer type"),
    (dict(segments=[0, 1]), r"segments must have shape \(m, 2\), got \(2,\)"),
    (dict(segments=np.zeros((2, 3), int)), r"segments must have shape \(m, 2\), got \(2, 3\)"),
    (dict(segments=[[0, 1], [2]]), "segments: not an array of numbers"),
    (dict(points=[[0, 0], [1, 0], [np.nan, 1], [1, 1]]), r"points\[2\] is not finite: \(nan, 1\.0\)"),
    (dict(points=[[0, 0], [1, 0], [0, 1], [1, np.inf]]), r"points\[3\] is not finite: \(1\.0, inf\)"),
    (dict(points=np.zeros((5, 3))), r"points must have shape \(n, 2\), got \(5, 3\)"),
    (dict(points=[[0, 0], [1, 0]], segments=[[0, 1]]), "at least 3 points are needed, got 2"),
    (dict(holes=[[1, 1], [np.nan, 2]]), r"holes\[1\] is not finite: \(nan, 2\.0\)"),
    (dict(holes=[[1, 1, 1]]), r"holes must have shape \(k, 2\), got \(1, 3\)"),
    (dict(regions=[[1, 1]]), r"regions must have shape \(k, 3\) or \(k, 4\), got \(1, 2\)"),
    (dict(regions=[[1, 1, 2], [1, np.inf, 2]]), r"regions\[1\] is not finite"),
    (dict(regions=[[1, 1, 2, np.nan]]), r"regions\[0\] is not finite"),
    (dict(exterior="outside"), "exterior must be one of"),
    (dict(crossing="merge"), "crossing must be one of"),
    (dict(kernel="cgal"), "kernel must be one of"),
    (dict(algorithm="fast"), "algorithm must be one of"),
])
def test_bad_input_raises_value_error(kwargs, message):
    args = dict(points=PTS, segments=loop(0, 4))
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        sc.triangulate_constrained(args.pop("points"), args.pop("segments"), **args)


def test_keyword_only_and_the_core_checks_its_arguments():
    with pytest.raises(TypeError):
        sc.triangulate_constrained(PTS, loop(0, 4), [[2, 2]])
    p = np.array(PTS, float)
    s = np.array(loop(0, 4), np.uint32)
    h, r = np.zeros((0, 2)), np.zeros((0, 4))
    def call(*args):  # the arguments of a quality mesh: none asked for
        return core._triangulate_constrained(*args, False, 0.0, 0.0, False, -1, False)
    with pytest.raises(ValueError, match=r"segments\[0, 1\] = 7 is not a point index"):
        call(p, np.array([[0, 7]], np.uint32), h, r, 0, 0, 0, 0, True, False)
    with pytest.raises(ValueError, match="segments must be"):
        call(p, s.astype(np.int64), h, r, 0, 0, 0, 0, True, False)
    with pytest.raises(ValueError, match=r"holes\[0\] is not finite"):
        call(p, s, np.array([[np.nan, 0]]), r, 0, 0, 0, 0, True, False)
    with pytest.raises(ValueError, match="regions must be"):
        call(p, s, h, np.zeros((1, 3)), 0, 0, 0, 0, True, False)
    with pytest.raises(ValueError, match=r"points\[1\] is not finite"):
        call(np.array([[0, 0], [np.inf, 0], [0, 1]]), s[:0], h, r, 0, 0, 0, 0, True, False)
    for bad in ((9, 0, 0), (0, 9, 0), (0, 0, 9)):
        with pytest.raises(ValueError):
            call(p, s, h, r, *bad, 0, True, False)
    # the interpreter survives all of that
    assert sc.triangulate_constrained(PTS, loop(0, 4)).verify().ok
