// SPDX-License-Identifier: MIT
// sweepcircle: the constrained Delaunay triangulation of a planar straight-line graph (points,
// segments, holes, regions). Public header.
//
//   triangulate_constrained<Kernel>(points, n, segments, m[, options])   constrained/cdt.h
//   verify_constrained(result, segments, m[, options])                   constrained/verify.h
//
// Data flow: triangulate() the points (the canonical Delaunay triangulation), insert each segment
// by an exact walk along it and re-triangulation of the two cavity polygons it leaves (Anglada,
// "An improved incremental algorithm for constructing restricted Delaunay triangulations", 1997),
// then eat the exterior and holes by flood fill across unconstrained edges and tag regions.
//
// Defined results for every input:
//  * Points: as triangulate() (NaN/Inf -> InvalidInputError naming the point; exact duplicates
//    merged into the smallest index, vertex_of maps them; segments follow the map).
//  * A segment naming a point index >= n: InvalidInputError naming the segment (index() = its
//    index). A zero-length segment (both ends the same vertex after the map) is ignored.
//  * A vertex on a segment's interior splits it; collinear overlapping segments merge (an output
//    edge carries the smallest index of the segments it lies on); direction and order do not
//    matter.
//  * Two segments whose interiors cross (meet at a point interior to both, or one passing
//    through the other in a single point): CrossingPolicy::reject throws SegmentCrossingError
//    naming both segment indices (the default).
//  * Canonical: every decision is an exact predicate, and in-circle ties are broken by the same
//    symbolic perturbation as triangulate(), so the triangles do not depend on the order of the
//    points or segments nor on the direction of a segment; on inputs without cocircular ties
//    they are CGAL's Constrained_Delaunay_triangulation_2's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <sweepcircle/exact_number.h>
#include <sweepcircle/kernel.h>

#include "triangulation.h"

namespace sweepcircle {

/// A constraint: the straight segment between input points a and b (0-based), either direction.
struct Segment {
  std::uint32_t a, b;
};

/// What to do when two segments' interiors cross.
enum class CrossingPolicy {
  reject,  ///< throw SegmentCrossingError naming both segments (the default)
  /// Insert the crossing point, computed exactly and rounded to the nearest double, as a new
  /// vertex, and constrain the pieces through it. The rounded point is generally off both
  /// segments by up to half an ulp per coordinate, so the pieces are straight between the
  /// vertices, not exactly on the input lines; every piece is inserted exactly, crossings the
  /// rounding causes are split in turn, and an input vertex exactly on a piece splits it (as on
  /// a segment) and stays a bend of the path when a later split moves the piece's far end. A
  /// segment is then a path of constrained edges between its ends, near its line (within the
  /// roundings that made its bends) but not on it. Not canonical (depends on segment order).
  /// When the roundings cannot be made consistent (a crossing rounds to an input point off both
  /// segments, or onto a vertex one of them already passes; a piece would pass a vertex its
  /// segment already passes; splits do not settle), a SegmentError names the segments involved
  /// (second() is none when one is) and problem() says which.
  split,
};

/// Which triangles of the convex hull's triangulation make up the domain.
enum class DomainRule {
  /// All of them (the default, as CGAL and CDT): the convex hull, hole seeds still eat.
  convex_hull,
  /// Triangle's -p: triangles reachable from a hull edge that is not a segment, without crossing
  /// a segment, are eaten; hole seeds eat too.
  remove_exterior,
  /// Even-odd depth: the depth of a triangle is the least number of segments crossed to reach it
  /// from outside the hull; triangles of even depth (the exterior, holes of holes' outlines...)
  /// are eaten. Hole seeds eat too.
  even_odd,
};

/// A region seed (Triangle's regional attribute): the triangles connected to the one containing
/// `point` without crossing a segment get this region.
struct RegionSeed {
  Point2 point;
  double attribute = 0;
  double max_area = 0;  ///< for refinement (0 or negative: no constraint); carried, not used here
};

struct ConstrainedOptions {
  /// Options of the underlying triangulate() (canonical, algorithm, ...).
  Options delaunay;
  CrossingPolicy crossings = CrossingPolicy::reject;
  DomainRule domain = DomainRule::convex_hull;
  /// Hole seeds, as Triangle's: the triangles connected to the one containing each seed, without
  /// crossing a segment, are eaten. A seed outside every triangle does nothing.
  std::vector<Point2> holes;
  /// Region seeds, applied in order (a later seed overwrites an earlier one on the same region).
  std::vector<RegionSeed> regions;
};

/// The result: the flat arrays of Triangulation plus the constraints and regions.
struct ConstrainedTriangulation {
  static constexpr std::uint32_t none = Triangulation::none;

  /// Three vertex indices (into `vertices`) per triangle, counter-clockwise.
  std::vector<std::uint32_t> triangles;
  /// The opposite half-edge, or none on the domain's boundary (hull, eaten exterior or holes).
  std::vector<std::uint32_t> halfedges;
  /// The convex hull of the vertices, counter-clockwise, as triangulate() returns it (not the
  /// domain's boundary when triangles were eaten: that is where halfedges[e] == none).
  std::vector<std::uint32_t> hull;
  /// For every input point, the smallest input index with the same coordinates.
  std::vector<std::uint32_t> vertex_of;
  /// Per half-edge: the smallest index of the input segments the edge lies on, or none.
  std::vector<std::uint32_t> segment_of;
  /// Per triangle: the index in ConstrainedOptions::regions of its region seed, or none.
  std::vector<std::uint32_t> region;
  /// Coordinates of every vertex: the n input points first, then any vertex the algorithm added.
  std::vector<Point2> vertices;
  /// Filled when ConstrainedOptions::delaunay.collect_stats (of the initial triangulation).
  Stats stats;

  std::size_t triangle_count() const noexcept { return triangles.size() / 3; }
  static constexpr std::uint32_t next(std::uint32_t e) noexcept { return Triangulation::next(e); }
  static constexpr std::uint32_t prev(std::uint32_t e) noexcept { return Triangulation::prev(e); }
};

/// An input segment (or two) the algorithm cannot use: an InvalidInputError whose index() is
/// first(). Every InvalidInputError that triangulate_constrained throws about segments is one;
/// the others (NaN/Inf coordinates, too many points) name a point, as triangulate()'s do.
/// problem() is the reason without the indices, for a caller that numbers segments and points
/// its own way (a file counting from 1); what() is the whole sentence, 0-based.
class SegmentError : public InvalidInputError {
 public:
  static constexpr std::size_t none = static_cast<std::size_t>(-1);
  SegmentError(const std::string& what, std::size_t first, std::size_t second, std::string problem,
               std::size_t point = none)
      : InvalidInputError(what, first), first_(first), second_(second), point_(point), problem_(std::move(problem)) {}
  /// The segment (the smaller index when two are involved).
  std::size_t first() const noexcept { return first_; }
  /// The other segment, or none.
  std::size_t second() const noexcept { return second_; }
  /// A point the problem involves (an input point a crossing rounds to), or none.
  std::size_t point() const noexcept { return point_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  std::size_t first_, second_, point_;
  std::string problem_;
};

/// Thrown under CrossingPolicy::reject when two segments cross; first() < second() name them.
class SegmentCrossingError : public SegmentError {
 public:
  SegmentCrossingError(const std::string& what, std::size_t first, std::size_t second)
      : SegmentError(what, first, second, "they cross") {}
};

}  // namespace sweepcircle

#include "constrained/cdt.h"
#include "constrained/verify.h"
