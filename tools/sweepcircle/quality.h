// SPDX-License-Identifier: MIT
// What the commands that refine a domain share (quality.cpp): the quality request read from a
// command line (`triangle`'s -q -a -S -Y, `triangulate`'s --min-angle, --max-area,
// --region-areas, --max-steiner, --no-boundary-steiner), its limits and messages, the call of
// refine(), and the report of what refinement left.
#pragma once

#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <sweepcircle/constrained.h>
#include <sweepcircle/refinement.h>

namespace sweepcircle {
namespace cli {

/// The quality bounds asked for. Nothing asked (refines() false): the mesh is left as it is.
struct QualityRequest {
  bool angle = false;  ///< a minimum angle (min_angle, degrees)
  double min_angle = 0;
  bool fixed_area = false;  ///< a global maximum area (max_area)
  double max_area = 0;
  bool region_areas = false;  ///< each region's maximum area from the .poly
  std::size_t max_steiner = std::numeric_limits<std::size_t>::max();
  bool protect_boundary = false;

  bool refines() const { return angle || fixed_area || region_areas; }
  RefineOptions options() const;
};

/// The largest minimum angle asked for: no triangle has all its angles above 60 degrees.
constexpr double max_min_angle = 60;

/// Empty when `degrees` is a minimum angle refinement accepts (0 to 60), else why not.
std::string min_angle_problem(double degrees);
/// Empty when `area` is a maximum area (greater than zero), else why not.
std::string max_area_problem(double area);

/// refine() on `t` when the request refines, else only its measures (measure_quality()).
RefineStats refine_domain(ConstrainedTriangulation& t, const std::vector<Segment>& segments,
                          const ConstrainedOptions& domain, const QualityRequest& request);

/// The reason's name as the statistics print it: "small input angle", "budget reached", ...
const char* reason_name(UnfixableReason reason);
/// How many reported triangles each reason left, in UnfixableReason's order.
std::vector<std::size_t> reported_by_reason(const RefineStats& stats);
/// The reported triangles by reason, e.g. "3 small input angle, 2 budget reached" ("" if none).
std::string reported_reasons(const RefineStats& stats);

/// The quality rows of a --stats table ("  name  value", as the other rows), then the
/// Triangle -V block (RefineStats::summary()).
void print_quality_stats(std::FILE* f, const RefineStats& stats, bool refined);

}  // namespace cli
}  // namespace sweepcircle
