#include "sim/twin/twin_options.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace gv2r::sim {
namespace {

TEST(TwinOptions, ReadsTheDefaultConfig) {
  core::Config config;
  const TwinOptions o = TwinOptions::from_config(config, "lifting", LayoutLevel::kMild, 9);
  EXPECT_EQ(o.image_width, 640);
  EXPECT_EQ(o.image_height, 480);
  EXPECT_NEAR(o.camera.fovy_deg, 42.91, 0.01);
  EXPECT_EQ(o.arm.kp_nm_per_rad.size(), 7u);
  EXPECT_EQ(o.task_params.seed, 9u);
  EXPECT_EQ(o.task_params.level, LayoutLevel::kMild);
  EXPECT_NEAR(o.task_params.layout.moderate.position_m, 0.05, 1e-12);
  EXPECT_TRUE(o.depth_noise.noise);
  EXPECT_TRUE(o.calibration.enabled);
  EXPECT_EQ(o.task_params.success.pouring_spheres, 12);
}

TEST(TwinOptions, ATaskWithItsOwnCameraMountUsesItTheOthersTheDefault) {
  core::Config config;
  const TwinOptions lifting = TwinOptions::from_config(config, "lifting", LayoutLevel::kFixed, 1);
  const TwinOptions pouring = TwinOptions::from_config(config, "pouring", LayoutLevel::kFixed, 1);
  EXPECT_TRUE(lifting.camera.position_m.isApprox(Eigen::Vector3d(0.78, -0.34, 0.48)));
  EXPECT_TRUE(pouring.camera.position_m.isApprox(Eigen::Vector3d(-0.004, -0.568, 0.34)));
  EXPECT_TRUE(pouring.camera.target_m.isApprox(Eigen::Vector3d(0.51, -0.01, 0.10)));
  // The default mount's keys do not move pouring's camera; its own do.
  config.set("sim.camera_position_m=[0.7, -0.3, 0.5]");
  config.set("sim.camera_mounts.pouring.target_m=[0.3, 0.1, 0.0]");
  EXPECT_TRUE(TwinOptions::from_config(config, "pouring", LayoutLevel::kFixed, 1)
                  .camera.target_m.isApprox(Eigen::Vector3d(0.3, 0.1, 0.0)));
  EXPECT_TRUE(TwinOptions::from_config(config, "sweeping", LayoutLevel::kFixed, 1)
                  .camera.position_m.isApprox(Eigen::Vector3d(0.7, -0.3, 0.5)));
}

TEST(TwinOptions, RejectsBadValuesNamingTheKey) {
  // A value of the wrong kind or length is refused by the config itself, one out of range by
  // TwinOptions::from_config.
  auto error = [](const std::string& assignment) {
    try {
      core::Config config;
      config.set(assignment);
      TwinOptions::from_config(config, "lifting", LayoutLevel::kFixed, 0);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("sim.arm.kp_nm_per_rad=[1, 2]")
                .find("sim.arm.kp_nm_per_rad: expected a list of 7 numbers"),
            std::string::npos);
  EXPECT_NE(error("sim.timestep_s=0").find("sim.timestep_s"), std::string::npos);
  EXPECT_NE(error("sim.image_width=4").find("sim.image_width"), std::string::npos);
  EXPECT_NE(error("sensor.hole_probability=2").find("sensor.hole_probability"), std::string::npos);
  EXPECT_NE(error("sim.camera_target_m=[0.78, -0.34, 0.0]").find("sim.camera_target_m"),
            std::string::npos);
}

}  // namespace
}  // namespace gv2r::sim
