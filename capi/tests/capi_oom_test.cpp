// SPDX-License-Identifier: MIT
// The C API under memory exhaustion: the k-th allocation inside a call fails, for every k until
// the call needs no more. Each call must return SWEEPCIRCLE_OUT_OF_MEMORY (or succeed), leave the
// output empty, and leak nothing (the sanitizer build runs this with leak detection).
//
// Its own executable: it replaces the global operator new, armed only around the calls tested.
#include <sweepcircle/sweepcircle.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <vector>

#include <sweepcircle/point_sets.h>

namespace {
// Allocations left before one fails; negative: never fail.
long allocations_left = -1;
bool injected = false;  // a failure was injected since armed
long live_allocations = 0;  // operator new minus operator delete (to see leaks without ASan)

// Out of line, so the compiler does not pair gtest's new-expressions with a free() and warn.
[[gnu::noinline]] void release(void* p) noexcept {
  if (p != nullptr) --live_allocations;
  std::free(p);
}
}  // namespace

void* operator new(std::size_t size) {
  if (allocations_left == 0) {
    injected = true;
    throw std::bad_alloc();
  }
  if (allocations_left > 0) --allocations_left;
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    ++live_allocations;
    return p;
  }
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
// The nothrow forms (std::stable_sort's temporary buffer) go through the same counter.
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

namespace ps = sweepcircle::point_sets;

std::vector<double> flat_points(ps::Family family, std::size_t n) {
  std::vector<double> xy;
  for (const sweepcircle::Point2& p : ps::generate(family, n, 4)) {
    xy.push_back(p.x);
    xy.push_back(p.y);
  }
  return xy;
}

// Calls call() with allocation k failing, for k = 0, 1, ... until a call succeeds with nothing
// injected (a failure the library absorbs, e.g. a sort falling back to less memory, is fine);
// check(status) runs unarmed. Returns how many calls were made.
template <class Call, class Check>
long fail_each_allocation(Call call, Check check) {
  for (long k = 0; k < 100000; ++k) {
    allocations_left = k;
    injected = false;
    const int status = call();
    allocations_left = -1;
    if (status == SWEEPCIRCLE_OK && !injected) return k;
    EXPECT_TRUE(status == SWEEPCIRCLE_OK || status == SWEEPCIRCLE_OUT_OF_MEMORY)
        << "allocation " << k << ": status " << status;
    if (status != SWEEPCIRCLE_OK && status != SWEEPCIRCLE_OUT_OF_MEMORY) return k;
    check(status);
  }
  ADD_FAILURE() << "still failing after 100000 allocations";
  return -1;
}

TEST(CApiOutOfMemory, TriangulateReportsItAndLeavesNothing) {
  for (ps::Family family : {ps::Family::uniform, ps::Family::grid, ps::Family::collinear,
                            ps::Family::duplicates}) {
    const std::vector<double> xy = flat_points(family, 300);
    sweepcircle_triangulation t;
    sweepcircle_error err;
    const long calls = fail_each_allocation(
        [&] { return sweepcircle_triangulate(xy.data(), xy.size() / 2, nullptr, &t, &err); },
        [&](int status) {
          if (status == SWEEPCIRCLE_OUT_OF_MEMORY) {
            EXPECT_EQ(err.status, status);
            EXPECT_NE(std::strstr(err.message, "out of memory"), nullptr) << err.message;
            EXPECT_EQ(t.triangles, nullptr);
            EXPECT_EQ(t.internal_, nullptr);
            EXPECT_EQ(t.num_triangles, 0u);
          }
          sweepcircle_triangulation_free(&t);
        });
    std::printf("%s: %ld allocations\n", ps::family_name(family), calls);
    EXPECT_GT(calls, 0) << ps::family_name(family) << ": no allocation was ever made?";
    EXPECT_GT(t.num_triangles + t.num_hull, 0u) << ps::family_name(family);
    sweepcircle_triangulation_free(&t);
  }
}

TEST(CApiOutOfMemory, VerifyReportsIt) {
  const std::vector<double> xy = flat_points(ps::Family::uniform, 300);
  const std::size_t n = xy.size() / 2;
  sweepcircle_triangulation t;
  ASSERT_EQ(sweepcircle_triangulate(xy.data(), n, nullptr, &t, nullptr), SWEEPCIRCLE_OK);
  sweepcircle_error err;
  const auto check = [&](int status) {
    if (status == SWEEPCIRCLE_OUT_OF_MEMORY) {
      EXPECT_NE(std::strstr(err.message, "out of memory"), nullptr) << err.message;
    }
  };
  EXPECT_GT(fail_each_allocation(
                [&] {
                  return sweepcircle_verify(xy.data(), n, t.triangles, t.num_triangles,
                                            t.halfedges, &err);
                },
                check),
            0);
  EXPECT_GT(fail_each_allocation(
                [&] { return sweepcircle_verify_triangulation(xy.data(), n, &t, &err); }, check),
            0);
  sweepcircle_triangulation_free(&t);
}

TEST(CApiReuse, RefillingAHeldResultFreesItFirst) {
  // A remeshing loop that never frees between calls: the memory held stays that of one result.
  const std::vector<double> xy = flat_points(ps::Family::uniform, 200);
  sweepcircle_triangulation t = SWEEPCIRCLE_TRIANGULATION_INIT;
  const long before = live_allocations;
  ASSERT_EQ(sweepcircle_triangulate(xy.data(), xy.size() / 2, nullptr, &t, nullptr), SWEEPCIRCLE_OK);
  const long one_result = live_allocations - before;
  EXPECT_GT(one_result, 0);
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(sweepcircle_triangulate(xy.data(), xy.size() / 2, nullptr, &t, nullptr), SWEEPCIRCLE_OK);
    EXPECT_EQ(live_allocations - before, one_result) << "refill " << i << " leaked";
  }
  // A failed refill frees the held result too, and leaves the struct empty.
  const double bad[] = {0, 0, 1, 0, NAN, 1};
  EXPECT_EQ(sweepcircle_triangulate(bad, 3, nullptr, &t, nullptr), SWEEPCIRCLE_NON_FINITE_INPUT);
  EXPECT_EQ(live_allocations, before);
  EXPECT_EQ(t.internal_, nullptr);
  sweepcircle_triangulation_free(&t);
  EXPECT_EQ(live_allocations, before);

  // Stray bytes are not taken for a result (nothing is freed through them).
  sweepcircle_triangulation junk;
  std::memset(&junk, 0xa5, sizeof junk);
  ASSERT_EQ(sweepcircle_triangulate(xy.data(), xy.size() / 2, nullptr, &junk, nullptr), SWEEPCIRCLE_OK);
  EXPECT_EQ(live_allocations - before, one_result);
  sweepcircle_triangulation_free(&junk);
  EXPECT_EQ(live_allocations, before);
}

}  // namespace
