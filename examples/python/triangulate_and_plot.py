#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Triangulate a degenerate point set with sweepcircle, verify it exactly, and plot it.

The points: a 9 x 9 grid (every square's four corners are cocircular), 24 points exactly on a
circle, 150 random points inside the circle, and a few duplicates. The triangulation is canonical (the same
triangles whatever the input order), and verify() proves it is Delaunay with exact arithmetic.

Usage: triangulate_and_plot.py [--output FILE.png]
       (with PYTHONPATH=build/dev/python, or the package installed)
"""
import argparse
import pathlib

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import sweepcircle


def points():
    rng = np.random.default_rng(2011)
    g = np.arange(9, dtype=float)
    grid = np.column_stack([np.repeat(g, 9), np.tile(g, 9)]) - 4.0      # corners of squares
    # integer points on x^2 + y^2 = 65^2, scaled by a power of two: exactly cocircular
    r = 65
    circle = np.array([(x, y) for x in range(-r, r + 1) for y in range(-r, r + 1)
                       if x * x + y * y == r * r], dtype=float) / 8.0
    angle, radius = rng.uniform(0, 2 * np.pi, 150), 7.5 * np.sqrt(rng.uniform(0, 1, 150))
    scattered = np.column_stack([radius * np.cos(angle), radius * np.sin(angle)])
    p = np.concatenate([grid, circle, scattered, grid[:5]])               # last 5: duplicates
    return p[rng.permutation(len(p))]


def main():
    default = pathlib.Path(__file__).resolve().parents[2] / "docs" / "python_example.png"
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=pathlib.Path, default=default)
    args = parser.parse_args()

    p = points()
    tri = sweepcircle.triangulate(p, stats=True)
    report = tri.verify()
    print(tri)
    print("verify:", report.summary())
    if not report.ok:
        raise SystemExit(1)
    merged = np.flatnonzero(tri.vertex_of != np.arange(len(p)))
    print(f"{len(merged)} duplicates merged; {tri.stats['flips']} flips, "
          f"{tri.stats['incircle_tests']} in-circle tests")

    # The same input in another order gives the same triangles (compared as coordinates).
    perm = np.random.default_rng(1).permutation(len(p))
    again = sweepcircle.triangulate(p[perm])
    same = {tuple(sorted(map(tuple, p[t]))) for t in tri.triangles} == \
           {tuple(sorted(map(tuple, p[perm][t]))) for t in again.triangles}
    print("same triangles for a shuffled input:", same)
    if not same:
        raise SystemExit(1)

    fig, ax = plt.subplots(figsize=(6, 6), dpi=100)
    ax.triplot(p[:, 0], p[:, 1], tri.triangles, color="#3465a4", linewidth=0.6)
    hull = np.append(tri.hull, tri.hull[0])
    ax.plot(p[hull, 0], p[hull, 1], color="#cc0000", linewidth=1.2)
    ax.plot(p[:, 0], p[:, 1], ".", color="black", markersize=2.5)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.set_title(f"{len(tri.triangles)} triangles, {len(p)} points (grid, circle, random, "
                 f"duplicates): verified exactly", fontsize=9)
    fig.tight_layout()
    args.output.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.output)
    print("wrote", args.output)


if __name__ == "__main__":
    main()
