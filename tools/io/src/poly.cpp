// SPDX-License-Identifier: MIT
// Triangle's .poly reader (see poly.h).
#include "sweepcircle/io/poly.h"

#include "sweepcircle/io/output.h"

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

namespace sweepcircle {
namespace io {

namespace {

/// Content lines of a buffer (comments from '#' and blank lines dropped), split into fields.
class Lines {
 public:
  Lines(std::string_view data, const std::string& name) : data_(data), name_(name) {}

  /// Moves to the next line with a field; false at the end.
  bool next() {
    while (pos_ < data_.size()) {
      const std::size_t nl = data_.find('\n', pos_);
      const std::size_t end = nl == std::string_view::npos ? data_.size() : nl;
      line_ = data_.substr(pos_, end - pos_);
      const std::size_t hash = line_.find('#');
      if (hash != std::string_view::npos) line_ = line_.substr(0, hash);
      pos_ = end + 1;
      ++number_;
      field_ = 0;
      skip();
      if (field_ < line_.size()) return true;
    }
    return false;
  }
  void require(const char* what) {
    if (!next()) throw FileError(name_, number_, std::string("unexpected end of file: expected ") + what);
  }
  bool has_field() {
    skip();
    return field_ < line_.size();
  }
  std::string_view token(const char* what) {
    if (!has_field()) fail(std::string("missing ") + what);
    const std::size_t start = field_;
    while (field_ < line_.size() && !blank(line_[field_])) ++field_;
    return line_.substr(start, field_ - start);
  }
  long long integer(const char* what) {
    const std::string_view t = token(what);
    long long v = 0;
    const char* b = t.data() + (t.size() > 1 && t[0] == '+');
    const auto r = std::from_chars(b, t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size())
      fail(std::string("malformed ") + what + " '" + std::string(t.substr(0, 32)) + "' (expected an integer)");
    return v;
  }
  double number(const char* what) {
    const std::string_view t = token(what);
    double v = 0;
    const char* b = t.data() + (t.size() > 1 && t[0] == '+');
    const auto r = std::from_chars(b, t.data() + t.size(), v);
    if (r.ec == std::errc::result_out_of_range && r.ptr == t.data() + t.size()) {
      v = std::strtod(std::string(t).c_str(), nullptr);  // underflow rounds as strtod does
      if (std::isinf(v)) fail(std::string("infinite ") + what + " '" + std::string(t.substr(0, 32)) + "'");
    } else if (r.ec != std::errc() || r.ptr != t.data() + t.size()) {
      fail(std::string("malformed ") + what + " '" + std::string(t.substr(0, 32)) + "'");
    }
    if (!std::isfinite(v)) fail(std::string("non-finite ") + what + " '" + std::string(t.substr(0, 32)) + "'");
    return v;
  }
  void end_of_line(const char* expected) {
    if (has_field()) fail(std::string("unexpected extra field (") + expected + ")");
  }
  [[noreturn]] void fail(const std::string& problem) const { throw FileError(name_, number_, problem); }
  std::size_t remaining() const { return data_.size() - std::min(pos_, data_.size()); }

 private:
  static bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || c == ','; }
  void skip() {
    while (field_ < line_.size() && blank(line_[field_])) ++field_;
  }
  std::string_view data_;
  const std::string& name_;
  std::size_t pos_ = 0, number_ = 0, field_ = 0;
  std::string_view line_;
};

/// A count from a header, bounded by what the rest of the file could hold (one line per item).
std::size_t count(Lines& in, const char* what, std::size_t bytes_per_item) {
  const long long c = in.integer(what);
  if (c < 0) in.fail(std::string("negative ") + what);
  if (static_cast<unsigned long long>(c) > in.remaining() / bytes_per_item + 1)
    in.fail(std::string(what) + " " + std::to_string(c) + " is more than the file holds");
  return static_cast<std::size_t>(c);
}

/// An item's index: consecutive from the first (0 or 1, taken from the first item when `first`
/// is negative).
void check_index(Lines& in, const char* what, long long& first, std::size_t k) {
  const long long i = in.integer(what);
  if (first < 0) {
    if (i != 0 && i != 1) in.fail(std::string("the first ") + what + " must be 0 or 1, not " + std::to_string(i));
    first = i;
  }
  if (i != first + static_cast<long long>(k))
    in.fail(std::string(what) + " " + std::to_string(i) + " out of sequence (expected " +
            std::to_string(first + static_cast<long long>(k)) + ")");
}

/// The vertex section (a .node): header and vertices into f; returns the header's count and
/// sets `first` from the first vertex.
/// `node`: missing attributes default to 0, as parse_node reads a .node.
std::size_t parse_vertices(Lines& in, PolyFile& f, long long& first, bool node = false) {
  in.require("the vertex header");
  const std::size_t nv = count(in, "vertex count", 4);
  long long dimension = 2, attributes = 0, markers = 0;
  if (in.has_field()) dimension = in.integer("dimension");
  if (in.has_field()) attributes = in.integer("attribute count");
  if (in.has_field()) markers = in.integer("boundary marker count");
  in.end_of_line("the header has 4 fields");
  if (dimension != 2) in.fail("dimension must be 2, not " + std::to_string(dimension));
  if (attributes < 0 || attributes > 1000) in.fail("bad attribute count " + std::to_string(attributes));
  if (markers != 0 && markers != 1) in.fail("boundary marker count must be 0 or 1, not " + std::to_string(markers));
  f.attribute_count = static_cast<std::size_t>(attributes);
  f.has_vertex_markers = markers == 1;
  for (std::size_t k = 0; k < nv; ++k) {
    in.require("a vertex");
    check_index(in, "vertex", first, k);
    const double x = in.number("x coordinate"), y = in.number("y coordinate");
    f.points.push_back({x, y});
    if (attributes > 0) {
      f.attributes.emplace_back();
      for (long long a = 0; a < attributes; ++a)
        f.attributes.back().push_back(node && !in.has_field() ? 0.0 : in.number("attribute"));
    }
    if (markers) f.vertex_markers.push_back(in.has_field() ? in.integer("boundary marker") : 0);
    in.end_of_line("more fields than the header announces");
  }
  return nv;
}

}  // namespace

PolyFile parse_poly(std::string_view data, const std::string& name, const PointSet* node) {
  Lines in(data, name);
  PolyFile f;
  long long first = -1;
  const std::size_t nv = parse_vertices(in, f, first);
  std::size_t points = nv;
  if (nv == 0) {
    f.vertices_in_node = true;
    if (node) {
      f.points = node->points;
      first = node->first_index;
    }
    points = f.points.size();
  }
  f.first_index = first < 0 ? 0 : static_cast<int>(first);

  in.require("the segment header");
  const std::size_t ns = count(in, "segment count", 4);
  long long seg_markers = 0;
  if (in.has_field()) seg_markers = in.integer("boundary marker count");
  in.end_of_line("the segment header has 2 fields");
  if (seg_markers != 0 && seg_markers != 1) in.fail("boundary marker count must be 0 or 1");
  f.segment_markers = seg_markers == 1;
  long long seg_first = -1;
  for (std::size_t k = 0; k < ns; ++k) {
    in.require("a segment");
    check_index(in, "segment", seg_first, k);
    std::uint32_t ends[2];
    for (std::uint32_t& e : ends) {
      const long long v = in.integer("segment endpoint") - f.first_index;
      if (v < 0 || (!(f.vertices_in_node && !node) && static_cast<std::size_t>(v) >= points))
        in.fail("segment endpoint " + std::to_string(v + f.first_index) + " is not a vertex (vertices " +
                std::to_string(f.first_index) + " to " + std::to_string(static_cast<long long>(points) + f.first_index - 1) + ")");
      if (v > 0xffffffffLL) in.fail("segment endpoint too large");
      e = static_cast<std::uint32_t>(v);
    }
    const long long marker = seg_markers && in.has_field() ? in.integer("boundary marker") : 0;
    in.end_of_line("more fields than the header announces");
    f.segments.push_back({ends[0], ends[1], marker});
  }

  in.require("the hole count");
  const std::size_t nh = count(in, "hole count", 4);
  in.end_of_line("the hole header has 1 field");
  long long hole_first = -1;
  for (std::size_t k = 0; k < nh; ++k) {
    in.require("a hole");
    check_index(in, "hole", hole_first, k);
    const double x = in.number("x coordinate"), y = in.number("y coordinate");
    in.end_of_line("a hole has 3 fields");
    f.holes.push_back({x, y});
  }

  if (in.next()) {  // optional regional attributes
    const std::size_t nr = count(in, "region count", 4);
    in.end_of_line("the region header has 1 field");
    long long region_first = -1;
    for (std::size_t k = 0; k < nr; ++k) {
      in.require("a region");
      check_index(in, "region", region_first, k);
      PolyRegion r{};
      r.point.x = in.number("x coordinate");
      r.point.y = in.number("y coordinate");
      r.attribute = in.number("regional attribute");
      r.max_area = in.has_field() ? in.number("maximum area") : -1;
      in.end_of_line("a region has 5 fields");
      f.regions.push_back(r);
    }
    if (in.next()) in.fail("unexpected content after the regions");
  }
  return f;
}

PolyFile read_poly(const std::string& path) {
  const std::string name = display_name(path);
  PolyFile f;
  {
    FileBytes bytes(path);
    f = parse_poly(bytes.view(), name);
    if (!f.vertices_in_node) return f;
  }
  std::string node_path = path;
  const std::size_t dot = node_path.rfind('.');
  const std::size_t slash = node_path.rfind('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) node_path.resize(dot);
  node_path += ".node";
  const PointSet node = read_points(node_path, PointFormat::node);  // the .node reader's checks
  const PolyFile vertices = read_node_vertices(node_path);          // and its attributes, markers
  FileBytes bytes(path);
  f = parse_poly(bytes.view(), name, &node);
  f.attributes = vertices.attributes;
  f.vertex_markers = vertices.vertex_markers;
  f.attribute_count = vertices.attribute_count;
  f.has_vertex_markers = vertices.has_vertex_markers;
  return f;
}

PolyFile parse_node_vertices(std::string_view data, const std::string& name) {
  Lines in(data, name);
  PolyFile f;
  long long first = -1;
  parse_vertices(in, f, first, true);
  f.first_index = first < 0 ? 0 : static_cast<int>(first);
  if (in.next()) in.fail("unexpected content after the vertices");
  return f;
}

PolyFile read_node_vertices(const std::string& path) {
  FileBytes bytes(path);
  return parse_node_vertices(bytes.view(), display_name(path));
}

namespace {
void put_comment_line(Sink& out, std::string_view comment) {
  if (comment.empty()) return;
  out.put("# ");
  for (char c : comment) out.put(c == '\n' ? ' ' : c);
  out.put('\n');
}

void put_vertex_header(Sink& out, std::size_t count, std::size_t attributes, bool markers) {
  out.put_uint(count);
  out.put(" 2 ");
  out.put_uint(attributes);
  out.put(markers ? " 1\n" : " 0\n");
}

std::size_t attribute_count_of(const PolyFile& f) {
  return f.attributes.empty() ? f.attribute_count : f.attributes.front().size();
}
}  // namespace

void write_node_vertices(Sink& out, const PolyFile& f, std::string_view comment) {
  put_comment_line(out, comment);
  const auto first = static_cast<std::uint64_t>(f.first_index);
  const std::size_t attributes = attribute_count_of(f);
  const bool markers = !f.vertex_markers.empty() || f.has_vertex_markers;
  put_vertex_header(out, f.points.size(), attributes, markers);
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    out.put_uint(i + first);
    out.put(' ');
    out.put_double(f.points[i].x);
    out.put(' ');
    out.put_double(f.points[i].y);
    for (std::size_t a = 0; a < attributes; ++a) {
      out.put(' ');
      out.put_double(i < f.attributes.size() && a < f.attributes[i].size() ? f.attributes[i][a] : 0.0);
    }
    if (markers) {
      out.put(' ');
      out.put_int(i < f.vertex_markers.size() ? f.vertex_markers[i] : 0);
    }
    out.put('\n');
  }
}

void write_poly(Sink& out, const PolyFile& f, std::string_view comment) {
  const auto first = static_cast<std::uint64_t>(f.first_index);
  if (f.vertices_in_node) {
    put_comment_line(out, comment);
    put_vertex_header(out, 0, attribute_count_of(f), !f.vertex_markers.empty() || f.has_vertex_markers);
  } else {
    write_node_vertices(out, f, comment);
  }
  out.put_uint(f.segments.size());
  out.put(f.segment_markers ? " 1\n" : " 0\n");
  for (std::size_t k = 0; k < f.segments.size(); ++k) {
    out.put_uint(k + first);
    out.put(' ');
    out.put_uint(f.segments[k].a + first);
    out.put(' ');
    out.put_uint(f.segments[k].b + first);
    if (f.segment_markers) {
      out.put(' ');
      out.put_int(f.segments[k].marker);
    }
    out.put('\n');
  }
  out.put_uint(f.holes.size());
  out.put('\n');
  for (std::size_t k = 0; k < f.holes.size(); ++k) {
    out.put_uint(k + first);
    out.put(' ');
    out.put_double(f.holes[k].x);
    out.put(' ');
    out.put_double(f.holes[k].y);
    out.put('\n');
  }
  if (f.regions.empty()) return;
  out.put_uint(f.regions.size());
  out.put('\n');
  for (std::size_t k = 0; k < f.regions.size(); ++k) {
    const PolyRegion& r = f.regions[k];
    out.put_uint(k + first);
    out.put(' ');
    out.put_double(r.point.x);
    out.put(' ');
    out.put_double(r.point.y);
    out.put(' ');
    out.put_double(r.attribute);
    out.put(' ');
    out.put_double(r.max_area);
    out.put('\n');
  }
}

}  // namespace io
}  // namespace sweepcircle
