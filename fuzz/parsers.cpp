// Fuzz target: the command-line tool's readers (sweepcircle::io::parse_node / parse_text /
// parse_bin / parse_ele). Any bytes must give a result or FileError -- never a crash, a read
// outside the buffer (ASan), another exception, or a result that breaks the documented contract.
//
// Input: byte 0 chooses the reader (and for .ele the vertex first index 0 or 1); the rest is the
// file. The data is copied into an exactly-sized buffer without a terminating NUL, so ASan
// catches any read past the end.
#include <sweepcircle/io/input.h>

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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace io = sweepcircle::io;
  if (size == 0) return 0;
  const int selector = data[0] % 5;
  const std::vector<char> file(data + 1, data + size);
  const std::string_view view(file.data(), file.size());
  static const char* const names[] = {"node", "text", "bin", "ele(0)", "ele(1)"};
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
