#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# CI smoke stage of the benchmarks (called by scripts/run-tests.sh): builds the bench targets in
# build/ci if needed and runs their quick subsets. Asserts nothing about time; fails when a
# program crashes, a run of a robust algorithm fails or does not verify, or a plot is missing.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
build=build/ci
jobs=${JOBS:-$(nproc)}
[ -f "$build/CMakeCache.txt" ] || cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DSWEEPCIRCLE_WERROR=ON
cmake -S . -B "$build" >/dev/null  # re-run: finds a CGAL installed since the last configure
targets=()
known=$(cmake --build "$build" --target help)  # read whole: grep -q would break the pipe
for t in sweepcircle_paper sweepcircle_bench_triangulation sweepcircle_bench_outlines sweepcircle_bench_verify \
         sweepcircle_bench_constrained sweepcircle_bench_refinement; do
  if grep -qx "\.\.\. $t" <<<"$known"; then targets+=("$t"); fi
done
if [ "${#targets[@]}" -eq 0 ]; then
  echo "bench/ci.sh: no benchmark targets configured (CGAL missing?); nothing to run"
  exit 0
fi
cmake --build "$build" --target "${targets[@]}" -j "$jobs"

out="$build/bench-quick"
rm -rf "$out"
# Every configured target runs; a configured target whose program is missing is an error.
configured() { [[ " ${targets[*]} " == *" $1 "* ]]; }
if configured sweepcircle_paper; then
  "$build/bench/paper/sweepcircle_paper" --quick --out "$out" >/dev/null
  gnuplot -e "dir='$out'" bench/paper/plots.gp
  for plot in growth memory ksweep_time ksweep_searches frontier phases; do
    [ -s "$out/$plot.svg" ] || { echo "bench/ci.sh: $plot.svg missing" >&2; exit 1; }
  done
fi
if configured sweepcircle_bench_triangulation; then
  "$build/bench/triangulation/sweepcircle_bench_triangulation" --quick
fi
if configured sweepcircle_bench_outlines; then
  "$build/bench/outlines/sweepcircle_bench_outlines" --quick --out "$out/outlines"
fi
if configured sweepcircle_bench_verify; then
  "$build/bench/verify/sweepcircle_bench_verify" --quick
fi
if configured sweepcircle_bench_constrained; then
  # Each input family at 20k points (every segment on an edge for contours and plate, walks for
  # the map, splits for crossings), checked by verify_constrained (exit 3 when it fails).
  for input in map contours plate; do
    "$build/bench/constrained/sweepcircle_bench_constrained" --input "$input" -n 2e4 -m 2e4 --reps 1 --verify >/dev/null
  done
  "$build/bench/constrained/sweepcircle_bench_constrained" --input crossings -n 600 -m 200 --reps 1 --verify >/dev/null
fi
if configured sweepcircle_bench_refinement; then
  "$build/bench/refinement/sweepcircle_bench_refinement" --quick >/dev/null
fi
echo "bench/ci.sh: quick benchmarks passed"
