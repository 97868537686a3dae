// SPDX-License-Identifier: MIT
// sweepcircle::io -- readers of point and triangle files (Triangle's .node/.ele, plain text x y,
// raw little-endian float64 pairs). They know nothing of the sweep: they produce plain arrays.
//
// Every parse_* function takes the whole file as a byte buffer plus the name to put in messages,
// and either returns the data or throws FileError(file, line, problem). They never read outside
// the buffer (it need not be NUL-terminated), never allocate more than the input can justify,
// and accept any bytes -- they are the fuzzing entry points.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <sweepcircle/types.h>

namespace sweepcircle {
namespace io {

/// A problem with a file: what() is "FILE:LINE: problem", or "FILE: problem" when line() is 0
/// (a file that cannot be opened or written, a binary file, a problem with the file as a whole).
class FileError : public std::runtime_error {
 public:
  FileError(std::string file, std::size_t line, std::string problem);
  const std::string& file() const noexcept { return file_; }
  std::size_t line() const noexcept { return line_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string problem_;
};

enum class PointFormat {
  node,  ///< Triangle's .node
  text,  ///< one "x y" pair per line, whitespace or comma separated, # comments
  bin,   ///< raw little-endian IEEE-754 float64 pairs x0 y0 x1 y1 ...
};

/// By file name: ".node" -> node, ".bin" -> bin, anything else -> text. "-" (stdin) -> node.
PointFormat point_format_from_name(std::string_view path);
/// "node", "text", "bin"; throws std::invalid_argument otherwise.
PointFormat parse_point_format(std::string_view name);

struct PointSet {
  std::vector<Point2> points;
  /// The number of the first vertex: the .node file's first index (0 or 1); 0 for text and bin.
  int first_index = 0;
};

/// Triangle's .node, read as Triangle reads it: a header "<#vertices> [<dimension> [<#attributes>
/// [<#boundary markers>]]]" (missing fields default to 2, 0, 0), then one line per vertex
/// "<index> <x> <y> [attributes...] [marker]" (missing attributes and marker default to 0);
/// '#' starts a comment anywhere; blank lines are skipped; the first index is 0 or 1.
/// Stricter than Triangle where Triangle silently misreads: every field must be a number, the
/// indices must run consecutively from the first, the vertex count must match the header, a line
/// may not carry more fields than the header announces, and coordinates must be finite.
PointSet parse_node(std::string_view data, const std::string& name);
/// One point per non-blank, non-comment line: exactly two finite numbers.
PointSet parse_text(std::string_view data, const std::string& name);
/// Raw pairs; the size must be a multiple of 16 bytes and every coordinate finite.
PointSet parse_bin(std::string_view data, const std::string& name);
PointSet parse_points(std::string_view data, const std::string& name, PointFormat format);

/// Triangles read from a .ele file, as 0-based indices into the points.
struct ElementSet {
  std::vector<std::uint32_t> triangles;  ///< three vertex indices per triangle
  int first_index = 0;                   ///< the .ele's own first element number (0 or 1)
};

/// Triangle's .ele: a header "<#triangles> [<nodes per triangle> [<#attributes>]]" (defaults 3,
/// 0; nodes per triangle 3 or 6, of which the first three are the corners), then
/// "<index> <v1> <v2> <v3> [<v4> <v5> <v6>] [attributes...]". Vertex numbers are taken relative
/// to `vertex_first_index` (the .node's first index); a number below it is an error, one past the
/// last point is left for the verifier to report. Same strictness as parse_node.
ElementSet parse_ele(std::string_view data, const std::string& name, int vertex_first_index);

/// Which file an open descriptor refers to (device and inode), whatever name reached it.
struct FileIdentity {
  bool known = false;
  std::uint64_t device = 0;
  std::uint64_t inode = 0;
};

/// A whole file's bytes: memory-mapped for regular files, read in one go otherwise (pipes,
/// stdin for "-"). Throws FileError(path, 0, reason) when it cannot be opened or read.
class FileBytes {
 public:
  explicit FileBytes(const std::string& path);
  ~FileBytes();
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  std::string_view view() const noexcept { return {data_, size_}; }
  /// Unmaps or frees the bytes now (the parsed points outlive them).
  void release() noexcept;
  /// The file read (for stdin: what standard input is), to refuse it as an output.
  const FileIdentity& identity() const noexcept { return identity_; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;
  std::string buffer_;
  FileIdentity identity_;
};

/// Reads `path` ("-" = standard input) in `format`; messages name the file as given ("stdin"
/// for "-").
PointSet read_points(const std::string& path, PointFormat format);
ElementSet read_elements(const std::string& path, int vertex_first_index);

/// The name used in messages for a path: "stdin" for "-".
std::string display_name(const std::string& path);

}  // namespace io
}  // namespace sweepcircle
