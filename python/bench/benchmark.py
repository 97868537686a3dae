#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Speed of the Python package (a benchmark, not a test):

1. triangulate() vs scipy.spatial.Delaunay on N uniform points (default 1,000,000), in one
   process, on the same float64 array; our time counts the conversion (the copy of the input)
   and every returned array (triangles, halfedges, hull, vertex_of, neighbors), scipy's its
   whole constructor (simplices, neighbors, equations). Target: >= 3x.
2. vectorised orient2d over N triples vs the C++ loop (python/bench/orient2d_loop.cpp on the
   same triples from a file), random and nearly collinear triples. Target: within 2x.

Best of REPS runs, CPU time of this process (time.process_time; the machine is shared) and
wall time. Prints a Markdown table and the machine's description and load.

Usage: PYTHONPATH=build/dev/python /usr/bin/python3 python/bench/benchmark.py \\
           --loop build/dev/python/sweepcircle_python_orient2d_loop [-n N] [--reps R]
"""
import argparse
import os
import platform
import subprocess
import tempfile
import time

import numpy as np
import scipy
from scipy.spatial import Delaunay

import sweepcircle


def best(fn, reps):
    cpu, wall = [], []
    for _ in range(reps):
        c0, w0 = time.process_time(), time.perf_counter()
        fn()
        cpu.append(time.process_time() - c0)
        wall.append(time.perf_counter() - w0)
    return min(cpu), min(wall)


def machine():
    model = "?"
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    load = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    return (f"{model}, {os.cpu_count()} CPUs; Python {platform.python_version()}, NumPy "
            f"{np.__version__}, SciPy {scipy.__version__}; uptime: {load}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=1_000_000)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--loop", required=True, help="the sweepcircle_python_orient2d_loop program")
    args = ap.parse_args()
    n, reps = args.n, args.reps
    rng = np.random.default_rng(1)
    print("machine:", machine())

    p = rng.random((n, 2))
    ours = best(lambda: sweepcircle.triangulate(p), reps)
    theirs = best(lambda: Delaunay(p), reps)
    t, d = sweepcircle.triangulate(p), Delaunay(p)
    assert set(map(tuple, np.sort(t.triangles, 1).tolist())) == set(map(tuple, np.sort(d.simplices, 1).tolist()))
    rows = [("triangulate, %d uniform points" % n, "scipy.spatial.Delaunay", ours, theirs)]

    sets = {"random": [rng.random((n, 2)) for _ in range(3)]}
    a, b = rng.random((n, 2)), rng.random((n, 2))
    s = rng.random((n, 1))
    sets["nearly collinear"] = [a, b, a + s * (b - a)]  # rounded points on segment ab
    with tempfile.TemporaryDirectory() as tmp:
        for name, (x, y, z) in sets.items():
            path = os.path.join(tmp, "triples.bin")
            np.concatenate([x, y, z]).tofile(path)
            out = subprocess.run([args.loop, path, str(n), str(max(reps, 5))], check=True,
                                 capture_output=True, text=True).stdout.split()
            cxx_ns, checksum = float(out[0]), int(out[3])
            signs = sweepcircle.orient2d(x, y, z)
            assert int((signs.astype(np.int64) * (np.arange(n) % 7 + 1)).sum()) == checksum
            py = best(lambda: sweepcircle.orient2d(x, y, z), max(reps, 5))
            rows.append((f"orient2d, {n} {name} triples", "C++ loop", py, (cxx_ns * n * 1e-9, None)))

    print()
    print("| what | against | ours: CPU (wall) | theirs: CPU (wall) | theirs ÷ ours, CPU |")
    print("|---|---|--:|--:|--:|")
    for what, against, (oc, ow), (tc, tw) in rows:
        if against == "C++ loop":  # per call
            f = lambda v: f"{v * 1e9 / n:.2f} ns"
        else:
            f = lambda v: f"{v:.3f} s"
        tw_s = f" ({f(tw)})" if tw is not None else ""
        print(f"| {what} | {against} | {f(oc)} ({f(ow)}) | {f(tc)}{tw_s} | {tc / oc:.2f} |")
    print("\nuptime after:", subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())


if __name__ == "__main__":
    main()
