# SPDX-License-Identifier: MIT
"""triangulate_constrained() against the C++ program: the same planar straight-line graph as a
Triangle .poly file through `sweepcircle triangulate X.poly` (SWEEPCIRCLE_CLI, set by ctest)
must give the same triangles, attributes and added vertices as the Python binding."""
import os
import pathlib
import subprocess

import numpy as np
import pytest

import sweepcircle as sc
from conftest import coordinate_triangle_set, read_node


def cli():
    path = os.environ.get("SWEEPCIRCLE_CLI")
    assert path, "SWEEPCIRCLE_CLI (the sweepcircle program) is not set; run under ctest"
    assert pathlib.Path(path).is_file(), f"{path} is missing: build the 'sweepcircle' target"
    return path


def write_poly(path, points, segments, holes=(), regions=()):
    lines = [f"{len(points)} 2 0 0"]
    lines += [f"{i} {x!r} {y!r}" for i, (x, y) in enumerate(np.asarray(points, float).tolist())]
    lines.append(f"{len(segments)} 0")
    lines += [f"{i} {a} {b}" for i, (a, b) in enumerate(np.asarray(segments).tolist())]
    lines.append(f"{len(holes)}")
    lines += [f"{i} {x!r} {y!r}" for i, (x, y) in enumerate(np.asarray(holes, float).reshape(-1, 2).tolist())]
    lines.append(f"{len(regions)}")
    lines += [f"{i} {' '.join(repr(v) for v in r)}" for i, r in enumerate(np.asarray(regions, float).tolist())]
    path.write_text("\n".join(lines) + "\n")


def read_ele(path):
    rows = [line.split("#", 1)[0].split() for line in path.read_text().splitlines()]
    rows = [r for r in rows if r]
    count, corners, attributes = map(int, rows[0])
    assert corners == 3 and len(rows) == 1 + count
    body = np.array([[float(v) for v in r] for r in rows[1:]]).reshape(count, 4 + attributes)
    return body[:, 1:4].astype(np.int64), body[:, 4:]


def run_cli(tmp_path, name, points, segments, holes=(), regions=(), flags=()):
    poly = tmp_path / f"{name}.poly"
    write_poly(poly, points, segments, holes, regions)
    out = tmp_path / f"{name}.ele"
    done = subprocess.run([cli(), "triangulate", str(poly), "--verify", "-o", str(out), *flags],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    triangles, attributes = read_ele(out)
    node = tmp_path / f"{name}.node"  # written when vertices were added
    vertices = read_node(node) if node.exists() else np.asarray(points, float)
    return vertices, triangles, attributes


def graph(seed):
    """An outer polygon with a hole, an inner outline (its own region), random points and two
    region seeds."""
    rng = np.random.default_rng(seed)
    angle = np.sort(rng.uniform(0, 2 * np.pi, 40))
    outer = np.stack([np.cos(angle), np.sin(angle)], 1) * rng.uniform(3, 4, (40, 1))
    hole = np.array([[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]])
    inside = rng.uniform(-2, 2, (200, 2))
    inside = inside[np.abs(inside).max(axis=1) > 0.6]
    island = np.array([[1.5, -0.5], [2.5, -0.5], [2.5, 0.5], [1.5, 0.5]])
    pts = np.vstack([outer, hole, island, inside])
    seg = ([[i, (i + 1) % 40] for i in range(40)] + [[40 + i, 40 + (i + 1) % 4] for i in range(4)]
           + [[44 + i, 44 + (i + 1) % 4] for i in range(4)])
    return pts, np.array(seg), [[0, 0]], [[2.0, 0.0, 1.5, 0.0], [-2.0, 0.0, -3.0, 0.25]]


@pytest.mark.parametrize("exterior,flags", [("remove", []), ("keep", ["-c"]), ("even_odd", ["--even-odd"])])
@pytest.mark.parametrize("seed", [1, 2])
def test_the_same_triangles_and_attributes_as_the_program(tmp_path, exterior, flags, seed):
    pts, seg, holes, regions = graph(seed)
    t = sc.triangulate_constrained(pts, seg, holes=holes, regions=regions, exterior=exterior)
    assert t.verify().ok
    vertices, triangles, attributes = run_cli(tmp_path, f"g{seed}", pts, seg, holes, regions, flags)
    assert np.array_equal(vertices, t.points)
    assert coordinate_triangle_set(vertices, triangles) == coordinate_triangle_set(t.points, t.triangles)
    # attributes by triangle (as its coordinate triple): the program's -A column
    ours = {tuple(sorted(map(tuple, t.points[k].tolist()))): a for k, a in zip(t.triangles, t.attribute)}
    theirs = {tuple(sorted(map(tuple, vertices[k].tolist()))): a for k, a in zip(triangles, attributes[:, 0])}
    assert ours == theirs
    # both regions are there (the test is not empty); keep: the exterior between the outline and
    # the hull, in no region (0); even-odd: the island is at depth 2, eaten
    expect = {"remove": {1.5, -3.0}, "keep": {1.5, -3.0, 0.0}, "even_odd": {-3.0}}[exterior]
    assert set(ours.values()) == expect


def test_the_same_split_vertices_as_the_program(tmp_path):
    rng = np.random.default_rng(21)
    pts = rng.random((30, 2))
    seg = rng.integers(0, 30, (15, 2))
    seg = seg[seg[:, 0] != seg[:, 1]]
    t = sc.triangulate_constrained(pts, seg, crossing="split", exterior="keep")
    assert len(t.points) > 30 and t.verify().ok
    vertices, triangles, _ = run_cli(tmp_path, "split", pts, seg, flags=["-c", "--split-crossings"])
    assert np.array_equal(vertices, t.points)  # the same added vertices, in the same order
    assert coordinate_triangle_set(vertices, triangles) == coordinate_triangle_set(t.points, t.triangles)


def test_crossings_are_rejected_by_both(tmp_path):
    pts = [[0, 0], [2, 2], [0, 2], [2, 0]]
    seg = [[0, 1], [2, 3]]
    with pytest.raises(sc.SegmentCrossingError) as e:
        sc.triangulate_constrained(pts, seg)
    assert e.value.segments == (0, 1)
    poly = tmp_path / "x.poly"
    write_poly(poly, pts, seg)
    done = subprocess.run([cli(), "triangulate", str(poly), "-o", str(tmp_path / "x.ele")],
                          capture_output=True, text=True)
    assert done.returncode == 1 and "segments 0 and 1: they cross" in done.stderr
