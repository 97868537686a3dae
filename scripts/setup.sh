#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian 12 packages sweepcircle needs, when they are missing. Idempotent.
# Usage: scripts/setup.sh [extra-package ...]
set -euo pipefail

packages=(
  ca-certificates cmake make g++ clang            # toolchains (clang: header check, fuzzing)
  libboost-dev libgmp-dev                          # Boost.Multiprecision with the GMP backend
  libcgal-dev                                      # CGAL: adapter, differential tests, benchmarks
  libgtest-dev librapidcheck-dev                   # tests
  libbenchmark-dev                                 # benchmarks
  libfuzzer-14-dev libclang-rt-14-dev llvm-14      # libFuzzer, sanitizer runtimes, llvm-cov
  gnuplot-nox                                      # benchmark plots
  gfortran pkg-config                              # C API examples and packaging CI (tests/packaging/ci.sh)
  zip unzip                                        # OSS-Fuzz seed corpus archives (fuzz/ci.sh)
  time                                             # /usr/bin/time: CPU per input in fuzz/oss-fuzz/local.sh
  locales                                          # de_DE.UTF-8 for the readers' comma-decimal locale test
  pybind11-dev python3-dev python3-numpy          # the Python package (python/)
  python3-scipy python3-pytest python3-hypothesis python3-matplotlib   # its tests and example
  "$@"
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  as_root=()
  [ "$(id -u)" -eq 0 ] || as_root=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${as_root[@]}" apt-get update -q
  "${as_root[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The readers' locale test (tests/tools) runs under a comma-decimal LC_NUMERIC; it fails, not
# skips, when the locale is missing, so generate it here.
if ! locale -a 2>/dev/null | grep -qix 'de_DE.utf8'; then
  echo "setup: generating the de_DE.UTF-8 locale" >&2
  as_root=()
  [ "$(id -u)" -eq 0 ] || as_root=(sudo)
  "${as_root[@]}" sed -i 's/^# *\(de_DE.UTF-8 UTF-8\)/\1/' /etc/locale.gen
  grep -qx 'de_DE.UTF-8 UTF-8' /etc/locale.gen || echo 'de_DE.UTF-8 UTF-8' | "${as_root[@]}" tee -a /etc/locale.gen >/dev/null
  "${as_root[@]}" locale-gen >/dev/null
fi
