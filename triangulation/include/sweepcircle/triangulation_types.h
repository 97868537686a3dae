// SPDX-License-Identifier: MIT
// sweepcircle: what triangulate() takes and returns (no algorithm here).
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace sweepcircle {

/// How basins on the frontier are detected (paper, Section 3.2); either way a basin found is
/// filled only as far as it is deep (the shallow-basin rule, sweep_circle.h). Both only choose
/// among valid moves; the result is the same Delaunay triangulation whichever is used.
enum class BasinHeuristic {
  none,   ///< no basin removal (walks only)
  angle,  ///< first heuristic: the angle delta at h is below 3 pi / 4 (as in Zalik)
  ratio,  ///< second heuristic: d_r / (r_2 d_theta) > 2 (the paper's default)
};

/// Which algorithm triangulate() runs. All three give the same canonical triangles.
enum class Algorithm {
  /// The sweep under a work budget (the default): the sweep-circle algorithm while its work stays
  /// within c1 * i * ceil(log2 i) + c0 after i sites; past that, randomised incremental insertion
  /// of every site. Expected O(n log n) on every input (over the algorithm's own seeded
  /// randomness, never over the input).
  automatic,
  /// The paper's sweep alone (for the paper's tables): fast on its distributions, no guarantee.
  sweep,
  /// Randomised incremental insertion alone: BRIO rounds, a Hilbert order inside each round, each
  /// site located by walking from the previous one.
  incremental,
};

struct Options {
  /// The algorithm (see Algorithm); the triangles are the same whichever runs.
  Algorithm algorithm = Algorithm::automatic;
  /// k in the hash-table size h = 1 + floor(n / k) (paper, Eq. 3). 0 means k = cbrt(n).
  double hash_k = 0;
  BasinHeuristic basin = BasinHeuristic::ratio;
  /// Break cocircular ties by symbolic perturbation so the output is canonical (the same
  /// triangles as CGAL's Delaunay_triangulation_2, whatever the input order). When false, an
  /// edge whose in-circle test is exactly zero is left as it is: still Delaunay, not canonical.
  bool canonical = true;
  /// Collect the paper's statistics into Triangulation::stats (costs a little time).
  bool collect_stats = false;
};

/// The paper's statistics (Tables 5-8, Figures 12-13), filled when Options::collect_stats.
struct Stats {
  std::size_t sites = 0;                ///< distinct points swept
  std::uint64_t incircle_tests = 0;     ///< exact in-circle evaluations during legalization
  std::uint64_t orient2d_tests = 0;     ///< exact orientation tests
  std::uint64_t flips = 0;              ///< legalized (flipped) edges
  std::uint64_t legalized_triangles = 0;  ///< triangles handed to legalization (paper, Table 5)
  std::uint64_t table_searches = 0;     ///< hash-table entries inspected to locate sites
  std::uint64_t list_searches = 0;      ///< frontier list nodes inspected to locate sites
  std::uint64_t walk_triangles = 0;     ///< triangles added by the left/right walks
  std::uint64_t basins_found = 0;       ///< basins detected and removed
  std::uint64_t basin_triangles = 0;    ///< triangles added by basin removal
  std::uint64_t finalization_triangles = 0;  ///< triangles added while finalizing
  /// Sites not strictly outside the frontier when their turn came (inside the first triangle,
  /// misranked by the float sort, on an edge or on the pole), inserted at the end incrementally.
  std::uint64_t deferred_sites = 0;
  std::size_t hash_size = 0;            ///< h
  /// Which algorithm produced the result: sweep, or incremental (chosen, or switched to).
  Algorithm algorithm_used = Algorithm::sweep;
  /// With Algorithm::automatic: the number of sites swept when the work budget was exceeded and
  /// the incremental insertion took over (0: no switch), and why (empty: no switch).
  std::size_t switched_after_sites = 0;
  std::string switch_reason;
  std::uint64_t walk_steps = 0;         ///< triangles visited by point-location walks
  /// Frontier size sampled over the sweep: (number of swept points, frontier size) pairs.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> frontier_samples;
  double seconds_initialization = 0;    ///< pole, polar keys, sort
  double seconds_triangulation = 0;     ///< the sweep
  double seconds_finalization = 0;      ///< hull completion
};

struct Triangulation {
  /// The "no half-edge" value: a hull half-edge has halfedges[e] == none.
  static constexpr std::uint32_t none = 0xffffffffu;

  /// Three input indices per triangle, counter-clockwise.
  std::vector<std::uint32_t> triangles;
  /// halfedges[e] is the opposite half-edge of half-edge e (the edge from triangles[e] to
  /// triangles[next(e)]), or none on the hull.
  std::vector<std::uint32_t> halfedges;
  /// The boundary vertices, counter-clockwise; points on hull edges are vertices too. When all
  /// points are collinear (no triangles), the distinct points in order along the line.
  std::vector<std::uint32_t> hull;
  /// For every input index i, the input index of the vertex it was merged into: i itself, or the
  /// smallest index with exactly the same coordinates.
  std::vector<std::uint32_t> vertex_of;
  /// Filled when Options::collect_stats.
  Stats stats;

  std::size_t triangle_count() const noexcept { return triangles.size() / 3; }
  static constexpr std::uint32_t next(std::uint32_t e) noexcept { return e % 3 == 2 ? e - 2 : e + 1; }
  static constexpr std::uint32_t prev(std::uint32_t e) noexcept { return e % 3 == 0 ? e + 2 : e - 1; }
};

/// Thrown by triangulate() for input it cannot take: a NaN or infinite coordinate (index() names
/// the first such point) or more points than 32-bit indices can address.
class InvalidInputError : public std::invalid_argument {
 public:
  InvalidInputError(const std::string& what, std::size_t index)
      : std::invalid_argument(what), index_(index) {}
  std::size_t index() const noexcept { return index_; }

 private:
  std::size_t index_;
};

}  // namespace sweepcircle
