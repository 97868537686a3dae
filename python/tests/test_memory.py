# SPDX-License-Identifier: MIT
"""Ownership and leaks: the C++ results live exactly as long as a view of them, reference
counts of the inputs are unchanged, and a loop allocates nothing that stays (tracemalloc)."""
import gc
import sys
import tracemalloc

import numpy as np

import sweepcircle as sc
from sweepcircle import _sweepcircle as core


def test_results_freed_when_the_last_view_goes():
    gc.collect()
    base = core._live_results()
    t = sc.triangulate(np.random.default_rng(1).random((1000, 2)))
    assert core._live_results() == base + 1
    triangles, hull = t.triangles, t.hull
    del t
    gc.collect()
    assert core._live_results() == base + 1  # kept alive by the views
    assert triangles.shape[1] == 3 and triangles.max() < 1000 and len(hull) > 2
    del triangles
    assert core._live_results() == base + 1
    del hull
    assert core._live_results() == base


def test_input_reference_counts_unchanged():
    p = np.random.default_rng(2).random((500, 2))
    lst = p.tolist()
    before = sys.getrefcount(p), sys.getrefcount(lst)
    for _ in range(20):
        t = sc.triangulate(p)
        sc.triangulate(lst)
        sc.verify(p, t.triangles)
        sc.orient2d(p[:-2], p[1:-1], p[2:])
        try:
            sc.triangulate(np.vstack([p, [[np.nan, 0]]]))
        except ValueError:
            pass
    del t
    gc.collect()
    assert (sys.getrefcount(p), sys.getrefcount(lst)) == before


def test_no_growth_over_a_loop():
    p = np.random.default_rng(3).random((2000, 2))
    gc.collect()
    base = core._live_results()

    def work():
        t = sc.triangulate(p, stats=True)
        r = t.verify()
        s = sc.incircle(p[:-3], p[1:-2], p[2:-1], p[3:])
        assert r.ok and len(s) == 1997
        try:
            sc.triangulate([[0, 0], [1, 0], [np.inf, 0]])
        except ValueError:
            pass

    for _ in range(5):  # warm up caches (interned strings, pybind11 type info)
        work()
    tracemalloc.start()
    gc.collect()
    first = tracemalloc.take_snapshot()
    for _ in range(200):
        work()
    gc.collect()
    grown = sum(s.size_diff for s in tracemalloc.take_snapshot().compare_to(first, "filename"))
    tracemalloc.stop()
    # tracemalloc sees the Python side (objects, NumPy's buffers): one Triangulation kept per
    # iteration would be ~1.1 MiB over 200 (checked by hand); _live_results() counts the C++ side
    assert grown < 64 * 1024, f"{grown} bytes kept over 200 iterations"
    assert core._live_results() == base


def test_constrained_no_growth_over_a_loop():
    rng = np.random.default_rng(4)
    p = np.vstack([[[0, 0], [10, 0], [10, 10], [0, 10], [4, 4], [6, 4], [6, 6], [4, 6]],
                   rng.uniform(0, 10, (1000, 2))])
    seg = [[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4]]
    gc.collect()
    base = core._live_results()

    def work():
        t = sc.triangulate_constrained(p, seg, holes=[[5, 5]], regions=[[1, 1, 2.0]], stats=True)
        assert t.verify().ok and len(t.constrained_edges()) >= 8
        for bad in (dict(segments=[[0, 1], [2, 3], [1, 3], [0, 2]]),  # crossing diagonals
                    dict(segments=[[0, 5000]])):
            try:
                sc.triangulate_constrained(p, **bad)
            except ValueError:
                pass

    for _ in range(5):
        work()
    tracemalloc.start()
    gc.collect()
    first = tracemalloc.take_snapshot()
    for _ in range(100):
        work()
    gc.collect()
    grown = sum(s.size_diff for s in tracemalloc.take_snapshot().compare_to(first, "filename"))
    tracemalloc.stop()
    assert grown < 64 * 1024, f"{grown} bytes kept over 100 iterations"
    assert core._live_results() == base
