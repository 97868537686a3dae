// SPDX-License-Identifier: MIT
// sweepcircle: the sweep-circle Delaunay triangulation (Biniaz & Dastghaibyfard 2011), its three
// phases named as in the paper's Algorithm 1, every decision by an exact predicate.
//
// Why every input is safe (the invariants; see also README):
//  * The frontier is a counter-clockwise simple polygon, strictly star-shaped from the pole O:
//    orient2d(a, b, O) > 0 for each frontier edge a -> b, so every edge spans an angle below pi
//    as seen from O and the edges' angular sectors partition the directions around O.
//  * A site v is attached to the frontier only where the exact tests say it is strictly outside
//    the edge (L, R) whose sector holds it; the triangle (L, v, R) then lies in that sector,
//    beyond the frontier, and overlaps nothing, whatever the order of the sites. If v's ray
//    passes exactly through a frontier vertex s, both triangles at s are added and s leaves the
//    frontier, which stays strictly star-shaped.
//  * Every other new triangle (walks, basins, finalization) is an ear at a reflex frontier
//    vertex b (orient2d(a, b, c) < 0). In a strictly star-shaped polygon the new edge a -> c
//    keeps O on its left, so ears keep the invariant (checked anyway for inexact kernels).
//  * A site that is not strictly outside the frontier when its turn comes (the float sort
//    misranked it, it lies inside the first triangle, on an edge, or on O) is deferred and
//    inserted at the end by incremental insertion (incremental.h), its walk starting next to
//    where the sweep met it. This is the paper's "insert that point later", generalised; the
//    float keys, angles and the hash only ever affect speed.
//  * Every edge a new or flipped triangle touches is legalized with the exact in-circle test and
//    the canonical tie-break (perturbation.h), so the result is the canonical Delaunay
//    triangulation of the distinct points.
//
// Under a work budget (Algorithm::automatic, delaunay.h) run() gives up, returning false, as soon
// as the work so far exceeds the budget's bound; the caller then starts over incrementally.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "context.h"
#include "incremental.h"
#include "sweep_order.h"

namespace sweepcircle {
namespace detail {

/// The guarantee's bound on the work after i sites: c1 * i * ceil(log2 i) + c0 units, not counting
/// up to 64 h steps of the first sites' searches of a still nearly empty table of h buckets
/// (about h in all): the table steps, and the frontier list steps after the table gave up.
/// Only those searches draw on that allowance, so an order that is expensive from the start
/// (flips cascading through the outlines near the pole) is left after a few thousand sites,
/// not after the allowance has been spent on flips too. Calibrated so that no benchmark family
/// of the paper trips it, up to 1e7 points (see README, "The guarantee"); c1 = 3 let the sweep
/// spend up to 4x the incremental insertion's work on outline orders before it gave up.
struct WorkBound {
  static constexpr std::uint64_t c1 = 2;
  static constexpr std::uint64_t c0 = 8192;
  std::uint64_t table_allowance;
  explicit WorkBound(std::size_t hash_size) : table_allowance(64 * std::uint64_t{hash_size}) {}
  static std::uint64_t log2_ceil(std::uint64_t i) noexcept {
    std::uint64_t log = 0;
    while ((std::uint64_t{1} << log) < i) ++log;
    return log;
  }
  /// The bound on the work counted (table steps beyond the allowance included).
  std::uint64_t at(std::uint64_t i) const noexcept { return c1 * i * log2_ceil(i) + c0; }
  /// The bound on all the work, table steps included.
  std::uint64_t total_at(std::uint64_t i) const noexcept { return at(i) + table_allowance; }
};

/// Which way along the frontier: right = counter-clockwise (next), left = clockwise (prev).
enum class Side { right, left };

template <class Kernel, bool kStats>
class SweepCircle {
 public:
  /// Sweeps c.pts[0..m) from the pole; `budgeted`: give up when the work exceeds WorkBound.
  SweepCircle(Context<Kernel, kStats>& c, std::uint32_t m, const SweepOrder& order, bool budgeted)
      : c_(c), m_(m), pole_(order.pole), frame_(order.frame), budgeted_(budgeted) {}

  /// What run() achieved: all sites swept; or the budget ran out after stopped_after() sites
  /// and the mesh is the convex Delaunay triangulation of those (the caller inserts the rest);
  /// or the budget ran out while finishing that, and the mesh is unusable.
  enum class Outcome { complete, stopped, failed };

  /// The three phases and the deferred sites.
  Outcome run() {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    initialize();
    // One site or ear past the budget leaves legalization unfinished: the mesh is unusable.
    struct NoLimitAfter {
      std::uint64_t& limit;
      ~NoLimitAfter() { limit = std::numeric_limits<std::uint64_t>::max(); }
    } no_limit_after{c_.work_limit};
    bool swept = false;
    auto t1 = t0;
    try {
      swept = triangulate_sites();
      t1 = clock::now();
      // Finishing is budgeted against the full bound: an unfinishable frontier fails.
      limit_work(m_);
      if (!finalize() || !insert_deferred()) return Outcome::failed;
    } catch (const WorkLimitReached&) {
      return Outcome::failed;
    }
    if constexpr (kStats) {
      c_.stats.stats.seconds_triangulation = std::chrono::duration<double>(t1 - t0).count();
      c_.stats.stats.seconds_finalization = std::chrono::duration<double>(clock::now() - t1).count();
    }
    return swept ? Outcome::complete : Outcome::stopped;
  }
  std::uint32_t stopped_after() const noexcept { return stopped_after_; }

 private:
  static constexpr bool exact = Context<Kernel, kStats>::exact;

  // ---- hints (never decisions) ------------------------------------------------------------
  double angle_of(const Point2& p) const { return pseudo_angle(frame_.dx(p), frame_.dy(p)); }
  double radius_of(std::uint32_t v) const { return std::sqrt(frame_.squared_distance(c_.pts[v])); }
  /// Angle at b between b->a and b->c below pi/2 (the walk heuristic, Section 3.2).
  bool acute(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    const Point2 &pa = c_.pts[a], &pb = c_.pts[b], &pc = c_.pts[c];
    return (pa.x - pb.x) * (pc.x - pb.x) + (pa.y - pb.y) * (pc.y - pb.y) > 0;
  }
  /// orient2d(O, a, p): > 0 when p is counter-clockwise from a as seen from the pole.
  Sign around_pole(std::uint32_t a, const Point2& p) { return c_.orient(pole_, c_.pts[a], p); }
  std::uint32_t step(std::uint32_t v, Side side) const {
    return side == Side::right ? c_.frontier.next(v) : c_.frontier.prev(v);
  }
  void leave_frontier(std::uint32_t v, std::uint32_t eab) {
    c_.frontier.forget(v, angle_of(c_.pts[v]));
    c_.frontier.detach(v, eab);
  }
  bool over_budget(std::uint64_t sites) const { return budgeted_ && c_.work > bound_.at(sites); }
  /// While site `sites - 1` goes in, legalize and the ears throw WorkLimitReached past the bound.
  void limit_work(std::uint64_t sites) {
    if (budgeted_) c_.work_limit = bound_.at(sites);
  }
  /// Also, every 256 sites once the hash table has filled: the work of two windows of 256 sites
  /// in a row above 4 c1 ceil(log2 i) per site -- an order that turns expensive late (the short
  /// sides of an elongated outline, swept last) is left at once rather than when the total
  /// catches up; one expensive site alone (a long frontier walk) does not count.
  bool recent_work_too_high(std::uint64_t sites) {
    if (!budgeted_ || sites % 256 != 0) return false;
    const std::uint64_t recent = c_.work - work_at_window_;
    work_at_window_ = c_.work;
    if (sites < 8192 || sites < 16 * std::uint64_t{c_.frontier.hash_size()}) return false;
    const bool high = recent > 256 * 4 * WorkBound::c1 * WorkBound::log2_ceil(sites);
    const bool again = high && previous_window_high_;
    previous_window_high_ = high;
    return again;
  }

  // ---- initialization (Section 3.1) -------------------------------------------------------
  /// The first triangle (0, 1, 2) and the initial frontier 0 -> 1 -> 2 (Figure 5).
  void initialize() {
    reserve_huge(c_.mesh.tri, 6 * std::size_t{m_});  // mapped as the triangles come (Mesh::map_ahead)
    reserve_huge(c_.mesh.half, 6 * std::size_t{m_});
    const double k = c_.options.hash_k > 0 ? c_.options.hash_k : std::cbrt(static_cast<double>(m_));
    const double h = 1 + std::floor(static_cast<double>(m_) / std::max(1.0, k));
    c_.frontier.init(m_, static_cast<std::size_t>(std::min(h, static_cast<double>(m_) + 1)), c_.mesh.tri);
    bound_ = WorkBound(c_.frontier.hash_size());
    table_allowance_left_ = bound_.table_allowance;
    c_.frontier.init_triangle(0, 1, 2, c_.mesh.add_triangle(0, 1, 2, none, none, none));
    for (std::uint32_t v = 0; v < 3; ++v) c_.frontier.remember(v, angle_of(c_.pts[v]));
  }

  // ---- triangulation (Section 3.2) ----------------------------------------------------------
  bool triangulate_sites() {
    const std::uint32_t sample_every = std::max<std::uint32_t>(1, m_ / 256);
    for (std::uint32_t v = 3; v < m_; ++v) {
      stopped_after_ = v + 1;  // should this site run out of budget half-way
      limit_work(v + 1);
      insert_site(v);
      if (over_budget(v + 1) || recent_work_too_high(v + 1)) return stopped_after_ = v + 1, false;
      if constexpr (kStats)
        if (v % sample_every == 0) c_.stats.stats.frontier_samples.emplace_back(v + 1, c_.frontier.size);
    }
    return true;
  }

  /// Projects site v toward the pole onto the frontier and attaches it (Algorithm 1, lines 7-13),
  /// or defers it when it is not strictly outside the frontier.
  void insert_site(std::uint32_t v) {
    const Point2& p = c_.pts[v];
    if (p == pole_) return defer(v, c_.frontier.start);
    std::uint64_t table_steps = 0;
    bool from_start = false;
    const std::uint32_t hint = c_.frontier.hint(angle_of(p), table_steps, from_start);
    spend_on_search(table_steps);
    c_.stats.count(&Stats::table_searches, table_steps);
    const std::uint64_t work_before_list = c_.work;
    // The hit edge (L, R): the one whose sector [L, R) holds v, i.e. orient(O, L, v) >= 0 and
    // orient(O, R, v) < 0 -- exactly one edge satisfies both. Walk from the hint toward v, the
    // direction chosen exactly: counter-clockwise when v is not clockwise of the hint.
    const Sign sh = around_pole(hint, p);
    const Side side = sh == Sign::negative ? Side::left : Side::right;
    std::uint32_t from = hint, l = none, r = none;
    Sign s_from = sh, sl = Sign::zero;
    bool found = false;
    const std::uint32_t limit = c_.frontier.size + 1;
    for (std::uint32_t i = 0; i < limit; ++i) {
      c_.stats.count(&Stats::list_searches);
      const std::uint32_t to = step(from, side);
      const Sign s_to = around_pole(to, p);
      l = side == Side::right ? from : to, r = side == Side::right ? to : from;
      sl = side == Side::right ? s_from : s_to;
      const Sign sr = side == Side::right ? s_to : s_from;
      if (sl != Sign::negative && sr == Sign::negative) {
        found = true;
        break;
      }
      from = to, s_from = s_to;
    }
    c_.safety.spend(1);
    // The table gave up (nearly empty): the list steps from start are the table's cost too.
    if (from_start) {
      const std::uint64_t list_work = c_.work - work_before_list;
      c_.work = work_before_list;
      spend_on_search(list_work);
    }
    if (!found) {
      if constexpr (exact) throw std::logic_error("sweepcircle: no frontier sector holds a site");
      return defer(v, hint);
    }
    if (sl == Sign::zero) {
      // The ray O->v passes through the frontier vertex s = l: add (s', v, s) and (s, v, s'').
      const std::uint32_t s = l, sp = c_.frontier.prev(s), sn = c_.frontier.next(s);
      if (c_.orient(s, sn, v) != Sign::negative || c_.orient(sp, s, v) != Sign::negative) return defer(v, s);
      const std::uint32_t e1 = c_.mesh.add_triangle(s, v, sn, none, none, c_.frontier.edge(s));
      const std::uint32_t e0 = c_.mesh.add_triangle(sp, v, s, none, e1, c_.frontier.edge(sp));
      leave_frontier(s, e0);
      c_.frontier.attach(sp, v, sn, e0, e1 + 1);
      c_.stack.push_back(e1 + 2);
      c_.stack.push_back(e0 + 2);
      c_.stack.push_back(e1);  // s -> v, between the two new triangles: not Delaunay in general
      c_.stats.count(&Stats::legalized_triangles, 2);
      c_.legalize();
    } else {
      if (c_.orient(l, r, v) != Sign::negative) return defer(v, l);  // inside or on the frontier
      const std::uint32_t e = c_.mesh.add_triangle(l, v, r, none, none, c_.frontier.edge(l));
      c_.frontier.attach(l, v, r, e, e + 1);
      c_.stack.push_back(e + 2);
      c_.stats.count(&Stats::legalized_triangles);
      c_.template legalize<true>();
    }
    c_.frontier.remember(v, angle_of(p));
    walk(v, Side::right);
    walk(v, Side::left);
    if (c_.options.basin != BasinHeuristic::none) {
      basin(v, Side::right);
      basin(v, Side::left);
    }
  }

  /// Counts `steps` of a search of the nearly empty table as work once the allowance is spent.
  void spend_on_search(std::uint64_t steps) noexcept {
    const std::uint64_t allowed = std::min(steps, table_allowance_left_);
    table_allowance_left_ -= allowed;
    c_.work += steps - allowed;
  }

  /// v is inserted after the sweep, its walk starting at the triangle of frontier vertex near.
  void defer(std::uint32_t v, std::uint32_t near) { deferred_.emplace_back(v, c_.frontier.edge(near) / 3); }

  /// An ear at frontier vertex b (neighbours a -> b -> c) is a valid new triangle iff b is
  /// reflex; the star-shape check is implied for exact kernels (see the header comment).
  bool ear_valid(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (c_.frontier.size <= 3) return false;
    if (c_.orient(a, b, c) != Sign::negative) return false;
    if constexpr (!exact) return c_.orient(c_.pts[a], c_.pts[c], pole_) == Sign::positive;
    return true;
  }

  /// Adds the triangle (a, c, b) over the reflex vertex b, removes b from the frontier,
  /// legalizes.
  void add_ear(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    c_.check_work_limit();  // a long walk or pocket of ears that flip nothing is work too
    const std::uint32_t e = c_.mesh.add_triangle(a, c, b, none, c_.frontier.edge(b), c_.frontier.edge(a));
    leave_frontier(b, e);
    c_.stack.push_back(e + 1);
    c_.stack.push_back(e + 2);
    c_.stats.count(&Stats::legalized_triangles);
    c_.legalize();
  }

  /// The ear over b = step(v) with x = step(b), as a counter-clockwise triple (a, b, c).
  static std::pair<std::uint32_t, std::uint32_t> ends(std::uint32_t v, std::uint32_t x, Side side) {
    return side == Side::right ? std::make_pair(v, x) : std::make_pair(x, v);
  }

  /// Walks from v along `side` while the angle at the next vertex is below pi/2 (Figure 6),
  /// adding each such valid ear.
  void walk(std::uint32_t v, Side side) {
    for (;;) {
      const std::uint32_t b = step(v, side), x = step(b, side);
      const auto [a, c] = ends(v, x, side);
      if (!acute(a, b, c) || !ear_valid(a, b, c)) return;
      add_ear(a, b, c);
      c_.stats.count(&Stats::walk_triangles);
    }
  }

  /// The paper's basin tests between the new site v (radius r1) and w = its neighbour's
  /// neighbour (radius r2 <= r1), d_r = r1 - r2, d_theta their angle apart:
  ///  ratio: d_r / (r2 d_theta) > 2;
  ///  angle: delta < 3 pi / 4, where delta is the angle at w between the arc of radius r2
  ///         (continuing away from v) and the segment w -> v, i.e. d_r / (r2 d_theta) > 1.
  bool basin_test(std::uint32_t v, std::uint32_t w) const {
    const double vx = frame_.dx(c_.pts[v]), vy = frame_.dy(c_.pts[v]);
    const double wx = frame_.dx(c_.pts[w]), wy = frame_.dy(c_.pts[w]);
    const double r1 = std::sqrt(vx * vx + vy * vy), r2 = std::sqrt(wx * wx + wy * wy);
    const double dr = r1 - r2;
    if (!(dr > 0) || !(r2 > 0)) return false;
    const double factor = c_.options.basin == BasinHeuristic::ratio ? 2.0 : 1.0;
    const double cross = std::fabs(vx * wy - vy * wx), dot = vx * wx + vy * wy;
    // sin(d_theta) <= d_theta <= tan(d_theta): a cheap rejection and acceptance before the
    // arctangent.
    if (dot > 0 && dr <= factor * cross / r1) return false;
    if (dot > 0 && dr > factor * r2 * cross / dot) return true;
    return dr > factor * r2 * std::atan2(cross, dot);
  }

  /// The walks down and up a basin stop after this many vertices: a long monotone frontier
  /// chain (points on curves) would otherwise be walked again for every site. Only a heuristic
  /// is cut short; the finalization still completes the triangulation.
  static constexpr std::uint32_t max_basin_walk = 64;

  /// Basin removal (Figure 7) on `side` of the new site v: from v past its neighbour w down to
  /// the bottom (the local minimum of the radius) and up the far rim to its top; then the basin
  /// is filled bottom-up (fill_basin). The sites are numbered in sweep order, so a smaller index
  /// is a smaller radius (as the sort saw it; the first triangle's three corners aside) and the
  /// walks compare indices, not radii: a hint, as every radius here.
  void basin(std::uint32_t v, Side side) {
    if (c_.frontier.size < 5) return;
    const std::uint32_t w = step(step(v, side), side);
    if (!basin_test(v, w)) return;
    std::uint32_t b = w;
    std::uint32_t steps = 0;
    for (std::uint32_t x = step(b, side); x != v && ++steps < max_basin_walk && x < b; x = step(x, side)) b = x;
    std::uint32_t top = b;
    for (std::uint32_t x = step(top, side); x != v && ++steps < 2 * max_basin_walk && x > top; x = step(x, side))
      top = x;
    c_.stats.count(&Stats::basins_found);
    const auto [left, right] = ends(v, top, side);
    fill_basin(left, b, right);
  }

  /// A basin is filled only as far as it is deep: while the higher rim lies at least this many
  /// basin widths (the distance between the rims) above the vertex to be covered. A shallow
  /// basin's ears are flat triangles that are flipped at once; the sweep covers it better later.
  /// This is the shallow-basin rule of Zalik's sweep line (the paper's [39]), in polar terms; the
  /// paper does not restate it. 0.4 is calibrated on the paper's Table 5: with it the two basin
  /// tests save 34-37 % of the flips against no basin removal and the ratio test 4.5 % more than
  /// the angle test, 4.30 in-circle tests and 0.58 flips per site at 1M uniform points (the
  /// paper: 4.30 and 0.60; without the rule the angle test added flips). See README.
  static constexpr double min_basin_depth = 0.4;

  /// Fills the basin left -> ... -> bottom -> ... -> right (counter-clockwise) bottom-up, as
  /// the paper's monotone-polygon triangulation does: the ear at the lowest vertex, then at the
  /// lower of its two neighbours, and so on, while the basin is deep (min_basin_depth) and the
  /// ear is valid (exact) -- each step a valid ear, so the frontier stays strictly star-shaped.
  void fill_basin(std::uint32_t left, std::uint32_t bottom, std::uint32_t right) {
    const double wx = frame_.dx(c_.pts[left]) - frame_.dx(c_.pts[right]);
    const double wy = frame_.dy(c_.pts[left]) - frame_.dy(c_.pts[right]);
    const double min_depth2 = (wx * wx + wy * wy) * (min_basin_depth * min_basin_depth);
    const double rim = std::max(radius_of(left), radius_of(right));
    std::uint32_t b = bottom;
    while (b != left && b != right) {
      const double depth = rim - radius_of(b);
      if (!(depth > 0) || depth * depth < min_depth2) return;
      const std::uint32_t a = c_.frontier.prev(b), c = c_.frontier.next(b);
      if (!ear_valid(a, b, c)) return;
      add_ear(a, b, c);
      c_.stats.count(&Stats::basin_triangles);
      b = a == left ? c : c == right ? a : (a < c ? a : c);
    }
  }

  // ---- finalization (Section 3.3) -----------------------------------------------------------
  /// Adds every reflex ear until the frontier is convex: the convex hull, with the points on its
  /// edges kept as vertices (collinear triples are not ears, so no zero-area triangle is made).
  /// The pockets are filled from their bottoms (nearest the pole first), which makes the
  /// triangles of a pocket span it like a ladder instead of fanning from one vertex, and so saves
  /// flips; a vertex is re-examined whenever a neighbour changes, so the loop ends convex.
  bool finalize() {
    using Item = std::pair<double, std::uint32_t>;
    std::vector<Item> heap;
    heap.reserve(c_.frontier.size);
    std::uint32_t v = c_.frontier.start;
    for (std::uint32_t i = 0; i < c_.frontier.size; ++i, v = c_.frontier.next(v)) heap.emplace_back(radius_of(v), v);
    const auto later = [](const Item& x, const Item& y) { return x.first > y.first; };
    std::make_heap(heap.begin(), heap.end(), later);
    while (!heap.empty() && c_.frontier.size > 3) {
      std::pop_heap(heap.begin(), heap.end(), later);
      const std::uint32_t b = heap.back().second;
      heap.pop_back();
      if (!c_.frontier.contains(b)) continue;
      const std::uint32_t a = c_.frontier.prev(b), c = c_.frontier.next(b);
      if (!ear_valid(a, b, c)) continue;
      add_ear(a, b, c);
      c_.stats.count(&Stats::finalization_triangles);
      if (over_budget(m_)) return false;
      for (std::uint32_t x : {a, c}) {
        heap.emplace_back(radius_of(x), x);
        std::push_heap(heap.begin(), heap.end(), later);
      }
    }
    return true;
  }

  // ---- deferred sites ----------------------------------------------------------------------
  bool insert_deferred() {
    c_.stats.count(&Stats::deferred_sites, deferred_.size());
    IncrementalInsertion<Kernel, kStats> insertion(c_);
    for (const auto& [v, near] : deferred_) {
      insertion.insert(v, near);
      if (over_budget(m_)) return false;
    }
    return true;
  }

  Context<Kernel, kStats>& c_;
  std::uint32_t m_;
  Point2 pole_;
  Frame frame_;
  bool budgeted_;
  WorkBound bound_{0};
  std::uint64_t table_allowance_left_ = 0;  // search steps still free (WorkBound)
  std::uint32_t stopped_after_ = 0;
  std::uint64_t work_at_window_ = 0;
  bool previous_window_high_ = false;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> deferred_;  // (site, triangle to start at)
};

}  // namespace detail
}  // namespace sweepcircle
