// SPDX-License-Identifier: MIT
// The commands: triangulate, generate, verify.
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

#include <sweepcircle/io/input.h>
#include <sweepcircle/io/output.h>
#include <sweepcircle/io/poly.h>
#include <sweepcircle/point_sets.h>
#include <sweepcircle/pslg_sets.h>
#include <sweepcircle/triangulation.h>
#include <sweepcircle/verify.h>

#include "cli.h"
#include "kernels.h"

namespace sweepcircle {
namespace cli {

// The io library names the arrays' vocabulary without the triangulation headers; the two agree.
static_assert(io::MeshView::none == Triangulation::none && io::MeshView::next(5) == Triangulation::next(5) &&
              io::MeshView::next(3) == Triangulation::next(3));

const char* const triangulate_help =
    "Usage: sweepcircle triangulate INPUT [options]\n"
    "\n"
    "Computes the Delaunay triangulation of the points in INPUT -- a triangulation of their\n"
    "convex hull -- every decision exact. INPUT is read by its name ('-' = standard input,\n"
    "read as .node unless --input-format says otherwise):\n"
    "  *.node   Triangle's format: '<#vertices> 2 <#attributes> <#markers>', then\n"
    "           '<index> <x> <y> [attributes] [marker]'; '#' comments; first index 0 or 1\n"
    "  *.bin    raw little-endian float64 pairs x0 y0 x1 y1 ...\n"
    "  other    text, one 'x y' pair per line (blanks or a comma between), '#' comments\n"
    "  *.poly   a domain (segments, holes, regions): the constrained triangulation, as Triangle\n"
    "           -p; extra options -c/--keep-hull, -e/--edges, -n/--neighbors, --even-odd,\n"
    "           --split-crossings (else crossing segments are an error naming both, numbered\n"
    "           as in the file); the regions' attributes are written per triangle (.ele column,\n"
    "           VTK cell data 'region', OBJ groups 'g region_A', OFF comments '# region A').\n"
    "           A quality mesh (Delaunay refinement, as Triangle -q -a; BASE.node then holds\n"
    "           every vertex, the Steiner points after the input's):\n"
    "             --min-angle DEG      no angle below DEG degrees (0 to 60; terminates up to\n"
    "                                  20.7, in practice up to ~33)\n"
    "             --max-area A         no triangle larger than A (> 0)\n"
    "             --region-areas       each region's maximum area from the .poly (Triangle -a)\n"
    "             --max-steiner N      at most N Steiner points (Triangle -S)\n"
    "             --no-boundary-steiner  no Steiner point on the boundary (Triangle -Y)\n"
    "           the triangles that cannot meet the bounds are reported (a note on stderr);\n"
    "           --verify also checks the bounds (check_quality); --stats prints the input and\n"
    "           mesh counts and the quality table (Steiner points, reported triangles by\n"
    "           reason, angle and area ranges, angle histogram) on stderr\n"
    "Exactly equal points are merged into the first of them.\n"
    "\n"
    "Options:\n"
    "  -o, --output FILE   where to write ('-' = standard output); default: INPUT with the\n"
    "                      format's extension (standard output when INPUT is '-')\n"
    "  --format F          ele (Triangle, numbered from the .node's first index), off, obj,\n"
    "                      vtk (legacy, ParaView), svg (picture; hull only above 100000 points);\n"
    "                      default: from OUTPUT's extension, else ele\n"
    "  --input-format F    node, text or bin, overriding the name (default for '-': node)\n"
    "  --kernel K          adaptive (default: exact, fast), exact (big rationals, slow),\n"
    "                      float (plain doubles, NOT robust: may give wrong output or fail),\n"
    "                      cgal (CGAL's filtered exact predicates, when built with CGAL)\n"
    "  --stats             print the paper's figures for this run (tests, flips, searches,\n"
    "                      frontier, basins, time per phase)\n"
    "  --verify            check the result with the exact verifier; if it fails, write\n"
    "                      nothing and exit with status 3\n"
    "  --quiet             no progress messages (shown on a terminal for >= 10^6 points), and no\n"
    "                      note when there are no triangles (0, 1, 2 or only collinear points)\n"
    "  --help              this text\n"
    "\n"
    "An ordinary output file appears complete or not at all (written beside it, then renamed;\n"
    "a symbolic link is followed); devices and pipes (/dev/null, /dev/stdout, a FIFO) are\n"
    "written directly. The input file is never overwritten, whatever name OUTPUT gives it.\n"
    "Exit status: 0 success, 1 bad input or I/O error, 2 bad command line, 3 invalid result.\n";

const char* const generate_help =
    "Usage: sweepcircle generate --dist NAME -n N [--tilt DEG] [--seed S] -o FILE\n"
    "\n"
    "Writes N points of a distribution, the same for the same (NAME, N, SEED, DEG) everywhere.\n"
    "  --dist NAME         uniform (unit square), gaussian, clusters, grid (integer, rotated by\n"
    "                      --tilt), circle (rounded unit circle), cocircular (exactly on one\n"
    "                      circle), collinear, nearly_collinear, boundary (outlines), duplicates,\n"
    "                      square_outline, two_squares, rectangle_outline, circles, footprints,\n"
    "                      contours, ulp_lattice, subnormal_lattice, far_point\n"
    "                      or a domain (PSLG), written as Triangle's .poly (-o FILE.poly):\n"
    "                      square_holes (unit square, grid of square holes), plate (2 x 1 plate,\n"
    "                      grid of circular holes), nested (nested circles, each ring a region\n"
    "                      with attribute 1, 2, ...), random_map (non-crossing random segments in\n"
    "                      a square outline); about N vertices: the outlines', then points\n"
    "                      inside the domain\n"
    "  -n N                number of points (e.g. 1000000 or 1e6)\n"
    "  --seed S            random seed (default 1)\n"
    "  --tilt DEG          rotation of the grid in degrees (grid only; default 0)\n"
    "  -o, --output FILE   '-' = standard output; *.bin writes float64 pairs, *.txt/*.xy/*.csv\n"
    "                      text, anything else Triangle's .node (a domain: always .poly)\n"
    "  --format F          node, text or bin, overriding the name (points only)\n"
    "  --first-index I     .node numbering from 0 (default) or 1 (Triangle's default)\n"
    "  --quiet             no progress messages\n"
    "Coordinates are written so that they read back to exactly the same doubles.\n";

const char* const verify_help =
    "Usage: sweepcircle verify POINTS TRIANGLES\n"
    "\n"
    "Checks exactly that TRIANGLES (Triangle's .ele, vertex numbers counted from POINTS' first\n"
    "index) is a Delaunay triangulation of POINTS (.node, text or .bin, as for triangulate):\n"
    "valid indices, counter-clockwise non-degenerate triangles, each edge used at most twice,\n"
    "a closed convex boundary, every point a vertex (exact duplicates aside), the right triangle\n"
    "count and area, and the empty-circle property of every edge. Works on any program's output.\n"
    "Prints each violated property with the point/triangle indices involved (0-based).\n"
    "  --input-format F    node, text or bin for POINTS, overriding the name\n"
    "Exit status: 0 valid, 1 bad input, 2 bad command line, 3 invalid triangulation.\n";

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// "sweepcircle: reading... 1.23 s" on stderr, when stderr is a terminal and the job is large.
class Progress {
 public:
  explicit Progress(bool allowed) : allowed_(allowed && ::isatty(STDERR_FILENO)) {}
  void large(bool is_large) { on_ = allowed_ && is_large; }
  void start(const char* what) {
    if (!on_) return;
    std::fprintf(stderr, "sweepcircle: %s...", what);
    std::fflush(stderr);
    t0_ = Clock::now();
    open_ = true;
  }
  void done() {
    if (!open_) return;
    std::fprintf(stderr, " %.2f s\n", seconds_since(t0_));
    open_ = false;
  }

 private:
  bool allowed_;
  bool on_ = false;
  bool open_ = false;
  Clock::time_point t0_;
};

constexpr std::size_t large_job = 1000000;  // points from which progress is shown

/// Walks a command's arguments: options (with "--name value" or "--name=value"), positionals.
class ArgWalker {
 public:
  ArgWalker(const Args& args, const char* command) : args_(args), command_(command) {}

  /// Advances to the next argument; false at the end.
  bool next() {
    if (++i_ >= args_.size()) return false;
    arg_ = args_[i_];
    has_inline_ = false;
    if (!options_done_ && arg_ == "--") {
      options_done_ = true;
      return next();
    }
    if (is_option() && arg_.rfind("--", 0) == 0) {
      const std::size_t eq = arg_.find('=');
      if (eq != std::string::npos) {
        inline_value_ = arg_.substr(eq + 1);
        arg_.resize(eq);
        has_inline_ = true;
      }
    }
    return true;
  }
  bool is_option() const { return !options_done_ && arg_.size() > 1 && arg_[0] == '-'; }
  bool is(const char* name) const { return is_option() && arg_ == name; }
  bool is(const char* a, const char* b) const { return is(a) || is(b); }
  const std::string& arg() const { return arg_; }

  std::string value() {
    if (has_inline_) return inline_value_;
    if (i_ + 1 >= args_.size()) fail("option " + arg_ + " needs a value");
    return args_[++i_];
  }
  bool flag() {
    if (has_inline_) fail("option " + arg_ + " takes no value");
    return true;
  }
  [[noreturn]] void unknown() const {
    if (is_option()) fail("unknown option '" + arg_ + "'");
    fail("unexpected argument '" + arg_ + "'");
  }
  [[noreturn]] void fail(const std::string& what) const { throw UsageError(command_, what); }

 private:
  const Args& args_;
  const char* command_;
  std::size_t i_ = static_cast<std::size_t>(-1);
  std::string arg_, inline_value_;
  bool has_inline_ = false;
  bool options_done_ = false;
};

std::uint64_t parse_unsigned(const ArgWalker& w, const std::string& option, const std::string& text,
                             std::uint64_t max) {
  // Integers, or a number like 1e6 that is an exact integer.
  std::uint64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec == std::errc() && r.ptr == text.data() + text.size() && v <= max) return v;
  double d = 0;
  const auto rd = std::from_chars(text.data(), text.data() + text.size(), d);
  if (rd.ec == std::errc() && rd.ptr == text.data() + text.size() && d >= 0 && d <= double(max) &&
      d == std::floor(d))
    return static_cast<std::uint64_t>(d);
  w.fail("option " + option + ": '" + text + "' is not an integer from 0 to " + std::to_string(max));
}

double parse_real(const ArgWalker& w, const std::string& option, const std::string& text) {
  double d = 0;
  const char* b = text.data() + (!text.empty() && text[0] == '+');
  const auto r = std::from_chars(b, text.data() + text.size(), d);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(d))
    w.fail("option " + option + ": '" + text + "' is not a finite number");
  return d;
}

enum class KernelChoice { adaptive, exact, float_, cgal };

KernelChoice parse_kernel(const ArgWalker& w, const std::string& name) {
  if (name == "adaptive") return KernelChoice::adaptive;
  if (name == "exact") return KernelChoice::exact;
  if (name == "float") return KernelChoice::float_;
  if (name == "cgal") {
#ifdef SWEEPCIRCLE_HAVE_CGAL
    return KernelChoice::cgal;
#else
    w.fail("--kernel cgal: this sweepcircle was built without CGAL");
#endif
  }
  w.fail("unknown kernel '" + name + "' (known: adaptive, exact, float, cgal)");
}

Triangulation run_kernel(KernelChoice k, const std::vector<Point2>& p, const Options& o) {
  switch (k) {
    case KernelChoice::exact: return triangulate_exact(p.data(), p.size(), o);
    case KernelChoice::float_: return triangulate_float(p.data(), p.size(), o);
    case KernelChoice::cgal:
#ifdef SWEEPCIRCLE_HAVE_CGAL
      return triangulate_cgal(p.data(), p.size(), o);
#endif
    case KernelChoice::adaptive: break;
  }
  return triangulate_adaptive(p.data(), p.size(), o);
}

/// Parses points already read, with progress for large files, and releases the bytes.
/// `format_given`: the user named the format (--input-format); if not, standard input is read
/// as .node, and a failure at its start says how to read 'x y' text instead.
io::PointSet parse_loaded(io::FileBytes& bytes, const std::string& path, io::PointFormat format,
                          bool format_given, Progress& progress) {
  progress.large(bytes.view().size() >= 16 * large_job);  // >= 10^6 points in any format
  progress.start("reading");
  io::PointSet points;
  try {
    points = io::parse_points(bytes.view(), io::display_name(path), format);
  } catch (const io::FileError& e) {
    if (path != "-" || format_given || format != io::PointFormat::node || e.line() > 2) throw;
    throw io::FileError(e.file(), e.line(), e.problem() + " (standard input is read as Triangle's .node; "
                                                          "for 'x y' lines use --input-format text)");
  }
  bytes.release();
  progress.done();
  return points;
}

io::PointSet load_points(const std::string& path, io::PointFormat format, bool format_given,
                         Progress& progress) {
  io::FileBytes bytes(path);
  return parse_loaded(bytes, path, format, format_given, progress);
}

/// A run without triangles succeeds (an empty .ele); this says why there are none.
void note_no_triangles(const std::string& input, const Triangulation& t) {
  std::size_t distinct = 0;
  for (std::size_t i = 0; i < t.vertex_of.size(); ++i) distinct += t.vertex_of[i] == i;
  const std::string name = io::display_name(input);
  if (t.vertex_of.empty())
    std::fprintf(stderr, "sweepcircle: note: %s has no points: no triangles\n", name.c_str());
  else if (distinct < 3)
    std::fprintf(stderr, "sweepcircle: note: %s has only %zu distinct point%s: no triangles\n", name.c_str(),
                 distinct, distinct == 1 ? "" : "s");
  else
    std::fprintf(stderr, "sweepcircle: note: %s: all %zu distinct points are collinear: no triangles\n",
                 name.c_str(), distinct);
}

struct Timings {
  double read = 0, triangulate = 0, verify = -1, write = 0;
};

void stats_row(std::FILE* f, const char* name, double total, std::size_t sites, bool per_site = true) {
  if (per_site && sites > 0)
    std::fprintf(f, "  %-38s %15.0f %12.3f\n", name, total, total / double(sites));
  else
    std::fprintf(f, "  %-38s %15.0f\n", name, total);
}

void print_stats(std::FILE* f, std::size_t points, const Triangulation& t, const Timings& time) {
  const Stats& s = t.stats;
  std::fprintf(f, "  %-38s %15s %12s\n", "statistics", "total", "per site");
  stats_row(f, "input points", double(points), 0, false);
  stats_row(f, "sites (distinct points)", double(s.sites), 0, false);
  stats_row(f, "triangles", double(t.triangle_count()), 0, false);
  stats_row(f, "hull vertices", double(t.hull.size()), 0, false);
  stats_row(f, "in-circle tests", double(s.incircle_tests), s.sites);
  stats_row(f, "orientation tests", double(s.orient2d_tests), s.sites);
  stats_row(f, "flips", double(s.flips), s.sites);
  stats_row(f, "triangles legalized", double(s.legalized_triangles), s.sites);
  stats_row(f, "hash-table searches", double(s.table_searches), s.sites);
  stats_row(f, "frontier-list searches", double(s.list_searches), s.sites);
  stats_row(f, "triangles from walks", double(s.walk_triangles), s.sites);
  stats_row(f, "basins removed", double(s.basins_found), s.sites);
  stats_row(f, "triangles from basins", double(s.basin_triangles), s.sites);
  stats_row(f, "triangles from finalization", double(s.finalization_triangles), s.sites);
  stats_row(f, "hash-table size h", double(s.hash_size), 0, false);
  if (!s.frontier_samples.empty()) {
    std::uint32_t largest = 0;
    double sum = 0;
    for (const auto& [swept, size] : s.frontier_samples) {
      largest = std::max(largest, size);
      sum += size;
    }
    stats_row(f, "frontier size, largest sampled", double(largest), 0, false);
    std::fprintf(f, "  %-38s %15.1f\n", "frontier size, mean of samples", sum / double(s.frontier_samples.size()));
    std::fprintf(f, "  %-38s %15.1f\n", "frontier size, final",
                 double(s.frontier_samples.back().second));
  }
  const auto secs = [&](const char* name, double v) { std::fprintf(f, "  %-38s %13.3f s\n", name, v); };
  secs("time: reading", time.read);
  secs("time: initialization (pole, keys, sort)", s.seconds_initialization);
  secs("time: sweep", s.seconds_triangulation);
  secs("time: finalization (hull)", s.seconds_finalization);
  secs("time: triangulate() in all", time.triangulate);
  if (time.verify >= 0) secs("time: exact verification", time.verify);
  secs("time: writing", time.write);
}

}  // namespace

int run_triangulate(const Args& args) {
  for (const std::string& a : args)  // a domain: the constrained triangulation (poly_command.cpp)
    if (a.size() > 5 && a.compare(a.size() - 5, 5, ".poly") == 0) return run_triangulate_poly(args);
  ArgWalker w(args, "triangulate");
  std::string input, output, format_name, input_format;
  KernelChoice kernel = KernelChoice::adaptive;
  bool stats = false, check = false, quiet = false, have_input = false;
  while (w.next()) {
    if (w.is("-o", "--output")) output = w.value();
    else if (w.is("--format")) format_name = w.value();
    else if (w.is("--input-format")) input_format = w.value();
    else if (w.is("--kernel")) kernel = parse_kernel(w, w.value());
    else if (w.is("--stats")) stats = w.flag();
    else if (w.is("--verify")) check = w.flag();
    else if (w.is("--quiet")) quiet = w.flag();
    else if (w.is("--min-angle") || w.is("--max-area") || w.is("--region-areas") || w.is("--max-steiner") ||
             w.is("--no-boundary-steiner") || w.is("--keep-hull", "-c") || w.is("--even-odd") ||
             w.is("--split-crossings"))
      w.fail("option " + w.arg() + " applies to a domain (a .poly input); for a quality mesh of points' convex "
             "hull use 'sweepcircle triangle -q INPUT.node'");
    else if (w.is_option() || have_input) w.unknown();
    else {
      input = w.arg();
      have_input = true;
    }
  }
  if (!have_input) w.fail("missing INPUT");
  io::PointFormat in_format = io::point_format_from_name(input);
  io::MeshFormat format = io::MeshFormat::ele;
  try {
    if (!input_format.empty()) in_format = io::parse_point_format(input_format);
    if (!format_name.empty()) format = io::parse_mesh_format(format_name);
    else if (!output.empty()) io::mesh_format_from_name(output, format);
  } catch (const std::invalid_argument& e) {
    w.fail(e.what());
  }
  if (output.empty()) output = input == "-" ? "-" : io::replace_extension(input, io::extension(format));

  Progress progress(!quiet);
  Timings time;
  const auto t_read = Clock::now();
  io::FileBytes bytes(input);
  // Checked now, before the work: an OUTPUT that cannot be written, or that is the input file
  // under any name (found by device and inode). Nothing is created until the writing starts.
  io::AtomicFile out(output);
  if (out.is(bytes.identity()))
    w.fail("the output '" + io::output_display_name(output) + "' is the input file '" +
           io::display_name(input) + "': it would be overwritten");
  const io::PointSet points = parse_loaded(bytes, input, in_format, !input_format.empty(), progress);
  time.read = seconds_since(t_read);
  progress.large(points.points.size() >= large_job);

  Options options;
  options.collect_stats = stats;
  progress.start("triangulating (sorting, sweeping)");
  const auto t_tri = Clock::now();
  const Triangulation t = run_kernel(kernel, points.points, options);
  time.triangulate = seconds_since(t_tri);
  progress.done();
  if (t.triangle_count() == 0 && !quiet) note_no_triangles(input, t);

  // Keep standard output for the data when it goes there (as "-", /dev/stdout, ...).
  std::FILE* report = out.is(io::descriptor_identity(STDOUT_FILENO)) ? stderr : stdout;
  if (check) {
    progress.start("verifying (exact)");
    const auto t_ver = Clock::now();
    const VerifyReport r = verify(points.points.data(), points.points.size(), t);
    time.verify = seconds_since(t_ver);
    progress.done();
    if (!r.ok()) {
      std::fprintf(stderr, "sweepcircle: %s: the triangulation is NOT valid (nothing written):\n%s",
                   io::display_name(input).c_str(), r.summary().c_str());
      return exit_invalid;
    }
  }

  progress.start("writing");
  const auto t_write = Clock::now();
  io::MeshView view;
  view.points = points.points.data();
  view.point_count = points.points.size();
  view.triangles = t.triangles.data();
  view.triangle_count = t.triangle_count();
  view.halfedges = t.halfedges.size() == t.triangles.size() ? t.halfedges.data() : nullptr;
  view.hull = t.hull.data();
  view.hull_size = t.hull.size();
  view.first_index = points.first_index;
  io::write_mesh(out.sink(), view, format);
  out.commit();
  time.write = seconds_since(t_write);
  progress.done();

  if (check)
    std::fprintf(report, "verified (exact): a valid Delaunay triangulation of %zu points, %zu triangles\n",
                 points.points.size(), t.triangle_count());
  if (stats) {
    std::fprintf(report, "%s: %zu triangles written to %s\n", io::display_name(input).c_str(),
                 t.triangle_count(), io::output_display_name(output).c_str());
    print_stats(report, points.points.size(), t, time);
  }
  return exit_ok;
}

namespace {

std::string domain_names() {
  std::string names;
  for (const auto& [f, name] : point_sets::pslg_family_names()) names += (names.empty() ? "" : ", ") + std::string(name);
  return names;
}

/// `generate` of a PSLG family: the domain as Triangle's .poly.
int generate_domain(point_sets::PslgFamily family, const std::string& name, std::size_t n, std::uint64_t seed,
                    int first_index, const std::string& output) {
  io::AtomicFile out(output);
  const point_sets::Pslg g = point_sets::generate_pslg(family, n, seed);
  io::PolyFile f;
  f.points = g.points;
  for (const auto& [a, b] : g.segments) f.segments.push_back({a, b, 0});
  f.holes = g.holes;
  for (const point_sets::PslgRegion& r : g.regions) f.regions.push_back({r.point, r.attribute, -1});
  f.first_index = first_index;
  io::write_poly(out.sink(), f,
                 "sweepcircle generate --dist " + name + " -n " + std::to_string(n) + " --seed " + std::to_string(seed));
  out.commit();
  return exit_ok;
}

}  // namespace

int run_generate(const Args& args) {
  ArgWalker w(args, "generate");
  std::string dist, output, format_name;
  std::uint64_t n = 0, seed = 1, first_index = 0;
  double tilt = 0;
  bool have_n = false, have_tilt = false, quiet = false;
  while (w.next()) {
    if (w.is("--dist")) dist = w.value();
    else if (w.is("-n")) {
      n = parse_unsigned(w, "-n", w.value(), std::numeric_limits<std::uint32_t>::max());
      have_n = true;
    } else if (w.is("--seed")) seed = parse_unsigned(w, "--seed", w.value(), std::numeric_limits<std::uint64_t>::max());
    else if (w.is("--tilt")) {
      tilt = parse_real(w, "--tilt", w.value());
      have_tilt = true;
    } else if (w.is("-o", "--output")) output = w.value();
    else if (w.is("--format")) format_name = w.value();
    else if (w.is("--first-index")) first_index = parse_unsigned(w, "--first-index", w.value(), 1);
    else if (w.is("--quiet")) quiet = w.flag();
    else w.unknown();
  }
  if (dist.empty()) w.fail("missing --dist");
  if (!have_n) w.fail("missing -n");
  if (output.empty()) w.fail("missing -o FILE");
  point_sets::PslgFamily domain{};
  if (point_sets::find_pslg_family(dist, domain)) {
    if (have_tilt) w.fail("--tilt applies to --dist grid only");
    if (!format_name.empty()) w.fail("--format applies to point distributions; a domain is written as .poly");
    return generate_domain(domain, dist, static_cast<std::size_t>(n), seed, static_cast<int>(first_index), output);
  }
  point_sets::Family family{};
  io::PointFormat format = io::PointFormat::node;
  const auto ends = [&](const char* ext) {
    const std::string e(ext);
    return output.size() >= e.size() && output.compare(output.size() - e.size(), e.size(), e) == 0;
  };
  try {
    family = point_sets::parse_family(dist);
  } catch (const std::invalid_argument& e) {
    std::string what = e.what();  // "... (known: a, b)": the domains are known too
    if (!what.empty() && what.back() == ')') what.insert(what.size() - 1, ", " + domain_names());
    w.fail(what);
  }
  if (ends(".poly"))
    w.fail("'" + dist + "' is a point distribution (written as .node, text or bin); the domains written as "
           ".poly are " + domain_names());
  try {
    if (!format_name.empty()) format = io::parse_point_format(format_name);
    else if (ends(".bin")) format = io::PointFormat::bin;
    else if (ends(".txt") || ends(".xy") || ends(".csv")) format = io::PointFormat::text;
  } catch (const std::invalid_argument& e) {
    w.fail(e.what());
  }
  if (have_tilt && family != point_sets::Family::grid) w.fail("--tilt applies to --dist grid only");

  Progress progress(!quiet);
  progress.large(n >= large_job);
  io::AtomicFile out(output);
  progress.start("generating");
  const std::vector<Point2> points = point_sets::generate(family, static_cast<std::size_t>(n), seed, tilt);
  progress.done();
  std::string comment = "sweepcircle generate --dist " + dist + " -n " + std::to_string(n) +
                        " --seed " + std::to_string(seed);
  if (have_tilt) {
    io::Sink t;
    t.put_double(tilt);
    comment += " --tilt " + t.str();
  }
  progress.start("writing");
  io::write_points(out.sink(), points.data(), points.size(), format, static_cast<int>(first_index), comment);
  out.commit();
  progress.done();
  return exit_ok;
}

int run_verify(const Args& args) {
  ArgWalker w(args, "verify");
  std::vector<std::string> files;
  std::string input_format;
  while (w.next()) {
    if (w.is("--input-format")) input_format = w.value();
    else if (w.is_option() || files.size() == 2) w.unknown();
    else files.push_back(w.arg());
  }
  if (files.size() != 2) w.fail("expected POINTS and TRIANGLES");
  io::PointFormat format = io::point_format_from_name(files[0]);
  try {
    if (!input_format.empty()) format = io::parse_point_format(input_format);
  } catch (const std::invalid_argument& e) {
    w.fail(e.what());
  }
  if (files[0] == "-" && files[1] == "-") w.fail("POINTS and TRIANGLES cannot both be standard input");
  Progress progress(true);
  const io::PointSet points = load_points(files[0], format, !input_format.empty(), progress);
  const io::ElementSet elements = io::read_elements(files[1], points.first_index);
  const std::size_t triangles = elements.triangles.size() / 3;
  progress.large(points.points.size() >= large_job);
  progress.start("verifying (exact)");
  const VerifyReport r = verify(points.points.data(), points.points.size(), elements.triangles.data(), triangles);
  progress.done();
  if (r.ok()) {
    std::printf("valid: %zu triangles form the Delaunay triangulation of the %zu points (verified exactly)\n",
                triangles, points.points.size());
    return exit_ok;
  }
  std::size_t total = 0;
  for (std::size_t c : r.counts) total += c;
  std::printf("INVALID: %zu violation%s in %s + %s", total, total == 1 ? "" : "s",
              io::display_name(files[0]).c_str(), io::display_name(files[1]).c_str());
  if (points.first_index != 0 || elements.first_index != 0)
    std::printf(" (indices below are 0-based: point i is vertex i+%d of POINTS, triangle t is element t+%d of TRIANGLES)",
                points.first_index, elements.first_index);
  std::printf("\n%s", r.summary().c_str());
  // Numbering shifted by one (a 1-based .ele against a 0-based .node) shows as many unrelated
  // violations; the numbers themselves give it away.
  const auto& v = elements.triangles;
  if (points.first_index == 0 && !v.empty() && *std::min_element(v.begin(), v.end()) >= 1 &&
      *std::max_element(v.begin(), v.end()) == points.points.size())
    std::printf("hint: %s never uses vertex 0 and uses vertex %zu, one past the last point: its vertex "
                "numbers look 1-based while %s numbers its points from 0 (a .ele counts vertices from "
                "its .node's first index)\n",
                io::display_name(files[1]).c_str(), points.points.size(), io::display_name(files[0]).c_str());
  return exit_invalid;
}

}  // namespace cli
}  // namespace sweepcircle
