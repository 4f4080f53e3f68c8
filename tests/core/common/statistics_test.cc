#include "core/common/statistics.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace gv2r::core {
namespace {

TEST(Median, OddCountIsTheMiddleValueUnderEitherRule) {
  const std::vector<double> values = {5.0, -1.0, 3.0, 9.0, 0.5};
  EXPECT_EQ(median(values, EvenMedian::upper), 3.0);
  EXPECT_EQ(median(values, EvenMedian::mean), 3.0);
}

TEST(Median, EvenCountFollowsTheNamedRule) {
  const std::vector<double> values = {4.0, 1.0, 10.0, 2.0};  // sorted: 1 2 4 10
  EXPECT_EQ(median(values, EvenMedian::upper), 4.0);
  EXPECT_EQ(median(values, EvenMedian::mean), 3.0);
}

TEST(Median, LeavesTheCallersOrderAlone) {
  const std::vector<int> values = {3, 1, 2};
  EXPECT_EQ(median(values, EvenMedian::upper), 2.0);
  EXPECT_EQ(values, (std::vector<int>{3, 1, 2}));
}

TEST(Median, FloatValuesAreExactUnderUpperAndAveragedInDouble) {
  const std::vector<float> values = {0.1f, 0.7f, 0.3f, 0.9f};
  EXPECT_EQ(static_cast<float>(median(values, EvenMedian::upper)), 0.7f);
  EXPECT_EQ(median(values, EvenMedian::mean), 0.5 * (double(0.3f) + double(0.7f)));
}

TEST(Median, RepeatedValuesAndASingleValue) {
  EXPECT_EQ(median(std::vector<double>{2.0, 2.0, 2.0, 7.0}, EvenMedian::mean), 2.0);
  EXPECT_EQ(median(std::vector<double>{-4.5}, EvenMedian::mean), -4.5);
}

TEST(Median, RefusesNoValues) {
  EXPECT_THROW(median(std::vector<double>{}, EvenMedian::upper), std::invalid_argument);
}

}  // namespace
}  // namespace gv2r::core
