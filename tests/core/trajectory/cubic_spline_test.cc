#include "core/trajectory/cubic_spline.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace gv2r::core {
namespace {

Eigen::VectorXd scalar(double v) { return Eigen::VectorXd::Constant(1, v); }

TEST(CubicSpline, PassesThroughTheKnots) {
  const std::vector<double> times = {0.0, 0.4, 1.0, 1.3, 2.0};
  std::vector<Eigen::VectorXd> values;
  for (double v : {0.0, 1.0, -0.5, 0.2, 3.0}) values.push_back(Eigen::Vector2d(v, 2 * v));
  for (auto boundary : {CubicSpline::Boundary::kNatural, CubicSpline::Boundary::kAtRest}) {
    const CubicSpline spline(times, values, boundary);
    for (size_t i = 0; i < times.size(); ++i)
      EXPECT_LT((spline.value(times[i]) - values[i]).norm(), 1e-12);
  }
}

TEST(CubicSpline, AtRestReproducesTheSmoothStepExactly) {
  // f(t) = 3t^2 - 2t^3 has f'(0) = f'(1) = 0: the at-rest spline through its samples is f.
  std::vector<double> times;
  std::vector<Eigen::VectorXd> values;
  for (double t : {0.0, 0.15, 0.5, 0.6, 1.0}) {
    times.push_back(t);
    values.push_back(scalar(3 * t * t - 2 * t * t * t));
  }
  const CubicSpline spline(times, values, CubicSpline::Boundary::kAtRest);
  for (double t = 0.0; t <= 1.0; t += 0.01) {
    EXPECT_NEAR(spline.value(t)[0], 3 * t * t - 2 * t * t * t, 1e-12);
    EXPECT_NEAR(spline.derivative(t)[0], 6 * t - 6 * t * t, 1e-10);
  }
}

TEST(CubicSpline, NaturalSplineOfALineIsTheLine) {
  const CubicSpline spline({0.0, 1.0, 3.0}, {scalar(1.0), scalar(3.0), scalar(7.0)},
                           CubicSpline::Boundary::kNatural);
  for (double t = 0.0; t <= 3.0; t += 0.25) {
    EXPECT_NEAR(spline.value(t)[0], 1.0 + 2.0 * t, 1e-12);
    EXPECT_NEAR(spline.derivative(t)[0], 2.0, 1e-12);
  }
  // Outside the range the value is clamped to the ends.
  EXPECT_NEAR(spline.value(-1.0)[0], 1.0, 1e-12);
  EXPECT_NEAR(spline.value(5.0)[0], 7.0, 1e-12);
}

TEST(CubicSpline, RejectsBadKnots) {
  EXPECT_THROW(CubicSpline({0.0}, {scalar(1.0)}), InputError);
  EXPECT_THROW(CubicSpline({0.0, 0.0}, {scalar(1.0), scalar(2.0)}), InputError);
  EXPECT_THROW(CubicSpline({0.0, 1.0}, {scalar(1.0), Eigen::Vector2d(1, 2)}), InputError);
  EXPECT_THROW(CubicSpline({0.0, 1.0, 2.0}, {scalar(1.0), scalar(2.0)}), InputError);
}

}  // namespace
}  // namespace gv2r::core
