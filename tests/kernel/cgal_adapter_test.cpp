// SPDX-License-Identifier: MIT
// CgalKernel<Epick> models the concept, is exact, and maps CGAL's orientation conventions onto
// Shewchuk's (CGAL's orientation(p,q,r,s) and side_of_oriented_sphere have the opposite sign).
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <sweepcircle/cgal_kernel.h>

#include "kernel_test_support.h"

namespace {

using namespace kt;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cgal = sc::CgalKernel<Epick>;
static_assert(sc::is_kernel_v<Cgal>, "CgalKernel must model the Kernel concept");
// Exactness follows the CGAL kernel: Epick's filtered predicates are exact, plain doubles not.
static_assert(sc::is_exact_kernel_v<Cgal>, "CgalKernel<Epick> is exact");
static_assert(!sc::is_exact_kernel_v<sc::CgalKernel<CGAL::Simple_cartesian<double>>>,
              "CgalKernel<Simple_cartesian<double>> is not exact: the triangulation must not trust it");

TEST(CgalAdapter, SignConventionsMatchShewchuk) {
  const sc::Point3 a{1, 0, 0}, b{0, 1, 0}, c{-1, 0, 0}, d{0, 0, -1};
  EXPECT_EQ(Cgal::orient3d(a, b, c, d), sc::Sign::positive);
  EXPECT_EQ(Cgal::orient3d(a, b, c, {0, 0, 1}), sc::Sign::negative);
  // The raw CGAL value is the opposite, which is what the adapter's mapping undoes.
  EXPECT_EQ(CGAL::orientation(Epick::Point_3(1, 0, 0), Epick::Point_3(0, 1, 0),
                              Epick::Point_3(-1, 0, 0), Epick::Point_3(0, 0, -1)),
            CGAL::NEGATIVE);
  EXPECT_EQ(Cgal::insphere(a, b, c, d, {0, 0, 0}), sc::Sign::positive);
  EXPECT_EQ(Cgal::insphere(a, b, c, d, {0, 0, 3}), sc::Sign::negative);
  EXPECT_EQ(Cgal::orient2d({0, 0}, {1, 0}, {0, 1}), sc::Sign::positive);
  EXPECT_EQ(Cgal::incircle({-1, 0}, {1, 0}, {0, 1}, {0, 0}), sc::Sign::positive);
  EXPECT_EQ(Cgal::compare_distance({0, 0}, {3, 0}, {0, 2}), sc::Sign::positive);
}

TEST(CgalAdapter, AgreesWithOracleOnRandomAndNearDegenerateInput) {
  Rng rng(11);
  for (int i = 0; i < cases(500); ++i) {
    const ScaledBox box = ScaledBox::draw(rng);
    std::array<sc::Point2, 4> p;
    for (auto& q : p) q = {box.coord(rng, box.center_x), box.coord(rng, box.center_y)};
    ASSERT_TRUE(agrees_planar(Cgal{}, p));
    ASSERT_TRUE(agrees_planar(Cgal{}, near_circle(rng, i % 3)));
    ASSERT_TRUE(agrees_planar(Cgal{}, near_line<4>(rng, i % 3)));
    ASSERT_TRUE(agrees_spatial(Cgal{}, near_sphere(rng, i % 3)));
    ASSERT_TRUE(agrees_spatial(Cgal{}, near_plane(rng, i % 3)));
  }
}

}  // namespace
