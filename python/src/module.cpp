// SPDX-License-Identifier: MIT
// sweepcircle._sweepcircle: the compiled half of the Python package (the Python half,
// sweepcircle/__init__.py, checks and converts the arguments and documents the API).
//
// Ownership: every array handed to Python views a buffer of a Result, kept alive by a capsule
// holding a shared_ptr to it, so no output is copied and the buffers live as long as any view.
// The GIL is released while C++ reads the input buffers, triangulates or evaluates predicates.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <sweepcircle/constrained.h>
#include <sweepcircle/kernel.h>
#include <sweepcircle/refinement.h>
#include <sweepcircle/triangulation.h>

namespace py = pybind11;
namespace sc = sweepcircle;

namespace {

// Live Result objects, for the package's leak test (_sweepcircle._live_results()).
std::atomic<long> live_results{0};
// Whether the last C++ section ran without the GIL (PyGILState_Check is callable without it);
// for the package's test that the GIL is released (_sweepcircle._last_gil_released()).
std::atomic<bool> last_gil_released{false};
void note_gil_state() { last_gil_released = PyGILState_Check() == 0; }

struct Result {
  std::vector<sc::Point2> points;  // the copy triangulated (read-only in Python)
  sc::Triangulation t;
  std::vector<std::int32_t> neighbors;  // scipy's convention, -1 on the hull
  bool has_stats = false;
  Result() { ++live_results; }
  Result(const Result&) = delete;
  Result& operator=(const Result&) = delete;
  ~Result() { --live_results; }
};

// A read-only array of `shape` over data owned by `owner`.
template <class T, class Owner>
py::array view(const std::shared_ptr<Owner>& owner, const void* data, std::vector<py::ssize_t> shape) {
  auto* keep = new std::shared_ptr<Owner>(owner);
  py::capsule base(keep, [](void* p) { delete static_cast<std::shared_ptr<Owner>*>(p); });
  py::array a(py::dtype::of<T>(), std::move(shape), static_cast<const T*>(data), base);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// Copies an (n, 2) float64 array (any strides) into points; call without the GIL.
void copy_points(const py::detail::unchecked_reference<double, 2>& in, std::vector<sc::Point2>& out) {
  const py::ssize_t n = in.shape(0);
  out.resize(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = {in(i, 0), in(i, 1)};
}

py::array_t<double> checked_points(const py::array& a) {
  // The Python half has converted to float64 and checked the shape; this guards direct callers.
  if (a.ndim() != 2 || a.shape(1) != 2 || !py::isinstance<py::array_t<double>>(a))
    throw py::value_error("points must be a float64 array of shape (n, 2)");
  return py::reinterpret_borrow<py::array_t<double>>(a);
}

std::string point_text(const sc::Point2& p) {
  return "(" + py::repr(py::float_(p.x)).cast<std::string>() + ", " +
         py::repr(py::float_(p.y)).cast<std::string>() + ")";
}

enum class KernelId { adaptive, exact, floating };

std::shared_ptr<Result> triangulate(const py::array& points_in, int kernel, int algorithm, bool stats) {
  py::array_t<double> points = checked_points(points_in);
  auto in = points.unchecked<2>();
  auto result = std::make_shared<Result>();
  sc::Options options;
  options.algorithm = static_cast<sc::Algorithm>(algorithm);
  options.collect_stats = stats;
  result->has_stats = stats;
  bool bad_input = false;
  std::size_t bad_index = 0;
  std::string bad_what;
  {
    py::gil_scoped_release release;
    note_gil_state();
    copy_points(in, result->points);
    const sc::Point2* p = result->points.data();
    const std::size_t n = result->points.size();
    try {
      switch (static_cast<KernelId>(kernel)) {
        case KernelId::adaptive: result->t = sc::triangulate<sc::AdaptiveKernel>(p, n, options); break;
        case KernelId::exact: result->t = sc::triangulate<sc::ExactKernel<>>(p, n, options); break;
        case KernelId::floating: result->t = sc::triangulate<sc::FloatKernel>(p, n, options); break;
      }
    } catch (const sc::InvalidInputError& e) {
      bad_input = true;
      bad_index = e.index();
      bad_what = e.what();
    }
    if (!bad_input) {
      // neighbors[t][j]: the triangle across the edge opposite vertex j, i.e. across half-edge
      // 3t + (j + 1) % 3 (the edge from vertex j + 1 to vertex j + 2).
      const auto& he = result->t.halfedges;
      const std::size_t m = result->t.triangle_count();
      result->neighbors.resize(3 * m);
      for (std::size_t t = 0; t < m; ++t)
        for (std::size_t j = 0; j < 3; ++j) {
          const std::uint32_t e = he[3 * t + (j + 1) % 3];
          result->neighbors[3 * t + j] =
              e == sc::Triangulation::none ? -1 : static_cast<std::int32_t>(e / 3);
        }
    }
  }
  if (bad_input) {
    if (bad_index < result->points.size())
      throw py::value_error("points[" + std::to_string(bad_index) + "] is not finite: " +
                            point_text(result->points[bad_index]));
    throw py::value_error(bad_what);
  }
  return result;
}

py::tuple arrays(const std::shared_ptr<Result>& r) {
  const auto n = static_cast<py::ssize_t>(r->points.size());
  const auto m = static_cast<py::ssize_t>(r->t.triangle_count());
  const auto h = static_cast<py::ssize_t>(r->t.hull.size());
  // uint32 indices are below 2^31 (at most 3 (2n - 5) < 2^31 half-edges), and
  // Triangulation::none reads as -1: the buffers are viewed as int32 as they are.
  return py::make_tuple(view<double>(r, r->points.data(), {n, 2}),
                        view<std::int32_t>(r, r->t.triangles.data(), {m, 3}),
                        view<std::int32_t>(r, r->t.halfedges.data(), {3 * m}),
                        view<std::int32_t>(r, r->t.hull.data(), {h}),
                        view<std::int32_t>(r, r->t.vertex_of.data(), {n}),
                        view<std::int32_t>(r, r->neighbors.data(), {m, 3}));
}

const char* algorithm_name(sc::Algorithm a) {
  switch (a) {
    case sc::Algorithm::automatic: return "auto";
    case sc::Algorithm::sweep: return "sweep";
    case sc::Algorithm::incremental: return "incremental";
  }
  return "?";
}

py::dict stats_dict(const sc::Stats& s) {
  py::dict d;
  d["sites"] = s.sites;
  d["incircle_tests"] = s.incircle_tests;
  d["orient2d_tests"] = s.orient2d_tests;
  d["flips"] = s.flips;
  d["legalized_triangles"] = s.legalized_triangles;
  d["table_searches"] = s.table_searches;
  d["list_searches"] = s.list_searches;
  d["walk_triangles"] = s.walk_triangles;
  d["basins_found"] = s.basins_found;
  d["basin_triangles"] = s.basin_triangles;
  d["finalization_triangles"] = s.finalization_triangles;
  d["deferred_sites"] = s.deferred_sites;
  d["hash_size"] = s.hash_size;
  d["algorithm_used"] = algorithm_name(s.algorithm_used);
  d["switched_after_sites"] = s.switched_after_sites;
  d["switch_reason"] = s.switch_reason;
  d["walk_steps"] = s.walk_steps;
  py::array_t<std::uint32_t> samples({static_cast<py::ssize_t>(s.frontier_samples.size()), py::ssize_t{2}});
  auto w = samples.mutable_unchecked<2>();
  for (std::size_t i = 0; i < s.frontier_samples.size(); ++i) {
    w(static_cast<py::ssize_t>(i), 0) = s.frontier_samples[i].first;
    w(static_cast<py::ssize_t>(i), 1) = s.frontier_samples[i].second;
  }
  d["frontier_samples"] = samples;
  d["seconds_initialization"] = s.seconds_initialization;
  d["seconds_triangulation"] = s.seconds_triangulation;
  d["seconds_finalization"] = s.seconds_finalization;
  return d;
}

py::object stats(const std::shared_ptr<Result>& r) {
  if (!r->has_stats) return py::none();
  return stats_dict(r->t.stats);
}

// (violations as (kind, message, indices) tuples, {kind: count} for the kinds found, summary).
py::tuple report_tuple(const sc::VerifyReport& report) {
  py::list violations;
  for (const sc::Violation& v : report.violations)
    violations.append(py::make_tuple(sc::violation_name(v.kind), v.message, py::tuple(py::cast(v.indices))));
  py::dict counts;
  for (std::size_t k = 0; k < report.counts.size(); ++k)
    if (report.counts[k] != 0) counts[sc::violation_name(static_cast<sc::ViolationKind>(k))] = report.counts[k];
  return py::make_tuple(violations, counts, report.summary());
}

py::tuple verify_result(const std::shared_ptr<Result>& r) {
  sc::VerifyReport report;
  {
    py::gil_scoped_release release;
    note_gil_state();
    report = sc::verify(r->points.data(), r->points.size(), r->t);
  }
  return report_tuple(report);
}

// verify(points (n, 2) float64, triangles (m, 3) uint32 C-contiguous, halfedges (3m,) uint32 or None)
py::tuple verify_arrays(const py::array& points_in, const py::array& triangles_in, const py::object& halfedges_in) {
  py::array_t<double> points = checked_points(points_in);
  if (triangles_in.ndim() != 2 || triangles_in.shape(1) != 3 ||
      !py::isinstance<py::array_t<std::uint32_t>>(triangles_in) ||
      !(triangles_in.flags() & py::array::c_style))
    throw py::value_error("triangles must be a C-contiguous uint32 array of shape (m, 3)");
  auto triangles = py::reinterpret_borrow<py::array_t<std::uint32_t>>(triangles_in);
  const std::uint32_t* he = nullptr;
  py::array_t<std::uint32_t> halfedges;
  if (!halfedges_in.is_none()) {
    halfedges = py::reinterpret_borrow<py::array_t<std::uint32_t>>(halfedges_in);
    if (!py::isinstance<py::array_t<std::uint32_t>>(halfedges_in) || halfedges.ndim() != 1 ||
        halfedges.shape(0) != 3 * triangles.shape(0) || !(halfedges.flags() & py::array::c_style))
      throw py::value_error("halfedges must be a C-contiguous uint32 array of shape (3 m,)");
    he = halfedges.data();
  }
  auto in = points.unchecked<2>();
  const std::uint32_t* tri = triangles.data();
  const auto m = static_cast<std::size_t>(triangles.shape(0));
  sc::VerifyReport report;
  {
    py::gil_scoped_release release;
    note_gil_state();
    std::vector<sc::Point2> p;
    copy_points(in, p);
    report = sc::verify(p.data(), p.size(), tri, m, he);
  }
  return report_tuple(report);
}

// ---- constrained triangulation ------------------------------------------------------------

struct ConstrainedResult {
  std::size_t input_count = 0;       // n, the input points (vertices has them first)
  std::vector<sc::Segment> segments;  // as given, for verify()
  sc::ConstrainedOptions options;     // as given, for verify()
  sc::ConstrainedTriangulation t;
  std::vector<std::int32_t> neighbors;  // scipy's convention, -1 across the domain's boundary
  std::vector<double> attribute;        // per triangle: its region's attribute, 0 outside regions
  bool has_stats = false;
  bool refined = false;  // quality asked for: refine() ran and `quality` holds what it did
  sc::RefineStats quality;
  ConstrainedResult() { ++live_results; }
  ConstrainedResult(const ConstrainedResult&) = delete;
  ConstrainedResult& operator=(const ConstrainedResult&) = delete;
  ~ConstrainedResult() { --live_results; }
};

// Seeds as (k, width) float64 arrays, C-contiguous, checked finite by the Python half; width 2
// (holes: x, y) or 4 (regions: x, y, attribute, max_area).
py::array_t<double> checked_seeds(const py::array& a, py::ssize_t width, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != width || !py::isinstance<py::array_t<double>>(a) ||
      !(a.flags() & py::array::c_style))
    throw py::value_error(std::string(name) + " must be a C-contiguous float64 array of shape (k, " +
                          std::to_string(width) + ")");
  auto s = py::reinterpret_borrow<py::array_t<double>>(a);
  const double* d = s.data();
  for (py::ssize_t i = 0; i < s.shape(0); ++i)
    for (py::ssize_t j = 0; j < width; ++j)
      if (!std::isfinite(d[i * width + j]))
        throw py::value_error(std::string(name) + "[" + std::to_string(i) + "] is not finite");
  return s;
}

[[noreturn]] void raise_crossing(const std::string& message, std::size_t first, std::size_t second) {
  // The package's SegmentCrossingError (a ValueError), built with the two segment indices.
  py::object type = py::module_::import("sweepcircle").attr("SegmentCrossingError");
  py::object error = type(message, first, second);
  PyErr_SetObject(type.ptr(), error.ptr());
  throw py::error_already_set();
}

template <class Kernel>
sc::ConstrainedTriangulation run_constrained(ConstrainedResult& r, const std::vector<sc::Point2>& points,
                                             const sc::RefineOptions* quality) {
  sc::ConstrainedTriangulation t = sc::triangulate_constrained<Kernel>(points.data(), points.size(), r.segments.data(),
                                                                       r.segments.size(), r.options);
  if (quality) {  // the quality mesh: refine() on the constrained triangulation, same domain
    Kernel kernel{};
    r.quality = sc::refine(t, r.segments.data(), r.segments.size(), r.options, *quality, kernel);
    r.refined = true;
  }
  return t;
}

// points (n, 2) float64; segments (m, 2) uint32 C-contiguous; holes (k, 2) and regions (r, 4)
// float64 C-contiguous; domain and crossings as the C++ enums' values.
std::shared_ptr<ConstrainedResult> triangulate_constrained(const py::array& points_in, const py::array& segments_in,
                                                           const py::array& holes_in, const py::array& regions_in,
                                                           int domain, int crossings, int kernel, int algorithm,
                                                           bool canonical, bool stats, bool refine, double min_angle,
                                                           double max_area, bool region_areas, long long max_steiner,
                                                           bool protect_boundary) {
  py::array_t<double> points = checked_points(points_in);
  if (segments_in.ndim() != 2 || segments_in.shape(1) != 2 ||
      !py::isinstance<py::array_t<std::uint32_t>>(segments_in) || !(segments_in.flags() & py::array::c_style))
    throw py::value_error("segments must be a C-contiguous uint32 array of shape (m, 2)");
  auto segments = py::reinterpret_borrow<py::array_t<std::uint32_t>>(segments_in);
  py::array_t<double> holes = checked_seeds(holes_in, 2, "holes");
  py::array_t<double> regions = checked_seeds(regions_in, 4, "regions");
  if (domain < 0 || domain > static_cast<int>(sc::DomainRule::even_odd)) throw py::value_error("bad domain rule");
  if (crossings < 0 || crossings > static_cast<int>(sc::CrossingPolicy::split))
    throw py::value_error("bad crossing policy");
  if (kernel < 0 || kernel > static_cast<int>(KernelId::floating)) throw py::value_error("bad kernel");

  auto result = std::make_shared<ConstrainedResult>();
  const auto n = static_cast<std::size_t>(points.shape(0));
  const auto m = static_cast<std::size_t>(segments.shape(0));
  result->input_count = n;
  const std::uint32_t* seg = segments.data();
  for (std::size_t s = 0; s < m; ++s)
    for (std::size_t j = 0; j < 2; ++j)
      if (seg[2 * s + j] >= n)
        throw py::value_error("segments[" + std::to_string(s) + ", " + std::to_string(j) + "] = " +
                              std::to_string(seg[2 * s + j]) + " is not a point index (there are " +
                              std::to_string(n) + " points)");
  sc::ConstrainedOptions& options = result->options;
  options.delaunay.algorithm = static_cast<sc::Algorithm>(algorithm);
  options.delaunay.canonical = canonical;
  options.delaunay.collect_stats = stats;
  options.domain = static_cast<sc::DomainRule>(domain);
  options.crossings = static_cast<sc::CrossingPolicy>(crossings);
  result->has_stats = stats;
  if (refine && (!(min_angle >= 0 && min_angle <= 60) || !std::isfinite(max_area)))
    throw py::value_error("bad quality bounds: min_angle from 0 to 60 degrees, max_area finite");
  sc::RefineOptions quality;  // also checked, with friendlier messages, by the Python half
  quality.min_angle_degrees = min_angle;
  quality.max_area = max_area;
  quality.region_areas = region_areas;
  if (max_steiner >= 0) quality.max_steiner = static_cast<std::size_t>(max_steiner);
  quality.protect_boundary = protect_boundary;
  const sc::RefineOptions* asked = refine ? &quality : nullptr;

  auto in = points.unchecked<2>();
  const double* hole = holes.data();
  const double* region = regions.data();
  const auto k = static_cast<std::size_t>(holes.shape(0)), q = static_cast<std::size_t>(regions.shape(0));
  enum class Failure { none, input, crossing, internal } failure = Failure::none;
  std::string message;
  std::size_t index = 0, first = 0, second = 0;
  std::vector<sc::Point2> p;
  {
    py::gil_scoped_release release;
    note_gil_state();
    copy_points(in, p);
    result->segments.resize(m);
    for (std::size_t s = 0; s < m; ++s) result->segments[s] = {seg[2 * s], seg[2 * s + 1]};
    options.holes.resize(k);
    for (std::size_t i = 0; i < k; ++i) options.holes[i] = {hole[2 * i], hole[2 * i + 1]};
    options.regions.resize(q);
    for (std::size_t i = 0; i < q; ++i)
      options.regions[i] = {{region[4 * i], region[4 * i + 1]}, region[4 * i + 2], region[4 * i + 3]};
    try {
      switch (static_cast<KernelId>(kernel)) {
        case KernelId::adaptive: result->t = run_constrained<sc::AdaptiveKernel>(*result, p, asked); break;
        case KernelId::exact: result->t = run_constrained<sc::ExactKernel<>>(*result, p, asked); break;
        case KernelId::floating: result->t = run_constrained<sc::FloatKernel>(*result, p, asked); break;
      }
    } catch (const sc::SegmentCrossingError& e) {
      failure = Failure::crossing;
      message = e.what();
      first = e.first();
      second = e.second();
    } catch (const sc::InvalidInputError& e) {
      failure = Failure::input;
      message = e.what();
      index = e.index();
    } catch (const std::logic_error& e) {
      failure = Failure::internal;
      message = e.what();
    }
    if (failure == Failure::none) {
      const sc::ConstrainedTriangulation& t = result->t;
      const std::size_t T = t.triangle_count();
      result->neighbors.resize(3 * T);
      for (std::size_t u = 0; u < T; ++u)
        for (std::size_t j = 0; j < 3; ++j) {
          const std::uint32_t e = t.halfedges[3 * u + (j + 1) % 3];
          result->neighbors[3 * u + j] = e == sc::ConstrainedTriangulation::none ? -1 : static_cast<std::int32_t>(e / 3);
        }
      result->attribute.resize(T);
      for (std::size_t u = 0; u < T; ++u)
        result->attribute[u] = t.region[u] == sc::ConstrainedTriangulation::none ? 0.0
                                                                                 : options.regions[t.region[u]].attribute;
    }
  }
  switch (failure) {
    case Failure::none: break;
    case Failure::crossing:
      raise_crossing("segments " + std::to_string(first) + " and " + std::to_string(second) + " cross: " + message +
                         " (crossing='split' splits them)",
                     first, second);
    case Failure::input:
      if (index < p.size() && !(std::isfinite(p[index].x) && std::isfinite(p[index].y)))
        throw py::value_error("points[" + std::to_string(index) + "] is not finite: " + point_text(p[index]));
      throw py::value_error(message);
    case Failure::internal: throw std::runtime_error(message);
  }
  return result;
}

py::tuple constrained_arrays(const std::shared_ptr<ConstrainedResult>& r) {
  const sc::ConstrainedTriangulation& t = r->t;
  const auto N = static_cast<py::ssize_t>(t.vertices.size());
  const auto n = static_cast<py::ssize_t>(t.vertex_of.size());
  const auto T = static_cast<py::ssize_t>(t.triangle_count());
  const auto h = static_cast<py::ssize_t>(t.hull.size());
  // As arrays(): uint32 indices below 2^31 and none (2^32 - 1) viewed as int32 read as -1.
  return py::make_tuple(view<double>(r, t.vertices.data(), {N, 2}),
                        view<std::int32_t>(r, t.triangles.data(), {T, 3}),
                        view<std::int32_t>(r, t.halfedges.data(), {3 * T}),
                        view<std::int32_t>(r, t.hull.data(), {h}),
                        view<std::int32_t>(r, t.vertex_of.data(), {n}),
                        view<std::int32_t>(r, t.segment_of.data(), {3 * T}),
                        view<std::int32_t>(r, t.region.data(), {T}),
                        view<double>(r, r->attribute.data(), {T}),
                        view<std::int32_t>(r, r->neighbors.data(), {T, 3}));
}

py::object constrained_quality(const std::shared_ptr<ConstrainedResult>& r) {
  if (!r->refined) return py::none();
  const sc::RefineStats& q = r->quality;
  py::dict d;
  d["steiner_on_segments"] = q.steiner_on_segments;
  d["steiner_interior"] = q.steiner_interior;
  d["min_angle"] = q.min_angle;
  d["max_angle"] = q.max_angle;
  d["min_area"] = q.min_area;
  d["max_area"] = q.max_area;
  d["angle_histogram"] = std::vector<std::size_t>(q.angle_histogram.begin(), q.angle_histogram.end());
  d["budget_reached"] = q.budget_reached;
  py::list reported;
  for (const sc::ReportedTriangle& t : q.reported) reported.append(py::make_tuple(t.triangle, sc::to_string(t.reason)));
  d["reported"] = reported;
  d["summary"] = q.summary();
  return std::move(d);
}

py::object constrained_stats(const std::shared_ptr<ConstrainedResult>& r) {
  if (!r->has_stats) return py::none();
  py::dict d = stats_dict(r->t.stats);
  d["input_points"] = r->input_count;
  d["vertices"] = r->t.vertices.size();
  d["added_vertices"] = r->t.vertices.size() - r->input_count;
  d["segments"] = r->segments.size();
  d["triangles"] = r->t.triangle_count();
  return std::move(d);
}

// (violations as (kind, message, ()) tuples, {kind: count}, summary), like report_tuple(); the
// triangulation layer's own violations (verify()'s) are listed under their own kinds.
py::tuple verify_constrained_result(const std::shared_ptr<ConstrainedResult>& r) {
  sc::ConstrainedVerifyReport report;
  {
    py::gil_scoped_release release;
    note_gil_state();
    report = sc::verify_constrained(r->t, r->segments.data(), r->segments.size(), r->options);
  }
  py::list violations;
  py::dict counts;
  for (const sc::Violation& v : report.triangulation.violations)
    violations.append(py::make_tuple(sc::violation_name(v.kind), v.message, py::tuple(py::cast(v.indices))));
  for (std::size_t k = 0; k < report.triangulation.counts.size(); ++k)
    if (report.triangulation.counts[k] != 0)
      counts[sc::violation_name(static_cast<sc::ViolationKind>(k))] = report.triangulation.counts[k];
  for (const sc::ConstrainedViolation& v : report.violations)
    if (v.kind != sc::ConstrainedViolationKind::triangulation)
      violations.append(py::make_tuple(sc::violation_name(v.kind), v.message, py::tuple()));
  for (std::size_t k = 0; k < report.counts.size(); ++k) {
    const auto kind = static_cast<sc::ConstrainedViolationKind>(k);
    if (report.counts[k] != 0 && kind != sc::ConstrainedViolationKind::triangulation)
      counts[sc::violation_name(kind)] = report.counts[k];
  }
  if (!report.ok() && violations.empty())  // (a triangulation-layer entry without details)
    violations.append(py::make_tuple("triangulation", report.summary(), py::tuple()));
  return py::make_tuple(violations, counts, report.summary());
}

// ---- vectorised predicates ----------------------------------------------------------------
//
// Every argument arrives broadcast to one shape S + (D,) (strides may be 0); out has shape S.
// The loop walks S in C order, the last axis with pointer increments. A non-finite coordinate
// stops it and its flat index (in S) and argument are returned, so Python can name it.

template <int D>
struct PointOf;
template <>
struct PointOf<2> {
  using type = sc::Point2;
  static type read(const char* p, py::ssize_t s) {
    return {*reinterpret_cast<const double*>(p), *reinterpret_cast<const double*>(p + s)};
  }
  static bool finite(const type& q) { return std::isfinite(q.x) && std::isfinite(q.y); }
  static double times_zero(const type& q) { return 0.0 * q.x + 0.0 * q.y; }
};
template <>
struct PointOf<3> {
  using type = sc::Point3;
  static type read(const char* p, py::ssize_t s) {
    return {*reinterpret_cast<const double*>(p), *reinterpret_cast<const double*>(p + s),
            *reinterpret_cast<const double*>(p + 2 * s)};
  }
  static bool finite(const type& q) { return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z); }
  static double times_zero(const type& q) { return 0.0 * q.x + 0.0 * q.y + 0.0 * q.z; }
};

struct Orient2d { static constexpr int N = 3, D = 2;
  template <class P> static sc::Sign eval(const P* p) { return sc::orient2d(p[0], p[1], p[2]); } };
struct Incircle { static constexpr int N = 4, D = 2;
  template <class P> static sc::Sign eval(const P* p) { return sc::incircle(p[0], p[1], p[2], p[3]); } };
struct CompareDistance { static constexpr int N = 3, D = 2;
  template <class P> static sc::Sign eval(const P* p) { return sc::compare_distance(p[0], p[1], p[2]); } };
struct Orient3d { static constexpr int N = 4, D = 3;
  template <class P> static sc::Sign eval(const P* p) { return sc::orient3d(p[0], p[1], p[2], p[3]); } };
struct Insphere { static constexpr int N = 5, D = 3;
  template <class P> static sc::Sign eval(const P* p) { return sc::insphere(p[0], p[1], p[2], p[3], p[4]); } };

// Evaluates one row of S (its last axis) into o; returns (-1, -1), or the first index in the
// row holding a non-finite point and the argument holding it. Packed: (m, D) C-contiguous
// arguments, strides the compiler knows.
template <class Pred, bool Packed>
std::pair<py::ssize_t, int> run_row(const char* const* row, const py::ssize_t* inner_stride,
                                    const py::ssize_t* coord_stride, py::ssize_t inner, std::int8_t* o) {
  constexpr int N = Pred::N, D = Pred::D;
  using PT = PointOf<D>;
  using P = typename PT::type;
  for (py::ssize_t j = 0; j < inner; ++j) {
    P pts[N];
    for (int i = 0; i < N; ++i)
      pts[i] = Packed ? PT::read(row[i] + j * static_cast<py::ssize_t>(sizeof(P)), sizeof(double))
                      : PT::read(row[i] + j * inner_stride[i], coord_stride[i]);
    // 0 * x is 0 for finite x and NaN otherwise: one test for all coordinates.
    double zero = 0;
    for (int i = 0; i < N; ++i) zero += PT::times_zero(pts[i]);
    if (zero != 0) {
      for (int i = 0; i < N; ++i)
        if (!PT::finite(pts[i])) return {j, i};
    }
    o[j] = static_cast<std::int8_t>(Pred::eval(pts));
  }
  return {-1, -1};
}

// Returns (-1, -1) when all inputs were finite, else (flat index in S, argument).
template <class Pred>
std::pair<py::ssize_t, int> evaluate(const py::list& args, py::array& out) {
  constexpr int N = Pred::N, D = Pred::D;
  using PT = PointOf<D>;
  using P = typename PT::type;
  if (static_cast<int>(args.size()) != N) throw py::value_error("wrong number of arguments");
  if (!py::isinstance<py::array_t<std::int8_t>>(out) || !(out.flags() & py::array::c_style))
    throw py::value_error("out must be a C-contiguous int8 array");
  const py::ssize_t k = out.ndim();
  std::vector<py::array_t<double>> a;
  for (int i = 0; i < N; ++i) {
    py::object o = args[static_cast<std::size_t>(i)];
    if (!py::isinstance<py::array_t<double>>(o)) throw py::value_error("arguments must be float64 arrays");
    auto arr = py::reinterpret_borrow<py::array_t<double>>(o);
    if (arr.ndim() != k + 1 || arr.shape(k) != D) throw py::value_error("argument shape mismatch");
    for (py::ssize_t d = 0; d < k; ++d)
      if (arr.shape(d) != out.shape(d)) throw py::value_error("argument shape mismatch");
    a.push_back(arr);
  }
  std::int8_t* o = static_cast<std::int8_t*>(out.mutable_data());
  const py::ssize_t total = out.size();
  if (total == 0) return {-1, -1};  // (the GIL is kept for no work)
  const py::ssize_t inner = k == 0 ? 1 : out.shape(k - 1);
  const std::size_t axes = static_cast<std::size_t>(k);
  std::vector<py::ssize_t> shape(out.shape(), out.shape() + k);
  const char* base[N];
  std::vector<py::ssize_t> strides[N];  // per argument, per axis of S (bytes)
  py::ssize_t coord_stride[N], inner_stride[N];
  for (int i = 0; i < N; ++i) {
    const py::array_t<double>& ai = a[static_cast<std::size_t>(i)];
    base[i] = reinterpret_cast<const char*>(ai.data());
    strides[i].assign(ai.strides(), ai.strides() + k);
    coord_stride[i] = ai.strides()[k];
    inner_stride[i] = k == 0 ? 0 : strides[i][axes - 1];
  }
  py::gil_scoped_release release;
  note_gil_state();
  std::vector<py::ssize_t> index(axes, 0);  // odometer over the axes of S but the last
  // The common case, (m, D) C-contiguous arrays: strides the compiler knows.
  bool packed = k >= 1;
  for (int i = 0; i < N; ++i)
    packed = packed && inner_stride[i] == static_cast<py::ssize_t>(sizeof(P)) &&
             coord_stride[i] == static_cast<py::ssize_t>(sizeof(double));
  const char* row[N];
  for (py::ssize_t done = 0; done < total; done += inner) {
    for (int i = 0; i < N; ++i) {
      const char* p = base[i];
      for (std::size_t d = 0; d + 1 < axes; ++d) p += index[d] * strides[i][d];
      row[i] = p;
    }
    const auto bad = packed ? run_row<Pred, true>(row, inner_stride, coord_stride, inner, o + done)
                            : run_row<Pred, false>(row, inner_stride, coord_stride, inner, o + done);
    if (bad.first >= 0) return {done + bad.first, bad.second};
    for (std::size_t d = axes == 0 ? 0 : axes - 1; d-- > 0;) {  // advance the odometer
      if (++index[d] < shape[d]) break;
      index[d] = 0;
    }
  }
  return {-1, -1};
}

}  // namespace

PYBIND11_MODULE(_sweepcircle, m) {
  m.doc() = "sweepcircle's compiled core; use the sweepcircle package, not this module";
  py::class_<Result, std::shared_ptr<Result>>(m, "_Result")
      .def("arrays", &arrays)
      .def("stats", &stats)
      .def("verify", &verify_result);
  m.def("_triangulate", &triangulate, py::arg("points"), py::arg("kernel"), py::arg("algorithm"),
        py::arg("stats"));
  py::class_<ConstrainedResult, std::shared_ptr<ConstrainedResult>>(m, "_ConstrainedResult")
      .def("arrays", &constrained_arrays)
      .def("stats", &constrained_stats)
      .def("quality", &constrained_quality)
      .def("verify", &verify_constrained_result);
  m.def("_triangulate_constrained", &triangulate_constrained, py::arg("points"), py::arg("segments"),
        py::arg("holes"), py::arg("regions"), py::arg("domain"), py::arg("crossings"), py::arg("kernel"),
        py::arg("algorithm"), py::arg("canonical"), py::arg("stats"), py::arg("refine"), py::arg("min_angle"),
        py::arg("max_area"), py::arg("region_areas"), py::arg("max_steiner"), py::arg("protect_boundary"));
  m.def("_verify", &verify_arrays, py::arg("points"), py::arg("triangles"), py::arg("halfedges"));
  m.def("_orient2d", &evaluate<Orient2d>);
  m.def("_incircle", &evaluate<Incircle>);
  m.def("_compare_distance", &evaluate<CompareDistance>);
  m.def("_orient3d", &evaluate<Orient3d>);
  m.def("_insphere", &evaluate<Insphere>);
  m.def("_live_results", [] { return live_results.load(); });
  m.def("_last_gil_released", [] { return last_gil_released.load(); });
  m.attr("KERNEL_IDS") = py::dict(py::arg("adaptive") = static_cast<int>(KernelId::adaptive),
                                  py::arg("exact") = static_cast<int>(KernelId::exact),
                                  py::arg("float") = static_cast<int>(KernelId::floating));
  m.attr("DOMAIN_IDS") = py::dict(py::arg("keep") = static_cast<int>(sc::DomainRule::convex_hull),
                                  py::arg("remove") = static_cast<int>(sc::DomainRule::remove_exterior),
                                  py::arg("even_odd") = static_cast<int>(sc::DomainRule::even_odd));
  m.attr("CROSSING_IDS") = py::dict(py::arg("reject") = static_cast<int>(sc::CrossingPolicy::reject),
                                    py::arg("split") = static_cast<int>(sc::CrossingPolicy::split));
  m.attr("ALGORITHM_IDS") = py::dict(py::arg("auto") = static_cast<int>(sc::Algorithm::automatic),
                                     py::arg("sweep") = static_cast<int>(sc::Algorithm::sweep),
                                     py::arg("incremental") = static_cast<int>(sc::Algorithm::incremental));
}
