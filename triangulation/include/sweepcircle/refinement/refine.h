// SPDX-License-Identifier: MIT
// sweepcircle: refine(), Delaunay refinement of a constrained triangulation (included by
// refinement.h; see there for what it guarantees).
//
// The loop is Ruppert's: encroached subsegments first (split, on concentric shells near input
// vertices), then one bad triangle: its off-centre or circumcentre is located from it; a point
// beyond a subsegment, or encroaching subsegments, is not inserted, the subsegments are split
// instead. Queues hold (slot, vertices) so an entry whose slot was rewritten is recognised.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include "../detail/huge_pages.h"

namespace sweepcircle {
namespace refinement_detail {

/// A priority queue of items by an integer rank, lowest first, first in first out within a rank:
/// buckets, so push and pop cost O(1) besides the scan to the next non-empty bucket.
template <class Item>
class ShortestEdgeFirst {
 public:
  void push(const Item& item, int rank) {
    if (buckets_.empty()) base_ = rank - 64, buckets_.resize(128);
    if (rank < base_) {  // grow downwards
      const std::size_t more = static_cast<std::size_t>(base_ - rank) + 64;
      buckets_.insert(buckets_.begin(), more, Bucket{});
      base_ -= static_cast<int>(more);
      lowest_ += more;
    }
    const std::size_t k = static_cast<std::size_t>(rank - base_);
    if (k >= buckets_.size()) buckets_.resize(k + 64);
    buckets_[k].items.push_back(item);
    lowest_ = std::min(lowest_, k);
    ++size_;
  }
  bool empty() const { return size_ == 0; }
  /// The first item of the lowest rank (the queue must not be empty).
  Item pop() {
    while (buckets_[lowest_].head == buckets_[lowest_].items.size()) ++lowest_;
    Bucket& b = buckets_[lowest_];
    const Item item = b.items[b.head++];
    if (b.head == b.items.size()) b.items.clear(), b.head = 0;
    --size_;
    return item;
  }

 private:
  struct Bucket {
    std::vector<Item> items;
    std::size_t head = 0;
  };
  std::vector<Bucket> buckets_;
  int base_ = 0;
  std::size_t lowest_ = std::numeric_limits<std::size_t>::max(), size_ = 0;
};

template <class Kernel>
class Refiner {
 public:
  Refiner(ConstrainedTriangulation& r, const Segment* segments, std::size_t m, const ConstrainedOptions& domain,
          const RefineOptions& options, const Kernel& kernel)
      : mesh_(kernel, r), r_(r), segments_(segments), m_(m), domain_(domain), options_(options) {
    input_count_ = static_cast<std::uint32_t>(r.vertex_of.size());
    on_segment_.assign(r.vertices.size(), none);
    full_hull_ = domain.domain == DomainRule::convex_hull && domain.holes.empty();
    holes_by_x_ = domain.holes;
    std::sort(holes_by_x_.begin(), holes_by_x_.end(), [](const Point2& a, const Point2& b) { return a.x < b.x; });
    const double bound = options.min_angle_degrees / degrees_per_radian;
    if (options.off_centres && bound > 0 && bound < 1.0) {
      const double c = std::cos(bound);
      off_constant_ = 0.475 * std::sqrt((1 + c) / (1 - c));
    }
  }

  RefineStats run() {
    // No bound, nothing to do (Triangle's -p without -q or -a adds no point either).
    const bool area_bounds = options_.max_area > 0 ||
                             (options_.region_areas && std::any_of(domain_.regions.begin(), domain_.regions.end(),
                                                                   [](const RegionSeed& s) { return s.max_area > 0; }));
    if (!(options_.min_angle_degrees > 0) && !area_bounds) {
      measure_quality(r_, stats_);
      return stats_;
    }
    reserve_for_area_bound();
    for (std::uint32_t t = 0; t < mesh_.triangle_count(); ++t) queue_triangle(t);
    for (std::uint32_t e = 0; e < 3 * mesh_.triangle_count(); ++e) queue_if_encroached(e);
    for (;;) {
      while (!encroached_.empty() && !stats_.budget_reached) {
        const Entry s = encroached_.front();
        encroached_.pop_front();
        // c = 1: queued because a rejected point encroached it, split whatever the apexes.
        if (!current_edge(s) || (s.c == 0 && !encroached_now(s.slot))) continue;
        split_subsegment(s.slot);
      }
      if (stats_.budget_reached || bad_.empty()) break;
      const Entry t = bad_.pop();
      if (!current_triangle(t) || !defect(r_, domain_, options_, t.slot, sin2_bound_).any()) continue;
      fix_triangle(t.slot);
    }
    measure_quality(r_, stats_);
    for (std::uint32_t t = 0; t < mesh_.triangle_count(); ++t) {
      if (!defect(r_, domain_, options_, t, sin2_bound_).any()) continue;
      const auto it = reasons_.find(key(t));
      const UnfixableReason why = it != reasons_.end() ? it->second
                                  : stats_.budget_reached ? UnfixableReason::budget_reached
                                                          : UnfixableReason::insertion_refused;
      stats_.reported.push_back({t, why});
    }
    return stats_;
  }

 private:
  /// A queued triangle slot or half-edge with the vertices it had.
  struct Entry {
    std::uint32_t slot, a, b, c;
  };
  using Key = std::array<std::uint32_t, 3>;

  /// Under a global area bound A the mesh ends with about 2 (domain area) / A triangles (each
  /// about half the bound): room for a quarter more is reserved (huge pages where Linux has
  /// them), so the arrays are neither copied as they grow nor faulted in 4 KiB pages.
  void reserve_for_area_bound() {
    if (!(options_.max_area > 0)) return;
    double total = 0;
    for (std::uint32_t t = 0; t < mesh_.triangle_count(); ++t)
      total += shape(r_.vertices[r_.triangles[3 * t]], r_.vertices[r_.triangles[3 * t + 1]], r_.vertices[r_.triangles[3 * t + 2]]).area;
    // Each Steiner point adds about two triangles: the budget caps what can come. Beyond 2^26
    // triangles (3 GB of arrays) nothing is reserved ahead: the arrays grow as they go.
    const double budget = static_cast<double>(mesh_.triangle_count()) + 2.2 * static_cast<double>(options_.max_steiner);
    const double estimate = std::min(2.5 * total / options_.max_area, budget);
    if (!(estimate > static_cast<double>(mesh_.triangle_count())) || estimate > double(1u << 26)) return;
    const auto triangles = static_cast<std::size_t>(estimate);
    detail::reserve_huge(r_.triangles, 3 * triangles);
    detail::reserve_huge(r_.halfedges, 3 * triangles);
    detail::reserve_huge(r_.segment_of, 3 * triangles);
    detail::reserve_huge(r_.region, triangles);
    detail::reserve_huge(r_.vertices, triangles / 2 + r_.vertices.size());
  }

  /// The bad-triangle queue's rank of t: its shortest edge's length in half-octaves (Triangle's
  /// order: the triangles with the shortest edges are fixed first, which keeps refinement at high
  /// angle bounds from cascading), from the scaled edge vectors (no over- or underflow).
  int shortest_edge_rank(std::uint32_t t) const {
    Point2 u, v;
    const int exponent = edge_vectors(mesh_.point(mesh_.vertex(3 * t)), mesh_.point(mesh_.vertex(3 * t + 1)),
                                      mesh_.point(mesh_.vertex(3 * t + 2)), u, v);
    const Point2 w{v.x - u.x, v.y - u.y};
    const double shortest = std::min({dot(u, u), dot(v, v), dot(w, w)});
    constexpr int lowest = -9000;  // below every finite length's rank (|e + 2 exponent| < 4300)
    if (!(shortest > 0) || !std::isfinite(shortest)) return lowest;
    int e = 0;
    const double mantissa = std::frexp(shortest, &e);  // shortest = mantissa 2^e, mantissa in [0.5, 1)
    return std::max(lowest, 2 * (e + 2 * exponent) + (mantissa > 0.7071067811865476 ? 1 : 0));
  }

  Key key(std::uint32_t t) const {
    Key k{mesh_.vertex(3 * t), mesh_.vertex(3 * t + 1), mesh_.vertex(3 * t + 2)};
    std::sort(k.begin(), k.end());
    return k;
  }
  bool current_triangle(const Entry& t) const {
    return mesh_.vertex(3 * t.slot) == t.a && mesh_.vertex(3 * t.slot + 1) == t.b && mesh_.vertex(3 * t.slot + 2) == t.c;
  }
  bool current_edge(const Entry& s) const {
    return s.slot < 3 * mesh_.triangle_count() && mesh_.vertex(s.slot) == s.a && mesh_.vertex(next(s.slot)) == s.b &&
           mesh_.is_subsegment(s.slot);
  }
  void queue_triangle(std::uint32_t t) {
    if (defect(r_, domain_, options_, t, sin2_bound_).any())
      bad_.push({t, mesh_.vertex(3 * t), mesh_.vertex(3 * t + 1), mesh_.vertex(3 * t + 2)}, shortest_edge_rank(t));
  }
  std::uint64_t edge_key(std::uint32_t e) const {
    const std::uint64_t u = mesh_.vertex(e), w = mesh_.vertex(next(e));
    return std::min(u, w) << 32 | std::max(u, w);
  }
  /// Whether the subsegment of e may be split at all.
  bool splittable(std::uint32_t e) const {
    if (options_.protect_boundary && mesh_.twin(e) == none) return false;
    return failed_splits_.count(edge_key(e)) == 0;
  }
  /// Whether an apex of the subsegment of e (on either side) is inside its diametral lens.
  bool encroached_now(std::uint32_t e) const {
    const Point2 &a = mesh_.point(mesh_.vertex(e)), &b = mesh_.point(mesh_.vertex(next(e)));
    if (encroaches_lens(a, b, mesh_.point(mesh_.vertex(prev(e))), lens_)) return true;
    const std::uint32_t o = mesh_.twin(e);
    return o != none && encroaches_lens(a, b, mesh_.point(mesh_.vertex(prev(o))), lens_);
  }
  void queue_if_encroached(std::uint32_t e) {
    if (!mesh_.is_subsegment(e) || (mesh_.twin(e) != none && mesh_.twin(e) < e)) return;
    if (splittable(e) && encroached_now(e)) encroached_.push_back({e, mesh_.vertex(e), mesh_.vertex(next(e)), 0});
  }
  void queue_fresh() {
    for (const std::uint32_t t : mesh_.fresh()) {
      queue_triangle(t);
      for (std::uint32_t e = 3 * t; e < 3 * t + 3; ++e) queue_if_encroached(e);
    }
  }
  bool budget_left() {
    if (stats_.steiner_points() < options_.max_steiner) return true;
    stats_.budget_reached = true;
    return false;
  }

  /// The fraction of the way from u to w where the subsegment u-w is split: half-way, or on the
  /// concentric shell (a power of two from an input vertex) nearest half-way when exactly one
  /// end is an input vertex, so subsegments around a small input angle are split at the same
  /// radii and do not encroach each other endlessly (Ruppert's modified split, Shewchuk 1997).
  double split_fraction(std::uint32_t u, std::uint32_t w) const {
    const bool u_input = u < input_count_, w_input = w < input_count_;
    if (u_input == w_input) return 0.5;
    const double L = length(mesh_.point(u), mesh_.point(w));
    if (!(L > 0) || !std::isfinite(L)) return 0.5;
    int k = 0;
    const double mantissa = std::frexp(0.5 * L, &k);  // L/2 = mantissa 2^k, mantissa in [0.5, 1)
    const double shell = std::ldexp(1.0, mantissa < 0.7071067811865476 ? k - 1 : k);
    const double f = std::min(0.75, std::max(0.25, shell / L));
    return u_input ? f : 1 - f;
  }

  /// Splits the subsegment of half-edge e; false (and the pair remembered) when it cannot be.
  bool split_subsegment(std::uint32_t e) {
    if (!splittable(e)) return false;
    if (!budget_left()) return false;
    const std::uint32_t u = mesh_.vertex(e), w = mesh_.vertex(next(e)), s = r_.segment_of[e];
    const bool boundary = mesh_.twin(e) == none;
    const Point2 pu = mesh_.point(u), pw = mesh_.point(w);  // copies: commit() grows the vertices
    Point2 a = pu, b = pw;
    if (s != none && s < m_) {
      a = r_.vertices[r_.vertex_of[segments_[s].a]];
      b = r_.vertices[r_.vertex_of[segments_[s].b]];
    }
    const Point2 target = point_along(pu, pw, split_fraction(u, w), a, b);
    if (!std::isfinite(target.x) || !std::isfinite(target.y)) return fail_split(e);
    // The doubles within an ulp of target, strictly inside u-w (for a segment on the domain's
    // boundary, when none of them may be used, the nearest ring of up to max_ring ulps with
    // one): those exactly on the input line first, then the others, nearest first; the first
    // whose cavity is valid is inserted. An edge of the convex hull (the whole hull is the
    // domain) takes a point on its line, or outside it with the hull still convex at both ends,
    // so the mesh stays a triangulation of the convex hull of its vertices. (Wider rings on hull
    // edges made guitar_no_box of the CDT fixtures refine without end: not used there.)
    const bool up = lexicographically_less(pu, pw);
    const Point2 &lo = up ? pu : pw, &hi = up ? pw : pu;
    const bool hull_edge = boundary && (full_hull_ || s == none);
    std::size_t hull_at = r_.hull.size();  // index of u in the hull, when u -> w is a hull edge
    for (std::size_t i = 0; boundary && i < r_.hull.size(); ++i)
      if (r_.hull[i] == u && r_.hull[(i + 1) % r_.hull.size()] == w) hull_at = i;
    if (hull_edge && hull_at == r_.hull.size()) return fail_split(e);
    // The side of the input line the kept triangle of e lies on (its apex's).
    const Sign kept_side = boundary ? mesh_.orient(a, b, mesh_.point(mesh_.vertex(prev(e)))) : Sign::zero;
    candidates_.clear();
    const auto consider = [&](const Point2& c) {
      if (!std::isfinite(c.x) || !std::isfinite(c.y)) return;
      if (!lexicographically_less(lo, c) || !lexicographically_less(c, hi)) return;
      const Sign line_side = mesh_.orient(a, b, c);
      // A segment on the domain's boundary (one side eaten: a hole, the exterior) takes a point
      // on the kept side of the subsegment, or beyond it but not beyond the input line: the
      // kept domain never reaches past the segment into what was eaten (a hole seed a few
      // ulps from a segment stays eaten). Between a subsegment of rounded crossing points and
      // the input line lies a sliver, and a hole seed in it (or on the subsegment) stays
      // eaten too: the point must not bring it inside.
      if (boundary && !hull_edge && mesh_.orient(pu, pw, c) == Sign::negative &&
          (kept_side == Sign::zero || (line_side != Sign::zero && line_side != kept_side) ||
           grows_over_hole_seed(pu, pw, c)))
        return;
      if (hull_edge) {
        const std::size_t H = r_.hull.size();
        const Point2 &z = mesh_.point(r_.hull[(hull_at + H - 1) % H]), &y = mesh_.point(r_.hull[(hull_at + 2) % H]);
        const Sign side = mesh_.orient(pu, pw, c);
        if (side == Sign::positive) return;
        if (side == Sign::negative && (mesh_.orient(z, pu, c) != Sign::positive || mesh_.orient(c, pw, y) != Sign::positive ||
                                       grows_over_hole_seed(pu, pw, c)))
          return;
      }
      candidates_.push_back({line_side == Sign::zero ? 0.0 : 1.0, std::abs(c.x - target.x) + std::abs(c.y - target.y), c});
    };
    // Rings of doubles around target, one ulp per coordinate wider each: the rounded projection
    // can be a few ulps off the line (then the ring of one ulp may lie wholly beyond it).
    // (Offsets in the order 0, -1, +1, -2, +2, ...: the sort below is not stable, and its ties
    // decide between equally near candidates.)
    const auto offset = [](int k) { return k % 2 ? -(k + 1) / 2 : k / 2; };
    const int rings = boundary && !hull_edge ? max_ring : 1;
    for (int r = 1; r <= rings && candidates_.empty(); ++r)
      for (int i = 0; i <= 2 * r; ++i)
        for (int j = 0; j <= 2 * r; ++j)
          if (r == 1 || std::max(i, j) >= 2 * r - 1)
            consider({detail::ulps_away(target.x, offset(i)), detail::ulps_away(target.y, offset(j))});
    std::sort(candidates_.begin(), candidates_.end(), [](const Candidate& p, const Candidate& q) {
      return p.off_line != q.off_line ? p.off_line < q.off_line : p.distance < q.distance;
    });
    const std::uint32_t seeds[2] = {e / 3, boundary ? 0u : mesh_.twin(e) / 3};
    const Candidate* chosen = nullptr;
    for (const bool grow : {true, false}) {
      for (const Candidate& c : candidates_)
        if (mesh_.cavity(c.point, seeds, boundary ? 1 : 2, e, grow)) {
          chosen = &c;
          break;
        }
      if (chosen != nullptr) break;
    }
    if (chosen == nullptr) return fail_split(e);
    const Point2 x = chosen->point;
    const std::uint32_t v = mesh_.commit(x, e);
    on_segment_.push_back(s);
    ++stats_.steiner_on_segments;
    // On the hull's line or outside it: a new hull vertex (inside, the hull is unchanged).
    if (hull_at < r_.hull.size() && mesh_.orient(pu, pw, x) != Sign::positive)
      r_.hull.insert(r_.hull.begin() + static_cast<std::ptrdiff_t>(hull_at + 1), v);
    queue_fresh();
    return true;
  }
  /// Whether a split point c beyond boundary edge u -> w (the kept side on its left) would bring
  /// a hole seed strictly inside the domain: a seed in triangle (u, c, w) or on the old edge's
  /// interior. Beyond a hull edge, a seed outside every triangle does nothing
  /// (ConstrainedOptions::holes), and must not start doing something after refinement grew the
  /// hull over it; beyond a segment, the seed ate what lies there.
  bool grows_over_hole_seed(const Point2& u, const Point2& w, const Point2& c) const {
    const double x0 = std::min({u.x, w.x, c.x}), x1 = std::max({u.x, w.x, c.x});
    const double y0 = std::min({u.y, w.y, c.y}), y1 = std::max({u.y, w.y, c.y});
    auto it = std::lower_bound(holes_by_x_.begin(), holes_by_x_.end(), x0,
                               [](const Point2& h, double x) { return h.x < x; });
    for (; it != holes_by_x_.end() && it->x <= x1; ++it) {
      const Point2& h = *it;
      if (h.y < y0 || h.y > y1) continue;
      if (mesh_.orient(u, c, h) == Sign::positive && mesh_.orient(c, w, h) == Sign::positive &&
          mesh_.orient(w, u, h) != Sign::negative)
        return true;
    }
    return false;
  }
  bool fail_split(std::uint32_t e) {
    failed_splits_.insert(edge_key(e));
    return false;
  }

  void report(std::uint32_t t, UnfixableReason why) { reasons_[key(t)] = why; }

  /// Whether the smallest angle of t, at vertex r between its edges to p and q, cannot be
  /// improved: both edges are subsegments meeting at an input vertex, or p and q lie on two
  /// segments from one input vertex at the same shell radius (Shewchuk's seditious edge).
  bool input_angle(std::uint32_t t, std::uint32_t k) const {
    const std::uint32_t r = mesh_.vertex(3 * t + k), p = mesh_.vertex(3 * t + (k + 1) % 3), q = mesh_.vertex(3 * t + (k + 2) % 3);
    if (r < input_count_ && mesh_.is_subsegment(3 * t + k) && mesh_.is_subsegment(3 * t + (k + 2) % 3)) return true;
    const std::uint32_t sp = on_segment_[p], sq = on_segment_[q];
    if (sp == none || sq == none || sp == sq || sp >= m_ || sq >= m_) return false;
    const std::uint32_t ends_p[2] = {r_.vertex_of[segments_[sp].a], r_.vertex_of[segments_[sp].b]};
    const std::uint32_t ends_q[2] = {r_.vertex_of[segments_[sq].a], r_.vertex_of[segments_[sq].b]};
    for (const std::uint32_t o : ends_p) {
      if (o != ends_q[0] && o != ends_q[1]) continue;
      const double dp = length(mesh_.point(o), mesh_.point(p)), dq = length(mesh_.point(o), mesh_.point(q));
      const std::array<double, 3> at = angles(mesh_.point(o), mesh_.point(p), mesh_.point(q));
      if (dp < 1.001 * dq && dq < 1.001 * dp && at[0] * degrees_per_radian < 60) return true;
    }
    return false;
  }

  void fix_triangle(std::uint32_t t) {
    const Point2 &a = mesh_.point(mesh_.vertex(3 * t)), &b = mesh_.point(mesh_.vertex(3 * t + 1)),
                 &c = mesh_.point(mesh_.vertex(3 * t + 2));
    // The smallest angle is at the vertex opposite the shortest edge.
    Point2 u, v;
    edge_vectors(a, b, c, u, v);
    const Point2 w{v.x - u.x, v.y - u.y};
    const std::array<double, 3> opposite = {dot(w, w), dot(v, v), dot(u, u)};
    const std::uint32_t k = static_cast<std::uint32_t>(std::min_element(opposite.begin(), opposite.end()) - opposite.begin());
    const Defect d = defect(r_, domain_, options_, t, sin2_bound_);
    if (!d.area && input_angle(t, k)) return report(t, UnfixableReason::small_input_angle);
    // p-q, opposite the smallest angle, is the shortest edge; (p, q, r) is counter-clockwise.
    const Point2 &p = mesh_.point(mesh_.vertex(3 * t + (k + 1) % 3)), &q = mesh_.point(mesh_.vertex(3 * t + (k + 2) % 3)),
                 &r = mesh_.point(mesh_.vertex(3 * t + k));
    Point2 x = steiner_point(p, q, r, d.angle ? off_constant_ : 0.0);
    if (!std::isfinite(x.x) || !std::isfinite(x.y)) return report(t, UnfixableReason::insertion_refused);
    // A rounded circumcentre can fall on or just outside t's circle: t would then survive its
    // own point. Pulled towards the midpoint of p-q (inside the circle) until strictly inside.
    for (int k = 0; k < 8 && mesh_.in_circle(t, x) == false; ++k) {
      const Point2 mid{0.5 * p.x + 0.5 * q.x, 0.5 * p.y + 0.5 * q.y};
      x = {mid.x + 0.99 * (x.x - mid.x), mid.y + 0.99 * (x.y - mid.y)};
    }
    const Location where = mesh_.locate(t, x);
    if (where.kind == Location::blocked) {
      // Beyond a subsegment (or on it): that subsegment is split instead (Ruppert).
      if (!splittable(where.where) && options_.protect_boundary && mesh_.twin(where.where) == none)
        return report(t, UnfixableReason::boundary_protected);
      const std::uint32_t e = where.where;
      const bool hull_edge = mesh_.twin(e) == none && (full_hull_ || r_.segment_of[e] == none);
      if (!split_subsegment(e) && !stats_.budget_reached)
        report(t, hull_edge ? UnfixableReason::hull_edge_unsplittable : UnfixableReason::insertion_refused);
      else requeue(t);
      return;
    }
    if (where.kind != Location::inside) return report(t, UnfixableReason::insertion_refused);
    if (!budget_left()) return;
    const std::uint32_t seed = where.where;
    if (!mesh_.cavity(x, &seed, 1, none) && !mesh_.cavity(x, &seed, 1, none, false))
      return report(t, UnfixableReason::insertion_refused);
    mesh_.encroached_by(x, encroached_scratch_,
                        [this](const Point2& a, const Point2& b, const Point2& p) { return encroaches_lens(a, b, p, lens_); });
    bool deferred = false;
    for (const std::uint32_t e : encroached_scratch_) {
      if (!splittable(e)) continue;
      encroached_.push_back({e, mesh_.vertex(e), mesh_.vertex(next(e)), 1});
      deferred = true;
    }
    if (deferred) return requeue(t);
    mesh_.commit(x, none);
    on_segment_.push_back(none);
    ++stats_.steiner_interior;
    queue_fresh();
    queue_triangle(t);  // when t was not in the cavity (a stale entry is skipped)
  }
  void requeue(std::uint32_t t) {
    if (current_slot_is_triangle(t)) queue_triangle(t);
  }
  bool current_slot_is_triangle(std::uint32_t t) const { return t < mesh_.triangle_count(); }

  RefinementMesh<Kernel> mesh_;
  ConstrainedTriangulation& r_;
  const Segment* segments_;
  std::size_t m_;
  const ConstrainedOptions& domain_;
  const RefineOptions& options_;
  const double sin2_bound_ = min_angle_sin2(options_);  // defect()'s angle bound, computed once
  const double lens_ = lens_constant(options_.min_angle_degrees);  // encroachment: the lens
  std::uint32_t input_count_ = 0;
  std::vector<std::uint32_t> on_segment_;  // per vertex: the input segment a split put it on
  bool full_hull_ = false;
  double off_constant_ = 0;
  std::deque<Entry> encroached_;
  ShortestEdgeFirst<Entry> bad_;
  std::vector<Point2> holes_by_x_;  // the hole seeds, by x (grows_over_hole_seed)
  std::set<std::uint64_t> failed_splits_;
  std::map<Key, UnfixableReason> reasons_;
  std::vector<std::uint32_t> encroached_scratch_;
  /// The widest ring of split point candidates around the rounded projection (ulps).
  static constexpr int max_ring = 4;
  struct Candidate {
    double off_line, distance;
    Point2 point;
  };
  std::vector<Candidate> candidates_;
  RefineStats stats_;
};

}  // namespace refinement_detail

/// Refines r (a result of triangulate_constrained(points, n, segments, m, domain)) in place to
/// the bounds of `options`; see refinement.h.
template <class Kernel>
RefineStats refine(ConstrainedTriangulation& r, const Segment* segments, std::size_t m,
                   const ConstrainedOptions& domain, const RefineOptions& options, Kernel& kernel) {
  static_assert(is_triangulation_kernel_v<Kernel>,
                "refine: Kernel must provide orient2d and incircle (see kernel_concept.h)");
  return refinement_detail::Refiner<Kernel>(r, segments, m, domain, options, kernel).run();
}

/// The same with a default-constructed Kernel.
template <class Kernel = AdaptiveKernel>
RefineStats refine(ConstrainedTriangulation& r, const Segment* segments, std::size_t m,
                   const ConstrainedOptions& domain = {}, const RefineOptions& options = {}) {
  Kernel kernel{};
  return refine(r, segments, m, domain, options, kernel);
}

}  // namespace sweepcircle
