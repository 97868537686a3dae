// SPDX-License-Identifier: MIT
// sweepcircle: generators of planar straight-line graphs (domains for the constrained
// triangulation): points, segments between them, hole seeds and region seeds, as a .poly holds
// them. Deterministic for a given (family, n, seed), as point_sets.h (whose uniform points fill
// the domains' interiors). No segment crosses another, so every family triangulates under
// CrossingPolicy::reject (a random point landing exactly on a segment would only split it); the domain is meant to be read as Triangle's
// -p reads it (the exterior eaten up to the outer outline, the holes eaten from their seeds).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <sweepcircle/point_sets.h>
#include <sweepcircle/types.h>

namespace sweepcircle {
namespace point_sets {

enum class PslgFamily {
  square_holes,  ///< the unit square's outline with a grid of square holes, points inside
  plate,         ///< a 2 x 1 plate with a grid of circular holes (polygons), points inside
  nested,        ///< nested circular contours, each ring a region (attribute 1, 2, ...), points inside
  random_map,    ///< random non-crossing segments (one per cell of a grid) in a square outline, points
};

inline const std::vector<std::pair<PslgFamily, const char*>>& pslg_family_names() {
  static const std::vector<std::pair<PslgFamily, const char*>> names = {
      {PslgFamily::square_holes, "square_holes"},
      {PslgFamily::plate, "plate"},
      {PslgFamily::nested, "nested"},
      {PslgFamily::random_map, "random_map"},
  };
  return names;
}

/// Whether `name` is a PSLG family (sets `family`).
inline bool find_pslg_family(const std::string& name, PslgFamily& family) {
  for (const auto& [f, n] : pslg_family_names())
    if (name == n) {
      family = f;
      return true;
    }
  return false;
}

struct PslgRegion {
  Point2 point;
  double attribute;
};

struct Pslg {
  std::vector<Point2> points;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> segments;  ///< 0-based point indices
  std::vector<Point2> holes;
  std::vector<PslgRegion> regions;
};

namespace detail {

/// A closed polygon of the points from `first` on (already appended) into `g.segments`.
inline void close_polygon(Pslg& g, std::size_t first) {
  const std::size_t k = g.points.size() - first;
  for (std::size_t i = 0; i < k; ++i)
    g.segments.emplace_back(static_cast<std::uint32_t>(first + i), static_cast<std::uint32_t>(first + (i + 1) % k));
}

inline void add_circle(Pslg& g, double cx, double cy, double r, std::size_t sides) {
  const std::size_t first = g.points.size();
  const double pi = 3.14159265358979323846;
  for (std::size_t i = 0; i < sides; ++i) {
    const double a = 2 * pi * static_cast<double>(i) / static_cast<double>(sides);
    g.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  close_polygon(g, first);
}

inline void add_rectangle(Pslg& g, double x0, double y0, double x1, double y1) {
  const std::size_t first = g.points.size();
  g.points.insert(g.points.end(), {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
  close_polygon(g, first);
}

/// Appends uniform points (point_sets' uniform family, scaled by (sx, sy)) for which `keep` holds
/// until the graph has n points; new seeds are drawn while too few are kept.
template <class Keep>
void fill(Pslg& g, std::size_t n, std::uint64_t seed, double sx, double sy, Keep keep) {
  for (std::uint64_t round = 0; g.points.size() < n && round < 64; ++round) {
    const std::size_t want = n - g.points.size();
    for (const Point2& u : generate(Family::uniform, 2 * want + 16, seed + round)) {
      const Point2 p{u.x * sx, u.y * sy};
      if (!keep(p)) continue;
      g.points.push_back(p);
      if (g.points.size() == n) break;
    }
  }
}

}  // namespace detail

/// About n points of `family` (at least the outlines'; about half of them on outlines -- for
/// square_holes 4 per hole -- and the rest inside the domain), with its segments, hole seeds and
/// region seeds.
inline Pslg generate_pslg(PslgFamily family, std::size_t n, std::uint64_t seed = 1) {
  Pslg g;
  const double root = std::sqrt(static_cast<double>(n));
  switch (family) {
    case PslgFamily::square_holes: {
      const std::size_t k = std::max<std::size_t>(1, static_cast<std::size_t>(root / 8));  // k x k holes
      detail::add_rectangle(g, 0, 0, 1, 1);
      const double cell = 1.0 / static_cast<double>(k), half = 0.25 * cell;
      std::vector<Point2> centres;
      for (std::size_t i = 0; i < k; ++i)
        for (std::size_t j = 0; j < k; ++j) {
          const Point2 c{(static_cast<double>(i) + 0.5) * cell, (static_cast<double>(j) + 0.5) * cell};
          detail::add_rectangle(g, c.x - half, c.y - half, c.x + half, c.y + half);
          g.holes.push_back(c);
          centres.push_back(c);
        }
      detail::fill(g, n, seed, 1, 1, [&](const Point2& p) {
        const auto i = std::min(k - 1, static_cast<std::size_t>(p.x / cell));
        const auto j = std::min(k - 1, static_cast<std::size_t>(p.y / cell));
        const Point2& c = centres[i * k + j];
        return p.x > 0 && p.y > 0 && (std::fabs(p.x - c.x) > half || std::fabs(p.y - c.y) > half);
      });
      break;
    }
    case PslgFamily::plate: {
      const std::size_t rows = std::max<std::size_t>(1, static_cast<std::size_t>(root / 12)), cols = 2 * rows;
      const std::size_t holes = rows * cols;
      const std::size_t sides = std::max<std::size_t>(8, n / (2 * holes));
      detail::add_rectangle(g, 0, 0, 2, 1);
      const double cell = 1.0 / static_cast<double>(rows), r = 0.3 * cell;
      for (std::size_t i = 0; i < cols; ++i)
        for (std::size_t j = 0; j < rows; ++j) {
          const double cx = (static_cast<double>(i) + 0.5) * cell, cy = (static_cast<double>(j) + 0.5) * cell;
          detail::add_circle(g, cx, cy, r, sides);
          g.holes.push_back({cx, cy});
        }
      detail::fill(g, n, seed, 2, 1, [&](const Point2& p) {
        const auto i = std::min(cols - 1, static_cast<std::size_t>(p.x / cell));
        const auto j = std::min(rows - 1, static_cast<std::size_t>(p.y / cell));
        const double dx = p.x - (static_cast<double>(i) + 0.5) * cell, dy = p.y - (static_cast<double>(j) + 0.5) * cell;
        return p.x > 0 && p.y > 0 && dx * dx + dy * dy > r * r;  // outside the circle, so off the polygon
      });
      break;
    }
    case PslgFamily::nested: {
      const std::size_t rings = std::max<std::size_t>(2, std::min<std::size_t>(10, static_cast<std::size_t>(root / 4)));
      const std::size_t sides = std::max<std::size_t>(8, n / (2 * rings));
      // Contour c (1-based) has radius c / rings around (0.5, 0.5), scaled to 0.5; region c is the
      // ring between contours c - 1 and c.
      const auto radius = [&](std::size_t c) { return 0.5 * static_cast<double>(c) / static_cast<double>(rings); };
      for (std::size_t c = 1; c <= rings; ++c) {
        detail::add_circle(g, 0.5, 0.5, radius(c), sides);
        g.regions.push_back({{0.5 + 0.5 * (radius(c - 1) + radius(c)), 0.5}, static_cast<double>(c)});
      }
      const double pi = 3.14159265358979323846, inset = std::cos(pi / static_cast<double>(sides));
      detail::fill(g, n, seed, 1, 1, [&](const Point2& p) {
        // Away from every contour: between the circumscribed circle of one polygon and the
        // inscribed circle of the next, or inside the innermost polygon's inscribed circle.
        const double d = std::hypot(p.x - 0.5, p.y - 0.5);
        for (std::size_t c = 1; c <= rings; ++c)
          if (d > radius(c) * inset * 0.999 && d < radius(c) * 1.001) return false;
        return d < radius(rings) * inset * 0.999;
      });
      break;
    }
    case PslgFamily::random_map: {
      // One random segment inside each cell of a grid x grid (a margin keeps cells apart), in
      // the unit square's outline; the rest uniform points.
      const std::size_t grid = std::max<std::size_t>(1, static_cast<std::size_t>(root / 2));
      detail::add_rectangle(g, 0, 0, 1, 1);
      const double cell = 1.0 / static_cast<double>(grid), margin = 0.1 * cell;
      std::mt19937_64 rng(seed);
      const auto inside = [&](double lo) { return lo + margin + unit(rng) * (cell - 2 * margin); };
      for (std::size_t i = 0; i < grid; ++i)
        for (std::size_t j = 0; j < grid; ++j) {
          const double x = static_cast<double>(i) * cell, y = static_cast<double>(j) * cell;
          const auto a = static_cast<std::uint32_t>(g.points.size());
          g.points.push_back({inside(x), inside(y)});
          Point2 b{inside(x), inside(y)};
          if (b == g.points.back()) b.x = x + cell - margin;  // never zero-length
          g.points.push_back(b);
          g.segments.emplace_back(a, a + 1);
        }
      detail::fill(g, n, seed + 1, 1, 1, [](const Point2& p) { return p.x > 0 && p.y > 0; });
      break;
    }
  }
  return g;
}

}  // namespace point_sets
}  // namespace sweepcircle
