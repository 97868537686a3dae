// SPDX-License-Identifier: MIT
// Limits and faults of the C++ and C entry points:
//  - more points than 32-bit half-edge ids can address is refused with an error naming the
//    limit, before a single point is read (the points here are an unreadable page: any read
//    would crash) and without allocating for them;
//  - allocation failure at any allocation inside triangulate() and verify() reaches the caller
//    as std::bad_alloc, with nothing else thrown and nothing leaked (the sanitizer build runs
//    this with leak detection), and the next call succeeds.
//
// Its own executable: it replaces the global operator new (fail_allocation.h).
#include <sweepcircle/point_sets.h>
#include <sweepcircle/sweepcircle.h>
#include <sweepcircle/triangulation.h>
#include <sweepcircle/verify.h>

#include <gtest/gtest.h>

#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "fail_allocation.h"

namespace {

using sweepcircle::Point2;
using sweepcircle::Triangulation;
namespace ps = sweepcircle::point_sets;
using sweepcircle_test::allocation_failed;
using sweepcircle_test::allocations_left;

constexpr std::size_t limit = 715827882;  // the documented maximum (triangulation.h)
static_assert(limit == sweepcircle::detail::max_points);

/// A page that cannot be read: the points of the too-large calls.
class UnreadablePage {
 public:
  UnreadablePage() {
    size_ = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    p_ = mmap(nullptr, size_, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  }
  ~UnreadablePage() {
    if (p_ != MAP_FAILED) munmap(p_, size_);
  }
  bool ok() const { return p_ != MAP_FAILED; }
  const Point2* points() const { return static_cast<const Point2*>(p_); }
  const double* xy() const { return static_cast<const double*>(p_); }

 private:
  void* p_;
  std::size_t size_;
};

TEST(Limits, TooManyPointsNamesTheLimitBeforeReading) {
  const UnreadablePage page;
  ASSERT_TRUE(page.ok());
  for (const std::size_t n : {limit + 1, limit + 2, std::size_t{1} << 32, std::size_t(-1) / 16}) {
    const long before = sweepcircle_test::allocations_made;
    try {
      (void)sweepcircle::triangulate(page.points(), n);
      ADD_FAILURE() << n << " points accepted";
    } catch (const sweepcircle::InvalidInputError& e) {
      // Nothing allocated for the points: only the message strings.
      EXPECT_LE(sweepcircle_test::allocations_made - before, 8);
      EXPECT_EQ(e.index(), n);
      const std::string what = e.what();
      EXPECT_NE(what.find("715827882"), std::string::npos) << what;
      EXPECT_NE(what.find(std::to_string(n)), std::string::npos) << what;
    }
    sweepcircle_triangulation t{};
    sweepcircle_error err;
    EXPECT_EQ(sweepcircle_triangulate(page.xy(), n, nullptr, &t, &err), SWEEPCIRCLE_TOO_MANY_POINTS);
    EXPECT_NE(std::strstr(err.message, "715827882"), nullptr) << err.message;
    EXPECT_EQ(t.triangles, nullptr);
    sweepcircle_triangulation_free(&t);
  }
}

std::vector<Point2> family_points(ps::Family family, std::size_t n) { return ps::generate(family, n, 4); }

/// Calls call() with allocation k failing, for k = 0, 1, ... until a call succeeds with nothing
/// injected (a failure the library absorbs, e.g. a sort falling back to less memory, is fine).
/// Every failed call must throw std::bad_alloc and nothing else. Returns the number of calls.
template <class Call>
long fail_each_allocation(const char* what, Call call) {
  for (long k = 0; k < 200000; ++k) {
    allocation_failed = false;
    allocations_left = k;
    std::string other;
    bool bad_alloc = false;
    try {
      call();
    } catch (const std::bad_alloc&) {
      bad_alloc = true;
    } catch (const std::exception& e) {
      other = e.what();
    } catch (...) {
      other = "a non-standard exception";
    }
    allocations_left = -1;
    if (!other.empty()) {
      ADD_FAILURE() << what << ": allocation " << k << " failing gave: " << other;
      return k;
    }
    if (bad_alloc && !allocation_failed) {
      ADD_FAILURE() << what << ": std::bad_alloc without an injected failure";
      return k;
    }
    if (!bad_alloc && !allocation_failed) return k;
  }
  ADD_FAILURE() << what << ": still failing after 200000 allocations";
  return -1;
}

TEST(OutOfMemory, TriangulateThrowsBadAllocAndLeavesTheResultAlone) {
  for (ps::Family family : {ps::Family::uniform, ps::Family::grid, ps::Family::cocircular,
                            ps::Family::collinear, ps::Family::duplicates}) {
    const std::vector<Point2> p = family_points(family, 300);
    const Triangulation expected = sweepcircle::triangulate(p.data(), p.size());
    for (const bool stats : {false, true}) {
      sweepcircle::Options options;
      options.collect_stats = stats;
      Triangulation t = expected;  // assigned only when a call succeeds
      bool assigned_wrong = false;
      const long calls = fail_each_allocation(ps::family_name(family), [&] {
        try {
          t = sweepcircle::triangulate(p.data(), p.size(), options);
        } catch (...) {
          // A failed call must leave t as it was (here: the expected result).
          if (t.triangles != expected.triangles || t.hull != expected.hull) assigned_wrong = true;
          throw;
        }
      });
      EXPECT_FALSE(assigned_wrong) << ps::family_name(family);
      EXPECT_GT(calls, 2) << ps::family_name(family) << ": hardly any allocation was made?";
      EXPECT_EQ(t.triangles, expected.triangles) << ps::family_name(family);
      EXPECT_EQ(t.vertex_of, expected.vertex_of) << ps::family_name(family);
      if (!stats) std::printf("%s: %ld allocations\n", ps::family_name(family), calls);
    }
  }
}

TEST(OutOfMemory, VerifyThrowsBadAllocNeverAVerdict) {
  for (ps::Family family : {ps::Family::uniform, ps::Family::cocircular, ps::Family::collinear}) {
    const std::vector<Point2> p = family_points(family, 300);
    const Triangulation t = sweepcircle::triangulate(p.data(), p.size());
    Triangulation broken = t;
    if (!broken.triangles.empty()) std::swap(broken.triangles[0], broken.triangles[1]);
    else broken.hull.pop_back();
    for (const Triangulation* tri : {&t, static_cast<const Triangulation*>(&broken)}) {
      bool ok = false;
      const long calls = fail_each_allocation(ps::family_name(family), [&] {
        ok = sweepcircle::verify(p.data(), p.size(), *tri).ok();
      });
      EXPECT_GT(calls, 0) << ps::family_name(family);
      EXPECT_EQ(ok, tri == &t) << ps::family_name(family);  // the last call's verdict is right
      // The index-array overload, without halfedges (derived inside).
      fail_each_allocation(ps::family_name(family), [&] {
        ok = sweepcircle::verify(p.data(), p.size(), tri->triangles.data(), tri->triangle_count()).ok();
      });
      if (tri == &t) {
        EXPECT_TRUE(ok) << ps::family_name(family);
      }
    }
  }
}

}  // namespace
