// SPDX-License-Identifier: MIT
// sweepcircle: the C API of the constrained triangulation (see
// <sweepcircle/sweepcircle_constrained.h>): copy in, call, every exception a status code.
#include <sweepcircle/sweepcircle_constrained.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <new>
#include <vector>

#include <sweepcircle/constrained.h>

namespace {

using sweepcircle::ConstrainedOptions;
using sweepcircle::ConstrainedTriangulation;
using sweepcircle::Point2;
using sweepcircle::Segment;

// What a sweepcircle_cdt owns: the result and its vertices as a plain double array (reading
// Point2s through a double* is not sanctioned by the language).
struct Owned {
  ConstrainedTriangulation r;
  std::vector<double> xy;
};

constexpr std::size_t no_index = std::numeric_limits<std::size_t>::max();

int report(sweepcircle_error* error, int status, std::size_t index, std::size_t count, const char* message) noexcept {
  if (error != nullptr) {
    error->status = status;
    error->index = index;
    error->count = count;
    std::snprintf(error->message, sizeof error->message, "%s", message);
  }
  return status;
}

void clear(sweepcircle_cdt* t) noexcept { *t = sweepcircle_cdt{}; }

std::uint32_t* data_or_null(std::vector<std::uint32_t>& v) noexcept { return v.empty() ? nullptr : v.data(); }

bool read_options(const sweepcircle_cdt_options* o, ConstrainedOptions& out, sweepcircle_error* error) {
  if (o == nullptr) return true;
  if (o->domain < 0 || o->domain > 2) {
    report(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0, "options.domain is not a SWEEPCIRCLE_DOMAIN_* value");
    return false;
  }
  if (o->crossings < 0 || o->crossings > 1) {
    report(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0, "options.crossings is not a SWEEPCIRCLE_CROSSINGS_* value");
    return false;
  }
  if ((o->num_holes > 0 && o->holes == nullptr) || (o->num_regions > 0 && o->regions == nullptr)) {
    report(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0, "options.holes or options.regions is NULL but counted");
    return false;
  }
  out.domain = static_cast<sweepcircle::DomainRule>(o->domain);
  out.crossings = o->crossings == 1 ? sweepcircle::CrossingPolicy::split : sweepcircle::CrossingPolicy::reject;
  for (std::size_t i = 0; i < o->num_holes; ++i) out.holes.push_back({o->holes[2 * i], o->holes[2 * i + 1]});
  for (std::size_t i = 0; i < o->num_regions; ++i) {
    const double* r = o->regions + 4 * i;
    out.regions.push_back({{r[0], r[1]}, r[2], r[3]});
  }
  return true;
}

}  // namespace

extern "C" int sweepcircle_triangulate_constrained(const double* xy, size_t n, const uint32_t* segments, size_t m,
                                                   const sweepcircle_cdt_options* options, sweepcircle_cdt* out,
                                                   sweepcircle_error* error) noexcept {
  if (out == nullptr) return report(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0, "out is NULL");
  clear(out);
  if ((n > 0 && xy == nullptr) || (m > 0 && segments == nullptr))
    return report(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0, "xy or segments is NULL but counted");
  try {
    ConstrainedOptions o;
    if (!read_options(options, o, error)) return error ? error->status : SWEEPCIRCLE_INVALID_ARGUMENT;
    std::vector<Point2> points(n);
    for (std::size_t i = 0; i < n; ++i) points[i] = {xy[2 * i], xy[2 * i + 1]};
    std::vector<Segment> s(m);
    for (std::size_t k = 0; k < m; ++k) s[k] = {segments[2 * k], segments[2 * k + 1]};
    auto* owned = new Owned{sweepcircle::triangulate_constrained(points.data(), n, s.data(), m, o), {}};
    ConstrainedTriangulation* r = &owned->r;
    for (const Point2& p : r->vertices) owned->xy.insert(owned->xy.end(), {p.x, p.y});
    std::vector<Point2>().swap(r->vertices);
    out->num_points = n;
    out->num_vertices = owned->xy.size() / 2;
    out->vertices = owned->xy.empty() ? nullptr : owned->xy.data();
    out->num_triangles = r->triangle_count();
    out->triangles = data_or_null(r->triangles);
    out->halfedges = data_or_null(r->halfedges);
    out->segment_of = data_or_null(r->segment_of);
    out->region = data_or_null(r->region);
    out->num_hull = r->hull.size();
    out->hull = data_or_null(r->hull);
    out->vertex_of = data_or_null(r->vertex_of);
    out->internal_ = owned;
    return report(error, SWEEPCIRCLE_OK, no_index, 0, "");
  } catch (const sweepcircle::SegmentError& e) {  // crossing (or unsplittable) segments, or one naming no point
    if (e.second() != sweepcircle::SegmentError::none)
      return report(error, SWEEPCIRCLE_SEGMENTS_CROSS, e.first(), e.second(), e.what());
    return report(error, SWEEPCIRCLE_BAD_SEGMENT, e.first(), 0, e.what());
  } catch (const sweepcircle::InvalidInputError& e) {  // a point's: as triangulate()'s
    const std::size_t i = e.index();
    if (i < n && (!std::isfinite(xy[2 * i]) || !std::isfinite(xy[2 * i + 1])))
      return report(error, SWEEPCIRCLE_NON_FINITE_INPUT, i, 0, e.what());
    return report(error, SWEEPCIRCLE_TOO_MANY_POINTS, no_index, 0, e.what());
  } catch (const std::bad_alloc&) {
    return report(error, SWEEPCIRCLE_OUT_OF_MEMORY, no_index, 0, "out of memory");
  } catch (const std::exception& e) {
    return report(error, SWEEPCIRCLE_INTERNAL_ERROR, no_index, 0, e.what());
  } catch (...) {
    return report(error, SWEEPCIRCLE_INTERNAL_ERROR, no_index, 0, "internal error: unknown exception");
  }
}

extern "C" void sweepcircle_cdt_free(sweepcircle_cdt* t) noexcept {
  if (t == nullptr) return;
  delete static_cast<Owned*>(t->internal_);
  clear(t);
}

extern "C" int sweepcircle_verify_constrained(const sweepcircle_cdt* t, const uint32_t* segments, size_t m,
                                              const sweepcircle_cdt_options* options,
                                              sweepcircle_error* error) noexcept {
  if (t == nullptr || (m > 0 && segments == nullptr))
    return report(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0, "t or segments is NULL");
  try {
    ConstrainedOptions o;
    if (!read_options(options, o, error)) return error ? error->status : SWEEPCIRCLE_INVALID_ARGUMENT;
    // Rebuilt from the arrays, so a caller's edits are what gets judged.
    ConstrainedTriangulation r;
    const std::size_t E = 3 * t->num_triangles;
    if ((t->num_vertices > 0 && t->vertices == nullptr) ||
        (E > 0 && (!t->triangles || !t->halfedges || !t->segment_of || !t->region)) ||
        (t->num_hull > 0 && !t->hull) || (t->num_points > 0 && !t->vertex_of))
      return report(error, SWEEPCIRCLE_INVALID_ARGUMENT, no_index, 0, "an array of t is NULL but counted");
    for (std::size_t i = 0; i < t->num_vertices; ++i) r.vertices.push_back({t->vertices[2 * i], t->vertices[2 * i + 1]});
    if (E > 0) {
      r.triangles.assign(t->triangles, t->triangles + E);
      r.halfedges.assign(t->halfedges, t->halfedges + E);
      r.segment_of.assign(t->segment_of, t->segment_of + E);
      r.region.assign(t->region, t->region + t->num_triangles);
    }
    if (t->num_hull > 0) r.hull.assign(t->hull, t->hull + t->num_hull);
    if (t->num_points > 0) r.vertex_of.assign(t->vertex_of, t->vertex_of + t->num_points);
    std::vector<Segment> s(m);
    for (std::size_t k = 0; k < m; ++k) s[k] = {segments[2 * k], segments[2 * k + 1]};
    const sweepcircle::ConstrainedVerifyReport v = sweepcircle::verify_constrained(r, s.data(), m, o);
    if (v.ok()) return report(error, SWEEPCIRCLE_OK, no_index, 0, "");
    std::size_t count = 0;
    for (std::size_t c : v.counts) count += c;
    return report(error, SWEEPCIRCLE_NOT_CONSTRAINED_DELAUNAY, no_index, count, v.summary().c_str());
  } catch (const std::bad_alloc&) {
    return report(error, SWEEPCIRCLE_OUT_OF_MEMORY, no_index, 0, "out of memory");
  } catch (const std::exception& e) {
    return report(error, SWEEPCIRCLE_INTERNAL_ERROR, no_index, 0, e.what());
  }
}
