// SPDX-License-Identifier: MIT
// sweepcircle: what every phase of one triangulation shares -- the distinct points, the mesh, its
// boundary (the frontier, later the hull), the flip stack, the exact tests and the counters.
//
// Every topological decision of the sweep, of incremental insertion and of finalization goes
// through orient() and should_flip() here: the kernel's exact predicates, with the canonical
// tie-break for in-circle ties. Each call also counts one unit of work, the currency of the
// guarantee's budget (delaunay.h).
#pragma once

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include <sweepcircle/kernel.h>
#include <sweepcircle/triangulation_types.h>

#include "frontier.h"
#include "huge_pages.h"
#include "mesh.h"
#include "perturbation.h"

namespace sweepcircle {

// Whether a kernel is exact: is_exact_kernel (kernel_concept.h).

namespace detail {

/// Statistics as a compile-time policy: the disabled one compiles to nothing.
template <bool Enabled>
struct StatsPolicy {
  void count(std::uint64_t Stats::*, std::uint64_t = 1) noexcept {}
  Stats* get() noexcept { return nullptr; }
};
template <>
struct StatsPolicy<true> {
  Stats stats;
  void count(std::uint64_t Stats::*field, std::uint64_t k = 1) noexcept { stats.*field += k; }
  Stats* get() noexcept { return &stats; }
};

[[noreturn]] inline void throw_inconsistent() {
  throw std::runtime_error(
      "sweepcircle::triangulate: the inexact kernel's predicates contradict each other on this "
      "input; use an exact kernel");
}

/// A bound on the total work (flips, walk and search steps) for inexact kernels, whose
/// contradicting answers could otherwise make a walk or a flip sequence loop; free otherwise.
template <bool Limited>
struct SafetyBound {
  explicit SafetyBound(std::size_t) {}
  void spend(std::uint64_t) noexcept {}
};
template <>
struct SafetyBound<true> {
  std::uint64_t left;
  explicit SafetyBound(std::size_t n) : left(std::uint64_t{200} * n + 1000000) {}
  void spend(std::uint64_t k) {
    if (k > left)
      throw std::runtime_error(
          "sweepcircle::triangulate: work bound exceeded -- the inexact kernel's predicates "
          "contradict each other on this input; use an exact kernel");
    left -= k;
  }
};

/// Thrown by Context::check_work_limit() (legalize, the sweep's ear loops) once the work passes
/// Context::work_limit: one expensive site -- a walk over a long frontier chain, each ear
/// cascading flips -- cannot run far past the budget before the sweep gives up (sweep_circle.h).
struct WorkLimitReached {};

template <class Kernel, bool kStats>
struct Context {
  static constexpr bool exact = is_exact_kernel<Kernel>::value;

  Context(const Options& o, Kernel& k, std::size_t n) : options(o), kernel(k), safety(n) {}

  const Options& options;
  Kernel& kernel;
  StatsPolicy<kStats> stats;
  SafetyBound<!exact> safety;
  /// Predicate evaluations and search steps so far: the guarantee's measure of work.
  std::uint64_t work = 0;
  /// The budget the sweep is under (Algorithm::automatic), no limit otherwise.
  std::uint64_t work_limit = std::numeric_limits<std::uint64_t>::max();
  void check_work_limit() const {
    if (work > work_limit) throw WorkLimitReached{};
  }

  huge_vector<Point2> pts;  ///< the distinct points, in sweep order (0, 1, 2: the first triangle)
  Mesh mesh;
  Frontier frontier;  ///< the sweep's frontier; the convex hull after finalization
  std::vector<std::uint32_t> stack;  ///< suspect half-edges awaiting legalization

  Sign orient(const Point2& a, const Point2& b, const Point2& c) {
    ++work;
    stats.count(&Stats::orient2d_tests);
    return kernel.orient2d(a, b, c);
  }
  Sign orient(std::uint32_t a, std::uint32_t b, std::uint32_t c) { return orient(pts[a], pts[b], pts[c]); }

  /// Whether the edge p -> q of triangle (p, q, c) must flip because d (opposite) is inside the
  /// circle (p, q, c): exact, with the canonical tie-break (perturbation.h) when asked for.
  bool should_flip(std::uint32_t p, std::uint32_t q, std::uint32_t c, std::uint32_t d) {
    ++work;
    stats.count(&Stats::incircle_tests);
    Sign s = kernel.incircle(pts[p], pts[q], pts[c], pts[d]);
    if (s == Sign::zero && options.canonical) s = perturbed_incircle(kernel, pts[p], pts[q], pts[c], pts[d]);
    if (s != Sign::positive) return false;
    stats.count(&Stats::flips);
    return true;
  }

  /// Legalizes the stacked half-edges; Apex: each is opposite the vertex just inserted (mesh.h).
  template <bool Apex = false>
  void legalize() {
    mesh.template legalize<Apex>(
        stack,
        [this](std::uint32_t p, std::uint32_t q, std::uint32_t c, std::uint32_t d) { return should_flip(p, q, c, d); },
        [this](std::uint64_t k) {
          safety.spend(k);
          check_work_limit();  // before the flip: the mesh stays consistent
        },
        [this](std::uint32_t v, std::uint32_t e) { frontier.edge_moved(v, e); });
  }

  /// Empties the mesh, keeping the points (a fresh start for another algorithm).
  void clear_mesh() {
    mesh.tri.clear();
    mesh.half.clear();
    mesh.mapped_to = 0;
    stack.clear();
  }
};

}  // namespace detail
}  // namespace sweepcircle
