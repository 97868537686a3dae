// SPDX-License-Identifier: MIT
// sweepcircle: Counting<K>, a kernel that forwards to K and counts the calls of each predicate,
// and, when K reports its stages (AdaptiveKernel's staged overloads), which stage settled each
// call: counts().stage(Predicate::incircle, AdaptiveStage::expansion).
//
// Zero cost when not used: it is a separate type, chosen by the caller. Copies share nothing;
// read counts() from the object the algorithm used (triangulate(points, n, options, kernel)).
#pragma once

#include <array>
#include <cstdint>

#include "kernel_concept.h"
#include "predicates/adaptive_stages.h"
#include "types.h"

namespace sweepcircle {

enum class Predicate : int { orient2d = 0, incircle, orient3d, insphere, compare_distance };
inline constexpr int predicate_count = 5;

inline const char* predicate_name(Predicate p) noexcept {
  switch (p) {
    case Predicate::orient2d: return "orient2d";
    case Predicate::incircle: return "incircle";
    case Predicate::orient3d: return "orient3d";
    case Predicate::insphere: return "insphere";
    case Predicate::compare_distance: return "compare_distance";
  }
  return "?";
}

struct PredicateCounts {
  std::array<std::uint64_t, predicate_count> calls{};
  /// Calls per predicate and settling stage; all zero unless the kernel reports stages.
  std::array<std::array<std::uint64_t, adaptive_stage_count>, predicate_count> stages{};
  std::uint64_t operator[](Predicate p) const noexcept { return calls[static_cast<int>(p)]; }
  std::uint64_t stage(Predicate p, AdaptiveStage s) const noexcept {
    return stages[static_cast<int>(p)][static_cast<int>(s)];
  }
};

namespace detail {

/// K has AdaptiveKernel's staged overloads: K::orient2d(a, b, c, AdaptiveStage&) and the rest.
template <class K, class = void>
struct reports_planar_stages : std::false_type {};
template <class K>
struct reports_planar_stages<
    K, std::void_t<decltype(std::declval<const K&>().orient2d(
                       std::declval<const Point2&>(), std::declval<const Point2&>(),
                       std::declval<const Point2&>(), std::declval<AdaptiveStage&>())),
                   decltype(std::declval<const K&>().incircle(
                       std::declval<const Point2&>(), std::declval<const Point2&>(),
                       std::declval<const Point2&>(), std::declval<const Point2&>(),
                       std::declval<AdaptiveStage&>())),
                   decltype(std::declval<const K&>().compare_distance(
                       std::declval<const Point2&>(), std::declval<const Point2&>(),
                       std::declval<const Point2&>(), std::declval<AdaptiveStage&>()))>>
    : std::true_type {};

template <class K, class = void>
struct reports_spatial_stages : std::false_type {};
template <class K>
struct reports_spatial_stages<
    K, std::void_t<decltype(std::declval<const K&>().orient3d(
                       std::declval<const Point3&>(), std::declval<const Point3&>(),
                       std::declval<const Point3&>(), std::declval<const Point3&>(),
                       std::declval<AdaptiveStage&>())),
                   decltype(std::declval<const K&>().insphere(
                       std::declval<const Point3&>(), std::declval<const Point3&>(),
                       std::declval<const Point3&>(), std::declval<const Point3&>(),
                       std::declval<const Point3&>(), std::declval<AdaptiveStage&>()))>>
    : std::true_type {};

}  // namespace detail

template <class K>
class Counting {
 public:
  static constexpr const char* name = K::name;
  static constexpr bool is_exact = is_exact_kernel_v<K>;

  Counting() = default;
  explicit Counting(const K& inner) : inner_(inner) {}

  Sign orient2d(const Point2& a, const Point2& b, const Point2& c) const {
    tick(Predicate::orient2d);
    if constexpr (detail::reports_planar_stages<K>::value) {
      AdaptiveStage s = AdaptiveStage::filter;
      const Sign r = inner_.orient2d(a, b, c, s);
      ++counts_.stages[static_cast<int>(Predicate::orient2d)][static_cast<int>(s)];
      return r;
    } else {
      return inner_.orient2d(a, b, c);
    }
  }
  Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) const {
    tick(Predicate::incircle);
    if constexpr (detail::reports_planar_stages<K>::value) {
      AdaptiveStage s = AdaptiveStage::filter;
      const Sign r = inner_.incircle(a, b, c, d, s);
      ++counts_.stages[static_cast<int>(Predicate::incircle)][static_cast<int>(s)];
      return r;
    } else {
      return inner_.incircle(a, b, c, d);
    }
  }
  Sign compare_distance(const Point2& o, const Point2& p, const Point2& q) const {
    tick(Predicate::compare_distance);
    if constexpr (detail::reports_planar_stages<K>::value) {
      AdaptiveStage s = AdaptiveStage::filter;
      const Sign r = inner_.compare_distance(o, p, q, s);
      ++counts_.stages[static_cast<int>(Predicate::compare_distance)][static_cast<int>(s)];
      return r;
    } else {
      return inner_.compare_distance(o, p, q);
    }
  }
  template <class Q = K, class = std::enable_if_t<detail::has_spatial_predicates<Q>::value>>
  Sign orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) const {
    tick(Predicate::orient3d);
    if constexpr (detail::reports_spatial_stages<K>::value) {
      AdaptiveStage s = AdaptiveStage::filter;
      const Sign r = inner_.orient3d(a, b, c, d, s);
      ++counts_.stages[static_cast<int>(Predicate::orient3d)][static_cast<int>(s)];
      return r;
    } else {
      return inner_.orient3d(a, b, c, d);
    }
  }
  template <class Q = K, class = std::enable_if_t<detail::has_spatial_predicates<Q>::value>>
  Sign insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                const Point3& e) const {
    tick(Predicate::insphere);
    if constexpr (detail::reports_spatial_stages<K>::value) {
      AdaptiveStage s = AdaptiveStage::filter;
      const Sign r = inner_.insphere(a, b, c, d, e, s);
      ++counts_.stages[static_cast<int>(Predicate::insphere)][static_cast<int>(s)];
      return r;
    } else {
      return inner_.insphere(a, b, c, d, e);
    }
  }

  const PredicateCounts& counts() const noexcept { return counts_; }
  void reset() noexcept { counts_ = {}; }
  const K& inner() const noexcept { return inner_; }

 private:
  void tick(Predicate p) const noexcept { ++counts_.calls[static_cast<int>(p)]; }

  K inner_{};
  mutable PredicateCounts counts_{};
};

}  // namespace sweepcircle
