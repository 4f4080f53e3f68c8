#include "sim/sensor/calibration_residual.hpp"

#include <gtest/gtest.h>

namespace gv2r::sim {
namespace {

TEST(CalibrationResidual, HasTheConfiguredSizeAndASeededDirection) {
  core::Pose T_true =
      core::make_pose({0.8, -0.3, 0.5}, Eigen::Vector3d(0.3, 0.5, 0.8).normalized(), 2.0);
  CalibrationResidualOptions options;
  options.translation_m = 0.003;
  options.rotation_rad = 0.005;
  const core::Pose a = reported_T_base_camera(T_true, options, 1);
  const core::Pose b = reported_T_base_camera(T_true, options, 1);
  const core::Pose c = reported_T_base_camera(T_true, options, 2);
  // Delta = T_true^-1 * T_reported, in the camera frame.
  const core::Pose delta = T_true.inverse() * a;
  EXPECT_NEAR(delta.translation().norm(), 0.003, 1e-12);
  EXPECT_NEAR(core::rotation_angle(delta.linear()), 0.005, 1e-12);
  EXPECT_TRUE(a.isApprox(b, 0.0));
  EXPECT_FALSE(a.isApprox(c, 1e-9));
  options.enabled = false;
  EXPECT_TRUE(reported_T_base_camera(T_true, options, 1).isApprox(T_true, 0.0));
}

}  // namespace
}  // namespace gv2r::sim
