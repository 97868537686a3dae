#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes the seed corpora fuzz/corpus/<target>/seed-*: the hard cases of the kernel tests as
fuzzer inputs. Deterministic; rerun after changing fuzz_input.h's format, then commit.

Raw-bits inputs (mode byte 0) spell the coordinates directly: classroom grids, exactly
collinear/cocircular/coplanar/cospherical integer configurations, scaled into the subnormal range
and near DBL_MAX, with signed zeros and one-ulp perturbations. Each structured mode also gets a
few inputs (a one-byte input is valid: the reader pads with zeros)."""
import math
import os
import random
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
MODES = 6  # fuzz_input.h: mode_count
TRUE_MIN = 5e-324
DBL_MAX = sys.float_info.max

def raw(coords):
    return bytes([0]) + b"".join(struct.pack("<d", c) for c in coords)

def flat(points):
    return [c for p in points for c in p]

def nextafter(x, k):
    for _ in range(abs(k)):
        x = math.nextafter(x, math.inf if k > 0 else -math.inf)
    return x

# Exactly degenerate integer configurations per target (the degenerate role is the last point).
BASES = {
    "orient2d": [
        [(0, 0), (1, 1), (2, 2)],
        [(1, 0), (3, 1), (7, 3)],
        [(-3, 5), (0, 5), (4, 5)],
        [(0, 0), (0, 0), (1, 2)],  # repeated point
    ],
    "incircle": [
        [(0, 0), (1, 0), (1, 1), (0, 1)],               # classroom square
        [(3, 4), (5, 0), (-4, 3), (0, -5)],            # r = 5 lattice circle
        [(63, 16), (-33, 56), (-60, -25), (52, -39)],  # r = 65
        [(0, 0), (2, 0), (1, 1), (1, 1)],               # repeated point
    ],
    "orient3d": [
        [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)],
        [(1, 2, 3), (4, 5, 6), (7, 8, 10), (10, 11, 13)],  # coplanar, tilted
        [(0, 0, 0), (1, 1, 1), (2, 2, 2), (3, 1, 2)],      # three collinear
    ],
    "insphere": [
        [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)],   # cube corners
        [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, 0, 1), (0, -1, 0)],  # octahedron
        [(3, 4, 0), (0, 3, 4), (4, 0, 3), (5, 0, 0), (0, 0, -5)],   # r = 5 sphere
    ],
    "compare_distance": [
        [(0, 0), (3, 4), (5, 0)],
        [(1, 1), (1, 2), (2, 1)],
        [(0, 0), (0, 0), (0, 0)],
        [(7, -3), (7 + 63, -3 + 16), (7 - 33, -3 + 56)],
    ],
}

# Scales that keep small integers exact: subnormal, tiny, classroom, large, near overflow.
SCALES = [1.0, TRUE_MIN, 2.0 ** -1060, 2.0 ** -540, 2.0 ** 500, 2.0 ** 1000, 2.0 ** 1018]

def seeds_for(target, rng):
    out = []
    for base in BASES[target]:
        for s in SCALES:
            pts = [tuple(c * s for c in p) for p in base]
            out.append(raw(flat(pts)))
        # One-ulp perturbations of the last point, and a large common offset (rounds).
        pts = [tuple(float(c) for c in p) for p in base]
        last = list(pts[-1])
        last[0] = nextafter(last[0] + 0.5, 1) if last[0] == 0 else nextafter(last[0], 1)
        out.append(raw(flat(pts[:-1] + [tuple(last)])))
        off = 2.0 ** 52 + 0.5
        out.append(raw(flat([tuple(c + off for c in p) for p in pts])))
    dim = len(BASES[target][0][0])
    npts = len(BASES[target][0])
    n = dim * npts
    if dim == 2 and npts == 3:
        # Shewchuk's near-collinear classic: (0.5 + i ulp, 0.5 + j ulp), (12, 12), (24, 24).
        for i, j in [(0, 1), (1, 0), (3, 7), (-2, 5)]:
            out.append(raw([nextafter(0.5, i), nextafter(0.5, j), 12.0, 12.0, 24.0, 24.0]))
    out.append(raw([-0.0 if k % 2 else 0.0 for k in range(n)]))                  # signed zeros
    out.append(raw([(-1) ** k * DBL_MAX * (0.5 if k % 3 else 1.0) for k in range(n)]))  # overflow
    out.append(raw([TRUE_MIN * ((k * 7) % 5 - 2) for k in range(n)]))            # subnormals
    # Structured modes: the empty configuration of each, and random bytes.
    for mode in range(1, MODES):
        out.append(bytes([mode]))
        for _ in range(4):
            out.append(bytes([mode]) + bytes(rng.randrange(256) for _ in range(rng.randrange(8, 64))))
    # exact_degenerate at chosen scales (u16 e + 1074), with and without offset and nudges.
    # Bytes exact_configuration reads per target, so the scale selector lands where intended.
    body_len = {"orient2d": 7, "incircle": 7, "orient3d": 17, "insphere": 14, "compare_distance": 6}
    for e in (0, -1074, -1040, 40, 960, 1000):
        body = bytes(rng.randrange(256) for _ in range(body_len[target]))
        sel = e + 1074
        out.append(bytes([3]) + body + struct.pack("<H", sel) + bytes([0]))
        tail = bytes(rng.randrange(256) for _ in range(40))
        out.append(bytes([3]) + body + struct.pack("<H", sel) + bytes([3]) + tail)
    return out

def write_dictionary():
    """fuzz/dict/kernel.dict: the bit patterns of edge doubles, for the raw-bits mode."""
    values = [0.0, -0.0, TRUE_MIN, 2 * TRUE_MIN, sys.float_info.min, DBL_MAX, 1.0, -1.0, 0.5,
              2.0 ** -511, 2.0 ** 511, 2.0 ** -537, 2.0 ** 537, 2.0 ** 52, 2.0 ** 53 + 2,
              math.nextafter(1.0, 2.0), math.nextafter(0.5, 0.0), 12.0, 24.0, 3.0, 4.0, 5.0]
    os.makedirs(os.path.join(HERE, "dict"), exist_ok=True)
    with open(os.path.join(HERE, "dict", "kernel.dict"), "w") as f:
        f.write("# Edge doubles as little-endian IEEE-754 bytes (generated by make_seeds.py)\n")
        for v in values:
            esc = "".join("\\x%02x" % b for b in struct.pack("<d", v))
            f.write('d_%s="%s"\n' % (v.hex().replace("-", "m").replace(".", "_").replace("+", ""), esc))

def triangulation_seeds(rng):
    """fuzz/triangulation.cpp's format: mode byte, u16 point count, then the mode's bytes."""
    def raw_points(points):
        return bytes([0]) + struct.pack("<H", len(points)) + raw(flat(points))[1:]
    grid = [(x, y) for y in range(4) for x in range(4)]       # classroom grid: all cocircular 4s
    circle = [(3, 4), (5, 0), (-4, 3), (0, -5), (4, -3), (-3, -4), (0, 5), (-5, 0)]
    out = [raw_points([]), raw_points([(1, 2)]), raw_points([(1, 2), (3, 4)]),
           raw_points([(0, 0), (1, 1), (2, 2), (3, 3)]),             # collinear: no triangles
           raw_points([(0, 0), (1, 0), (0, 1), (0, 0), (1, 0)]),     # repeated points
           raw_points([(0, 0), (1, 0), (float("nan"), 1)]),          # InvalidInputError
           raw_points([(0, 0), (math.inf, 0), (0, 1)]),
           raw_points([(-0.0, 0.0), (0.0, -0.0), (1, 0), (0, 1)])]   # signed zeros are equal
    for base in (grid, circle):
        for sc in SCALES:
            out.append(raw_points([(x * sc, y * sc) for x, y in base]))
        out.append(raw_points([(x + 2.0 ** 52, y + 2.0 ** 52) for x, y in base]))
    # Lattice mode: k, exponent selector (e + 1074), offset shift, offset mantissas, points.
    for k, e, shift, n in [(9, 0, 0, 100), (16, -1074, 0, 400), (7, 990, 0, 200),
                           (12, -20, 60, 300), (5, 0, 54, 60), (15, 0, 0, 2500)]:
        out.append(bytes([1]) + struct.pack("<H", n) + bytes([k - 2]) + struct.pack("<H", e + 1074) +
                   bytes([shift]) + struct.pack("<HH", 12345, 54321) +
                   bytes(rng.randrange(256) for _ in range(2 * n)))
    for mode, n in [(1, 64), (1, 500), (2, 100), (2, 1600), (3, 300), (4, 40), (4, 400)]:
        out.append(bytes([mode]) + struct.pack("<H", n) +
                   bytes(rng.randrange(256) for _ in range(2 * n + 16)))
    return out

def write_seeds(target, seeds):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    for name in os.listdir(d):
        if name.startswith("seed-"):
            os.remove(os.path.join(d, name))
    for i, data in enumerate(seeds):
        with open(os.path.join(d, "seed-%03d" % i), "wb") as f:
            f.write(data)
    print(target, len(os.listdir(d)))

def pslg_seeds(tails):
    """fuzz/pslg_input.h's format (refine, verify): mode, point count, segment count, points,
    segment ends; each graph once with every tail (the target's own bytes) in `tails`."""
    def lattice(points, segments):  # mode 0: coordinates 0..8
        return (bytes([0, len(points), len(segments)]) + bytes(c for p in points for c in p) +
                bytes(i for g in segments for i in g))
    def raw_graph(points, segments):  # mode 1: IEEE bits
        return (bytes([1, len(points), len(segments)]) + b"".join(struct.pack("<dd", x, y) for x, y in points) +
                bytes(i for g in segments for i in g))
    square = [(0, 0), (8, 0), (8, 8), (0, 8)]
    ring = [(0, 1), (1, 2), (2, 3), (3, 0)]
    plate = square + [(3, 3), (5, 3), (5, 5), (3, 5)]                  # a square with a square hole
    plate_segments = ring + [(4, 5), (5, 6), (6, 7), (7, 4)]
    sliver = [(0, 0), (8, 1), (8, 0), (4, 4)]                          # two segments at ~7 degrees
    grid = [(x, y) for y in range(0, 9, 2) for x in range(0, 9, 2)]    # cocircular everywhere
    graphs = [lattice(square, ring), lattice(square + [(4, 4)], ring + [(0, 4), (1, 4)]),
              lattice(plate, plate_segments), lattice(sliver, [(0, 1), (0, 2)]),
              lattice(grid, [(0, 24), (4, 20)]),                        # the diagonals cross
              lattice(square + [(4, 0), (4, 8)], ring + [(4, 5)])]      # a vertex on a segment
    for scale in (2.0 ** -1000, 2.0 ** 1000, 2.0 ** -1070):
        graphs.append(raw_graph([(x * scale, y * scale) for x, y in plate], plate_segments))
    graphs.append(bytes([2, 30, 6]) + bytes(random.Random(3).randrange(256) for _ in range(140)))
    return [g + t for g in graphs for t in tails]

def main():
    write_dictionary()
    rng = random.Random(20261213)
    for target in BASES:
        write_seeds(target, seeds_for(target, rng))
    write_seeds("triangulation", triangulation_seeds(random.Random(7)))
    # refine: angle byte (degrees (b + 20) % 35), flags (1 plain circumcentres, 2 protected
    # boundary, 4 * domain rule, 16 area bound), area divisor.
    write_seeds("refine", pslg_seeds([b"", bytes([13, 0]), bytes([10, 4]), bytes([0, 16 + 8, 7]),
                                      bytes([5, 1 + 2 + 4]), bytes([14, 4])]))
    # verify: corruption count, per corruption (triangle, edge, kind), then how halfedges are given
    # (0 re-paired, 1 stale, 2 none).
    write_seeds("verify", pslg_seeds([b"", bytes([1, 0, 0, 0, 0]), bytes([1, 1, 0, 1, 1, 3, 5]),
                                      bytes([1, 2, 1, 4, 0]), bytes([2, 0, 0, 3, 1, 1, 5, 2]),
                                      bytes([1, 0, 2, 2, 0]), bytes([1, 3, 1, 0, 1])]))

if __name__ == "__main__":
    main()
