// SPDX-License-Identifier: MIT
// End-to-end tests of the sweepcircle program: the built binary run on files in a temporary
// directory, checking exit status, standard output/error and the files left behind.
#include <sys/stat.h>
#include <sys/wait.h>
#include <dirent.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <sweepcircle/constrained.h>
#include <sweepcircle/io/input.h>
#include <sweepcircle/io/output.h>
#include <sweepcircle/io/poly.h>
#include <sweepcircle/kernel.h>
#include <sweepcircle/point_sets.h>
#include <sweepcircle/pslg_sets.h>

namespace io = sweepcircle::io;
using sweepcircle::Point2;

namespace {

struct Result {
  int status = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void spit(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

std::size_t lines_in(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    char name[] = "/tmp/sweepcircle-cli-test-XXXXXX";
    ASSERT_NE(::mkdtemp(name), nullptr);
    root_ = name;
    dir_ = root_ + "/work";
    ASSERT_EQ(::mkdir(dir_.c_str(), 0755), 0);
  }
  void TearDown() override {
    const std::string cmd = "rm -rf '" + root_ + "'";
    if (std::system(cmd.c_str()) != 0) ADD_FAILURE() << "cannot remove " << root_;
  }

  std::string path(const std::string& name) const { return dir_ + "/" + name; }

  /// Runs the program with `args` (a shell fragment) in the work directory.
  Result run(const std::string& args, const std::string& stdin_path = "") const {
    std::string cmd = "cd '" + dir_ + "' && '" SWEEPCIRCLE_CLI "' " + args + " >'" + root_ + "/stdout' 2>'" +
                      root_ + "/stderr'";
    if (!stdin_path.empty()) cmd += " <'" + stdin_path + "'";
    else cmd += " </dev/null";
    const int rc = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc);
    r.out = slurp(root_ + "/stdout");
    r.err = slurp(root_ + "/stderr");
    return r;
  }

  /// The names in the work directory (to check nothing, not even a temporary, is left).
  std::set<std::string> files() const {
    std::set<std::string> names;
    if (DIR* d = ::opendir(dir_.c_str())) {
      while (const dirent* e = ::readdir(d))
        if (std::strcmp(e->d_name, ".") && std::strcmp(e->d_name, "..")) names.insert(e->d_name);
      ::closedir(d);
    }
    return names;
  }

  void write_node(const std::string& name, const std::vector<Point2>& p, int first_index = 0) const {
    io::AtomicFile f(path(name));
    io::write_node(f.sink(), p.data(), p.size(), first_index);
    f.commit();
  }

  std::string root_, dir_;
};

std::vector<Point2> uniform(std::size_t n, std::uint64_t seed = 7) {
  return sweepcircle::point_sets::generate(sweepcircle::point_sets::Family::uniform, n, seed);
}

}  // namespace

// ---------------------------------------------------------------------------- help, version

TEST_F(Cli, VersionIsTheProjectVersion) {
  const Result r = run("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "sweepcircle " SWEEPCIRCLE_VERSION_STRING "\n");
}

TEST_F(Cli, HelpForTheProgramAndEachCommand) {
  for (const char* args : {"--help", "help", "triangulate --help", "generate --help", "verify --help",
                           "help triangulate", "triangulate x.node --stats -h"}) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 0) << args;
    EXPECT_NE(r.out.find("Usage: sweepcircle"), std::string::npos) << args;
    EXPECT_TRUE(r.err.empty()) << args;
  }
  EXPECT_NE(run("verify --help").out.find("Usage: sweepcircle verify POINTS TRIANGLES"), std::string::npos);
  EXPECT_NE(run("generate --help").out.find("--tilt"), std::string::npos);
  EXPECT_EQ(run("").status, 2);  // no command: the overview on stderr
}

// ------------------------------------------------------------- generate, triangulate, verify

TEST_F(Cli, EveryFamilyGeneratesTriangulatesAndVerifies) {
  for (const auto& [family, name] : sweepcircle::point_sets::family_names()) {
    SCOPED_TRACE(name);
    const std::string tilt = family == sweepcircle::point_sets::Family::grid ? " --tilt 30" : "";
    Result r = run(std::string("generate --dist ") + name + " -n 300 --seed 5" + tilt + " -o p.node");
    ASSERT_EQ(r.status, 0) << r.err;
    // The same points as the library's generator (one source of truth), read back exactly.
    const io::PointSet p = io::read_points(path("p.node"), io::PointFormat::node);
    const std::vector<Point2> expected = sweepcircle::point_sets::generate(family, 300, 5, tilt.empty() ? 0 : 30);
    ASSERT_EQ(p.points.size(), expected.size());
    EXPECT_TRUE(std::equal(p.points.begin(), p.points.end(), expected.begin()));

    r = run("triangulate p.node --verify --stats");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("verified (exact): a valid Delaunay triangulation of 300 points"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("in-circle tests"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("time: sweep"), std::string::npos) << r.out;
    if (family == sweepcircle::point_sets::Family::collinear) {
      EXPECT_EQ(r.err, "sweepcircle: note: p.node: all 300 distinct points are collinear: no triangles\n");
    } else {
      EXPECT_TRUE(r.err.empty()) << r.err;
    }
    ASSERT_TRUE(exists(path("p.ele")));

    r = run("verify p.node p.ele");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_EQ(r.out.rfind("valid: ", 0), 0u) << r.out;
    EXPECT_EQ(files(), (std::set<std::string>{"p.node", "p.ele"}));
    ::unlink(path("p.ele").c_str());
  }
}

TEST_F(Cli, GenerateWritesTextBinAndOneBasedNode) {
  ASSERT_EQ(run("generate --dist gaussian -n 50 -o g.bin").status, 0);
  ASSERT_EQ(run("generate --dist gaussian -n 50 -o g.txt").status, 0);
  ASSERT_EQ(run("generate --dist gaussian -n 50 --first-index 1 -o g.node").status, 0);
  const auto expected = sweepcircle::point_sets::generate(sweepcircle::point_sets::Family::gaussian, 50, 1);
  for (const char* name : {"g.bin", "g.txt", "g.node"}) {
    const io::PointSet p = io::read_points(path(name), io::point_format_from_name(name));
    EXPECT_TRUE(p.points.size() == 50 && std::equal(p.points.begin(), p.points.end(), expected.begin())) << name;
  }
  EXPECT_EQ(slurp(path("g.bin")).size(), 50u * 16);
  EXPECT_EQ(io::read_points(path("g.node"), io::PointFormat::node).first_index, 1);
}

TEST_F(Cli, EleNumberingFollowsTheNodeFirstIndex) {
  const std::vector<Point2> pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.25}};
  for (int first : {0, 1}) {
    write_node("s.node", pts, first);
    ASSERT_EQ(run("triangulate s.node").status, 0);
    const std::string ele = slurp(path("s.ele"));
    std::istringstream in(ele);
    std::size_t count, corners, attrs;
    in >> count >> corners >> attrs;
    EXPECT_EQ(count, 4u);
    EXPECT_EQ(corners, 3u);
    EXPECT_EQ(attrs, 0u);
    std::set<long> vertices;
    for (std::size_t t = 0; t < count; ++t) {
      long index, a, b, c;
      in >> index >> a >> b >> c;
      EXPECT_EQ(index, static_cast<long>(t) + first);
      vertices.insert({a, b, c});
    }
    EXPECT_EQ(*vertices.begin(), first);
    EXPECT_EQ(*vertices.rbegin(), 4 + first);
    EXPECT_EQ(run("verify s.node s.ele").status, 0);
  }
}

TEST_F(Cli, AcceptsATriangulationWrittenByTriangle) {
  // Triangle's own layout (1-based, padded columns, its trailing comment line).
  spit(path("sq.node"), "5  2  0  0\n   1    0  0\n   2    1  0\n   3    1  1\n   4    0  1\n   5    0.5  0.5\n");
  spit(path("sq.ele"),
       "4  3  0\n    1       5     1     2\n    2       5     2     3\n    3       5     3     4\n"
       "    4       5     4     1\n# Generated by triangle sq.node\n");
  const Result r = run("verify sq.node sq.ele");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
}

TEST_F(Cli, EveryOutputFormat) {
  write_node("p.node", uniform(200));
  ASSERT_EQ(run("triangulate p.node").status, 0);
  const io::ElementSet ele = io::read_elements(path("p.ele"), 0);
  const std::size_t t = ele.triangles.size() / 3;
  ASSERT_GT(t, 300u);

  struct Case {
    const char* args;
    const char* file;
    const char* starts;
  };
  for (const Case& c : {Case{"--format off", "p.off", "OFF\n200 "}, Case{"-o m.off", "m.off", "OFF\n"},
                        Case{"--format obj", "p.obj", "# sweepcircle"}, Case{"-o m.obj", "m.obj", "# sweepcircle"},
                        Case{"--format vtk", "p.vtk", "# vtk DataFile Version 3.0\n"},
                        Case{"-o m.vtk", "m.vtk", "# vtk"}, Case{"--format svg", "p.svg", "<?xml"},
                        Case{"-o pic.svg", "pic.svg", "<?xml"}, Case{"--format=ele -o other", "other", ""}}) {
    const Result r = run(std::string("triangulate p.node ") + c.args);
    ASSERT_EQ(r.status, 0) << c.args << r.err;
    const std::string s = slurp(path(c.file));
    EXPECT_EQ(s.rfind(c.starts, 0), 0u) << c.args << ": " << s.substr(0, 40);
    if (std::string(c.file).find(".off") != std::string::npos) {
      EXPECT_EQ(lines_in(s), 2 + 200 + t) << c.args;
    } else if (std::string(c.file).find(".obj") != std::string::npos) {
      EXPECT_EQ(lines_in(s), 1 + 200 + t) << c.args;
    } else if (std::string(c.file).find(".svg") != std::string::npos) {
      EXPECT_NE(s.find("200 points, " + std::to_string(t) + " triangles"), std::string::npos);
      EXPECT_NE(s.find("</svg>"), std::string::npos);
    }
  }
  EXPECT_NE(slurp(path("other")).find(std::to_string(t) + " 3 0\n"), std::string::npos);
}

TEST_F(Cli, TextBinAndStdinInputsGiveTheSameTriangles) {
  const std::vector<Point2> pts = uniform(150, 3);
  write_node("p.node", pts);
  {
    io::AtomicFile f(path("p.bin"));
    io::write_bin(f.sink(), pts.data(), pts.size());
    f.commit();
  }
  std::string text = "# x, y with commas\n";
  for (const Point2& p : pts) {
    io::Sink s;
    s.put_double(p.x);
    s.put(", ");
    s.put_double(p.y);
    text += s.str() + "\n\n";
  }
  spit(path("p.txt"), text);
  ASSERT_EQ(run("triangulate p.node").status, 0);
  ASSERT_EQ(run("triangulate p.bin").status, 0);
  ASSERT_EQ(run("triangulate p.txt").status, 0);
  const std::string reference = slurp(path("p.ele"));
  ASSERT_FALSE(reference.empty());
  ::rename(path("p.ele").c_str(), path("ref.ele").c_str());
  ASSERT_EQ(run("triangulate p.bin -o p.ele").status, 0);
  EXPECT_EQ(slurp(path("p.ele")), reference);
  ASSERT_EQ(run("triangulate p.txt -o p.ele").status, 0);
  EXPECT_EQ(slurp(path("p.ele")), reference);

  Result r = run("triangulate - -o -", path("p.node"));  // stdin (.node) to stdout
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, reference);
  r = run("triangulate - --input-format text", path("p.txt"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, reference);
  r = run("verify p.bin ref.ele");
  EXPECT_EQ(r.status, 0) << r.out;
}

TEST_F(Cli, KernelsAgreeOnTheCanonicalTriangulation) {
  // A grid: many cocircular quadruples, where only exact predicates + the tie-break agree.
  ASSERT_EQ(run("generate --dist grid -n 144 -o g.node").status, 0);
  ASSERT_EQ(run("triangulate g.node -o adaptive.ele --verify").status, 0);
  const std::string reference = slurp(path("adaptive.ele"));
  Result r = run("triangulate g.node --kernel exact -o exact.ele --verify");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(path("exact.ele")), reference);
#ifdef SWEEPCIRCLE_HAVE_CGAL
  r = run("triangulate g.node --kernel cgal -o cgal.ele --verify");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(path("cgal.ele")), reference);
#endif
  r = run("triangulate g.node --kernel=float -o float.ele");  // runs; correctness not promised
  EXPECT_TRUE(r.status == 0 || r.status == 1) << r.err;
}

TEST_F(Cli, SvgOfALargeInputSaysWhatItOmitted) {
  ASSERT_EQ(run("generate --dist uniform -n 100001 -o big.bin").status, 0);
  const Result r = run("triangulate big.bin --format svg --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = slurp(path("big.svg"));
  EXPECT_NE(svg.find("edges and points omitted (more than 100000 points); hull shown"), std::string::npos);
  EXPECT_LT(svg.size(), 200000u);
}

// ---------------------------------------------------------------- verify rejects corruption

namespace {
struct Ele {
  std::vector<std::uint32_t> t;
  std::string text() const {
    std::string s = std::to_string(t.size() / 3) + " 3 0\n";
    for (std::size_t i = 0; i < t.size() / 3; ++i)
      s += std::to_string(i) + " " + std::to_string(t[3 * i]) + " " + std::to_string(t[3 * i + 1]) + " " +
           std::to_string(t[3 * i + 2]) + "\n";
    return s;
  }
};
}  // namespace

TEST_F(Cli, VerifyRejectsCorruptedTriangulations) {
  const std::vector<Point2> pts = uniform(60, 11);
  write_node("p.node", pts);
  ASSERT_EQ(run("triangulate p.node").status, 0);
  const Ele good{io::read_elements(path("p.ele"), 0).triangles};
  ASSERT_EQ(run("verify p.node p.ele").status, 0);

  const auto expect_invalid = [&](const Ele& e, const char* violation) {
    spit(path("bad.ele"), e.text());
    const Result r = run("verify p.node bad.ele");
    EXPECT_EQ(r.status, 3) << violation << "\n" << r.out;
    EXPECT_EQ(r.out.rfind("INVALID: ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find(violation), std::string::npos) << violation << "\n" << r.out;
  };

  Ele clockwise = good;
  std::swap(clockwise.t[1], clockwise.t[2]);
  expect_invalid(clockwise, "clockwise_triangle");

  Ele dropped = good;
  dropped.t.resize(dropped.t.size() - 3);
  expect_invalid(dropped, "boundary");  // the hole makes a boundary that is not the convex hull

  Ele out_of_range = good;
  out_of_range.t[4] = static_cast<std::uint32_t>(pts.size() + 5);
  expect_invalid(out_of_range, "bad_index");

  // Flip one interior edge whose quadrilateral is convex: still a triangulation, not Delaunay.
  Ele flipped = good;
  bool done = false;
  const std::size_t nt = good.t.size() / 3;
  for (std::size_t i = 0; i < nt && !done; ++i)
    for (std::size_t j = 0; j < nt && !done; ++j)
      for (int k = 0; k < 3 && !done; ++k)
        for (int m = 0; m < 3 && !done; ++m) {
          const std::uint32_t a = good.t[3 * i + k], b = good.t[3 * i + (k + 1) % 3], c = good.t[3 * i + (k + 2) % 3];
          if (good.t[3 * j + m] != b || good.t[3 * j + (m + 1) % 3] != a) continue;
          const std::uint32_t d = good.t[3 * j + (m + 2) % 3];
          using sweepcircle::Sign;
          if (sweepcircle::orient2d(pts[a], pts[d], pts[c]) != Sign::positive ||
              sweepcircle::orient2d(pts[d], pts[b], pts[c]) != Sign::positive)
            continue;
          flipped.t[3 * i] = a, flipped.t[3 * i + 1] = d, flipped.t[3 * i + 2] = c;
          flipped.t[3 * j] = d, flipped.t[3 * j + 1] = b, flipped.t[3 * j + 2] = c;
          done = true;
        }
  ASSERT_TRUE(done);
  expect_invalid(flipped, "not_delaunay");
}

// ------------------------------------------------------------------------ domains (.poly)

TEST_F(Cli, EveryPslgFamilyGeneratesParsesTriangulatesAndVerifies) {
  for (const auto& [family, name] : sweepcircle::point_sets::pslg_family_names()) {
    for (const std::size_t n : {40u, 3000u}) {
      for (const int first : {0, 1}) {
        SCOPED_TRACE(std::string(name) + " n=" + std::to_string(n) + " first=" + std::to_string(first));
        Result r = run(std::string("generate --dist ") + name + " -n " + std::to_string(n) +
                       " --seed 3 --first-index " + std::to_string(first) + " -o d.poly");
        ASSERT_EQ(r.status, 0) << r.err;
        // The library's generator, exactly (one source of truth), read back by the .poly reader.
        const sweepcircle::point_sets::Pslg g = sweepcircle::point_sets::generate_pslg(family, n, 3);
        const io::PolyFile f = io::read_poly(path("d.poly"));
        EXPECT_EQ(f.first_index, first);
        ASSERT_EQ(f.points.size(), g.points.size());
        EXPECT_TRUE(std::equal(f.points.begin(), f.points.end(), g.points.begin()));
        ASSERT_EQ(f.segments.size(), g.segments.size());
        for (std::size_t k = 0; k < g.segments.size(); ++k) {
          EXPECT_EQ(f.segments[k].a, g.segments[k].first);
          EXPECT_EQ(f.segments[k].b, g.segments[k].second);
        }
        EXPECT_TRUE(std::equal(f.holes.begin(), f.holes.end(), g.holes.begin(), g.holes.end()));
        ASSERT_EQ(f.regions.size(), g.regions.size());
        EXPECT_GE(g.points.size(), n);
        EXPECT_LE(g.points.size(), n + 64);
        EXPECT_FALSE(g.segments.empty());

        r = run("triangulate d.poly --verify");
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.out.find("verified (exact): a valid constrained Delaunay triangulation"), std::string::npos)
            << r.out;
        EXPECT_TRUE(r.err.empty()) << r.err;
        const io::ElementSet e = io::read_elements(path("d.ele"), first);
        EXPECT_GT(e.triangles.size(), 0u);
        EXPECT_EQ(files(), (std::set<std::string>{"d.poly", "d.ele"}));  // no vertex added
        ::unlink(path("d.ele").c_str());
      }
    }
  }
  // Same arguments, same file.
  ASSERT_EQ(run("generate --dist plate -n 500 --seed 9 -o a.poly").status, 0);
  ASSERT_EQ(run("generate --dist plate -n 500 --seed 9 -o b.poly").status, 0);
  EXPECT_EQ(slurp(path("a.poly")), slurp(path("b.poly")));
  ASSERT_EQ(run("generate --dist plate -n 500 --seed 10 -o b.poly").status, 0);
  EXPECT_NE(slurp(path("a.poly")), slurp(path("b.poly")));
}

namespace {

/// Per-face region attributes as each writer puts them (see io::MeshView::triangle_attribute).
std::vector<double> ele_attributes(const std::string& text, std::size_t& columns) {
  std::istringstream in(text);
  std::size_t count = 0, corners = 0;
  in >> count >> corners >> columns;
  std::vector<double> a;
  for (std::size_t k = 0; k < count && columns == 1; ++k) {
    std::size_t index = 0, v0 = 0, v1 = 0, v2 = 0;
    double value = 0;
    in >> index >> v0 >> v1 >> v2 >> value;
    a.push_back(value);
  }
  return a;
}

std::vector<double> vtk_attributes(const std::string& text) {
  std::vector<double> a;
  const std::size_t at = text.find("CELL_DATA ");
  if (at == std::string::npos) return a;
  std::istringstream in(text.substr(at));
  std::string word, name, type, lookup, table;
  std::size_t count = 0, components = 0;
  in >> word >> count >> word >> name >> type >> components >> lookup >> table;
  EXPECT_EQ(name, "region");
  EXPECT_EQ(type, "double");
  EXPECT_EQ(components, 1u);
  EXPECT_EQ(lookup + " " + table, "LOOKUP_TABLE default");
  for (std::size_t k = 0; k < count; ++k) {
    double v = 0;
    in >> v;
    a.push_back(v);
  }
  return a;
}

/// OBJ ("g region_<a>" before faces) and OFF ("# region <a>" before faces): each face's label.
std::vector<double> run_attributes(const std::string& text, const std::string& label, const std::string& face) {
  std::vector<double> a;
  std::istringstream in(text);
  std::string line;
  bool have = false;
  double current = 0;
  bool header_done = face == "f";  // OFF: faces are the lines starting "3 " after the vertices
  std::size_t vertices = 0, seen = 0;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.rfind(label, 0) == 0) {
      current = std::stod(line.substr(label.size()));
      have = true;
      continue;
    }
    if (face == "3") {  // OFF
      if (line_number == 2) {
        std::istringstream(line) >> vertices;
        continue;
      }
      if (line_number <= 2 || line[0] == '#') continue;
      if (seen++ < vertices) continue;
      header_done = true;
    }
    if (header_done && line.rfind(face + " ", 0) == 0) {
      EXPECT_TRUE(have) << "a face before any region label";
      a.push_back(current);
    }
  }
  return a;
}

}  // namespace

TEST_F(Cli, RegionAttributesInEveryMeshFormat) {
  // Two materials in a square: the left half region attribute 7, the right 2.5; a hole eaten.
  spit(path("m.poly"),
       "8 2 0 0\n1 0 0\n2 2 0\n3 2 1\n4 0 1\n5 1 0\n6 1 1\n7 0.2 0.4\n8 0.3 0.6\n"
       "7 0\n1 1 5\n2 5 2\n3 2 3\n4 3 6\n5 6 4\n6 4 1\n7 5 6\n0\n"
       "2\n1 0.5 0.5 7 0\n2 1.5 0.5 2.5 -1\n");
  Result r = run("triangulate m.poly --verify");
  ASSERT_EQ(r.status, 0) << r.err;
  std::size_t columns = 0;
  const std::vector<double> ele = ele_attributes(slurp(path("m.ele")), columns);
  EXPECT_EQ(columns, 1u);
  ASSERT_FALSE(ele.empty());
  EXPECT_EQ(std::set<double>(ele.begin(), ele.end()), (std::set<double>{7, 2.5}));
  // The library's result for the same domain, triangle by triangle.
  const io::PolyFile f = io::read_poly(path("m.poly"));
  const io::ElementSet es = io::read_elements(path("m.ele"), 1);
  ASSERT_EQ(es.triangles.size(), 3 * ele.size());
  for (std::size_t k = 0; k < ele.size(); ++k) {
    double cx = 0;
    for (int j = 0; j < 3; ++j) cx += f.points[es.triangles[3 * k + j]].x / 3;
    EXPECT_EQ(ele[k], cx < 1 ? 7 : 2.5) << "triangle " << k;
  }

  ASSERT_EQ(run("triangulate m.poly --format vtk").status, 0);
  EXPECT_EQ(vtk_attributes(slurp(path("m.vtk"))), ele);
  ASSERT_EQ(run("triangulate m.poly --format obj").status, 0);
  EXPECT_EQ(run_attributes(slurp(path("m.obj")), "g region_", "f"), ele);
  ASSERT_EQ(run("triangulate m.poly -o m.off --format off").status, 0);
  const std::string off = slurp(path("m.off"));
  EXPECT_EQ(run_attributes(off, "# region ", "3"), ele);
  EXPECT_EQ(off.rfind("OFF\n", 0), 0u);

  // Without regions: no attribute anywhere, as before.
  spit(path("s.poly"), "4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n0\n");
  ASSERT_EQ(run("triangulate s.poly").status, 0);
  EXPECT_TRUE(ele_attributes(slurp(path("s.ele")), columns).empty());
  EXPECT_EQ(columns, 0u);
  ASSERT_EQ(run("triangulate s.poly --format vtk").status, 0);
  EXPECT_EQ(slurp(path("s.vtk")).find("CELL_DATA"), std::string::npos);
  ASSERT_EQ(run("triangulate s.poly --format obj").status, 0);
  EXPECT_EQ(slurp(path("s.obj")).find("\ng "), std::string::npos);
  ASSERT_EQ(run("triangulate s.poly --format off").status, 0);
  EXPECT_EQ(slurp(path("s.off")).find("# region"), std::string::npos);

  // The generated nested contours: every ring its region, attributes 1..rings, in every format.
  ASSERT_EQ(run("generate --dist nested -n 400 -o n.poly").status, 0);
  ASSERT_EQ(run("triangulate n.poly --verify").status, 0);
  const std::vector<double> nested = ele_attributes(slurp(path("n.ele")), columns);
  const std::size_t rings = sweepcircle::point_sets::generate_pslg(sweepcircle::point_sets::PslgFamily::nested, 400).regions.size();
  std::set<double> expected;
  for (std::size_t c = 1; c <= rings; ++c) expected.insert(double(c));
  EXPECT_EQ(std::set<double>(nested.begin(), nested.end()), expected);
  ASSERT_EQ(run("triangulate n.poly --format vtk").status, 0);
  EXPECT_EQ(vtk_attributes(slurp(path("n.vtk"))), nested);
}

TEST_F(Cli, DomainErrorsNameWhatAndWhere) {
  // Segments numbered from 1, as the file numbers them.
  spit(path("x.poly"), "4 2 0 0\n1 0 0\n2 1 1\n3 1 0\n4 0 1\n2 0\n1 1 2\n2 3 4\n0\n");
  Result r = run("triangulate x.poly");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "sweepcircle: x.poly: segments 1 and 2: they cross (--split-crossings splits them)\n");
  EXPECT_EQ(files(), (std::set<std::string>{"x.poly"}));
  // Numbered from 0.
  spit(path("y.poly"), "5 2 0 0\n0 5 -3\n1 0 0\n2 1 1\n3 1 0\n4 0 1\n3 0\n0 0 1\n1 1 2\n2 3 4\n0\n");
  r = run("triangulate y.poly");
  EXPECT_EQ(r.err, "sweepcircle: y.poly: segments 1 and 2: they cross (--split-crossings splits them)\n");
  // A crossing that rounds onto an input point off both segments cannot be split: named with
  // both segments and the point, numbered as in the file.
  spit(path("z.poly"), "5 2 0 0\n1 0 0\n2 3 1\n3 0 1\n4 2 0\n5 1.2 0.4\n2 0\n1 1 2\n2 3 4\n0\n");
  r = run("triangulate z.poly -c --split-crossings");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "sweepcircle: z.poly: segments 1 and 2: their crossing point rounds to an input point off both "
                   "(point 5)\n");
  EXPECT_EQ(files(), (std::set<std::string>{"x.poly", "y.poly", "z.poly"}));
  // A parse error: file and line.
  spit(path("b.poly"), "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n1 0\n1 1 4\n0\n");
  r = run("triangulate b.poly");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "sweepcircle: b.poly:6: segment endpoint 4 is not a vertex (vertices 1 to 3)\n");
}

// ------------------------------------------------------------------------------- bad input

struct BadInput {
  const char* name;
  const char* file;     // written to the work directory as `input` ("" = none)
  const char* input;
  const char* args;
  int status;
  const char* message;  // the whole stderr line must start with "sweepcircle: " + this
};

class CliBadInput : public Cli, public ::testing::WithParamInterface<BadInput> {};

TEST_P(CliBadInput, OneLineOnStderrNonZeroExitNoOutputFile) {
  const BadInput& c = GetParam();
  std::set<std::string> before;
  if (*c.file) {
    spit(path(c.input), c.file);
    before.insert(c.input);
  }
  if (std::string(c.args).find("q.ele") != std::string::npos) {
    spit(path("q.node"), "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n");
    before.insert("q.node");
  }
  if (std::string(c.args).find("o.node") != std::string::npos) {
    spit(path("o.node"), "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n");  // numbered from 1
    before.insert("o.node");
  }
  const Result r = run(c.args);
  EXPECT_EQ(r.status, c.status) << r.err;
  EXPECT_EQ(lines_in(r.err), 1u) << r.err;
  EXPECT_EQ(r.err.rfind(std::string("sweepcircle: ") + c.message, 0), 0u) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(files(), before) << "an output or temporary file was left behind";
}

INSTANTIATE_TEST_SUITE_P(
    AllKinds, CliBadInput,
    ::testing::Values(
        BadInput{"missing_file", "", "", "triangulate nope.node", 1, "nope.node: cannot open: No such file or directory"},
        BadInput{"malformed_line", "3 2 0 0\n0 0 0\n1 1 zero\n2 0 1\n", "m.node", "triangulate m.node", 1,
                 "m.node:3: malformed y coordinate 'zero'"},
        BadInput{"truncated", "4 2 0 0\n0 0 0\n1 1 0\n2 0 1\n", "t.node", "triangulate t.node -o t.svg", 1,
                 "t.node:4: truncated: the header (line 1) announces 4 vertices, the file has 3"},
        BadInput{"truncated_line", "3 2 0 0\n0 0 0\n1 1 0\n2 0", "t.node", "triangulate t.node", 1,
                 "t.node:4: missing y coordinate"},
        BadInput{"count_mismatch", "2 2 0 0\n0 0 0\n1 1 0\n2 0 1\n", "c.node", "triangulate c.node", 1,
                 "c.node:4: more vertices than the 2 the header (line 1) announces"},
        BadInput{"nan", "3 2 0 0\n0 0 0\n1 nan 0\n2 0 1\n", "n.node", "triangulate n.node", 1,
                 "n.node:3: NaN x coordinate 'nan'"},
        BadInput{"inf", "0 0\n1 inf\n", "i.txt", "triangulate i.txt", 1, "i.txt:2: infinite y coordinate 'inf'"},
        BadInput{"comma_in_node", "2 2 0 0\n0 0,0\n1 1 1\n", "c.node", "triangulate c.node", 1,
                 "c.node:2: malformed x coordinate '0,0' (fields are separated by blanks, not commas, in this format)"},
        BadInput{"underflow", "0 0\n1 1e-330\n1 0\n", "u.txt", "triangulate u.txt", 1,
                 "u.txt:2: y coordinate '1e-330' underflows to zero (the smallest positive double is 4.9e-324)"},
        BadInput{"ele_zero_based_node_one_based", "1 3 0\n0 0 1 2\n", "z.ele", "verify o.node z.ele", 1,
                 "z.ele:2: vertex number 0 is below the points' first index 1 (is this .ele numbered from 0, the points from 1?)"},
        BadInput{"bin_truncated", "0123456789abcdef01234", "b.bin", "triangulate b.bin", 1,
                 "b.bin: truncated: 21 bytes"},
        BadInput{"unknown_option", "0 0\n1 0\n0 1\n", "u.txt", "triangulate u.txt --bogus", 2,
                 "unknown option '--bogus' (see 'sweepcircle triangulate --help')"},
        BadInput{"unknown_format", "0 0\n1 0\n0 1\n", "u.txt", "triangulate u.txt --format stl", 2,
                 "unknown output format 'stl'"},
        BadInput{"unknown_kernel", "0 0\n1 0\n0 1\n", "u.txt", "triangulate u.txt --kernel magic", 2,
                 "unknown kernel 'magic'"},
        BadInput{"missing_value", "0 0\n1 0\n0 1\n", "u.txt", "triangulate u.txt -o", 2, "option -o needs a value"},
        BadInput{"two_inputs", "0 0\n1 0\n0 1\n", "u.txt", "triangulate u.txt u.txt", 2, "unexpected argument 'u.txt'"},
        BadInput{"overwrite_input", "0 0\n1 0\n0 1\n", "u.txt", "triangulate u.txt -o u.txt", 2,
                 "the output 'u.txt' is the input file 'u.txt': it would be overwritten"},
        BadInput{"unwritable_output", "0 0\n1 0\n0 1\n", "u.txt", "triangulate u.txt -o no/such/dir/x.ele", 1,
                 "no/such/dir/x.ele: cannot write: No such file or directory"},
        BadInput{"unknown_command", "", "", "triangulat x", 2, "unknown command 'triangulat'"},
        BadInput{"unknown_distribution", "", "", "generate --dist spiral -n 10 -o s.node", 2,
                 "unknown distribution 'spiral' (known: uniform, gaussian"},
        BadInput{"bad_count", "", "", "generate --dist uniform -n ten -o s.node", 2, "option -n: 'ten' is not an integer"},
        BadInput{"tilt_without_grid", "", "", "generate --dist uniform -n 10 --tilt 5 -o s.node", 2,
                 "--tilt applies to --dist grid only"},
        BadInput{"ele_malformed", "1 3 0\n0 0 1 x\n", "q.ele", "verify q.node q.ele", 1, "q.ele:2: malformed vertex number 'x'"},
        BadInput{"ele_below_first", "1 3 0\n1 1 2 -1\n", "q.ele", "verify q.node q.ele", 1,
                 "q.ele:2: vertex number -1 is below the points' first index 0"},
        BadInput{"verify_missing_file", "", "", "verify none.node none.ele", 1, "none.node: cannot open"},
        BadInput{"verify_one_file", "", "", "verify p.node", 2, "expected POINTS and TRIANGLES"},
        BadInput{"poly_crossing", "4 2 0 0\n1 0 0\n2 1 1\n3 1 0\n4 0 1\n2 0\n1 1 2\n2 3 4\n0\n", "x.poly",
                 "triangulate x.poly", 1, "x.poly: segments 1 and 2: they cross"},
        BadInput{"poly_bad_endpoint", "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n1 0\n0 0 3\n0\n", "e.poly",
                 "triangulate e.poly", 1, "e.poly:6: segment endpoint 3 is not a vertex (vertices 0 to 2)"},
        BadInput{"poly_truncated", "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n2 0\n0 0 1\n", "t.poly", "triangulate t.poly", 1,
                 "t.poly:6: unexpected end of file: expected a segment"},
        BadInput{"poly_missing_node", "0 2 0 0\n0 0\n0\n", "v.poly", "triangulate v.poly", 1,
                 "v.node: cannot open"},
        BadInput{"pslg_wrong_output", "", "", "generate --dist uniform -n 10 -o u.poly", 2,
                 "'uniform' is a point distribution (written as .node, text or bin); the domains written as .poly "
                 "are square_holes, plate, nested, random_map"},
        BadInput{"pslg_tilt", "", "", "generate --dist plate -n 10 --tilt 5 -o p.poly", 2,
                 "--tilt applies to --dist grid only"}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return info.param.name; });

TEST_F(Cli, TextOnStandardInputSaysHowToReadIt) {
  spit(root_ + "/text.txt", "0 0\n1 0\n0 1\n");
  Result r = run("triangulate -", root_ + "/text.txt");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "sweepcircle: stdin:1: dimension is 0, only 2 is supported (standard input is read as "
                   "Triangle's .node; for 'x y' lines use --input-format text)\n");
  r = run("triangulate - --input-format text", root_ + "/text.txt");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "1 3 0\n0 0 1 2\n");
  spit(root_ + "/bad.node", "3 2 0 0\n0 0 0\n1 1 0\n2 0 x\n");  // a real .node error, further in: no hint
  r = run("triangulate -", root_ + "/bad.node");
  EXPECT_EQ(r.err, "sweepcircle: stdin:4: malformed y coordinate 'x'\n");
}

TEST_F(Cli, NoTrianglesSucceedsWithANoteSayingWhy) {
  struct Case {
    const char* text;
    const char* note;
  };
  for (const Case& c : {Case{"", "has no points"}, Case{"1 1\n", "has only 1 distinct point"},
                        Case{"1 1\n1 1\n2 2\n", "has only 2 distinct points"},
                        Case{"0 0\n1 1\n2 2\n3 3\n", ": all 4 distinct points are collinear"}}) {
    spit(path("p.txt"), c.text);
    Result r = run("triangulate p.txt");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, std::string("sweepcircle: note: p.txt") + (c.note[0] == ':' ? "" : " ") + c.note +
                         ": no triangles\n");
    EXPECT_EQ(slurp(path("p.ele")), "0 3 0\n");
    r = run("triangulate p.txt --quiet");
    EXPECT_EQ(r.status, 0);
    EXPECT_TRUE(r.err.empty()) << r.err;
  }
}

TEST_F(Cli, VerifyHintsAtAOneBasedEleAgainstAZeroBasedNode) {
  write_node("p.node", uniform(40, 2), 0);
  ASSERT_EQ(run("triangulate p.node").status, 0);
  const Ele shifted{[&] {
    std::vector<std::uint32_t> t = io::read_elements(path("p.ele"), 0).triangles;
    for (std::uint32_t& v : t) ++v;
    return t;
  }()};
  spit(path("one.ele"), shifted.text());
  Result r = run("verify p.node one.ele");
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.out.find("hint: one.ele never uses vertex 0 and uses vertex 40, one past the last point: its "
                       "vertex numbers look 1-based while p.node numbers its points from 0"),
            std::string::npos)
      << r.out;
  r = run("verify p.node p.ele");  // the right numbering: no hint
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.find("hint"), std::string::npos);
  Ele broken{io::read_elements(path("p.ele"), 0).triangles};  // a real error: no hint either
  std::swap(broken.t[1], broken.t[2]);
  spit(path("bad.ele"), broken.text());
  r = run("verify p.node bad.ele");
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(r.out.find("hint"), std::string::npos) << r.out;
}

TEST_F(Cli, SvgNearTheLargestDoubleHasNoInfinity) {
  const double big = std::numeric_limits<double>::max();
  write_node("big.node", {{-big, -big}, {big, -big}, {0, big}, {big / 2, 0}});
  const Result r = run("triangulate big.node --format svg --verify");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = slurp(path("big.svg"));
  EXPECT_EQ(svg.find("inf"), std::string::npos) << svg;
  EXPECT_NE(svg.find("width=\"1024\""), std::string::npos) << svg.substr(0, 300);
}

TEST_F(Cli, AFailedRunLeavesAnExistingOutputUntouched) {
  spit(path("p.txt"), "0 0\n1 0\n0 1\n");
  ASSERT_EQ(run("triangulate p.txt").status, 0);
  const std::string before = slurp(path("p.ele"));
  spit(path("p.txt"), "0 0\n1 0\n0 one\n");
  EXPECT_EQ(run("triangulate p.txt").status, 1);
  EXPECT_EQ(slurp(path("p.ele")), before);
  EXPECT_EQ(files(), (std::set<std::string>{"p.txt", "p.ele"}));
}

TEST_F(Cli, InterruptedWriteLeavesNoTemporary) {
  // Ctrl-C while writing: either the run finished first (then the file is complete) or nothing
  // at all is left -- never a half-written temporary.
  const std::string cmd = "cd '" + dir_ + "' && { '" SWEEPCIRCLE_CLI
                          "' generate --dist uniform -n 3000000 -o big.node & pid=$!; sleep 0.1; "
                          "kill -INT $pid 2>/dev/null; wait $pid; } >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  (void)rc;
  const std::set<std::string> left = files();
  std::string names;
  for (const std::string& n : left) names += n + " ";
  EXPECT_TRUE(left.empty() || left == std::set<std::string>{"big.node"}) << names;
  if (left.count("big.node")) {
    EXPECT_EQ(io::read_points(path("big.node"), io::PointFormat::node).points.size(), 3000000u);
  }
}

// --------------------------------------------------------------- output can destroy nothing

namespace {
/// Who runs the program: the test's own user (root in CI containers) or an unprivileged one.
enum class User { self, nobody };

std::string user_name(const ::testing::TestParamInfo<User>& info) {
  return info.param == User::self ? (::geteuid() == 0 ? "root" : "self") : "nobody";
}

mode_t mode_of(const std::string& path, bool follow = true) {
  struct stat st {};
  const int rc = follow ? ::stat(path.c_str(), &st) : ::lstat(path.c_str(), &st);
  return rc == 0 ? st.st_mode : 0;
}
}  // namespace

/// Each destination kind, run as root and as nobody (setpriv): the files around it must survive.
class CliOutput : public Cli, public ::testing::WithParamInterface<User> {
 protected:
  void SetUp() override {
    Cli::SetUp();
    if (GetParam() == User::nobody) {
      ASSERT_EQ(::geteuid(), 0u) << "only root can run the program as nobody";
      ASSERT_EQ(::chmod(root_.c_str(), 0755), 0);
      ASSERT_EQ(::chmod(dir_.c_str(), 0777), 0);
    }
    write_node("p.node", uniform(100, 4));
    ASSERT_EQ(::chmod(path("p.node").c_str(), 0644), 0);
    const Result r = run("triangulate p.node -o reference.ele");
    ASSERT_EQ(r.status, 0) << r.err;
    reference_ = slurp(path("reference.ele"));
    ASSERT_GT(reference_.size(), 100u);
    input_ = slurp(path("p.node"));
  }

  /// The program as GetParam()'s user, for a shell command line.
  std::string program() const {
    const std::string cli = "'" SWEEPCIRCLE_CLI "'";
    return GetParam() == User::nobody ? "setpriv --reuid=nobody --regid=nogroup --clear-groups -- " + cli : cli;
  }
  Result as_user(const std::string& args) const { return sh(program() + " " + args); }
  /// A whole shell command line (run by the test's user) in the work directory.
  Result sh(const std::string& line) const {
    const std::string cmd = "cd '" + dir_ + "' && { " + line + " ; } >'" + root_ + "/stdout' 2>'" + root_ +
                            "/stderr' </dev/null";
    const int rc = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc);
    r.out = slurp(root_ + "/stdout");
    r.err = slurp(root_ + "/stderr");
    return r;
  }
  /// Whether the program runs without root's privileges (as nobody, or the test is not root).
  bool nobody() const { return GetParam() == User::nobody || ::geteuid() != 0; }

  std::string reference_, input_;
};

TEST_P(CliOutput, DevNullIsWrittenThroughAndStaysADevice) {
  const Result r = as_user("triangulate p.node -o /dev/null");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_TRUE(S_ISCHR(mode_of("/dev/null")));
}

TEST_P(CliOutput, DevFullFailsWithNoSpaceAndStaysADevice) {
  const Result r = as_user("triangulate p.node -o /dev/full");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "sweepcircle: /dev/full: write failed: No space left on device\n");
  EXPECT_TRUE(S_ISCHR(mode_of("/dev/full")));
  EXPECT_EQ(files(), (std::set<std::string>{"p.node", "reference.ele"}));
}

TEST_P(CliOutput, DevStdoutIntoAFileAndIntoAPipe) {
  Result r = as_user("triangulate p.node -o /dev/stdout");  // stdout is a regular file here
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, reference_);
  r = sh("{ " + program() + " triangulate p.node -o /dev/stdout; echo $? >rc; } | cat >piped.ele");
  EXPECT_EQ(slurp(path("rc")), "0\n");
  EXPECT_EQ(slurp(path("piped.ele")), reference_);
  r = as_user("triangulate p.node -o - --stats");  // the report goes to stderr and says stdout
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, reference_);
  EXPECT_NE(r.err.find("triangles written to stdout"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("stdin"), std::string::npos) << r.err;
  r = as_user("triangulate p.node -o /dev/stdout --stats");
  EXPECT_EQ(r.out, reference_) << "the report stays out of the data";
  EXPECT_NE(r.err.find("triangles written to /dev/stdout"), std::string::npos) << r.err;
}

TEST_P(CliOutput, AFifoIsWrittenThroughAndStaysAFifo) {
  ASSERT_EQ(::mkfifo(path("f.ele").c_str(), 0666), 0);
  ASSERT_EQ(::chmod(path("f.ele").c_str(), 0666), 0);
  const Result r = sh("cat f.ele >from-fifo.ele & " + program() + " triangulate p.node -o f.ele; echo $? >rc; wait");
  EXPECT_EQ(slurp(path("rc")), "0\n") << r.err;
  EXPECT_EQ(slurp(path("from-fifo.ele")), reference_);
  EXPECT_TRUE(S_ISFIFO(mode_of(path("f.ele"), false)));
}

TEST_P(CliOutput, ASymlinkIsFollowedToItsTarget) {
  ASSERT_EQ(::mkdir(path("sub").c_str(), 0777), 0);
  ASSERT_EQ(::chmod(path("sub").c_str(), 0777), 0);
  spit(path("sub/real.ele"), "old\n");
  ASSERT_EQ(::chmod(path("sub/real.ele").c_str(), 0666), 0);
  ASSERT_EQ(::symlink("sub/real.ele", path("link.ele").c_str()), 0);
  ASSERT_EQ(::symlink("link.ele", path("chain.ele").c_str()), 0);     // a link to a link
  ASSERT_EQ(::symlink("new.ele", path("sub/dangling.ele").c_str()), 0);  // relative to sub/
  Result r = as_user("triangulate p.node -o link.ele");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(S_ISLNK(mode_of(path("link.ele"), false)));
  EXPECT_EQ(slurp(path("sub/real.ele")), reference_);
  EXPECT_EQ(mode_of(path("sub/real.ele")) & 0777, 0666u) << "the replaced file's permissions are kept";
  spit(path("sub/real.ele"), "old\n");
  r = as_user("triangulate p.node -o chain.ele");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(S_ISLNK(mode_of(path("chain.ele"), false)) && S_ISLNK(mode_of(path("link.ele"), false)));
  EXPECT_EQ(slurp(path("sub/real.ele")), reference_);
  r = as_user("triangulate p.node -o sub/dangling.ele");  // creates the link's target
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(S_ISLNK(mode_of(path("sub/dangling.ele"), false)));
  EXPECT_EQ(slurp(path("sub/new.ele")), reference_);
}

TEST_P(CliOutput, TheInputIsRecognisedByInodeAndRefused) {
  ASSERT_EQ(::symlink("p.node", path("alias.node").c_str()), 0);
  ASSERT_EQ(::link(path("p.node").c_str(), path("hard.node").c_str()), 0);
  for (const char* args : {"triangulate p.node -o ./p.node", "triangulate p.node -o alias.node",
                           "triangulate p.node -o hard.node", "triangulate alias.node -o p.node",
                           "triangulate p.node --format svg -o hard.node"}) {
    const Result r = as_user(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find("is the input file"), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(lines_in(r.err), 1u) << r.err;
    EXPECT_EQ(slurp(path("p.node")), input_) << args;
  }
  const Result r = sh(program() + " triangulate - -o p.node <p.node");  // stdin is the same file
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err, "sweepcircle: the output 'p.node' is the input file 'stdin': it would be overwritten "
                   "(see 'sweepcircle triangulate --help')\n");
  EXPECT_EQ(slurp(path("p.node")), input_);
  EXPECT_EQ(files(), (std::set<std::string>{"p.node", "reference.ele", "alias.node", "hard.node"}));
}

TEST_P(CliOutput, AnOrdinaryFileIsReplacedAtomicallyKeepingItsPermissions) {
  spit(path("out.ele"), "old\n");
  ASSERT_EQ(::chmod(path("out.ele").c_str(), 0640), 0);
  if (GetParam() == User::nobody) {
    ASSERT_EQ(::chown(path("out.ele").c_str(), 65534, 65534), 0);
  }
  const Result r = as_user("triangulate p.node -o out.ele");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(path("out.ele")), reference_);
  EXPECT_TRUE(S_ISREG(mode_of(path("out.ele"))));
  EXPECT_EQ(mode_of(path("out.ele")) & 0777, 0640u);
  EXPECT_EQ(files(), (std::set<std::string>{"p.node", "reference.ele", "out.ele"}));
}

TEST_P(CliOutput, AnUnwritableDestinationFailsBeforeTheWorkAndLeavesNothing) {
  ASSERT_EQ(::mkdir(path("ro").c_str(), 0555), 0);
  ASSERT_EQ(::chmod(path("ro").c_str(), 0555), 0);
  Result r = as_user("triangulate p.node -o ro/x.ele");
  if (nobody()) {  // root may write anywhere; nobody may not
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "sweepcircle: ro/x.ele: cannot write: Permission denied\n");
    EXPECT_EQ(mode_of(path("ro/x.ele")), 0u);
  } else {
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(slurp(path("ro/x.ele")), reference_);
  }
  spit(path("ro/old.ele"), "old\n");  // writable itself, but its directory is not
  ASSERT_EQ(::chmod(path("ro/old.ele").c_str(), 0666), 0);
  r = as_user("triangulate p.node -o ro/old.ele");
  if (nobody()) {
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "sweepcircle: ro/old.ele: cannot write: Permission denied (it is replaced through a new "
                     "file in its directory)\n");
    EXPECT_EQ(slurp(path("ro/old.ele")), "old\n");
  } else {
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(slurp(path("ro/old.ele")), reference_);
  }
  // A file of /proc: written through (never replaced), and the kernel refuses it.
  const std::string before = slurp("/proc/version");
  r = as_user("triangulate p.node -o /proc/version");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, nobody() ? "sweepcircle: /proc/version: cannot write: Permission denied\n"
                            : "sweepcircle: /proc/version: write failed: Input/output error\n");
  EXPECT_EQ(slurp("/proc/version"), before);
  r = as_user("triangulate p.node -o sub-missing/x.ele");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "sweepcircle: sub-missing/x.ele: cannot write: No such file or directory\n");
  EXPECT_EQ(files(), (std::set<std::string>{"p.node", "reference.ele", "ro"}));
}

INSTANTIATE_TEST_SUITE_P(Users, CliOutput,
                         ::testing::ValuesIn(::geteuid() == 0 ? std::vector<User>{User::self, User::nobody}
                                                              : std::vector<User>{User::self}),
                         user_name);

// ---------------------------------------------------------------------------- triangle

namespace {

using sweepcircle::ConstrainedTriangulation;
using sweepcircle::Segment;

/// Whether w is within a few ulps (of the segment's largest coordinate) of the segment a-b
/// (the documented deviation of a rounded split point).
bool near_segment(const Point2& a, const Point2& b, const Point2& w) {
  using L = long double;
  const L big = std::max({std::abs(L(a.x)), std::abs(L(a.y)), std::abs(L(b.x)), std::abs(L(b.y))});
  const L slack = 4 * std::numeric_limits<double>::epsilon() * big;
  const L dx = L(b.x) - a.x, dy = L(b.y) - a.y;
  const L distance = std::abs(dx * (L(w.y) - a.y) - dy * (L(w.x) - a.x)) / std::sqrt(dx * dx + dy * dy);
  return distance <= slack && std::min<L>(a.x, b.x) - slack <= w.x && w.x <= std::max<L>(a.x, b.x) + slack &&
         std::min<L>(a.y, b.y) - slack <= w.y && w.y <= std::max<L>(a.y, b.y) + slack;
}

/// The content lines of a Triangle file (comments dropped), as numbers.
std::vector<std::vector<double>> rows_of(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream l(line);
    std::vector<double> row;
    double v = 0;
    while (l >> v) row.push_back(v);
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

/// A `sweepcircle triangle` result read back with the project's readers and rebuilt as a
/// ConstrainedTriangulation (half-edges from the shared edges, segment marks from the geometry
/// of the output .poly's subsegments), to verify it exactly.
struct TriangleOutput {
  io::PolyFile node;                 ///< OUT.node: every vertex, attributes, markers
  ConstrainedTriangulation mesh;     ///< rebuilt
  std::vector<double> attribute;     ///< the .ele's attribute column (if any)
  std::size_t attribute_columns = 0;
  std::set<std::uint64_t> subsegments;  ///< OUT.poly's (unordered keys), when read
  std::vector<long long> subsegment_marker_of_halfedge;
};

std::uint64_t key(std::uint32_t a, std::uint32_t b) { return std::uint64_t(std::min(a, b)) << 32 | std::max(a, b); }

/// Reads OUT.node, OUT.ele and (if `poly`) OUT.poly; `input` is the input domain (its points
/// first in OUT.node), `first` the expected numbering.
TriangleOutput read_triangle_output(const std::string& out, const io::PolyFile& input, int first, bool poly) {
  TriangleOutput o;
  o.node = io::read_node_vertices(out + ".node");
  EXPECT_EQ(o.node.first_index, first);
  const io::ElementSet e = io::read_elements(out + ".ele", first);
  EXPECT_EQ(e.first_index, first);
  o.attribute = ele_attributes(slurp(out + ".ele"), o.attribute_columns);
  ConstrainedTriangulation& r = o.mesh;
  r.vertices = o.node.points;
  r.triangles = e.triangles;
  const std::size_t E = r.triangles.size();
  r.halfedges.assign(E, ConstrainedTriangulation::none);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> directed;
  for (std::uint32_t h = 0; h < E; ++h)
    directed.emplace_back(std::uint64_t(r.triangles[h]) << 32 | r.triangles[ConstrainedTriangulation::next(h)], h);
  std::sort(directed.begin(), directed.end());
  for (std::uint32_t h = 0; h < E; ++h) {
    const std::uint64_t twin = std::uint64_t(r.triangles[ConstrainedTriangulation::next(h)]) << 32 | r.triangles[h];
    const auto it = std::lower_bound(directed.begin(), directed.end(), std::make_pair(twin, std::uint32_t(0)));
    if (it != directed.end() && it->first == twin) r.halfedges[h] = it->second;
  }
  const std::size_t n = input.points.size();
  EXPECT_GE(r.vertices.size(), n);
  for (std::uint32_t i = 0; i < n && i < r.vertices.size(); ++i) r.vertex_of.push_back(i);
  r.region.assign(E / 3, ConstrainedTriangulation::none);
  r.segment_of.assign(E, ConstrainedTriangulation::none);
  if (poly) {
    const io::PolyFile p = io::read_poly(out + ".poly");
    EXPECT_TRUE(p.vertices_in_node);  // as Triangle: the vertices are in the .node
    EXPECT_EQ(p.points.size(), r.vertices.size());
    EXPECT_EQ(p.holes, input.holes);
    EXPECT_EQ(p.regions.size(), input.regions.size());
    EXPECT_TRUE(p.segment_markers);
    for (const io::PolySegment& s : p.segments) o.subsegments.insert(key(s.a, s.b));
    EXPECT_EQ(o.subsegments.size(), p.segments.size()) << "a subsegment listed twice";
    const auto on = [&](const io::PolySegment& g, std::uint32_t v) {
      const Point2 &a = input.points[g.a], &b = input.points[g.b], &w = r.vertices[v];
      if (v < n) return sweepcircle::AdaptiveKernel::orient2d(a, b, w) == sweepcircle::Sign::zero && near_segment(a, b, w);
      return near_segment(a, b, w);
    };
    for (std::uint32_t h = 0; h < E; ++h) {
      const std::uint32_t a = r.triangles[h], b = r.triangles[ConstrainedTriangulation::next(h)];
      if (!o.subsegments.count(key(a, b))) continue;
      for (std::uint32_t g = 0; g < input.segments.size(); ++g)
        if (on(input.segments[g], a) && on(input.segments[g], b)) {
          r.segment_of[h] = g;
          break;
        }
    }
  }
  return o;
}

/// The triangle's smallest angle (degrees) and area, in long double.
void shape(const ConstrainedTriangulation& r, std::size_t t, double& min_angle, double& area) {
  using L = long double;
  const Point2* v[3] = {&r.vertices[r.triangles[3 * t]], &r.vertices[r.triangles[3 * t + 1]],
                        &r.vertices[r.triangles[3 * t + 2]]};
  L best = 180;
  for (int k = 0; k < 3; ++k) {
    const Point2 &a = *v[k], &b = *v[(k + 1) % 3], &c = *v[(k + 2) % 3];
    const L ux = L(b.x) - a.x, uy = L(b.y) - a.y, wx = L(c.x) - a.x, wy = L(c.y) - a.y;
    best = std::min(best, std::atan2(std::abs(ux * wy - uy * wx), ux * wx + uy * wy) * 180 / 3.14159265358979323846L);
  }
  min_angle = static_cast<double>(best);
  area = static_cast<double>(std::abs((L(v[1]->x) - v[0]->x) * (L(v[2]->y) - v[0]->y) -
                                      (L(v[1]->y) - v[0]->y) * (L(v[2]->x) - v[0]->x)) / 2);
}

/// The number N of "Note: N triangles miss the bounds" (0 without the note).
std::size_t reported_in(const std::string& out) {
  const std::size_t at = out.find("Note: ");
  return at == std::string::npos ? 0 : std::stoul(out.substr(at + 6));
}

/// The triangles below the angle bound or above the area bound (a hair of slack for rounding).
std::size_t bad_triangles(const ConstrainedTriangulation& r, double min_angle, const std::vector<double>& max_area) {
  std::size_t bad = 0;
  for (std::size_t t = 0; t < r.triangle_count(); ++t) {
    double angle = 0, area = 0;
    shape(r, t, angle, area);
    const double bound = max_area.size() == 1 ? max_area[0] : max_area[t];
    bad += angle < min_angle - 1e-9 || (bound > 0 && area > bound * (1 + 1e-12));
  }
  return bad;
}

/// The .poly domain of `input` as the triangle command builds it.
sweepcircle::ConstrainedOptions domain_of(const io::PolyFile& f, bool keep_hull) {
  sweepcircle::ConstrainedOptions d;
  d.domain = keep_hull ? sweepcircle::DomainRule::convex_hull : sweepcircle::DomainRule::remove_exterior;
  d.holes = f.holes;
  for (const io::PolyRegion& g : f.regions) d.regions.push_back({g.point, g.attribute, g.max_area});
  return d;
}

std::string verified(const TriangleOutput& o, const io::PolyFile& input, const sweepcircle::ConstrainedOptions& d) {
  std::vector<Segment> s;
  for (const io::PolySegment& g : input.segments) s.push_back({g.a, g.b});
  const sweepcircle::ConstrainedVerifyReport v = sweepcircle::verify_constrained(o.mesh, s.data(), s.size(), d);
  return v.ok() ? "" : v.summary();
}

/// Two materials (attributes 7, left, area bound 0.01; 2.5, right, 0.05) in [0,4]x[0,2], a hole
/// in the right one; 1-based, markers, segment markers, a vertex attribute 10 + 5x + 25y (linear:
/// every interpolation of it gives it back).
const char* const two_materials_poly =
    "# two materials\n"
    "10 2 1 1\n"
    "1 0 0 10 5\n2 2 0 20 0\n3 4 0 30 0\n4 4 2 80 0\n5 2 2 70 0\n6 0 2 60 0\n"
    "7 2.5 0.5 35 0\n8 3.5 0.5 40 0\n9 3.5 1.5 65 0\n10 2.5 1.5 60 0\n"
    "11 1\n"
    "1 1 2 7\n2 2 3 0\n3 3 4 0\n4 4 5 0\n5 5 6 0\n6 6 1 9\n7 2 5 0\n"
    "8 7 8 3\n9 8 9 3\n10 9 10 3\n11 10 7 3\n"
    "1\n1 3 1\n"
    "2\n1 1 1 7 0.01\n2 3 0.25 2.5 0.05\n";

}  // namespace

TEST_F(Cli, TriangleScriptOnAGeneratedPlate) {
  ASSERT_EQ(run("generate --dist plate -n 300 --seed 3 -o plate.poly").status, 0);
  const io::PolyFile input = io::read_poly(path("plate.poly"));
  // Triangle's most common line: a quality mesh of a .poly with an area bound.
  Result r = run("triangle -pq30a0.001 plate.poly");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("Opening plate.poly."), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Writing plate.1.ele."), std::string::npos) << r.out;
  EXPECT_EQ(files(), (std::set<std::string>{"plate.poly", "plate.1.node", "plate.1.ele", "plate.1.poly"}));
  {
    const TriangleOutput o = read_triangle_output(path("plate.1"), input, input.first_index, true);
    EXPECT_EQ(verified(o, input, domain_of(input, false)), "");
    EXPECT_GT(o.mesh.vertices.size(), input.points.size() + 100);  // it did refine
    EXPECT_EQ(o.attribute_columns, 0u);  // no -A: no attribute column
    EXPECT_LE(bad_triangles(o.mesh, 30, {0.001}), reported_in(r.out)) << r.out;
    // Input vertices first, unchanged.
    for (std::size_t i = 0; i < input.points.size(); ++i) ASSERT_EQ(o.node.points[i], input.points[i]) << i;
    // Every boundary edge is a subsegment of the .poly.
    for (std::size_t h = 0; h < o.mesh.halfedges.size(); ++h) {
      if (o.mesh.halfedges[h] != ConstrainedTriangulation::none) continue;
      EXPECT_TRUE(o.subsegments.count(
          key(o.mesh.triangles[h], o.mesh.triangles[ConstrainedTriangulation::next(static_cast<std::uint32_t>(h))])));
    }
  }
  // Separate switches, default angle, edges and neighbours; the same files are replaced.
  r = run("triangle -p -q -e -n -Q plate.poly");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");  // -Q: quiet
  EXPECT_EQ(files(), (std::set<std::string>{"plate.poly", "plate.1.node", "plate.1.ele", "plate.1.poly",
                                            "plate.1.edge", "plate.1.neigh"}));
  const TriangleOutput o = read_triangle_output(path("plate.1"), input, input.first_index, true);
  EXPECT_EQ(verified(o, input, domain_of(input, false)), "");
  EXPECT_EQ(bad_triangles(o.mesh, 20, {0}), 0u);  // right angles only: nothing to report
  {  // .edge: every edge once, marker 1 on the boundary (the plate has no segment markers), else 0
    const auto rows = rows_of(slurp(path("plate.1.edge")));
    ASSERT_FALSE(rows.empty());
    std::set<std::uint64_t> edges;
    for (std::size_t h = 0; h < o.mesh.halfedges.size(); ++h)
      edges.insert(key(o.mesh.triangles[h], o.mesh.triangles[ConstrainedTriangulation::next(static_cast<std::uint32_t>(h))]));
    ASSERT_EQ(rows[0].size(), 2u);
    EXPECT_EQ(rows[0][0], double(edges.size()));
    EXPECT_EQ(rows[0][1], 1.0);
    ASSERT_EQ(rows.size(), edges.size() + 1);
    std::set<std::uint64_t> seen;
    std::size_t boundary = 0;
    for (std::size_t k = 1; k < rows.size(); ++k) {
      ASSERT_EQ(rows[k].size(), 4u);
      EXPECT_EQ(rows[k][0], double(k - 1 + static_cast<std::size_t>(input.first_index)));
      const auto a = static_cast<std::uint32_t>(rows[k][1]) - static_cast<std::uint32_t>(input.first_index);
      const auto b = static_cast<std::uint32_t>(rows[k][2]) - static_cast<std::uint32_t>(input.first_index);
      EXPECT_TRUE(edges.count(key(a, b)));
      EXPECT_TRUE(seen.insert(key(a, b)).second);
      // On the boundary: exactly one half-edge of the two exists.
      std::size_t sides = 0;
      for (std::uint32_t h = 0; h < o.mesh.halfedges.size(); ++h)
        sides += key(o.mesh.triangles[h], o.mesh.triangles[ConstrainedTriangulation::next(h)]) == key(a, b);
      EXPECT_EQ(rows[k][3], sides == 1 ? 1.0 : 0.0);
      boundary += sides == 1;
    }
    EXPECT_GT(boundary, 4u);
  }
  {  // .neigh: neighbour j across the edge opposite corner j, -1 on the boundary
    const auto rows = rows_of(slurp(path("plate.1.neigh")));
    ASSERT_EQ(rows.size(), o.mesh.triangle_count() + 1);
    EXPECT_EQ(rows[0], (std::vector<double>{double(o.mesh.triangle_count()), 3}));
    for (std::size_t t = 0; t < o.mesh.triangle_count(); ++t)
      for (std::size_t j = 0; j < 3; ++j) {
        const std::uint32_t twin = o.mesh.halfedges[3 * t + (j + 1) % 3];
        const double expected = twin == ConstrainedTriangulation::none ? -1.0 : double(twin / 3 + static_cast<std::uint32_t>(input.first_index));
        ASSERT_EQ(rows[t + 1][j + 1], expected) << "triangle " << t << " neighbour " << j;
      }
  }
  // The next iteration: plate.1.poly (its vertices in plate.1.node) -> plate.2.*, zero-based.
  const io::PolyFile again = io::read_poly(path("plate.1.poly"));
  r = run("triangle -pzq25 plate.1.poly");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(exists(path("plate.2.node")) && exists(path("plate.2.ele")) && exists(path("plate.2.poly")));
  EXPECT_FALSE(exists(path("plate.1.1.node")));
  const TriangleOutput o2 = read_triangle_output(path("plate.2"), again, 0, true);
  EXPECT_EQ(verified(o2, again, domain_of(again, false)), "");
  EXPECT_EQ(bad_triangles(o2.mesh, 25, {0}), reported_in(r.out));
  EXPECT_EQ(slurp(path("plate.2.node")).find(" 2 0 1\n1 "), std::string::npos);  // zero-based
  EXPECT_NE(slurp(path("plate.2.node")).find("\n0 "), std::string::npos);
  // A name without extension and -p reads the .poly; the .node name infers nothing.
  ASSERT_EQ(run("triangle -pQ plate").status, 0);
  EXPECT_EQ(verified(read_triangle_output(path("plate.1"), input, input.first_index, true), input, domain_of(input, false)), "");
}

TEST_F(Cli, TriangleRegionsAttributesAndMarkers) {
  spit(path("m.poly"), two_materials_poly);
  const io::PolyFile input = io::read_poly(path("m.poly"));
  ASSERT_EQ(input.first_index, 1);
  // -a alone: each region's own bound; -A: the attribute column.
  Result r = run("triangle -pq28aAenV m.poly");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* s : {"Statistics:", "Mesh triangles:", "Smallest angle:", "Largest area:", "Angle histogram:"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  TriangleOutput o = read_triangle_output(path("m.1"), input, 1, true);
  ASSERT_EQ(o.attribute_columns, 1u);
  ASSERT_EQ(o.attribute.size(), o.mesh.triangle_count());
  std::vector<double> bound(o.mesh.triangle_count());
  std::size_t left = 0, right = 0;
  for (std::size_t t = 0; t < o.mesh.triangle_count(); ++t) {
    double angle = 0, area = 0;
    shape(o.mesh, t, angle, area);
    const Point2 &a = o.mesh.vertices[o.mesh.triangles[3 * t]], &b = o.mesh.vertices[o.mesh.triangles[3 * t + 1]],
                 &c = o.mesh.vertices[o.mesh.triangles[3 * t + 2]];
    const double cx = (a.x + b.x + c.x) / 3;
    ASSERT_EQ(o.attribute[t], cx < 2 ? 7.0 : 2.5) << "triangle " << t;
    o.mesh.region[t] = cx < 2 ? 0 : 1;
    bound[t] = cx < 2 ? 0.01 : 0.05;
    (cx < 2 ? left : right)++;
    EXPECT_FALSE(cx > 2.5 && cx < 3.5 && (a.y + b.y + c.y) / 3 > 0.5 && (a.y + b.y + c.y) / 3 < 1.5) << "in the hole";
  }
  EXPECT_GE(left, 400u);   // area 4 / 0.01
  EXPECT_GE(right, 60u);   // area 3 / 0.05
  EXPECT_EQ(verified(o, input, domain_of(input, false)), "");
  EXPECT_EQ(bad_triangles(o.mesh, 28, bound), reported_in(r.out));

  // .node: every vertex; input vertices keep attributes and markers; markers as Triangle's.
  const std::size_t n = input.points.size(), N = o.node.points.size();
  ASSERT_EQ(o.node.attributes.size(), N);
  ASSERT_EQ(o.node.vertex_markers.size(), N);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(o.node.attributes[i], input.attributes[i]) << i;
  const std::vector<long long> input_expected{5, 7, 1, 1, 1, 9, 3, 3, 3, 3};
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(o.node.vertex_markers[i], input_expected[i]) << "vertex " << i + 1;
  std::size_t on_bottom_left = 0;
  for (std::size_t v = n; v < N; ++v) {
    const Point2& p = o.node.points[v];
    long long expected = 0;
    if (p.y == 0 && p.x < 2) expected = 7;
    else if (p.x == 0) expected = 9;
    else if (p.x >= 2.5 && p.x <= 3.5 && p.y >= 0.5 && p.y <= 1.5) expected = 3;  // on the hole's edges
    else if (p.y == 0 || p.y == 2 || p.x == 4) expected = 1;
    EXPECT_EQ(o.node.vertex_markers[v], expected) << "Steiner point " << v << " at " << p.x << " " << p.y;
    on_bottom_left += p.y == 0 && p.x < 2;
    // Interpolated linearly (along a segment, or in the input triangle containing it).
    EXPECT_NEAR(o.node.attributes[v][0], 10 + 5 * p.x + 25 * p.y, 1e-9) << "Steiner point " << v;
  }
  EXPECT_GT(on_bottom_left, 5u);
  // .edge markers: the segment's when non-zero, else 1 on the boundary, else 0 (the divider too).
  const auto rows = rows_of(slurp(path("m.1.edge")));
  ASSERT_GT(rows.size(), 1u);
  std::size_t divider = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const Point2 &a = o.node.points[static_cast<std::size_t>(rows[k][1]) - 1], &b = o.node.points[static_cast<std::size_t>(rows[k][2]) - 1];
    long long expected = 0;
    if (a.y == 0 && b.y == 0 && a.x <= 2 && b.x <= 2) expected = 7;
    else if (a.x == 0 && b.x == 0) expected = 9;
    else if ((a.y == 0 && b.y == 0) || (a.y == 2 && b.y == 2) || (a.x == 4 && b.x == 4)) expected = 1;
    else if (o.subsegments.count(key(static_cast<std::uint32_t>(rows[k][1]) - 1, static_cast<std::uint32_t>(rows[k][2]) - 1)))
      expected = a.x == 2 && b.x == 2 ? 0 : 3;
    divider += a.x == 2 && b.x == 2;
    EXPECT_EQ(static_cast<long long>(rows[k][3]), expected) << a.x << "," << a.y << " - " << b.x << "," << b.y;
  }
  EXPECT_GE(divider, 8u);  // the divider (length 2) split
  ASSERT_TRUE(exists(path("m.1.neigh")));

  // -c: the convex hull kept (here the same outline); -z: numbered from 0.
  r = run("triangle -pcz m.poly");
  ASSERT_EQ(r.status, 0) << r.err;
  o = read_triangle_output(path("m.1"), input, 0, true);
  EXPECT_EQ(verified(o, input, domain_of(input, true)), "");
  EXPECT_EQ(o.mesh.vertices.size(), n);  // no -q: no Steiner point
}

TEST_F(Cli, TriangleKeepsTheHullOrTheBoundaryOnRequest) {
  // An L-shaped domain: -c keeps the convex hull's notch, without -c it is eaten.
  spit(path("l.poly"),
       "6 2 0 0\n0 0 0\n1 2 0\n2 2 1\n3 1 1\n4 1 2\n5 0 2\n"
       "6 0\n0 0 1\n1 1 2\n2 2 3\n3 3 4\n4 4 5\n5 5 0\n0\n");
  const io::PolyFile input = io::read_poly(path("l.poly"));
  ASSERT_EQ(run("triangle -pQ l.poly").status, 0);
  TriangleOutput o = read_triangle_output(path("l.1"), input, 0, true);
  EXPECT_EQ(o.mesh.triangle_count(), 4u);
  EXPECT_EQ(verified(o, input, domain_of(input, false)), "");
  ASSERT_EQ(run("triangle -pcQ l.poly").status, 0);
  o = read_triangle_output(path("l.1"), input, 0, true);
  EXPECT_EQ(o.mesh.triangle_count(), 5u);  // plus the notch (1,1)-(2,2)... (2,1),(1,2)
  EXPECT_EQ(o.subsegments.size(), 7u);      // the six segments and the hull edge closing the notch
  // -Y: no Steiner point on the boundary; the interior still refined.
  Result r = run("triangle -pq30a0.01Y l.poly");
  ASSERT_EQ(r.status, 0) << r.err;
  o = read_triangle_output(path("l.1"), input, 0, true);
  EXPECT_EQ(verified(o, input, domain_of(input, false)), "");
  EXPECT_GT(o.mesh.vertices.size(), input.points.size() + 20);
  for (std::size_t h = 0; h < o.mesh.halfedges.size(); ++h) {
    if (o.mesh.halfedges[h] != ConstrainedTriangulation::none) continue;
    EXPECT_LT(o.mesh.triangles[h], input.points.size()) << "a Steiner point on the boundary";
  }
  EXPECT_EQ(bad_triangles(o.mesh, 30, {0.01}), reported_in(r.out)) << r.out;
  // Without -Y the boundary is split.
  r = run("triangle -pq30a0.01 l.poly");
  ASSERT_EQ(r.status, 0) << r.err;
  o = read_triangle_output(path("l.1"), input, 0, true);
  std::size_t split = 0;
  for (std::size_t h = 0; h < o.mesh.halfedges.size(); ++h)
    split += o.mesh.halfedges[h] == ConstrainedTriangulation::none && o.mesh.triangles[h] >= input.points.size();
  EXPECT_GT(split, 10u);
  EXPECT_EQ(bad_triangles(o.mesh, 30, {0.01}), reported_in(r.out)) << r.out;
}

TEST_F(Cli, TriangleOnANodeFile) {
  write_node("u.node", uniform(500), 1);
  const io::PolyFile input = io::read_node_vertices(path("u.node"));
  Result r = run("triangle -qa0.0005n u.node");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(files(), (std::set<std::string>{"u.node", "u.1.node", "u.1.ele", "u.1.neigh"}));  // no .poly without -p
  TriangleOutput o = read_triangle_output(path("u.1"), input, 1, false);
  EXPECT_GT(o.mesh.vertices.size(), input.points.size());
  for (std::size_t i = 0; i < input.points.size(); ++i) ASSERT_EQ(o.node.points[i], input.points[i]);
  EXPECT_EQ(bad_triangles(o.mesh, 20, {0.0005}), reported_in(r.out)) << r.out;
  // Markers: 1 on the convex hull, 0 inside.
  std::vector<bool> boundary(o.mesh.vertices.size(), false);
  for (std::size_t h = 0; h < o.mesh.halfedges.size(); ++h)
    if (o.mesh.halfedges[h] == ConstrainedTriangulation::none) boundary[o.mesh.triangles[h]] = true;
  std::size_t hull = 0;
  for (std::size_t v = 0; v < boundary.size(); ++v) {
    EXPECT_EQ(o.node.vertex_markers[v], boundary[v] ? 1 : 0) << v;
    hull += boundary[v];
  }
  EXPECT_GT(hull, 3u);
  // The refined convex hull: a triangulation of the hull; every triangle's area adds to it.
  double total = 0;
  for (std::size_t t = 0; t < o.mesh.triangle_count(); ++t) {
    double angle = 0, area = 0;
    shape(o.mesh, t, angle, area);
    total += area;
    for (int k = 0; k < 3; ++k) EXPECT_NE(o.mesh.halfedges[3 * t + k], std::uint32_t(3 * t + k));
  }
  EXPECT_GT(total, 0.9);
}

TEST_F(Cli, TriangleRefusesUnsupportedSwitches) {
  spit(path("m.poly"), two_materials_poly);
  for (const char* s : {"-r", "-D", "-i", "-F", "-l", "-s", "-C", "-o2", "-u", "-j", "-X", "-B", "-P",
                        "-N", "-E", "-I", "-O", "-L", "-T", "-v", "-g", "-pYY", "-pq30k", "-p-q"}) {
    SCOPED_TRACE(s);
    const Result r = run(std::string("triangle -pq ") + s + " m.poly");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("sweepcircle triangle --help"), std::string::npos) << r.err;
    const std::string letter = std::string(s).substr(std::string(s) == "-pYY" ? 2 : std::string(s) == "-pq30k" ? 5 : std::string(s) == "-p-q" ? 2 : 1, 1);
    EXPECT_NE(r.err.find(letter == "-" ? "'-'" : letter), std::string::npos) << r.err;
    EXPECT_EQ(files(), (std::set<std::string>{"m.poly"}));
  }
  // What to use instead, for the common ones.
  EXPECT_NE(run("triangle -pC m.poly").err.find("--verify"), std::string::npos);
  EXPECT_NE(run("triangle -pg m.poly").err.find("--format off"), std::string::npos);
  EXPECT_NE(run("triangle -pX m.poly").err.find("always exact"), std::string::npos);
  // Bad numbers and inputs.
  for (const char* s : {"triangle -pa0 m.poly", "triangle -pq61 m.poly", "triangle -pq1.2.3 m.poly",
                        "triangle -p", "triangle -p m.poly n.poly", "triangle m.1.ele"}) {
    SCOPED_TRACE(s);
    const Result r = run(s);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(files(), (std::set<std::string>{"m.poly"}));
  }
  Result r = run("triangle -p missing.poly");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("missing.poly"), std::string::npos) << r.err;
  // A segment problem: no file at all is written.
  spit(path("bad.poly"), "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n2 0\n0 0 1\n1 0 7\n0\n");
  r = run("triangle -pq bad.poly");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(files(), (std::set<std::string>{"m.poly", "bad.poly"}));
  // Help.
  r = run("triangle --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("-q[ANGLE]"), std::string::npos);
}

// ------------------------------------------- quality meshes: triangulate DOMAIN.poly, -S

namespace {

/// A `triangulate DOMAIN.poly` result read back: BASE.node when written (else the input's
/// points), BASE.ele, rebuilt as a ConstrainedTriangulation whose segment marks come from the
/// geometry (an edge with both ends on one input segment is a subsegment of it).
ConstrainedTriangulation read_poly_result(const std::string& base, const io::PolyFile& input) {
  ConstrainedTriangulation r;
  TriangleOutput o;
  if (exists(base + ".node")) {
    o = read_triangle_output(base, input, input.first_index, false);
    r = o.mesh;
  } else {
    r.vertices = input.points;
    r.triangles = io::read_elements(base + ".ele", input.first_index).triangles;
    const std::size_t E = r.triangles.size();
    r.halfedges.assign(E, ConstrainedTriangulation::none);
    for (std::uint32_t h = 0; h < E; ++h)
      for (std::uint32_t g = 0; g < E; ++g)
        if (r.triangles[h] == r.triangles[ConstrainedTriangulation::next(g)] &&
            r.triangles[g] == r.triangles[ConstrainedTriangulation::next(h)])
          r.halfedges[h] = g;
    for (std::uint32_t i = 0; i < input.points.size(); ++i) r.vertex_of.push_back(i);
    r.region.assign(E / 3, ConstrainedTriangulation::none);
    r.segment_of.assign(E, ConstrainedTriangulation::none);
  }
  const std::size_t n = input.points.size();
  const auto on = [&](const io::PolySegment& g, std::uint32_t v) {
    const Point2 &a = input.points[g.a], &b = input.points[g.b], &w = r.vertices[v];
    if (v < n) return sweepcircle::AdaptiveKernel::orient2d(a, b, w) == sweepcircle::Sign::zero && near_segment(a, b, w);
    return near_segment(a, b, w);
  };
  for (std::uint32_t h = 0; h < r.triangles.size(); ++h) {
    const std::uint32_t a = r.triangles[h], b = r.triangles[ConstrainedTriangulation::next(h)];
    for (std::uint32_t g = 0; g < input.segments.size(); ++g)
      if (on(input.segments[g], a) && on(input.segments[g], b)) {
        r.segment_of[h] = g;
        break;
      }
  }
  return r;
}

std::string verified(const ConstrainedTriangulation& m, const io::PolyFile& input, const sweepcircle::ConstrainedOptions& d) {
  std::vector<Segment> s;
  for (const io::PolySegment& g : input.segments) s.push_back({g.a, g.b});
  const sweepcircle::ConstrainedVerifyReport v = sweepcircle::verify_constrained(m, s.data(), s.size(), d);
  return v.ok() ? "" : v.summary();
}

/// The N of "N triangles miss the bounds" in triangulate's note (0 without it).
std::size_t noted_in(const std::string& err) {
  const std::size_t at = err.find(" triangles miss the bounds");
  if (at == std::string::npos) return 0;
  const std::size_t start = err.rfind(' ', at - 1);
  return std::stoul(err.substr(start + 1, at - start - 1));
}

/// The value of a --stats row "  NAME   VALUE" (NaN when absent).
double stats_row_value(const std::string& err, const std::string& name) {
  const std::size_t at = err.find("\n  " + name + "  ");
  if (at == std::string::npos) return std::nan("");
  return std::stod(err.substr(at + 3 + name.size()));
}

/// The d="..." of the SVG path drawn in `colour` ("" when there is none).
std::string svg_path(const std::string& svg, const std::string& colour) {
  const std::size_t at = svg.find("stroke=\"" + colour + "\"");
  if (at == std::string::npos) return "";
  const std::size_t d = svg.find(" d=\"", at) + 4;
  return svg.substr(d, svg.find('"', d) - d);
}

std::size_t moves_in(const std::string& path) { return static_cast<std::size_t>(std::count(path.begin(), path.end(), 'M')); }

std::size_t boundary_vertices_not_input(const ConstrainedTriangulation& m, std::size_t n) {
  std::size_t k = 0;
  for (std::size_t h = 0; h < m.halfedges.size(); ++h)
    k += m.halfedges[h] == ConstrainedTriangulation::none && m.triangles[h] >= n;
  return k;
}

}  // namespace

TEST_F(Cli, TriangulatePolyWithoutQualityOptionsIsUnchanged) {
  ASSERT_EQ(run("generate --dist plate -n 300 --seed 3 -o plate.poly").status, 0);
  const io::PolyFile input = io::read_poly(path("plate.poly"));
  const Result r = run("triangulate plate.poly --verify");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(files(), (std::set<std::string>{"plate.poly", "plate.ele"}));  // no vertex added: no .node
  EXPECT_EQ(r.out.find("quality"), std::string::npos) << r.out;
  const ConstrainedTriangulation m = read_poly_result(path("plate"), input);
  EXPECT_EQ(verified(m, input, domain_of(input, false)), "");
  // The library's triangulation, triangle for triangle.
  std::vector<Segment> s;
  for (const io::PolySegment& g : input.segments) s.push_back({g.a, g.b});
  const ConstrainedTriangulation lib = sweepcircle::triangulate_constrained(
      input.points.data(), input.points.size(), s.data(), s.size(), domain_of(input, false));
  EXPECT_EQ(m.triangles, lib.triangles);
  EXPECT_GT(bad_triangles(m, 30, {0}), 10u);  // not refined: the plate's thin triangles remain
}

TEST_F(Cli, TriangulatePolyMinAngleAndMaxArea) {
  ASSERT_EQ(run("generate --dist plate -n 300 --seed 3 -o plate.poly").status, 0);
  const io::PolyFile input = io::read_poly(path("plate.poly"));
  const std::size_t n = input.points.size();
  Result r = run("triangulate plate.poly --min-angle 30 --max-area 0.001 --verify");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("verified (exact): a valid constrained Delaunay triangulation"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("quality bounds met"), std::string::npos) << r.out;
  EXPECT_EQ(files(), (std::set<std::string>{"plate.poly", "plate.ele", "plate.node"}));  // Steiner points: .node of all
  ConstrainedTriangulation m = read_poly_result(path("plate"), input);
  EXPECT_GT(m.vertices.size(), n + 500);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(m.vertices[i], input.points[i]) << i;  // input vertices first
  EXPECT_EQ(verified(m, input, domain_of(input, false)), "");
  EXPECT_LE(bad_triangles(m, 30, {0.001}), noted_in(r.err)) << r.err;
  EXPECT_GT(boundary_vertices_not_input(m, n), 10u);  // the boundary was split
  // =value form, an angle alone; the same input gives the same files.
  const std::string ele = slurp(path("plate.ele"));
  r = run("triangulate plate.poly --min-angle=30 --max-area=0.001 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(path("plate.ele")), ele);
  r = run("triangulate plate.poly --min-angle 25 -o angle.ele");
  ASSERT_EQ(r.status, 0) << r.err;
  m = read_poly_result(path("angle"), input);
  EXPECT_EQ(verified(m, input, domain_of(input, false)), "");
  EXPECT_LE(bad_triangles(m, 25, {0}), noted_in(r.err));
  EXPECT_LT(m.vertices.size(), read_poly_result(path("plate"), input).vertices.size());  // no area bound: fewer
}

TEST_F(Cli, TriangulatePolyRegionAreasAndNoBoundarySteiner) {
  spit(path("m.poly"), two_materials_poly);
  const io::PolyFile input = io::read_poly(path("m.poly"));
  Result r = run("triangulate m.poly --region-areas --min-angle 28 -o m.ele");
  ASSERT_EQ(r.status, 0) << r.err;
  ConstrainedTriangulation m = read_poly_result(path("m"), input);
  EXPECT_EQ(verified(m, input, domain_of(input, false)), "");
  std::vector<double> bound(m.triangle_count());
  std::size_t left = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const double cx = (m.vertices[m.triangles[3 * t]].x + m.vertices[m.triangles[3 * t + 1]].x +
                       m.vertices[m.triangles[3 * t + 2]].x) / 3;
    bound[t] = cx < 2 ? 0.01 : 0.05;
    left += cx < 2;
  }
  EXPECT_GE(left, 400u);  // area 4 / 0.01
  EXPECT_LE(bad_triangles(m, 28, bound), noted_in(r.err)) << r.err;
  // The region attributes are still written (the .ele column).
  EXPECT_NE(slurp(path("m.ele")).find(" 3 1\n"), std::string::npos);

  // An L-shaped domain: --no-boundary-steiner keeps every boundary vertex an input vertex.
  spit(path("l.poly"),
       "6 2 0 0\n0 0 0\n1 2 0\n2 2 1\n3 1 1\n4 1 2\n5 0 2\n"
       "6 0\n0 0 1\n1 1 2\n2 2 3\n3 3 4\n4 4 5\n5 5 0\n0\n");
  const io::PolyFile l = io::read_poly(path("l.poly"));
  r = run("triangulate l.poly --min-angle 30 --max-area 0.01 --no-boundary-steiner --verify");
  ASSERT_EQ(r.status, 0) << r.err;
  m = read_poly_result(path("l"), l);
  EXPECT_EQ(verified(m, l, domain_of(l, false)), "");
  EXPECT_GT(m.vertices.size(), l.points.size() + 20);  // the interior is refined
  EXPECT_EQ(boundary_vertices_not_input(m, l.points.size()), 0u);
  EXPECT_LE(bad_triangles(m, 30, {0.01}), noted_in(r.err)) << r.err;
  r = run("triangulate l.poly --min-angle 30 --max-area 0.01");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(boundary_vertices_not_input(read_poly_result(path("l"), l), l.points.size()), 10u);
}

TEST_F(Cli, TriangulatePolyMaxSteiner) {
  ASSERT_EQ(run("generate --dist plate -n 300 --seed 3 -o plate.poly").status, 0);
  const io::PolyFile input = io::read_poly(path("plate.poly"));
  const std::size_t n = input.points.size();
  Result r = run("triangulate plate.poly --min-angle 30 --max-area 0.001 --max-steiner 10 --stats");
  ASSERT_EQ(r.status, 0) << r.err;
  ConstrainedTriangulation m = read_poly_result(path("plate"), input);
  EXPECT_EQ(verified(m, input, domain_of(input, false)), "");
  EXPECT_GT(m.vertices.size(), n);
  EXPECT_LE(m.vertices.size(), n + 10);
  EXPECT_EQ(stats_row_value(r.err, "steiner budget reached"), 1.0) << r.err;
  EXPECT_NE(r.err.find("budget reached)"), std::string::npos) << r.err;  // the note's reason
  EXPECT_GT(stats_row_value(r.err, "reported: budget reached"), 0.0);
  EXPECT_EQ(bad_triangles(m, 30, {0.001}), noted_in(r.err)) << r.err;  // every one left is reported
  // No budget at all: nothing added, no .node.
  ASSERT_EQ(::unlink(path("plate.node").c_str()), 0);
  r = run("triangulate plate.poly --min-angle 30 --max-steiner 0");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(exists(path("plate.node")));
  EXPECT_EQ(read_poly_result(path("plate"), input).vertices.size(), n);
  EXPECT_GT(noted_in(r.err), 0u);
}

TEST_F(Cli, TriangulatePolyStatsTable) {
  ASSERT_EQ(run("generate --dist plate -n 300 --seed 3 -o plate.poly").status, 0);
  const io::PolyFile input = io::read_poly(path("plate.poly"));
  const Result r = run("triangulate plate.poly --min-angle 30 --max-area 0.002 --stats");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");  // the table is on stderr
  const ConstrainedTriangulation m = read_poly_result(path("plate"), input);
  const std::string& e = r.err;
  EXPECT_EQ(stats_row_value(e, "input vertices"), double(input.points.size())) << e;
  EXPECT_EQ(stats_row_value(e, "input segments"), double(input.segments.size()));
  EXPECT_EQ(stats_row_value(e, "input holes"), double(input.holes.size()));
  EXPECT_EQ(stats_row_value(e, "mesh vertices"), double(m.vertices.size()));
  EXPECT_EQ(stats_row_value(e, "mesh triangles"), double(m.triangle_count()));
  EXPECT_EQ(stats_row_value(e, "refined"), 1.0);
  const double on = stats_row_value(e, "steiner points on segments"), inside = stats_row_value(e, "steiner points interior");
  EXPECT_EQ(double(input.points.size()) + on + inside, double(m.vertices.size()));
  EXPECT_GT(on, 0.0);
  EXPECT_GT(inside, 0.0);
  std::size_t subsegments = 0;
  for (std::size_t h = 0; h < m.halfedges.size(); ++h)
    subsegments += m.segment_of[h] != ConstrainedTriangulation::none &&
                   (m.halfedges[h] == ConstrainedTriangulation::none || m.halfedges[h] > h);
  EXPECT_EQ(stats_row_value(e, "mesh subsegments"), double(subsegments));
  double reasons = 0;
  for (const char* k : {"small input angle", "boundary protected", "budget reached", "hull edge unsplittable",
                        "insertion refused"})
    reasons += stats_row_value(e, std::string("reported: ") + k);
  EXPECT_EQ(stats_row_value(e, "triangles reported"), reasons);
  EXPECT_EQ(stats_row_value(e, "steiner budget reached"), 0.0);
  // Angle and area ranges as measured on the files (printed with 6 digits).
  double lo = 180, big = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    double angle = 0, area = 0;
    shape(m, t, angle, area);
    lo = std::min(lo, angle);
    big = std::max(big, area);
  }
  EXPECT_NEAR(stats_row_value(e, "smallest angle (degrees)"), lo, 1e-4 * lo);
  EXPECT_GE(stats_row_value(e, "smallest angle (degrees)"), 30 - 1e-9);
  EXPECT_NEAR(stats_row_value(e, "largest area"), big, 1e-5 * big);
  EXPECT_LE(stats_row_value(e, "largest area"), 0.002);
  // RefineStats::summary(): its lines, and a histogram of 3 angles per triangle.
  for (const char* line : {"Mesh quality statistics:\nSteiner points: ", "  Smallest area: ", "  Smallest angle: ",
                           "  Angle histogram:\n"})
    EXPECT_NE(e.find(line), std::string::npos) << line;
  std::size_t angles = 0, rows = 0;
  std::istringstream in(e);
  for (std::string line; std::getline(in, line);) {
    int a0 = 0, a1 = 0, b0 = 0, b1 = 0;
    std::size_t x = 0, y = 0;
    if (std::sscanf(line.c_str(), " %d - %d degrees: %zu | %d - %d degrees: %zu", &a0, &a1, &x, &b0, &b1, &y) == 6) {
      angles += x + y;
      ++rows;
      if (a1 <= 30) {
        EXPECT_EQ(x, 0u) << line;  // no angle below 30
      }
    }
  }
  EXPECT_EQ(rows, 9u);
  EXPECT_EQ(angles, 3 * m.triangle_count());
  for (const char* t : {"time: reading", "time: constrained triangulation", "time: refinement", "time: writing"})
    EXPECT_NE(e.find(t), std::string::npos) << t;
}

TEST_F(Cli, TriangulatePolyRefinedMeshInEveryFormat) {
  ASSERT_EQ(run("generate --dist plate -n 200 --seed 5 -o plate.poly").status, 0);
  const io::PolyFile input = io::read_poly(path("plate.poly"));
  ASSERT_EQ(run("triangulate plate.poly --min-angle 30 --max-area 0.005").status, 0);
  const ConstrainedTriangulation m = read_poly_result(path("plate"), input);
  const std::size_t V = m.vertices.size(), T = m.triangle_count();
  ASSERT_GT(V, input.points.size() + 100);
  for (const char* f : {"off", "obj", "vtk"}) {
    SCOPED_TRACE(f);
    ASSERT_EQ(::unlink(path("plate.node").c_str()), 0);
    const Result r = run(std::string("triangulate plate.poly --min-angle 30 --max-area 0.005 --format ") + f);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(exists(path("plate.node")));  // beside it, every vertex
    EXPECT_EQ(read_poly_result(path("plate"), input).vertices, m.vertices);
    const std::string s = slurp(path(std::string("plate.") + f));
    if (std::string(f) == "off") {
      EXPECT_EQ(s.rfind("OFF\n" + std::to_string(V) + " " + std::to_string(T) + " 0\n", 0), 0u);
    }
    if (std::string(f) == "obj") {
      std::size_t v = 0, faces = 0;
      std::istringstream in(s);
      for (std::string line; std::getline(in, line);) {
        v += line.rfind("v ", 0) == 0;
        faces += line.rfind("f ", 0) == 0;
      }
      EXPECT_EQ(v, V);
      EXPECT_EQ(faces, T);
    }
    if (std::string(f) == "vtk") {
      EXPECT_NE(s.find("POINTS " + std::to_string(V) + " "), std::string::npos);
      EXPECT_NE(s.find("CELLS " + std::to_string(T) + " "), std::string::npos);
    }
  }
}

TEST_F(Cli, TriangulatePolySvgOfARefinedMesh) {
  ASSERT_EQ(run("generate --dist plate -n 200 --seed 5 -o plate.poly").status, 0);
  const io::PolyFile input = io::read_poly(path("plate.poly"));
  const std::size_t n = input.points.size();
  ASSERT_EQ(run("triangulate plate.poly --min-angle 30 --max-area 0.005").status, 0);
  const ConstrainedTriangulation m = read_poly_result(path("plate"), input);
  const std::size_t V = m.vertices.size(), T = m.triangle_count();
  ASSERT_GT(V, n);
  std::set<std::uint64_t> edges, subsegments;
  for (std::uint32_t h = 0; h < m.triangles.size(); ++h) {
    const std::uint64_t k = key(m.triangles[h], m.triangles[ConstrainedTriangulation::next(h)]);
    edges.insert(k);
    if (m.segment_of[h] != ConstrainedTriangulation::none) subsegments.insert(k);
  }
  // -o NAME.svg draws (the format from the name), BASE.node beside it.
  Result r = run("triangulate plate.poly --min-angle 30 --max-area 0.005 -o pic.svg");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(exists(path("pic.node")));
  const std::string svg = slurp(path("pic.svg"));
  ASSERT_EQ(svg.rfind("<?xml", 0), 0u) << svg.substr(0, 80);
  EXPECT_NE(svg.find(std::to_string(V) + " points (" + std::to_string(V - n) + " Steiner), " + std::to_string(T) +
                     " triangles"),
            std::string::npos);
  EXPECT_EQ(moves_in(svg_path(svg, "#4a7ab5")), edges.size());        // every edge once
  EXPECT_EQ(moves_in(svg_path(svg, "#e67e22")), subsegments.size());  // the subsegments in orange
  EXPECT_EQ(moves_in(svg_path(svg, "#1b1b1b")), n);                   // input points in black
  EXPECT_EQ(moves_in(svg_path(svg, "#27ae60")), V - n);               // Steiner points in green
  EXPECT_EQ(svg.find("<polygon"), std::string::npos);                 // no hull: the exterior is removed
  // -c: the hull drawn as one polygon through its (refined) boundary vertices.
  r = run("triangulate plate.poly -c --min-angle 30 --max-area 0.005 -o hull.svg");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(run("triangulate plate.poly -c --min-angle 30 --max-area 0.005 -o hull.ele").status, 0);
  const ConstrainedTriangulation h = read_poly_result(path("hull"), input);
  std::size_t outer = 0;
  for (std::size_t e = 0; e < h.halfedges.size(); ++e) {
    if (h.halfedges[e] != ConstrainedTriangulation::none) continue;
    const Point2& p = h.vertices[h.triangles[e]];
    outer += p.x == 0 || p.x == 2 || p.y == 0 || p.y == 1;  // the plate's outline (not the holes')
  }
  const std::string hs = slurp(path("hull.svg"));
  const std::size_t poly = hs.find("<polygon");
  ASSERT_NE(poly, std::string::npos);
  EXPECT_EQ(hs.find("<polygon", poly + 1), std::string::npos);  // one polygon
  const std::size_t pts = hs.find("points=\"", poly) + 8;
  std::istringstream in(hs.substr(pts, hs.find('"', pts) - pts));
  std::size_t numbers = 0;
  for (double v = 0; in >> v;) ++numbers;
  EXPECT_EQ(numbers / 2, outer);
  EXPECT_GT(outer, 4u);  // the refined outline has more than its 4 corners
}

TEST_F(Cli, TriangulatePolyRefusesBadQualityValues) {
  spit(path("m.poly"), two_materials_poly);
  struct Case {
    const char* args;
    const char* says;
  };
  for (const Case& c : {Case{"--min-angle 70", "--min-angle 70: no triangulation has all angles above 60"},
                        Case{"--min-angle 60.5", "--min-angle"}, Case{"--min-angle -5", "cannot be negative"},
                        Case{"--min-angle abc", "option --min-angle: 'abc' is not a finite number"},
                        Case{"--min-angle inf", "--min-angle"}, Case{"--min-angle", "option --min-angle needs a value"},
                        Case{"--max-area -1", "--max-area -1: the maximum area must be"},
                        Case{"--max-area 0", "--max-area 0"}, Case{"--max-area 1e", "option --max-area: '1e'"},
                        Case{"--min-angle 30 --max-steiner -3", "option --max-steiner: '-3' is not an integer"},
                        Case{"--min-angle 30 --max-steiner 2.5", "--max-steiner: '2.5'"},
                        Case{"--max-steiner 5", "--max-steiner applies to a refinement"},
                        Case{"--no-boundary-steiner", "--no-boundary-steiner applies to a refinement"},
                        Case{"--region-areas=1", "option --region-areas takes no value"}}) {
    SCOPED_TRACE(c.args);
    const Result r = run(std::string("triangulate m.poly ") + c.args);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("sweepcircle triangulate --help"), std::string::npos) << r.err;
    EXPECT_EQ(files(), (std::set<std::string>{"m.poly"}));
  }
  // Points have no domain: the quality options say where they apply.
  write_node("u.node", uniform(50));
  const Result r = run("triangulate u.node --min-angle 30");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--min-angle applies to a domain (a .poly input)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sweepcircle triangle -q"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(path("u.ele")));
  // The help names them.
  const std::string help = run("triangulate --help").out;
  for (const char* o : {"--min-angle DEG", "--max-area A", "--region-areas", "--max-steiner N", "--no-boundary-steiner"})
    EXPECT_NE(help.find(o), std::string::npos) << o;
  EXPECT_NE(run("triangle --help").out.find("-S[N]"), std::string::npos);
}

TEST_F(Cli, TriangulatePolyNeverOverwritesTheNodeItReads) {
  // A .poly whose vertices are in the .node of the same name: BASE.node of the refined mesh
  // would replace them.
  spit(path("d.node"), "4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n");
  spit(path("d.poly"), "0 2 0 0\n4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n0\n");
  const std::string node = slurp(path("d.node"));
  Result r = run("triangulate d.poly --max-area 0.01");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("would replace 'd.node'"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(path("d.node")), node);
  EXPECT_EQ(files(), (std::set<std::string>{"d.node", "d.poly"}));
  r = run("triangulate d.poly --max-area 0.01 -o out.ele --verify");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(path("d.node")), node);
  const io::PolyFile input = io::read_poly(path("d.poly"));
  const ConstrainedTriangulation m = read_poly_result(path("out"), input);
  EXPECT_GT(m.vertices.size(), 4u + 20);
  EXPECT_EQ(bad_triangles(m, 0, {0.01}), 0u);
  EXPECT_EQ(verified(m, input, domain_of(input, false)), "");
}

TEST_F(Cli, TriangulatePolyNeverWritesOntoItsInputNorBesideStandardOutput) {
  spit(path("d.poly"), "4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n0\n");
  const std::string poly = slurp(path("d.poly"));
  Result r = run("triangulate d.poly -o d.poly");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is the input"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(path("d.poly")), poly);
  // -o -: the files beside the output have no base name.
  r = run("triangulate d.poly -o - -e");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("-o - has no BASE"), std::string::npos) << r.err;
  r = run("triangulate d.poly -o - --max-area 0.05");  // a .ele of added vertices: needs BASE.node
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("give -o FILE"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(files(), (std::set<std::string>{"d.poly"}));
  r = run("triangulate d.poly -o - --format vtk --max-area 0.05");  // VTK carries the coordinates
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("POINTS"), std::string::npos);
  EXPECT_EQ(files(), (std::set<std::string>{"d.poly"}));
  r = run("triangulate d.poly -o -");  // nothing added: the .ele alone
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, 6), "2 3 0\n") << r.out;
}

TEST_F(Cli, TriangleSteinerBudget) {
  ASSERT_EQ(run("generate --dist plate -n 300 --seed 3 -o plate.poly").status, 0);
  const io::PolyFile input = io::read_poly(path("plate.poly"));
  const std::size_t n = input.points.size();
  // -S0 and -S alone: no Steiner point at all (Triangle: -S without a number is a limit of 0).
  for (const char* s : {"-pq30a0.001S0", "-pq30a0.001S", "-pS -q30 -a0.001"}) {
    SCOPED_TRACE(s);
    const Result r = run(std::string("triangle ") + s + " plate.poly");
    ASSERT_EQ(r.status, 0) << r.err;
    const TriangleOutput o = read_triangle_output(path("plate.1"), input, input.first_index, true);
    EXPECT_EQ(o.mesh.vertices.size(), n);
    EXPECT_EQ(verified(o, input, domain_of(input, false)), "");
    EXPECT_EQ(bad_triangles(o.mesh, 30, {0.001}), reported_in(r.out)) << r.out;
    EXPECT_NE(r.out.find("budget reached)."), std::string::npos) << r.out;
  }
  // -S10: at most 10, the budget reached and said.
  Result r = run("triangle -pq30a0.001S10V plate.poly");
  ASSERT_EQ(r.status, 0) << r.err;
  TriangleOutput o = read_triangle_output(path("plate.1"), input, input.first_index, true);
  EXPECT_GT(o.mesh.vertices.size(), n);
  EXPECT_LE(o.mesh.vertices.size(), n + 10);
  EXPECT_EQ(verified(o, input, domain_of(input, false)), "");
  EXPECT_NE(r.out.find("triangles reported (budget reached)"), std::string::npos) << r.out;  // -V's summary
  EXPECT_NE(r.out.find("budget reached)."), std::string::npos) << r.out;                     // the note's reason
  EXPECT_EQ(bad_triangles(o.mesh, 30, {0.001}), reported_in(r.out)) << r.out;
  // A budget larger than needed changes nothing.
  ASSERT_EQ(run("triangle -pq30a0.001Q plate.poly").status, 0);
  const std::string free_ele = slurp(path("plate.1.ele"));
  r = run("triangle -pq30a0.001S1000000Q plate.poly");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(path("plate.1.ele")), free_ele);
  // Not a count.
  for (const char* s : {"-pqS1.5", "-pqS99999999999999999999999"}) {
    SCOPED_TRACE(s);
    r = run(std::string("triangle ") + s + " plate.poly");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("after -S"), std::string::npos) << r.err;
  }
}
