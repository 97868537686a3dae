// SPDX-License-Identifier: MIT
// The quality request shared by `triangle` and `triangulate DOMAIN.poly` (quality.h). The one
// instantiation of refine() in the program is here.
#include "quality.h"

#include <cmath>
#include <string>

namespace sweepcircle {
namespace cli {

RefineOptions QualityRequest::options() const {
  RefineOptions o;
  o.min_angle_degrees = angle ? min_angle : 0;
  o.max_area = fixed_area ? max_area : 0;
  o.region_areas = region_areas;
  o.max_steiner = max_steiner;
  o.protect_boundary = protect_boundary;
  return o;
}

std::string min_angle_problem(double degrees) {
  if (!std::isfinite(degrees)) return "the minimum angle must be a finite number of degrees";
  if (degrees < 0) return "the minimum angle cannot be negative";
  if (degrees > max_min_angle) return "no triangulation has all angles above 60 degrees (at most 60)";
  return "";
}

std::string max_area_problem(double area) {
  if (!(area > 0) || !std::isfinite(area)) return "the maximum area must be a finite number greater than zero";
  return "";
}

RefineStats refine_domain(ConstrainedTriangulation& t, const std::vector<Segment>& segments,
                          const ConstrainedOptions& domain, const QualityRequest& request) {
  RefineStats stats;
  if (request.refines()) stats = refine(t, segments.data(), segments.size(), domain, request.options());
  else measure_quality(t, stats);
  return stats;
}

const char* reason_name(UnfixableReason reason) {
  switch (reason) {
    case UnfixableReason::small_input_angle: return "small input angle";
    case UnfixableReason::boundary_protected: return "boundary protected";
    case UnfixableReason::budget_reached: return "budget reached";
    case UnfixableReason::hull_edge_unsplittable: return "hull edge unsplittable";
    case UnfixableReason::insertion_refused: return "insertion refused";
  }
  return "unknown";
}

namespace {
constexpr UnfixableReason all_reasons[] = {UnfixableReason::small_input_angle, UnfixableReason::boundary_protected,
                                           UnfixableReason::budget_reached, UnfixableReason::hull_edge_unsplittable,
                                           UnfixableReason::insertion_refused};
}  // namespace

std::vector<std::size_t> reported_by_reason(const RefineStats& stats) {
  std::vector<std::size_t> count(std::size(all_reasons), 0);
  for (const ReportedTriangle& t : stats.reported)
    for (std::size_t k = 0; k < count.size(); ++k) count[k] += t.reason == all_reasons[k];
  return count;
}

std::string reported_reasons(const RefineStats& stats) {
  const std::vector<std::size_t> count = reported_by_reason(stats);
  std::string s;
  for (std::size_t k = 0; k < count.size(); ++k)
    if (count[k] > 0) s += (s.empty() ? "" : ", ") + std::to_string(count[k]) + " " + reason_name(all_reasons[k]);
  return s;
}

void print_quality_stats(std::FILE* f, const RefineStats& stats, bool refined) {
  const auto row = [f](const std::string& name, std::size_t v) { std::fprintf(f, "  %-38s %15zu\n", name.c_str(), v); };
  const auto real = [f](const char* name, double v) { std::fprintf(f, "  %-38s %15.6g\n", name, v); };
  row("refined", refined ? 1 : 0);
  row("steiner points on segments", stats.steiner_on_segments);
  row("steiner points interior", stats.steiner_interior);
  row("steiner budget reached", stats.budget_reached ? 1 : 0);
  row("triangles reported", stats.reported.size());
  const std::vector<std::size_t> count = reported_by_reason(stats);
  for (std::size_t k = 0; k < count.size(); ++k) row(std::string("reported: ") + reason_name(all_reasons[k]), count[k]);
  real("smallest angle (degrees)", stats.min_angle);
  real("largest angle (degrees)", stats.max_angle);
  real("smallest area", stats.min_area);
  real("largest area", stats.max_area);
  std::fprintf(f, "Mesh quality statistics:\n%s", stats.summary().c_str());
}

}  // namespace cli
}  // namespace sweepcircle
