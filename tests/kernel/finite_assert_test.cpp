// SPDX-License-Identifier: MIT
// The predicates' precondition (finite coordinates) is checked by an assertion at every entry
// point in debug builds. This executable is compiled with NDEBUG undefined whatever the build
// type (tests/kernel/CMakeLists.txt), and on its own, so the other tests keep release asserts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include <sweepcircle/kernel.h>

#ifdef NDEBUG
#error "finite_assert_test must be compiled with NDEBUG undefined"
#endif

namespace {

namespace sc = sweepcircle;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
const char* const message = "NaN or infinite coordinate";

template <class K>
void expect_each_predicate_asserts() {
  const sc::Point2 o{0, 0}, x{1, 0}, y{0, 1}, bad{inf, 0}, worse{0, nan};
  const sc::Point3 O{0, 0, 0}, X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1}, W{1, 1, 1}, Bad{0, 0, -inf};
  EXPECT_DEATH(K::orient2d(o, x, bad), message);
  EXPECT_DEATH(K::orient2d(worse, x, y), message);
  EXPECT_DEATH(K::incircle(o, x, y, bad), message);
  EXPECT_DEATH(K::compare_distance(worse, x, y), message);
  EXPECT_DEATH(K::orient3d(O, X, Bad, Z), message);
  EXPECT_DEATH(K::insphere(O, X, Y, Z, Bad), message);
  // Finite input passes the check, whatever its magnitude.
  const double M = std::numeric_limits<double>::max();
  EXPECT_EQ(K::orient2d(o, {M, 0}, {0, M}), sc::Sign::positive);
  EXPECT_EQ(K::incircle({M, 0}, {0, M}, {-M, 0}, o), sc::Sign::positive);
  EXPECT_NE(K::orient3d(X, Y, Z, O), sc::Sign::zero);
  EXPECT_EQ(K::insphere(O, X, Y, Z, W), sc::Sign::zero);  // a vertex of the unit cube
}

TEST(FiniteAssertion, AdaptiveKernelEntryPoints) { expect_each_predicate_asserts<sc::AdaptiveKernel>(); }
TEST(FiniteAssertion, ExactKernelEntryPoints) { expect_each_predicate_asserts<sc::ExactKernel<>>(); }

TEST(FiniteAssertion, FreeFunctionsAndStagedOverloads) {
  const sc::Point2 o{0, 0}, x{1, 0}, bad{nan, nan};
  EXPECT_DEATH(sc::orient2d(o, x, bad), message);
  EXPECT_DEATH(sc::incircle(o, x, bad, o), message);
  sc::AdaptiveStage stage{};
  EXPECT_DEATH(sc::AdaptiveKernel::orient2d(bad, o, x, stage), message);
  EXPECT_EQ(sc::AdaptiveKernel::orient2d(o, x, {0, 1}, stage), sc::Sign::positive);
}

// FixedInteger's width assertions (a limb count above its capacity) are live here: the widest
// calls, every coordinate at one end of the range or the other, must not trip them.
TEST(WidthAssertion, ExactKernelAtTheExtremesOfTheRange) {
  const double M = std::numeric_limits<double>::max(), m = std::numeric_limits<double>::denorm_min();
  const double ends[] = {M, -M, m, -m, 0x1.fffffffffffffp-1022, -0x1.fffffffffffffp-1022};
  std::uint64_t state = 7;
  auto pick = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return ends[(state >> 33) % 6];
  };
  int nonzero = 0;
  for (int i = 0; i < 2000; ++i) {
    const sc::Point2 a{pick(), pick()}, b{pick(), pick()}, c{pick(), pick()}, d{pick(), pick()};
    const sc::Point3 A{pick(), pick(), pick()}, B{pick(), pick(), pick()}, C{pick(), pick(), pick()};
    const sc::Point3 D{pick(), pick(), pick()}, E{pick(), pick(), pick()};
    nonzero += sc::ExactKernel<>::orient2d(a, b, c) != sc::Sign::zero;
    nonzero += sc::ExactKernel<>::incircle(a, b, c, d) != sc::Sign::zero;
    nonzero += sc::ExactKernel<>::compare_distance(a, b, c) != sc::Sign::zero;
    nonzero += sc::ExactKernel<>::orient3d(A, B, C, D) != sc::Sign::zero;
    nonzero += sc::ExactKernel<>::insphere(A, B, C, D, E) != sc::Sign::zero;
  }
  EXPECT_GT(nonzero, 5000);  // mostly decided, not all zero
}

}  // namespace
