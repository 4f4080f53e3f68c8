#include "core/trajectory/time_parameterisation.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace gv2r::core {
namespace {

TEST(TimeParameterisation, StretchesOnlySegmentsThatWouldBeTooFast) {
  const Eigen::VectorXd limits = Eigen::Vector2d(3.14, 1.0);
  const std::vector<Eigen::VectorXd> waypoints = {
      Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.01, 0.0), Eigen::Vector2d(1.01, 0.0),
      Eigen::Vector2d(1.01, -0.25)};
  const auto times = time_parameterise(waypoints, limits, 0.1, 0.5);
  ASSERT_EQ(times.size(), 4u);
  EXPECT_DOUBLE_EQ(times[0], 0.0);
  EXPECT_NEAR(times[1], 0.1, 1e-15);                    // 0.01 rad: the nominal period
  EXPECT_NEAR(times[2] - times[1], 1.0 / 1.57, 1e-12);  // 1 rad at 0.5 * 3.14 rad/s
  EXPECT_NEAR(times[3] - times[2], 0.25 / 0.5, 1e-12);  // joint 2 at 0.5 * 1 rad/s
  EXPECT_TRUE(time_parameterise({}, limits, 0.1, 0.5).empty());
}

TEST(TimeParameterisation, RejectsInvalidParameters) {
  const Eigen::VectorXd limits = Eigen::Vector2d(1.0, 1.0);
  const std::vector<Eigen::VectorXd> waypoints = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)};
  EXPECT_THROW(time_parameterise(waypoints, limits, 0.0, 0.5), InputError);
  EXPECT_THROW(time_parameterise(waypoints, limits, 0.1, 1.5), InputError);
  EXPECT_THROW(time_parameterise(waypoints, limits, 0.1, 0.0), InputError);
  EXPECT_THROW(time_parameterise(waypoints, Eigen::Vector2d(1.0, 0.0), 0.1, 0.5), InputError);
  EXPECT_THROW(
      time_parameterise({Eigen::Vector2d(0, 0), Eigen::Vector3d(0, 0, 0)}, limits, 0.1, 0.5),
      InputError);
}

}  // namespace
}  // namespace gv2r::core
