// SPDX-License-Identifier: MIT
// Issue 16 point 3: out of memory inside a predicate must not kill the process. The exact stage
// allocates nothing, so the predicates give the right sign with every allocation failing, and
// the C API on input that reaches that stage returns SWEEPCIRCLE_OUT_OF_MEMORY or the right
// triangulation for each injected failure, never an abort.
//
// Its own executable: it replaces the global operator new, armed only around the calls tested.
#include <gtest/gtest.h>

#include <cfloat>
#include <cstdlib>
#include <new>
#include <vector>

#include <sweepcircle/kernel.h>
#if SWEEPCIRCLE_TEST_CAPI
#include <sweepcircle/sweepcircle.h>
#endif
#if SWEEPCIRCLE_HAVE_GMP
#include <gmp.h>
#endif

namespace {
long allocations_left = -1;  // before one fails; negative: never fail
long allocations_tried = 0;  // while armed
bool armed = false;
[[gnu::noinline]] void release(void* p) noexcept { std::free(p); }
}  // namespace

void* operator new(std::size_t size) {
  if (armed) ++allocations_tried;
  if (allocations_left == 0) throw std::bad_alloc();
  if (allocations_left > 0) --allocations_left;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return operator new(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }

namespace {

#if SWEEPCIRCLE_HAVE_GMP
// GMP allocates with malloc, not operator new: count its allocations too (GMP cannot fail one).
void* gmp_allocate(std::size_t size) {
  if (armed) ++allocations_tried;
  return std::malloc(size);
}
void* gmp_reallocate(void* p, std::size_t, std::size_t size) {
  if (armed) ++allocations_tried;
  return std::realloc(p, size);
}
void gmp_free(void* p, std::size_t) { std::free(p); }
const bool gmp_counted = (mp_set_memory_functions(gmp_allocate, gmp_reallocate, gmp_free), true);
#endif

namespace sc = sweepcircle;
using Oracle = sc::ExactKernel<sc::DefaultExactRational>;

/// Runs f with every allocation failing; returns its result, and how many were attempted.
template <class F>
auto with_allocation_failing(F f, long& tried) {
  allocations_tried = 0;
  allocations_left = 0;
  armed = true;
  const auto r = f();
  armed = false;
  allocations_left = -1;
  tried = allocations_tried;
  return r;
}

TEST(KernelOutOfMemory, IssueSixteenIncircleGivesTheRightSignWithNoMemory) {
  const sc::Point2 a{1e300, 0}, b{0, 1e300}, c{-1e300, 0}, d{1, -1e300};
  const sc::Sign want = Oracle::incircle(a, b, c, d);
  long tried = -1;
  sc::AdaptiveStage stage{};
  const sc::Sign got =
      with_allocation_failing([&] { return sc::AdaptiveKernel::incircle(a, b, c, d, stage); }, tried);
  EXPECT_EQ(stage, sc::AdaptiveStage::big_number);
  EXPECT_EQ(got, want);
  EXPECT_EQ(tried, 0);
  EXPECT_EQ(with_allocation_failing([&] { return sc::incircle(a, b, c, d); }, tried), want);
  EXPECT_EQ(tried, 0);
}

// Every predicate, on inputs that reach the big-number stage, allocates nothing.
TEST(KernelOutOfMemory, NoPredicateAllocatesOnTheBigNumberStage) {
  const double M = DBL_MAX, m = DBL_TRUE_MIN;
  const sc::Point2 p[] = {{M, m}, {-m, M / 3}, {-M, -m}, {3 * m, -M}};
  const sc::Point3 s[] = {{M, m, -M}, {-m, M / 3, m}, {-M, -m, 5 * m}, {3 * m, -M, M / 7},
                          {m, 0x1.123456789abcdp+1000, -m}};
  long tried = -1;
  auto expect = [&](sc::Sign got, sc::Sign want, const sc::AdaptiveStage& stage, const char* what) {
    EXPECT_EQ(got, want) << what;
    EXPECT_EQ(tried, 0) << what;
    EXPECT_EQ(stage, sc::AdaptiveStage::big_number) << what;
  };
  sc::AdaptiveStage st{};
  expect(with_allocation_failing([&] { return sc::AdaptiveKernel::orient2d(p[0], p[1], p[2], st); }, tried),
         Oracle::orient2d(p[0], p[1], p[2]), st, "orient2d");
  expect(with_allocation_failing(
             [&] { return sc::AdaptiveKernel::incircle(p[0], p[1], p[2], p[3], st); }, tried),
         Oracle::incircle(p[0], p[1], p[2], p[3]), st, "incircle");
  expect(with_allocation_failing(
             [&] { return sc::AdaptiveKernel::compare_distance(p[0], p[1], p[3], st); }, tried),
         Oracle::compare_distance(p[0], p[1], p[3]), st, "compare_distance");
  expect(with_allocation_failing(
             [&] { return sc::AdaptiveKernel::orient3d(s[0], s[1], s[2], s[3], st); }, tried),
         Oracle::orient3d(s[0], s[1], s[2], s[3]), st, "orient3d");
  expect(with_allocation_failing(
             [&] { return sc::AdaptiveKernel::insphere(s[0], s[1], s[2], s[3], s[4], st); }, tried),
         Oracle::insphere(s[0], s[1], s[2], s[3], s[4]), st, "insphere");
  EXPECT_EQ(with_allocation_failing([&] { return sc::ExactKernel<>::insphere(s[0], s[1], s[2], s[3], s[4]); }, tried),
            Oracle::insphere(s[0], s[1], s[2], s[3], s[4]));
  EXPECT_EQ(tried, 0);
}

#if SWEEPCIRCLE_TEST_CAPI
// Points near 1e300 and subnormal ones, so that incircle and orient2d reach the big-number stage.
std::vector<double> extreme_points() {
  std::vector<double> xy;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 2; ++j) {
      const double big = 1e300 * (1 + i % 4) * (j ? 1 : -1) + (i % 3) * 1e284;
      const double tiny = DBL_TRUE_MIN * (i * 7 + j * 3 + 1);
      xy.push_back(i % 2 ? big : tiny);
      xy.push_back(i % 3 ? tiny * (j ? -1 : 1) : big / (i + 1));
    }
  // and four points on one circle at the top of the range (an exactly cocircular quadruple)
  for (double x : {1e300, 0.0, -1e300, 0.0}) xy.push_back(x);
  for (double y : {0.0, 1e300, 0.0, -1e300}) xy.push_back(y);
  return xy;
}

TEST(KernelOutOfMemory, CApiOnExtremeInputReturnsOutOfMemoryOrTheRightResult) {
  const std::vector<double> xy = extreme_points();
  const std::size_t n = xy.size() / 2;
  sweepcircle_triangulation want;
  ASSERT_EQ(sweepcircle_triangulate(xy.data(), n, nullptr, &want, nullptr), SWEEPCIRCLE_OK);
  ASSERT_GT(want.num_triangles, 4u);
  const std::vector<std::uint32_t> want_triangles(want.triangles, want.triangles + 3 * want.num_triangles);
  sweepcircle_triangulation_free(&want);
  long k = 0, out_of_memory = 0;
  for (;; ++k) {
    ASSERT_LT(k, 100000) << "still failing";
    sweepcircle_triangulation t;
    sweepcircle_error err;
    allocations_left = k;
    const int status = sweepcircle_triangulate(xy.data(), n, nullptr, &t, &err);
    allocations_left = -1;
    if (status == SWEEPCIRCLE_OUT_OF_MEMORY) {
      ++out_of_memory;
      EXPECT_EQ(t.triangles, nullptr);
      continue;
    }
    ASSERT_EQ(status, SWEEPCIRCLE_OK) << "allocation " << k << ": " << err.message;
    EXPECT_EQ(std::vector<std::uint32_t>(t.triangles, t.triangles + 3 * t.num_triangles), want_triangles)
        << "allocation " << k;
    sweepcircle_triangulation_free(&t);
    break;
  }
  EXPECT_EQ(out_of_memory, k);  // every call before the first success ran out of memory
  EXPECT_GT(k, 0);
}
#endif

}  // namespace
