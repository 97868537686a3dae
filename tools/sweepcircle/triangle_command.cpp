// SPDX-License-Identifier: MIT
// `sweepcircle triangle [-switches] INPUT`: a drop-in for Triangle's command line (its switches
// that matter, its input files, its output names and file contents), on top of the constrained
// triangulation and the refinement. What differs from Triangle is in tools/README.md.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <sweepcircle/constrained.h>
#include <sweepcircle/io/output.h>
#include <sweepcircle/io/poly.h>
#include <sweepcircle/refinement.h>

#include "cli.h"
#include "domain.h"
#include "quality.h"

namespace sweepcircle {
namespace cli {

const char* const triangle_help =
    "Usage: sweepcircle triangle [-switches] INPUT\n"
    "\n"
    "Triangle's command line: INPUT.node (points) or INPUT.poly (a domain, with -p; a name\n"
    "ending in .poly implies -p). Switches are letters, one argument or several (-pq30a0.1,\n"
    "-p -q), numbers glued to their letter:\n"
    "  -p        read INPUT.poly: the constrained Delaunay triangulation of its segments, the\n"
    "            exterior and holes removed (write INPUT.1.poly too)\n"
    "  -q[ANGLE] quality mesh: no angle below ANGLE degrees (default 20; terminates up to 20.7,\n"
    "            in practice up to ~33; at most 60)\n"
    "  -a[AREA]  no triangle larger than AREA; -a alone: each region's maximum area from the .poly\n"
    "  -A        each triangle's regional attribute as an attribute column of the .ele\n"
    "  -c        keep the convex hull (do not remove the exterior)\n"
    "  -e        write INPUT.1.edge          -n  write INPUT.1.neigh\n"
    "  -z        number everything from 0 (else from the input's first index)\n"
    "  -Y        no Steiner points on the boundary\n"
    "  -S[N]     at most N Steiner points (-S alone: none); the triangles then left are reported\n"
    "  -Q        quiet                       -V  verbose: the quality statistics\n"
    "Outputs: INPUT.1.node, INPUT.1.ele (and .poly, .edge, .neigh); an input X.1.poly gives\n"
    "X.2.*. Every file is written completely or not at all.\n"
    "Not supported (an error, exit status 2, never ignored): r D s i F l C o2 u j X B P N E I O v\n"
    "g YY and any other letter.\n";

namespace {

[[noreturn]] void usage(const std::string& what) { throw UsageError("triangle", what); }

/// Why a Triangle switch is refused and what to use instead.
std::string unsupported(char c) {
  switch (c) {
    case 'r': return "-r (refine a previous mesh) is not supported: mesh the .poly or .node again with the new -q/-a";
    case 'D': return "-D (conforming Delaunay) is not supported: the output is constrained Delaunay; -q makes it well-shaped";
    case 's': return "-s (split segments instead of a constrained triangulation) is not supported: drop it";
    case 'i':
    case 'F':
    case 'l': return std::string("-") + c + " (choice of algorithm) is not supported: sweepcircle always sweeps a circle; drop it";
    case 'C': return "-C (consistency check) is not supported: use 'sweepcircle triangulate INPUT.poly --verify'";
    case 'o': return "-o2 (second-order triangles) is not supported";
    case 'u': return "-u (a user-defined triunsuitable()) is not supported: use -a, or per-region areas with -a";
    case 'j': return "-j (jettison unused vertices) is not supported: every input vertex is in the output";
    case 'X': return "-X (no exact arithmetic) is not supported: sweepcircle is always exact; drop it";
    case 'B': return "-B (no boundary markers) is not supported: the files always have markers; ignore the column";
    case 'P':
    case 'N':
    case 'E': return std::string("-") + c + " (do not write a file) is not supported: every output is written; delete what you do not need";
    case 'I': return "-I (no iteration numbers) is not supported: the outputs are named INPUT.1.*";
    case 'O': return "-O (ignore holes) is not supported: remove the holes from the .poly";
    case 'v': return "-v (Voronoi diagram) is not supported";
    case 'g': return "-g (.off output) is not supported: use 'sweepcircle triangulate INPUT --format off'";
    case 'h': return "-h is not a switch here: use 'sweepcircle triangle --help'";
    default: break;
  }
  const unsigned char u = static_cast<unsigned char>(c);
  const std::string shown = u >= 0x20 && u < 0x7f ? std::string(1, c) : "\\x" + std::to_string(u);
  return "unknown switch '" + shown + "'";
}

struct Switches {
  bool poly = false, attributes = false;
  bool convex_hull = false, edges = false, neighbors = false, zero = false;
  bool quiet = false, verbose = false;
  QualityRequest quality;  // -q -a -S -Y
  std::string input;
};

/// The number glued after a letter (digits and '.', as Triangle reads it), or "" if none.
std::string glued_number(const std::string& a, std::size_t& j) {
  std::string s;
  while (j + 1 < a.size() && ((a[j + 1] >= '0' && a[j + 1] <= '9') || a[j + 1] == '.')) s += a[++j];
  return s;
}

double to_number(const std::string& s, char letter) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v))
    usage(std::string("bad number '") + s + "' after -" + letter);
  return v;
}

Switches parse(const Args& args) {
  Switches w;
  for (const std::string& a : args) {
    if (a.size() < 2 || a[0] != '-') {
      if (!w.input.empty()) usage("more than one input: '" + w.input + "' and '" + a + "'");
      w.input = a;
      continue;
    }
    for (std::size_t j = 1; j < a.size(); ++j) {
      const char c = a[j];
      switch (c) {
        case 'p': w.poly = true; break;
        case 'A': w.attributes = true; break;
        case 'c': w.convex_hull = true; break;
        case 'e': w.edges = true; break;
        case 'n': w.neighbors = true; break;
        case 'z': w.zero = true; break;
        case 'Q': w.quiet = true; break;
        case 'V': w.verbose = true; break;
        case 'Y':
          if (w.quality.protect_boundary)
            usage("-YY (no Steiner points on any segment) is not supported: -Y protects the boundary only");
          w.quality.protect_boundary = true;
          break;
        case 'q': {
          w.quality.angle = true;
          const std::string s = glued_number(a, j);
          w.quality.min_angle = s.empty() ? 20 : to_number(s, 'q');
          const std::string problem = min_angle_problem(w.quality.min_angle);
          if (!problem.empty()) usage("-q" + s + ": " + problem);
          break;
        }
        case 'a': {
          const std::string s = glued_number(a, j);
          if (s.empty()) {
            w.quality.region_areas = true;
          } else {
            w.quality.fixed_area = true;
            w.quality.max_area = to_number(s, 'a');
            const std::string problem = max_area_problem(w.quality.max_area);
            if (!problem.empty()) usage("-a" + s + ": " + problem);
          }
          break;
        }
        case 'S': {  // Triangle's -S: the most Steiner points; -S alone: none
          const std::string s = glued_number(a, j);
          std::size_t n = 0;
          const auto r = std::from_chars(s.data(), s.data() + s.size(), n);
          if (!s.empty() && (r.ec != std::errc() || r.ptr != s.data() + s.size()))
            usage("bad number '" + s + "' after -S (the most Steiner points, an integer)");
          w.quality.max_steiner = n;
          break;
        }
        default: {
          usage(unsupported(c) + " (in '" + a + "')");
        }
      }
    }
  }
  if (w.input.empty()) usage("no input file (INPUT.node, or INPUT.poly with -p)");
  return w;
}

bool ends_with(const std::string& s, const char* tail) {
  const std::string t = tail;
  return s.size() > t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

/// Triangle's output name: "X" -> "X.1", "X.1" -> "X.2" (the iteration number after the last dot).
std::string output_base(const std::string& base) {
  const std::size_t slash = base.rfind('/');
  const std::size_t dot = base.rfind('.');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash) && dot + 1 < base.size() &&
      dot > (slash == std::string::npos ? 0 : slash + 1)) {
    const std::string digits = base.substr(dot + 1);
    if (digits.size() <= 9 && digits.find_first_not_of("0123456789") == std::string::npos)
      return base.substr(0, dot + 1) + std::to_string(std::stol(digits) + 1);
  }
  return base + ".1";
}

/// The triangles of a mesh by grid cell (each in every cell its bounding box meets), to find
/// the one containing a point in about constant time.
class Locator {
 public:
  explicit Locator(const ConstrainedTriangulation& m) : m_(m) {
    const std::size_t T = m.triangle_count();
    if (T == 0) return;
    lo_ = hi_ = m.vertices[m.triangles[0]];
    for (const std::uint32_t v : m.triangles) {
      const Point2& q = m.vertices[v];
      lo_ = {std::min(lo_.x, q.x), std::min(lo_.y, q.y)};
      hi_ = {std::max(hi_.x, q.x), std::max(hi_.y, q.y)};
    }
    side_ = static_cast<std::size_t>(std::max(1.0, std::min(4096.0, std::ceil(std::sqrt(double(T))))));
    // Cell coordinates in long double: no overflow for extents near DBL_MAX.
    start_.assign(side_ * side_ + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
      for (std::uint32_t t = 0; t < T; ++t) {
        std::size_t x0 = side_, y0 = side_, x1 = 0, y1 = 0;
        for (int k = 0; k < 3; ++k) {
          const Point2& q = m.vertices[m.triangles[3 * t + k]];
          x0 = std::min(x0, cell(q.x, lo_.x, hi_.x));
          x1 = std::max(x1, cell(q.x, lo_.x, hi_.x));
          y0 = std::min(y0, cell(q.y, lo_.y, hi_.y));
          y1 = std::max(y1, cell(q.y, lo_.y, hi_.y));
        }
        for (std::size_t y = y0; y <= y1; ++y)
          for (std::size_t x = x0; x <= x1; ++x) {
            if (pass == 0) ++start_[y * side_ + x + 1];
            else items_[fill[y * side_ + x]++] = t;
          }
      }
      if (pass == 0) {
        for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        items_.resize(start_.back());
      }
    }
  }

  /// A triangle containing p (closed), or none.
  std::uint32_t find(const Point2& p) const {
    if (start_.empty() || !(p.x >= lo_.x && p.x <= hi_.x && p.y >= lo_.y && p.y <= hi_.y))
      return ConstrainedTriangulation::none;
    const std::size_t c = cell(p.y, lo_.y, hi_.y) * side_ + cell(p.x, lo_.x, hi_.x);
    for (std::size_t k = start_[c]; k < start_[c + 1]; ++k)
      if (contains(items_[k], p)) return items_[k];
    return ConstrainedTriangulation::none;
  }

 private:
  std::size_t cell(double v, double lo, double hi) const {
    const long double f = (static_cast<long double>(v) - lo) / (static_cast<long double>(hi) - lo);
    if (!(f > 0)) return 0;
    return std::min(side_ - 1, static_cast<std::size_t>(f * static_cast<long double>(side_)));
  }
  bool contains(std::uint32_t t, const Point2& p) const {
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t e = 3 * t + k;
      if (AdaptiveKernel::orient2d(m_.vertices[m_.triangles[e]], m_.vertices[m_.triangles[ConstrainedTriangulation::next(e)]],
                                   p) == Sign::negative)
        return false;
    }
    return true;
  }

  const ConstrainedTriangulation& m_;
  Point2 lo_{}, hi_{};
  std::size_t side_ = 0;
  std::vector<std::size_t> start_;
  std::vector<std::uint32_t> items_;
};

/// `out` = the attributes at p interpolated linearly in the triangle of `m` (located by
/// `where`) containing it; left as they are when none contains it.
void interpolate_inside(const ConstrainedTriangulation& m, const Locator& where,
                        const std::vector<std::vector<double>>& attributes, const Point2& p, std::vector<double>& out) {
  const std::uint32_t t = where.find(p);
  if (t == ConstrainedTriangulation::none) return;
  using L = long double;
  const std::uint32_t i[3] = {m.triangles[3 * t], m.triangles[3 * t + 1], m.triangles[3 * t + 2]};
  const auto cross = [](const Point2& a, const Point2& b, const Point2& c) {
    return (L(b.x) - a.x) * (L(c.y) - a.y) - (L(b.y) - a.y) * (L(c.x) - a.x);
  };
  const Point2 &a = m.vertices[i[0]], &b = m.vertices[i[1]], &c = m.vertices[i[2]];
  const L whole = cross(a, b, c);
  if (!(whole > 0)) return;
  const L w[3] = {cross(p, b, c) / whole, cross(a, p, c) / whole, cross(a, b, p) / whole};
  for (std::size_t k = 0; k < out.size(); ++k) {
    L sum = 0;
    for (int j = 0; j < 3; ++j)
      if (i[j] < attributes.size() && k < attributes[i[j]].size()) sum += w[j] * attributes[i[j]][k];
    out[k] = static_cast<double>(sum);
  }
}

}  // namespace

int run_triangle(const Args& args) {
  const Switches w = parse(args);
  std::string base = w.input;
  bool poly = w.poly;
  if (ends_with(base, ".node")) {
    base.resize(base.size() - 5);
  } else if (ends_with(base, ".poly")) {
    base.resize(base.size() - 5);
    poly = true;  // as Triangle: the name implies -p
  } else if (ends_with(base, ".ele") || ends_with(base, ".area")) {
    usage("a .ele or .area input is Triangle's -r (refine a previous mesh), which is not supported");
  }
  const std::string input = base + (poly ? ".poly" : ".node");
  const std::string name = io::display_name(input);
  if (!w.quiet) std::printf("Opening %s.\n", name.c_str());
  const io::PolyFile f = poly ? io::read_poly(input) : io::read_node_vertices(input);

  const std::vector<Segment> segments = segments_of(f);
  ConstrainedOptions domain =
      domain_of(f, poly && !w.convex_hull ? DomainRule::remove_exterior : DomainRule::convex_hull);
  if (!poly) {  // a .node: no holes, no regions (none are read; said for clarity)
    domain.holes.clear();
    domain.regions.clear();
  }
  ConstrainedTriangulation t;
  if (!triangulate_domain(f, segments, domain, name, t)) return exit_error;

  const bool refined = w.quality.refines();
  const bool interpolate = refined && !f.attributes.empty() && !f.attributes.front().empty();
  const ConstrainedTriangulation before = interpolate ? t : ConstrainedTriangulation{};
  const RefineStats stats = refine_domain(t, segments, domain, w.quality);

  // Markers as Triangle gives them: an edge on a segment with a non-zero marker has it, else an
  // edge on the boundary (outer or of a hole) has 1, else 0. A vertex keeps its own non-zero
  // marker, else takes the marker of the first segment (in file order) it lies on with a non-zero
  // one, else 1 on the boundary, else 0 (Steiner points likewise).
  constexpr std::uint32_t none = ConstrainedTriangulation::none;
  const std::size_t halfedges = t.halfedges.size();
  std::vector<long long> edge_marker(halfedges);
  for (std::size_t e = 0; e < halfedges; ++e) {
    const std::uint32_t g = t.segment_of[e];
    edge_marker[e] = g != none && f.segment_markers && f.segments[g].marker != 0 ? f.segments[g].marker
                     : t.halfedges[e] == none                                     ? 1
                                                                                  : 0;
  }
  const std::size_t n_in = f.points.size(), nv = t.vertices.size();
  std::vector<long long> vertex_marker(nv, 0);
  std::vector<std::uint32_t> segment_at(nv, none);  // a segment the vertex lies on (the first)
  for (std::size_t v = 0; v < n_in && v < f.vertex_markers.size(); ++v) vertex_marker[v] = f.vertex_markers[v];
  for (std::size_t e = 0; e < halfedges; ++e) {
    const std::uint32_t g = t.segment_of[e];
    if (g == none) continue;
    for (const std::uint32_t v : {t.triangles[e], t.triangles[ConstrainedTriangulation::next(static_cast<std::uint32_t>(e))]})
      if (segment_at[v] == none || g < segment_at[v]) segment_at[v] = g;
  }
  std::vector<long long> from_segment(nv, 0);
  for (std::size_t e = 0; e < halfedges; ++e) {
    const std::uint32_t g = t.segment_of[e];
    if (g == none || !f.segment_markers || f.segments[g].marker == 0) continue;
    for (const std::uint32_t v : {t.triangles[e], t.triangles[ConstrainedTriangulation::next(static_cast<std::uint32_t>(e))]})
      if (from_segment[v] == 0 || g == segment_at[v]) from_segment[v] = f.segments[g].marker;
  }
  std::vector<bool> on_boundary(nv, false);
  for (std::size_t e = 0; e < halfedges; ++e)
    if (t.halfedges[e] == none) {
      on_boundary[t.triangles[e]] = true;
      on_boundary[t.triangles[ConstrainedTriangulation::next(static_cast<std::uint32_t>(e))]] = true;
    }
  for (std::size_t v = 0; v < nv; ++v)
    if (vertex_marker[v] == 0) vertex_marker[v] = from_segment[v] != 0 ? from_segment[v] : on_boundary[v] ? 1 : 0;

  // The .node: every vertex; input vertices with their attributes, Steiner points on a segment
  // with the attributes interpolated along it (as Triangle), other Steiner points linearly in
  // the triangle of the mesh before refinement that contains them.
  const int first = w.zero ? 0 : f.first_index;
  io::PolyFile node;
  node.points = t.vertices;
  node.first_index = first;
  node.attribute_count = f.attributes.empty() ? f.attribute_count : f.attributes.front().size();
  node.has_vertex_markers = true;
  node.vertex_markers = vertex_marker;
  if (node.attribute_count > 0) {
    node.attributes.assign(nv, std::vector<double>(node.attribute_count, 0.0));
    const Locator where(before);
    for (std::size_t v = 0; v < n_in && v < f.attributes.size(); ++v) node.attributes[v] = f.attributes[v];
    for (std::size_t v = n_in; v < nv; ++v) {
      const std::uint32_t g = segment_at[v];
      if (g == none) {
        if (interpolate) interpolate_inside(before, where, f.attributes, t.vertices[v], node.attributes[v]);
        continue;
      }
      const Point2 &a = f.points[f.segments[g].a], &b = f.points[f.segments[g].b], &p = t.vertices[v];
      const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
      const double s = len2 > 0 ? std::min(1.0, std::max(0.0, ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2)) : 0.0;
      for (std::size_t k = 0; k < node.attribute_count; ++k)
        node.attributes[v][k] = (1 - s) * f.attributes[f.segments[g].a][k] + s * f.attributes[f.segments[g].b][k];
    }
  }

  std::vector<double> attribute;
  if (w.attributes) {
    attribute.resize(t.triangle_count());
    for (std::size_t k = 0; k < t.triangle_count(); ++k)
      attribute[k] = t.region[k] == none ? 0.0 : domain.regions[t.region[k]].attribute;
  }
  io::MeshView view;
  view.points = t.vertices.data();
  view.point_count = nv;
  view.triangles = t.triangles.data();
  view.triangle_count = t.triangle_count();
  view.halfedges = t.halfedges.data();
  view.segment_of = t.segment_of.data();
  view.first_index = first;
  view.triangle_attribute = attribute.empty() ? nullptr : attribute.data();

  // Every file is rendered in memory first, then each written atomically: an error (a bad input,
  // a segment problem) leaves no file behind, and no file is ever half-written.
  std::string command = "sweepcircle triangle";
  for (const std::string& a : args) command += " " + a;
  const std::string comment = "Generated by " + command;
  const std::string out = output_base(base);
  std::vector<std::pair<std::string, std::unique_ptr<io::Sink>>> files;
  const auto add = [&](const std::string& path) -> io::Sink& {
    files.emplace_back(path, std::make_unique<io::Sink>());
    return *files.back().second;
  };
  io::write_node_vertices(add(out + ".node"), node, comment);
  io::write_ele(add(out + ".ele"), view);
  if (poly) {  // Triangle's output .poly: the vertices are in the .node; the subsegments, holes, regions
    io::PolyFile p;
    p.vertices_in_node = true;
    p.first_index = first;
    p.attribute_count = node.attribute_count;
    p.has_vertex_markers = true;
    p.segment_markers = true;
    for (std::size_t e = 0; e < halfedges; ++e) {
      if (t.segment_of[e] == none && t.halfedges[e] != none) continue;
      if (t.halfedges[e] != none && t.halfedges[e] < e) continue;
      p.segments.push_back({t.triangles[e], t.triangles[ConstrainedTriangulation::next(static_cast<std::uint32_t>(e))],
                            edge_marker[e]});
    }
    p.holes = f.holes;
    p.regions = f.regions;
    io::write_poly(add(out + ".poly"), p, comment);
  }
  if (w.edges) {
    io::write_edge(add(out + ".edge"), view, edge_marker.data());
  }
  if (w.neighbors) {
    io::write_neigh(add(out + ".neigh"), view);
  }

  if (w.verbose && !w.quiet) {
    std::size_t edges = 0, boundary = 0, subsegments = 0;
    for (std::size_t e = 0; e < halfedges; ++e) {
      if (t.halfedges[e] != none && t.halfedges[e] < e) continue;
      ++edges;
      boundary += t.halfedges[e] == none;
      subsegments += t.segment_of[e] != none || t.halfedges[e] == none;
    }
    std::printf("\nStatistics:\n\n  Input vertices: %zu\n", n_in);
    if (poly) std::printf("  Input segments: %zu\n  Input holes: %zu\n", f.segments.size(), f.holes.size());
    std::printf("\n  Mesh vertices: %zu\n  Mesh triangles: %zu\n  Mesh edges: %zu\n  Mesh boundary edges: %zu\n",
                nv, t.triangle_count(), edges, boundary);
    if (poly) std::printf("  Mesh subsegments (constrained edges): %zu\n", subsegments);
    std::printf("\nMesh quality statistics:\n\n%s\n", stats.summary().c_str());
  }
  if (!w.quiet && !stats.reported.empty())
    std::printf("Note: %zu triangles miss the bounds and cannot be fixed (%s).\n", stats.reported.size(),
                reported_reasons(stats).c_str());

  for (auto& file : files) {
    if (!w.quiet) std::printf("Writing %s.\n", file.first.c_str());
    io::AtomicFile dest(file.first);
    dest.sink().put(file.second->str());
    dest.commit();
  }
  return exit_ok;
}

}  // namespace cli
}  // namespace sweepcircle
