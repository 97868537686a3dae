// SPDX-License-Identifier: MIT
// sweepcircle: point-set generators -- the paper's distributions (Figure 14, the tilted grids of
// Table 2, the boundary sets of Table 4) and the degenerate families that break other codes.
//
// Deterministic for a given (family, n, seed, tilt) on every platform: the random numbers come
// from std::mt19937_64 (fully specified by the standard) and are turned into doubles here, not by
// the implementation-defined std distributions.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <sweepcircle/types.h>

namespace sweepcircle {
namespace point_sets {

enum class Family {
  uniform,           ///< uniform in the unit square
  gaussian,          ///< standard normal in x and y
  clusters,          ///< Gaussian clusters (sigma 0.005) around uniform centres in the unit square
  grid,              ///< a side x side integer grid, rotated by `tilt` degrees (rounded)
  circle,            ///< on the unit circle, rounded to doubles (nearly cocircular)
  cocircular,        ///< integer points exactly on one circle (lattice points of x^2+y^2=R^2)
  collinear,         ///< exactly collinear: (3i, 7i) for a shuffled i
  nearly_collinear,  ///< on y = 0.3 x + 0.1, rounded to doubles
  boundary,          ///< points on the outlines of a few shapes, with tiny jitter (Table 4 style)
  duplicates,        ///< n picks among sqrt(n) distinct integer points (many exact repeats)
  // Outline data (CAD/FEM/GIS boundaries: nodes on exactly straight or densified curves, nothing
  // inside) -- the inputs that defeat a sweep's order.
  square_outline,     ///< the outline of a square, evenly spaced nodes, exactly collinear sides
  two_squares,        ///< two square outlines side by side: the bounding-box centre outside both
  rectangle_outline,  ///< the outline of a 1:8 rectangle, evenly spaced nodes
  circles,            ///< the outlines of ~sqrt(n)/8 random circles, evenly spaced nodes
  footprints,         ///< axis-aligned rectangles with integer corners, nodes every 0.5
  contours,           ///< nested closed contour lines (wobbly rings around one centre)
  // Inputs without a usable pole for the sweep (issue 16's pathologies).
  ulp_lattice,        ///< a lattice of integers in [2^52, 2^53): spacing = the coordinates' ulp
  subnormal_lattice,  ///< the lattice k * 2^-1074 (the smallest subnormal spacing)
  far_point,          ///< uniform in the unit square plus one point at (1e200, 1e200)
};

inline const std::vector<std::pair<Family, const char*>>& family_names() {
  static const std::vector<std::pair<Family, const char*>> names = {
      {Family::uniform, "uniform"},       {Family::gaussian, "gaussian"},
      {Family::clusters, "clusters"},     {Family::grid, "grid"},
      {Family::circle, "circle"},         {Family::cocircular, "cocircular"},
      {Family::collinear, "collinear"},   {Family::nearly_collinear, "nearly_collinear"},
      {Family::boundary, "boundary"},     {Family::duplicates, "duplicates"},
      {Family::square_outline, "square_outline"}, {Family::two_squares, "two_squares"},
      {Family::rectangle_outline, "rectangle_outline"}, {Family::circles, "circles"},
      {Family::footprints, "footprints"}, {Family::contours, "contours"},
      {Family::ulp_lattice, "ulp_lattice"}, {Family::subnormal_lattice, "subnormal_lattice"},
      {Family::far_point, "far_point"},
  };
  return names;
}

inline const char* family_name(Family f) {
  for (const auto& [family, name] : family_names())
    if (family == f) return name;
  return "?";
}

/// Throws std::invalid_argument naming the known families when `name` is none of them.
inline Family parse_family(const std::string& name) {
  std::string known;
  for (const auto& [family, n] : family_names()) {
    if (name == n) return family;
    known += known.empty() ? n : std::string(", ") + n;
  }
  throw std::invalid_argument("unknown distribution '" + name + "' (known: " + known + ")");
}

/// Uniform double in [0, 1) from 53 random bits.
inline double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }

/// Standard normal by Box-Muller (deterministic given the generator).
inline double normal(std::mt19937_64& rng) {
  constexpr double two_pi = 6.283185307179586;
  double u = unit(rng);
  while (u == 0) u = unit(rng);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(two_pi * unit(rng));
}

/// Fisher-Yates with the project's own index draw (std::shuffle is implementation-defined).
template <class T>
void shuffle(std::vector<T>& v, std::mt19937_64& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng() % i]);
}

/// Integer lattice points on x^2 + y^2 = R^2 with R = 5*13*17*29*37 (972 points), in angular order.
inline std::vector<Point2> cocircular_lattice() {
  const std::int64_t r = 5LL * 13 * 17 * 29 * 37;
  std::vector<Point2> quarter;
  for (std::int64_t x = 0; x < r; ++x) {
    const std::int64_t y2 = r * r - x * x;
    auto y = static_cast<std::int64_t>(std::sqrt(static_cast<double>(y2)));
    while (y * y > y2) --y;
    while ((y + 1) * (y + 1) <= y2) ++y;
    if (y * y == y2) quarter.push_back({static_cast<double>(x), static_cast<double>(y)});
  }
  std::vector<Point2> all;  // rotate the first quadrant (x >= 0, y > 0) by 0, 90, 180, 270 degrees
  for (int q = 0; q < 4; ++q)
    for (const Point2& p : quarter) {
      if (p.y == 0) continue;
      const Point2 rotated = q == 0 ? p : q == 1 ? Point2{-p.y, p.x} : q == 2 ? Point2{-p.x, -p.y} : Point2{p.y, -p.x};
      all.push_back(rotated);
    }
  return all;
}

/// n nodes evenly spaced along the closed outline of the rectangle [x0, x0 + w] x [y0, y0 + h]
/// (node k at arc length k * perimeter / n), appended to p.
inline void rectangle_nodes(std::vector<Point2>& p, std::size_t n, double x0, double y0, double w, double h) {
  const double perimeter = 2 * (w + h);
  for (std::size_t k = 0; k < n; ++k) {
    double s = perimeter * static_cast<double>(k) / static_cast<double>(n);
    if (s < w) { p.push_back({x0 + s, y0}); continue; }
    s -= w;
    if (s < h) { p.push_back({x0 + w, y0 + s}); continue; }
    s -= h;
    if (s < w) { p.push_back({x0 + w - s, y0 + h}); continue; }
    s -= w;
    p.push_back({x0, y0 + h - s});
  }
}

/// A square lattice side x side of a + i * step, a + j * step, shuffled, first n kept.
inline std::vector<Point2> lattice(std::size_t n, double a, double step, std::mt19937_64& rng) {
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  std::vector<Point2> p;
  for (std::size_t i = 0; i < side; ++i)
    for (std::size_t j = 0; j < side; ++j)
      p.push_back({a + static_cast<double>(i) * step, a + static_cast<double>(j) * step});
  shuffle(p, rng);
  p.resize(n);
  return p;
}

/// n points of `family`. `tilt` (degrees) applies to grid only.
inline std::vector<Point2> generate(Family family, std::size_t n, std::uint64_t seed = 1,
                                    double tilt = 0) {
  std::mt19937_64 rng(seed);
  std::vector<Point2> p;
  p.reserve(n);
  switch (family) {
    case Family::uniform:
      for (std::size_t i = 0; i < n; ++i) p.push_back({unit(rng), unit(rng)});
      break;
    case Family::gaussian:
      for (std::size_t i = 0; i < n; ++i) p.push_back({normal(rng), normal(rng)});
      break;
    case Family::clusters: {
      const std::size_t k = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(double(n)) / 10));
      std::vector<Point2> centre(k);
      for (auto& c : centre) c = {unit(rng), unit(rng)};
      for (std::size_t i = 0; i < n; ++i) {
        const Point2& c = centre[rng() % k];
        p.push_back({c.x + 0.005 * normal(rng), c.y + 0.005 * normal(rng)});
      }
      break;
    }
    case Family::grid: {
      const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
      const double a = tilt * 3.14159265358979323846 / 180.0;
      const double c = std::cos(a), s = std::sin(a);
      for (std::size_t i = 0; i < side && p.size() < n; ++i)
        for (std::size_t j = 0; j < side && p.size() < n; ++j) {
          const double x = static_cast<double>(i), y = static_cast<double>(j);
          p.push_back(tilt == 0 ? Point2{x, y} : Point2{x * c - y * s, x * s + y * c});
        }
      shuffle(p, rng);
      break;
    }
    case Family::circle:
      for (std::size_t i = 0; i < n; ++i) {
        const double a = 6.283185307179586 * unit(rng);
        p.push_back({std::cos(a), std::sin(a)});
      }
      break;
    case Family::cocircular: {
      std::vector<Point2> all = cocircular_lattice();
      shuffle(all, rng);
      for (std::size_t i = 0; i < n; ++i) p.push_back(all[i % all.size()]);
      break;
    }
    case Family::collinear:
      for (std::size_t i = 0; i < n; ++i) p.push_back({3.0 * double(i), 7.0 * double(i)});
      shuffle(p, rng);
      break;
    case Family::nearly_collinear:
      for (std::size_t i = 0; i < n; ++i) {
        const double x = unit(rng);
        p.push_back({x, 0.3 * x + 0.1});
      }
      break;
    case Family::boundary:
      for (std::size_t i = 0; i < n; ++i) {
        const double t = unit(rng), jitter = 1e-4 * (unit(rng) - 0.5);
        switch (rng() % 3) {
          case 0: {  // a circle
            const double a = 6.283185307179586 * t;
            p.push_back({0.3 + (0.2 + jitter) * std::cos(a), 0.3 + (0.2 + jitter) * std::sin(a)});
            break;
          }
          case 1: {  // a square outline
            const double u = 4 * t;
            const int side = static_cast<int>(u);
            const double f = u - side;
            const double x = side == 0 ? f : side == 1 ? 1 : side == 2 ? 1 - f : 0;
            const double y = side == 0 ? 0 : side == 1 ? f : side == 2 ? 1 : 1 - f;
            p.push_back({0.6 + 0.3 * x + jitter, 0.6 + 0.3 * y});
            break;
          }
          default: {  // a five-pointed star-like curve
            const double a = 6.283185307179586 * t;
            const double r = 0.15 * (1 + 0.5 * std::cos(5 * a)) + jitter;
            p.push_back({0.75 + r * std::cos(a), 0.25 + r * std::sin(a)});
          }
        }
      }
      break;
    case Family::duplicates: {
      const std::size_t m = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(double(n))));
      for (std::size_t i = 0; i < n; ++i)
        p.push_back({static_cast<double>(rng() % m), static_cast<double>(rng() % m)});
      break;
    }
    case Family::square_outline:
      rectangle_nodes(p, n, 0, 0, 1, 1);
      shuffle(p, rng);
      break;
    case Family::two_squares:
      rectangle_nodes(p, n / 2, 0, 0, 1, 1);
      rectangle_nodes(p, n - n / 2, 1.5, 0, 1, 1);
      shuffle(p, rng);
      break;
    case Family::rectangle_outline:
      rectangle_nodes(p, n, 0, 0, 8, 1);
      shuffle(p, rng);
      break;
    case Family::circles: {
      const std::size_t k = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(double(n)) / 8));
      for (std::size_t c = 0; c < k; ++c) {
        const double cx = unit(rng), cy = unit(rng), r = 0.01 + 0.05 * unit(rng);
        const std::size_t m = n / k + (c < n % k ? 1 : 0);
        for (std::size_t i = 0; i < m; ++i) {
          const double a = 6.283185307179586 * static_cast<double>(i) / static_cast<double>(m);
          p.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
        }
      }
      shuffle(p, rng);
      break;
    }
    case Family::footprints: {
      // Rectangles on an integer map, perimeters densified every 0.5 (so 2 * perimeter nodes).
      const double side = std::max(16.0, std::floor(std::sqrt(static_cast<double>(n)) * 2));
      while (p.size() < n) {
        const double w = 1 + static_cast<double>(rng() % 12), h = 1 + static_cast<double>(rng() % 12);
        const double x = static_cast<double>(rng() % static_cast<std::uint64_t>(side));
        const double y = static_cast<double>(rng() % static_cast<std::uint64_t>(side));
        const auto nodes = static_cast<std::size_t>(4 * (w + h));
        rectangle_nodes(p, std::min(nodes, n - p.size()), x, y, w, h);
      }
      shuffle(p, rng);
      break;
    }
    case Family::contours: {
      // Rings r_k(a) = k + 0.3 sin(3a + k) around the origin, about 2 pi r_k nodes per unit of
      // radius (evenly spaced in angle), rings added until n nodes.
      const auto rings = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(static_cast<double>(n) / 6.283185307179586)));
      std::size_t total = 0;
      for (std::size_t k = 1; k <= rings; ++k) total += k;
      for (std::size_t k = 1; k <= rings && p.size() < n; ++k) {
        const std::size_t m = k == rings ? n - p.size() : std::max<std::size_t>(3, n * k / total);
        for (std::size_t i = 0; i < m && p.size() < n; ++i) {
          const double a = 6.283185307179586 * static_cast<double>(i) / static_cast<double>(m);
          const double r = static_cast<double>(k) + 0.3 * std::sin(3 * a + static_cast<double>(k));
          p.push_back({r * std::cos(a), r * std::sin(a)});
        }
      }
      shuffle(p, rng);
      break;
    }
    case Family::ulp_lattice:
      p = lattice(n, 0x1p52, 1, rng);
      break;
    case Family::subnormal_lattice:
      p = lattice(n, 0, 0x1p-1074, rng);
      break;
    case Family::far_point:
      for (std::size_t i = 0; i + 1 < n; ++i) p.push_back({unit(rng), unit(rng)});
      if (n > 0) p.push_back({1e200, 1e200});
      break;
  }
  return p;
}

/// x -> x * scale + offset for every coordinate (for tiny, huge and offset variants).
inline std::vector<Point2> transformed(std::vector<Point2> p, double scale, double offset_x = 0,
                                       double offset_y = 0) {
  for (Point2& q : p) q = {q.x * scale + offset_x, q.y * scale + offset_y};
  return p;
}

}  // namespace point_sets
}  // namespace sweepcircle
