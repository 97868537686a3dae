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

constexpr double degrees_per_radian = 57.29577951308232;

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

inline Defect defect(const ConstrainedTriangulation& r, const ConstrainedOptions& domain,
                     const RefineOptions& options, std::size_t t) {
  const Point2 &a = r.vertices[r.triangles[3 * t]], &b = r.vertices[r.triangles[3 * t + 1]],
               &c = r.vertices[r.triangles[3 * t + 2]];
  const std::array<double, 3> at = angles(a, b, c);
  Defect d;
  d.angle = *std::min_element(at.begin(), at.end()) * degrees_per_radian < options.min_angle_degrees;
  d.area = area(a, b, c) > area_bound(r, domain, options, t);
  return d;
}

}  // namespace refinement_detail

/// Fills the angle and area figures of `stats` from the mesh (refine() calls it at the end).
inline void measure_quality(const ConstrainedTriangulation& r, RefineStats& stats) {
  using namespace refinement_detail;
  stats.angle_histogram.fill(0);
  stats.min_angle = stats.min_area = HUGE_VAL;
  stats.max_angle = stats.max_area = -HUGE_VAL;
  for (std::size_t t = 0; t < r.triangle_count(); ++t) {
    const Point2 &a = r.vertices[r.triangles[3 * t]], &b = r.vertices[r.triangles[3 * t + 1]],
                 &c = r.vertices[r.triangles[3 * t + 2]];
    for (const double angle : angles(a, b, c)) {
      const double deg = angle * degrees_per_radian;
      stats.min_angle = std::min(stats.min_angle, deg);
      stats.max_angle = std::max(stats.max_angle, deg);
      stats.angle_histogram[std::min<std::size_t>(17, static_cast<std::size_t>(std::max(0.0, deg) / 10))]++;
    }
    const double s = area(a, b, c);
    stats.min_area = std::min(stats.min_area, s);
    stats.max_area = std::max(stats.max_area, s);
  }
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
  for (std::size_t t = 0; t < r.triangle_count(); ++t) {
    const refinement_detail::Defect d = refinement_detail::defect(r, domain, options, t);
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
