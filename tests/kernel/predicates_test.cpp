// SPDX-License-Identifier: MIT
// Smoke tests of the kernel skeleton: sign conventions pinned once, exactness on a few inputs.
#include <gtest/gtest.h>

#include <sweepcircle/kernel.h>

namespace sc = sweepcircle;

TEST(SignConventions, Orient2dCounterClockwiseIsPositive) {
  EXPECT_EQ(sc::orient2d({0, 0}, {1, 0}, {0, 1}), sc::Sign::positive);
  EXPECT_EQ(sc::orient2d({0, 0}, {0, 1}, {1, 0}), sc::Sign::negative);
  EXPECT_EQ(sc::orient2d({0, 0}, {1, 1}, {2, 2}), sc::Sign::zero);
}

TEST(SignConventions, IncircleInsideIsPositive) {
  EXPECT_EQ(sc::incircle({-1, 0}, {1, 0}, {0, 1}, {0, 0}), sc::Sign::positive);
  EXPECT_EQ(sc::incircle({-1, 0}, {1, 0}, {0, 1}, {0, 5}), sc::Sign::negative);
  EXPECT_EQ(sc::incircle({-1, 0}, {1, 0}, {0, 1}, {0, -1}), sc::Sign::zero);
}

TEST(Exactness, ClassroomOrient2dMatchesExact) {
  // Kettner et al. 2008: points near (0.5, 0.5) against (12, 12), (24, 24).
  const sc::Point2 q{12, 12}, r{24, 24};
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const sc::Point2 p{0.5 + i * 0x1p-53, 0.5 + j * 0x1p-53};
      ASSERT_EQ(sc::orient2d(p, q, r), sc::ExactKernel<>::orient2d(p, q, r)) << i << " " << j;
    }
}
