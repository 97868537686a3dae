#!/bin/bash -eu
# SPDX-License-Identifier: MIT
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

configure() {  # configure BUILD_DIR CXXFLAGS
  cmake -S "$src" -B "$1" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_CXX_FLAGS="$2" \
    -DSWEEPCIRCLE_FUZZ=ON -DSWEEPCIRCLE_FUZZ_ENGINE="$LIB_FUZZING_ENGINE" \
    -DSWEEPCIRCLE_FUZZ_SANITIZERS= -DSWEEPCIRCLE_FUZZ_COMPILE_FLAGS= \
    -DSWEEPCIRCLE_USE_GMP=OFF -DSWEEPCIRCLE_FUZZ_CGAL=OFF \
    -DSWEEPCIRCLE_BUILD_TESTS=OFF -DSWEEPCIRCLE_BUILD_TOOLS=ON -DSWEEPCIRCLE_BUILD_BENCH=OFF
}
configure "$build" "$CXXFLAGS"
mapfile -t targets < "$build/fuzz/targets.txt"

# The readers (parsers target) need std::from_chars for double, which libc++ lacks before
# LLVM 20 while OSS-Fuzz compiles with -stdlib=libc++: with such a libc++ that one target is
# built against libstdc++ in a tree of its own (fine for ASan/UBSan; MSan is not listed).
readers_build=$build
if [[ " ${targets[*]} " == *" parsers "* && "$CXXFLAGS" == *-stdlib=libc++* ]] &&
   ! printf '#include <charconv>\nint main() { double d; const char s[] = "1"; return (int)std::from_chars(s, s + 1, d).ec; }\n' |
     $CXX $CXXFLAGS -std=c++17 -x c++ -fsyntax-only - 2> /dev/null; then
  echo "build.sh: this libc++ has no floating-point std::from_chars; parsers is built with libstdc++"
  readers_build=$build-libstdcxx
  configure "$readers_build" "${CXXFLAGS//-stdlib=libc++/}"
fi
for target in "${targets[@]}"; do
  [ -n "$target" ] || continue
  tree=$build
  [ "$target" = parsers ] && tree=$readers_build
  cmake --build "$tree" --target "fuzz_$target" -j "${JOBS:-$(nproc)}"
  cp "$tree/fuzz/fuzz_$target" "$OUT/$target"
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
done
