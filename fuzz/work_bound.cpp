// SPDX-License-Identifier: MIT
// Fuzz target: slow inputs as a bug class. triangulate() (Algorithm::automatic) on outline-like
// point sets -- nodes along polylines of axis-parallel and sloped segments, rectangles and
// circles, at any scale -- must do work (predicate evaluations and search steps, counted by
// Stats: deterministic, not timed) within the guarantee's bound, and give a valid result.
//
// Aborts (printing the points in hex) when
//   - the work exceeds 3 (c1 n ceil(log2 n) + c0) + 128 n, c1 and c0 the sweep's budget
//     (detail::WorkBound): the sweep may spend its budget, and the incremental insertion that
//     takes over does a few dozen units per site in expectation (about 120 at most on the
//     outline families): quadratic work, thousands of units per site, is far above;
//   - verify() rejects the result.
//
// Input: byte 0 the shape count, bytes 1-2 the point count (up to max_points), then per shape a
// kind byte and its parameters (fuzz_input.h's ByteReader pads with zeros).
#include <sweepcircle/triangulation.h>
#include <sweepcircle/verify.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "fuzz_input.h"

namespace {

using sweepcircle::Point2;
using sweepcircle::fuzz::ByteReader;

constexpr std::size_t max_points = 4000;

std::vector<Point2> decode_points(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  const int shapes = 1 + in.u8() % 8;
  const std::size_t n = 3 + in.u16() % (max_points - 2);
  const double scale = std::ldexp(1.0, static_cast<int>(in.u8() % 128) - 64);
  std::vector<Point2> p;
  for (int s = 0; s < shapes && p.size() < n; ++s) {
    const std::size_t m = s == shapes - 1 ? n - p.size() : std::min(n - p.size(), std::size_t{1} + in.u16() % n);
    const double x0 = in.u8() * scale, y0 = in.u8() * scale;
    const double w = (1 + in.u8()) * scale, h = (1 + in.u8() % 64) * scale;
    switch (in.u8() % 4) {
      case 0:  // a rectangle's outline, evenly spaced nodes (exactly collinear sides)
        for (std::size_t k = 0; k < m; ++k) {
          double t = 2 * (w + h) * static_cast<double>(k) / static_cast<double>(m);
          if (t < w) p.push_back({x0 + t, y0});
          else if ((t -= w) < h) p.push_back({x0 + w, y0 + t});
          else if ((t -= h) < w) p.push_back({x0 + w - t, y0 + h});
          else p.push_back({x0, y0 + h - (t - w)});
        }
        break;
      case 1:  // a circle's outline (nearly cocircular nodes)
        for (std::size_t k = 0; k < m; ++k) {
          const double a = 6.283185307179586 * static_cast<double>(k) / static_cast<double>(m);
          p.push_back({x0 + w * std::cos(a), y0 + w * std::sin(a)});
        }
        break;
      case 2: {  // a sloped segment, nodes rounded onto it (nearly collinear)
        const double slope = (in.u8() - 128) / 16.0;
        for (std::size_t k = 0; k < m; ++k) {
          const double t = w * static_cast<double>(k) / static_cast<double>(m);
          p.push_back({x0 + t, y0 + slope * t});
        }
        break;
      }
      default:  // a few random interior points
        for (std::size_t k = 0; k < m; ++k) p.push_back({x0 + w * in.unit(0.0, 1.0), y0 + h * in.unit(0.0, 1.0)});
    }
  }
  return p;
}

[[noreturn]] void fail(const std::vector<Point2>& p, const char* what, double work, double allowed) {
  std::fprintf(stderr, "sweepcircle fuzz: work_bound: %s (work %.0f, allowed %.0f)\n%zu points (x y as %%a):\n",
               what, work, allowed, p.size());
  for (std::size_t i = 0; i < p.size(); ++i) std::fprintf(stderr, "  %zu %a %a\n", i, p[i].x, p[i].y);
  std::fflush(stderr);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<Point2> p = decode_points(data, size);
  sweepcircle::Options o;
  o.collect_stats = true;
  const sweepcircle::Triangulation t = sweepcircle::triangulate(p.data(), p.size(), o);
  if (!sweepcircle::verify(p.data(), p.size(), t).ok()) fail(p, "verify rejects the result", 0, 0);
  const auto& s = t.stats;
  const double sites = static_cast<double>(std::max<std::size_t>(s.sites, 1));
  const double work = static_cast<double>(s.incircle_tests + s.orient2d_tests + s.table_searches + s.walk_steps);
  // The table allowance of the largest hash table triangulate() makes for this many sites (h <= sites + 1).
  const sweepcircle::detail::WorkBound bound(std::min<std::size_t>(s.hash_size ? s.hash_size : 1, s.sites + 1));
  const double allowed = 3.0 * static_cast<double>(bound.total_at(s.sites)) + 128 * sites;
  if (work > allowed) fail(p, "work above the guarantee's bound", work, allowed);
  return 0;
}
