#include "planner/motion/fitts_law.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace intent::planner {
namespace {

// REFERENCE §3's worked example: D = 40 cm, W = 2 cm gives ID = log2(21) = 4.39 bits, and
// with a = 0.05 s, b = 0.12 s/bit about 0.58 s.
TEST(FittsLaw, WorkedExample) {
  EXPECT_NEAR(fittsIndexOfDifficulty(0.40, 0.02), 4.392, 1e-3);
  EXPECT_NEAR(fittsMovementTime(0.40, 0.02, 0.05, 0.12), 0.577, 1e-3);
}

TEST(FittsLaw, EachDoublingOfDistanceOverWidthAddsAboutOneBit) {
  const double id1 = fittsIndexOfDifficulty(0.32, 0.01);
  const double id2 = fittsIndexOfDifficulty(0.64, 0.01);
  EXPECT_NEAR(id2 - id1, 1.0, 0.03);
  EXPECT_EQ(fittsIndexOfDifficulty(0, 0.01), 0);
  EXPECT_THROW(fittsIndexOfDifficulty(0.1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace intent::planner
