// SPDX-License-Identifier: MIT
// The Kernel concept says what the triangulations need, and exactness is the kernel's to declare
// (kernel_concept.h). An archetype kernel with orient2d and incircle and nothing else -- no name,
// no compare_distance, no 3D predicates -- instantiates triangulate, triangulate_constrained and
// refine and gives the default kernel's triangles; one that does not declare is_exact is run as
// inexact (work bounded), with the same result on this exact data.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include <sweepcircle/constrained.h>
#include <sweepcircle/kernel.h>
#include <sweepcircle/point_sets.h>
#include <sweepcircle/refinement.h>
#include <sweepcircle/triangulation.h>

namespace {

using sweepcircle::Point2;
using sweepcircle::Segment;
using sweepcircle::Sign;

/// Exactly what the concept requires of a triangulation kernel, and the exactness declaration.
struct ArchetypeKernel {
  static constexpr bool is_exact = true;
  Sign orient2d(const Point2& a, const Point2& b, const Point2& c) const { return sweepcircle::orient2d(a, b, c); }
  Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) const {
    return sweepcircle::incircle(a, b, c, d);
  }
};

/// The same predicates without the declaration: inexact as far as any algorithm knows.
struct UndeclaredKernel {
  Sign orient2d(const Point2& a, const Point2& b, const Point2& c) const { return sweepcircle::orient2d(a, b, c); }
  Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) const {
    return sweepcircle::incircle(a, b, c, d);
  }
};

struct OrientOnly {
  Sign orient2d(const Point2& a, const Point2& b, const Point2& c) const { return sweepcircle::orient2d(a, b, c); }
};

static_assert(sweepcircle::is_triangulation_kernel_v<ArchetypeKernel>, "the archetype models the concept");
static_assert(!sweepcircle::is_planar_kernel_v<ArchetypeKernel>, "the archetype has no name nor compare_distance");
static_assert(!sweepcircle::is_triangulation_kernel_v<OrientOnly>, "incircle is required");
static_assert(sweepcircle::is_exact_kernel_v<ArchetypeKernel>, "declared exact");
static_assert(!sweepcircle::is_exact_kernel_v<UndeclaredKernel>, "undeclared means inexact");
static_assert(!sweepcircle::is_exact_kernel_v<OrientOnly>, "undeclared means inexact");
static_assert(sweepcircle::is_exact_kernel_v<sweepcircle::AdaptiveKernel>, "");
static_assert(sweepcircle::is_exact_kernel_v<sweepcircle::ExactKernel<>>, "");
static_assert(!sweepcircle::is_exact_kernel_v<sweepcircle::FloatKernel>, "");
static_assert(sweepcircle::is_exact_kernel_v<sweepcircle::Counting<sweepcircle::AdaptiveKernel>>, "");
static_assert(!sweepcircle::is_exact_kernel_v<sweepcircle::Counting<sweepcircle::FloatKernel>>, "");

TEST(KernelArchetype, TriangulateGivesTheDefaultKernelsTriangles) {
  const auto p = sweepcircle::point_sets::generate(sweepcircle::point_sets::Family::uniform, 5000, 3);
  const auto reference = sweepcircle::triangulate(p.data(), p.size());
  const auto a = sweepcircle::triangulate<ArchetypeKernel>(p.data(), p.size());
  const auto u = sweepcircle::triangulate<UndeclaredKernel>(p.data(), p.size());
  EXPECT_TRUE(sweepcircle::verify(p.data(), p.size(), a).ok());
  EXPECT_EQ(a.triangles, reference.triangles);
  EXPECT_EQ(a.halfedges, reference.halfedges);
  EXPECT_EQ(u.triangles, reference.triangles);
}

TEST(KernelArchetype, ConstrainedAndRefinementRunOnIt) {
  // A square with a square hole; the hole's corner diagonal is a segment too.
  const std::vector<Point2> p = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 1}, {3, 3}, {1, 3}, {2, 0.5}};
  const std::vector<Segment> s = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
  sweepcircle::ConstrainedOptions o;
  o.domain = sweepcircle::DomainRule::remove_exterior;
  o.holes = {{2, 2}};
  const auto reference = sweepcircle::triangulate_constrained(p.data(), p.size(), s.data(), s.size(), o);
  auto r = sweepcircle::triangulate_constrained<ArchetypeKernel>(p.data(), p.size(), s.data(), s.size(), o);
  EXPECT_EQ(r.triangles, reference.triangles);
  EXPECT_EQ(r.segment_of, reference.segment_of);
  sweepcircle::RefineOptions q;
  q.min_angle_degrees = 25;
  q.max_area = 0.05;
  auto refined_reference = reference;
  const sweepcircle::RefineStats expected = sweepcircle::refine(refined_reference, s.data(), s.size(), o, q);
  const sweepcircle::RefineStats got = sweepcircle::refine<ArchetypeKernel>(r, s.data(), s.size(), o, q);
  EXPECT_TRUE(sweepcircle::verify_constrained(r, s.data(), s.size(), o).ok());
  EXPECT_GT(r.triangle_count(), reference.triangle_count());
  EXPECT_EQ(r.triangles, refined_reference.triangles);
  EXPECT_EQ(r.vertices.size(), refined_reference.vertices.size());
  EXPECT_EQ(got.min_angle, expected.min_angle);
  EXPECT_GE(got.min_angle, 25.0);
}

}  // namespace
