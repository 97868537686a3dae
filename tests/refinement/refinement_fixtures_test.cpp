// SPDX-License-Identifier: MIT
// refine() on the constrained inputs of artem-ogre/CDT's test suite (../shared/fixtures/cdt-poly,
// read with the .poly reader of the tools): crossing segments split (CrossingPolicy::split),
// the whole hull and Triangle's -p domain (with the file's holes), 25 and 30 degrees: valid,
// bounded except reported triangles (for the reasons expected of each domain), conforming, and
// within the Steiner budget.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include <sweepcircle/io/poly.h>

#include "refinement_support.h"
#include "cdt_poly_fixtures.h"

#ifndef SWEEPCIRCLE_FIXTURES_DIR
#error "SWEEPCIRCLE_FIXTURES_DIR must name the fixtures folder"
#endif

namespace {

namespace fs = std::filesystem;
using namespace sweepcircle_test;

using sweepcircle_test::cdt_poly_files;

TEST(RefineFixtures, FolderIsPresent) { EXPECT_GE(cdt_poly_files().size(), 30u); }

class RefinePoly : public ::testing::TestWithParam<fs::path> {};

TEST_P(RefinePoly, TerminatesValidBoundedAndConforming) {
  const sweepcircle::io::PolyFile f = sweepcircle::io::read_poly(GetParam().string());
  std::vector<Segment> s;
  for (const auto& g : f.segments) s.push_back({g.a, g.b});
  for (const bool eat : {false, true}) {
    sweepcircle::ConstrainedOptions domain;
    domain.crossings = sweepcircle::CrossingPolicy::split;
    if (eat) {
      domain.domain = sweepcircle::DomainRule::remove_exterior;
      domain.holes = f.holes;
    }
    for (const double angle : {25.0, 30.0}) {
      sweepcircle::RefineOptions q;
      q.min_angle_degrees = angle;
      q.max_steiner = 200000;
      const Refined out = refine_checked(f.points, s, domain, q);
      EXPECT_EQ(out.verify, "") << (eat ? "-p " : "") << angle << "\n" << out.verify;
      EXPECT_EQ(out.quality, "") << out.quality;
      EXPECT_EQ(out.conform, "") << out.conform;
      // debug2 (10^4 random segments, their crossings split) needs ~2M points at 25 degrees:
      // past the budget, which is then reported; every other file finishes well inside it.
      if (s.size() < 5000) {
        EXPECT_FALSE(out.stats.budget_reached) << (eat ? "-p " : "") << angle;
      }
      // What is left is an input angle, or the budget; on the whole hull also a hull edge with
      // no split point that keeps it exact and convex, and (a known gap, guitar_no_box and
      // dont_flip_...) a split of an interior segment next to a triangle too flat for any of
      // the rounded candidates. Under -p never a refused insertion.
      for (const auto& r : out.stats.reported) {
        const bool expected = r.reason == sweepcircle::UnfixableReason::small_input_angle ||
                              r.reason == sweepcircle::UnfixableReason::budget_reached ||
                              (!eat && (r.reason == sweepcircle::UnfixableReason::hull_edge_unsplittable ||
                                        r.reason == sweepcircle::UnfixableReason::insertion_refused));
        EXPECT_TRUE(expected) << (eat ? "-p " : "") << angle << ": triangle " << r.triangle << " reason "
                              << static_cast<int>(r.reason);
        if (!expected) break;
      }
    }
  }
}


INSTANTIATE_TEST_SUITE_P(CdtPoly, RefinePoly, ::testing::ValuesIn(cdt_poly_files()), sweepcircle_test::cdt_poly_case_name);

}  // namespace
