// SPDX-License-Identifier: MIT
// Compiled with -Wall -Wextra -Wpedantic -Werror by ctest (public_headers_compile_cleanly_*):
// every public header must be warning-free C++17.
#include <sweepcircle/kernel.h>
#include <sweepcircle/triangulation.h>
#include <sweepcircle/verify.h>
#include <sweepcircle/constrained.h>
#include <sweepcircle/refinement.h>

int main() {
  const sweepcircle::Point2 a{0, 0}, b{1, 0}, c{0, 1};
  return sweepcircle::orient2d(a, b, c) == sweepcircle::Sign::positive ? 0 : 1;
}
