// SPDX-License-Identifier: MIT
// The constrained inputs of artem-ogre/CDT's test suite (../shared/fixtures/cdt-poly, .poly):
// each triangulates to a valid constrained Delaunay triangulation, in the file's order and with
// points and segments shuffled and segments reversed (the same triangles); where segments cross
// (by an independent brute-force exact check), CrossingPolicy::reject throws naming a pair that
// does cross, and CrossingPolicy::split gives a valid triangulation through added vertices. Also each file is read back through the .poly reader's own checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <sweepcircle/constrained.h>
#include <sweepcircle/io/poly.h>

#include "constrained_support.h"
#include "cdt_poly_fixtures.h"

#ifndef SWEEPCIRCLE_FIXTURES_DIR
#error "SWEEPCIRCLE_FIXTURES_DIR must name the fixtures folder"
#endif

namespace {

namespace fs = std::filesystem;
using sweepcircle::Point2;
using sweepcircle::Segment;
using namespace sweepcircle_test;

using sweepcircle_test::cdt_poly_files;

TEST(ConstrainedFixtures, FolderIsPresent) {
  EXPECT_GE(cdt_poly_files().size(), 30u) << "fewer .poly files than expected under " << SWEEPCIRCLE_FIXTURES_DIR;
}

class PolyFixture : public ::testing::TestWithParam<fs::path> {};

TEST_P(PolyFixture, TriangulatesValidlyOrRejectsItsCrossing) {
  const sweepcircle::io::PolyFile f = sweepcircle::io::read_poly(GetParam().string());
  std::vector<Segment> s;
  for (const auto& g : f.segments) s.push_back({g.a, g.b});
  const auto crossings = crossing_pairs(f.points, s);
  std::string failure;
  if (!crossings.empty()) {
    try {
      sweepcircle::triangulate_constrained(f.points.data(), f.points.size(), s.data(), s.size());
      FAIL() << crossings.size() << " crossing pairs, but no error";
    } catch (const sweepcircle::SegmentCrossingError& e) {
      const std::pair<std::size_t, std::size_t> pair{e.first(), e.second()};
      EXPECT_NE(std::find(crossings.begin(), crossings.end(), pair), crossings.end()) << e.what();
    }
    // CrossingPolicy::split: valid, with the crossing points added.
    sweepcircle::ConstrainedOptions split;
    split.crossings = sweepcircle::CrossingPolicy::split;
    const auto rs = checked_cdt(f.points, s, failure, split);
    EXPECT_EQ(failure, "") << failure;
    EXPECT_GT(rs.vertices.size(), f.points.size());
    // Without one segment of each crossing pair, the rest triangulates.
    std::vector<bool> drop(s.size(), false);
    for (const auto& c : crossings)
      if (!drop[c.first]) drop[c.second] = true;
    std::vector<Segment> kept;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (!drop[i]) kept.push_back(s[i]);
    if (!crossing_pairs(f.points, kept).empty()) return;  // crossings among the survivors: done
    s = kept;
  }
  const auto r = checked_cdt(f.points, s, failure);
  ASSERT_EQ(failure, "") << failure;
  // Shuffled points (segments renumbered) and segments, every other segment reversed.
  std::mt19937_64 rng(7);
  std::vector<std::uint32_t> perm(f.points.size());
  std::iota(perm.begin(), perm.end(), 0u);
  std::shuffle(perm.begin(), perm.end(), rng);
  std::vector<Point2> q(f.points.size());
  for (std::size_t i = 0; i < perm.size(); ++i) q[perm[i]] = f.points[i];
  std::vector<Segment> t;
  for (std::size_t i = 0; i < s.size(); ++i)
    t.push_back(i % 2 ? Segment{perm[s[i].b], perm[s[i].a]} : Segment{perm[s[i].a], perm[s[i].b]});
  std::shuffle(t.begin(), t.end(), rng);
  const auto r2 = checked_cdt(q, t, failure);
  ASSERT_EQ(failure, "") << failure;
  EXPECT_EQ(triangles_of(r), triangles_of(r2));
  // Triangle's -p (exterior eaten): still valid.
  sweepcircle::ConstrainedOptions o;
  o.domain = sweepcircle::DomainRule::remove_exterior;
  o.holes = f.holes;
  checked_cdt(f.points, s, failure, o);
  EXPECT_EQ(failure, "") << failure;
}


INSTANTIATE_TEST_SUITE_P(CdtPoly, PolyFixture, ::testing::ValuesIn(cdt_poly_files()), sweepcircle_test::cdt_poly_case_name);

}  // namespace
