// SPDX-License-Identifier: MIT
// sweepcircle: the frontier -- a hash table over a circular doubly linked list (paper, Section 4,
// Figure 10). After the sweep (and throughout incremental insertion) the same list is the convex
// hull.
//
// The list holds the frontier vertices counter-clockwise around the pole O. For each frontier
// vertex v, edge[v] is the half-edge v -> next(v) of the triangle inside the frontier (the
// paper's "rightmost triangle" pointer). The table, h = 1 + floor(n / k) entries over a
// pseudo-angle around O, holds for each bucket the last vertex put there, or none; a vertex
// leaving the frontier clears its own entry (forget), so every entry is live during the sweep.
// The table is only a hint: where a site is on the frontier is decided by exact orientation
// tests (sweep_circle.h). The frontier owns these invariants: callers change it only through
// attach, detach and edge_moved.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "huge_pages.h"
#include "mesh.h"

namespace sweepcircle {
namespace detail {

class Frontier {
 public:
  std::uint32_t size = 0;      ///< vertices on the frontier
  std::uint32_t start = none;  ///< some vertex on the frontier

  /// An empty frontier over `vertices` vertices, with a hash table of `hash_size` buckets, over
  /// the mesh's vertex array (next() reads where a frontier half-edge ends).
  void init(std::uint32_t vertices, std::size_t hash_size, const std::vector<std::uint32_t>& mesh_tri) {
    prev_.assign(vertices, none);
    edge_.assign(vertices, none);
    table_.assign(hash_size, none);
    tri_ = &mesh_tri;
    size = 0;
    start = none;
  }
  /// The frontier of one counter-clockwise triangle (a, b, c) whose first half-edge is e (a->b).
  void init_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t e) {
    prev_[a] = c, prev_[b] = a, prev_[c] = b;
    edge_[a] = e, edge_[b] = e + 1, edge_[c] = e + 2;
    size = 3;
    start = a;
  }

  bool contains(std::uint32_t v) const noexcept { return edge_[v] != none; }
  std::uint32_t next(std::uint32_t v) const noexcept { return (*tri_)[next_halfedge(edge_[v])]; }
  std::uint32_t prev(std::uint32_t v) const noexcept { return prev_[v]; }
  /// The frontier half-edge v -> next(v).
  std::uint32_t edge(std::uint32_t v) const noexcept { return edge_[v]; }
  std::size_t hash_size() const noexcept { return table_.size(); }

  /// Puts v between a and b (a -> v -> b); ea is the new half-edge a -> v, ev the half-edge v -> b.
  void attach(std::uint32_t a, std::uint32_t v, std::uint32_t b, std::uint32_t ea, std::uint32_t ev) noexcept {
    prev_[v] = a;
    prev_[b] = v;
    edge_[a] = ea;
    edge_[v] = ev;
    ++size;
  }
  /// Takes v off the frontier; its neighbours a -> v -> b become a -> b along half-edge eab.
  void detach(std::uint32_t v, std::uint32_t eab) noexcept {
    const std::uint32_t a = prev_[v], b = next(v);
    prev_[b] = a;
    edge_[a] = eab;
    edge_[v] = none;
    prev_[v] = none;
    if (start == v) start = b;
    --size;
  }
  /// The frontier half-edge starting at v now has the id e (a flip or a split moved it).
  void edge_moved(std::uint32_t v, std::uint32_t e) noexcept { edge_[v] = e; }

  // ---- the hash table (only a hint) --------------------------------------------------------
  std::uint32_t bucket(double pseudo_angle) const noexcept {
    const auto h = static_cast<std::uint32_t>(table_.size());
    const auto b = static_cast<std::uint32_t>(pseudo_angle * h);
    return b < h ? b : h - 1;
  }
  /// v (on the frontier) becomes its bucket's entry.
  void remember(std::uint32_t v, double pseudo_angle) noexcept { table_[bucket(pseudo_angle)] = v; }
  /// v leaves the frontier: its entry is cleared, so that every entry stays live and a search
  /// never touches a departed vertex (a cache miss each, at large n).
  void forget(std::uint32_t v, double pseudo_angle) noexcept {
    std::uint32_t& entry = table_[bucket(pseudo_angle)];
    if (entry == v) entry = none;
  }
  /// A frontier vertex near `pseudo_angle`: the first live entry at or before its bucket, else
  /// start (`from_start` says so). `steps` counts the entries inspected: at most 64 while the
  /// frontier is small against the table (the first sites), as the table is then nearly empty
  /// and walking the short frontier list from start is cheaper than scanning many empty buckets.
  std::uint32_t hint(double pseudo_angle, std::uint64_t& steps, bool& from_start) const noexcept {
    from_start = false;
    const auto h = static_cast<std::uint32_t>(table_.size());
    std::uint32_t b = bucket(pseudo_angle);
    for (std::uint32_t j = 0, limit = std::uint64_t{size} * 16 < h ? std::min<std::uint32_t>(h, 64) : h; j < limit; ++j) {
      ++steps;
      const std::uint32_t x = table_[b];
      if (x != none) return x;
      b = b == 0 ? h - 1 : b - 1;
    }
    from_start = true;
    return start;
  }

 private:
  // No `next` array: the next vertex is where the frontier half-edge ends (4 bytes per point
  // saved). edge_[v] == none when v is not on the frontier.
  huge_vector<std::uint32_t> prev_, edge_;
  std::vector<std::uint32_t> table_;
  const std::vector<std::uint32_t>* tri_ = nullptr;  // the mesh's vertex array
};

}  // namespace detail
}  // namespace sweepcircle
