// SPDX-License-Identifier: MIT
// Real inputs that broke other Delaunay codes (/work/shared/fixtures: delaunator's and CDT's
// test point sets, Triangle .node files): each triangulates to a valid Delaunay triangulation
// equal to CGAL's, in the file's order and shuffled.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <sweepcircle/io/input.h>
#include <sweepcircle/triangulation.h>

#include "cgal_delaunay.h"
#include "family_cases.h"

#ifndef SWEEPCIRCLE_FIXTURES_DIR
#error "SWEEPCIRCLE_FIXTURES_DIR must name the fixtures folder (set by tests/triangulation/CMakeLists.txt)"
#endif

namespace {

namespace fs = std::filesystem;
using sweepcircle::Point2;

std::vector<fs::path> node_files() {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(SWEEPCIRCLE_FIXTURES_DIR, ec)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(SWEEPCIRCLE_FIXTURES_DIR, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".node") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<Point2> read_node(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return sweepcircle::io::parse_node(data, file.string()).points;
}

TEST(Fixtures, FolderIsPresent) {
  // Fail loudly rather than pass on nothing: CI has the folder.
  ASSERT_TRUE(fs::is_directory(SWEEPCIRCLE_FIXTURES_DIR)) << SWEEPCIRCLE_FIXTURES_DIR << " is missing";
  EXPECT_GE(node_files().size(), 40u) << "fewer .node files than expected under " << SWEEPCIRCLE_FIXTURES_DIR;
}

class FixtureFile : public ::testing::TestWithParam<fs::path> {};

TEST_P(FixtureFile, ValidAndSameAsCgalInEveryOrder) {
  const std::vector<Point2> file_order = read_node(GetParam());
  ASSERT_FALSE(file_order.empty());
  const auto cgal = sweepcircle_test::coordinate_triangles(file_order, sweepcircle_test::cgal_delaunay(file_order));
  for (std::uint64_t seed : {0, 1, 2}) {
    SCOPED_TRACE("shuffle seed " + std::to_string(seed));
    const std::vector<Point2> p = seed == 0 ? file_order : sweepcircle_test::shuffled(file_order, seed);
    const sweepcircle::Triangulation t = sweepcircle::triangulate(p.data(), p.size());
    const sweepcircle::VerifyReport r = sweepcircle::verify(p.data(), p.size(), t);
    EXPECT_TRUE(r.ok()) << r.summary();
    const auto ours = sweepcircle_test::coordinate_triangles(p, t.triangles);
    EXPECT_TRUE(ours == cgal) << ours.size() << " triangles, CGAL " << cgal.size() << "; "
                              << sweepcircle_test::missing_from(ours, cgal) << " of ours not in CGAL's";
  }
}

INSTANTIATE_TEST_SUITE_P(All, FixtureFile, ::testing::ValuesIn(node_files()),
                         [](const ::testing::TestParamInfo<fs::path>& info) {
                           std::string name = info.param.parent_path().filename().string() + "_" + info.param.stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(FixtureFile);  // FolderIsPresent fails instead

}  // namespace
