// SPDX-License-Identifier: MIT
// sweepcircle: CgalKernel<K>, the Kernel concept over a CGAL kernel (built when CGAL is found).
//
// Typical K: CGAL::Exact_predicates_inexact_constructions_kernel (Epick, filtered exact
// predicates) or CGAL::Exact_predicates_exact_constructions_kernel (Epeck). Sign conventions are
// mapped to Shewchuk's: CGAL's orientation(p,q,r,s) is positive when s lies on the side of plane
// pqr that Shewchuk calls "above", so orient3d and insphere flip CGAL's sign.
#pragma once

#include <CGAL/Algebraic_structure_traits.h>
#include <CGAL/enum.h>

#include <type_traits>

#include "types.h"

namespace sweepcircle {

template <class K>
struct CgalKernel {
  using cgal_kernel = K;
  static constexpr const char* name = "cgal";
  /// Exact when K's predicates are (filtered, as Epick and Epeck) or its number type is exact
  /// (Simple_cartesian<Gmpq>); Simple_cartesian<double> is not.
  static constexpr bool is_exact =
      bool(K::Has_filtered_predicates) ||
      std::is_same_v<typename CGAL::Algebraic_structure_traits<typename K::FT>::Is_exact, CGAL::Tag_true>;

  static Sign orient2d(const Point2& a, const Point2& b, const Point2& c) {
    return convert(typename K::Orientation_2()(p2(a), p2(b), p2(c)));
  }
  static Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
    return convert(typename K::Side_of_oriented_circle_2()(p2(a), p2(b), p2(c), p2(d)));
  }
  static Sign compare_distance(const Point2& o, const Point2& p, const Point2& q) {
    return convert(typename K::Compare_distance_2()(p2(o), p2(p), p2(q)));
  }
  static Sign orient3d(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    return -convert(typename K::Orientation_3()(p3(a), p3(b), p3(c), p3(d)));
  }
  static Sign insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                       const Point3& e) {
    return -convert(typename K::Side_of_oriented_sphere_3()(p3(a), p3(b), p3(c), p3(d), p3(e)));
  }

 private:
  static typename K::Point_2 p2(const Point2& p) { return typename K::Point_2(p.x, p.y); }
  static typename K::Point_3 p3(const Point3& p) { return typename K::Point_3(p.x, p.y, p.z); }
  template <class E>
  static Sign convert(E e) {
    return static_cast<Sign>(static_cast<int>(e));
  }
};

}  // namespace sweepcircle
