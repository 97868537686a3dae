// SPDX-License-Identifier: MIT
// sweepcircle: the quality bounds of refinement, in one place (included by refinement.h): what
// a "bad" triangle is, the statistics Triangle's -V prints, and check_quality(), which tests
// call beside verify_constrained().
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace sweepcircle {
namespace refinement_detail {

/// The area bound of triangle t: the smaller positive of the global bound and its region's.
inline double area_bound(const ConstrainedTriangulation& r, const ConstrainedOptions& domain,
                         const RefineOptions& options, std::size_t t) {
  double bound = options.max_area > 0 ? options.max_area : HUGE_VAL;
  const std::uint32_t k = t < r.region.size() ? r.region[t] : none;
  if (options.region_areas && k != none && k < domain.regions.size() && domain.regions[k].max_area > 0)
    bound = std::min(bound, domain.regions[k].max_area);
  return bound;
}

/// What is wrong with a triangle: its smallest angle (radians) below the bound, its area above.
struct Defect {
  bool angle = false, area = false;
  bool any() const { return angle || area; }
};

/// The angle bound as defect() compares it: its squared sine (the smallest angle of a triangle
/// is at most 60 degrees, where the sine still grows), 0 for no bound.
inline double min_angle_sin2(const RefineOptions& options) {
  if (!(options.min_angle_degrees > 0)) return 0;
  const double s = std::sin(std::min(options.min_angle_degrees, 90.0) / degrees_per_radian);
  return s * s;
}

/// sin2_bound: min_angle_sin2(options), computed once by the caller.
inline Defect defect(const ConstrainedTriangulation& r, const ConstrainedOptions& domain,
                     const RefineOptions& options, std::size_t t, double sin2_bound) {
  const Point2 &a = r.vertices[r.triangles[3 * t]], &b = r.vertices[r.triangles[3 * t + 1]],
               &c = r.vertices[r.triangles[3 * t + 2]];
  const Shape s = shape(a, b, c);
  Defect d;
  d.angle = s.sin2_min_angle < sin2_bound;
  d.area = s.area > area_bound(r, domain, options, t);
  return d;
}

inline Defect defect(const ConstrainedTriangulation& r, const ConstrainedOptions& domain,
                     const RefineOptions& options, std::size_t t) {
  return defect(r, domain, options, t, min_angle_sin2(options));
}

}  // namespace refinement_detail

/// Fills the angle and area figures of `stats` from the mesh (refine() calls it at the end).
/// No trigonometry per angle: an angle's bin and rank come from its signed squared cosine
/// (dot |dot| / lengths^2, which falls as the angle grows); atan2 runs only for the smallest and
/// the largest angle.
inline void measure_quality(const ConstrainedTriangulation& r, RefineStats& stats) {
  using namespace refinement_detail;
  stats.angle_histogram.fill(0);
  stats.min_area = HUGE_VAL;
  stats.max_area = -HUGE_VAL;
  // bound[j]: the key of j * 10 degrees; an angle with key k is in bin #{j in 1..17: k <= bound[j]}.
  std::array<double, 18> bound{};
  for (std::size_t j = 1; j < 18; ++j) {
    const double c = std::cos(static_cast<double>(10 * j) / degrees_per_radian);
    bound[j] = c * std::abs(c);
  }
  double smallest_key = HUGE_VAL, largest_key = -HUGE_VAL;  // of the largest and smallest angles
  std::array<double, 2> smallest{0, 1}, largest{0, 1};      // their (|cross|, dot)
  for (std::size_t t = 0; t < r.triangle_count(); ++t) {
    const Point2 &a = r.vertices[r.triangles[3 * t]], &b = r.vertices[r.triangles[3 * t + 1]],
                 &c = r.vertices[r.triangles[3 * t + 2]];
    Point2 u, v;
    const int exponent = edge_vectors(a, b, c, u, v);
    const Point2 w{v.x - u.x, v.y - u.y};
    const double cr = std::abs(cross(u, v));
    // The angles at a (u, v), b (-u, w) and c (-v, -w).
    const double dots[3] = {dot(u, v), -dot(u, w), dot(v, w)};
    const double lu = dot(u, u), lv = dot(v, v), lw = dot(w, w);
    const double lengths[3] = {lu * lv, lu * lw, lv * lw};
    for (int k = 0; k < 3; ++k) {
      const double key = lengths[k] > 0 ? dots[k] * std::abs(dots[k]) / lengths[k] : 1;
      std::size_t bin = 0;
      for (std::size_t j = 1; j < 18; ++j) bin += key <= bound[j];
      stats.angle_histogram[bin]++;
      if (key < smallest_key) smallest_key = key, largest = {cr, dots[k]};
      if (key > largest_key) largest_key = key, smallest = {cr, dots[k]};
    }
    const double half = 0.5 * cr, s = exponent == 0 ? half : std::ldexp(half, 2 * exponent);
    stats.min_area = std::min(stats.min_area, s);
    stats.max_area = std::max(stats.max_area, s);
  }
  stats.min_angle = std::atan2(smallest[0], smallest[1]) * degrees_per_radian;
  stats.max_angle = std::atan2(largest[0], largest[1]) * degrees_per_radian;
  if (r.triangle_count() == 0) stats.min_angle = stats.max_angle = stats.min_area = stats.max_area = 0;
}

/// The quality check: every triangle meets the bounds of `options` or is listed in
/// stats.reported (and nothing is listed twice or out of range). Empty when so, else a line per
/// problem (the first 20).
inline std::string check_quality(const ConstrainedTriangulation& r, const ConstrainedOptions& domain,
                                 const RefineOptions& options, const RefineStats& stats) {
  std::vector<unsigned char> listed(r.triangle_count(), 0);
  std::string out;
  std::size_t problems = 0;
  const auto problem = [&](const std::string& line) {
    if (problems++ < 20) out += line + "\n";
  };
  for (const ReportedTriangle& t : stats.reported) {
    if (t.triangle >= listed.size() || listed[t.triangle]++)
      problem("reported triangle " + std::to_string(t.triangle) + " is out of range or listed twice");
  }
  const double sin2_bound = refinement_detail::min_angle_sin2(options);
  for (std::size_t t = 0; t < r.triangle_count(); ++t) {
    const refinement_detail::Defect d = refinement_detail::defect(r, domain, options, t, sin2_bound);
    if (d.any() && !listed[t])
      problem("triangle " + std::to_string(t) + (d.angle ? " has an angle below the bound" : " is too large") +
              " and is not reported");
  }
  return out;
}

inline std::string RefineStats::summary() const {
  char line[160];
  std::string s;
  std::snprintf(line, sizeof line, "Steiner points: %zu on segments, %zu interior; %zu triangles reported%s\n",
                steiner_on_segments, steiner_interior, reported.size(), budget_reached ? " (budget reached)" : "");
  s += line;
  std::snprintf(line, sizeof line, "  Smallest area: %12.5g   |  Largest area: %12.5g\n", min_area, max_area);
  s += line;
  std::snprintf(line, sizeof line, "  Smallest angle: %11.5g   |  Largest angle: %11.5g\n", min_angle, max_angle);
  s += line;
  s += "  Angle histogram:\n";
  for (int k = 0; k < 9; ++k) {
    std::snprintf(line, sizeof line, "    %3d - %3d degrees: %8zu    |    %3d - %3d degrees: %8zu\n", 10 * k,
                  10 * k + 10, angle_histogram[k], 10 * k + 90, 10 * k + 100, angle_histogram[k + 9]);
    s += line;
  }
  return s;
}

}  // namespace sweepcircle
