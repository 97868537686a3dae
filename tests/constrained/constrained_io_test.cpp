// SPDX-License-Identifier: MIT
// The .poly reader (tools/io/poly.h) and `sweepcircle triangulate DOMAIN.poly`: Triangle's
// format read field by field (markers, holes, regions, first index 0 or 1, vertices in the .node
// beside it), one-line FILE:LINE errors, and the program's -p result checked against the
// library's verified triangulation.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sweepcircle/constrained.h>
#include <sweepcircle/io/output.h>
#include <sweepcircle/io/poly.h>

namespace {

namespace fs = std::filesystem;
using sweepcircle::io::FileError;
using sweepcircle::io::parse_poly;

const char* const plate =
    "# a plate with a square hole, numbered from 1\n"
    "9 2 1 1\n"
    "1 0 0 0.5 1\n2 10 0 0.5 1\n3 10 10 0.5 1\n4 0 10 0.5 1\n"
    "5 3 3 0 2\n6 7 3 0 2\n7 7 7 0 2\n8 3 7 0 2\n9 -5 5 0 0\n"
    "8 1\n"
    "1 1 2 5\n2 2 3 5\n3 3 4 5\n4 4 1 5\n5 5 6 7\n6 6 7 7\n7 7 8 7\n8 8 5 7\n"
    "1\n1 5 5\n"
    "1\n1 1 1 3.5 0.1\n";

TEST(PolyReader, ReadsEverySection) {
  const auto f = parse_poly(plate, "plate.poly");
  ASSERT_EQ(f.points.size(), 9u);
  EXPECT_EQ(f.first_index, 1);
  EXPECT_EQ(f.points[8].x, -5.0);
  ASSERT_EQ(f.attributes.size(), 9u);
  EXPECT_EQ(f.attributes[0][0], 0.5);
  EXPECT_EQ(f.vertex_markers[4], 2);
  ASSERT_EQ(f.segments.size(), 8u);
  EXPECT_EQ(f.segments[0].a, 0u);  // stored 0-based
  EXPECT_EQ(f.segments[7].b, 4u);
  EXPECT_EQ(f.segments[7].marker, 7);
  ASSERT_EQ(f.holes.size(), 1u);
  EXPECT_EQ(f.holes[0].x, 5.0);
  ASSERT_EQ(f.regions.size(), 1u);
  EXPECT_EQ(f.regions[0].attribute, 3.5);
  EXPECT_EQ(f.regions[0].max_area, 0.1);
}

std::string error_of(const std::string& text) {
  try {
    parse_poly(text, "d.poly");
  } catch (const FileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PolyReader, OneLineErrorsWithTheLine) {
  EXPECT_EQ(error_of("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n1 0\n0 0 7\n0\n"),
            "d.poly:6: segment endpoint 7 is not a vertex (vertices 0 to 2)");
  EXPECT_EQ(error_of("3 2 0 0\n0 0 0\n1 1 0\n3 0 1\n"), "d.poly:4: vertex 3 out of sequence (expected 2)");
  EXPECT_EQ(error_of("3 2 0 0\n0 0 0\n1 1 x\n"), "d.poly:3: malformed y coordinate 'x'");
  EXPECT_EQ(error_of("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n"), "d.poly:4: unexpected end of file: expected the segment header");
  EXPECT_EQ(error_of("1 3 0 0\n"), "d.poly:1: dimension must be 2, not 3");
  EXPECT_EQ(error_of("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n1 0\n0 0 1 9\n0\n"),
            "d.poly:6: unexpected extra field (more fields than the header announces)");
  EXPECT_EQ(error_of("2 2 0 0\n0 0 0\n1 nan 0\n"), "d.poly:3: non-finite x coordinate 'nan'");
}

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("sweepcircle_poly_" + std::to_string(::getpid()))) {
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  fs::path file(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name) << text;
    return path_ / name;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

TEST(PolyReader, VertexCountZeroReadsTheNodeBesideIt) {
  TempDir dir;
  dir.file("d.node", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n");
  const fs::path poly = dir.file("d.poly", "0 2 0 0\n1 0\n1 1 3\n0\n");
  const auto f = sweepcircle::io::read_poly(poly.string());
  ASSERT_EQ(f.points.size(), 3u);
  ASSERT_EQ(f.segments.size(), 1u);
  EXPECT_EQ(f.segments[0].a, 0u);
  EXPECT_EQ(f.segments[0].b, 2u);
}

TEST(PolyWriter, ReadsBackToTheSameFile) {
  // Every section, attributes, markers, 1-based numbering, coordinates that need all 17 digits.
  const sweepcircle::io::PolyFile f = parse_poly(plate, "plate.poly");
  for (const sweepcircle::io::PolyFile& original : {f, parse_poly("3 2 0 0\n0 0.1 1e-300\n1 3.0000000000000004 0\n"
                                                                   "2 0 -7\n2 0\n0 0 1\n1 1 2\n0\n",
                                                                   "small.poly")}) {
    sweepcircle::io::Sink out;
    sweepcircle::io::write_poly(out, original, "a comment\nover two lines");
    EXPECT_EQ(out.str().rfind("# a comment over two lines\n", 0), 0u);
    const sweepcircle::io::PolyFile back = parse_poly(out.str(), "back.poly");
    EXPECT_EQ(back.points, original.points);
    EXPECT_EQ(back.attributes, original.attributes);
    EXPECT_EQ(back.vertex_markers, original.vertex_markers);
    ASSERT_EQ(back.segments.size(), original.segments.size());
    for (std::size_t k = 0; k < back.segments.size(); ++k) {
      EXPECT_EQ(back.segments[k].a, original.segments[k].a);
      EXPECT_EQ(back.segments[k].b, original.segments[k].b);
      EXPECT_EQ(back.segments[k].marker, original.segments[k].marker);
    }
    EXPECT_EQ(back.segment_markers, original.segment_markers);
    EXPECT_EQ(back.holes, original.holes);
    ASSERT_EQ(back.regions.size(), original.regions.size());
    for (std::size_t k = 0; k < back.regions.size(); ++k) {
      EXPECT_EQ(back.regions[k].point, original.regions[k].point);
      EXPECT_EQ(back.regions[k].attribute, original.regions[k].attribute);
      EXPECT_EQ(back.regions[k].max_area, original.regions[k].max_area);
    }
    EXPECT_EQ(back.first_index, original.first_index);
    // And writing it again gives the same bytes.
    sweepcircle::io::Sink again;
    sweepcircle::io::write_poly(again, back, "a comment\nover two lines");
    EXPECT_EQ(again.str(), out.str());
  }
}

#ifdef SWEEPCIRCLE_CLI
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PolyCli, TriangulatesTheDomainAsTriangleP) {
  TempDir dir;
  const fs::path poly = dir.file("plate.poly", plate);
  const std::string cmd = std::string(SWEEPCIRCLE_CLI) + " triangulate " + poly.string() + " --verify -e -n > " +
                          (dir.path() / "out.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(dir.path() / "out.txt");
  // The library's result for the same domain: 8 triangles (the square minus the hole), each
  // with the region's attribute; the .ele numbered from 1 like the input.
  std::istringstream ele(slurp(dir.path() / "plate.ele"));
  std::size_t count = 0, nodes = 0, attributes = 0;
  ele >> count >> nodes >> attributes;
  EXPECT_EQ(count, 8u);
  EXPECT_EQ(attributes, 1u);
  std::size_t index = 0, a = 0, b = 0, c = 0;
  double attribute = 0;
  for (std::size_t k = 0; k < count; ++k) {
    ele >> index >> a >> b >> c >> attribute;
    EXPECT_EQ(index, k + 1);
    EXPECT_GE(std::min({a, b, c}), 1u);
    EXPECT_LE(std::max({a, b, c}), 8u);  // vertex 9 (-5, 5) lies outside the domain
    EXPECT_EQ(attribute, 3.5);
  }
  std::istringstream edge(slurp(dir.path() / "plate.edge"));
  std::size_t edges = 0;
  edge >> edges;
  EXPECT_EQ(edges, 16u);  // 8 boundary + 8 interior edges
  EXPECT_TRUE(fs::exists(dir.path() / "plate.neigh"));
  EXPECT_FALSE(fs::exists(dir.path() / "plate.node"));  // no vertex added
}

TEST(PolyCli, CrossingSegmentsAreOneLineError) {
  TempDir dir;
  const fs::path poly = dir.file("x.poly", "4 2 0 0\n0 0 0\n1 1 1\n2 0 1\n3 1 0\n2 0\n0 0 1\n1 2 3\n0\n");
  const std::string out = (dir.path() / "out.txt").string();
  const int rc = std::system((std::string(SWEEPCIRCLE_CLI) + " triangulate " + poly.string() + " 2> " + out).c_str());
  EXPECT_NE(rc, 0);
  EXPECT_EQ(slurp(out), "sweepcircle: " + poly.string() + ": segments 0 and 1: they cross (--split-crossings splits them)\n");
  EXPECT_FALSE(fs::exists(dir.path() / "x.ele"));
  // Split: the crossing point (0.5, 0.5) is a fifth vertex, written in x.node beside x.ele.
  ASSERT_EQ(std::system((std::string(SWEEPCIRCLE_CLI) + " triangulate " + poly.string() +
                         " -c --split-crossings --verify > " + out).c_str()),
            0)
      << slurp(out);
  std::istringstream node(slurp(dir.path() / "x.node"));
  std::size_t count = 0;
  node >> count;
  EXPECT_EQ(count, 5u);
  std::istringstream ele(slurp(dir.path() / "x.ele"));
  ele >> count;
  EXPECT_EQ(count, 4u);
}
#endif

}  // namespace
