#include "core/geometry/savitzky_golay.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "tests/fixtures/input_error.hpp"

namespace gv2r::core {
namespace {

std::vector<Eigen::VectorXd> sequence(int n, const std::function<double(double)>& f) {
  std::vector<Eigen::VectorXd> out;
  for (int i = 0; i < n; ++i) out.push_back(Eigen::VectorXd::Constant(1, f(i)));
  return out;
}

TEST(SavitzkyGolay, ClassicFivePointQuadraticWeights) {
  // The textbook window-5, order-2 centre weights are (-3, 12, 17, 12, -3) / 35.
  const auto w = savitzky_golay_weights(5, 2, 2);
  const double expected[5] = {-3 / 35.0, 12 / 35.0, 17 / 35.0, 12 / 35.0, -3 / 35.0};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(w[i], expected[i], 1e-12);
}

TEST(SavitzkyGolay, PreservesPolynomialsUpToItsOrderIncludingTheEnds) {
  const auto quadratic = sequence(20, [](double x) { return 0.5 * x * x - 3 * x + 2; });
  const auto smoothed = savitzky_golay(quadratic, 7, 2);
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(smoothed[i](0), quadratic[i](0), 1e-9) << i;
}

TEST(SavitzkyGolay, ReducesNoiseAndHandlesShortSequences) {
  auto noisy = sequence(41, [](double x) { return (static_cast<int>(x) % 2 ? 1.0 : -1.0); });
  const auto smoothed = savitzky_golay(noisy, 9, 2);
  for (int i = 4; i < 37; ++i) EXPECT_LT(std::abs(smoothed[i](0)), 0.35);
  const auto short_seq = sequence(4, [](double x) { return x; });
  const auto s = savitzky_golay(short_seq, 9, 2);  // window shrinks to 3
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(s[i](0), i, 1e-12);
}

// Bad parameters are bad input (exit 2) with a message naming the parameter and its value.
const auto error_of = fixtures::input_error_of;

TEST(SavitzkyGolay, BadWindowOrOrderIsAnInputErrorNamingTheParameter) {
  const auto seq = sequence(10, [](double x) { return x; });
  EXPECT_NE(error_of([&] { savitzky_golay(seq, 4, 2); }).find("window 4 must be odd"),
            std::string::npos);
  EXPECT_NE(error_of([&] { savitzky_golay(seq, -3, 2); }).find("window -3 must be odd"),
            std::string::npos);
  EXPECT_NE(error_of([&] { savitzky_golay(seq, 5, -1); }).find("order -1 must be >= 0"),
            std::string::npos);
  EXPECT_NE(error_of([&] { savitzky_golay_weights(0, 0, 0); }).find("window 0 must be >= 1"),
            std::string::npos);
  EXPECT_NE(error_of([&] { savitzky_golay_weights(5, 5, 2); }).find("order 5 must be in 0..4"),
            std::string::npos);
  EXPECT_NE(error_of([&] { savitzky_golay_weights(5, 2, 5); }).find("position 5 must be in 0..4"),
            std::string::npos);
  EXPECT_NO_THROW(savitzky_golay(seq, 5, 2));
}

}  // namespace
}  // namespace gv2r::core
