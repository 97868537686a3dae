// SPDX-License-Identifier: MIT
// sweepcircle: quality mesh generation by Delaunay refinement (Ruppert 1995; Chew's second
// algorithm as Shewchuk 1997 analyses it; Üngör's off-centres, 2004). Public header.
//
//   refine<Kernel>(mesh, segments, m, domain, options[, kernel]) -> RefineStats   refinement/refine.h
//   check_quality(mesh, domain, options, stats) -> std::string (empty: ok)        refinement/quality.h
//
// refine() is a step after triangulate_constrained(), not an option of it: it takes the same
// (segments, ConstrainedOptions) as verify_constrained(), so the chain reads
//   r = triangulate_constrained(p, n, s, m, domain); refine(r, s, m, domain, quality);
//   verify_constrained(r, s, m, domain);
// and the CDT itself stays canonical and cheap when no quality is asked for.
//
// What refine() guarantees:
//  * The result is a constrained Delaunay triangulation of its own vertices and subsegments:
//    verify_constrained() passes (every topological decision is an exact predicate: location by
//    orient2d, cavities by incircle, encroachment by the exact sign of (a - x).(b - x)).
//  * Steiner points are appended to `vertices`; segment_of keeps the ORIGINAL input segment's
//    index on every subsegment; region is carried into every new triangle.
//  * Every triangle meets the angle and area bounds, except those listed in
//    RefineStats::reported with the reason they were left (an input angle below the bound, a
//    protected boundary, the Steiner budget, a rounded point that could not be inserted).
//  * Termination: the usual bound is 20.7 degrees (Shewchuk's analysis of the concentric-shell
//    rule, Pav and Miller's); in practice up to ~33 degrees as with Triangle. Beyond, set
//    max_steiner. Small input angles do not loop: segments are split on concentric shells
//    (powers of two from an input vertex) and triangles whose smallest angle is an input angle,
//    or that sit between two shells around one (Shewchuk's "seditious" edges), are reported.
//
// Split points: a subsegment is split at its midpoint (or on a shell), projected onto the
// input segment's line. When a double exactly on the line and strictly inside the subsegment
// lies within one ulp per coordinate of that point, it is used (always for axis-parallel
// segments, often for others); otherwise the rounded point is used, off the segment by at most
// about two ulps per coordinate, each of that coordinate's own magnitude along the segment (the
// rounding of the projection, computed per coordinate, so a nearly vertical segment at tiny x
// keeps its x; the deviation does not grow with repeated splits because every split point is
// projected onto the original line). A segment on the domain's boundary (a hole or the eaten
// exterior on one side) takes only points on its line or on the kept side, so the domain never
// grows into what was eaten. The subsegments then replace the segment: the mesh stays a valid
// CDT of its vertices and subsegments. Under DomainRule::convex_hull an edge of the hull is only split on
// its line or just outside it with the hull still convex (the domain is the convex hull of the
// vertices); where no such double exists, the triangles needing that split are reported.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "constrained.h"

namespace sweepcircle {

struct RefineOptions {
  /// Triangle's -q: no angle below this (degrees; 0 = no angle bound).
  double min_angle_degrees = 20.7;
  /// Triangle's -a<area>: no triangle larger than this (0 or negative: no bound).
  double max_area = 0;
  /// Triangle's -a without a number: each region seed's max_area bounds its region's triangles.
  bool region_areas = true;
  /// The most Steiner points refine() adds; triangles still bad when it is reached are reported.
  std::size_t max_steiner = std::numeric_limits<std::size_t>::max();
  /// Triangle's -Y: no Steiner point on the domain's boundary (boundary subsegments are not split).
  bool protect_boundary = false;
  /// Üngör's off-centres instead of circumcentres when nearer (fewer points, same guarantees).
  bool off_centres = true;
};

/// Why a triangle that misses the bounds was left.
enum class UnfixableReason {
  small_input_angle,   ///< its smallest angle is between two input segments (or their shells)
  boundary_protected,  ///< fixing it needs a split of a protected boundary subsegment (-Y)
  budget_reached,      ///< RefineOptions::max_steiner was reached
  /// Its point lies beyond an edge of the convex hull (DomainRule::convex_hull) that has no
  /// double exactly on it, nor outside it with the hull still convex, near the split point.
  /// Under DomainRule::remove_exterior (Triangle's -p) the hull edges are segments and their
  /// split points may deviate (see above), so this does not happen there.
  hull_edge_unsplittable,
  insertion_refused,   ///< the rounded point could not be inserted validly (duplicate, outside)
};

/// The reason's identifier, its enumerator's name ("small_input_angle", ...), as the bindings
/// report it.
constexpr const char* to_string(UnfixableReason reason) noexcept {
  switch (reason) {
    case UnfixableReason::small_input_angle: return "small_input_angle";
    case UnfixableReason::boundary_protected: return "boundary_protected";
    case UnfixableReason::budget_reached: return "budget_reached";
    case UnfixableReason::hull_edge_unsplittable: return "hull_edge_unsplittable";
    case UnfixableReason::insertion_refused: return "insertion_refused";
  }
  return "unknown";
}

struct ReportedTriangle {
  std::uint32_t triangle;
  UnfixableReason reason;
};

/// What refine() did and the quality it reached (the figures Triangle's -V prints).
struct RefineStats {
  std::size_t steiner_on_segments = 0;  ///< split points of subsegments
  std::size_t steiner_interior = 0;     ///< circumcentres and off-centres
  double min_angle = 0, max_angle = 0;  ///< degrees, over all triangles
  /// Angles of all triangles in 10-degree bins: [0, 10), [10, 20), ... [170, 180].
  std::array<std::size_t, 18> angle_histogram{};
  double min_area = 0, max_area = 0;
  bool budget_reached = false;
  /// The triangles that miss a bound, each once, with why.
  std::vector<ReportedTriangle> reported;

  std::size_t steiner_points() const { return steiner_on_segments + steiner_interior; }
  /// Triangle -V style lines: counts, angle and area ranges, the histogram.
  std::string summary() const;
};

}  // namespace sweepcircle

#include "refinement/geometry.h"
#include "refinement/quality.h"
#include "refinement/mesh.h"
#include "refinement/refine.h"
