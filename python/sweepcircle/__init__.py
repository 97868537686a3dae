# SPDX-License-Identifier: MIT
"""sweepcircle: exact geometric predicates and a robust, canonical Delaunay triangulation.

    tri = sweepcircle.triangulate(points)        # (n, 2) array-like of finite floats
    tri.triangles, tri.neighbors, tri.hull ...   # NumPy int32 arrays over the C++ buffers
    tri.verify()                                 # exact check of the result
    cdt = sweepcircle.triangulate_constrained(points, segments, holes=[[x, y]])
    cdt.triangles, cdt.segment_of_halfedge, cdt.region ...   # constrained Delaunay, exact
    sweepcircle.verify(points, triangles)        # exact check of any triangulation (scipy's...)
    sweepcircle.orient2d(a, b, c)                # exact signs (int8), broadcasting like a ufunc

Every predicate is exact for every finite double input; the triangulation is the Delaunay
triangulation of the distinct points, with cocircular ties broken by a symbolic perturbation so
that the triangles do not depend on the input order. Bad input raises ValueError naming the
first bad index.
"""

import numpy as np

from . import _sweepcircle as _core

__all__ = ["triangulate", "Triangulation", "triangulate_constrained", "ConstrainedTriangulation",
           "SegmentCrossingError", "verify", "orient", "VerifyReport", "Violation",
           "orient2d", "incircle", "orient3d", "insphere", "compare_distance"]
__version__ = "@PROJECT_VERSION@"

_KERNELS = dict(_core.KERNEL_IDS)
_ALGORITHMS = dict(_core.ALGORITHM_IDS)
_EXTERIORS = dict(_core.DOMAIN_IDS)
_CROSSINGS = dict(_core.CROSSING_IDS)
_INDEX_MAX = 2**32 - 1  # the C++ side takes uint32 indices


def _real_array(value, name):
    """value as an ndarray of a real dtype (bool, complex, object and strings are refused)."""
    try:
        a = np.asarray(value)
    except (ValueError, TypeError) as e:  # ragged nested sequences
        raise ValueError(f"{name}: not an array of numbers ({e})") from None
    if a.dtype.kind not in "fiu":
        raise ValueError(f"{name}: dtype {a.dtype} is not a real number type "
                         "(float or integer expected)")
    if a.dtype.kind == "f" and a.dtype.itemsize > 8:
        raise ValueError(f"{name}: dtype {a.dtype} does not fit float64 exactly")
    return a


def _as_float64(a, name):
    """a converted to float64 (once); integers must convert exactly."""
    if a.dtype == np.float64:
        return a
    f = a.astype(np.float64)
    if a.dtype.kind in "iu" and a.dtype.itemsize > 4:
        # int64 beyond 2**53 would be rounded: the geometry would not be the caller's.
        inexact = np.flatnonzero(f.astype(a.dtype, casting="unsafe").ravel() != a.ravel())
        if inexact.size:
            idx = np.unravel_index(inexact[0], a.shape)
            raise ValueError(f"{name}{list(idx)} = {a[idx]} is not exactly representable as float64")
    return f


def _points2(points, name="points"):
    a = _real_array(points, name)
    if a.ndim != 2 or a.shape[1] != 2:
        raise ValueError(f"{name} must have shape (n, 2), got {a.shape}")
    return _as_float64(a, name)


def _first_nonfinite(a, name):
    bad = np.flatnonzero(~np.isfinite(a).all(axis=-1).ravel())
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"{name}[{i}] is not finite: {tuple(a[i].tolist())}")


class Violation:
    """One thing wrong with a triangulation: kind (a name such as 'not_delaunay'), message
    (human-readable, naming the indices) and indices (the points, triangles or half-edges)."""

    __slots__ = ("kind", "message", "indices")

    def __init__(self, kind, message, indices):
        self.kind, self.message, self.indices = kind, message, tuple(indices)

    def __repr__(self):
        return f"Violation({self.kind!r}, {self.message!r}, {self.indices!r})"


class VerifyReport:
    """The result of an exact verification. True when the triangulation is valid.

    ok          bool
    violations  list of Violation (at most 20 stored per kind)
    counts      {kind: number found} for every kind found (all of them counted)
    summary()   one line per violation ('ok' when none)
    """

    def __init__(self, raw):
        violations, counts, summary = raw
        self.violations = [Violation(*v) for v in violations]
        self.counts = dict(counts)
        self._summary = summary
        self.ok = not self.violations

    def __bool__(self):
        return self.ok

    def summary(self):
        return self._summary.rstrip("\n")

    __str__ = summary

    def __repr__(self):
        if self.ok:
            return "VerifyReport(ok)"
        return f"VerifyReport(not ok: {self.counts})"


class Triangulation:
    """The result of triangulate(). Its arrays are read-only views of the C++ buffers.

    points     (n, 2) float64, the points triangulated (a copy of the input)
    triangles  (m, 3) int32, input indices, counter-clockwise
    halfedges  (3m,) int32: halfedges[e] is the half-edge opposite e, -1 on the hull; half-edge
               3t + k runs from triangles[t, k] to triangles[t, (k + 1) % 3]
    neighbors  (m, 3) int32, scipy's convention: neighbors[t, j] is the triangle opposite vertex
               triangles[t, j], -1 on the hull
    hull       (h,) int32, counter-clockwise; every point on a hull edge is a vertex. All points
               collinear (no triangles): the distinct points in order along the line
    vertex_of  (n,) int32: vertex_of[i] is i, or the smallest index with the same coordinates
               (duplicates are merged; triangles use only such indices)
    stats      dict of the algorithm's statistics when triangulate(stats=True), else None
    """

    def __init__(self, result, kernel, algorithm):
        self._result = result
        (self.points, self.triangles, self.halfedges, self.hull, self.vertex_of,
         self.neighbors) = result.arrays()
        self.stats = result.stats()
        self.kernel = kernel
        self.algorithm = algorithm

    def verify(self):
        """Checks exactly that this is the Delaunay triangulation of the points (also the hull
        and vertex_of); returns a VerifyReport."""
        return VerifyReport(self._result.verify())

    def __len__(self):
        return len(self.triangles)

    def __repr__(self):
        return (f"Triangulation({len(self.points)} points, {len(self.triangles)} triangles, "
                f"{len(self.hull)} hull vertices, kernel={self.kernel!r})")


def triangulate(points, *, kernel="adaptive", algorithm="auto", stats=False):
    """The Delaunay triangulation of points, an (n, 2) array-like of finite numbers (n >= 3).

    kernel     'adaptive' (exact, the default), 'exact' (exact rational arithmetic throughout,
               slow; an oracle) or 'float' (plain floating point: fast, not robust, may raise
               RuntimeError or return an invalid mesh on degenerate input)
    algorithm  'auto' (the sweep under a work budget, switching to randomised incremental
               insertion when it is exceeded), 'sweep' or 'incremental'; the triangles are the
               same whichever runs
    stats      collect the algorithm's statistics into Triangulation.stats

    The points are converted to float64 once and copied; the GIL is released while the C++
    code runs. Raises ValueError for a wrong shape or dtype, fewer than 3 points, or a NaN or
    infinite coordinate (naming its index).
    """
    if kernel not in _KERNELS:
        raise ValueError(f"kernel must be one of {sorted(_KERNELS)}, got {kernel!r}")
    if algorithm not in _ALGORITHMS:
        raise ValueError(f"algorithm must be one of {sorted(_ALGORITHMS)}, got {algorithm!r}")
    p = _points2(points)
    if len(p) < 3:
        raise ValueError(f"points: at least 3 points are needed, got {len(p)}")
    result = _core._triangulate(p, _KERNELS[kernel], _ALGORITHMS[algorithm], bool(stats))
    return Triangulation(result, kernel, algorithm)


# ---- constrained Delaunay triangulation -----------------------------------------------------

class SegmentCrossingError(ValueError):
    """Two segments' interiors cross (triangulate_constrained with crossing='reject').
    segments: the two segment indices (first < second)."""

    def __init__(self, message, first, second):
        super().__init__(message)
        self.segments = (int(first), int(second))


class ConstrainedTriangulation:
    """The result of triangulate_constrained(). Its arrays are read-only views of the C++ buffers.

    points     (N, 2) float64: every vertex, the n input points first (a copy), then the
               vertices added where crossing='split' split crossing segments (N == n otherwise)
    triangles  (t, 3) int32, vertex indices (into points), counter-clockwise: the triangles of
               the domain only (see triangulate_constrained's exterior and holes)
    halfedges  (3t,) int32: halfedges[e] is the half-edge opposite e, -1 on the domain's
               boundary (the hull, or a segment bounding an eaten exterior or hole); half-edge
               3k + j runs from triangles[k, j] to triangles[k, (j + 1) % 3]
    segment_of_halfedge  (3t,) int32: the smallest index of the input segments half-edge e lies
               on, -1 for an unconstrained edge (the same on both sides of an edge)
    neighbors  (t, 3) int32, scipy's convention: neighbors[k, j] is the triangle opposite vertex
               triangles[k, j], -1 across the domain's boundary
    region     (t,) int32: the index (into regions) of the region seed whose region holds the
               triangle, -1 for none
    attribute  (t,) float64: that seed's attribute, 0 outside every region (Triangle's -A)
    hull       (h,) int32: the convex hull of all vertices, counter-clockwise (also when the
               exterior was removed: the domain's boundary is where halfedges == -1)
    vertex_of  (n,) int32: vertex_of[i] is i, or the smallest input index with the same
               coordinates (duplicates are merged; triangles and segments use such indices)
    segments   (m, 2) the segments as given (int64)
    stats      dict when triangulate_constrained(stats=True) (the initial Delaunay
               triangulation's statistics, and counts of points, vertices, segments,
               triangles), else None
    quality    dict when a quality mesh was asked for (min_angle, max_area, region_areas):
               steiner_on_segments, steiner_interior, min_angle, max_angle (degrees), min_area,
               max_area, angle_histogram (18 bins of 10 degrees, as Triangle's -V), budget_reached,
               reported (a list of (triangle, reason) for the triangles left missing a bound:
               'small_input_angle', 'boundary_protected', 'budget_reached',
               'hull_edge_unsplittable', 'insertion_refused'), summary (Triangle -V style text);
               else None
    """

    def __init__(self, result, segments, options):
        self._result = result
        (self.points, self.triangles, self.halfedges, self.hull, self.vertex_of,
         self.segment_of_halfedge, self.region, self.attribute, self.neighbors) = result.arrays()
        self.segments = segments
        self.stats = result.stats()
        self.quality = result.quality()
        self.options = options
        self.kernel = options["kernel"]

    @property
    def segment_of(self):
        """The same array as segment_of_halfedge (the C++ name)."""
        return self.segment_of_halfedge

    def constrained_edges(self):
        """(k, 3) int64 rows (a, b, segment): every output edge lying on an input segment once,
        a < b vertex indices, segment the smallest index of the input segments it lies on."""
        e = np.flatnonzero(self.segment_of_halfedge >= 0)
        he = self.halfedges[e]
        e = e[(he < 0) | (he > e)]  # each edge once
        tri = self.triangles.ravel()
        a = tri[e].astype(np.int64)
        b = tri[np.where(e % 3 == 2, e - 2, e + 1)].astype(np.int64)
        out = np.stack([np.minimum(a, b), np.maximum(a, b), self.segment_of_halfedge[e]], axis=1)
        return out[np.lexsort((out[:, 1], out[:, 0]))]

    def verify(self):
        """Checks exactly (the C++ verify_constrained) that this is the constrained Delaunay
        triangulation of the vertices and segments with the domain asked for: the triangulation,
        every segment a chain of marked edges, every unconstrained edge locally Delaunay, the
        domain's boundary made of segments (and hull edges), no hole seed inside a triangle,
        regions constant between segments. Returns a VerifyReport."""
        return VerifyReport(self._result.verify())

    def __len__(self):
        return len(self.triangles)

    def __repr__(self):
        return (f"ConstrainedTriangulation({len(self.vertex_of)} points, {len(self.segments)} "
                f"segments, {len(self.points)} vertices, {len(self.triangles)} triangles, "
                f"exterior={self.options['exterior']!r}, kernel={self.kernel!r})")


def _segments(segments, n):
    a = _real_array(segments, "segments")
    if a.size == 0 and a.ndim <= 2 and (a.ndim < 2 or a.shape[1] in (0, 2)):
        a = np.zeros((0, 2), dtype=np.int64)  # [] and the like: no segments
    if a.dtype.kind not in "iu":
        raise ValueError(f"segments: dtype {a.dtype} is not an integer type")
    if a.ndim != 2 or a.shape[1] != 2:
        raise ValueError(f"segments must have shape (m, 2), got {a.shape}")
    if a.size:
        bad = (a < 0) | (a >= n)
        if bad.any():
            i, j = (int(v) for v in np.argwhere(bad)[0])
            raise ValueError(f"segments[{i}] = ({a[i, 0]}, {a[i, 1]}): {a[i, j]} is not a point index "
                             f"(there are {n} points)")
    return np.ascontiguousarray(a, dtype=np.uint32), np.array(a, dtype=np.int64)


def _seeds(value, name, widths):
    if value is None:
        return np.zeros((0, widths[-1]))
    if isinstance(value, (list, tuple)) and len(widths) > 1 and all(
            isinstance(row, (list, tuple)) and len(row) in widths for row in value):
        # rows of different widths, e.g. [(x, y, attribute), (x, y, attribute, max_area)]
        value = [tuple(row) + (0,) * (widths[-1] - len(row)) for row in value]
    a = _real_array(value, name)
    if a.size == 0 and a.ndim <= 2:
        return np.zeros((0, widths[-1]))
    if a.ndim == 1 and a.shape[0] in widths:
        a = a.reshape(1, -1)  # a single seed
    if a.ndim != 2 or a.shape[1] not in widths:
        shapes = " or ".join(f"(k, {w})" for w in widths)
        raise ValueError(f"{name} must have shape {shapes}, got {a.shape}")
    a = _as_float64(a, name)
    bad = np.flatnonzero(~np.isfinite(a).all(axis=1))
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"{name}[{i}] is not finite: {tuple(a[i].tolist())}")
    if a.shape[1] < widths[-1]:
        a = np.hstack([a, np.zeros((len(a), widths[-1] - a.shape[1]))])
    return np.ascontiguousarray(a)


def triangulate_constrained(points, segments, *, holes=None, regions=None, exterior="keep",
                            crossing="reject", kernel="adaptive", algorithm="auto",
                            canonical=True, stats=False, min_angle=None, max_area=None,
                            region_areas=False, max_steiner=None, protect_boundary=False):
    """The constrained Delaunay triangulation of a planar straight-line graph.

    points     (n, 2) array-like of finite numbers (n >= 3); exact duplicates are merged
               (vertex_of), segments follow the merge
    segments   (m, 2) array-like of integer point indices: the edges that must appear. Either
               direction, any order; a point on a segment's interior splits it, collinear
               overlapping segments merge, zero-length segments are ignored
    holes      (k, 2) hole seeds (Triangle's holes): the triangles connected to the one holding
               a seed, without crossing a segment, are removed (a seed outside every triangle
               does nothing)
    regions    (r, 3) or (r, 4) rows x, y, attribute[, max_area] (Triangle's regional
               attributes): the triangles connected to the one holding (x, y) without crossing a
               segment get region index i and the attribute; a later seed overrides an earlier
               one on the same region. max_area is carried for refinement, not used here
    exterior   'keep' (the default, as CGAL: the whole convex hull), 'remove' (Triangle's -p:
               triangles reachable from a hull edge that is not a segment, without crossing a
               segment, are removed) or 'even_odd' (the triangles an even number of segments
               away from the outside are removed: the exterior, holes of nested outlines...);
               holes are removed in every case
    crossing   'reject' (the default): two segments whose interiors cross raise
               SegmentCrossingError (a ValueError) naming both segment indices; 'split': their
               crossing point, computed exactly and rounded to the nearest double, is added as
               a vertex (after the inputs in points) and both segments run through it; not
               canonical (the result depends on the segments' order)
    kernel     'adaptive', 'exact' or 'float', as triangulate()
    algorithm  the initial Delaunay triangulation's: 'auto', 'sweep' or 'incremental'
    canonical  break cocircular ties by symbolic perturbation (the default), so that the
               triangles do not depend on the order of the points or segments
    stats      collect statistics into ConstrainedTriangulation.stats

    A quality mesh (Delaunay refinement, the C++ refine(); Triangle's -q, -a, -S, -Y) when any of
    min_angle, max_area, region_areas is given:
    min_angle  no angle below this many degrees (0 to 60; refinement terminates up to 20.7 and
               in practice up to about 33); without it, no angle bound (Triangle's -a alone)
    max_area   no triangle larger than this (> 0)
    region_areas  each region seed's max_area (its 4th column, > 0) bounds its region's triangles
    max_steiner   the most points refinement may add (an int >= 0; triangles still bad then are
               reported); protect_boundary: no point added on the domain's boundary (-Y)
    The added points follow the inputs in points; ConstrainedTriangulation.quality says what
    refinement did (None without it).

    Returns a ConstrainedTriangulation. The input is converted and checked once and copied; the
    GIL is released while the C++ code runs. Raises ValueError for a wrong shape or dtype,
    fewer than 3 points, a NaN or infinite coordinate (naming the point, hole or region), a
    segment naming a negative or too large point index (naming the segment).
    """
    for name, value, table in (("exterior", exterior, _EXTERIORS), ("crossing", crossing, _CROSSINGS),
                               ("kernel", kernel, _KERNELS), ("algorithm", algorithm, _ALGORITHMS)):
        if not isinstance(value, str) or value not in table:
            raise ValueError(f"{name} must be one of {sorted(table)}, got {value!r}")
    p = _points2(points)
    if len(p) < 3:
        raise ValueError(f"points: at least 3 points are needed, got {len(p)}")
    _first_nonfinite(p, "points")
    s, given = _segments(segments, len(p))
    h = _seeds(holes, "holes", (2,))
    r = _seeds(regions, "regions", (3, 4))
    refine = min_angle is not None or max_area is not None or bool(region_areas)
    angle = _quality_number(min_angle, "min_angle", 0.0, lambda v: 0 <= v <= 60,
                            "from 0 to 60 degrees")
    area = _quality_number(max_area, "max_area", 0.0, lambda v: v > 0, "greater than 0")
    if max_steiner is not None and (isinstance(max_steiner, bool) or not isinstance(max_steiner, (int, np.integer))
                                    or max_steiner < 0):
        raise ValueError(f"max_steiner must be an int >= 0, got {max_steiner!r}")
    if not refine and (max_steiner is not None or protect_boundary):
        raise ValueError("max_steiner and protect_boundary apply to a quality mesh: give min_angle, max_area "
                         "or region_areas too")
    result = _core._triangulate_constrained(p, s, h, r, _EXTERIORS[exterior], _CROSSINGS[crossing],
                                            _KERNELS[kernel], _ALGORITHMS[algorithm],
                                            bool(canonical), bool(stats), refine, angle, area,
                                            bool(region_areas), -1 if max_steiner is None else int(max_steiner),
                                            bool(protect_boundary))
    given.setflags(write=False)
    options = dict(exterior=exterior, crossing=crossing, kernel=kernel, algorithm=algorithm,
                   canonical=bool(canonical), holes=h[:, :2], regions=r)
    return ConstrainedTriangulation(result, given, options)


def _quality_number(value, name, default, ok, what):
    if value is None:
        return default
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ValueError(f"{name} must be a number {what}, got {value!r}")
    v = float(value)
    if not np.isfinite(v) or not ok(v):
        raise ValueError(f"{name} must be {what}, got {value!r}")
    return v


def _index_array(value, name, width):
    a = _real_array(value, name)
    if a.dtype.kind not in "iu":
        raise ValueError(f"{name}: dtype {a.dtype} is not an integer type")
    if a.ndim != 2 or a.shape[1] != width:
        raise ValueError(f"{name} must have shape (m, {width}), got {a.shape}")
    if a.size:
        low, high = int(a.min()), int(a.max())
        if low < 0 or high > _INDEX_MAX:
            bad = np.argwhere((a < 0) | (a > _INDEX_MAX))[0]
            raise ValueError(f"{name}[{bad[0]}, {bad[1]}] = {a[tuple(bad)]} is not a point index")
    return np.ascontiguousarray(a, dtype=np.uint32)


def verify(points, triangles, halfedges=None):
    """Checks exactly that triangles ((m, 3) integer point indices, counter-clockwise) is the
    Delaunay triangulation of points ((n, 2)); works on any program's output, e.g. scipy's
    Delaunay(points).simplices (pass orient(points, simplices) first if they are not all
    counter-clockwise). halfedges ((3m,) opposite half-edges, -1 on the hull) is checked too
    when given. Returns a VerifyReport saying what is wrong and where; NaN or infinite
    coordinates are reported there (non_finite_point), not raised."""
    p = _points2(points)
    t = _index_array(triangles, "triangles", 3)
    h = None
    if halfedges is not None:
        ha = _real_array(halfedges, "halfedges")
        if ha.dtype.kind not in "iu" or ha.ndim != 1 or len(ha) != 3 * len(t):
            raise ValueError(f"halfedges must be a 1-D integer array of length {3 * len(t)}")
        if ha.size and int(ha.max()) >= _INDEX_MAX:
            e = int(np.argmax(ha))
            raise ValueError(f"halfedges[{e}] = {ha[e]} is not a half-edge index")
        h = np.where(ha < 0, _INDEX_MAX, ha).astype(np.uint32)
    return VerifyReport(_core._verify(p, t, h))


def orient(points, triangles):
    """triangles ((m, 3) indices) with every clockwise triangle's last two vertices swapped, so
    all are counter-clockwise (degenerate ones are left as they are); for programs such as
    scipy.spatial.Delaunay whose simplices have no fixed orientation."""
    p = _points2(points)
    t = np.array(_index_array(triangles, "triangles", 3), dtype=np.int64)
    if len(t) == 0:
        return t
    _first_nonfinite(p, "points")
    s = orient2d(p[t[:, 0]], p[t[:, 1]], p[t[:, 2]])
    cw = s < 0
    t[cw, 1], t[cw, 2] = t[cw, 2].copy(), t[cw, 1].copy()
    return t


# ---- vectorised predicates ----------------------------------------------------------------

def _predicate(core, dim, names, args):
    arrays = []
    for name, value in zip(names, args):
        a = _real_array(value, name)
        if a.ndim == 0 or a.shape[-1] != dim:
            raise ValueError(f"{name} must have shape (..., {dim}), got {a.shape}")
        arrays.append(_as_float64(a, name))
    try:
        shape = np.broadcast_shapes(*(a.shape[:-1] for a in arrays))
    except ValueError:
        raise ValueError("arguments do not broadcast together: "
                         + ", ".join(f"{n} {a.shape}" for n, a in zip(names, arrays))) from None
    views = [np.broadcast_to(a, shape + (dim,)) for a in arrays]
    out = np.empty(shape, dtype=np.int8)
    flat, arg = core(views, out)
    if flat >= 0:
        a = arrays[arg]
        full = np.unravel_index(flat, shape) if shape else ()
        lead = a.shape[:-1]  # the argument's own index: broadcast axes read index 0
        own = tuple(0 if n == 1 else i for i, n in zip(full[len(full) - len(lead):], lead))
        where = "".join(f"[{i}]" for i in own)
        raise ValueError(f"{names[arg]}{where} is not finite: {tuple(a[own].tolist())}")
    return out[()] if out.ndim == 0 else out


def orient2d(a, b, c):
    """Sign of the turn a -> b -> c: 1 counter-clockwise, -1 clockwise, 0 collinear. Exact.
    Arguments (..., 2) broadcast together; the result is int8 of the broadcast shape (an
    np.int8 scalar for single points)."""
    return _predicate(_core._orient2d, 2, ("a", "b", "c"), (a, b, c))


def incircle(a, b, c, d):
    """1 when d is inside the circle through counter-clockwise a, b, c; 0 on it; -1 outside
    (signs reversed when a, b, c are clockwise). Exact; broadcasting as orient2d."""
    return _predicate(_core._incircle, 2, ("a", "b", "c", "d"), (a, b, c, d))


def compare_distance(o, p, q):
    """sign(|p - o|^2 - |q - o|^2): 1 when p is farther from o than q. Exact; broadcasting as
    orient2d."""
    return _predicate(_core._compare_distance, 2, ("o", "p", "q"), (o, p, q))


def orient3d(a, b, c, d):
    """1 when d lies below the plane through a, b, c (counter-clockwise seen from above), -1
    above, 0 coplanar. Exact; arguments (..., 3), broadcasting as orient2d."""
    return _predicate(_core._orient3d, 3, ("a", "b", "c", "d"), (a, b, c, d))


def insphere(a, b, c, d, e):
    """1 when e is inside the sphere through a, b, c, d (with orient3d(a, b, c, d) > 0), 0 on
    it, -1 outside. Exact; arguments (..., 3), broadcasting as orient2d."""
    return _predicate(_core._insphere, 3, ("a", "b", "c", "d", "e"), (a, b, c, d, e))
