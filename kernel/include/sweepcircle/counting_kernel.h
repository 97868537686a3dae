// sweepcircle: Counting<K>, a kernel that forwards to K and counts the calls of each predicate.
//
// Zero cost when not used: it is a separate type, chosen by the caller. Copies share nothing;
// read counts() from the object the algorithm used (triangulate(points, n, options, kernel)).
#pragma once

#include <array>
#include <cstdint>

#include "kernel_concept.h"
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
  std::uint64_t operator[](Predicate p) const noexcept { return calls[static_cast<int>(p)]; }
};

template <class K>
class Counting {
 public:
  static constexpr const char* name = K::name;

  Counting() = default;
  explicit Counting(const K& inner) : inner_(inner) {}

  Sign orient2d(const Point2& a, const Point2& b, const Point2& c) const {
    tick(Predicate::orient2d);
    return inner_.orient2d(a, b, c);
  }
  Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) const {
    tick(Predicate::incircle);
    return inner_.incircle(a, b, c, d);
  }
  Sign compare_distance(const Point2& o, const Point2& p, const Point2& q) const {
    tick(Predicate::compare_distance);
    return inner_.compare_distance(o, p, q);
  }
  template <class Q = K, class = std::enable_if_t<detail::has_spatial_predicates<Q>::value>>
  Sign orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) const {
    tick(Predicate::orient3d);
    return inner_.orient3d(a, b, c, d);
  }
  template <class Q = K, class = std::enable_if_t<detail::has_spatial_predicates<Q>::value>>
  Sign insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                const Point3& e) const {
    tick(Predicate::insphere);
    return inner_.insphere(a, b, c, d, e);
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
