# SPDX-License-Identifier: MIT
"""triangulate_constrained() with a quality mesh (min_angle, max_area, region_areas, max_steiner,
protect_boundary): the C++ refine() on the constrained triangulation. Each result is checked by
the exact verifier and, independently here, by its angles and areas."""
import numpy as np
import pytest

import sweepcircle as sc


def plate():
    """A 4 x 2 plate with a square hole, and one interior point."""
    pts = [[0, 0], [4, 0], [4, 2], [0, 2], [1.5, 0.5], [2.5, 0.5], [2.5, 1.5], [1.5, 1.5], [3.3, 1.1]]
    seg = [[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4]]
    return pts, seg


def angles_and_areas(t):
    p = t.points[t.triangles]
    a, b, c = p[:, 0], p[:, 1], p[:, 2]

    def angle(u, v, w):  # at u
        x, y = v - u, w - u
        cos = (x * y).sum(axis=1) / np.sqrt((x * x).sum(axis=1) * (y * y).sum(axis=1))
        return np.degrees(np.arccos(np.clip(cos, -1, 1)))

    angles = np.stack([angle(a, b, c), angle(b, c, a), angle(c, a, b)], axis=1)
    area = 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))
    return angles.min(axis=1), area


def reported_triangles(t):
    return {k for k, _ in t.quality["reported"]}


def test_min_angle_and_max_area_are_met_or_reported():
    pts, seg = plate()
    t = sc.triangulate_constrained(pts, seg, holes=[[2, 1]], exterior="remove", min_angle=28, max_area=0.01)
    assert t.verify().ok, t.verify()
    smallest, area = angles_and_areas(t)
    assert (area > 0).all()
    bad = set(np.flatnonzero((smallest < 28 - 1e-9) | (area > 0.01 * (1 + 1e-12))).tolist())
    assert bad <= reported_triangles(t)
    q = t.quality
    assert len(t.points) == len(pts) + q["steiner_on_segments"] + q["steiner_interior"]
    assert q["steiner_interior"] > 0 and q["steiner_on_segments"] > 0
    assert len(t.triangles) > 400  # 8 units of area at 0.01 each
    assert q["min_angle"] == pytest.approx(smallest.min(), abs=1e-6)
    assert sum(q["angle_histogram"]) == 3 * len(t.triangles)
    assert "angle" in q["summary"].lower()
    # The hole stays empty: no triangle's centroid inside it.
    c = t.points[t.triangles].mean(axis=1)
    assert not ((c[:, 0] > 1.5) & (c[:, 0] < 2.5) & (c[:, 1] > 0.5) & (c[:, 1] < 1.5)).any()


def test_no_quality_option_means_no_refinement():
    pts, seg = plate()
    t = sc.triangulate_constrained(pts, seg, exterior="remove")
    assert t.verify().ok
    assert t.quality is None
    assert len(t.points) == len(pts)


def test_region_areas_bound_each_region():
    pts, seg = plate()
    regions = [[0.5, 0.5, 1, 0.02], [3.5, 1.8, 2, 0.02]]  # the same region twice: the later wins
    t = sc.triangulate_constrained(pts, seg, holes=[[2, 1]], regions=regions, exterior="remove", region_areas=True)
    assert t.verify().ok
    _, area = angles_and_areas(t)
    assert (area <= 0.02 * (1 + 1e-12)).all()
    assert (t.attribute == 2).all()


def test_steiner_budget_and_protected_boundary():
    pts, seg = plate()
    t = sc.triangulate_constrained(pts, seg, exterior="remove", min_angle=30, max_area=0.001, max_steiner=10)
    assert t.verify().ok
    assert len(t.points) - len(pts) <= 10
    assert t.quality["budget_reached"]
    assert any(reason == "budget_reached" for _, reason in t.quality["reported"])
    t0 = sc.triangulate_constrained(pts, seg, exterior="remove", max_area=0.05, max_steiner=0)
    assert t0.verify().ok
    assert len(t0.points) == len(pts)
    p = sc.triangulate_constrained(pts, seg, exterior="remove", max_area=0.05, protect_boundary=True)
    assert p.verify().ok
    boundary = p.points[len(pts):]
    on_outline = (boundary[:, 0] == 0) | (boundary[:, 0] == 4) | (boundary[:, 1] == 0) | (boundary[:, 1] == 2)
    assert not on_outline.any()  # no Steiner point on the domain's boundary


@pytest.mark.parametrize("kwargs, message", [
    (dict(min_angle=61), "min_angle"),
    (dict(min_angle=-1), "min_angle"),
    (dict(min_angle=float("nan")), "min_angle"),
    (dict(min_angle="30"), "min_angle"),
    (dict(max_area=0), "max_area"),
    (dict(max_area=-1.0), "max_area"),
    (dict(max_area=float("inf")), "max_area"),
    (dict(max_area=0.1, max_steiner=-1), "max_steiner"),
    (dict(max_area=0.1, max_steiner=2.5), "max_steiner"),
    (dict(max_steiner=5), "quality mesh"),
    (dict(protect_boundary=True), "quality mesh"),
])
def test_bad_quality_options_are_value_errors(kwargs, message):
    pts, seg = plate()
    with pytest.raises(ValueError, match=message):
        sc.triangulate_constrained(pts, seg, **kwargs)


def test_the_core_checks_the_quality_bounds():
    from sweepcircle import _sweepcircle as core
    pts, seg = plate()
    p, s = np.array(pts, float), np.array(seg, np.uint32)
    h, r = np.zeros((0, 2)), np.zeros((0, 4))
    for angle, area in ((61.0, 0.0), (-1.0, 0.0), (float("nan"), 0.0), (20.0, float("inf"))):
        with pytest.raises(ValueError, match="quality"):
            core._triangulate_constrained(p, s, h, r, 1, 0, 0, 0, True, False, True, angle, area, False, -1, False)
