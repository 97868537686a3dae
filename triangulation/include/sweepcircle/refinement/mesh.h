// SPDX-License-Identifier: MIT
// sweepcircle: vertex insertion into a constrained Delaunay triangulation for refinement
// (included by refinement.h): location by an exact walk, Bowyer-Watson cavities that never cross
// a constrained or boundary edge, and the split of a subsegment through a new vertex.
//
// Invariants kept between insertions (so verify_constrained holds after every one):
//  * triangles/halfedges/segment_of/region are a valid triangulation of the domain: every new
//    triangle is checked strictly counter-clockwise by orient2d before anything is written, and
//    an insertion that would fail the check is refused, not applied;
//  * every unconstrained interior edge is locally Delaunay: the cavity is exactly the connected
//    set of triangles, seen from the new vertex without crossing a constrained edge, whose
//    circumcircle contains it strictly (exact incircle), and Lawson's flips (exact incircle)
//    repair the fan where a split point rounded off its segment leaves it non-Delaunay;
//  * triangles are never removed: a cavity of k triangles becomes k + 2 (k + 1 on the boundary),
//    the first k in the same slots, so a slot index stays a triangle.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sweepcircle {
namespace refinement_detail {

/// What locate() found.
struct Location {
  enum Kind { inside, blocked, duplicate, lost } kind;
  /// inside: the triangle containing the point (closed); blocked: the constrained or boundary
  /// half-edge the walk could not cross (the point is beyond it).
  std::uint32_t where;
};

template <class Kernel>
class RefinementMesh {
 public:
  RefinementMesh(const Kernel& kernel, ConstrainedTriangulation& r) : kernel_(kernel), r_(r) {}

  ConstrainedTriangulation& result() { return r_; }
  const Point2& point(std::uint32_t v) const { return r_.vertices[v]; }
  std::uint32_t vertex(std::uint32_t e) const { return r_.triangles[e]; }
  std::uint32_t twin(std::uint32_t e) const { return r_.halfedges[e]; }
  /// A subsegment: an edge of an input segment, or of the domain's boundary.
  bool is_subsegment(std::uint32_t e) const { return r_.segment_of[e] != none || r_.halfedges[e] == none; }
  std::size_t triangle_count() const { return r_.triangles.size() / 3; }

  Sign orient(const Point2& a, const Point2& b, const Point2& c) const { return kernel_.orient2d(a, b, c); }

  /// Walks from triangle t towards x (Devillers' visibility walk, exact orient2d; the edge tried
  /// first rotates, so the walk cannot cycle on a Delaunay mesh; a step limit guards the rest).
  Location locate(std::uint32_t t, const Point2& x) const {
    const std::size_t limit = 4 * triangle_count() + 16;
    for (std::size_t step = 0; step < limit; ++step) {
      std::uint32_t exit = none;
      for (std::uint32_t k = 0; k < 3 && exit == none; ++k) {
        const std::uint32_t e = 3 * t + (k + static_cast<std::uint32_t>(step)) % 3;
        if (orient(point(vertex(e)), point(vertex(next(e))), x) == Sign::negative) exit = e;
      }
      if (exit == none) {
        for (std::uint32_t e = 3 * t; e < 3 * t + 3; ++e)
          if (point(vertex(e)) == x) return {Location::duplicate, vertex(e)};
        // On an edge that is a subsegment: the point would split it, which only split() does.
        for (std::uint32_t e = 3 * t; e < 3 * t + 3; ++e)
          if (is_subsegment(e) && orient(point(vertex(e)), point(vertex(next(e))), x) == Sign::zero)
            return {Location::blocked, e};
        return {Location::inside, t};
      }
      if (is_subsegment(exit)) return {Location::blocked, exit};
      t = twin(exit) / 3;
    }
    return {Location::lost, none};
  }

  /// Collects the cavity of x grown from the seed triangles, and its boundary half-edges (each
  /// a -> b with the cavity on its left). `split` (a half-edge or none) is the subsegment x
  /// splits: neither it nor its twin is a boundary edge. Returns false when a new triangle
  /// (a, b, x) would not be strictly counter-clockwise.
  /// grow = false: the seeds only (the flips of commit() then restore Delaunay), the fallback
  /// when the grown cavity is refused (it can wrap around a segment's free end).
  bool cavity(const Point2& x, const std::uint32_t* seeds, std::size_t seed_count, std::uint32_t split,
              bool grow = true) {
    cavity_.clear();
    boundary_.clear();
    grown_ = grow;
    if (++generation_ == 0) {
      std::fill(in_cavity_.begin(), in_cavity_.end(), 0u);
      generation_ = 1;
    }
    in_cavity_.resize(triangle_count(), 0u);
    for (std::size_t k = 0; k < seed_count; ++k) {
      in_cavity_[seeds[k]] = generation_;
      cavity_.push_back(seeds[k]);
    }
    const std::uint32_t split_twin = split == none ? none : twin(split);
    for (std::size_t k = 0; k < cavity_.size(); ++k) {
      const std::uint32_t t = cavity_[k];
      for (std::uint32_t e = 3 * t; e < 3 * t + 3; ++e) {
        if (e == split || e == split_twin) continue;
        const std::uint32_t o = twin(e);
        if (o != none && in_cavity_[o / 3] == generation_) continue;
        if (grow && !is_subsegment(e) && in_circle(o / 3, x)) {
          in_cavity_[o / 3] = generation_;
          cavity_.push_back(o / 3);
          continue;
        }
        boundary_.push_back(e);
      }
    }
    // A disk of k triangles with every vertex on its boundary has k + 2 boundary edges (k + 1
    // when the split edge is on the domain's boundary): fewer means a vertex inside the cavity,
    // which the fan would drop (possible only when a rounded split point is off its segment).
    const std::size_t expected = cavity_.size() + (split != none && split_twin == none ? 1 : 2);
    if (boundary_.size() != expected) return false;
    for (const std::uint32_t e : boundary_)
      if (orient(point(vertex(e)), point(vertex(next(e))), x) != Sign::positive) return false;
    // A vertex twice on the boundary (the cavity wraps around a dangling segment's end): no fan.
    starts_.clear();
    for (const std::uint32_t e : boundary_) starts_.push_back(vertex(e));
    std::sort(starts_.begin(), starts_.end());
    return std::adjacent_find(starts_.begin(), starts_.end()) == starts_.end();
  }

  /// The boundary half-edges of the last cavity() that are subsegments encroached by x.
  template <class Encroached>
  void encroached_by(const Point2& x, std::vector<std::uint32_t>& out, Encroached&& encroached) const {
    out.clear();
    for (const std::uint32_t e : boundary_)
      if (is_subsegment(e) && encroached(point(vertex(e)), point(vertex(next(e))), x)) out.push_back(e);
  }

  /// Replaces the last cavity() by the fan of triangles from the new vertex x, appended to the
  /// vertices; the new triangles are listed in fresh(). When `split` (u -> w) was given, the two
  /// new edges u-x and x-w carry its segment mark.
  std::uint32_t commit(const Point2& x, std::uint32_t split) {
    const std::uint32_t v = static_cast<std::uint32_t>(r_.vertices.size());
    r_.vertices.push_back(x);
    const std::uint32_t mark = split == none ? none : r_.segment_of[split];
    const std::uint32_t split_u = split == none ? none : vertex(split), split_w = split == none ? none : vertex(next(split));
    // The outer twin, mark and region of each boundary edge, read before any slot is rewritten.
    outer_.resize(boundary_.size());
    for (std::size_t k = 0; k < boundary_.size(); ++k) {
      const std::uint32_t e = boundary_[k];
      outer_[k] = {vertex(e), vertex(next(e)), twin(e), r_.segment_of[e], r_.region[e / 3]};
    }
    fresh_.clear();
    for (std::size_t k = 0; k < outer_.size(); ++k) {
      std::uint32_t t;
      if (k < cavity_.size()) {
        t = cavity_[k];
      } else {
        t = static_cast<std::uint32_t>(triangle_count());
        r_.triangles.insert(r_.triangles.end(), 3, none);
        r_.halfedges.insert(r_.halfedges.end(), 3, none);
        r_.segment_of.insert(r_.segment_of.end(), 3, none);
        r_.region.push_back(none);
      }
      fresh_.push_back(t);
      const Outer& o = outer_[k];
      const std::uint32_t e = 3 * t;
      r_.triangles[e] = o.a;
      r_.triangles[e + 1] = o.b;
      r_.triangles[e + 2] = v;
      link(e, o.twin);
      r_.segment_of[e] = o.mark;
      r_.halfedges[e + 1] = r_.halfedges[e + 2] = none;
      r_.segment_of[e + 1] = r_.segment_of[e + 2] = none;
      r_.region[t] = o.region;
    }
    // Join the fan: b -> v of the triangle on edge (a, b) with v -> b of the one on (b, c).
    if (starting_at_.size() < r_.vertices.size()) starting_at_.resize(r_.vertices.size(), none);
    for (const std::uint32_t t : fresh_) starting_at_[vertex(3 * t)] = t;
    for (const std::uint32_t t : fresh_) {
      const std::uint32_t b = vertex(3 * t + 1), u = starting_at_[b];
      if (u != none && vertex(3 * u) == b) link(3 * t + 1, 3 * u + 2);
      if (b == split_u || b == split_w) r_.segment_of[3 * t + 1] = mark;
      if (vertex(3 * t) == split_u || vertex(3 * t) == split_w) r_.segment_of[3 * t + 2] = mark;
    }
    for (const std::uint32_t t : fresh_) starting_at_[vertex(3 * t)] = none;
    // A grown cavity of a point off every subsegment is exact Bowyer-Watson: its fan is
    // constrained Delaunay already (every triangle whose circle holds x was in the cavity).
    if (split != none || !grown_) legalize();
    return v;
  }

  const std::vector<std::uint32_t>& fresh() const { return fresh_; }

  /// Whether x is strictly inside the circumcircle of triangle t.
  bool in_circle(std::uint32_t t, const Point2& x) const {
    return kernel_.incircle(point(vertex(3 * t)), point(vertex(3 * t + 1)), point(vertex(3 * t + 2)), x) ==
           Sign::positive;
  }
  const std::vector<std::uint32_t>& cavity_triangles() const { return cavity_; }

 private:
  /// Lawson's flips from every edge of the fan until each unconstrained edge is locally
  /// Delaunay (exact incircle). A no-op in exact Bowyer-Watson; it matters after a split point
  /// rounded off its segment, whose fan can be non-Delaunay next to the segment. The triangles a
  /// flip rewrites join fresh().
  void legalize() {
    stack_.clear();
    for (const std::uint32_t t : fresh_) stack_.insert(stack_.end(), {3 * t, 3 * t + 1, 3 * t + 2});
    while (!stack_.empty()) {
      const std::uint32_t e = stack_.back();
      stack_.pop_back();
      const std::uint32_t f = twin(e);
      if (f == none || r_.segment_of[e] != none) continue;
      if (!in_circle(e / 3, point(vertex(prev(f))))) continue;
      flip(e);
      if (std::find(fresh_.begin(), fresh_.end(), f / 3) == fresh_.end()) fresh_.push_back(f / 3);
      stack_.insert(stack_.end(), {next(e), prev(e), next(f), prev(f)});
    }
  }

  //        c                      c
  //       / \                    /|\.
  //   e2 /   \ e1            e1 / | \ f2
  //     /  e  \                /  |  \.
  //    a ----- b      ->      a  e|f  b
  //     \  f  /                \  |  /
  //   f1 \   / f2            e2 \ | / f1
  //       \ /                    \|/
  //        d                      d
  /// Replaces the unconstrained edge a-b of half-edge e by c-d (a strictly convex quadrilateral:
  /// always so for an edge that is not locally Delaunay). Both triangles share a region.
  void flip(std::uint32_t e) {
    std::vector<std::uint32_t>& tri = r_.triangles;
    std::vector<std::uint32_t>& seg = r_.segment_of;
    const std::uint32_t f = twin(e);
    const std::uint32_t e1 = next(e), e2 = prev(e), f1 = next(f), f2 = prev(f);
    const std::uint32_t a = tri[e], b = tri[e1], c = tri[e2], d = tri[f2];
    const std::uint32_t te1 = twin(e1), te2 = twin(e2), tf1 = twin(f1), tf2 = twin(f2);
    const std::uint32_t se1 = seg[e1], se2 = seg[e2], sf1 = seg[f1], sf2 = seg[f2];
    tri[e] = d; tri[e1] = c; tri[e2] = a;
    tri[f] = c; tri[f1] = d; tri[f2] = b;
    link(e, f);
    link(e1, te2); seg[e1] = se2;
    link(e2, tf1); seg[e2] = sf1;
    link(f1, tf2); seg[f1] = sf2;
    link(f2, te1); seg[f2] = se1;
    seg[e] = seg[f] = none;
  }

  void link(std::uint32_t e, std::uint32_t f) {
    r_.halfedges[e] = f;
    if (f != none) r_.halfedges[f] = e;
  }

  struct Outer {
    std::uint32_t a, b, twin, mark, region;
  };

  const Kernel& kernel_;
  ConstrainedTriangulation& r_;
  std::vector<std::uint32_t> cavity_, boundary_, starts_, stack_, fresh_, in_cavity_, starting_at_;
  std::vector<Outer> outer_;
  std::uint32_t generation_ = 0;
  bool grown_ = true;  // whether the last cavity() grew by in-circle tests
};

}  // namespace refinement_detail
}  // namespace sweepcircle
