// SPDX-License-Identifier: MIT
// Fuzz target: the command-line tool's readers (sweepcircle::io::parse_node / parse_text /
// parse_bin / parse_ele, and Triangle's .poly and a .node with attributes and markers:
// parse_poly / parse_node_vertices). Any bytes must give a result or FileError -- never a crash,
// a read outside the buffer (ASan), another exception, or a result that breaks the documented
// contract; a .poly or .node that reads must also write back (write_poly / write_node_vertices)
// to a file that reads to the same PolyFile, coordinates bit for bit.
//
// Input: byte 0 chooses the reader (and for .ele the vertex first index 0 or 1); the rest is the
// file. The data is copied into an exactly-sized buffer without a terminating NUL, so ASan
// catches any read past the end.
#include <sweepcircle/io/input.h>
#include <sweepcircle/io/output.h>
#include <sweepcircle/io/poly.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

namespace {

[[noreturn]] void fail(const char* reader, const char* what, const std::string& detail) {
  std::fprintf(stderr, "sweepcircle fuzz: parsers: %s: %s: %s\n", reader, what, detail.c_str());
  std::fflush(stderr);
  std::abort();
}

bool all_finite(const std::vector<sweepcircle::Point2>& points) {
  for (const auto& p : points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  return true;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const sweepcircle::Point2& a, const sweepcircle::Point2& b) {
  return same_bits(a.x, b.x) && same_bits(a.y, b.y);
}

/// What parse_poly / parse_node_vertices promise of any PolyFile they return.
void check_poly(const char* reader, const sweepcircle::io::PolyFile& f, bool segments_checked) {
  if (!all_finite(f.points) || !all_finite(f.holes)) fail(reader, "accepted a non-finite coordinate", "");
  for (const auto& r : f.regions)
    if (!std::isfinite(r.point.x) || !std::isfinite(r.point.y) || !std::isfinite(r.attribute) || !std::isfinite(r.max_area))
      fail(reader, "accepted a non-finite region field", "");
  if (f.first_index != 0 && f.first_index != 1) fail(reader, "first_index out of range", std::to_string(f.first_index));
  if (!f.attributes.empty()) {
    if (f.attributes.size() != f.points.size()) fail(reader, "attribute rows differ from the vertex count", "");
    for (const auto& a : f.attributes)
      if (a.size() != f.attribute_count) fail(reader, "an attribute row differs from the header's count", "");
  }
  if (!f.vertex_markers.empty() && f.vertex_markers.size() != f.points.size())
    fail(reader, "vertex markers differ from the vertex count", "");
  if (segments_checked)
    for (const auto& s : f.segments)
      if (s.a >= f.points.size() || s.b >= f.points.size()) fail(reader, "segment endpoint out of range", "");
}

void check_same(const char* reader, const sweepcircle::io::PolyFile& a, const sweepcircle::io::PolyFile& b) {
  const auto differ = [reader](const char* what) { fail(reader, "written and read back differs", what); };
  if (a.points.size() != b.points.size()) differ("vertex count");
  for (std::size_t i = 0; i < a.points.size(); ++i)
    if (!same_bits(a.points[i], b.points[i])) differ("a vertex");
  if (a.attribute_count != b.attribute_count) differ("attribute count");
  if (a.attributes.size() != b.attributes.size()) differ("attribute rows");
  for (std::size_t i = 0; i < a.attributes.size(); ++i)
    for (std::size_t k = 0; k < a.attributes[i].size() && k < b.attributes[i].size(); ++k)
      if (!same_bits(a.attributes[i][k], b.attributes[i][k])) differ("an attribute");
  if (a.has_vertex_markers != b.has_vertex_markers || a.vertex_markers != b.vertex_markers) differ("vertex markers");
  if (a.segment_markers != b.segment_markers || a.segments.size() != b.segments.size()) differ("segment section");
  for (std::size_t k = 0; k < a.segments.size(); ++k)
    if (a.segments[k].a != b.segments[k].a || a.segments[k].b != b.segments[k].b || a.segments[k].marker != b.segments[k].marker)
      differ("a segment");
  if (a.holes.size() != b.holes.size()) differ("hole count");
  for (std::size_t k = 0; k < a.holes.size(); ++k)
    if (!same_bits(a.holes[k], b.holes[k])) differ("a hole");
  if (a.regions.size() != b.regions.size()) differ("region count");
  for (std::size_t k = 0; k < a.regions.size(); ++k)
    if (!same_bits(a.regions[k].point, b.regions[k].point) || !same_bits(a.regions[k].attribute, b.regions[k].attribute) ||
        !same_bits(a.regions[k].max_area, b.regions[k].max_area))
      differ("a region");
  if (a.first_index != b.first_index || a.vertices_in_node != b.vertices_in_node) differ("first index or vertex place");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace io = sweepcircle::io;
  if (size == 0) return 0;
  const int selector = data[0] % 7;
  const std::vector<char> file(data + 1, data + size);
  const std::string_view view(file.data(), file.size());
  static const char* const names[] = {"node", "text", "bin", "ele(0)", "ele(1)", "poly", "node(vertices)"};
  const char* reader = names[selector];
  const std::string name = "fuzz-input";
  try {
    if (selector <= 2) {
      const io::PointFormat format = selector == 0   ? io::PointFormat::node
                                     : selector == 1 ? io::PointFormat::text
                                                     : io::PointFormat::bin;
      const io::PointSet set = io::parse_points(view, name, format);
      if (!all_finite(set.points)) fail(reader, "accepted a non-finite coordinate", "");
      if (set.first_index != 0 && !(format == io::PointFormat::node && set.first_index == 1))
        fail(reader, "first_index out of range", std::to_string(set.first_index));
      if (format == io::PointFormat::bin) {
        // Raw pairs: exactly size / 16 points, bit for bit.
        if (set.points.size() * 16 != view.size()) fail(reader, "wrong point count", "");
        if (!set.points.empty() && std::memcmp(set.points.data(), view.data(), view.size()) != 0)
          fail(reader, "points differ from the bytes", "");
      }
    } else if (selector >= 5) {
      const bool poly = selector == 5;
      const io::PolyFile f = poly ? io::parse_poly(view, name) : io::parse_node_vertices(view, name);
      check_poly(reader, f, !f.vertices_in_node);
      io::Sink out;
      if (poly) io::write_poly(out, f, "fuzz");
      else io::write_node_vertices(out, f, "fuzz");
      try {
        const io::PolyFile back = poly ? io::parse_poly(out.str(), name) : io::parse_node_vertices(out.str(), name);
        check_same(reader, f, back);
      } catch (const io::FileError& e) {
        fail(reader, "what it wrote does not read back", e.what());
      }
    } else {
      const int vertex_first_index = selector - 3;
      const io::ElementSet set = io::parse_ele(view, name, vertex_first_index);
      if (set.triangles.size() % 3 != 0) fail(reader, "triangle array not a multiple of 3", "");
      if (set.first_index != 0 && set.first_index != 1)
        fail(reader, "first_index out of range", std::to_string(set.first_index));
    }
  } catch (const io::FileError& e) {
    // The documented error: "FILE:LINE: problem" or "FILE: problem", naming our file.
    if (e.file() != name || std::string(e.what()).rfind(name + ":", 0) != 0 || e.problem().empty())
      fail(reader, "malformed FileError", e.what());
  } catch (const std::exception& e) {
    fail(reader, "unexpected exception", e.what());
  }
  return 0;
}
