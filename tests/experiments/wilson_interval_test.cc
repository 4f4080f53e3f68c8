#include "experiments/wilson_interval.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gv2r::exp {
namespace {

TEST(WilsonInterval, MatchesHandComputedValues) {
  // 1 of 2: p = 0.5, z^2 = 3.8415, 1 + z^2/n = 2.9207, centre = (0.5 + 0.9604) / 2.9207 = 0.5,
  // half = 1.96 / 2.9207 * sqrt(0.125 + 0.2401) = 0.4055 -> [0.0945, 0.9055].
  auto interval = wilson_interval(1, 2);
  EXPECT_NEAR(interval.low, 0.0945, 1e-4);
  EXPECT_NEAR(interval.high, 0.9055, 1e-4);
  // 2 of 2: centre = 1.9604 / 2.9207 = 0.6712, half = 0.6711 * sqrt(0.2401) = 0.3288.
  interval = wilson_interval(2, 2);
  EXPECT_NEAR(interval.low, 0.3424, 1e-4);
  EXPECT_DOUBLE_EQ(interval.high, 1.0);
  // 0 of 2 mirrors 2 of 2.
  interval = wilson_interval(0, 2);
  EXPECT_DOUBLE_EQ(interval.low, 0.0);
  EXPECT_NEAR(interval.high, 1.0 - 0.3424, 1e-4);
  // 18 of 20 (the paper's 90 %): the textbook Wilson interval [0.699, 0.972].
  interval = wilson_interval(18, 20);
  EXPECT_NEAR(interval.low, 0.699, 1e-3);
  EXPECT_NEAR(interval.high, 0.972, 1e-3);
}

TEST(WilsonInterval, NoTrialsHasNoInterval) {
  const auto interval = wilson_interval(0, 0);
  EXPECT_TRUE(std::isnan(interval.low));
  EXPECT_TRUE(std::isnan(interval.high));
}

TEST(WilsonInterval, ContainsTheRateAndNarrowsWithMoreTrials) {
  const auto small = wilson_interval(3, 4);
  const auto large = wilson_interval(75, 100);
  EXPECT_LT(small.low, 0.75);
  EXPECT_GT(small.high, 0.75);
  EXPECT_LT(large.high - large.low, small.high - small.low);
}

}  // namespace
}  // namespace gv2r::exp
