// SPDX-License-Identifier: MIT
// sweepcircle: the C API (see <sweepcircle/sweepcircle.h>). A thin shell over the C++ library:
// copy in, call, translate every exception into a status code, hand out the result's arrays.
#include <sweepcircle/sweepcircle.h>
#include <sweepcircle/sweepcircle_constrained.h>  // its status codes (sweepcircle_status_string)

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <exception>
#include <limits>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include <sweepcircle/triangulation.h>
#include <sweepcircle/verify.h>

#ifndef SWEEPCIRCLE_VERSION_STRING
#error "the build defines SWEEPCIRCLE_VERSION_STRING (the project version)"
#endif

namespace {

using sweepcircle::Point2;
using sweepcircle::Triangulation;

constexpr std::size_t no_index = std::numeric_limits<std::size_t>::max();

// Writes the status and a printf-style message into *error (when there is one); returns status.
#if defined(__GNUC__)
__attribute__((format(printf, 5, 6)))
#endif
int fail(sweepcircle_error* error, int status, std::size_t index, std::size_t count,
         const char* format, ...) noexcept {
  if (error != nullptr) {
    error->status = status;
    error->index = index;
    error->count = count;
    va_list args;
    va_start(args, format);
    const int written = std::vsnprintf(error->message, sizeof error->message, format, args);
    va_end(args);
    if (written < 0) {
      error->message[0] = '\0';
    } else if (static_cast<std::size_t>(written) >= sizeof error->message) {
      // Truncated: say so rather than end mid-word silently.
      std::memcpy(error->message + sizeof error->message - 4, "...", 4);
    }
  }
  return status;
}

int succeed(sweepcircle_error* error) noexcept {
  if (error != nullptr) {
    error->status = SWEEPCIRCLE_OK;
    error->index = no_index;
    error->count = 0;
    error->message[0] = '\0';
  }
  return SWEEPCIRCLE_OK;
}

// What internal_ points to: the C++ result and whether its statistics were asked for.
struct Result {
  Triangulation t;
  bool has_stats = false;
};

// check_ = internal_ XOR this: a result of ours, not stray bytes (see the header).
constexpr std::uintptr_t check_key = static_cast<std::uintptr_t>(0x5357454550434952ull);  // "SWEEPCIR"

std::uintptr_t check_of(const void* internal) noexcept {
  return reinterpret_cast<std::uintptr_t>(internal) ^ check_key;
}

// The result *t holds, or nullptr (empty, freed, never filled).
Result* held(const sweepcircle_triangulation* t) noexcept {
  if (t->internal_ == nullptr || t->check_ != check_of(t->internal_)) return nullptr;
  return static_cast<Result*>(t->internal_);
}

void clear(sweepcircle_triangulation* t) noexcept {
  t->num_points = 0;
  t->num_triangles = 0;
  t->triangles = nullptr;
  t->halfedges = nullptr;
  t->num_hull = 0;
  t->hull = nullptr;
  t->vertex_of = nullptr;
  t->internal_ = nullptr;
  t->check_ = 0;
}

std::uint32_t* data_or_null(std::vector<std::uint32_t>& v) noexcept {
  return v.empty() ? nullptr : v.data();
}

void copy_array(std::vector<std::uint32_t>& to, const std::uint32_t* from, std::size_t count) {
  if (count > 0) to.assign(from, from + count);  // from may be NULL when count is 0
}

// Refused before the points are copied (a copy of 700 million points is 11 GB): 2n doubles must
// be addressable, and triangulate() takes at most detail::max_points (32-bit half-edge ids).
bool too_many_points(std::size_t n) noexcept {
  return n > std::numeric_limits<std::size_t>::max() / (2 * sizeof(double)) ||
         n > sweepcircle::detail::max_points;
}

// First index whose coordinates are not both finite, or no_index.
std::size_t first_non_finite(const double* xy, std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(xy[2 * i]) || !std::isfinite(xy[2 * i + 1])) return i;
  }
  return no_index;
}

int non_finite(sweepcircle_error* error, const double* xy, std::size_t i) noexcept {
  return fail(error, SWEEPCIRCLE_NON_FINITE_INPUT, i, 0,
              "point %zu has a non-finite coordinate (%g, %g)", i, xy[2 * i], xy[2 * i + 1]);
}

// Point2 is two doubles, but reading a double array through Point2* is not sanctioned by the
// language; a copy is, and costs little next to the triangulation.
std::vector<Point2> to_points(const double* xy, std::size_t n) {
  std::vector<Point2> points(n);
  for (std::size_t i = 0; i < n; ++i) points[i] = Point2{xy[2 * i], xy[2 * i + 1]};
  return points;
}

// The exception in flight, as a status. Called only from catch blocks.
int translate_current_exception(sweepcircle_error* error, const double* xy,
                                std::size_t n) noexcept {
  try {
    throw;
  } catch (const sweepcircle::InvalidInputError& e) {
    // The C++ error carries an index but no kind; the point itself tells which it was.
    const std::size_t i = e.index();
    if (xy != nullptr && i < n && (!std::isfinite(xy[2 * i]) || !std::isfinite(xy[2 * i + 1]))) {
      return non_finite(error, xy, i);
    }
    return fail(error, SWEEPCIRCLE_TOO_MANY_POINTS, no_index, 0, "%s", e.what());
  } catch (const std::bad_alloc&) {
    return fail(error, SWEEPCIRCLE_OUT_OF_MEMORY, no_index, 0, "out of memory (%zu points)", n);
  } catch (const std::length_error& e) {
    return fail(error, SWEEPCIRCLE_OUT_OF_MEMORY, no_index, 0, "out of memory: %s", e.what());
  } catch (const std::exception& e) {
    return fail(error, SWEEPCIRCLE_INTERNAL_ERROR, no_index, 0, "internal error: %s", e.what());
  } catch (...) {
    return fail(error, SWEEPCIRCLE_INTERNAL_ERROR, no_index, 0,
                "internal error: unknown exception");
  }
}

int check_points(const double* xy, std::size_t n, sweepcircle_error* error) noexcept {
  if (n > 0 && xy == nullptr) {
    return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0, "xy is NULL but n = %zu", n);
  }
  if (too_many_points(n)) {
    return fail(error, SWEEPCIRCLE_TOO_MANY_POINTS, no_index, 0,
                "%zu points, more than the %zu that 32-bit half-edge ids can address", n,
                sweepcircle::detail::max_points);
  }
  return SWEEPCIRCLE_OK;
}

// The report as one line. first_index 0: the verifier's own words (0-based); otherwise each
// violation's kind and the indices involved, counted from first_index (the words would not be).
int report_verdict(const sweepcircle::VerifyReport& report, sweepcircle_error* error,
                   int first_index = 0) {
  if (report.ok()) return succeed(error);
  std::size_t total = 0;
  for (std::size_t c : report.counts) total += c;
  if (total == 0) total = report.violations.size();
  std::string summary;
  if (first_index == 0) {
    summary = report.summary();
  } else {
    summary = "(numbered from " + std::to_string(first_index) + ")\n";
    for (const sweepcircle::Violation& v : report.violations) {
      summary += sweepcircle::violation_name(v.kind);
      if (!v.indices.empty()) summary += " involving";
      for (std::size_t i : v.indices) summary += " " + std::to_string(i + static_cast<std::size_t>(first_index));
      summary += '\n';
    }
  }
  // One line: the message is shown by C and Fortran programs as a single string.
  while (!summary.empty() && summary.back() == '\n') summary.pop_back();
  for (char& ch : summary) {
    if (ch == '\n') ch = ';';
  }
  return fail(error, SWEEPCIRCLE_NOT_DELAUNAY, no_index, total, "%zu violation%s: %s", total,
              total == 1 ? "" : "s", summary.c_str());
}

}  // namespace

extern "C" {

const char* sweepcircle_version(void) noexcept { return SWEEPCIRCLE_VERSION_STRING; }

const char* sweepcircle_status_string(int status) noexcept {
  switch (status) {
    case SWEEPCIRCLE_OK: return "ok";
    case SWEEPCIRCLE_INVALID_ARGUMENT: return "invalid argument";
    case SWEEPCIRCLE_NON_FINITE_INPUT: return "non-finite input";
    case SWEEPCIRCLE_TOO_MANY_POINTS: return "too many points";
    case SWEEPCIRCLE_OUT_OF_MEMORY: return "out of memory";
    case SWEEPCIRCLE_NOT_DELAUNAY: return "not a valid Delaunay triangulation";
    case SWEEPCIRCLE_INTERNAL_ERROR: return "internal error";
    case SWEEPCIRCLE_SEGMENTS_CROSS: return "segments cross";
    case SWEEPCIRCLE_BAD_SEGMENT: return "segment names no point";
    case SWEEPCIRCLE_NOT_CONSTRAINED_DELAUNAY: return "not a valid constrained Delaunay triangulation";
    default: return "unknown status";
  }
}

void sweepcircle_options_default(sweepcircle_options* options) noexcept {
  if (options == nullptr) return;
  const sweepcircle::Options defaults;
  options->hash_k = defaults.hash_k;
  switch (defaults.basin) {
    case sweepcircle::BasinHeuristic::none: options->basin = SWEEPCIRCLE_BASIN_NONE; break;
    case sweepcircle::BasinHeuristic::angle: options->basin = SWEEPCIRCLE_BASIN_ANGLE; break;
    case sweepcircle::BasinHeuristic::ratio: options->basin = SWEEPCIRCLE_BASIN_RATIO; break;
  }
  options->canonical = defaults.canonical ? 1 : 0;
  switch (defaults.algorithm) {
    case sweepcircle::Algorithm::automatic: options->algorithm = SWEEPCIRCLE_ALGORITHM_AUTOMATIC; break;
    case sweepcircle::Algorithm::sweep: options->algorithm = SWEEPCIRCLE_ALGORITHM_SWEEP; break;
    case sweepcircle::Algorithm::incremental: options->algorithm = SWEEPCIRCLE_ALGORITHM_INCREMENTAL; break;
  }
  options->collect_stats = defaults.collect_stats ? 1 : 0;
}

int sweepcircle_triangulate(const double* xy, size_t n, const sweepcircle_options* options,
                            sweepcircle_triangulation* out, sweepcircle_error* error) noexcept {
  if (out == nullptr) {
    return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0, "out is NULL");
  }
  sweepcircle_triangulation_free(out);  // an earlier result still held: freed, not leaked
  if (const int status = check_points(xy, n, error)) return status;

  sweepcircle::Options cpp_options;
  if (options != nullptr) {
    if (!std::isfinite(options->hash_k) || options->hash_k < 0) {
      return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0,
                  "options.hash_k = %g: must be finite and >= 0", options->hash_k);
    }
    switch (options->basin) {
      case SWEEPCIRCLE_BASIN_NONE: cpp_options.basin = sweepcircle::BasinHeuristic::none; break;
      case SWEEPCIRCLE_BASIN_ANGLE: cpp_options.basin = sweepcircle::BasinHeuristic::angle; break;
      case SWEEPCIRCLE_BASIN_RATIO: cpp_options.basin = sweepcircle::BasinHeuristic::ratio; break;
      default:
        return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0,
                    "options.basin = %d: not a SWEEPCIRCLE_BASIN_* value", options->basin);
    }
    switch (options->algorithm) {
      case SWEEPCIRCLE_ALGORITHM_AUTOMATIC: cpp_options.algorithm = sweepcircle::Algorithm::automatic; break;
      case SWEEPCIRCLE_ALGORITHM_SWEEP: cpp_options.algorithm = sweepcircle::Algorithm::sweep; break;
      case SWEEPCIRCLE_ALGORITHM_INCREMENTAL: cpp_options.algorithm = sweepcircle::Algorithm::incremental; break;
      default:
        return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0,
                    "options.algorithm = %d: not a SWEEPCIRCLE_ALGORITHM_* value", options->algorithm);
    }
    cpp_options.hash_k = options->hash_k;
    cpp_options.canonical = options->canonical != 0;
    cpp_options.collect_stats = options->collect_stats != 0;
  }

  try {
    const std::vector<Point2> points = to_points(xy, n);
    auto* result = new Result{sweepcircle::triangulate<>(points.data(), n, cpp_options), cpp_options.collect_stats};
    Triangulation& t = result->t;
    out->num_points = n;
    out->num_triangles = t.triangle_count();
    out->triangles = data_or_null(t.triangles);
    out->halfedges = data_or_null(t.halfedges);
    out->num_hull = t.hull.size();
    out->hull = data_or_null(t.hull);
    out->vertex_of = data_or_null(t.vertex_of);
    out->internal_ = result;
    out->check_ = check_of(result);
    return succeed(error);
  } catch (...) {
    return translate_current_exception(error, xy, n);
  }
}

void sweepcircle_triangulation_free(sweepcircle_triangulation* t) noexcept {
  if (t == nullptr) return;
  delete held(t);
  clear(t);
}

int sweepcircle_triangulation_stats(const sweepcircle_triangulation* t, sweepcircle_stats* stats,
                                    sweepcircle_error* error) noexcept {
  if (t == nullptr || stats == nullptr) {
    return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0, "%s is NULL", t == nullptr ? "t" : "stats");
  }
  const Result* r = held(t);
  if (r == nullptr) {
    return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0,
                "t holds no result of sweepcircle_triangulate()");
  }
  if (!r->has_stats) {
    return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0,
                "no statistics: set options.collect_stats before sweepcircle_triangulate()");
  }
  const sweepcircle::Stats& s = r->t.stats;
  std::memset(stats, 0, sizeof *stats);
  stats->sites = s.sites;
  stats->incircle_tests = s.incircle_tests;
  stats->orient2d_tests = s.orient2d_tests;
  stats->flips = s.flips;
  stats->legalized_triangles = s.legalized_triangles;
  stats->table_searches = s.table_searches;
  stats->list_searches = s.list_searches;
  stats->walk_triangles = s.walk_triangles;
  stats->basins_found = s.basins_found;
  stats->basin_triangles = s.basin_triangles;
  stats->finalization_triangles = s.finalization_triangles;
  stats->deferred_sites = s.deferred_sites;
  stats->walk_steps = s.walk_steps;
  stats->hash_size = s.hash_size;
  stats->algorithm_used = s.algorithm_used == sweepcircle::Algorithm::incremental
                              ? SWEEPCIRCLE_ALGORITHM_INCREMENTAL
                              : SWEEPCIRCLE_ALGORITHM_SWEEP;
  stats->switched_after_sites = s.switched_after_sites;
  std::snprintf(stats->switch_reason, sizeof stats->switch_reason, "%s", s.switch_reason.c_str());
  for (const auto& sample : s.frontier_samples) {
    stats->frontier_largest = std::max<std::size_t>(stats->frontier_largest, sample.second);
  }
  if (!s.frontier_samples.empty()) stats->frontier_final = s.frontier_samples.back().second;
  stats->seconds_initialization = s.seconds_initialization;
  stats->seconds_triangulation = s.seconds_triangulation;
  stats->seconds_finalization = s.seconds_finalization;
  return succeed(error);
}

int sweepcircle_verify(const double* xy, size_t n, const uint32_t* triangles, size_t num_triangles,
                       const uint32_t* halfedges, sweepcircle_error* error) noexcept {
  if (const int status = check_points(xy, n, error)) return status;
  if (num_triangles > 0 && triangles == nullptr) {
    return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0,
                "triangles is NULL but num_triangles = %zu", num_triangles);
  }
  if (num_triangles > std::numeric_limits<std::size_t>::max() / (3 * sizeof(std::uint32_t))) {
    return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0,
                "num_triangles = %zu is too large", num_triangles);
  }
  // The verifier's predicates are exact for finite input only.
  if (const std::size_t i = first_non_finite(xy, n); i != no_index) return non_finite(error, xy, i);
  try {
    const std::vector<Point2> points = to_points(xy, n);
    return report_verdict(
        sweepcircle::verify(points.data(), n, triangles, num_triangles, halfedges), error);
  } catch (...) {
    return translate_current_exception(error, xy, n);
  }
}

int sweepcircle_verify_numbered(const double* xy, size_t n, const uint32_t* triangles,
                                size_t num_triangles, int first_index, sweepcircle_error* error) noexcept {
  if (first_index != 0 && first_index != 1) {
    return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0, "first_index = %d: must be 0 or 1",
                first_index);
  }
  if (const int status = check_points(xy, n, error)) return status;
  if (num_triangles > 0 && triangles == nullptr) {
    return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0,
                "triangles is NULL but num_triangles = %zu", num_triangles);
  }
  if (num_triangles > std::numeric_limits<std::size_t>::max() / (3 * sizeof(std::uint32_t))) {
    return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0,
                "num_triangles = %zu is too large", num_triangles);
  }
  if (const std::size_t i = first_non_finite(xy, n); i != no_index) return non_finite(error, xy, i);
  try {
    const std::vector<Point2> points = to_points(xy, n);
    std::vector<std::uint32_t> zero_based(triangles, triangles + 3 * num_triangles);
    const auto shift = static_cast<std::uint32_t>(first_index);
    for (std::uint32_t& v : zero_based) {
      // Number 0 in a 1-based array is out of range, as is any number >= n: wrapping keeps it so.
      v = v >= shift ? v - shift : SWEEPCIRCLE_NONE;
    }
    return report_verdict(
        sweepcircle::verify(points.data(), n, zero_based.data(), num_triangles, nullptr), error,
        first_index);
  } catch (...) {
    return translate_current_exception(error, xy, n);
  }
}

int sweepcircle_verify_triangulation(const double* xy, size_t n, const sweepcircle_triangulation* t,
                                     sweepcircle_error* error) noexcept {
  if (t == nullptr) return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0, "t is NULL");
  if (const int status = check_points(xy, n, error)) return status;
  if (t->num_points != n) {
    return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0,
                "the triangulation has %zu points, not n = %zu", t->num_points, n);
  }
  if ((t->num_triangles > 0 && (t->triangles == nullptr || t->halfedges == nullptr)) ||
      (t->num_hull > 0 && t->hull == nullptr) || (n > 0 && t->vertex_of == nullptr)) {
    return fail(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0,
                "the triangulation has NULL arrays with nonzero counts");
  }
  if (const std::size_t i = first_non_finite(xy, n); i != no_index) return non_finite(error, xy, i);
  try {
    const std::vector<Point2> points = to_points(xy, n);
    // Rebuilt from the arrays (not t->internal_), so a caller's edits are what gets judged.
    Triangulation copy;
    const std::size_t corners = 3 * t->num_triangles;
    copy_array(copy.triangles, t->triangles, corners);
    copy_array(copy.halfedges, t->halfedges, corners);
    copy_array(copy.hull, t->hull, t->num_hull);
    copy_array(copy.vertex_of, t->vertex_of, n);
    return report_verdict(sweepcircle::verify(points.data(), n, copy), error);
  } catch (...) {
    return translate_current_exception(error, xy, n);
  }
}

}  // extern "C"
