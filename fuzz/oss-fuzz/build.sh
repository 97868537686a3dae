#!/bin/bash -eu
# OSS-Fuzz build script (https://google.github.io/oss-fuzz/getting-started/new-project-guide/):
# builds every sweepcircle fuzz target with $CXX $CXXFLAGS, links $LIB_FUZZING_ENGINE, and puts
# into $OUT: the targets, <target>_seed_corpus.zip (corpus + crashers) and <target>.dict.
# Sources: $SRC/sweepcircle (override with SWEEPCIRCLE_SRC). Build tree: $WORK/sweepcircle-build.
#
# GMP and CGAL are off: OSS-Fuzz's runner image has no libgmp, and sanitizer builds (MSan) need
# every library instrumented, so the exact kernel uses Boost's own cpp_int/cpp_rational, and the
# triangulation target skips its CGAL comparison (the adaptive/exact comparison and verify stay).
set -eu  # also when run as "bash build.sh"
src=${SWEEPCIRCLE_SRC:-$SRC/sweepcircle}
build=$WORK/sweepcircle-build

cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_CXX_FLAGS="$CXXFLAGS" \
  -DSWEEPCIRCLE_FUZZ=ON -DSWEEPCIRCLE_FUZZ_ENGINE="$LIB_FUZZING_ENGINE" \
  -DSWEEPCIRCLE_FUZZ_SANITIZERS= -DSWEEPCIRCLE_FUZZ_COMPILE_FLAGS= \
  -DSWEEPCIRCLE_USE_GMP=OFF -DSWEEPCIRCLE_FUZZ_CGAL=OFF \
  -DSWEEPCIRCLE_BUILD_TESTS=OFF -DSWEEPCIRCLE_BUILD_TOOLS=ON -DSWEEPCIRCLE_BUILD_BENCH=OFF
cmake --build "$build" --target fuzzers -j "${JOBS:-$(nproc)}"

while read -r target; do
  [ -n "$target" ] || continue
  cp "$build/fuzz/fuzz_$target" "$OUT/$target"
  seeds=("$src/fuzz/corpus/$target")
  [ -d "$src/fuzz/crashers/$target" ] && seeds+=("$src/fuzz/crashers/$target")
  rm -f "$OUT/${target}_seed_corpus.zip"
  # -j: flat archive; file names are content hashes or seed-NNN, unique across the two folders.
  find "${seeds[@]}" -type f -print0 | xargs -0 zip -q -j "$OUT/${target}_seed_corpus.zip"
  if [ -f "$src/fuzz/dict/$target.dict" ]; then
    cp "$src/fuzz/dict/$target.dict" "$OUT/$target.dict"
  elif [[ " orient2d incircle orient3d insphere compare_distance " == *" $target "* ]]; then
    cp "$src/fuzz/dict/kernel.dict" "$OUT/$target.dict"
  fi
done < "$build/fuzz/targets.txt"
