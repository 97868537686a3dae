// SPDX-License-Identifier: MIT
// `sweepcircle triangulate DOMAIN.poly`: the constrained Delaunay triangulation of a planar
// straight-line graph, as Triangle's -p gives it (commands.cpp hands .poly inputs here), and
// with --min-angle / --max-area / --region-areas the quality mesh refined from it (quality.h).
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

#include <sweepcircle/constrained.h>
#include <sweepcircle/io/input.h>
#include <sweepcircle/io/output.h>
#include <sweepcircle/io/poly.h>

#include "cli.h"
#include "domain.h"
#include "quality.h"

namespace sweepcircle {
namespace cli {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// A number option's value: a finite decimal (or hexadecimal float) number, else a usage error.
double option_number(const std::string& option, const std::string& text) {
  double d = 0;
  const char* b = text.data() + (!text.empty() && text[0] == '+');
  const auto r = std::from_chars(b, text.data() + text.size(), d);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(d))
    throw UsageError("triangulate", "option " + option + ": '" + text + "' is not a finite number");
  return d;
}

/// A count option's value: an integer from 0.
std::size_t option_count(const std::string& option, const std::string& text) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() ||
      v > std::numeric_limits<std::size_t>::max())
    throw UsageError("triangulate", "option " + option + ": '" + text + "' is not an integer from 0");
  return static_cast<std::size_t>(v);
}

std::string base_of(const std::string& path) {
  const std::size_t dot = path.rfind('.'), slash = path.rfind('/');
  return dot != std::string::npos && (slash == std::string::npos || dot > slash) ? path.substr(0, dot) : path;
}

}  // namespace

bool triangulate_domain(const io::PolyFile& f, const std::vector<Segment>& segments, const ConstrainedOptions& options,
                        const std::string& name, ConstrainedTriangulation& t) {
  // Failures name what and where, numbered as in the file: "FILE: segment I: ...",
  // "FILE: segments I and J: ...", "FILE: point I: ..." (parse errors: "FILE:LINE: ...").
  const auto number = [&](std::size_t i) { return std::to_string(i + static_cast<std::size_t>(f.first_index)); };
  try {
    t = triangulate_constrained(f.points.data(), f.points.size(), segments.data(), segments.size(), options);
  } catch (const SegmentError& e) {
    std::string where = e.second() == SegmentError::none ? "segment " + number(e.first())
                                                         : "segments " + number(e.first()) + " and " + number(e.second());
    std::string problem = e.problem();
    if (e.point() != SegmentError::none) problem += " (point " + number(e.point()) + ")";
    if (dynamic_cast<const SegmentCrossingError*>(&e)) problem += " (--split-crossings splits them)";
    std::fprintf(stderr, "sweepcircle: %s: %s: %s\n", name.c_str(), where.c_str(), problem.c_str());
    return false;
  } catch (const InvalidInputError& e) {  // a point's (as for any input), or too many points
    if (e.index() < f.points.size())
      std::fprintf(stderr, "sweepcircle: %s: point %s: %s\n", name.c_str(), number(e.index()).c_str(), e.what());
    else
      std::fprintf(stderr, "sweepcircle: %s: %s\n", name.c_str(), e.what());
    return false;
  }
  return true;
}

std::vector<Segment> segments_of(const io::PolyFile& f) {
  std::vector<Segment> segments;
  segments.reserve(f.segments.size());
  for (const io::PolySegment& s : f.segments) segments.push_back({s.a, s.b});
  return segments;
}

ConstrainedOptions domain_of(const io::PolyFile& f, DomainRule rule) {
  ConstrainedOptions options;
  options.domain = rule;
  options.holes = f.holes;
  for (const io::PolyRegion& r : f.regions) options.regions.push_back({r.point, r.attribute, r.max_area});
  return options;
}

int run_triangulate_poly(const Args& args) {
  std::string input, output, format_name;
  bool keep_hull = false, even_odd = false, edges = false, neighbors = false, check = false, split = false;
  bool stats = false, quiet = false, budget_given = false;
  QualityRequest quality;  // --min-angle, --max-area, --region-areas, --max-steiner, --no-boundary-steiner
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i], inline_value;
    bool has_inline = false;
    if (a.rfind("--", 0) == 0 && a.find('=') != std::string::npos) {  // --name=value
      inline_value = a.substr(a.find('=') + 1);
      a.resize(a.find('='));
      has_inline = true;
    }
    const auto value = [&]() -> std::string {
      if (has_inline) return inline_value;
      if (i + 1 >= args.size()) throw UsageError("triangulate", "option " + a + " needs a value");
      return args[++i];
    };
    const auto flag = [&]() {
      if (has_inline) throw UsageError("triangulate", "option " + a + " takes no value");
      return true;
    };
    if (a == "-o" || a == "--output") output = value();
    else if (a == "--format") format_name = value();
    else if (a == "-c" || a == "--keep-hull") keep_hull = flag();
    else if (a == "--even-odd") even_odd = flag();
    else if (a == "--split-crossings") split = flag();
    else if (a == "-e" || a == "--edges") edges = flag();
    else if (a == "-n" || a == "--neighbors") neighbors = flag();
    else if (a == "--verify") check = flag();
    else if (a == "--stats") stats = flag();
    else if (a == "--quiet") quiet = flag();
    else if (a == "--min-angle") {
      const std::string v = value();
      quality.angle = true;
      quality.min_angle = option_number(a, v);
      const std::string problem = min_angle_problem(quality.min_angle);
      if (!problem.empty()) throw UsageError("triangulate", "option " + a + " " + v + ": " + problem);
    } else if (a == "--max-area") {
      const std::string v = value();
      quality.fixed_area = true;
      quality.max_area = option_number(a, v);
      const std::string problem = max_area_problem(quality.max_area);
      if (!problem.empty()) throw UsageError("triangulate", "option " + a + " " + v + ": " + problem);
    } else if (a == "--region-areas") quality.region_areas = flag();
    else if (a == "--max-steiner") {
      quality.max_steiner = option_count(a, value());
      budget_given = true;
    } else if (a == "--no-boundary-steiner") quality.protect_boundary = flag();
    else if (!a.empty() && a[0] == '-') throw UsageError("triangulate", "unknown option '" + a + "' for a .poly input");
    else if (input.empty()) input = a;
    else throw UsageError("triangulate", "unexpected argument '" + a + "'");
  }
  if (!quality.refines() && (budget_given || quality.protect_boundary))
    throw UsageError("triangulate", std::string(budget_given ? "--max-steiner" : "--no-boundary-steiner") +
                                        " applies to a refinement: give --min-angle, --max-area or --region-areas too");
  io::MeshFormat format = io::MeshFormat::ele;
  try {
    if (!format_name.empty()) format = io::parse_mesh_format(format_name);
    else if (!output.empty()) io::mesh_format_from_name(output, format);  // as for points: -o x.svg draws
  } catch (const std::invalid_argument& e) {
    throw UsageError("triangulate", e.what());
  }
  if (output.empty()) output = io::replace_extension(input, io::extension(format));
  // Standard output has no base name for the files beside it.
  const bool to_stdout = output == "-";
  if (to_stdout && (edges || neighbors))
    throw UsageError("triangulate", std::string(edges ? "-e" : "-n") +
                                        " writes BASE." + (edges ? "edge" : "neigh") +
                                        " beside the output, and -o - has no BASE: give -o FILE");

  const Clock::time_point t_read = Clock::now();
  const io::PolyFile f = io::read_poly(input);
  const double seconds_read = seconds_since(t_read);
  const std::vector<Segment> segments = segments_of(f);
  ConstrainedOptions options =
      domain_of(f, even_odd ? DomainRule::even_odd : keep_hull ? DomainRule::convex_hull : DomainRule::remove_exterior);
  if (split) options.crossings = CrossingPolicy::split;
  const std::string base = base_of(output);
  if (!to_stdout) {  // never write onto the input (another name or a link to it counts)
    io::AtomicFile probe(output);
    if (probe.is(io::FileBytes(input).identity()))
      throw UsageError("triangulate", "the output '" + output + "' is the input " + io::display_name(input) +
                                          ": name another output with -o");
  }
  // BASE.node (written when vertices are added) must not replace the .node the input reads its
  // vertices from: the .poly would then read the refined vertices back.
  if (f.vertices_in_node) {
    const std::string node_input = base_of(input) + ".node";
    io::AtomicFile node_output(base + ".node");
    if (node_output.is(io::FileBytes(node_input).identity()))
      throw UsageError("triangulate", "the vertices written to '" + base + ".node' would replace '" +
                                          io::display_name(node_input) + "', which " + io::display_name(input) +
                                          " reads its vertices from: name another output with -o");
  }

  const std::string name = io::display_name(input);
  ConstrainedTriangulation t;
  const Clock::time_point t_tri = Clock::now();
  if (!triangulate_domain(f, segments, options, name, t)) return exit_error;
  const double seconds_triangulate = seconds_since(t_tri);
  const Clock::time_point t_refine = Clock::now();
  const RefineStats quality_stats = refine_domain(t, segments, options, quality);
  const double seconds_refine = quality.refines() ? seconds_since(t_refine) : 0;
  double seconds_verify = -1;
  if (check) {
    const Clock::time_point t_verify = Clock::now();
    const ConstrainedVerifyReport r = verify_constrained(t, segments.data(), segments.size(), options);
    if (!r.ok()) {
      std::fprintf(stderr, "sweepcircle: %s: the triangulation is NOT valid (nothing written):\n%s",
                   name.c_str(), r.summary().c_str());
      if (f.first_index != 0)
        std::fprintf(stderr, "(indices above are 0-based: segment s is segment s+%d of %s, point p its vertex p+%d)\n",
                     f.first_index, name.c_str(), f.first_index);
      return exit_invalid;
    }
    if (quality.refines()) {
      const std::string bad = check_quality(t, options, quality.options(), quality_stats);
      if (!bad.empty()) {
        std::fprintf(stderr, "sweepcircle: %s: the refined mesh misses its quality bounds (nothing written):\n%s",
                     name.c_str(), bad.c_str());
        return exit_invalid;
      }
    }
    seconds_verify = seconds_since(t_verify);
  }
  const bool added_vertices = t.vertices.size() > f.points.size();
  // A .ele names its vertices by number: added ones need BASE.node, which -o - cannot name. The
  // other formats carry every vertex's coordinates themselves.
  if (to_stdout && added_vertices && format == io::MeshFormat::ele)
    throw UsageError("triangulate", "the mesh has " + std::to_string(t.vertices.size() - f.points.size()) +
                                        " vertices " + name + " lacks, written to BASE.node beside the .ele, and -o - "
                                        "has no BASE: give -o FILE (or --format vtk, obj, off or svg)");
  const Clock::time_point t_write = Clock::now();

  const int first = f.first_index;
  {
    io::AtomicFile out(output);
    // Triangle -A: one attribute per triangle, its region's (0 outside every region); the
    // writers put it where each format can (io::MeshView::triangle_attribute).
    std::vector<double> attribute;
    if (!f.regions.empty()) {
      attribute.resize(t.triangle_count());
      for (std::size_t k = 0; k < t.triangle_count(); ++k)
        attribute[k] = t.region[k] == ConstrainedTriangulation::none ? 0.0 : options.regions[t.region[k]].attribute;
    }
    io::MeshView view;
    view.points = t.vertices.data();
    view.point_count = t.vertices.size();
    view.triangles = t.triangles.data();
    view.triangle_count = t.triangle_count();
    view.halfedges = t.halfedges.data();
    if (keep_hull) {
      view.hull = t.hull.data();
      view.hull_size = t.hull.size();
    }
    view.segment_of = t.segment_of.data();
    view.first_index = first;
    view.triangle_attribute = attribute.empty() ? nullptr : attribute.data();
    io::SvgOptions svg;
    svg.input_points = f.points.size();  // Steiner points (refinement, split crossings) in green
    io::write_mesh(out.sink(), view, format, svg);
    out.commit();
  }
  if (added_vertices && !to_stdout) {  // vertices the input lacks: the .node of all
    io::AtomicFile out(base + ".node");
    io::write_points(out.sink(), t.vertices.data(), t.vertices.size(), io::PointFormat::node, first, "");
    out.commit();
  }
  io::MeshView view;
  view.points = t.vertices.data();
  view.point_count = t.vertices.size();
  view.triangles = t.triangles.data();
  view.triangle_count = t.triangle_count();
  view.halfedges = t.halfedges.data();
  view.first_index = first;
  if (edges) {
    // A segment's marker from the file when it has one (non-zero), else 1 on the boundary, 0 inside.
    std::vector<long long> marker(t.halfedges.size());
    for (std::size_t e = 0; e < t.halfedges.size(); ++e) {
      const std::uint32_t g = t.segment_of[e];
      marker[e] = g != ConstrainedTriangulation::none && f.segment_markers && f.segments[g].marker != 0 ? f.segments[g].marker
                  : t.halfedges[e] == ConstrainedTriangulation::none                                     ? 1
                                                                                                          : 0;
    }
    io::AtomicFile out(base + ".edge");
    io::write_edge(out.sink(), view, marker.data());
    out.commit();
  }
  if (neighbors) {
    io::AtomicFile out(base + ".neigh");
    io::write_neigh(out.sink(), view);
    out.commit();
  }
  const double seconds_write = seconds_since(t_write);
  if (check) {
    std::printf("verified (exact): a valid constrained Delaunay triangulation, %zu triangles", t.triangle_count());
    if (quality.refines())
      std::printf("; quality bounds met by every triangle but the %zu reported", quality_stats.reported.size());
    std::printf("\n");
  }
  if (!quiet && !quality_stats.reported.empty())
    std::fprintf(stderr, "sweepcircle: note: %s: %zu triangles miss the bounds and cannot be fixed (%s)\n", name.c_str(),
                 quality_stats.reported.size(), reported_reasons(quality_stats).c_str());
  if (stats) {  // on stderr: standard output may carry the mesh (-o -)
    std::size_t subsegments = 0;
    for (std::size_t e = 0; e < t.halfedges.size(); ++e)
      subsegments += t.segment_of[e] != ConstrainedTriangulation::none &&
                     (t.halfedges[e] == ConstrainedTriangulation::none || t.halfedges[e] > e);
    std::fprintf(stderr, "%s: %zu triangles written to %s\n", name.c_str(), t.triangle_count(),
                 io::output_display_name(output).c_str());
    const auto row = [](const char* what, std::size_t v) { std::fprintf(stderr, "  %-38s %15zu\n", what, v); };
    const auto secs = [](const char* what, double v) { std::fprintf(stderr, "  %-38s %13.3f s\n", what, v); };
    std::fprintf(stderr, "  %-38s %15s\n", "statistics", "total");
    row("input vertices", f.points.size());
    row("input segments", f.segments.size());
    row("input holes", f.holes.size());
    row("input regions", f.regions.size());
    row("mesh vertices", t.vertices.size());
    row("mesh triangles", t.triangle_count());
    row("mesh subsegments", subsegments);
    print_quality_stats(stderr, quality_stats, quality.refines());
    secs("time: reading", seconds_read);
    secs("time: constrained triangulation", seconds_triangulate);
    secs("time: refinement", seconds_refine);
    if (seconds_verify >= 0) secs("time: exact verification", seconds_verify);
    secs("time: writing", seconds_write);
  }
  return exit_ok;
}

}  // namespace cli
}  // namespace sweepcircle
