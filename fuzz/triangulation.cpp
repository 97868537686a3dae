// SPDX-License-Identifier: MIT
// Fuzz target: triangulate() on hostile point sets.
//
// Aborts (printing the points in hex) when
//   - triangulate throws anything but InvalidInputError, or throws it for finite input, or does
//     not throw it for non-finite input, or names the wrong point;
//   - verify() (exact) rejects the result -- every input;
//   - the reversed input gives a different triangle set (the output is canonical) -- every input;
//   - the exact reference kernel gives a different triangle set (inputs up to exact_limit points);
//   - CGAL's Delaunay_triangulation_2<Epick> gives a different triangle set (when built with
//     CGAL, inputs up to cgal_limit points; compared by vertex coordinates, so duplicates merge
//     the same way in both).
// The limits keep every input well under 10 ms on average under ASan (issue 13: >= 300 exec/s
// in the OSS-Fuzz build), with none near a second; fuzz/README.md has the measured figures.
//
// Input: byte 0 chooses the point-set mode, bytes 1-2 the point count (up to max_points), the
// rest feeds the mode (fuzz_input.h's ByteReader pads with zeros).
#include <sweepcircle/triangulation.h>
#include <sweepcircle/verify.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

#include "fuzz_input.h"

#if SWEEPCIRCLE_FUZZ_HAVE_CGAL
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#endif

namespace {

using sweepcircle::Point2;
using sweepcircle::fuzz::ByteReader;

constexpr std::size_t max_points = 600;
// Inputs up to this many points are also triangulated with the exact reference kernel, and up
// to cgal_limit with CGAL.
constexpr std::size_t exact_limit = 48;
#if SWEEPCIRCLE_FUZZ_HAVE_CGAL
constexpr std::size_t cgal_limit = 200;
#endif
// The reference runs only when the adaptive triangulation needed few big-number predicate
// evaluations: the reference evaluates every predicate that way, so on inputs with extreme
// exponent spreads (thousands of big-number calls for a handful of points) it would multiply
// the cost of a slow input instead of adding to a fast one.
constexpr std::uint64_t exact_big_number_limit = 200;
// The reference kernel: exact integers after scaling by a power of two (no rationals, with or
// without GMP: rational gcds took seconds on issue 13's timeout input, 40 ms with GMP).
using ReferenceKernel = sweepcircle::ExactKernel<sweepcircle::DefaultExactInteger>;

using Triangle = std::array<Point2, 3>;

bool less(const Point2& a, const Point2& b) { return sweepcircle::lexicographically_less(a, b); }

/// A triangle by its coordinates, rotated (orientation kept) so the smallest vertex comes first.
Triangle normalized(Point2 a, Point2 b, Point2 c) {
  if (less(b, a) && !less(c, b)) return {b, c, a};
  if (less(c, a) && less(c, b)) return {c, a, b};
  return {a, b, c};
}

bool triangle_less(const Triangle& s, const Triangle& t) {
  for (int k = 0; k < 3; ++k) {
    if (less(s[k], t[k])) return true;
    if (less(t[k], s[k])) return false;
  }
  return false;
}

bool same(const std::vector<Triangle>& s, const std::vector<Triangle>& t) {
  if (s.size() != t.size()) return false;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (s[i][k] != t[i][k]) return false;
  return true;
}

std::vector<Triangle> triangle_set(const std::vector<Point2>& p,
                                   const sweepcircle::Triangulation& t) {
  std::vector<Triangle> out;
  for (std::size_t i = 0; i + 2 < t.triangles.size(); i += 3)
    out.push_back(normalized(p[t.triangles[i]], p[t.triangles[i + 1]], p[t.triangles[i + 2]]));
  std::sort(out.begin(), out.end(), triangle_less);
  return out;
}

[[noreturn]] void fail(const std::vector<Point2>& p, const char* what,
                       const std::string& detail = {}) {
  std::fprintf(stderr, "sweepcircle fuzz: triangulation: %s\n%s\n%zu points (x y as %%a, bits):\n",
               what, detail.c_str(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    std::fprintf(stderr, "  %zu %a %a  0x%016llx 0x%016llx\n", i, p[i].x, p[i].y,
                 static_cast<unsigned long long>(sweepcircle::fuzz::bits_of(p[i].x)),
                 static_cast<unsigned long long>(sweepcircle::fuzz::bits_of(p[i].y)));
  std::fflush(stderr);
  std::abort();
}

/// Bytes -> points. Modes: raw doubles; a coarse lattice (collinear and cocircular subsets,
/// repeats); a tilted grid; a few points repeated many times; points on one lattice circle.
std::vector<Point2> decode_points(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  const int mode = in.u8() % 5;
  std::size_t n = in.u16() % (max_points + 1);
  std::vector<Point2> p;
  switch (mode) {
    case 0: {  // raw IEEE bits, as many points as there are bytes for
      n = std::min(n, in.remaining() / 16);
      for (std::size_t i = 0; i < n; ++i) {
        const double x = in.raw_double();
        p.push_back({x, in.raw_double()});
      }
      break;
    }
    case 1: {  // coarse lattice k x k, scale 2^e (subnormal to huge), offset 2^(e+shift)
      const int k = 2 + in.u8() % 15;
      const int e = static_cast<int>(in.u16() % 2048) - 1074;
      const double scale = std::ldexp(1.0, e);
      // shift > 53: the offset rounds the lattice (nearly, not exactly, collinear/cocircular).
      const int shift = in.u8() % 80;
      const double ox = shift ? std::ldexp(1.0 + in.u16() / 65536.0, e + shift) : 0.0;
      const double oy = shift ? std::ldexp(1.0 + in.u16() / 65536.0, e + shift) : 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const int x = in.u8() % k, y = in.u8() % k;
        p.push_back({ox + x * scale, oy + y * scale});
      }
      break;
    }
    case 2: {  // a grid rotated by a random angle (rounded: nearly collinear/cocircular rows)
      const int m = 2 + in.u8() % 40;
      const double angle = in.unit(0.0, 6.283185307179586);
      const double scale = std::ldexp(1.0, static_cast<int>(in.u8() % 64) - 32);
      const double c = std::cos(angle) * scale, s = std::sin(angle) * scale;
      n = std::min<std::size_t>(n, static_cast<std::size_t>(m) * m);
      for (std::size_t i = 0; i < n; ++i) {
        const double x = static_cast<double>(i % m), y = static_cast<double>(i / m);
        p.push_back({c * x - s * y, s * x + c * y});
      }
      break;
    }
    case 3: {  // few distinct points, many copies
      std::vector<Point2> distinct(1 + in.u8() % 8);
      for (auto& q : distinct) q = {static_cast<double>(in.s8()), static_cast<double>(in.s8())};
      for (std::size_t i = 0; i < n; ++i) p.push_back(distinct[in.u8() % distinct.size()]);
      break;
    }
    default: {  // points of one integer circle (exactly cocircular), plus a few inside/outside
      const long r2 = sweepcircle::fuzz::detail::circle_radii2[in.u8() % 9];
      const auto circle = sweepcircle::fuzz::detail::circle_lattice(r2);
      const double scale = sweepcircle::fuzz::scale_factor(in);
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t b = in.u8();
        const auto& q = circle[b % circle.size()];
        const double x = b >= 240 ? in.s8() : static_cast<double>(q[0]);
        const double y = b >= 240 ? in.s8() : static_cast<double>(q[1]);
        p.push_back({x * scale, y * scale});
      }
      break;
    }
  }
  return p;
}

#if SWEEPCIRCLE_FUZZ_HAVE_CGAL
std::vector<Triangle> cgal_triangle_set(const std::vector<Point2>& p) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_2> q;
  q.reserve(p.size());
  for (const auto& v : p) q.emplace_back(v.x, v.y);
  CGAL::Delaunay_triangulation_2<K> dt(q.begin(), q.end());
  std::vector<Triangle> out;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    const auto& a = f->vertex(0)->point();
    const auto& b = f->vertex(1)->point();
    const auto& c = f->vertex(2)->point();
    out.push_back(normalized({a.x(), a.y()}, {b.x(), b.y()}, {c.x(), c.y()}));
  }
  std::sort(out.begin(), out.end(), triangle_less);
  return out;
}
#endif

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sweepcircle;
  const std::vector<Point2> p = decode_points(data, size);
  const auto first_bad = std::find_if(p.begin(), p.end(), [](const Point2& q) {
    return !std::isfinite(q.x) || !std::isfinite(q.y);
  });

  Triangulation t;
  Counting<AdaptiveKernel> counting;  // the same predicates, counted by stage
  try {
    t = triangulate(p.data(), p.size(), Options{}, counting);
  } catch (const InvalidInputError& e) {
    if (first_bad == p.end()) fail(p, "InvalidInputError on finite input", e.what());
    if (e.index() != static_cast<std::size_t>(first_bad - p.begin()))
      fail(p, "InvalidInputError names the wrong point", e.what());
    return 0;
  } catch (const std::exception& e) {
    fail(p, "unexpected exception", e.what());
  } catch (...) {
    fail(p, "unexpected non-standard exception");
  }
  if (first_bad != p.end()) fail(p, "non-finite input accepted");

  const VerifyReport report = verify(p.data(), p.size(), t);
  if (!report.ok()) fail(p, "verify failed", report.summary());

  const std::vector<Triangle> triangles = triangle_set(p, t);
  try {
    const std::vector<Point2> reversed(p.rbegin(), p.rend());
    if (!same(triangles, triangle_set(reversed, triangulate<AdaptiveKernel>(reversed.data(),
                                                                            reversed.size()))))
      fail(p, "reversed input gives other triangles (output not canonical)");
    std::uint64_t big_number = 0;
    for (const Predicate q : {Predicate::orient2d, Predicate::incircle, Predicate::compare_distance})
      big_number += counting.counts().stage(q, AdaptiveStage::big_number);
    if (p.size() <= exact_limit && big_number <= exact_big_number_limit &&
        !same(triangles, triangle_set(p, triangulate<ReferenceKernel>(p.data(), p.size()))))
      fail(p, "AdaptiveKernel and the exact reference kernel give different triangulations");
  } catch (const std::exception& e) {
    fail(p, "unexpected exception", e.what());
  }
#if SWEEPCIRCLE_FUZZ_HAVE_CGAL
  if (p.size() > cgal_limit) return 0;
  const std::vector<Triangle> cgal = cgal_triangle_set(p);
  if (!same(triangles, cgal)) {
    fail(p, "sweepcircle and CGAL Delaunay_triangulation_2<Epick> differ",
         std::to_string(triangles.size()) + " vs " + std::to_string(cgal.size()) + " triangles");
  }
#endif
  return 0;
}
