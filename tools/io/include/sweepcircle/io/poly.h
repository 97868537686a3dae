// SPDX-License-Identifier: MIT
// sweepcircle::io -- Triangle's .poly (a planar straight-line graph: vertices, segments, holes,
// regional attributes), read into plain arrays; knows nothing of the triangulation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <sweepcircle/types.h>

#include "input.h"  // FileError, PointSet

namespace sweepcircle {
namespace io {

struct PolySegment {
  std::uint32_t a, b;  ///< 0-based vertex indices
  long long marker;    ///< boundary marker (0 when the file has none)
};

struct PolyRegion {
  Point2 point;
  double attribute;
  double max_area;  ///< negative or 0: none
};

struct PolyFile {
  std::vector<Point2> points;
  std::vector<std::vector<double>> attributes;  ///< per vertex (empty when the file has none)
  std::vector<long long> vertex_markers;        ///< per vertex (empty when the file has none)
  std::size_t attribute_count = 0;              ///< the header's attribute count
  bool has_vertex_markers = false;              ///< the header's marker count was 1
  std::vector<PolySegment> segments;
  bool segment_markers = false;                 ///< whether the file gave segment markers
  std::vector<Point2> holes;
  std::vector<PolyRegion> regions;
  int first_index = 0;  ///< the first vertex number (0 or 1); segments are stored 0-based
  /// The vertex count was 0: the vertices are in the .node beside the file (read_poly reads it).
  bool vertices_in_node = false;
};

/// Triangle's .poly: "<#vertices> <dimension> <#attributes> <#boundary markers>", the vertices
/// as in a .node (or none, when the count is 0: they are in FILE.node), then "<#segments>
/// <#boundary markers>" and "<index> <a> <b> [marker]", then "<#holes>" and "<index> <x> <y>",
/// then optionally "<#regions>" and "<index> <x> <y> <attribute> <max area>". '#' comments,
/// blank lines skipped; indices consecutive from the first (0 or 1). Errors: FileError with the
/// line. `node`: the vertices to use when the count is 0 (segments are checked against them).
PolyFile parse_poly(std::string_view data, const std::string& name, const PointSet* node = nullptr);

/// Reads `path`; when its vertex count is 0, the .node with the same base name beside it
/// (its vertices, attributes and markers; vertices_in_node stays true).
PolyFile read_poly(const std::string& path);

/// A .node read as a .poly's vertex section (attributes and markers kept, which parse_node drops):
/// points, attributes, vertex_markers, first_index; no segments. The header's fields must all
/// be there as in a .poly ("<#vertices> 2 <#attributes> <#markers>", trailing fields may be
/// omitted; missing attributes and markers on a vertex line are 0, as parse_node) and nothing may
/// follow the vertices.
PolyFile parse_node_vertices(std::string_view data, const std::string& name);
PolyFile read_node_vertices(const std::string& path);

class Sink;

/// Writes `f` as the .poly that parse_poly reads back to the same PolyFile (coordinates exactly,
/// numbered from f.first_index; vertex attributes and markers, segment markers and the region
/// section when `f` has them), after an optional '#' comment line. When f.vertices_in_node, the
/// vertex count is 0 and no vertex is written (they go to the .node beside it, as Triangle's
/// output .poly); otherwise the vertices are in the file.
void write_poly(Sink& out, const PolyFile& f, std::string_view comment = {});

/// The vertex section alone: a .node with f's attributes and vertex markers (Triangle's
/// "<#vertices> 2 <#attributes> <0|1>", then "<index> <x> <y> [attributes] [marker]").
void write_node_vertices(Sink& out, const PolyFile& f, std::string_view comment = {});

}  // namespace io
}  // namespace sweepcircle
