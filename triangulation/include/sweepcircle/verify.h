// SPDX-License-Identifier: MIT
// sweepcircle: the exact verifier of a planar Delaunay triangulation given as plain index arrays.
//
// Shares no code with the sweep beyond the kernel's predicates, so it can judge it -- and
// triangulations made by other programs.
//
// API (implemented in verify_impl.h, included below):
//   VerifyReport verify(const Point2* points, std::size_t n,
//                       const std::uint32_t* triangles, std::size_t triangle_count,
//                       const std::uint32_t* halfedges = nullptr);   // halfedges optional
//   VerifyReport verify(const Point2* points, std::size_t n, const Triangulation& t);
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <sweepcircle/kernel.h>

#include "triangulation_types.h"

namespace sweepcircle {

enum class ViolationKind {
  bad_index,            ///< a triangle names a point index >= n
  missing_vertex,       ///< a non-duplicate input point is no vertex of any triangle
  degenerate_triangle,  ///< a triangle with zero area or a repeated vertex
  clockwise_triangle,   ///< a triangle not counter-clockwise
  halfedge_mismatch,    ///< halfedges not symmetric or not joining the same two vertices
  edge_overused,        ///< an edge shared by more than two triangles, or twice the same way
  boundary_not_closed,  ///< unpaired half-edges do not form one closed cycle (an interior hole
                        ///< is reported as "hole: triangle (a, b, c) is missing" or its polygon)
  boundary_not_convex,  ///< the boundary has a right turn (not the convex hull); a right turn at
                        ///< v (u -> v -> w) is reported as "hole: triangle (u, w, v) is missing"
  wrong_triangle_count, ///< triangle count differs from 2n - b - 2
  area_mismatch,        ///< triangle areas do not add up to the hull's area exactly
  not_delaunay,         ///< an interior edge whose opposite vertex is strictly inside
  not_collinear,        ///< no triangles, but the points are not all collinear
  non_finite_point,     ///< an input point has a NaN or infinite coordinate
  duplicate_vertex,     ///< two vertices (distinct indices) have exactly the same coordinates
  point_outside,        ///< an input point lies outside the boundary (it is not the convex hull)
  hull_mismatch,        ///< Triangulation::hull is not the boundary cycle (or, with no triangles,
                        ///< the distinct points in lexicographic order)
  vertex_of_mismatch,   ///< Triangulation::vertex_of is not the smallest index with the same
                        ///< coordinates, or a triangle uses a merged duplicate
};

inline const char* violation_name(ViolationKind kind) noexcept;

struct Violation {
  ViolationKind kind;
  std::string message;               ///< human-readable, names the indices
  std::vector<std::size_t> indices;  ///< point, triangle or half-edge indices involved
};

struct VerifyReport {
  static constexpr std::size_t max_reported = 20;  ///< details stored per kind
  std::vector<Violation> violations;  ///< at most max_reported per kind; counts has all
  std::vector<std::size_t> counts;    ///< per ViolationKind, how many were found
  bool ok() const noexcept { return violations.empty(); }
  std::size_t count(ViolationKind kind) const noexcept;  ///< how many of this kind were found
  std::string summary() const;        ///< one line per violation ("ok\n" when none)
};

/// Checks, exactly, that `triangles` (triangle_count counter-clockwise index triples, 0-based)
/// is the Delaunay triangulation of the n points: indices in range; every input point that is
/// not an exact duplicate of another is a vertex, once; every triangle counter-clockwise and
/// non-degenerate; halfedges (if given; else derived) exactly the pairing of the triangles,
/// no edge used more than twice or twice the same way; the unpaired half-edges one closed
/// convex cycle (collinear vertices allowed) containing every point; 2m - b - 2 triangles for
/// m vertices, b on the boundary; triangle areas summing exactly to the boundary's; every
/// interior edge locally Delaunay (incircle <= 0). With no triangles: the points are collinear.
/// n must be below 2^32 (the indices are 32-bit): a larger n is refused with one bad_index
/// violation, before any point is read.
inline VerifyReport verify(const Point2* points, std::size_t n, const std::uint32_t* triangles,
                    std::size_t triangle_count, const std::uint32_t* halfedges = nullptr);

/// The same for a result of triangulate(), which also checks its hull (the boundary cycle, any
/// rotation; with no triangles the distinct points in lexicographic order) and vertex_of.
inline VerifyReport verify(const Point2* points, std::size_t n, const Triangulation& t);

}  // namespace sweepcircle

#include "verify_impl.h"
