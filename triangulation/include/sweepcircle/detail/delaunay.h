// SPDX-License-Identifier: MIT
// sweepcircle: one call of triangulate() -- check the input, build the sweep order, run the
// algorithm Options::algorithm asks for, write the result.
//
// The guarantee (Algorithm::automatic): the sweep runs under a work budget, c1 * i * ceil(log2 i)
// + c0 units of work after i sites besides the first hash-table searches (WorkBound,
// sweep_circle.h; a unit is one exact predicate or one search step). The paper's distributions
// stay well inside it; an input that defeats the sweep's order (points on outlines, nearly
// collinear sets) exceeds it, and then every site is inserted again from scratch by randomised
// incremental insertion (incremental.h), expected O(n log n) on every input. The work wasted
// before the switch is at most the bound, itself O(n log n); the answer is the same canonical
// triangulation whichever path produced it.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include "context.h"
#include "incremental.h"
#include "sweep_circle.h"
#include "sweep_order.h"

namespace sweepcircle {
namespace detail {

template <class Kernel, bool kStats>
class Delaunay {
 public:
  Delaunay(const Point2* points, std::size_t n, const Options& options, Kernel& kernel)
      : input_(points), n_(n), c_(options, kernel, n) {}

  Triangulation run() {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    check_input(input_, n_);
    Triangulation out;
    SweepOrder order = SweepOrderBuilder<Context<Kernel, kStats>>(c_, input_, n_).build();
    if (order.degenerate) {
      degenerate_hull(input_, n_, out);
      if constexpr (kStats) out.stats.sites = out.hull.size();
      return out;
    }
    const auto m = static_cast<std::uint32_t>(c_.pts.size());
    const auto t1 = clock::now();
    const char* why_not_swept = incremental_reason(order, c_.options.algorithm);
    Algorithm used = why_not_swept ? Algorithm::incremental : Algorithm::sweep;
    std::string reason = why_not_swept ? why_not_swept : "";
    std::size_t switched_after = 0;
    if (used == Algorithm::incremental) {
      triangulate_incrementally(c_, m, order.orig);
    } else {
      c_.work = 0;  // the budget counts the sweep's own work
      SweepCircle<Kernel, kStats> sweep(c_, m, order, c_.options.algorithm == Algorithm::automatic);
      const auto outcome = sweep.run();
      if (outcome != decltype(outcome)::complete) {
        used = Algorithm::incremental;
        switched_after = sweep.stopped_after();
        reason = "work budget exceeded after " + std::to_string(switched_after) + " sites";
      }
      if (outcome == decltype(outcome)::stopped) {
        // The swept sites are triangulated (convex hull, Delaunay): the rest go in incrementally.
        insert_incrementally(c_, static_cast<std::uint32_t>(switched_after), m, order.orig);
      } else if (outcome == decltype(outcome)::failed) {
        reason += " with the mesh unfinished (a site or the finishing ran past it): every site inserted anew";
        triangulate_incrementally(c_, m, order.orig);
      }
    }
    const auto t2 = clock::now();
    write_output(order, out);
    if constexpr (kStats) {
      Stats& s = c_.stats.stats;
      s.sites = m;
      s.hash_size = c_.frontier.hash_size();
      s.algorithm_used = used;
      s.switched_after_sites = switched_after;
      s.switch_reason = std::move(reason);
      s.seconds_initialization = std::chrono::duration<double>(t1 - t0).count();
      if (used == Algorithm::incremental) {  // else the sweep timed its phases
        s.seconds_triangulation = std::chrono::duration<double>(t2 - t1).count();
        s.seconds_finalization = 0;
      }
      out.stats = std::move(s);
    }
    return out;
  }

 private:
  void write_output(const SweepOrder& order, Triangulation& out) {
    c_.pts = huge_vector<Point2>();
    // vertex_of is made last, when the sweep's arrays are freed (a lower memory peak).
    reserve_huge_to_write(out.vertex_of, n_);
    out.vertex_of.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) out.vertex_of[i] = static_cast<std::uint32_t>(i);
    for (const auto& d : order.duplicates) out.vertex_of[d.first] = d.second;
    std::uint32_t v = c_.frontier.start;
    for (std::uint32_t i = 0; i < c_.frontier.size; ++i, v = c_.frontier.next(v)) out.hull.push_back(order.orig[v]);
    for (auto& t : c_.mesh.tri) t = order.orig[t];
    out.triangles = std::move(c_.mesh.tri);
    out.halfedges = std::move(c_.mesh.half);
  }

  const Point2* input_;
  std::size_t n_;
  Context<Kernel, kStats> c_;
};

}  // namespace detail
}  // namespace sweepcircle
