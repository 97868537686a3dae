// SPDX-License-Identifier: MIT
// Every exact kernel gives the oracle's sign (ExactKernel<mpq_rational>, or cpp_rational without
// GMP) on every predicate, over the input families that break naive floating point: random boxes
// of many scales, raw bit patterns over the whole finite range, and near-degenerate constructions.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cfloat>

#include "kernel_test_support.h"

namespace {

using namespace kt;
namespace bmp = boost::multiprecision;

template <class K>
class ExactKernels : public ::testing::Test {
 protected:
  K kernel{};
  // The cpp backends are an order of magnitude slower than GMP; fewer cases keep the suite short.
  static int n(int full) {
    return cases(std::is_same_v<K, sc::ExactKernel<bmp::cpp_rational>> ||
                         std::is_same_v<K, sc::ExactKernel<bmp::cpp_int>>
                     ? full / 16
                     : full);
  }
};

using ExactKernelTypes = ::testing::Types<sc::AdaptiveKernel, sc::Counting<sc::AdaptiveKernel>,
                                          sc::ExactKernel<>, sc::ExactKernel<bmp::cpp_rational>,
                                          sc::ExactKernel<bmp::cpp_int>
#if SWEEPCIRCLE_HAVE_GMP
                                          ,
                                          sc::ExactKernel<bmp::mpz_int>
#endif
                                          >;
TYPED_TEST_SUITE(ExactKernels, ExactKernelTypes);

TYPED_TEST(ExactKernels, UniformBoxesOfManyScales) {
  Rng rng(1);
  for (int i = 0; i < this->n(2000); ++i) {
    const ScaledBox box = ScaledBox::draw(rng);
    std::array<sc::Point2, 4> p;
    for (auto& q : p) q = {box.coord(rng, box.center_x), box.coord(rng, box.center_y)};
    ASSERT_TRUE(agrees_planar(this->kernel, p)) << "case " << i;
    std::array<sc::Point3, 5> s;
    for (auto& q : s)
      q = {box.coord(rng, box.center_x), box.coord(rng, box.center_y), box.coord(rng, box.center_z)};
    ASSERT_TRUE(agrees_spatial(this->kernel, s)) << "case " << i;
  }
}

TYPED_TEST(ExactKernels, RawBitPatternsOverTheWholeFiniteRange) {
  Rng rng(2);
  for (int i = 0; i < this->n(1000); ++i) {
    std::array<sc::Point2, 4> p;
    for (auto& q : p) q = {raw_double(rng), raw_double(rng)};
    ASSERT_TRUE(agrees_planar(this->kernel, p)) << "case " << i;
    std::array<sc::Point3, 5> s;
    for (auto& q : s) q = {raw_double(rng), raw_double(rng), raw_double(rng)};
    ASSERT_TRUE(agrees_spatial(this->kernel, s)) << "case " << i;
  }
}

TYPED_TEST(ExactKernels, NearDegenerateLinesAndCircles) {
  Rng rng(3);
  for (int i = 0; i < this->n(2000); ++i) {
    const int spread = i % 4;  // 0: just rounded, else up to 1..3 ulps
    const auto line = near_line<4>(rng, spread);
    ASSERT_TRUE(agrees_planar(this->kernel, line)) << "line case " << i;
    ASSERT_TRUE(agrees_planar(this->kernel, near_circle(rng, spread))) << "circle case " << i;
  }
}

TYPED_TEST(ExactKernels, NearDegeneratePlanesAndSpheres) {
  Rng rng(4);
  for (int i = 0; i < this->n(600); ++i) {
    const int spread = i % 4;
    ASSERT_TRUE(agrees_spatial(this->kernel, near_plane(rng, spread))) << "plane case " << i;
    ASSERT_TRUE(agrees_spatial(this->kernel, near_sphere(rng, spread))) << "sphere case " << i;
  }
}

TYPED_TEST(ExactKernels, KettnerClassroomGrid) {
  // Kettner et al. 2008: (0.5 + i 2^-53, 0.5 + j 2^-53) against (12, 12), (24, 24).
  const sc::Point2 q{12, 12}, r{24, 24};
  const int size = this->n(2000) >= 1000 ? 40 : 12;
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) {
      const sc::Point2 p{0.5 + i * 0x1p-53, 0.5 + j * 0x1p-53};
      const sc::Point2 s{0.5 + j * 0x1p-53, 0.5 + i * 0x1p-53};
      ASSERT_TRUE(agrees_planar(this->kernel, {p, q, r, s})) << i << " " << j;
      ASSERT_TRUE(agrees_planar(this->kernel, {q, p, s, r})) << i << " " << j;
    }
}

TYPED_TEST(ExactKernels, LargeOffsetsPlusSmallIntegers) {
  Rng rng(5);
  std::uniform_int_distribution<int> small(-8, 8);
  for (int i = 0; i < this->n(1000); ++i) {
    const double off = (i % 2) ? 1e15 : 0x1p52;
    std::array<sc::Point2, 4> p;
    for (auto& q : p) q = {off + small(rng), off + small(rng)};
    ASSERT_TRUE(agrees_planar(this->kernel, p)) << "case " << i;
    std::array<sc::Point3, 5> s;
    for (auto& q : s) q = {off + small(rng), off + small(rng), off + small(rng)};
    ASSERT_TRUE(agrees_spatial(this->kernel, s)) << "case " << i;
  }
}

TYPED_TEST(ExactKernels, ExactlyDegenerateIntegerInputsAreZero) {
  const auto& k = this->kernel;
  Rng rng(6);
  std::uniform_int_distribution<int> small(-1000, 1000);
  // Pythagorean points on the circle of radius 5 (and on the sphere of radius 3).
  const sc::Point2 circle[] = {{5, 0}, {3, 4}, {0, 5}, {-4, 3}, {-5, 0}, {-3, -4}, {4, -3}};
  const sc::Point3 sphere[] = {{3, 0, 0}, {1, 2, 2}, {2, -1, 2}, {-2, 2, 1}, {0, 0, -3}, {2, 2, -1}};
  for (int i = 0; i < this->n(500); ++i) {
    const double ox = small(rng), oy = small(rng), oz = small(rng);
    const double scale = std::ldexp(1.0, small(rng) % 200);  // powers of two keep it exact
    const double big = (i % 3 == 0) ? 1e15 : 0.0;
    // collinear: o, o + u, o + t u
    const double ux = small(rng), uy = small(rng);
    const int t = small(rng) % 7;
    const sc::Point2 a{big + ox, big + oy}, b{big + ox + ux, big + oy + uy},
        c{big + ox + t * ux, big + oy + t * uy};
    ASSERT_EQ(k.orient2d(a, b, c), sc::Sign::zero) << show(a) << show(b) << show(c);
    // cocircular (and equidistant from the centre)
    auto on_circle = [&](int j) {
      return sc::Point2{(circle[j].x + ox) * scale, (circle[j].y + oy) * scale};
    };
    const int j0 = i % 7, j1 = (i + 2) % 7, j2 = (i + 3) % 7, j3 = (i + 5) % 7;
    ASSERT_EQ(k.incircle(on_circle(j0), on_circle(j1), on_circle(j2), on_circle(j3)), sc::Sign::zero);
    ASSERT_EQ(k.compare_distance(sc::Point2{ox * scale, oy * scale}, on_circle(j0), on_circle(j3)),
              sc::Sign::zero);
    // coplanar: o + i u + j v
    const sc::Point3 u{double(small(rng)), double(small(rng)), double(small(rng))};
    const sc::Point3 v{double(small(rng)), double(small(rng)), double(small(rng))};
    auto on_plane = [&](int s, int w) {
      return sc::Point3{big + ox + s * u.x + w * v.x, big + oy + s * u.y + w * v.y,
                        big + oz + s * u.z + w * v.z};
    };
    ASSERT_EQ(k.orient3d(on_plane(0, 0), on_plane(1, 0), on_plane(0, 1), on_plane(i % 5, 3 - i % 4)),
              sc::Sign::zero);
    // cospherical
    auto on_sphere = [&](int s) {
      return sc::Point3{(sphere[s].x + ox) * scale, (sphere[s].y + oy) * scale,
                        (sphere[s].z + oz) * scale};
    };
    ASSERT_EQ(k.insphere(on_sphere(i % 6), on_sphere((i + 1) % 6), on_sphere((i + 2) % 6),
                         on_sphere((i + 3) % 6), on_sphere((i + 4) % 6)),
              sc::Sign::zero);
    // e equal to a vertex lies on the sphere.
    ASSERT_EQ(k.insphere(on_sphere(0), on_sphere(1), on_sphere(2), on_sphere(3), on_sphere(0)),
              sc::Sign::zero);
  }
}

// ---- algebraic laws -----------------------------------------------------------------------------

template <class K>
void check_laws(const std::array<sc::Point2, 4>& p, const std::array<sc::Point3, 5>& s) {
  const auto& [a, b, c, d] = p;
  const sc::Sign o = K::orient2d(a, b, c);
  ASSERT_EQ(K::orient2d(b, c, a), o);
  ASSERT_EQ(K::orient2d(c, a, b), o);
  ASSERT_EQ(K::orient2d(b, a, c), -o);
  ASSERT_EQ(K::orient2d(a, c, b), -o);
  const sc::Sign i = K::incircle(a, b, c, d);
  ASSERT_EQ(K::incircle(b, c, a, d), i);  // 3-cycles and double swaps are even
  ASSERT_EQ(K::incircle(b, a, d, c), i);
  ASSERT_EQ(K::incircle(d, a, c, b), i);  // (a d b): even
  ASSERT_EQ(K::incircle(b, a, c, d), -i);
  ASSERT_EQ(K::incircle(a, b, d, c), -i);
  ASSERT_EQ(K::compare_distance(a, c, b), -K::compare_distance(a, b, c));
  const auto& [e, f, g, h, k] = s;
  const sc::Sign o3 = K::orient3d(e, f, g, h);
  ASSERT_EQ(K::orient3d(f, g, e, h), o3);
  ASSERT_EQ(K::orient3d(f, e, h, g), o3);
  ASSERT_EQ(K::orient3d(f, e, g, h), -o3);
  ASSERT_EQ(K::orient3d(e, f, h, g), -o3);
  const sc::Sign is = K::insphere(e, f, g, h, k);
  ASSERT_EQ(K::insphere(f, g, e, h, k), is);
  ASSERT_EQ(K::insphere(k, e, f, g, h), is);  // 5-cycle: even
  ASSERT_EQ(K::insphere(f, e, g, h, k), -is);
  ASSERT_EQ(K::insphere(e, f, g, k, h), -is);
}

TEST(AlgebraicLaws, SignFlipsUnderSwapsAndIsInvariantUnderEvenPermutations) {
  Rng rng(7);
  for (int i = 0; i < cases(1000); ++i) {
    const int spread = i % 3;
    const auto line = near_line<4>(rng, spread);
    const auto circle = near_circle(rng, spread);
    const auto plane = near_plane(rng, spread);
    const auto sphere = near_sphere(rng, spread);
    check_laws<sc::AdaptiveKernel>(line, plane);
    check_laws<sc::AdaptiveKernel>(circle, sphere);
    if (i % 8 == 0) check_laws<Oracle>(circle, sphere);
    if (HasFatalFailure()) {
      ADD_FAILURE() << "case " << i << ": " << show(line) << " | " << show(circle);
      return;
    }
  }
}

// ---- sign conventions, pinned against Shewchuk's predicates.c -----------------------------------

TEST(SignConventions, Orient3dPositiveWhenDBelowCounterClockwisePlane) {
  // a, b, c counter-clockwise seen from +z; d below (z < 0) => positive (Shewchuk).
  const sc::Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_EQ(sc::orient3d(a, b, c, {0.2, 0.2, -1}), sc::Sign::positive);
  EXPECT_EQ(sc::orient3d(a, b, c, {0.2, 0.2, 1}), sc::Sign::negative);
  EXPECT_EQ(sc::orient3d(a, b, c, {5, -7, 0}), sc::Sign::zero);
  EXPECT_EQ(Oracle::orient3d(a, b, c, {0.2, 0.2, -1}), sc::Sign::positive);
  EXPECT_EQ(sc::FloatKernel::orient3d(a, b, c, {0.2, 0.2, -1}), sc::Sign::positive);
}

TEST(SignConventions, InspherePositiveWhenEInsidePositivelyOrientedSphere) {
  const sc::Point3 a{1, 0, 0}, b{0, 1, 0}, c{-1, 0, 0}, d{0, 0, -1};
  ASSERT_EQ(sc::orient3d(a, b, c, d), sc::Sign::positive);
  EXPECT_EQ(sc::insphere(a, b, c, d, {0, 0, 0}), sc::Sign::positive);
  EXPECT_EQ(sc::insphere(a, b, c, d, {0, 0, 2}), sc::Sign::negative);
  EXPECT_EQ(sc::insphere(a, b, c, d, {0, -1, 0}), sc::Sign::zero);
  // With the orientation reversed the sign reverses (Shewchuk: the sign is that of
  // orient3d(a,b,c,d) times "inside").
  EXPECT_EQ(sc::insphere(b, a, c, d, {0, 0, 0}), sc::Sign::negative);
  EXPECT_EQ(Oracle::insphere(a, b, c, d, {0, 0, 0}), sc::Sign::positive);
  EXPECT_EQ(sc::FloatKernel::insphere(a, b, c, d, {0, 0, 0}), sc::Sign::positive);
}

TEST(SignConventions, CompareDistancePositiveWhenPFarther) {
  EXPECT_EQ(sc::compare_distance({0, 0}, {3, 0}, {0, 2}), sc::Sign::positive);
  EXPECT_EQ(sc::compare_distance({0, 0}, {1, 0}, {0, 2}), sc::Sign::negative);
  EXPECT_EQ(sc::compare_distance({1, 1}, {4, 5}, {6, 1}), sc::Sign::zero);
}

TEST(SignConventions, SignedZerosAreZero) {
  EXPECT_EQ(sc::orient2d({-0.0, 0.0}, {0.0, -0.0}, {-0.0, -0.0}), sc::Sign::zero);
  EXPECT_EQ(sc::incircle({-0.0, 0.0}, {1, 0}, {0, 1}, {0.0, -0.0}), sc::Sign::zero);
  EXPECT_EQ(sc::orient2d({-0.0, 0.0}, {1, 0}, {0, 1}), sc::Sign::positive);
}

// ---- FloatKernel: compiles against the concept and is right where doubles are exact -------------

TEST(FloatKernel, AgreesOnSmallIntegerInput) {
  Rng rng(8);
  std::uniform_int_distribution<int> small(-100, 100);  // every determinant exact in double
  for (int i = 0; i < cases(2000); ++i) {
    std::array<sc::Point2, 4> p;
    for (auto& q : p) q = {double(small(rng)), double(small(rng))};
    std::array<sc::Point3, 5> s;
    for (auto& q : s) q = {double(small(rng)), double(small(rng)), double(small(rng))};
    ASSERT_TRUE(agrees_planar(sc::FloatKernel{}, p));
    ASSERT_TRUE(agrees_spatial(sc::FloatKernel{}, s));
  }
}

// ---- RapidCheck properties (shrinking on failure) ---------------------------------------------

rc::Gen<double> raw_finite_double() {
  return rc::gen::suchThat(rc::gen::map(rc::gen::arbitrary<std::uint64_t>(), from_bits),
                           [](double v) { return std::isfinite(v); });
}

/// Coordinates m * 2^e + offset for one common scale e, mantissas m up to 2^53.
rc::Gen<std::vector<double>> scaled_coordinates(std::size_t n) {
  return rc::gen::mapcat(rc::gen::inRange(-1000, 1000), [n](int e) {
    return rc::gen::map(
        rc::gen::pair(rc::gen::inRange<std::int64_t>(-(1LL << 53), 1LL << 53),
                      rc::gen::container<std::vector<std::int64_t>>(
                          n, rc::gen::inRange<std::int64_t>(-(1LL << 53), 1LL << 53))),
        [e](const std::pair<std::int64_t, std::vector<std::int64_t>>& v) {
          std::vector<double> out;
          const double offset = std::ldexp(static_cast<double>(v.first), e + 2);
          for (std::int64_t m : v.second) out.push_back(offset + std::ldexp(static_cast<double>(m), e - 53));
          return out;
        });
  });
}

void check_coordinates(const std::vector<double>& v) {
  const std::array<sc::Point2, 4> p{{{v[0], v[1]}, {v[2], v[3]}, {v[4], v[5]}, {v[6], v[7]}}};
  const auto planar = agrees_planar(sc::AdaptiveKernel{}, p);
  if (!planar) RC_FAIL(planar.message());
  const std::array<sc::Point3, 5> s{{{v[0], v[1], v[2]},
                                     {v[3], v[4], v[5]},
                                     {v[6], v[7], v[8]},
                                     {v[9], v[10], v[11]},
                                     {v[12], v[13], v[14]}}};
  const auto spatial = agrees_spatial(sc::AdaptiveKernel{}, s);
  if (!spatial) RC_FAIL(spatial.message());
}

RC_GTEST_PROP(AdaptiveProperties, AgreesWithOracleOnScaledBoxes, ()) {
  check_coordinates(*scaled_coordinates(15));
}

RC_GTEST_PROP(AdaptiveProperties, AgreesWithOracleOnRawBitPatterns, ()) {
  check_coordinates(*rc::gen::container<std::vector<double>>(15, raw_finite_double()));
}

RC_GTEST_PROP(AdaptiveProperties, AgreesWithOracleOnUlpPerturbedCopies, ()) {
  // Points that share most of their bits: a base point and copies moved by a few ulps.
  const auto base = *rc::gen::container<std::vector<double>>(3, raw_finite_double());
  const auto moves = *rc::gen::container<std::vector<int>>(15, rc::gen::inRange(-3, 4));
  std::vector<double> v(15);
  for (int i = 0; i < 15; ++i) v[i] = ulps(base[i % 3], moves[i]);
  RC_PRE(std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }));
  check_coordinates(v);
}

}  // namespace
