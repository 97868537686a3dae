// SPDX-License-Identifier: MIT
// Inputs of the predicate benchmarks, shared by the sweepcircle and the CGAL translation units
// (the CGAL one is compiled with CGAL's -frounding-math, which must not touch ours).
// Deterministic: every run and every kernel sees the same points.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <sweepcircle/kernel.h>

namespace bench_kernel {

namespace sc = sweepcircle;

/// How a benchmark walks its points: consecutive windows of a small array (streaming), or
/// random indices into a big array (gathered, as a triangulation calls the predicates).
struct Workload {
  std::vector<sc::Point2> points;
  std::vector<std::uint32_t> index;  // empty: streaming
  std::vector<sc::Point3> points3;
};

inline constexpr std::size_t stream_size = 1 << 12;   // 64 KiB of Point2: stays in L2
inline constexpr std::size_t gather_size = 1 << 20;   // 16 MiB: the gathers miss the caches
inline constexpr std::size_t gather_queries = 1 << 12;

inline std::mt19937_64& rng() {
  static std::mt19937_64 r(20260613);
  return r;
}

/// v moved by k ulps (towards +inf for k > 0: the kernel's one definition; this file's own
/// stepped towards 2v +- 1, the other way for v < -1, until 2026-12-20).
inline double ulps(double v, int k) { return sc::detail::ulps_away(v, k); }

inline std::vector<sc::Point2> unit_square(std::size_t n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<sc::Point2> p(n);
  for (auto& q : p) q = {u(rng()), u(rng())};
  return p;
}

inline const Workload& random_stream() {
  static const Workload w = [] {
    Workload w;
    w.points = unit_square(stream_size);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    w.points3.resize(stream_size);
    for (auto& q : w.points3) q = {u(rng()), u(rng()), u(rng())};
    return w;
  }();
  return w;
}

inline const Workload& random_gather() {
  static const Workload w = [] {
    Workload w;
    w.points = unit_square(gather_size);
    std::uniform_int_distribution<std::uint32_t> i(0, gather_size - 1);
    w.index.resize(4 * gather_queries);
    for (auto& k : w.index) k = i(rng());
    return w;
  }();
  return w;
}

/// On y = x, each coordinate moved by up to 2 ulps: orient2d of any three is nearly zero.
inline const Workload& near_line() {
  static const Workload w = [] {
    Workload w;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::uniform_int_distribution<int> k(-2, 2);
    w.points.resize(stream_size);
    for (auto& q : w.points) {
      const double t = u(rng());
      q = {ulps(t, k(rng())), ulps(t, k(rng()))};
    }
    return w;
  }();
  return w;
}

/// On the unit circle, rounded to doubles: incircle of any four is nearly zero.
inline const Workload& near_circle() {
  static const Workload w = [] {
    Workload w;
    std::uniform_real_distribution<double> a(0.0, 6.283185307179586);
    w.points.resize(stream_size);
    for (auto& q : w.points) {
      const double t = a(rng());
      q = {std::cos(t), std::sin(t)};
    }
    return w;
  }();
  return w;
}

/// Exactly degenerate integer input: the lattice points of the circle x^2 + y^2 = 5525^2 offset
/// by (1000, 2000), shuffled (every four are cocircular).
inline const Workload& degenerate_circle() {
  static const Workload w = [] {
    std::vector<sc::Point2> circle;
    const long r = 5525;  // 5^2 * 13 * 17: many lattice points
    for (long x = -r; x <= r; ++x) {
      const long y2 = r * r - x * x;
      const long y = std::lround(std::sqrt(static_cast<double>(y2)));
      if (y * y == y2) {
        circle.push_back({1000.0 + x, 2000.0 + y});
        if (y != 0) circle.push_back({1000.0 + x, 2000.0 - y});
      }
    }
    std::shuffle(circle.begin(), circle.end(), rng());
    Workload w;
    w.points.resize(stream_size);
    for (std::size_t i = 0; i < stream_size; ++i) w.points[i] = circle[i % circle.size()];
    return w;
  }();
  return w;
}

/// Exactly degenerate integer input: integer points of the line 5x + 3y = 68 (all collinear).
inline const Workload& degenerate_line() {
  static const Workload w = [] {
    std::uniform_int_distribution<int> t(-100000, 100000);
    Workload w;
    w.points.resize(stream_size);
    for (auto& q : w.points) {
      const double s = t(rng());
      q = {3.0 * s + 7, -5.0 * s + 11};
    }
    return w;
  }();
  return w;
}

/// On the plane z = x + y, each coordinate moved by up to 2 ulps: orient3d of any four is
/// nearly zero.
inline const Workload& near_plane() {
  static const Workload w = [] {
    Workload w;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::uniform_int_distribution<int> k(-2, 2);
    w.points3.resize(stream_size);
    for (auto& q : w.points3) {
      const double x = u(rng()), y = u(rng());
      q = {ulps(x, k(rng())), ulps(y, k(rng())), ulps(x + y, k(rng()))};
    }
    return w;
  }();
  return w;
}

/// Exactly degenerate integer input: integer points of the plane 3x + 5y - 7z = 11 (coplanar).
inline const Workload& degenerate_plane() {
  static const Workload w = [] {
    std::uniform_int_distribution<int> t(-100000, 100000);
    Workload w;
    w.points3.resize(stream_size);
    for (auto& q : w.points3) {
      const double s = t(rng()), r = t(rng());  // (2, 1, 0) + s (5, -3, 0) + r (0, 7, 5)
      q = {2.0 + 5.0 * s, 1.0 - 3.0 * s + 7.0 * r, 5.0 * r};
    }
    return w;
  }();
  return w;
}

/// On the unit sphere, rounded to doubles: insphere of any five is nearly zero.
inline const Workload& near_sphere() {
  static const Workload w = [] {
    Workload w;
    std::normal_distribution<double> g(0.0, 1.0);
    w.points3.resize(stream_size);
    for (auto& q : w.points3) {
      const double x = g(rng()), y = g(rng()), z = g(rng());
      const double r = std::sqrt(x * x + y * y + z * z);
      q = {x / r, y / r, z / r};
    }
    return w;
  }();
  return w;
}

/// Exactly degenerate integer input: the lattice points of the sphere x^2 + y^2 + z^2 = 75^2
/// offset by (100, 200, 300), shuffled (every five are cospherical).
inline const Workload& degenerate_sphere() {
  static const Workload w = [] {
    std::vector<sc::Point3> sphere;
    const long r = 75;
    for (long x = -r; x <= r; ++x)
      for (long y = -r; y <= r; ++y) {
        const long z2 = r * r - x * x - y * y;
        if (z2 < 0) continue;
        const long z = std::lround(std::sqrt(static_cast<double>(z2)));
        if (z * z != z2) continue;
        sphere.push_back({100.0 + x, 200.0 + y, 300.0 + z});
        if (z != 0) sphere.push_back({100.0 + x, 200.0 + y, 300.0 - z});
      }
    std::shuffle(sphere.begin(), sphere.end(), rng());
    Workload w;
    w.points3.resize(stream_size);
    for (std::size_t i = 0; i < stream_size; ++i) w.points3[i] = sphere[i % sphere.size()];
    return w;
  }();
  return w;
}

/// The nastiest exponent mixes: every call mixes coordinates near DBL_MAX (random full
/// mantissas, exponents 1020..1023) with subnormal ones (random full mantissas), so the stage-A
/// filter overflows and every call takes the exact stage at its widest (differences of about
/// 2100 bits, dense). Points alternate which coordinate is huge, so every window mixes both.
inline double extreme_coordinate(bool huge) {
  const std::uint64_t mantissa = rng()() & 0x000fffffffffffffULL;
  const std::uint64_t sign = rng()() & 0x8000000000000000ULL;
  const std::uint64_t field = huge ? 2043 + rng()() % 3 : 0;  // 2^1020 .. 2^1023; subnormal
  std::uint64_t bits = sign | (field << 52) | (mantissa | (huge ? 0 : 1));
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

inline const Workload& extreme_mix() {
  static const Workload w = [] {
    Workload w;
    w.points.resize(stream_size);
    w.points3.resize(stream_size);
    for (std::size_t i = 0; i < stream_size; ++i) {
      const bool odd = i % 2 != 0;
      w.points[i] = {extreme_coordinate(odd), extreme_coordinate(!odd)};
      w.points3[i] = {extreme_coordinate(odd), extreme_coordinate(!odd), extreme_coordinate(i % 3 == 0)};
    }
    return w;
  }();
  return w;
}

inline void report(benchmark::State& state, std::size_t calls) {
  // Seconds per call (shown with an SI prefix: "12.3n" is 12.3 ns).
  state.counters["per_call"] = benchmark::Counter(
      static_cast<double>(calls), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/// Runs f(a, b, c, d) over the workload: consecutive windows (streaming) or gathered quadruples.
template <class Point, class F>
void run_planar(benchmark::State& state, const std::vector<Point>& points,
                const std::vector<std::uint32_t>& index, F f) {
  const Point* p = points.data();
  std::size_t calls = 0;
  if (index.empty()) {
    const std::size_t n = points.size() - 3;
    for (auto _ : state) {
      int acc = 0;
      for (std::size_t i = 0; i < n; ++i) acc += f(p[i], p[i + 1], p[i + 2], p[i + 3]);
      benchmark::DoNotOptimize(acc);
      calls += n;
    }
  } else {
    const std::uint32_t* ix = index.data();
    const std::size_t n = index.size() / 4;
    for (auto _ : state) {
      int acc = 0;
      for (std::size_t q = 0; q < n; ++q)
        acc += f(p[ix[4 * q]], p[ix[4 * q + 1]], p[ix[4 * q + 2]], p[ix[4 * q + 3]]);
      benchmark::DoNotOptimize(acc);
      calls += n;
    }
  }
  report(state, calls);
}

/// Runs f(a, b, c, d, e) over consecutive windows of the 3D points.
template <class Point, class F>
void run_spatial(benchmark::State& state, const std::vector<Point>& points, F f) {
  const Point* p = points.data();
  const std::size_t n = points.size() - 4;
  std::size_t calls = 0;
  for (auto _ : state) {
    int acc = 0;
    for (std::size_t i = 0; i < n; ++i) acc += f(p[i], p[i + 1], p[i + 2], p[i + 3], p[i + 4]);
    benchmark::DoNotOptimize(acc);
    calls += n;
  }
  report(state, calls);
}

struct Family {
  const char* name;
  const Workload& (*get)();
};

/// The workloads of each predicate (benchmark names are "predicate/workload/kernel").
inline const std::vector<Family>& orient2d_families() {
  static const std::vector<Family> f{{"random_stream", random_stream},
                                     {"random_gather", random_gather},
                                     {"near_degenerate", near_line},
                                     {"degenerate", degenerate_line},
                                     {"extreme_mix", extreme_mix}};
  return f;
}
inline const std::vector<Family>& incircle_families() {
  static const std::vector<Family> f{{"random_stream", random_stream},
                                     {"random_gather", random_gather},
                                     {"near_degenerate", near_circle},
                                     {"degenerate", degenerate_circle},
                                     {"extreme_mix", extreme_mix}};
  return f;
}
inline const std::vector<Family>& compare_distance_families() {
  static const std::vector<Family> f{{"random_stream", random_stream},
                                     {"random_gather", random_gather},
                                     {"extreme_mix", extreme_mix}};
  return f;
}
/// The 3D workloads (streaming windows of Workload::points3).
inline const std::vector<Family>& orient3d_families() {
  static const std::vector<Family> f{{"random_stream", random_stream},
                                     {"near_degenerate", near_plane},
                                     {"degenerate", degenerate_plane},
                                     {"extreme_mix", extreme_mix}};
  return f;
}
inline const std::vector<Family>& insphere_families() {
  static const std::vector<Family> f{{"random_stream", random_stream},
                                     {"near_degenerate", near_sphere},
                                     {"degenerate", degenerate_sphere},
                                     {"extreme_mix", extreme_mix}};
  return f;
}

}  // namespace bench_kernel
