// SPDX-License-Identifier: MIT
// sweepcircle::io -- writers of points (.node, text, bin) and triangulations (.ele, OFF, OBJ,
// legacy VTK, SVG), and files that appear complete or not at all.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <sweepcircle/io/input.h>
#include <sweepcircle/types.h>

namespace sweepcircle {
namespace io {

/// Buffered output to a file descriptor (flushed every MiB) or, default-constructed, to memory.
/// Write failures throw FileError(name, 0, ...).
class Sink {
 public:
  Sink() = default;
  Sink(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}
  /// From now on, flush into `fd` (messages name `name`).
  void attach(int fd, std::string name) {
    fd_ = fd;
    name_ = std::move(name);
  }
  Sink(const Sink&) = delete;
  Sink& operator=(const Sink&) = delete;

  void put(std::string_view s) {
    buffer_.append(s.data(), s.size());
    if (fd_ >= 0 && buffer_.size() >= (std::size_t(1) << 20)) flush();
  }
  void put(char c) { buffer_.push_back(c); }
  /// The shortest decimal form that reads back to exactly the same double.
  void put_double(double v);
  /// Fixed-point with `decimals` digits after the point (for pictures).
  void put_fixed(double v, int decimals);
  void put_uint(std::uint64_t v);
  void put_int(long long v);
  /// Writes what is buffered to the descriptor (no-op in memory).
  void flush();
  /// In memory: everything written so far.
  const std::string& str() const noexcept { return buffer_; }

 private:
  int fd_ = -1;
  std::string name_;
  std::string buffer_;
};

/// Where a program's output goes, such that writing can never destroy anything:
/// - "-" is standard output;
/// - an ordinary file, or a path that does not exist yet, is replaced atomically: the bytes go to
///   a temporary beside the target (same directory, so the rename is atomic), which commit()
///   renames onto it with the old file's permissions; destroyed without commit() -- an error, an
///   exception -- the temporary is removed and the old file is untouched;
/// - a symbolic link is followed to its target (the link stays a link);
/// - a device, FIFO, socket, or a file of /proc or /sys is written through directly
///   (/dev/null, /dev/stdout, a pipe; /dev/full fails with "No space left on device").
/// The constructor only checks (a directory, a missing or unwritable directory fail at once);
/// nothing is created or opened until sink() is first called, so a run that fails or is killed
/// before it writes leaves no temporary behind. Errors are FileError(path, 0, ...).
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  /// Opens the destination (creates the temporary) on the first call.
  Sink& sink();
  /// Flushes; renames the temporary onto the target (ordinary files) or closes the descriptor.
  void commit();
  /// Whether the destination is the file `id` already (found by device and inode, so another
  /// name, a symbolic or a hard link to it counts): a program refuses to write onto its input.
  bool is(const FileIdentity& id) const;
  /// True when the bytes are written through directly (standard output, devices, FIFOs...).
  bool direct() const noexcept { return direct_; }

 private:
  void open();

  std::string path_;    // as given, for messages
  std::string target_;  // path_ with symbolic links resolved: what the temporary is renamed onto
  std::string temp_path_;
  std::vector<char> temp_path_c_;  // what the signal handler unlinks
  bool direct_ = false;
  bool opened_ = false;
  int fd_ = -1;
  Sink sink_;
  bool committed_ = false;
};

/// What an open descriptor refers to (e.g. to tell whether an output is standard output).
FileIdentity descriptor_identity(int fd);

/// The name used in messages for an output path: "stdout" for "-".
std::string output_display_name(const std::string& path);

/// For programs: on SIGINT, SIGTERM, SIGHUP or SIGPIPE, remove the temporary of the AtomicFile
/// being written (if any), then die of the signal as usual. (One process-wide slot: the program
/// writes one file at a time.)
void remove_temporaries_on_signals();

enum class MeshFormat { ele, off, obj, vtk, svg };

/// "ele", "off", "obj", "vtk", "svg"; throws std::invalid_argument otherwise.
MeshFormat parse_mesh_format(std::string_view name);
/// ".ele", ".off", ...
const char* extension(MeshFormat format) noexcept;
/// The format named by a path's extension, if it names one.
bool mesh_format_from_name(std::string_view path, MeshFormat& format);
/// `path` with its extension (if any, after the last '/') replaced by `ext`.
std::string replace_extension(const std::string& path, std::string_view ext);

/// A triangulation as plain arrays; the writers know nothing of how it was made.
struct MeshView {
  /// The "no twin" value of halfedges (Triangulation::none; the io library needs only this).
  static constexpr std::uint32_t none = 0xffffffffu;
  /// Half-edge e runs from triangles[e] to triangles[next(e)] (Triangulation::next).
  static constexpr std::size_t next(std::size_t e) noexcept { return e % 3 == 2 ? e - 2 : e + 1; }

  const Point2* points = nullptr;
  std::size_t point_count = 0;
  const std::uint32_t* triangles = nullptr;  ///< 3 per triangle, counter-clockwise, 0-based
  std::size_t triangle_count = 0;
  const std::uint32_t* halfedges = nullptr;  ///< optional twins (or none)
  const std::uint32_t* hull = nullptr;       ///< optional boundary cycle (for SVG)
  std::size_t hull_size = 0;
  int first_index = 0;  ///< .ele numbering: the .node input's first index
  const std::uint32_t* segment_of = nullptr;  ///< optional: per half-edge, its constraint or none (SVG)
  /// Optional: one number per triangle, its region's attribute (Triangle's regional attribute,
  /// 0 for a triangle in no region, as Triangle's -A gives it). Written as each format can:
  /// .ele an attribute column ("<#triangles> 3 1"), VTK CELL_DATA scalars named "region", OBJ a
  /// group "g region_<attribute>" before each run of faces with the same attribute, OFF (which
  /// has no per-face field but colours) a comment "# region <attribute>" before each such run.
  const double* triangle_attribute = nullptr;
};

struct SvgOptions {
  /// Above this many points the picture shows the hull only and says what it omitted.
  std::size_t max_points = 100000;
  double width = 1000;  ///< pixels of the longer side of the bounding box
  /// Points from this index on are Steiner points (added by refinement or split crossings):
  /// drawn in their own colour (green, after the input's black ones, in a path of their own) and
  /// counted in the caption ("N points (K Steiner), ..."). Default: every point is an input point.
  std::size_t input_points = static_cast<std::size_t>(-1);
};

/// "<#triangles> 3 0", then "<index> <v1> <v2> <v3>", all numbered from first_index (with
/// triangle_attribute: "<#triangles> 3 1" and the attribute after the vertices).
void write_ele(Sink& out, const MeshView& mesh);
/// Triangle's .edge: "<#edges> <1|0>", then "<index> <a> <b> [<marker>]" for every edge once
/// (the half-edge e with halfedges[e] none or > e), numbered from first_index; the marker column
/// is halfedge_marker[e] when that array (one per half-edge) is given. Needs mesh.halfedges.
void write_edge(Sink& out, const MeshView& mesh, const long long* halfedge_marker);
/// Triangle's .neigh: "<#triangles> 3", then "<index> <n1> <n2> <n3>", neighbour j opposite
/// corner j, -1 where there is none (whatever first_index). Needs mesh.halfedges.
void write_neigh(Sink& out, const MeshView& mesh);
/// OFF: vertices as "x y 0", faces "3 a b c" (0-based).
void write_off(Sink& out, const MeshView& mesh);
/// Wavefront OBJ: "v x y 0", "f a b c" (1-based, as OBJ requires).
void write_obj(Sink& out, const MeshView& mesh);
/// Legacy VTK unstructured grid (ASCII), VTK_TRIANGLE cells; opens in ParaView.
void write_vtk(Sink& out, const MeshView& mesh);
/// SVG picture: edges, points, hull, a caption with the counts (and what was omitted).
void write_svg(Sink& out, const MeshView& mesh, const SvgOptions& options = {});
void write_mesh(Sink& out, const MeshView& mesh, MeshFormat format, const SvgOptions& svg = {});

/// Points as a .node ("<n> 2 0 0", then "<index> <x> <y>" from first_index), with an optional
/// '#' comment line first. Coordinates are written so they read back to the same doubles.
void write_node(Sink& out, const Point2* points, std::size_t n, int first_index,
                std::string_view comment = {});
void write_text(Sink& out, const Point2* points, std::size_t n, std::string_view comment = {});
void write_bin(Sink& out, const Point2* points, std::size_t n);
void write_points(Sink& out, const Point2* points, std::size_t n, PointFormat format,
                  int first_index = 0, std::string_view comment = {});

}  // namespace io
}  // namespace sweepcircle
