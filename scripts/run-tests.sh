#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# All tests, from a fresh Debian 12 machine: installs what is missing, builds with -Werror,
# runs ctest; then builds again under AddressSanitizer + UndefinedBehaviorSanitizer and runs
# ctest again; then the thread tests under ThreadSanitizer; then the stages of fuzzing,
# packaging and the benchmark smoke run (a missing one is an error, not a skipped stage).
# Usage: scripts/run-tests.sh      (build trees under build/)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
jobs=${JOBS:-$(nproc)}

scripts/setup.sh

stage() { printf '\n=== %s ===\n' "$*"; }

stage "release build (-Werror) and tests"
cmake -S . -B build/ci -DCMAKE_BUILD_TYPE=Release -DSWEEPCIRCLE_WERROR=ON
cmake --build build/ci -j "$jobs"
ctest --test-dir build/ci --output-on-failure -j "$jobs"

stage "AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
# float-cast-overflow and float-divide-by-zero are not part of GCC's "undefined"; OSS-Fuzz's
# UBSan build enables both.
sanitize="-fsanitize=address,undefined,float-cast-overflow,float-divide-by-zero -fno-sanitize-recover=all -fno-omit-frame-pointer"
# The Python module is OFF here: an ASan-built extension cannot load into Debian's python3
# (the ASan runtime must come first in the process), so it is tested in the release stage only.
# Assertions on here (RelWithDebInfo without its -DNDEBUG), the project's and Boost's, and
# libstdc++'s checked operator[] and front/back (_GLIBCXX_ASSERTIONS): every other build
# defines NDEBUG, so this is the one run that checks them.
cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSWEEPCIRCLE_WERROR=ON \
  -DSWEEPCIRCLE_BUILD_BENCH=OFF -DSWEEPCIRCLE_BUILD_PYTHON=OFF \
  -DCMAKE_CXX_FLAGS="$sanitize -D_GLIBCXX_ASSERTIONS" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g" \
  -DCMAKE_EXE_LINKER_FLAGS="$sanitize"
cmake --build build/asan -j "$jobs"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build/asan --output-on-failure -j "$jobs"

stage "ThreadSanitizer build and the thread tests"
# Only tests/threads/ (ctest -L threads): concurrent triangulate/verify/predicates/C API calls.
tsan="-fsanitize=thread -fno-omit-frame-pointer"
cmake -S . -B build/tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSWEEPCIRCLE_WERROR=ON \
  -DSWEEPCIRCLE_BUILD_BENCH=OFF -DSWEEPCIRCLE_BUILD_TOOLS=OFF \
  -DCMAKE_CXX_FLAGS="$tsan" -DCMAKE_EXE_LINKER_FLAGS="$tsan"
cmake --build build/tsan -j "$jobs" --target threads_test
TSAN_OPTIONS=halt_on_error=1 ctest --test-dir build/tsan --output-on-failure -j "$jobs" -L threads

# Further stages, each a script of its own part of the project.
for extra in fuzz/ci.sh tests/packaging/ci.sh bench/ci.sh; do
  [ -x "$extra" ] || { echo "run-tests: $extra is missing or not executable" >&2; exit 1; }
  stage "$extra"
  "$extra"
done
echo "run-tests: all stages passed"
