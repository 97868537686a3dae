// SPDX-License-Identifier: MIT
// Readers and writers of tools/io: what each format accepts, the exact error (file, line,
// problem) for each kind of bad input, and exact round trips.
#include <algorithm>
#include <clocale>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <sweepcircle/io/input.h>
#include <sweepcircle/io/output.h>
#include <sweepcircle/io/poly.h>

namespace io = sweepcircle::io;
using sweepcircle::Point2;

namespace {

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, 8);
  return b;
}

/// Parses, expecting a FileError; returns it.
template <class F>
io::FileError error_of(F&& parse) {
  try {
    parse();
  } catch (const io::FileError& e) {
    return e;
  }
  ADD_FAILURE() << "no FileError thrown";
  return io::FileError("", 0, "");
}

io::FileError node_error(const std::string& text) {
  return error_of([&] { io::parse_node(text, "in.node"); });
}

io::FileError text_error(const std::string& text) {
  return error_of([&] { io::parse_text(text, "in.txt"); });
}

std::string temp_dir() {
  char name[] = "/tmp/sweepcircle-io-test-XXXXXX";
  const char* d = ::mkdtemp(name);
  EXPECT_NE(d, nullptr);
  return d ? d : "/tmp";
}

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (const dirent* e = ::readdir(d))
      if (std::strcmp(e->d_name, ".") && std::strcmp(e->d_name, "..")) names.push_back(e->d_name);
    ::closedir(d);
  }
  return names;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

// ------------------------------------------------------------------------------------ .node

TEST(NodeReader, ReadsTrianglesFormatWithCommentsBlankLinesAttributesAndMarkers) {
  const std::string text =
      "# a comment before the header\n"
      "\n"
      "  4  2  1  1   # header comment\n"
      "1 0.5 -2 7.25 1\n"
      "   \t\n"
      "2 1e3 +3 0 0 # trailing comment\n"
      "# between vertices\n"
      "3 -0x1.8p1 4.0\r\n"  // attribute and marker may be missing (Triangle defaults them to 0)
      "4 .25 5 1\n";
  const io::PointSet p = io::parse_node(text, "in.node");
  EXPECT_EQ(p.first_index, 1);
  ASSERT_EQ(p.points.size(), 4u);
  EXPECT_EQ(p.points[0].x, 0.5);
  EXPECT_EQ(p.points[0].y, -2.0);
  EXPECT_EQ(p.points[1].x, 1000.0);
  EXPECT_EQ(p.points[1].y, 3.0);
  EXPECT_EQ(p.points[2].x, -3.0);  // hexadecimal float
  EXPECT_EQ(p.points[2].y, 4.0);
  EXPECT_EQ(p.points[3].x, 0.25);
}

TEST(NodeReader, HeaderFieldsAfterTheCountAreOptionalAndIndexZeroWorks) {
  const io::PointSet p = io::parse_node("3\n0 0 0\n1 1 0\n2 0 1", "in.node");  // no final newline
  EXPECT_EQ(p.first_index, 0);
  ASSERT_EQ(p.points.size(), 3u);
  EXPECT_EQ(p.points[2].y, 1.0);
}

TEST(NodeReader, EmptyPointSetIsFine) {
  EXPECT_TRUE(io::parse_node("0 2 0 0\n", "in.node").points.empty());
}

TEST(NodeReader, SubnormalsAreReadExactlyButUnderflowToZeroAndOverflowAreErrors) {
  const io::PointSet p = io::parse_node("2 2 1 0\n0 1e-310 4.9e-324 1e-400\n1 -0x1p-1074 0x1.8p-1075 0\n", "in.node");
  EXPECT_EQ(bits(p.points[0].x), bits(0x0.012688b70e62bp-1022));  // the correctly rounded 1e-310
  EXPECT_EQ(p.points[0].y, std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(p.points[1].x, -std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(p.points[1].y, std::numeric_limits<double>::denorm_min());  // 1.5 ulp rounds to 1
  // A nonzero coordinate that would silently become 0 (and maybe a duplicate) is refused; an
  // (ignored) attribute of 1e-400 above is not. Zero written with any exponent is zero.
  for (const char* literal : {"1e-400", "-2e-324", "0.000001e-320", "0x1p-1080", "-0x0.0001p-1070"}) {
    const io::FileError e = node_error(std::string("1 2 0 0\n0 ") + literal + " 0\n");
    EXPECT_EQ(e.line(), 2u);
    EXPECT_EQ(e.problem(), std::string("x coordinate '") + literal +
                               "' underflows to zero (the smallest positive double is 4.9e-324)");
  }
  EXPECT_EQ(io::parse_node("1 2 0 0\n0 0e-400 -0.0e-999\n", "in.node").points[0].x, 0.0);
  for (const char* literal : {"1e400", "-1000e306", "0x1p1024", "123456789e301"}) {
    const io::FileError e = node_error(std::string("1 2 0 0\n0 0 ") + literal + "\n");
    EXPECT_EQ(e.problem(), std::string("y coordinate overflows to infinity '") + literal + "'");
  }
  const io::FileError e = text_error("1 2\n3 1e-330\n");
  EXPECT_EQ(std::string(e.what()), "in.txt:2: y coordinate '1e-330' underflows to zero (the smallest positive double is 4.9e-324)");
}

TEST(Readers, AUtf8ByteOrderMarkIsSkipped) {
  const std::string bom = "\xef\xbb\xbf";
  const io::PointSet node = io::parse_node(bom + "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n", "in.node");
  EXPECT_EQ(node.points.size(), 3u);
  const io::PointSet text = io::parse_text(bom + "0.5 0.25\n1 1\n", "in.txt");
  ASSERT_EQ(text.points.size(), 2u);
  EXPECT_EQ(text.points[0].x, 0.5);
  const io::ElementSet ele = io::parse_ele(bom + "1 3 0\n0 0 1 2\n", "in.ele", 0);
  EXPECT_EQ(ele.triangles, (std::vector<std::uint32_t>{0, 1, 2}));
  // Only at the very start: elsewhere those bytes are still malformed.
  EXPECT_EQ(text_error("0 0\n" + bom + "1 1\n").line(), 2u);
}

TEST(Readers, AMalformedFieldIsQuotedWholeAndACommaIsExplained) {
  io::FileError e = node_error("1 2 0 0\n0 0,0 1\n");
  EXPECT_EQ(std::string(e.what()),
            "in.node:2: malformed x coordinate '0,0' (fields are separated by blanks, not commas, in this format)");
  e = node_error("1,2 0 0\n");
  EXPECT_EQ(e.problem(), "malformed number of vertices '1,2' (fields are separated by blanks, not commas, in this format)");
  e = node_error("1 2 0 0\n0 1.5x 1\n");
  EXPECT_EQ(e.problem(), "malformed x coordinate '1.5x'");
  e = text_error("1,5 2,5\n");  // text takes commas as separators: the pair reads as 1 5 2 5
  EXPECT_EQ(e.problem(), "unexpected extra field '2' (expected one 'x y' pair per line)");
}

TEST(Readers, AreLocaleIndependentUnderACommaDecimalLocale) {
  // de_DE.UTF-8 (scripts/setup.sh generates it) reads "1.5" as 1 with strtod: every number
  // must still read as in the C locale. Missing locale: a failure, not a skip.
  const std::string previous = std::setlocale(LC_ALL, nullptr);
  ASSERT_NE(std::setlocale(LC_ALL, "de_DE.UTF-8"), nullptr)
      << "the de_DE.UTF-8 locale is not installed: run scripts/setup.sh (locales, locale-gen)";
  ASSERT_STREQ(std::localeconv()->decimal_point, ",");
  ASSERT_EQ(std::strtod("1.5", nullptr), 1.0) << "the locale is not in effect";
  const io::PointSet p = io::parse_node("3 2 1 0\n0 1.5 -2.25e-310 7.5\n1 0x1.8p1 1e300 0\n2 4.9e-324 0.1 1.5e-400\n", "in.node");
  const io::PointSet t = io::parse_text("1.5, -2.25e-310\n0x1.8p1 1e300\n4.9e-324 0.1\n", "in.txt");
  const io::FileError underflow = error_of([] { io::parse_text("1.5e-400 0\n", "u.txt"); });
  const io::FileError overflow = error_of([] { io::parse_text("0 1.5e400\n", "o.txt"); });
  std::setlocale(LC_ALL, previous.c_str());
  const std::vector<Point2> expected = {{1.5, -2.25e-310}, {3, 1e300}, {4.9e-324, 0.1}};
  for (const io::PointSet* s : {&p, &t}) {
    ASSERT_EQ(s->points.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(bits(s->points[i].x), bits(expected[i].x)) << i;
      EXPECT_EQ(bits(s->points[i].y), bits(expected[i].y)) << i;
    }
  }
  EXPECT_NE(underflow.problem().find("'1.5e-400' underflows to zero"), std::string::npos) << underflow.what();
  EXPECT_NE(overflow.problem().find("overflows to infinity '1.5e400'"), std::string::npos) << overflow.what();
}

struct BadNode {
  const char* name;
  const char* text;
  std::size_t line;
  const char* problem;  // a part of the message
};

class NodeErrors : public ::testing::TestWithParam<BadNode> {};

TEST_P(NodeErrors, NameFileLineAndProblem) {
  const BadNode& c = GetParam();
  const io::FileError e = node_error(c.text);
  EXPECT_EQ(e.file(), "in.node");
  EXPECT_EQ(e.line(), c.line) << e.what();
  EXPECT_NE(e.problem().find(c.problem), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()), "in.node:" + std::to_string(c.line) + ": " + e.problem());
}

INSTANTIATE_TEST_SUITE_P(
    AllKinds, NodeErrors,
    ::testing::Values(
        BadNode{"empty", "", 1, "empty file"},
        BadNode{"only_comments", "# nothing\n\n", 2, "empty file"},
        BadNode{"header_not_a_number", "three 2 0 0\n", 1, "malformed number of vertices 'three'"},
        BadNode{"negative_count", "-3 2 0 0\n", 1, "negative number of vertices"},
        BadNode{"dimension_3", "1 3 0 0\n0 1 2 3\n", 1, "dimension is 3"},
        BadNode{"markers_2", "1 2 0 2\n0 1 2\n", 1, "boundary markers is 2"},
        BadNode{"header_extra", "1 2 0 0 9\n0 1 2\n", 1, "unexpected extra field '9'"},
        BadNode{"malformed_x", "2 2 0 0\n0 1 2\n1 1.5.3 2\n", 3, "malformed x coordinate '1.5.3'"},
        BadNode{"malformed_y", "2 2 0 0\n0 1 2\n1 1 2x\n", 3, "malformed y coordinate '2x'"},
        BadNode{"missing_y", "2 2 0 0\n0 1 2\n1 1\n", 3, "missing y coordinate"},
        BadNode{"missing_x", "2 2 0 0\n0 1 2\n1 # x y lost\n", 3, "missing x coordinate"},
        BadNode{"truncated", "3 2 0 0\n0 1 2\n1 3 4\n", 3, "truncated"},
        BadNode{"too_many", "1 2 0 0\n0 1 2\n\n1 3 4\n", 4, "more vertices than the 1"},
        BadNode{"nan", "2 2 0 0\n0 1 2\n1 nan 4\n", 3, "NaN x coordinate"},
        BadNode{"inf", "2 2 0 0\n0 1 2\n1 3 -inf\n", 3, "infinite y coordinate"},
        BadNode{"first_index_2", "2 2 0 0\n2 1 2\n3 3 4\n", 2, "first vertex index is 2"},
        BadNode{"out_of_sequence", "3 2 0 0\n1 1 2\n2 3 4\n4 5 6\n", 4, "vertex index 4 out of sequence (expected 3)"},
        BadNode{"index_not_integer", "1 2 0 0\n0.5 1 2\n", 2, "expected an integer"},
        BadNode{"extra_field", "1 2 0 0\n0 1 2 3\n", 2, "unexpected extra field '3'"},
        BadNode{"attribute_malformed", "1 2 1 0\n0 1 2 abc\n", 2, "malformed attribute"},
        BadNode{"marker_not_integer", "1 2 0 1\n0 1 2 0.5\n", 2, "malformed boundary marker"},
        BadNode{"binary_garbage", "\x01\xff\x7f", 1, "'\\x01\\xff\\x7f'"},
        BadNode{"huge_count", "99999999999 2 0 0\n", 1, "more than 32-bit indices"},
        BadNode{"lying_count", "4000000000 2 0 0\n0 1 2\n", 2, "truncated"}),
    [](const ::testing::TestParamInfo<BadNode>& info) { return info.param.name; });

TEST(NodeReader, NeverReadsPastTheBuffer) {
  // A number that runs to the end of the buffer, with digits beyond it in memory.
  const std::string backing = "1 2 0 0\n0 1 2345";
  const std::string_view cut(backing.data(), backing.size() - 3);  // "... 0 1 2"
  const io::PointSet p = io::parse_node(cut, "in.node");
  EXPECT_EQ(p.points[0].y, 2.0);
}

// ------------------------------------------------------------------------------------ text

TEST(TextReader, WhitespaceOrCommaSeparatedWithComments) {
  const io::PointSet p = io::parse_text("# x, y\n1 2\n3,4\n\n 5 ,\t6 # six\n-7.5e-1,+8\n", "in.txt");
  ASSERT_EQ(p.points.size(), 4u);
  EXPECT_EQ(p.first_index, 0);
  EXPECT_EQ(p.points[1].x, 3.0);
  EXPECT_EQ(p.points[1].y, 4.0);
  EXPECT_EQ(p.points[2].y, 6.0);
  EXPECT_EQ(p.points[3].x, -0.75);
  EXPECT_EQ(p.points[3].y, 8.0);
}

TEST(TextReader, ErrorsNameTheLine) {
  io::FileError e = text_error("1 2\n3\n");
  EXPECT_EQ(e.line(), 2u);
  EXPECT_NE(e.problem().find("missing y coordinate"), std::string::npos) << e.what();
  e = text_error("1 2\n\n# c\n3 4 5\n");
  EXPECT_EQ(e.line(), 4u);
  EXPECT_NE(e.problem().find("unexpected extra field '5'"), std::string::npos) << e.what();
  e = text_error("1 2\nNaN 2\n");
  EXPECT_EQ(e.line(), 2u);
  EXPECT_NE(e.problem().find("NaN"), std::string::npos);
  e = text_error("1 2\n3 infinity\n");
  EXPECT_NE(e.problem().find("infinite"), std::string::npos);
  e = text_error("1 2\n3 4e\n");
  EXPECT_NE(e.problem().find("malformed y coordinate '4e'"), std::string::npos) << e.what();
}

// ------------------------------------------------------------------------------------- bin

TEST(BinReader, LittleEndianPairsAndSizeCheck) {
  const std::vector<Point2> pts = {{1.5, -2}, {0x1p-1074, 1e308}};
  io::Sink s;
  io::write_bin(s, pts.data(), pts.size());
  ASSERT_EQ(s.str().size(), 32u);
  EXPECT_EQ(static_cast<unsigned char>(s.str()[7]), 0x3f);  // 1.5 = 0x3ff8..., high byte last
  const io::PointSet p = io::parse_bin(s.str(), "in.bin");
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_EQ(bits(p.points[1].x), bits(0x1p-1074));
  EXPECT_EQ(p.points[1].y, 1e308);
  EXPECT_TRUE(io::parse_bin("", "in.bin").points.empty());

  io::FileError e = error_of([&] { io::parse_bin(s.str().substr(0, 31), "in.bin"); });
  EXPECT_EQ(e.line(), 0u);
  EXPECT_EQ(std::string(e.what()).rfind("in.bin: truncated: 31 bytes", 0), 0u) << e.what();
  const std::vector<Point2> bad = {{0, 0}, {std::nan(""), 0}};
  io::Sink b;
  io::write_bin(b, bad.data(), bad.size());
  e = error_of([&] { io::parse_bin(b.str(), "in.bin"); });
  EXPECT_NE(e.problem().find("point 1 (byte 16) has a NaN"), std::string::npos) << e.what();
}

// ------------------------------------------------------------------------------------- .ele

TEST(EleReader, NumbersRelativeToTheNodeFirstIndex) {
  const std::string ele = "# made by Triangle\n2 3 0\n1 1 2 3\n2 3 2 4 # comment\n";
  const io::ElementSet e = io::parse_ele(ele, "in.ele", 1);
  EXPECT_EQ(e.first_index, 1);
  EXPECT_EQ(e.triangles, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}));
  const io::ElementSet z = io::parse_ele("1 3 0\n0 0 1 2\n", "in.ele", 0);
  EXPECT_EQ(z.triangles, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(EleReader, SixNodeTrianglesAndAttributes) {
  const io::ElementSet e = io::parse_ele("1 6 1\n0 0 1 2 3 4 5 0.5\n", "in.ele", 0);
  EXPECT_EQ(e.triangles, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(EleReader, Errors) {
  const auto ele_error = [](const std::string& text, int first) {
    return error_of([&] { io::parse_ele(text, "in.ele", first); });
  };
  io::FileError e = ele_error("2 3 0\n1 1 2 3\n", 1);
  EXPECT_EQ(e.line(), 2u);
  EXPECT_NE(e.problem().find("truncated"), std::string::npos) << e.what();
  e = ele_error("1 3 0\n1 0 1 2\n", 1);
  EXPECT_NE(e.problem().find("vertex number 0 is below the points' first index 1"), std::string::npos) << e.what();
  e = ele_error("1 4 0\n0 0 1 2 3\n", 0);
  EXPECT_NE(e.problem().find("nodes per triangle is 4"), std::string::npos) << e.what();
  e = ele_error("1 3 0\n0 0 1\n", 0);
  EXPECT_NE(e.problem().find("missing vertex number"), std::string::npos) << e.what();
  e = ele_error("1 3 0\n0 0 1 2\n1 2 3 4\n", 0);
  EXPECT_EQ(e.line(), 3u);
  EXPECT_NE(e.problem().find("more triangles"), std::string::npos) << e.what();
  e = ele_error("1 3 0\n0 0 1 99999999999\n", 0);
  EXPECT_NE(e.problem().find("beyond 32-bit"), std::string::npos) << e.what();
}

// ------------------------------------------------------------------------------ round trips

namespace {
std::vector<Point2> awkward_points() {
  return {{0.1, 0.2},       {-0.0, 1e-310},   {1e308, -1e308}, {3.141592653589793, 2.718281828459045},
          {1.0 / 3, 2.0 / 3}, {123456789012345678.0, 5e-324}, {-2.5, 0}};
}
}  // namespace

TEST(RoundTrip, NodeTextAndBinGiveBackTheSameDoubles) {
  const std::vector<Point2> pts = awkward_points();
  for (const io::PointFormat f : {io::PointFormat::node, io::PointFormat::text, io::PointFormat::bin}) {
    for (int first : {0, 1}) {
      io::Sink s;
      io::write_points(s, pts.data(), pts.size(), f, first, "comment\nwith a newline");
      const io::PointSet p = io::parse_points(s.str(), "x", f);
      ASSERT_EQ(p.points.size(), pts.size());
      EXPECT_EQ(p.first_index, f == io::PointFormat::node ? first : 0);
      for (std::size_t i = 0; i < pts.size(); ++i) {
        EXPECT_EQ(bits(p.points[i].x), bits(pts[i].x)) << i;
        EXPECT_EQ(bits(p.points[i].y), bits(pts[i].y)) << i;
      }
    }
  }
}

RC_GTEST_PROP(RoundTrip, AnyFiniteDoublesSurviveNode, (std::vector<std::uint64_t> raw)) {
  std::vector<Point2> pts;
  for (std::size_t i = 0; i + 1 < raw.size(); i += 2) {
    double x, y;
    std::memcpy(&x, &raw[i], 8);
    std::memcpy(&y, &raw[i + 1], 8);
    if (std::isfinite(x) && std::isfinite(y)) pts.push_back({x, y});
  }
  io::Sink s;
  io::write_node(s, pts.data(), pts.size(), 1);
  const io::PointSet p = io::parse_node(s.str(), "x.node");
  RC_ASSERT(p.points.size() == pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    RC_ASSERT(bits(p.points[i].x) == bits(pts[i].x));
    RC_ASSERT(bits(p.points[i].y) == bits(pts[i].y));
  }
}

RC_GTEST_PROP(Readers, ArbitraryBytesGiveDataOrFileErrorNeverACrash, (std::string bytes)) {
  for (const io::PointFormat f : {io::PointFormat::node, io::PointFormat::text, io::PointFormat::bin}) {
    try {
      io::parse_points(bytes, "x", f);
    } catch (const io::FileError&) {
    }
  }
  try {
    io::parse_ele(bytes, "x", 1);
  } catch (const io::FileError&) {
  }
}

namespace {
// A unit square split in two, plus a duplicate point that is no vertex.
const std::vector<Point2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
const std::vector<std::uint32_t> square_tris = {0, 1, 2, 0, 2, 3};
const std::vector<std::uint32_t> square_hull = {0, 1, 2, 3};

io::MeshView square_view(int first_index) {
  io::MeshView m;
  m.points = square.data();
  m.point_count = square.size();
  m.triangles = square_tris.data();
  m.triangle_count = 2;
  m.hull = square_hull.data();
  m.hull_size = square_hull.size();
  m.first_index = first_index;
  return m;
}
}  // namespace

TEST(RoundTrip, EleNumberingFollowsTheNodeFirstIndex) {
  for (int first : {0, 1}) {
    io::Sink s;
    io::write_ele(s, square_view(first));
    const std::string expected = first ? "2 3 0\n1 1 2 3\n2 1 3 4\n" : "2 3 0\n0 0 1 2\n1 0 2 3\n";
    EXPECT_EQ(s.str(), expected);
    const io::ElementSet e = io::parse_ele(s.str(), "x.ele", first);
    EXPECT_EQ(e.first_index, first);
    EXPECT_EQ(e.triangles, square_tris);
  }
}

TEST(RoundTrip, OffObjVtkCarryThePointsAndTriangles) {
  for (const io::MeshFormat f : {io::MeshFormat::off, io::MeshFormat::obj, io::MeshFormat::vtk}) {
    io::Sink s;
    io::write_mesh(s, square_view(1), f);
    std::istringstream in(s.str());
    std::vector<Point2> pts;
    std::vector<std::uint32_t> tris;
    std::string word;
    if (f == io::MeshFormat::off) {
      std::size_t n, t, e;
      in >> word >> n >> t >> e;
      EXPECT_EQ(word, "OFF");
      for (std::size_t i = 0; i < n; ++i) {
        double x, y, z;
        in >> x >> y >> z;
        pts.push_back({x, y});
        EXPECT_EQ(z, 0.0);
      }
      for (std::size_t i = 0; i < t; ++i) {
        std::uint32_t k, a, b, c;
        in >> k >> a >> b >> c;
        EXPECT_EQ(k, 3u);
        tris.insert(tris.end(), {a, b, c});
      }
    } else if (f == io::MeshFormat::obj) {
      std::string line;
      while (std::getline(in, line)) {
        std::istringstream l(line);
        l >> word;
        if (word == "v") {
          double x, y, z;
          l >> x >> y >> z;
          pts.push_back({x, y});
        } else if (word == "f") {
          std::uint32_t a, b, c;
          l >> a >> b >> c;
          tris.insert(tris.end(), {a - 1, b - 1, c - 1});  // OBJ is 1-based
        }
      }
    } else {
      std::string line;
      std::getline(in, line);
      EXPECT_EQ(line, "# vtk DataFile Version 3.0");
      std::size_t n, t, size;
      while (in >> word && word != "POINTS") {}
      in >> n >> word;
      for (std::size_t i = 0; i < n; ++i) {
        double x, y, z;
        in >> x >> y >> z;
        pts.push_back({x, y});
      }
      in >> word >> t >> size;
      EXPECT_EQ(word, "CELLS");
      EXPECT_EQ(size, 4 * t);
      for (std::size_t i = 0; i < t; ++i) {
        std::uint32_t k, a, b, c;
        in >> k >> a >> b >> c;
        tris.insert(tris.end(), {a, b, c});
      }
      in >> word >> t;
      EXPECT_EQ(word, "CELL_TYPES");
      for (std::size_t i = 0; i < t; ++i) {
        int type;
        in >> type;
        EXPECT_EQ(type, 5);  // VTK_TRIANGLE
      }
    }
    ASSERT_EQ(pts.size(), square.size()) << io::extension(f);
    for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_TRUE(pts[i] == square[i]) << io::extension(f);
    EXPECT_EQ(tris, square_tris) << io::extension(f);
  }
}

TEST(Svg, DrawsEdgesPointsHullAndSaysWhatItOmits) {
  io::Sink s;
  io::write_svg(s, square_view(0));
  const std::string& svg = s.str();
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("<polygon"), std::string::npos);  // the hull
  // 5 distinct edges (the diagonal once), drawn as M..L.. segments.
  const std::size_t path = svg.find("d=\"M");
  ASSERT_NE(path, std::string::npos);
  const std::string edges = svg.substr(path, svg.find('"', path + 3) - path);
  EXPECT_EQ(std::count(edges.begin(), edges.end(), 'L'), 5);
  EXPECT_NE(svg.find("5 points, 2 triangles, 4 hull vertices"), std::string::npos);
  EXPECT_EQ(svg.find("omitted"), std::string::npos);

  io::SvgOptions small;
  small.max_points = 4;
  io::Sink o;
  io::write_svg(o, square_view(0), small);
  EXPECT_NE(o.str().find("edges and points omitted (more than 4 points); hull shown"), std::string::npos);
  EXPECT_EQ(o.str().find("d=\"M"), std::string::npos);
}

TEST(Svg, SteinerPointsInTheirOwnColourAndCounted) {
  // The square's last two points counted as Steiner points (input_points = 3).
  io::SvgOptions o;
  o.input_points = 3;
  io::Sink s;
  io::write_svg(s, square_view(0), o);
  const std::string& svg = s.str();
  const auto dots = [&](const char* colour) {
    const std::size_t at = svg.find(std::string("stroke=\"") + colour + "\"");
    if (at == std::string::npos) return std::string();
    const std::size_t d = svg.find(" d=\"", at) + 4;
    return svg.substr(d, svg.find('"', d) - d);
  };
  const std::string input = dots("#1b1b1b"), steiner = dots("#27ae60");
  EXPECT_EQ(std::count(input.begin(), input.end(), 'M'), 3) << input;
  EXPECT_EQ(std::count(steiner.begin(), steiner.end(), 'M'), 2) << steiner;
  EXPECT_EQ(steiner, "M12.00 12.00h0M12.00 1012.00h0");  // points 3 (0,1) and 4 (0,0), y up
  EXPECT_NE(svg.find("5 points (2 Steiner), 2 triangles, 4 hull vertices"), std::string::npos);
  // Default: every point an input point, as before.
  io::Sink d;
  io::write_svg(d, square_view(0));
  EXPECT_EQ(d.str().find("#27ae60"), std::string::npos);
  EXPECT_EQ(d.str().find("Steiner"), std::string::npos);
}

TEST(Svg, ExtremeScalesAreNormalisedFirst) {
  // A 3 x 3 lattice (x0 + i s, y0 + j s) at spans from the subnormal range to beyond DBL_MAX:
  // the picture is the same, 1000 pixels wide, points at 0, 1/2 and 1 of it, no inf or nan.
  const double big = std::numeric_limits<double>::max();
  struct Scale {
    double x0, y0, s;
  };
  const Scale scales[] = {
      {0, 0, 1},                          // the ordinary case
      {0, 0, 1e-310},                     // span 2e-310 (subnormal)
      {0, 0, std::ldexp(1.0, -1074)},     // span of two subnormal ulps
      {-1e-306, 1e-306, 0.6e-306},        // span 1.2e-306
      {-big, -big, big},                  // x and y from -DBL_MAX to DBL_MAX: the span overflows
      {big - std::ldexp(big, -8), 0, std::ldexp(big, -9)},  // near DBL_MAX, span DBL_MAX / 256
  };
  for (const Scale& sc : scales) {
    SCOPED_TRACE(sc.s);
    std::vector<Point2> p;
    const double xs[3] = {sc.x0, sc.x0 + sc.s, sc.x0 + sc.s + sc.s};  // exact at every scale here
    const double ys[3] = {sc.y0, sc.y0 + sc.s, sc.y0 + sc.s + sc.s};
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) p.push_back({xs[i], ys[j]});
    ASSERT_TRUE(std::isfinite(xs[2]) && std::isfinite(ys[2]) && xs[2] - xs[1] == xs[1] - xs[0]);
    io::MeshView m;
    m.points = p.data();
    m.point_count = p.size();
    io::Sink out;
    io::write_svg(out, m);
    const std::string& svg = out.str();
    EXPECT_EQ(svg.find("inf"), std::string::npos) << svg;
    EXPECT_EQ(svg.find("nan"), std::string::npos) << svg;
    EXPECT_NE(svg.find("width=\"1024\" height=\"1048\""), std::string::npos) << svg.substr(0, 200);
    // The points path: "M x yh0" per point, in input order.
    const std::size_t d = svg.find("d=\"M", svg.find("stroke=\"#1b1b1b\""));
    ASSERT_NE(d, std::string::npos);
    std::istringstream in(svg.substr(d + 3, svg.find('"', d + 3) - d - 3));
    const double at[3] = {12, 512, 1012};
    for (int k = 0; k < 9; ++k) {
      char mchar = 0, hchar = 0, zero = 0;
      double x = -1, y = -1;
      in >> mchar >> x >> y >> hchar >> zero;
      EXPECT_EQ(mchar, 'M');
      EXPECT_EQ(x, at[k % 3]) << "point " << k;
      EXPECT_EQ(y, at[2 - k / 3]) << "point " << k;  // y up
    }
  }
}

// ---------------------------------------------------------------------------------- files

TEST(Files, MissingFileAndDirectoryAreFileErrors) {
  io::FileError e = error_of([] { io::read_points("/nonexistent/x.node", io::PointFormat::node); });
  EXPECT_EQ(std::string(e.what()), "/nonexistent/x.node: cannot open: No such file or directory");
  e = error_of([] { io::read_points("/tmp", io::PointFormat::node); });
  EXPECT_EQ(std::string(e.what()), "/tmp: is a directory");
}

TEST(Files, ReadsMappedFilesWhole) {
  const std::string dir = temp_dir();
  const std::string path = dir + "/p.node";
  {
    io::AtomicFile f(path);
    io::write_node(f.sink(), square.data(), square.size(), 1);
    f.commit();
  }
  const io::PointSet p = io::read_points(path, io::point_format_from_name(path));
  EXPECT_EQ(p.first_index, 1);
  EXPECT_EQ(p.points.size(), square.size());
  ::unlink(path.c_str());
  ::rmdir(dir.c_str());
}

TEST(AtomicFile, AppearsCompleteOrNotAtAll) {
  const std::string dir = temp_dir();
  const std::string path = dir + "/out.ele";
  {
    io::AtomicFile f(path);
    EXPECT_TRUE(files_in(dir).empty()) << "nothing is created before the writing starts";
    f.sink().put("partial");
    f.sink().flush();
    EXPECT_EQ(files_in(dir).size(), 1u);  // the temporary, under another name
    EXPECT_TRUE(files_in(dir)[0] != "out.ele");
  }  // no commit: an error happened
  EXPECT_TRUE(files_in(dir).empty());

  {
    io::AtomicFile f(path);
    f.sink().put("complete\n");
    f.commit();
  }
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"out.ele"});
  EXPECT_EQ(slurp(path), "complete\n");
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_NE(st.st_mode & 0044, 0u) << "readable like an ordinary new file (umask permitting)";

  {  // a failed rewrite leaves the old file as it was
    io::AtomicFile f(path);
    f.sink().put("new but unfinished");
  }
  EXPECT_EQ(slurp(path), "complete\n");
  ::unlink(path.c_str());
  ::rmdir(dir.c_str());

  const io::FileError e = error_of([] { io::AtomicFile f("/nonexistent-dir/out.ele"); });
  EXPECT_EQ(std::string(e.what()), "/nonexistent-dir/out.ele: cannot write: No such file or directory");
  EXPECT_EQ(std::string(error_of([&] { io::AtomicFile f(dir + "/.."); }).what()),
            dir + "/..: cannot write: not a file name");
}

TEST(AtomicFile, RecognisesTheInputByDeviceAndInode) {
  const std::string dir = temp_dir();
  const std::string path = dir + "/p.node", link = dir + "/link.node", hard = dir + "/hard.node";
  {
    io::AtomicFile f(path);
    io::write_node(f.sink(), square.data(), square.size(), 0);
    f.commit();
  }
  ASSERT_EQ(::symlink("p.node", link.c_str()), 0);
  ASSERT_EQ(::link(path.c_str(), hard.c_str()), 0);
  const io::FileBytes bytes(path);
  ASSERT_TRUE(bytes.identity().known);
  for (const std::string& name : {path, link, hard, dir + "/./p.node"}) EXPECT_TRUE(io::AtomicFile(name).is(bytes.identity())) << name;
  EXPECT_FALSE(io::AtomicFile(dir + "/other.ele").is(bytes.identity()));
  EXPECT_FALSE(io::AtomicFile("/dev/null").is(bytes.identity()));
  EXPECT_TRUE(io::AtomicFile("/dev/null").direct());
  EXPECT_FALSE(io::AtomicFile(link).direct());
  for (const std::string& name : {path, link, hard}) ::unlink(name.c_str());
  ::rmdir(dir.c_str());
}

TEST(Names, FormatsAndExtensions) {
  EXPECT_EQ(io::point_format_from_name("a/b.node"), io::PointFormat::node);
  EXPECT_EQ(io::point_format_from_name("b.bin"), io::PointFormat::bin);
  EXPECT_EQ(io::point_format_from_name("b.txt"), io::PointFormat::text);
  EXPECT_EQ(io::point_format_from_name("-"), io::PointFormat::node);
  io::MeshFormat f = io::MeshFormat::ele;
  EXPECT_TRUE(io::mesh_format_from_name("x/out.svg", f));
  EXPECT_EQ(f, io::MeshFormat::svg);
  EXPECT_FALSE(io::mesh_format_from_name("x.d/out", f));
  EXPECT_EQ(io::replace_extension("dir.v2/points.node", ".ele"), "dir.v2/points.ele");
  EXPECT_EQ(io::replace_extension("dir.v2/points", ".ele"), "dir.v2/points.ele");
  EXPECT_EQ(io::replace_extension(".hidden", ".ele"), ".hidden.ele");
  EXPECT_THROW(io::parse_mesh_format("stl"), std::invalid_argument);
  EXPECT_THROW(io::parse_point_format("csv"), std::invalid_argument);
}

// ------------------------------------------------------- Triangle's outputs (sweepcircle triangle)

TEST(NodeVertices, KeepAttributesAndMarkersAndRoundTrip) {
  const io::PolyFile f = io::parse_node_vertices("# c\n3 2 2 1\n1 0 0 1.5 -2 7\n2 1 0 3 4\n3 0.25 1 5 6 0\n", "a.node");
  EXPECT_EQ(f.first_index, 1);
  ASSERT_EQ(f.points.size(), 3u);
  EXPECT_EQ(f.attribute_count, 2u);
  EXPECT_TRUE(f.has_vertex_markers);
  EXPECT_EQ(f.attributes[0], (std::vector<double>{1.5, -2}));
  EXPECT_EQ(f.vertex_markers, (std::vector<long long>{7, 0, 0}));
  io::Sink out;
  io::write_node_vertices(out, f, "Generated by a test");
  EXPECT_EQ(out.str(), "# Generated by a test\n3 2 2 1\n1 0 0 1.5 -2 7\n2 1 0 3 4 0\n3 0.25 1 5 6 0\n");
  const io::PolyFile g = io::parse_node_vertices(out.str(), "b.node");
  EXPECT_EQ(g.points, f.points);
  EXPECT_EQ(g.attributes, f.attributes);
  EXPECT_EQ(g.vertex_markers, f.vertex_markers);
  // Missing attributes are 0 as in parse_node; more fields, or content after the vertices, are errors.
  EXPECT_EQ(io::parse_node_vertices("1 2 2 0\n0 1 1\n", "c.node").attributes[0], (std::vector<double>{0, 0}));
  EXPECT_THROW(io::parse_node_vertices("1 2 0 0\n0 1 1 5\n", "d.node"), io::FileError);
  EXPECT_THROW(io::parse_node_vertices("1 2 0 0\n0 1 1\n1 0\n", "e.node"), io::FileError);
}

TEST(PolyWriter, VerticesInTheNodeWritesCountZeroAsTriangle) {
  io::PolyFile f;
  f.vertices_in_node = true;
  f.first_index = 1;
  f.attribute_count = 1;
  f.has_vertex_markers = true;
  f.segment_markers = true;
  f.segments = {{0, 1, 3}, {1, 2, 0}};
  f.holes = {{0.5, 0.25}};
  io::Sink out;
  io::write_poly(out, f);
  EXPECT_EQ(out.str(), "0 2 1 1\n2 1\n1 1 2 3\n2 2 3 0\n1\n1 0.5 0.25\n");
}

TEST(EdgeNeighWriters, EveryEdgeOnceAndNeighboursOppositeCorners) {
  // Two triangles sharing the edge 1-2 of the square 0 (0,0), 1 (1,0), 2 (0,1), 3 (1,1).
  const std::vector<Point2> p{{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  const std::vector<std::uint32_t> t{0, 1, 2, 2, 1, 3};
  const std::uint32_t none = 0xffffffffu;
  const std::vector<std::uint32_t> h{none, 3, none, 1, none, none};
  io::MeshView m;
  m.points = p.data();
  m.point_count = p.size();
  m.triangles = t.data();
  m.triangle_count = 2;
  m.halfedges = h.data();
  m.first_index = 1;
  const std::vector<long long> marker{1, 0, 1, 0, 1, 1};
  io::Sink e;
  io::write_edge(e, m, marker.data());
  EXPECT_EQ(e.str(), "5 1\n1 1 2 1\n2 2 3 0\n3 3 1 1\n4 2 4 1\n5 4 3 1\n");
  io::Sink n;
  io::write_neigh(n, m);
  EXPECT_EQ(n.str(), "2 3\n1 2 -1 -1\n2 -1 -1 1\n");
  io::Sink bare;
  io::write_edge(bare, m, nullptr);
  EXPECT_EQ(bare.str().substr(0, 10), "5 0\n1 1 2\n");
}
