// SPDX-License-Identifier: MIT
// sweepcircle fuzzing: turns fuzzer bytes into predicate inputs, and reports kernel mismatches.
//
// Input layout: byte 0 chooses the mode (byte % mode_count), the rest feeds that mode. A
// ByteReader that runs dry returns zeros, so every input decodes (short inputs give small,
// often degenerate configurations -- exactly what we want the fuzzer to start from).
//
// Modes:
//   raw_bits          8 bytes per coordinate, used as IEEE-754 bits: all exponents, subnormals,
//                     signed zeros, values near DBL_MAX.
//   special_values    each coordinate from a table of edge values (0, -0, DBL_TRUE_MIN, DBL_MIN,
//                     DBL_MAX, 2^+-511, ...) moved by a few ulps.
//   lattice           small integers times one common power of two, plus a common offset.
//   exact_degenerate  an exactly degenerate integer configuration for the predicate (points on a
//                     line, circle, plane, sphere; two points equidistant from a centre), scaled
//                     by 2^e over the whole exponent range, then a common offset (which may round)
//                     and per-coordinate ulp nudges.
//   rounded_degenerate the same varieties computed in floating point (so nearly degenerate),
//                     at any scale, then ulp nudges.
//   mixed_exponents   each coordinate with its own exponent byte: wildly different magnitudes.
#pragma once

#include <sweepcircle/kernel.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace sweepcircle::fuzz {

/// The exact oracle of the targets. With GMP: ExactKernel<mpq_rational>, which shares no code
/// with any stage of AdaptiveKernel (ExactKernel<> now runs the fixed-width integer code of
/// AdaptiveKernel's last stage, so it would check that code against itself). Without GMP (OSS-Fuzz builds): integers after scaling
/// by the smallest power of two of a call (ExactKernel<DefaultExactInteger>, the same method as
/// AdaptiveKernel's last stage), because Boost's cpp_rational spends most of a target's time in
/// gcds of 2000-bit numbers on inputs with extreme exponents (issue 13); campaigns and fuzz/ci.sh
/// build with GMP, so the last stage is checked against rationals there.
#if SWEEPCIRCLE_HAVE_GMP
using ReferenceKernel = ExactKernel<DefaultExactRational>;
#else
using ReferenceKernel = ExactKernel<DefaultExactInteger>;
#endif

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) noexcept : data_(data), size_(size) {}

  bool empty() const noexcept { return pos_ >= size_; }
  std::size_t remaining() const noexcept { return empty() ? 0 : size_ - pos_; }
  std::uint8_t u8() noexcept { return empty() ? 0 : data_[pos_++]; }
  std::int8_t s8() noexcept { return static_cast<std::int8_t>(u8()); }
  std::uint16_t u16() noexcept { return static_cast<std::uint16_t>(u8() | (u8() << 8)); }
  std::uint64_t u64() noexcept {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(u8()) << (8 * i);
    return v;
  }
  double raw_double() noexcept {
    const std::uint64_t bits = u64();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  /// A double in [lo, hi] from 16 bits (only for building configurations, not for coordinates).
  double unit(double lo, double hi) noexcept { return lo + (hi - lo) * (u16() / 65535.0); }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

inline std::uint64_t bits_of(double d) noexcept {
  std::uint64_t b;
  std::memcpy(&b, &d, sizeof b);
  return b;
}

/// d moved by k ulps (towards +inf for k > 0); stays finite or becomes inf, which callers skip.
inline double nudge(double d, int k) noexcept { return detail::ulps_away(d, k); }

/// Per-coordinate ulp offset: mostly zero (byte values near 0 or exhausted input), else -8..7.
inline int nudge_amount(ByteReader& in) noexcept { return in.s8() / 16; }

/// Edge values of the double format; picked by index, moved by a few ulps by the caller.
inline double special_value(std::uint8_t index) noexcept {
  static constexpr double table[] = {
      0.0,
      DBL_TRUE_MIN,
      DBL_MIN,
      DBL_MAX,
      1.0,
      0.5,
      2.0,
      3.0,
      0x1p-511,
      0x1p511,
      0x1p-537,
      0x1p537,
      0x1p-1022 * 0x1p52,
      0x1p1000,
      0x1p-1000,
      1e300,
      1e-300,
      0x1p-969,
      0x1p970,
      0x1p-1073,
      0x1.fffffffffffffp-1,
      0x1p53,
      0x1p-53,
      0x1.8p0,
      0x1p-142,
      0x1p201,
      0x1p-766,
      0x1p767,
      1e-160,
      1e160,
      0.1,
      1.0 / 3.0,
  };
  constexpr std::size_t count = sizeof table / sizeof table[0];
  const double v = table[(index >> 1) % count];
  return (index & 1) ? -v : v;
}

/// A double with a chosen binary exponent in [-1074, 1023] (selector maps onto that range).
inline double with_exponent(ByteReader& in, std::uint16_t selector) noexcept {
  const int e = static_cast<int>(selector % 2098) - 1074;
  const double mantissa = 1.0 + static_cast<double>(in.u16()) / 65536.0;
  const double v = std::ldexp(mantissa, e);
  return (selector & 0x8000) ? -v : v;
}

/// 2^e with e from two bytes, spread over the whole range (subnormal up to near overflow).
inline double scale_factor(ByteReader& in) noexcept {
  const int e = static_cast<int>(in.u16() % 2048) - 1074;
  return std::ldexp(1.0, e);
}

/// What makes a configuration degenerate for a predicate.
enum class Variety {
  line,         ///< 2D points on one line (orient2d)
  circle,       ///< 2D points on one circle (incircle)
  plane,        ///< 3D points on one plane (orient3d)
  sphere,       ///< 3D points on one sphere (insphere)
  equidistant,  ///< 2D: points 1.. equidistant from point 0 (compare_distance)
};

constexpr int dimension(Variety v) noexcept {
  return (v == Variety::plane || v == Variety::sphere) ? 3 : 2;
}

enum class Mode : std::uint8_t {
  raw_bits,
  special_values,
  lattice,
  exact_degenerate,
  rounded_degenerate,
  mixed_exponents,
};
constexpr int mode_count = 6;
inline const char* mode_name(Mode m) noexcept {
  switch (m) {
    case Mode::raw_bits:
      return "raw_bits";
    case Mode::special_values:
      return "special_values";
    case Mode::lattice:
      return "lattice";
    case Mode::exact_degenerate:
      return "exact_degenerate";
    case Mode::rounded_degenerate:
      return "rounded_degenerate";
    case Mode::mixed_exponents:
      return "mixed_exponents";
  }
  return "?";
}

namespace detail {

/// Integer points on the circle x^2 + y^2 = r2 (r2 small), in angular order of the search.
inline std::vector<std::array<long, 2>> circle_lattice(long r2) {
  std::vector<std::array<long, 2>> out;
  for (long x = 0; x * x <= r2; ++x) {
    const long y = std::lround(std::sqrt(static_cast<double>(r2 - x * x)));
    if (x * x + y * y != r2) continue;
    for (long sx : {1L, -1L})
      for (long sy : {1L, -1L}) {
        if ((x == 0 && sx < 0) || (y == 0 && sy < 0)) continue;
        out.push_back({sx * x, sy * y});
      }
  }
  return out;
}

/// Integer points on the sphere x^2 + y^2 + z^2 = r2.
inline std::vector<std::array<long, 3>> sphere_lattice(long r2) {
  std::vector<std::array<long, 3>> out;
  for (long x = -12; x <= 12; ++x)
    for (long y = -12; y <= 12; ++y) {
      const long rest = r2 - x * x - y * y;
      if (rest < 0) continue;
      const long z = std::lround(std::sqrt(static_cast<double>(rest)));
      if (z * z != rest) continue;
      out.push_back({x, y, z});
      if (z != 0) out.push_back({x, y, -z});
    }
  return out;
}

// Radii^2 with many lattice points (5 = 1+4, 25, 65 = 1+64 = 16+49, 325, 1105, 5525).
constexpr long circle_radii2[] = {1, 2, 5, 25, 50, 65, 325, 1105, 5525};
// Radii^2 with many points on the integer sphere.
constexpr long sphere_radii2[] = {1, 2, 3, 9, 11, 27, 50, 81, 121};

/// An exactly degenerate integer configuration of `points` points of the variety, each coordinate
/// a small integer (|v| < 2^20), written to coords (dimension(v) per point).
inline void exact_configuration(ByteReader& in, Variety variety, int points, double* coords) {
  const int dim = dimension(variety);
  switch (variety) {
    case Variety::line: {
      const long px = in.s8(), py = in.s8(), dx = in.s8() % 16, dy = in.s8() % 16;
      for (int i = 0; i < points; ++i) {
        const long k = in.s8();
        coords[2 * i] = static_cast<double>(px + k * dx);
        coords[2 * i + 1] = static_cast<double>(py + k * dy);
      }
      return;
    }
    case Variety::plane: {
      long p[3], u[3], v[3];
      for (long& c : p) c = in.s8();
      for (long& c : u) c = in.s8() % 16;
      for (long& c : v) c = in.s8() % 16;
      for (int i = 0; i < points; ++i) {
        const long s = in.s8() % 32, t = in.s8() % 32;
        for (int k = 0; k < 3; ++k)
          coords[3 * i + k] = static_cast<double>(p[k] + s * u[k] + t * v[k]);
      }
      return;
    }
    case Variety::circle:
    case Variety::equidistant: {
      const long r2 = circle_radii2[in.u8() % (sizeof circle_radii2 / sizeof circle_radii2[0])];
      const auto lattice = circle_lattice(r2);
      const long cx = in.s8(), cy = in.s8();
      for (int i = 0; i < points; ++i) {
        if (variety == Variety::equidistant && i == 0) {
          coords[0] = static_cast<double>(cx);
          coords[1] = static_cast<double>(cy);
          continue;
        }
        const auto& q = lattice[in.u8() % lattice.size()];
        coords[2 * i] = static_cast<double>(cx + q[0]);
        coords[2 * i + 1] = static_cast<double>(cy + q[1]);
      }
      return;
    }
    case Variety::sphere: {
      const long r2 = sphere_radii2[in.u8() % (sizeof sphere_radii2 / sizeof sphere_radii2[0])];
      const auto lattice = sphere_lattice(r2);
      long c[3];
      for (long& v : c) v = in.s8();
      for (int i = 0; i < points; ++i) {
        const auto& q = lattice[in.u16() % lattice.size()];
        for (int k = 0; k < 3; ++k) coords[3 * i + k] = static_cast<double>(c[k] + q[k]);
      }
      return;
    }
  }
  (void)dim;
}

/// The variety computed in floating point at an arbitrary scale: nearly degenerate.
inline void rounded_configuration(ByteReader& in, Variety variety, int points, double* coords) {
  const double scale = scale_factor(in);
  auto value = [&] { return scale * in.unit(-4.0, 4.0); };
  switch (variety) {
    case Variety::line: {
      const double ax = value(), ay = value(), bx = value(), by = value();
      for (int i = 0; i < points; ++i) {
        const double t = in.unit(-2.0, 3.0);
        coords[2 * i] = ax + t * (bx - ax);
        coords[2 * i + 1] = ay + t * (by - ay);
      }
      return;
    }
    case Variety::plane: {
      double a[3], b[3], c[3];
      for (double& v : a) v = value();
      for (double& v : b) v = value();
      for (double& v : c) v = value();
      for (int i = 0; i < points; ++i) {
        const double s = in.unit(-2.0, 3.0), t = in.unit(-2.0, 3.0);
        for (int k = 0; k < 3; ++k)
          coords[3 * i + k] = a[k] + s * (b[k] - a[k]) + t * (c[k] - a[k]);
      }
      return;
    }
    case Variety::circle:
    case Variety::equidistant: {
      const double cx = value(), cy = value(), r = std::fabs(value());
      for (int i = 0; i < points; ++i) {
        if (variety == Variety::equidistant && i == 0) {
          coords[0] = cx;
          coords[1] = cy;
          continue;
        }
        const double theta = in.unit(0.0, 6.283185307179586);
        coords[2 * i] = cx + r * std::cos(theta);
        coords[2 * i + 1] = cy + r * std::sin(theta);
      }
      return;
    }
    case Variety::sphere: {
      const double cx = value(), cy = value(), cz = value(), r = std::fabs(value());
      for (int i = 0; i < points; ++i) {
        const double theta = in.unit(0.0, 6.283185307179586), z = in.unit(-1.0, 1.0);
        const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
        coords[3 * i] = cx + r * rho * std::cos(theta);
        coords[3 * i + 1] = cy + r * rho * std::sin(theta);
        coords[3 * i + 2] = cz + r * z;
      }
      return;
    }
  }
}

}  // namespace detail

/// The decoded input of one predicate call: `points` points of dimension(variety) coordinates.
template <int Points, Variety V>
struct Decoded {
  static constexpr int dim = dimension(V);
  static constexpr int count = Points * dim;
  Mode mode = Mode::raw_bits;
  std::array<double, count> c{};

  bool finite() const noexcept {
    return std::all_of(c.begin(), c.end(), [](double v) { return std::isfinite(v); });
  }
  Point2 p2(int i) const noexcept { return {c[dim * i], c[dim * i + 1]}; }
  Point3 p3(int i) const noexcept { return {c[dim * i], c[dim * i + 1], c[dim * i + 2]}; }
};

template <int Points, Variety V>
Decoded<Points, V> decode(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  Decoded<Points, V> d;
  d.mode = static_cast<Mode>(in.u8() % mode_count);
  auto& c = d.c;
  switch (d.mode) {
    case Mode::raw_bits:
      for (double& v : c) v = in.raw_double();
      break;
    case Mode::special_values:
      for (double& v : c) {
        v = special_value(in.u8());
        v = nudge(v, nudge_amount(in));
      }
      break;
    case Mode::lattice: {
      const double scale = scale_factor(in);
      const double offset = with_exponent(in, in.u16());
      const bool offset_on = in.u8() & 1;
      for (double& v : c) v = (in.s8() % 16) * scale + (offset_on ? offset : 0.0);
      break;
    }
    case Mode::exact_degenerate:
    case Mode::rounded_degenerate: {
      if (d.mode == Mode::exact_degenerate) {
        detail::exact_configuration(in, V, Points, c.data());
        const double scale = scale_factor(in);
        for (double& v : c) v *= scale;  // exact unless it overflows or falls below 2^-1074
      } else {
        detail::rounded_configuration(in, V, Points, c.data());
      }
      // A common offset (one per axis) keeps the configuration's shape up to rounding.
      const std::uint8_t flags = in.u8();
      if (flags & 1) {
        for (int k = 0; k < d.dim; ++k) {
          const double offset = with_exponent(in, in.u16());
          for (int i = 0; i < Points; ++i) c[d.dim * i + k] += offset;
        }
      }
      if (flags & 2)
        for (double& v : c) v = nudge(v, nudge_amount(in));
      // Rotate the points so the degenerate role is not always at the same position.
      const int shift = (flags >> 2) % Points;
      std::rotate(c.begin(), c.begin() + shift * d.dim, c.end());
      break;
    }
    case Mode::mixed_exponents:
      for (double& v : c) v = with_exponent(in, in.u16());
      break;
  }
  return d;
}

/// Prints every coordinate as %a and raw bits, then aborts (the fuzzer saves the input).
template <class D>
[[noreturn]] void report_mismatch(const char* what, const D& d, int got, int expected) {
  std::fprintf(stderr, "sweepcircle fuzz: %s mismatch (mode %s): got %d, expected %d\n", what,
               mode_name(d.mode), got, expected);
  for (int i = 0; i < D::count; ++i) {
    std::fprintf(stderr, "  point %d coord %d = %a  (bits 0x%016llx)\n", i / D::dim, i % D::dim,
                 d.c[i], static_cast<unsigned long long>(bits_of(d.c[i])));
  }
  std::fflush(stderr);
  std::abort();
}

/// The bytes of the call being judged, kept for a failure report: the targets that decode
/// structures (constrained, refine, verify) set them first and print them in hex on failure.
struct CurrentInput {
  static inline const std::uint8_t* data = nullptr;
  static inline std::size_t size = 0;
  static void set(const std::uint8_t* d, std::size_t n) noexcept { data = d, size = n; }
};

/// "<target> fuzz: <what>", the detail lines if any, the input in hex; then aborts (the fuzzer
/// saves the input).
[[noreturn]] inline void fail_with_input(const char* target, const char* what, const char* detail = "") {
  std::fprintf(stderr, "%s fuzz: %s\n%sinput:", target, what, detail);
  for (std::size_t i = 0; i < CurrentInput::size; ++i) std::fprintf(stderr, " %02x", CurrentInput::data[i]);
  std::fprintf(stderr, "\n");
  std::abort();
}

/// The staged overload of a predicate reports which stage decided. It must give the same sign;
/// and when the filter decided, the plain float determinant (FloatKernel: the same tree, rounded
/// the same way) must have the exact sign -- the filter's error bound at work.
template <class D>
void check_stage(const char* predicate, const D& d, Sign staged, Sign adaptive, AdaptiveStage stage,
                 Sign plain_float, Sign exact) {
  char what[96];
  if (staged != adaptive) {
    std::snprintf(what, sizeof what, "%s (staged overload vs AdaptiveKernel)", predicate);
    report_mismatch(what, d, static_cast<int>(staged), static_cast<int>(adaptive));
  }
  if (stage == AdaptiveStage::filter && plain_float != exact) {
    std::snprintf(what, sizeof what, "%s (the filter certified a wrong float sign)", predicate);
    report_mismatch(what, d, static_cast<int>(plain_float), static_cast<int>(exact));
  }
}

}  // namespace sweepcircle::fuzz
