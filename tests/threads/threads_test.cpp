// SPDX-License-Identifier: MIT
// Thread safety: triangulate(), verify(), the predicates and the C API called concurrently from
// several threads on shared read-only input. Every thread's results must equal the ones computed
// beforehand on one thread; CI also runs this under ThreadSanitizer (scripts/run-tests.sh), which
// reports any data race among the calls, e.g. on hidden shared state in the kernel's big-number
// stage or the sweep.
#include <sweepcircle/kernel.h>
#include <sweepcircle/point_sets.h>
#include <sweepcircle/sweepcircle.h>
#include <sweepcircle/triangulation.h>
#include <sweepcircle/verify.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

namespace {

using sweepcircle::Point2;
using sweepcircle::Point3;
using sweepcircle::Sign;
using sweepcircle::Triangulation;
namespace ps = sweepcircle::point_sets;

constexpr int thread_count = 4;
constexpr int rounds = 2;

/// Runs body(thread_index) on thread_count threads released together, so their calls overlap.
template <class Body>
void run_concurrently(Body body) {
  std::atomic<int> waiting{thread_count};
  std::vector<std::thread> threads;
  for (int t = 0; t < thread_count; ++t)
    threads.emplace_back([&, t] {
      waiting.fetch_sub(1);
      while (waiting.load() > 0) std::this_thread::yield();
      body(t);
    });
  for (auto& th : threads) th.join();
}

/// The shared input: families that take different paths through the sweep (degenerate,
/// duplicated, nearly collinear) and coordinates that reach the kernel's exact stages.
struct Inputs {
  std::vector<std::vector<Point2>> sets;
  Inputs() {
    for (ps::Family f : {ps::Family::uniform, ps::Family::grid, ps::Family::cocircular,
                         ps::Family::duplicates, ps::Family::nearly_collinear, ps::Family::collinear})
      sets.push_back(ps::generate(f, 1500, 7));
    // Near DBL_MAX and subnormal scales: the sweep's frame and the predicates' exponent windows.
    std::vector<Point2> huge, tiny;
    for (const Point2& p : ps::generate(ps::Family::grid, 400, 3, 30)) {
      huge.push_back({p.x * 0x1p1000, p.y * 0x1p1000});
      tiny.push_back({p.x * 0x1p-1060, p.y * 0x1p-1060});
    }
    sets.push_back(huge);
    sets.push_back(tiny);
  }
};

const Inputs& inputs() {
  static const Inputs shared;  // built before any thread starts (the tests call it first)
  return shared;
}

bool same(const Triangulation& a, const Triangulation& b) {
  return a.triangles == b.triangles && a.halfedges == b.halfedges && a.hull == b.hull &&
         a.vertex_of == b.vertex_of;
}

TEST(Threads, TriangulateAndVerifySharedInput) {
  const Inputs& in = inputs();
  std::vector<Triangulation> expected;
  for (const auto& p : in.sets) {
    expected.push_back(sweepcircle::triangulate(p.data(), p.size()));
    ASSERT_TRUE(sweepcircle::verify(p.data(), p.size(), expected.back()).ok());
    ASSERT_GT(expected.back().hull.size(), 0u);
  }
  std::atomic<int> mismatches{0}, rejected{0}, checked{0};
  run_concurrently([&](int t) {
    for (int r = 0; r < rounds; ++r)
      for (std::size_t k = 0; k < in.sets.size(); ++k) {
        // Threads start at different sets so that different sets also overlap.
        const std::size_t s = (k + static_cast<std::size_t>(t)) % in.sets.size();
        const auto& p = in.sets[s];
        const Triangulation got = sweepcircle::triangulate(p.data(), p.size());
        if (!same(got, expected[s])) ++mismatches;
        // verify() of a result shared by all threads, and of this thread's own.
        if (!sweepcircle::verify(p.data(), p.size(), expected[s]).ok()) ++rejected;
        if (!sweepcircle::verify(p.data(), p.size(), got).ok()) ++rejected;
        ++checked;
      }
  });
  EXPECT_EQ(mismatches.load(), 0);
  EXPECT_EQ(rejected.load(), 0);
  EXPECT_EQ(checked.load(), thread_count * rounds * static_cast<int>(in.sets.size()));
}

TEST(Threads, ExactKernelTriangulation) {
  // ExactKernel<> allocates big numbers for every predicate (GMP or Boost cpp_rational).
  const std::vector<Point2> p = ps::generate(ps::Family::cocircular, 120, 5);
  const Triangulation expected = sweepcircle::triangulate<sweepcircle::ExactKernel<>>(p.data(), p.size());
  ASSERT_GT(expected.triangles.size(), 0u);
  ASSERT_TRUE(same(expected, sweepcircle::triangulate(p.data(), p.size())));
  std::atomic<int> mismatches{0};
  run_concurrently([&](int) {
    if (!same(sweepcircle::triangulate<sweepcircle::ExactKernel<>>(p.data(), p.size()), expected))
      ++mismatches;
  });
  EXPECT_EQ(mismatches.load(), 0);
}

/// Predicate inputs: exact degeneracies, near-degeneracies and extreme exponents, which reach
/// every stage up to the big-number one.
struct PredicateCase {
  Point3 a, b, c, d, e;
};

std::vector<PredicateCase> predicate_cases() {
  std::vector<PredicateCase> cases;
  const double scales[] = {1.0, 0x1p-1070, 0x1p-540, 0x1p500, 0x1p1020, 1e300};
  const double offsets[] = {0.0, 0x1p52, 0.1, 1e-300};
  for (double s : scales)
    for (double o : offsets) {
      // Points on the circle/sphere of radius 5 (3-4-5), one moved by an ulp-scale offset.
      cases.push_back({{o + 5 * s, o, o}, {o + 3 * s, o + 4 * s, o}, {o - 5 * s, o, o},
                       {o, o - 5 * s, o + 0.0}, {o, o, o + 5 * s}});
      cases.push_back({{o + 1 * s, o + 2 * s, o + 3 * s}, {o + 2 * s, o + 4 * s, o + 6 * s},
                       {o + 3 * s, o + 6 * s, o + 9 * s}, {o + 0.5 * s, o + s, o + 1.5 * s},
                       {o + 7 * s, o - s, o}});
    }
  cases.push_back({{1e300, 0, 0}, {0, 1e300, 0}, {-1e300, 0, 0}, {1, -1e300, 0}, {0, 0, 1e300}});
  return cases;
}

struct Signs {
  Sign o2, ic, o3, is, cd;
  bool operator==(const Signs& s) const {
    return o2 == s.o2 && ic == s.ic && o3 == s.o3 && is == s.is && cd == s.cd;
  }
};

template <class Kernel>
Signs signs_of(const PredicateCase& c) {
  const Point2 a{c.a.x, c.a.y}, b{c.b.x, c.b.y}, cc{c.c.x, c.c.y}, d{c.d.x, c.d.y};
  return {Kernel::orient2d(a, b, cc), Kernel::incircle(a, b, cc, d),
          Kernel::orient3d(c.a, c.b, c.c, c.d), Kernel::insphere(c.a, c.b, c.c, c.d, c.e),
          Kernel::compare_distance(a, b, cc)};
}

TEST(Threads, PredicatesAdaptiveAndExact) {
  const std::vector<PredicateCase> cases = predicate_cases();
  std::vector<Signs> expected;
  for (const auto& c : cases) {
    expected.push_back(signs_of<sweepcircle::ExactKernel<>>(c));
    ASSERT_TRUE(signs_of<sweepcircle::AdaptiveKernel>(c) == expected.back());
  }
  std::atomic<int> mismatches{0};
  run_concurrently([&](int t) {
    for (int r = 0; r < 20; ++r)
      for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::size_t k = (i + static_cast<std::size_t>(t) * 7) % cases.size();
        if (!(signs_of<sweepcircle::AdaptiveKernel>(cases[k]) == expected[k])) ++mismatches;
        if (r == 0 && !(signs_of<sweepcircle::ExactKernel<>>(cases[k]) == expected[k])) ++mismatches;
      }
  });
  EXPECT_EQ(mismatches.load(), 0);
}

TEST(Threads, CApiSharedInput) {
  const Inputs& in = inputs();
  std::vector<std::vector<double>> xy;
  std::vector<Triangulation> expected;
  for (const auto& p : in.sets) {
    std::vector<double> flat;
    for (const Point2& q : p) flat.insert(flat.end(), {q.x, q.y});
    xy.push_back(std::move(flat));
    expected.push_back(sweepcircle::triangulate(p.data(), p.size()));
  }
  std::atomic<int> failures{0}, mismatches{0};
  run_concurrently([&](int t) {
    for (std::size_t k = 0; k < xy.size(); ++k) {
      const std::size_t s = (k + static_cast<std::size_t>(t)) % xy.size();
      const std::size_t n = xy[s].size() / 2;
      sweepcircle_triangulation out{};  // empty (the C API frees a struct holding a result)
      sweepcircle_error err;
      if (sweepcircle_triangulate(xy[s].data(), n, nullptr, &out, &err) != SWEEPCIRCLE_OK) {
        ++failures;
        continue;
      }
      const Triangulation& e = expected[s];
      const bool equal =
          out.num_triangles * 3 == e.triangles.size() && out.num_hull == e.hull.size() &&
          std::equal(e.triangles.begin(), e.triangles.end(), out.triangles) &&
          std::equal(e.halfedges.begin(), e.halfedges.end(), out.halfedges) &&
          std::equal(e.hull.begin(), e.hull.end(), out.hull) &&
          std::equal(e.vertex_of.begin(), e.vertex_of.end(), out.vertex_of);
      if (!equal) ++mismatches;
      if (sweepcircle_verify_triangulation(xy[s].data(), n, &out, &err) != SWEEPCIRCLE_OK) ++failures;
      if (sweepcircle_verify(xy[s].data(), n, out.triangles, out.num_triangles, nullptr, &err) !=
          SWEEPCIRCLE_OK)
        ++failures;
      sweepcircle_triangulation_free(&out);
    }
  });
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(mismatches.load(), 0);
}

}  // namespace
