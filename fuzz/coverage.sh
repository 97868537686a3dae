#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Line coverage of kernel/ and triangulation/ (and tools/io) reached by replaying the checked-in
# corpora and crashers through every fuzz target (no fuzzing: exactly what ctest replays).
# Usage: fuzz/coverage.sh [BUILD_DIR]      (default build/fuzz-coverage; clang++-14, llvm-cov-14)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build=${1:-$root/build/fuzz-coverage}
flags="-fprofile-instr-generate -fcoverage-mapping"
# Only the fuzz targets are built: no C API (its Fortran test would get these clang-only flags),
# no Python bindings.
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER="$(command -v clang++-14 || command -v clang++)" \
  -DCMAKE_C_COMPILER="$(command -v clang-14 || command -v clang)" \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
  -DSWEEPCIRCLE_BUILD_TESTS=ON -DSWEEPCIRCLE_BUILD_BENCH=OFF \
  -DSWEEPCIRCLE_BUILD_CAPI=OFF -DSWEEPCIRCLE_BUILD_PYTHON=OFF > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" --target fuzzers -j "${JOBS:-2}" > "$build/build.log" 2>&1 ||
  { tail -30 "$build/build.log" >&2; exit 1; }

profiles="$build/profiles"
rm -rf "$profiles" && mkdir -p "$profiles"
objects=()
while read -r t; do
  [ -n "$t" ] || continue
  inputs=("$here/corpus/$t")
  [ -d "$here/crashers/$t" ] && inputs+=("$here/crashers/$t")
  LLVM_PROFILE_FILE="$profiles/$t.profraw" "$build/fuzz/fuzz_$t" "${inputs[@]}"
  objects+=(-object "$build/fuzz/fuzz_$t")
done < "$build/fuzz/targets.txt"
llvm-profdata-14 merge -sparse "$profiles"/*.profraw -o "$profiles/merged.profdata"
# The first -object is the positional binary of llvm-cov. (Header code instantiated differently
# in several targets triggers "functions have mismatched data" warnings; harmless here.)
llvm-cov-14 report "${objects[@]:1}" -instr-profile="$profiles/merged.profdata" 2>/dev/null |
  sed "s|$root/||" > "$build/coverage-report.txt"
for part in kernel/ triangulation/ tools/io/; do
  echo "=== line coverage of $part (corpus replay) ==="
  # Columns: file, regions, missed, %, functions, missed, %, lines, missed lines, %, ...
  awk -v part="$part" 'index($1, part) == 1 {
      printf "  %-60s %6d lines %6d missed %7.2f%%\n", $1, $8, $9, $8 ? 100 * ($8 - $9) / $8 : 100
      lines += $8; missed += $9 }
    END { if (lines) printf "  %-60s %6d lines %6d missed %7.2f%%\n", "TOTAL " part, lines, missed, 100 * (lines - missed) / lines
          else print "  (no code of " part " in the fuzz targets)" }' "$build/coverage-report.txt"
done
