// SPDX-License-Identifier: MIT
// sweepcircle fuzzing: fuzzer bytes as a planar straight-line graph (points and segments), for
// the targets of the constrained triangulation and of refinement.
//
// Layout: byte 0 the mode, byte 1 the point count (up to 255), byte 2 the segment count; then
// the points (mode 0: a 9 x 9 lattice, every degeneracy; mode 1: raw IEEE bits; mode 2: a 7 x 7
// lattice nudged by a few ulps per coordinate), then each segment's endpoint indices, one byte
// each (modulo the point count). What is left after the segments belongs to the target.
#pragma once

#include <sweepcircle/constrained.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "fuzz_input.h"

namespace sweepcircle::fuzz {

struct Pslg {
  int mode = 0;
  std::vector<Point2> points;
  std::vector<Segment> segments;  // empty when there are no points
  bool finite = true;             // every coordinate finite
};

inline Pslg read_pslg(ByteReader& in) {
  Pslg g;
  g.mode = in.u8() % 3;
  const std::size_t n = in.u8(), m = in.u8();
  g.points.resize(n);
  for (Point2& q : g.points) {
    switch (g.mode) {
      case 0: q = {double(in.u8() % 9), double(in.u8() % 9)}; break;
      case 1: q = {in.raw_double(), in.raw_double()}; break;
      default: {
        const double x = double(in.u8() % 7), y = double(in.u8() % 7);
        q = {nudge(x, nudge_amount(in)), nudge(y, nudge_amount(in))};
      }
    }
    g.finite = g.finite && std::isfinite(q.x) && std::isfinite(q.y);
  }
  if (n == 0) return g;
  g.segments.resize(m);
  for (Segment& s : g.segments)
    s = {static_cast<std::uint32_t>(in.u8() % n), static_cast<std::uint32_t>(in.u8() % n)};
  return g;
}

}  // namespace sweepcircle::fuzz
