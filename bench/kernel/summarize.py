#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Median ns/call table (and the issue's target ratios) from bench_predicates' JSON output."""
import json, sys, statistics, collections

runs = collections.defaultdict(list)
for path in sys.argv[1:]:
    for b in json.load(open(path))["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        runs[b["run_name"]].append(b["per_call"] * 1e9)
med = {k: statistics.median(v) for k, v in runs.items()}
kernels = ["float", "adaptive", "cgal_epick", "exact", "exact_mpq"]
rows = sorted({k.rsplit("/", 1)[0] for k in med}, key=lambda r: (r.split("/")[0], r))
print("| predicate/workload | " + " | ".join(kernels) + " | adaptive/float | adaptive/cgal | mpq/adaptive |")
print("|---|" + "---|" * (len(kernels) + 3))
for r in rows:
    v = {k: med.get(f"{r}/{k}") for k in kernels}
    cells = [f"{v[k]:.2f}" if v[k] is not None else "-" for k in kernels]
    ratio = lambda a, b: f"{v[a] / v[b]:.2f}" if v[a] and v[b] else "-"
    n = len(runs.get(f"{r}/adaptive", []))
    print(f"| {r} | " + " | ".join(cells) + f" | {ratio('adaptive', 'float')} | {ratio('adaptive', 'cgal_epick')} | {ratio('exact_mpq', 'adaptive')} |")
print(f"\n(ns/call, median of {max(len(x) for x in runs.values())} repetitions)")
