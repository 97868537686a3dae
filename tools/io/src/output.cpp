// SPDX-License-Identifier: MIT
// Writers: numbers through std::to_chars into a 1 MiB buffer; files through a temporary + rename,
// devices and pipes directly.
#include <sweepcircle/io/output.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#include <csignal>
#include <fcntl.h>
#include <sys/stat.h>
#ifdef __linux__
#include <sys/statfs.h>
#endif
#include <unistd.h>

namespace sweepcircle {
namespace io {

// ---------------------------------------------------------------------------------------- Sink

void Sink::put_double(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  put(std::string_view(buf, static_cast<std::size_t>(r.ptr - buf)));
}

void Sink::put_fixed(double v, int decimals) {
  char buf[400];  // the largest finite double in fixed notation has 309 digits
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  put(std::string_view(buf, static_cast<std::size_t>(r.ptr - buf)));
}

void Sink::put_uint(std::uint64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  put(std::string_view(buf, static_cast<std::size_t>(r.ptr - buf)));
}

void Sink::put_int(long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  put(std::string_view(buf, static_cast<std::size_t>(r.ptr - buf)));
}

void Sink::flush() {
  if (fd_ < 0) return;
  const char* p = buffer_.data();
  std::size_t left = buffer_.size();
  while (left > 0) {
    const ssize_t put = ::write(fd_, p, left);
    if (put < 0) {
      if (errno == EINTR) continue;
      throw FileError(name_, 0, std::string("write failed: ") + std::strerror(errno));
    }
    p += put;
    left -= static_cast<std::size_t>(put);
  }
  buffer_.clear();
}

// ---------------------------------------------------------------------------------- AtomicFile

namespace {
// The temporary being written, for the signal handler (a plain pointer: handlers may only read
// lock-free atomics; the string it points to lives as long as the AtomicFile).
std::atomic<const char*> active_temporary{nullptr};

extern "C" void remove_temporary_and_die(int sig) {
  if (const char* path = active_temporary.load()) ::unlink(path);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}
}  // namespace

void remove_temporaries_on_signals() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) std::signal(sig, remove_temporary_and_die);
}

namespace {

std::string error_text(int e) { return std::strerror(e); }

/// "dir/" of "dir/name" ("" for a bare name): where a temporary beside `path` goes.
std::string directory_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

/// A pseudo file system whose "regular files" are kernel interfaces (/proc, /sys): no temporary
/// can be created there, and writing one means writing it through.
bool on_pseudo_file_system(const std::string& path) {
#ifdef __linux__
  struct statfs fs {};
  if (::statfs(path.c_str(), &fs) != 0) return false;
  constexpr long proc_magic = 0x9fa0, sysfs_magic = 0x62656572;  // <linux/magic.h>
  return static_cast<long>(fs.f_type) == proc_magic || static_cast<long>(fs.f_type) == sysfs_magic;
#else
  (void)path;
  return false;
#endif
}

/// Follows the symbolic links at the end of `path` (directory components need no resolving:
/// the rename goes through them). Sets `magic` when a link lives in /proc (/dev/stdout ->
/// /proc/self/fd/1 -> "pipe:[123]"): such a link names an open file, not a path to rename onto.
std::string resolve_links(const std::string& path, bool& magic) {
  std::string p = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    const std::string dir = directory_of(p);
    if (on_pseudo_file_system(dir.empty() ? "." : dir)) {
      magic = true;
      return path;
    }
    std::vector<char> buf(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 255) + 1);
    const ssize_t len = ::readlink(p.c_str(), buf.data(), buf.size());
    if (len < 0) throw FileError(path, 0, "cannot write: " + error_text(errno));
    if (static_cast<std::size_t>(len) >= buf.size()) throw FileError(path, 0, "cannot write: symbolic link changed");
    const std::string link(buf.data(), static_cast<std::size_t>(len));
    p = !link.empty() && link[0] == '/' ? link : dir + link;
  }
  throw FileError(path, 0, "cannot write: " + error_text(ELOOP));
}

/// The descriptor a name stands for (/dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N), or
/// -1: written through that descriptor, as a shell's redirection would, so `-o /dev/stdout`
/// works wherever `-o -` does (even when reopening its file would not be permitted).
int descriptor_named(const std::string& path) {
  if (path == "/dev/stdout") return STDOUT_FILENO;
  if (path == "/dev/stderr") return STDERR_FILENO;
  for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    const std::size_t n = std::strlen(prefix);
    if (path.compare(0, n, prefix) != 0 || path.size() == n || path.size() > n + 9) continue;
    int fd = 0;
    const auto r = std::from_chars(path.data() + n, path.data() + path.size(), fd);
    if (r.ec == std::errc() && r.ptr == path.data() + path.size()) return fd;
  }
  return -1;
}

}  // namespace

FileIdentity descriptor_identity(int fd) {
  FileIdentity id;
  struct stat st {};
  if (::fstat(fd, &st) != 0) return id;
  id.known = true;
  id.device = static_cast<std::uint64_t>(st.st_dev);
  id.inode = static_cast<std::uint64_t>(st.st_ino);
  return id;
}

std::string output_display_name(const std::string& path) { return path == "-" ? "stdout" : path; }

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (path_ == "-" || descriptor_named(path_) >= 0) {
    direct_ = true;
    return;
  }
  bool magic = false;
  target_ = resolve_links(path_, magic);
  const std::string base = target_.substr(directory_of(target_).size());
  if (base.empty() || base == "." || base == "..") throw FileError(path_, 0, "cannot write: not a file name");
  struct stat st {};
  const bool exists = ::stat(target_.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) throw FileError(path_, 0, "cannot write: is a directory");
  direct_ = magic || (exists && (!S_ISREG(st.st_mode) || on_pseudo_file_system(target_)));
  if (direct_) {
    // Fail before the work when it cannot be opened for writing (root passes; writing tells).
    if (::access(path_.c_str(), W_OK) != 0) throw FileError(path_, 0, "cannot write: " + error_text(errno));
    return;
  }
  // The temporary goes into the target's directory: it must exist and be writable.
  const std::string dir = directory_of(target_);
  if (::access(dir.empty() ? "." : dir.c_str(), W_OK | X_OK) != 0) {
    const int e = errno;
    // A writable file in a directory we may not write: replacing it safely is impossible, and
    // writing it in place could destroy it (a failed run), so refuse, saying why.
    throw FileError(path_, 0, "cannot write: " + error_text(e) +
                                  (exists && e == EACCES ? " (it is replaced through a new file in its directory)" : ""));
  }
}

void AtomicFile::open() {
  opened_ = true;
  if (path_ == "-") {
    sink_.attach(STDOUT_FILENO, "stdout");
    return;
  }
  if (const int named = descriptor_named(path_); named >= 0) {
    fd_ = ::fcntl(named, F_DUPFD_CLOEXEC, 0);
    if (fd_ < 0) throw FileError(path_, 0, "cannot write: " + error_text(errno));
    sink_.attach(fd_, path_);
    return;
  }
  if (direct_) {
    struct stat st {};
    // A regular file reached through another /proc link (/proc/PID/fd/N) is rewritten, as the
    // shell's '>' would; devices and FIFOs are not truncated.
    const bool regular = ::stat(path_.c_str(), &st) == 0 && S_ISREG(st.st_mode);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC | (regular ? O_TRUNC : 0));
    if (fd_ < 0) throw FileError(path_, 0, "cannot write: " + error_text(errno));
    sink_.attach(fd_, path_);
    return;
  }
  const std::string dir = directory_of(target_);
  temp_path_ = dir + "." + target_.substr(dir.size()) + ".tmp-XXXXXX";
  std::vector<char> name(temp_path_.begin(), temp_path_.end());
  name.push_back('\0');
  fd_ = ::mkstemp(name.data());
  if (fd_ < 0) {
    temp_path_.clear();
    throw FileError(path_, 0, "cannot write: " + error_text(errno));
  }
  temp_path_.assign(name.data());
  temp_path_c_ = std::move(name);
  active_temporary.store(temp_path_c_.data());
  sink_.attach(fd_, path_);
}

Sink& AtomicFile::sink() {
  if (!opened_) open();
  return sink_;
}

bool AtomicFile::is(const FileIdentity& id) const {
  if (!id.known) return false;
  struct stat st {};
  const int named = path_ == "-" ? STDOUT_FILENO : descriptor_named(path_);
  const bool found = named >= 0 ? ::fstat(named, &st) == 0 : ::stat(path_.c_str(), &st) == 0;
  return found && static_cast<std::uint64_t>(st.st_dev) == id.device &&
         static_cast<std::uint64_t>(st.st_ino) == id.inode;
}

void AtomicFile::commit() {
  sink();  // an empty output is still an output
  sink_.flush();
  if (path_ == "-") {
    committed_ = true;
    return;
  }
  if (direct_) {
    const int fd = fd_;
    fd_ = -1;
    committed_ = true;
    if (::close(fd) != 0) throw FileError(path_, 0, "write failed: " + error_text(errno));
    return;
  }
  // mkstemp makes the file 0600: give it the replaced file's permissions (and owner, when we
  // may), or those an ordinary create would.
  struct stat old {};
  mode_t mode;
  if (::stat(target_.c_str(), &old) == 0) {
    mode = old.st_mode & 07777;
    if (::fchown(fd_, old.st_uid, old.st_gid) != 0) {
      // Not permitted (not root): the file becomes ours, as any rewrite by us would make it.
    }
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  if (::fchmod(fd_, mode) != 0 || ::close(fd_) != 0) {
    const int e = errno;
    fd_ = -1;
    throw FileError(path_, 0, "write failed: " + error_text(e));
  }
  fd_ = -1;
  if (::rename(temp_path_.c_str(), target_.c_str()) != 0)
    throw FileError(path_, 0, "cannot write: " + error_text(errno));
  committed_ = true;
  active_temporary.store(nullptr);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_path_.empty()) ::unlink(temp_path_.c_str());
  if (!temp_path_c_.empty() && active_temporary.load() == temp_path_c_.data()) active_temporary.store(nullptr);
}

// ----------------------------------------------------------------------------- formats, names

namespace {
constexpr std::pair<MeshFormat, const char*> mesh_formats[] = {
    {MeshFormat::ele, "ele"}, {MeshFormat::off, "off"}, {MeshFormat::obj, "obj"},
    {MeshFormat::vtk, "vtk"}, {MeshFormat::svg, "svg"},
};
constexpr std::uint32_t none = MeshView::none;
}  // namespace

MeshFormat parse_mesh_format(std::string_view name) {
  for (const auto& [format, n] : mesh_formats)
    if (name == n) return format;
  throw std::invalid_argument("unknown output format '" + std::string(name) +
                              "' (known: ele, off, obj, vtk, svg)");
}

const char* extension(MeshFormat format) noexcept {
  switch (format) {
    case MeshFormat::ele: return ".ele";
    case MeshFormat::off: return ".off";
    case MeshFormat::obj: return ".obj";
    case MeshFormat::vtk: return ".vtk";
    case MeshFormat::svg: return ".svg";
  }
  return "";
}

bool mesh_format_from_name(std::string_view path, MeshFormat& format) {
  const std::size_t dot = path.rfind('.');
  const std::size_t slash = path.rfind('/');
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return false;
  const std::string_view ext = path.substr(dot + 1);
  for (const auto& [f, n] : mesh_formats)
    if (ext == n) {
      format = f;
      return true;
    }
  return false;
}

std::string replace_extension(const std::string& path, std::string_view ext) {
  const std::size_t slash = path.rfind('/');
  const std::size_t base = slash == std::string::npos ? 0 : slash + 1;
  const std::size_t dot = path.rfind('.');
  const bool has_ext = dot != std::string::npos && dot > base;  // ".hidden" has none
  return (has_ext ? path.substr(0, dot) : path) + std::string(ext);
}

// ------------------------------------------------------------------------------- mesh writers

void write_ele(Sink& out, const MeshView& m) {
  out.put_uint(m.triangle_count);
  out.put(m.triangle_attribute ? " 3 1\n" : " 3 0\n");
  const auto first = static_cast<std::uint64_t>(m.first_index);
  for (std::size_t t = 0; t < m.triangle_count; ++t) {
    out.put_uint(t + first);
    for (int k = 0; k < 3; ++k) {
      out.put(' ');
      out.put_uint(m.triangles[3 * t + k] + first);
    }
    if (m.triangle_attribute) {
      out.put(' ');
      out.put_double(m.triangle_attribute[t]);
    }
    out.put('\n');
  }
}

void write_edge(Sink& out, const MeshView& m, const long long* halfedge_marker) {
  const std::size_t n = 3 * m.triangle_count;
  std::size_t count = 0;
  for (std::size_t e = 0; e < n; ++e) count += m.halfedges[e] == none || m.halfedges[e] > e;
  out.put_uint(count);
  out.put(halfedge_marker ? " 1\n" : " 0\n");
  const auto first = static_cast<std::uint64_t>(m.first_index);
  std::uint64_t k = 0;
  for (std::size_t e = 0; e < n; ++e) {
    if (m.halfedges[e] != none && m.halfedges[e] < e) continue;
    out.put_uint(k++ + first);
    out.put(' ');
    out.put_uint(m.triangles[e] + first);
    out.put(' ');
    out.put_uint(m.triangles[MeshView::next(e)] + first);
    if (halfedge_marker) {
      out.put(' ');
      out.put_int(halfedge_marker[e]);
    }
    out.put('\n');
  }
}

void write_neigh(Sink& out, const MeshView& m) {
  const auto first = static_cast<std::uint64_t>(m.first_index);
  out.put_uint(m.triangle_count);
  out.put(" 3\n");
  for (std::size_t t = 0; t < m.triangle_count; ++t) {
    out.put_uint(t + first);
    for (std::size_t j = 0; j < 3; ++j) {  // neighbour j is opposite corner j
      const std::uint32_t o = m.halfedges[3 * t + (j + 1) % 3];
      out.put(' ');
      if (o == none) out.put_int(-1);
      else out.put_uint(o / 3 + first);
    }
    out.put('\n');
  }
}

namespace {
void put_xyz(Sink& out, const Point2& p) {
  out.put_double(p.x);
  out.put(' ');
  out.put_double(p.y);
  out.put(" 0\n");
}
}  // namespace

/// One line per triangle: `tag v1 v2 v3`, vertex indices shifted by `first` (OFF and VTK
/// number from 0 with tag "3"; OBJ from 1 with tag "f").
/// `run_label`, when given and the mesh has triangle attributes, is written before each run of
/// triangles with the same attribute, followed by the attribute and a newline.
static void put_faces(Sink& out, const MeshView& m, char tag, std::uint64_t first,
                      const char* run_label = nullptr) {
  for (std::size_t t = 0; t < m.triangle_count; ++t) {
    if (run_label && m.triangle_attribute &&
        (t == 0 || !(m.triangle_attribute[t] == m.triangle_attribute[t - 1]))) {
      out.put(run_label);
      out.put_double(m.triangle_attribute[t]);
      out.put('\n');
    }
    out.put(tag);
    for (int k = 0; k < 3; ++k) {
      out.put(' ');
      out.put_uint(std::uint64_t(m.triangles[3 * t + k]) + first);
    }
    out.put('\n');
  }
}

void write_off(Sink& out, const MeshView& m) {
  out.put("OFF\n");
  out.put_uint(m.point_count);
  out.put(' ');
  out.put_uint(m.triangle_count);
  out.put(" 0\n");
  for (std::size_t i = 0; i < m.point_count; ++i) put_xyz(out, m.points[i]);
  put_faces(out, m, '3', 0, "# region ");
}

void write_obj(Sink& out, const MeshView& m) {
  out.put("# sweepcircle Delaunay triangulation: ");
  out.put_uint(m.point_count);
  out.put(" vertices, ");
  out.put_uint(m.triangle_count);
  out.put(" triangles\n");
  for (std::size_t i = 0; i < m.point_count; ++i) {
    out.put("v ");
    put_xyz(out, m.points[i]);
  }
  put_faces(out, m, 'f', 1, "g region_");
}

void write_vtk(Sink& out, const MeshView& m) {
  out.put("# vtk DataFile Version 3.0\nsweepcircle Delaunay triangulation\nASCII\n"
          "DATASET UNSTRUCTURED_GRID\nPOINTS ");
  out.put_uint(m.point_count);
  out.put(" double\n");
  for (std::size_t i = 0; i < m.point_count; ++i) put_xyz(out, m.points[i]);
  out.put("CELLS ");
  out.put_uint(m.triangle_count);
  out.put(' ');
  out.put_uint(4 * std::uint64_t(m.triangle_count));
  out.put('\n');
  put_faces(out, m, '3', 0);
  out.put("CELL_TYPES ");
  out.put_uint(m.triangle_count);
  out.put('\n');
  for (std::size_t t = 0; t < m.triangle_count; ++t) out.put("5\n");  // VTK_TRIANGLE
  if (m.triangle_attribute) {
    out.put("CELL_DATA ");
    out.put_uint(m.triangle_count);
    out.put("\nSCALARS region double 1\nLOOKUP_TABLE default\n");
    for (std::size_t t = 0; t < m.triangle_count; ++t) {
      out.put_double(m.triangle_attribute[t]);
      out.put('\n');
    }
  }
}

void write_svg(Sink& out, const MeshView& m, const SvgOptions& options) {
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  for (std::size_t i = 0; i < m.point_count; ++i) {
    min_x = std::min(min_x, m.points[i].x);
    max_x = std::max(max_x, m.points[i].x);
    min_y = std::min(min_y, m.points[i].y);
    max_y = std::max(max_y, m.points[i].y);
  }
  if (m.point_count == 0) min_x = min_y = max_x = max_y = 0;
  // The picture frame, computed without overflow or underflow at any scale (the SVG must hold
  // no inf, and distinct points must stay apart): offsets from the minimum are halved first when
  // the box is wider than the largest double, then divided by the span in two exact steps, a
  // power of two (ldexp) and a number in [1, 2).
  const int halve = std::isfinite(max_x - min_x) && std::isfinite(max_y - min_y) ? 0 : -1;
  const auto offset = [halve](double v, double lo) { return std::ldexp(v, halve) - std::ldexp(lo, halve); };
  const double span_x = offset(max_x, min_x), span_y = offset(max_y, min_y);
  const double span = std::max(span_x, span_y);
  const int span_exp = span > 0 ? std::ilogb(span) : 0;  // one point: any unit
  const double unit = span > 0 ? std::ldexp(span, -span_exp) : 1;
  const auto fraction = [&](double d) { return std::ldexp(d, -span_exp) / unit; };  // of the span
  const double margin = 12, caption = 24;
  const double w = std::max(1.0, fraction(span_x) * options.width);
  const double h = std::max(1.0, fraction(span_y) * options.width);
  const auto px = [&](const Point2& p) { return margin + fraction(offset(p.x, min_x)) * options.width; };
  const auto py = [&](const Point2& p) { return margin + fraction(offset(max_y, p.y)) * options.width; };  // y up
  const auto put_xy = [&](const Point2& p) {
    out.put_fixed(px(p), 2);
    out.put(' ');
    out.put_fixed(py(p), 2);
  };

  const bool omitted = m.point_count > options.max_points;
  const double total_w = w + 2 * margin, total_h = h + 2 * margin + caption;
  out.put("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"");
  out.put_fixed(total_w, 0);
  out.put("\" height=\"");
  out.put_fixed(total_h, 0);
  out.put("\" viewBox=\"0 0 ");
  out.put_fixed(total_w, 2);
  out.put(' ');
  out.put_fixed(total_h, 2);
  out.put("\">\n<title>sweepcircle Delaunay triangulation</title>\n"
          "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n");

  // Each undirected edge once: from its half-edge with the larger twin, or the hull half-edge.
  std::size_t edge_count = 0;
  if (!omitted && m.triangle_count > 0) {
    out.put("<path fill=\"none\" stroke=\"#4a7ab5\" stroke-width=\"");
    out.put_fixed(std::clamp(2.0 * options.width / std::sqrt(double(m.point_count) + 1) / 20, 0.2, 1.2), 2);
    out.put("\" stroke-linecap=\"round\" d=\"");
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
    if (!m.halfedges) {
      edges.reserve(3 * m.triangle_count);
      for (std::size_t e = 0; e < 3 * m.triangle_count; ++e) {
        const std::uint32_t a = m.triangles[e], b = m.triangles[MeshView::next(e)];
        edges.emplace_back(std::min(a, b), std::max(a, b));
      }
      std::sort(edges.begin(), edges.end());
      edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    }
    const auto segment = [&](std::uint32_t a, std::uint32_t b) {
      if (a >= m.point_count || b >= m.point_count) return;
      out.put('M');
      put_xy(m.points[a]);
      out.put('L');
      put_xy(m.points[b]);
      ++edge_count;
    };
    if (m.halfedges) {
      for (std::size_t e = 0; e < 3 * m.triangle_count; ++e)
        if (m.halfedges[e] == none || m.halfedges[e] < e)
          segment(m.triangles[e], m.triangles[MeshView::next(e)]);
    } else {
      for (const auto& [a, b] : edges) segment(a, b);
    }
    out.put("\"/>\n");
  }
  if (!omitted && m.segment_of) {  // constraints in their own colour, each edge once
    out.put("<path fill=\"none\" stroke=\"#e67e22\" stroke-width=\"1.5\" stroke-linecap=\"round\" d=\"");
    for (std::size_t e = 0; e < 3 * m.triangle_count; ++e) {
      const std::uint32_t twin = m.halfedges ? m.halfedges[e] : none;
      if (m.segment_of[e] == none || (twin != none && twin < e)) continue;
      const std::uint32_t a = m.triangles[e], b = m.triangles[MeshView::next(e)];
      if (a >= m.point_count || b >= m.point_count) continue;
      out.put('M');
      put_xy(m.points[a]);
      out.put('L');
      put_xy(m.points[b]);
    }
    out.put("\"/>\n");
  }
  if (m.hull_size > 0) {
    out.put("<polygon fill=\"none\" stroke=\"#c0392b\" stroke-width=\"1.5\" stroke-linejoin=\"round\" points=\"");
    for (std::size_t i = 0; i < m.hull_size; ++i) {
      if (m.hull[i] >= m.point_count) continue;
      if (i) out.put(' ');
      put_xy(m.points[m.hull[i]]);
    }
    out.put("\"/>\n");
  }
  const std::size_t inputs = std::min(m.point_count, options.input_points);
  if (!omitted && m.point_count > 0) {
    // Zero-length round-capped segments: one small path instead of n circle elements; the
    // input points in black, then the Steiner points (if any) in green, drawn over the edges.
    const double dot = std::clamp(options.width / std::sqrt(double(m.point_count)) / 6, 1.0, 6.0);
    const auto dots = [&](const char* colour, std::size_t from, std::size_t to) {
      out.put("<path fill=\"none\" stroke=\"");
      out.put(colour);
      out.put("\" stroke-linecap=\"round\" stroke-width=\"");
      out.put_fixed(dot, 2);
      out.put("\" d=\"");
      for (std::size_t i = from; i < to; ++i) {
        out.put('M');
        put_xy(m.points[i]);
        out.put("h0");
      }
      out.put("\"/>\n");
    };
    if (inputs > 0) dots("#1b1b1b", 0, inputs);
    if (inputs < m.point_count) dots("#27ae60", inputs, m.point_count);
  }
  out.put("<text x=\"");
  out.put_fixed(margin, 0);
  out.put("\" y=\"");
  out.put_fixed(total_h - 8, 2);
  out.put("\" font-family=\"sans-serif\" font-size=\"14\" fill=\"#333\">");
  out.put_uint(m.point_count);
  if (inputs < m.point_count) {
    out.put(" points (");
    out.put_uint(m.point_count - inputs);
    out.put(" Steiner), ");
  } else {
    out.put(" points, ");
  }
  out.put_uint(m.triangle_count);
  out.put(" triangles, ");
  out.put_uint(m.hull_size);
  out.put(" hull vertices");
  if (omitted) {
    out.put(" -- edges and points omitted (more than ");
    out.put_uint(options.max_points);
    out.put(" points); hull shown");
  }
  out.put("</text>\n</svg>\n");
}

void write_mesh(Sink& out, const MeshView& mesh, MeshFormat format, const SvgOptions& svg) {
  switch (format) {
    case MeshFormat::ele: return write_ele(out, mesh);
    case MeshFormat::off: return write_off(out, mesh);
    case MeshFormat::obj: return write_obj(out, mesh);
    case MeshFormat::vtk: return write_vtk(out, mesh);
    case MeshFormat::svg: return write_svg(out, mesh, svg);
  }
}

// ----------------------------------------------------------------------------- point writers

namespace {
void put_comment(Sink& out, std::string_view comment) {
  if (comment.empty()) return;
  out.put("# ");
  for (char c : comment) out.put(c == '\n' ? ' ' : c);
  out.put('\n');
}
}  // namespace

void write_node(Sink& out, const Point2* points, std::size_t n, int first_index, std::string_view comment) {
  put_comment(out, comment);
  out.put_uint(n);
  out.put(" 2 0 0\n");
  for (std::size_t i = 0; i < n; ++i) {
    out.put_uint(i + static_cast<std::uint64_t>(first_index));
    out.put(' ');
    out.put_double(points[i].x);
    out.put(' ');
    out.put_double(points[i].y);
    out.put('\n');
  }
}

void write_text(Sink& out, const Point2* points, std::size_t n, std::string_view comment) {
  put_comment(out, comment);
  for (std::size_t i = 0; i < n; ++i) {
    out.put_double(points[i].x);
    out.put(' ');
    out.put_double(points[i].y);
    out.put('\n');
  }
}

void write_bin(Sink& out, const Point2* points, std::size_t n) {
  unsigned char bytes[16];
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t bits[2];
    std::memcpy(&bits[0], &points[i].x, 8);
    std::memcpy(&bits[1], &points[i].y, 8);
    for (int k = 0; k < 16; ++k) bytes[k] = static_cast<unsigned char>(bits[k / 8] >> (8 * (k % 8)));
    out.put(std::string_view(reinterpret_cast<const char*>(bytes), 16));  // little-endian always
  }
}

void write_points(Sink& out, const Point2* points, std::size_t n, PointFormat format, int first_index,
                  std::string_view comment) {
  switch (format) {
    case PointFormat::node: return write_node(out, points, n, first_index, comment);
    case PointFormat::text: return write_text(out, points, n, comment);
    case PointFormat::bin: return write_bin(out, points, n);
  }
}

}  // namespace io
}  // namespace sweepcircle
