// SPDX-License-Identifier: MIT
// Readers: a line scanner over a byte buffer, std::from_chars for numbers (no iostreams, no
// locale, no copies), errors as FileError with the line number.
#include <sweepcircle/io/input.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace sweepcircle {
namespace io {

FileError::FileError(std::string file, std::size_t line, std::string problem)
    : std::runtime_error(file + (line ? ":" + std::to_string(line) : std::string()) + ": " + problem),
      file_(std::move(file)),
      line_(line),
      problem_(std::move(problem)) {}

namespace {

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

/// A field quoted for a message: up to the next separator (blanks; commas too when they
/// separate fields), at most 32 characters, non-printable bytes as \xHH.
std::string quoted(const char* p, const char* end, bool commas = true) {
  std::string out = "'";
  const char* stop = p;
  while (stop < end && !is_blank(*stop) && *stop != '\n' && !(commas && *stop == ',') && *stop != '#') ++stop;
  bool cut = stop - p > 32;
  if (cut) stop = p + 32;
  for (; p < stop; ++p) {
    const auto c = static_cast<unsigned char>(*p);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  return out + (cut ? "...'" : "'");
}

/// Walks a buffer line by line. Within a line, fields are separated by blanks (and commas when
/// `commas`), and '#' ends the line's content.
class Scanner {
 public:
  Scanner(std::string_view data, const std::string& name, bool commas)
      : p_(data.data()), end_(data.data() + data.size()), name_(name), commas_(commas) {
    // A UTF-8 byte order mark (as some Windows editors write) is no content.
    if (data.size() >= 3 && data.compare(0, 3, "\xef\xbb\xbf") == 0) p_ += 3;
  }

  /// Moves to the next line with content; false at the end of the buffer. (No search for the
  /// line's end up front: the fields stop at '\n', which saves a pass over the bytes.)
  bool next_content_line() {
    for (;;) {
      if (started_) {
        if (p_ < end_ && *p_ != '\n') {
          const void* nl = std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_));
          p_ = nl ? static_cast<const char*>(nl) : end_;
        }
        if (p_ >= end_) return false;
        if (++p_ >= end_) return false;  // a final newline: stay on the last line for messages
      }
      started_ = true;
      ++line_;
      if (has_field()) return true;
      if (p_ >= end_) return false;
    }
  }

  /// Skips separators (and a comment); true if a field starts here, not the end of the line.
  bool has_field() {
    while (p_ < end_ && (is_blank(*p_) || (commas_ && *p_ == ','))) ++p_;
    if (p_ < end_ && *p_ == '#') {
      const void* nl = std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_));
      p_ = nl ? static_cast<const char*>(nl) : end_;
    }
    return p_ < end_ && *p_ != '\n';
  }

  /// A number; `coordinate`: one whose nonzero literal may not silently become 0 (see below).
  double number(const char* what, bool coordinate = false) {
    if (!has_field()) fail(std::string("missing ") + what);
    const char* start = p_;
    const char* q = p_;
    if (*q == '+' && q + 1 < end_ && *(q + 1) != '-' && *(q + 1) != '+') ++q;  // from_chars refuses '+'
    double v = 0;
    std::from_chars_result r{};
    const bool negative = q < end_ && *q == '-';
    const char* digits = q + (negative ? 1 : 0);
    if (end_ - digits > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X') &&
        (std::isxdigit(static_cast<unsigned char>(digits[2])) || digits[2] == '.')) {
      // Hexadecimal floats (as strtod and printf("%a") know them) round-trip exactly.
      r = std::from_chars(digits + 2, end_, v, std::chars_format::hex);
      if (negative) v = -v;
    } else {
      r = std::from_chars(q, end_, v);
    }
    if (r.ec == std::errc::result_out_of_range && at_separator(r.ptr)) {
      v = out_of_range_value(start, r.ptr, what, coordinate);
    } else if (r.ec != std::errc() || !at_separator(r.ptr)) {
      malformed(what, start, "");
    }
    p_ = r.ptr;
    return v;
  }

  /// "malformed WHAT 'field'", naming the whole field, and saying why when a comma is in it.
  [[noreturn]] void malformed(const char* what, const char* start, const std::string& expected) const {
    std::string problem = std::string("malformed ") + what + " " + quoted(start, end_, commas_);
    const char* stop = start;
    while (stop < end_ && !is_blank(*stop) && *stop != '\n' && *stop != '#') ++stop;
    if (!commas_ && std::memchr(start, ',', static_cast<std::size_t>(stop - start)) != nullptr)
      fail(problem + " (fields are separated by blanks, not commas, in this format)");
    fail(problem + expected);
  }

  double coordinate(const char* what) {
    if (!has_field()) fail(std::string("missing ") + what);
    const char* start = p_;
    const double v = number(what, true);
    if (std::isnan(v)) fail(std::string("NaN ") + what + " " + quoted(start, end_, commas_));
    if (std::isinf(v)) fail(std::string("infinite ") + what + " " + quoted(start, end_, commas_));
    return v;
  }

  long long integer(const char* what) {
    if (!has_field()) fail(std::string("missing ") + what);
    const char* start = p_;
    const char* q = p_;
    if (*q == '+' && q + 1 < end_ && *(q + 1) != '-' && *(q + 1) != '+') ++q;
    long long v = 0;
    const auto r = std::from_chars(q, end_, v);
    if (r.ec == std::errc::result_out_of_range) fail(std::string(what) + " too large " + quoted(start, end_, commas_));
    if (r.ec != std::errc() || !at_separator(r.ptr)) malformed(what, start, " (expected an integer)");
    p_ = r.ptr;
    return v;
  }

  /// Nothing but separators or a comment may follow on this line.
  void end_of_line(const std::string& expected) {
    if (has_field()) fail("unexpected extra field " + quoted(p_, end_, commas_) + " (" + expected + ")");
  }

  [[noreturn]] void fail(const std::string& problem) const { throw FileError(name_, line_, problem); }
  std::size_t line() const noexcept { return line_; }
  /// Bytes from the current position to the end (to bound reservations by what the input holds).
  std::size_t remaining() const noexcept { return static_cast<std::size_t>(end_ - p_); }

 private:
  bool at_separator(const char* q) const {
    return q == end_ || *q == '\n' || is_blank(*q) || *q == '#' || (commas_ && *q == ',');
  }

  // from_chars reports a literal beyond the doubles as out of range, without a value: one that
  // overflows, or a nonzero one so small it rounds to zero (below 2^-1075, about 2.5e-324;
  // subnormal values are read correctly rounded). Overflow is an error; so is underflow for a
  // coordinate, which would silently become 0 and perhaps a duplicate point. Which of the two it
  // is follows from the literal's decimal (or binary) magnitude, read here without strtod, so
  // the result never depends on the locale (strtod's decimal point is LC_NUMERIC's). Other
  // numbers (attributes, which are ignored) underflow to a zero of the literal's sign.
  double out_of_range_value(const char* start, const char* stop, const char* what, bool coordinate) {
    const char* q = start;
    bool negative = false;
    if (q < stop && (*q == '+' || *q == '-')) negative = *q++ == '-';
    const bool hex = stop - q > 2 && q[0] == '0' && (q[1] == 'x' || q[1] == 'X');
    if (hex) q += 2;
    const auto is_digit = [hex](char c) {
      return hex ? std::isxdigit(static_cast<unsigned char>(c)) != 0 : c >= '0' && c <= '9';
    };
    // Position of the first nonzero digit relative to the point: 1 for "5.", 0 for ".5", -2 for ".005".
    long long lead = 0;
    bool seen_nonzero = false, after_point = false;
    for (; q < stop && (is_digit(*q) || *q == '.'); ++q) {
      if (*q == '.') {
        after_point = true;
      } else if (!seen_nonzero) {
        if (*q != '0') {
          seen_nonzero = true;
          if (!after_point) lead = 1;
        } else if (after_point) {
          --lead;
        }
      } else if (!after_point) {
        ++lead;
      }
    }
    long long exponent = 0;
    if (q < stop && (*q == 'e' || *q == 'E' || *q == 'p' || *q == 'P')) {
      ++q;
      const bool exp_negative = q < stop && *q == '-';
      if (q < stop && (*q == '-' || *q == '+')) ++q;
      for (; q < stop && *q >= '0' && *q <= '9'; ++q)
        exponent = std::min(exponent * 10 + (*q - '0'), 1000000000000LL);  // saturates: only the sign matters
      if (exp_negative) exponent = -exponent;
    }
    // Out of range means |value| > DBL_MAX or < 2^-1075, so the magnitude's sign tells which
    // (a hex digit is 4 bits: compare lead * 4 with the binary exponent on the same scale).
    const long long magnitude = hex ? 4 * lead + exponent : lead + exponent;
    if (magnitude > 0) fail(std::string(what) + " overflows to infinity " + quoted(start, end_, commas_));
    if (coordinate)
      fail(std::string(what) + " " + quoted(start, end_, commas_) +
           " underflows to zero (the smallest positive double is 4.9e-324)");
    return negative ? -0.0 : 0.0;
  }

  const char* p_;
  const char* end_;
  const std::string& name_;
  bool commas_;
  bool started_ = false;
  std::size_t line_ = 0;
};

/// A count from a header, checked against what fits in the rest of the file (each entry needs
/// at least `min_bytes`), so a lying header cannot make us allocate gigabytes.
std::size_t checked_count(Scanner& s, long long count, const char* what, std::size_t min_bytes) {
  if (count < 0) s.fail(std::string("negative number of ") + what);
  if (static_cast<unsigned long long>(count) > std::numeric_limits<std::uint32_t>::max())
    s.fail(std::to_string(count) + " " + what + " is more than 32-bit indices can address");
  return std::min(static_cast<std::size_t>(count), s.remaining() / min_bytes + 1);
}

/// The first index of a .node or .ele: 0 or 1 (Triangle's -z or default numbering).
int first_index_of(Scanner& s, long long index, const char* what) {
  if (index != 0 && index != 1)
    s.fail("first " + std::string(what) + " index is " + std::to_string(index) + ", must be 0 or 1");
  return static_cast<int>(index);
}

}  // namespace

PointFormat point_format_from_name(std::string_view path) {
  if (path == "-") return PointFormat::node;
  if (ends_with(path, ".node")) return PointFormat::node;
  if (ends_with(path, ".bin")) return PointFormat::bin;
  return PointFormat::text;
}

PointFormat parse_point_format(std::string_view name) {
  if (name == "node") return PointFormat::node;
  if (name == "text") return PointFormat::text;
  if (name == "bin") return PointFormat::bin;
  throw std::invalid_argument("unknown input format '" + std::string(name) + "' (known: node, text, bin)");
}

PointSet parse_node(std::string_view data, const std::string& name) {
  Scanner s(data, name, false);
  if (!s.next_content_line()) s.fail("empty file: no .node header");
  const long long count = s.integer("number of vertices");
  long long dimension = 2, attributes = 0, markers = 0;
  if (s.has_field()) dimension = s.integer("dimension");
  if (s.has_field()) attributes = s.integer("number of attributes");
  if (s.has_field()) markers = s.integer("number of boundary markers");
  s.end_of_line("a .node header has 4 fields");
  if (dimension != 2) s.fail("dimension is " + std::to_string(dimension) + ", only 2 is supported");
  if (attributes < 0) s.fail("negative number of attributes");
  if (markers != 0 && markers != 1) s.fail("number of boundary markers is " + std::to_string(markers) + ", must be 0 or 1");
  const std::size_t header_line = s.line();
  PointSet out;
  out.points.reserve(checked_count(s, count, "vertices", 6));
  const std::string fields = "the header announces 2 coordinates, " + std::to_string(attributes) +
                             " attributes and " + std::to_string(markers) + " markers";
  const auto n = static_cast<std::size_t>(count);
  for (std::size_t i = 0; i < n; ++i) {
    if (!s.next_content_line())
      s.fail("truncated: the header (line " + std::to_string(header_line) + ") announces " +
             std::to_string(n) + " vertices, the file has " + std::to_string(i));
    const long long index = s.integer("vertex index");
    if (i == 0) out.first_index = first_index_of(s, index, "vertex");
    if (index != out.first_index + static_cast<long long>(i))
      s.fail("vertex index " + std::to_string(index) + " out of sequence (expected " +
             std::to_string(out.first_index + static_cast<long long>(i)) + ")");
    Point2 p;
    p.x = s.coordinate("x coordinate");
    p.y = s.coordinate("y coordinate");
    for (long long a = 0; a < attributes && s.has_field(); ++a) s.number("attribute");
    if (markers && s.has_field()) s.integer("boundary marker");
    s.end_of_line(fields);
    out.points.push_back(p);
  }
  if (s.next_content_line())
    s.fail("more vertices than the " + std::to_string(n) + " the header (line " +
           std::to_string(header_line) + ") announces");
  return out;
}

PointSet parse_text(std::string_view data, const std::string& name) {
  Scanner s(data, name, true);
  PointSet out;
  // One point per line at most: counting newlines (memchr speed) sizes the array once.
  std::size_t lines = 1;
  for (const char *q = data.data(), *e = q + data.size();
       !data.empty() && (q = static_cast<const char*>(std::memchr(q, '\n', static_cast<std::size_t>(e - q)))) != nullptr; ++q)
    ++lines;
  out.points.reserve(lines);
  while (s.next_content_line()) {
    Point2 p;
    p.x = s.coordinate("x coordinate");
    p.y = s.coordinate("y coordinate");
    s.end_of_line("expected one 'x y' pair per line");
    if (out.points.size() == std::numeric_limits<std::uint32_t>::max())
      s.fail("more points than 32-bit indices can address");
    out.points.push_back(p);
  }
  return out;
}

PointSet parse_bin(std::string_view data, const std::string& name) {
  if (data.size() % 16 != 0)
    throw FileError(name, 0, "truncated: " + std::to_string(data.size()) +
                                 " bytes is not a whole number of float64 x y pairs (16 bytes each)");
  const std::size_t n = data.size() / 16;
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw FileError(name, 0, "more points than 32-bit indices can address");
  PointSet out;
  out.points.resize(n);
  static_assert(sizeof(Point2) == 16, "Point2 is two packed doubles");
  if (n) std::memcpy(out.points.data(), data.data(), data.size());
  const std::uint16_t probe = 1;
  unsigned char first_byte;
  std::memcpy(&first_byte, &probe, 1);
  const bool big_endian = first_byte == 0;
  for (std::size_t i = 0; i < n; ++i) {
    Point2& p = out.points[i];
    if (big_endian) {
      for (double* v : {&p.x, &p.y}) {
        unsigned char b[8];
        std::memcpy(b, v, 8);
        for (int k = 0; k < 4; ++k) std::swap(b[k], b[7 - k]);
        std::memcpy(v, b, 8);
      }
    }
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw FileError(name, 0, "point " + std::to_string(i) + " (byte " + std::to_string(16 * i) +
                                   ") has a " + (std::isnan(p.x) || std::isnan(p.y) ? "NaN" : "infinite") +
                                   " coordinate");
  }
  return out;
}

PointSet parse_points(std::string_view data, const std::string& name, PointFormat format) {
  switch (format) {
    case PointFormat::node: return parse_node(data, name);
    case PointFormat::text: return parse_text(data, name);
    case PointFormat::bin: return parse_bin(data, name);
  }
  throw std::invalid_argument("unknown point format");
}

ElementSet parse_ele(std::string_view data, const std::string& name, int vertex_first_index) {
  Scanner s(data, name, false);
  if (!s.next_content_line()) s.fail("empty file: no .ele header");
  const long long count = s.integer("number of triangles");
  long long corners = 3, attributes = 0;
  if (s.has_field()) corners = s.integer("number of nodes per triangle");
  if (s.has_field()) attributes = s.integer("number of attributes");
  s.end_of_line("a .ele header has 3 fields");
  if (corners != 3 && corners != 6) s.fail("nodes per triangle is " + std::to_string(corners) + ", must be 3 or 6");
  if (attributes < 0) s.fail("negative number of attributes");
  const std::size_t header_line = s.line();
  ElementSet out;
  const std::size_t reserve = checked_count(s, count, "triangles", 8);
  out.triangles.reserve(3 * reserve);
  const std::string fields = "the header announces " + std::to_string(corners) + " nodes and " +
                             std::to_string(attributes) + " attributes";
  const auto n = static_cast<std::size_t>(count);
  for (std::size_t i = 0; i < n; ++i) {
    if (!s.next_content_line())
      s.fail("truncated: the header (line " + std::to_string(header_line) + ") announces " +
             std::to_string(n) + " triangles, the file has " + std::to_string(i));
    const long long index = s.integer("triangle index");
    if (i == 0) out.first_index = first_index_of(s, index, "triangle");
    if (index != out.first_index + static_cast<long long>(i))
      s.fail("triangle index " + std::to_string(index) + " out of sequence (expected " +
             std::to_string(out.first_index + static_cast<long long>(i)) + ")");
    for (long long k = 0; k < corners; ++k) {
      const long long v = s.integer("vertex number");
      const long long zero_based = v - vertex_first_index;
      if (zero_based < 0)
        s.fail("vertex number " + std::to_string(v) + " is below the points' first index " +
               std::to_string(vertex_first_index) +
               (v == 0 && vertex_first_index == 1 ? " (is this .ele numbered from 0, the points from 1?)" : ""));
      if (zero_based >= static_cast<long long>(std::numeric_limits<std::uint32_t>::max()))
        s.fail("vertex number " + std::to_string(v) + " is beyond 32-bit indices");
      if (k < 3) out.triangles.push_back(static_cast<std::uint32_t>(zero_based));
    }
    for (long long a = 0; a < attributes && s.has_field(); ++a) s.number("attribute");
    s.end_of_line(fields);
  }
  if (s.next_content_line())
    s.fail("more triangles than the " + std::to_string(n) + " the header (line " +
           std::to_string(header_line) + ") announces");
  return out;
}

std::string display_name(const std::string& path) { return path == "-" ? "stdin" : path; }

FileBytes::FileBytes(const std::string& path) {
  const std::string name = display_name(path);
  const bool is_stdin = path == "-";
  const int fd = is_stdin ? STDIN_FILENO : ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw FileError(name, 0, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    if (!is_stdin) ::close(fd);
    throw FileError(name, 0, std::string("cannot read: ") + std::strerror(e));
  }
  identity_.known = true;
  identity_.device = static_cast<std::uint64_t>(st.st_dev);
  identity_.inode = static_cast<std::uint64_t>(st.st_ino);
  if (S_ISDIR(st.st_mode)) {
    if (!is_stdin) ::close(fd);
    throw FileError(name, 0, "is a directory");
  }
  if (S_ISREG(st.st_mode) && st.st_size > 0) {
    void* m = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
    if (m != MAP_FAILED) {
      ::madvise(m, static_cast<std::size_t>(st.st_size), MADV_SEQUENTIAL);
      data_ = static_cast<const char*>(m);
      size_ = static_cast<std::size_t>(st.st_size);
      mapped_ = true;
      if (!is_stdin) ::close(fd);
      return;
    }
  }
  // Pipes, terminals, or a file mmap refused: read everything.
  char chunk[1 << 16];
  for (;;) {
    const ssize_t got = ::read(fd, chunk, sizeof chunk);
    if (got == 0) break;
    if (got < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      if (!is_stdin) ::close(fd);
      throw FileError(name, 0, std::string("cannot read: ") + std::strerror(e));
    }
    buffer_.append(chunk, static_cast<std::size_t>(got));
  }
  if (!is_stdin) ::close(fd);
  data_ = buffer_.data();
  size_ = buffer_.size();
}

void FileBytes::release() noexcept {
  if (mapped_) ::munmap(const_cast<char*>(data_), size_);
  mapped_ = false;
  std::string().swap(buffer_);
  data_ = nullptr;
  size_ = 0;
}

FileBytes::~FileBytes() { release(); }

PointSet read_points(const std::string& path, PointFormat format) {
  FileBytes bytes(path);
  return parse_points(bytes.view(), display_name(path), format);
}

ElementSet read_elements(const std::string& path, int vertex_first_index) {
  FileBytes bytes(path);
  return parse_ele(bytes.view(), display_name(path), vertex_first_index);
}

}  // namespace io
}  // namespace sweepcircle
