#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Packaging CI (run by scripts/run-tests.sh): install sweepcircle into a temporary prefix and
# build and run the C++, C and Fortran examples against the installed package only (the C and
# Fortran ones are C-only and Fortran-only CMake projects); then the pkg-config file (C, C++,
# Fortran through its fortran_module variable), the C++ and C examples against a build tree (no
# install), an add_subdirectory and a FetchContent consumer, and a GMP-off install; and the
# installed package's examples and headers once more with CGAL's headers out of reach.
# Every example triangulates the same mesh, so their outputs must agree line for line.
# Usage: tests/packaging/ci.sh      (KEEP=1 keeps the temporary directory)
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
jobs=${JOBS:-$(nproc)}
work=$(mktemp -d "${TMPDIR:-/tmp}/sweepcircle-packaging.XXXXXX")
if [ "${KEEP:-0}" = 1 ]; then echo "packaging: keeping $work"; else trap 'rm -rf "$work"' EXIT; fi

step() { printf -- '--- packaging: %s\n' "$*"; }
fail() { echo "packaging: FAIL: $*" >&2; exit 1; }
quiet() { "$@" >"$work/last.log" 2>&1 || { cat "$work/last.log" >&2; fail "$*"; }; }

# Nothing may come from the build tree or a package registry: only what the prefix holds.
isolated=(-DCMAKE_BUILD_TYPE=Release -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
          -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
project_off=(-DSWEEPCIRCLE_BUILD_TESTS=OFF -DSWEEPCIRCLE_BUILD_TOOLS=OFF -DSWEEPCIRCLE_BUILD_BENCH=OFF
  -DSWEEPCIRCLE_BUILD_PYTHON=OFF)  # the Python install is checked by ctest python_install_prefix

install_into() {  # install_into PREFIX BUILD_DIR [cmake options...]
  local prefix=$1 build=$2; shift 2
  quiet cmake -S "$here" -B "$build" "${isolated[@]}" "${project_off[@]}" -DSWEEPCIRCLE_WERROR=ON \
    -DCMAKE_INSTALL_PREFIX="$prefix" "$@"
  # The library alone does not look for CGAL (a test/bench dependency), so it says nothing of it.
  if grep -q 'CGAL' "$work/last.log"; then fail "a library-only configure mentions CGAL: $(grep CGAL "$work/last.log")"; fi
  quiet cmake --build "$build" -j "$jobs"
  quiet cmake --install "$build"
  # A relocatable package names neither the source nor the build tree.
  if grep -rl -e "$here" -e "$build" "$prefix/lib" "$prefix/share" 2>/dev/null; then
    fail "the installed package refers to the source or build tree (files above)"
  fi
  rm -rf "$build"  # so nothing can come from it
}

# check_mesh_output FILE: what every example prints for its 12-point mesh (a 3 x 3 grid, two
# inner points, one duplicate): 2n - b - 2 = 2*11 - 8 - 2 = 12 triangles over 11 distinct points.
check_mesh_output() {
  local out=$1
  grep -qx '12 points, 12 triangles, 8 hull vertices' "$out" || fail "$out: wrong counts: $(head -1 "$out")"
  [ "$(grep -c '^triangle [0-9]*: [0-9]* [0-9]* [0-9]*$' "$out")" = 12 ] || fail "$out: not 12 triangle lines"
  grep -Eqx 'hull:( [0-9]+){8}' "$out" || fail "$out: bad hull line"
  grep -qx 'point 11 merged into 4' "$out" || fail "$out: duplicate not reported"
  [ "$(tail -1 "$out")" = 'verify: ok' ] || fail "$out: not verified"
  if [ -f "$work/reference.txt" ]; then
    diff -u "$work/reference.txt" "$out" || fail "$out differs from the first example's output"
  else
    cp "$out" "$work/reference.txt"
  fi
}

run_example() {  # run_example NAME EXECUTABLE
  "$2" >"$work/$1.out" 2>"$work/$1.err" || { cat "$work/$1.err" >&2; fail "$1 exited with $?"; }
  check_mesh_output "$work/$1.out"
  echo "packaging: $1 ok"
}

prefix=$work/prefix
step "configure, build, install (GMP as found) into $prefix"
install_into "$prefix" "$work/build"
for f in include/sweepcircle/kernel.h include/sweepcircle/triangulation.h \
         include/sweepcircle/verify.h include/sweepcircle/sweepcircle.h \
         lib/cmake/sweepcircle/sweepcircleConfig.cmake lib/cmake/sweepcircle/sweepcircleConfigVersion.cmake \
         lib/cmake/sweepcircle/sweepcircleTargets.cmake lib/pkgconfig/sweepcircle.pc \
         share/sweepcircle/fortran/sweepcircle.f90; do
  [ -f "$prefix/$f" ] || fail "not installed: $f"
done
ls "$prefix"/lib/libsweepcircle_c.* >/dev/null 2>&1 || fail "not installed: lib/libsweepcircle_c"

for lang in cpp c fortran; do
  step "examples/$lang against the installed package"
  quiet cmake -S "$here/examples/$lang" -B "$work/example-$lang" "${isolated[@]}" -DCMAKE_PREFIX_PATH="$prefix"
  found=$(sed -n 's/^sweepcircle_DIR:PATH=//p' "$work/example-$lang/CMakeCache.txt")
  [ "$found" = "$prefix/lib/cmake/sweepcircle" ] || fail "examples/$lang found sweepcircle in '$found'"
  quiet cmake --build "$work/example-$lang" -j "$jobs"
done
# examples/c and examples/fortran are LANGUAGES C / Fortran only: sweepcircle::c must bring the
# C++ runtime itself (a usage requirement), with no C++ compiler in the consumer.
for lang in c fortran; do
  if grep -q '^CMAKE_CXX_COMPILER:' "$work/example-$lang/CMakeCache.txt"; then
    fail "examples/$lang enabled C++: it is meant to be a $lang-only consumer"
  fi
done
run_example cpp "$work/example-cpp/triangulate_mesh"
run_example c "$work/example-c/triangulate_mesh_c"
grep -q 'NaN input: status 2 (non-finite input), point 2' "$work/c.err" || fail "C example: NaN not reported"
run_example fortran "$work/example-fortran/triangulate_mesh_f"

step "no CGAL: the installed package's examples and headers with CGAL's headers out of reach"
# CGAL is a test/bench dependency only: a consumer of the package must build on a machine
# without it. Here CGAL is installed, so a mount namespace (unshare -m, as root) puts an empty
# tmpfs over its header and CMake package directories while the examples (C++, C, Fortran)
# configure and build, and while every installed header but cgal_kernel.h is compiled. Without
# unshare or root, the same builds run with CGAL visible and their dependency files are read
# instead. Either way no dependency file may name a CGAL header; and cgal_kernel.h is the
# control: it must fail to compile when CGAL is masked, and name CGAL in its dependencies when not.
nocgal=$work/no-cgal
mkdir -p "$nocgal"
# Where this machine's compiler finds CGAL (empty: not installed).
# shellcheck disable=SC1003  # tr: blanks and backslashes to newlines
cgal_headers=$(printf '#include <CGAL/version.h>\n' | c++ -x c++ -M - 2>/dev/null | tr -s ' \\' '\n' |
               sed -n 's|/version\.h$||p' | head -1) || true
cgal_masked=()
if [ -n "$cgal_headers" ]; then
  cgal_masked=("$cgal_headers")
  for d in /usr/lib/*/cmake/CGAL /usr/lib/cmake/CGAL /usr/share/cmake/CGAL /usr/local/lib/cmake/CGAL; do
    if [ -d "$d" ]; then cgal_masked+=("$d"); fi
  done
fi
{
  echo '// Every installed header but cgal_kernel.h, the umbrella headers first (made by ci.sh).'
  (cd "$prefix/include" && find sweepcircle -maxdepth 1 -name '*.h' ! -name cgal_kernel.h | sort &&
     find sweepcircle -mindepth 2 -name '*.h' | sort) | sed 's|.*|#include <&>|'
  echo 'int main() { return 0; }'
} >"$nocgal/all_headers.cpp"
printf '#include <sweepcircle/cgal_kernel.h>\nint main() { return 0; }\n' >"$nocgal/control.cpp"
# The builds, as a script so that it can run inside the namespace.
cat >"$nocgal/build.sh" <<'SCRIPT'
set -eu
for lang in cpp c fortran; do
  cmake -S "$here/examples/$lang" -B "$nocgal/example-$lang" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF \
    -DCMAKE_PREFIX_PATH="$prefix"
  cmake --build "$nocgal/example-$lang" -j "$jobs"
done
# shellcheck disable=SC2046  # the flags are meant to split into words
c++ -std=c++17 -Wall -Wextra -Wpedantic -Werror -MD -MF "$nocgal/all_headers.d" -o "$nocgal/all_headers" \
  "$nocgal/all_headers.cpp" $(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs sweepcircle)
# shellcheck disable=SC2046
if c++ -std=c++17 -fsyntax-only -MD -MF "$nocgal/control.d" "$nocgal/control.cpp" \
     $(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags sweepcircle) >"$nocgal/control.log" 2>&1; then
  echo "control compiled" >"$nocgal/control.status"
else
  echo "control failed" >"$nocgal/control.status"
fi
SCRIPT
export here prefix nocgal jobs
if [ -n "$cgal_headers" ] && [ "$(id -u)" = 0 ] && command -v unshare >/dev/null && unshare -m true 2>/dev/null; then
  how=masked
  # shellcheck disable=SC2016  # expanded by the inner shell
  quiet unshare -m bash -c 'for d in "$@"; do mount -t tmpfs -o ro,size=1m none "$d"; done
                            exec bash "$nocgal/build.sh"' mask "${cgal_masked[@]}"
elif [ -n "$cgal_headers" ]; then
  how=depfiles
  quiet bash "$nocgal/build.sh"
else
  how=absent  # CGAL is not installed: every build here is already one without it
  quiet bash "$nocgal/build.sh"
fi
deps=$(find "$nocgal" -name '*.d' ! -name control.d -type f)
[ -n "$deps" ] || fail "no dependency files were written under $nocgal"
# shellcheck disable=SC2086  # one path a line, none with spaces ($work is mktemp's)
if grep -l 'CGAL/' $deps; then
  fail "the files above show a consumer build reading CGAL's headers"
fi
case $how in
  masked)
    [ "$(cat "$nocgal/control.status")" = "control failed" ] ||
      fail "cgal_kernel.h compiled although CGAL was masked: the mask did not hide ${cgal_masked[*]}"
    grep -q 'CGAL/' "$nocgal/control.log" || fail "cgal_kernel.h failed, but not for want of CGAL: $(cat "$nocgal/control.log")"
    echo "packaging: no-CGAL builds ran in a mount namespace with an empty ${cgal_masked[*]}" ;;
  depfiles)
    [ "$(cat "$nocgal/control.status")" = "control compiled" ] || fail "cgal_kernel.h did not compile with CGAL visible"
    grep -q 'CGAL/' "$nocgal/control.d" || fail "the dependency files do not show CGAL even for cgal_kernel.h"
    echo "packaging: no unshare or not root: no-CGAL checked on the dependency files (CGAL visible)" ;;
  absent)
    echo "packaging: CGAL is not installed: the builds above had none" ;;
esac
"$nocgal/all_headers" || fail "the all-headers program failed"
run_example no-cgal-cpp "$nocgal/example-cpp/triangulate_mesh"
run_example no-cgal-c "$nocgal/example-c/triangulate_mesh_c"
run_example no-cgal-fortran "$nocgal/example-fortran/triangulate_mesh_f"
rm -rf "$nocgal"

step "examples/cpp and examples/c against a build tree (sweepcircle_DIR, nothing installed)"
# A fresh library-only build: its sweepcircleConfig.cmake is made from the same template as the
# installed one; the headers come from the source tree, libsweepcircle_c from the build tree.
quiet cmake -S "$here" -B "$work/build-tree" "${isolated[@]}" "${project_off[@]}" -DSWEEPCIRCLE_WERROR=ON
quiet cmake --build "$work/build-tree" -j "$jobs"
for lang in cpp c; do
  quiet cmake -S "$here/examples/$lang" -B "$work/example-$lang-build-tree" "${isolated[@]}" \
    -Dsweepcircle_DIR="$work/build-tree"
  found=$(sed -n 's/^sweepcircle_DIR:[A-Z]*=//p' "$work/example-$lang-build-tree/CMakeCache.txt")
  [ "$found" = "$work/build-tree" ] || fail "examples/$lang against the build tree found sweepcircle in '$found'"
  quiet cmake --build "$work/example-$lang-build-tree" -j "$jobs"
done
run_example cpp-build-tree "$work/example-cpp-build-tree/triangulate_mesh"
run_example c-build-tree "$work/example-c-build-tree/triangulate_mesh_c"
rm -rf "$work/build-tree"

step "version check: a request for another major version is refused"
mkdir -p "$work/version2"
cat >"$work/version2/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.16)
project(v LANGUAGES CXX)
find_package(sweepcircle 1.0 CONFIG QUIET)
if(sweepcircle_FOUND)
  message(FATAL_ERROR "sweepcircle 0.x accepted a request for 1.0")
endif()
CMAKE
quiet cmake -S "$work/version2" -B "$work/version2/build" "${isolated[@]}" -DCMAKE_PREFIX_PATH="$prefix"

step "pkg-config: C and C++ compiled by hand"
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
pkg-config --exists --print-errors sweepcircle || fail "pkg-config cannot read sweepcircle.pc"
# shellcheck disable=SC2046  # the flags are meant to split into words
quiet cc -std=c99 -Wall -Wextra -Wpedantic -Werror -o "$work/pc-c" "$here/examples/c/triangulate_mesh.c" \
  $(pkg-config --cflags --libs sweepcircle)
run_example pkg-config-c "$work/pc-c"
# shellcheck disable=SC2046
quiet c++ -std=c++17 -Wall -Wextra -Wpedantic -Werror -o "$work/pc-cpp" "$here/examples/cpp/triangulate_mesh.cpp" \
  $(pkg-config --cflags --libs sweepcircle)
run_example pkg-config-cpp "$work/pc-cpp"
fortran_module=$(pkg-config --variable=fortran_module sweepcircle)
[ "$fortran_module" -ef "$prefix/share/sweepcircle/fortran/sweepcircle.f90" ] ||
  fail "pkg-config's fortran_module is '$fortran_module'"
mkdir -p "$work/pc-fortran"
# shellcheck disable=SC2046
quiet gfortran -std=f2018 -Wall -Werror -J "$work/pc-fortran" -o "$work/pc-fortran/mesh" "$fortran_module" \
  "$here/examples/fortran/triangulate_mesh.f90" $(pkg-config --libs sweepcircle)
run_example pkg-config-fortran "$work/pc-fortran/mesh"

for kind in subdirectory fetchcontent; do
  step "$kind consumer (no install)"
  quiet cmake -S "$here/tests/packaging/consumers/$kind" -B "$work/consumer-$kind" "${isolated[@]}" \
    -DSWEEPCIRCLE_SOURCE_DIR="$here"
  if grep -q '^CGAL_DIR' "$work/consumer-$kind/CMakeCache.txt"; then
    fail "$kind consumer: sweepcircle looked for CGAL (test/bench dependency) as a subproject"
  fi
  quiet cmake --build "$work/consumer-$kind" -j "$jobs"
  run_example "$kind-cpp" "$work/consumer-$kind/consumer_cpp"
  run_example "$kind-c" "$work/consumer-$kind/consumer_c"
  if [ "$kind" = subdirectory ]; then  # the FetchContent consumer has no Fortran
    run_example "$kind-fortran" "$work/consumer-$kind/consumer_fortran"
  fi
  rm -rf "$work/consumer-$kind"
done

prefix2=$work/prefix-nogmp
step "configure, build, install with -DSWEEPCIRCLE_USE_GMP=OFF -DSWEEPCIRCLE_BUILD_CAPI=OFF"
install_into "$prefix2" "$work/build-nogmp" -DSWEEPCIRCLE_USE_GMP=OFF -DSWEEPCIRCLE_BUILD_CAPI=OFF
if grep -qi gmp "$prefix2/lib/cmake/sweepcircle/sweepcircleTargets.cmake" "$prefix2/lib/pkgconfig/sweepcircle.pc"; then
  fail "a GMP-off install still names GMP"
fi
[ ! -e "$prefix2/include/sweepcircle/sweepcircle.h" ] || fail "C API header installed without the C API"
quiet cmake -S "$here/examples/cpp" -B "$work/example-cpp-nogmp" "${isolated[@]}" -DCMAKE_PREFIX_PATH="$prefix2"
quiet cmake --build "$work/example-cpp-nogmp" -j "$jobs"
run_example cpp-nogmp "$work/example-cpp-nogmp/triangulate_mesh"
# Asking for the component that was not built must fail at configure time, with a message.
if cmake -S "$here/examples/c" -B "$work/example-c-nocapi" "${isolated[@]}" -DCMAKE_PREFIX_PATH="$prefix2" \
     >"$work/nocapi.log" 2>&1; then
  fail "COMPONENTS c was accepted by a package without sweepcircle::c"
fi
grep -q 'sweepcircle' "$work/nocapi.log" || fail "no message for the missing component"

echo "packaging: all checks passed"
