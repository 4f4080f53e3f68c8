#include "hardware/realman/realman_settings.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/kinematics/gripper_model.hpp"

namespace gv2r::hw::realman {
namespace {

// The config refuses a value of the wrong kind or length itself; realman_settings the ranges.
std::string error_of(const std::string& assignment) {
  try {
    core::Config config;
    config.set(assignment);
    realman_settings(config);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RealmanSettings, DefaultsMatchTheControllerAndTheReference) {
  const RealmanSettings s = realman_settings(core::Config());
  EXPECT_EQ(s.session.host, "192.168.1.18");
  EXPECT_EQ(s.session.port, 8080);
  EXPECT_FALSE(s.session.execute);  // only an explicit flag moves the arm
  EXPECT_DOUBLE_EQ(s.arm.stream_period_s, 0.02);
  EXPECT_LE(s.max_step_rad, SafetyGuard::kControllerStepLimitRad);
  EXPECT_TRUE(s.arm.stream_replies);
  EXPECT_EQ(s.urdf_path, default_rm75_urdf_path());
  EXPECT_LT(s.workspace_base.min_m.z(), s.workspace_base.max_m.z());
  const SafetyGuard guard(safety_limits(s, nullptr));
  EXPECT_EQ(guard.dof(), 7);
  EXPECT_FALSE(guard.checks_workspace());
}

// The gripper stroke is not a config key: it is read from the URDF, the single source of the
// gripper's dimensions (2 x 0.04 m finger travel in assets/rm75/rm75.urdf).
TEST(RealmanSettings, GripperStrokeComesFromTheUrdf) {
  const RealmanSettings s = realman_settings(core::Config());
  EXPECT_NEAR(s.gripper.stroke_m, 0.08, 1e-12);
  EXPECT_DOUBLE_EQ(s.gripper.stroke_m,
                   core::GripperModel::from_urdf_file(s.urdf_path).max_opening_m);
  core::Config config;
  EXPECT_THROW(config.set("realman.gripper.stroke_m=0.1"), core::InputError);  // no such key
  EXPECT_NE(error_of("realman.urdf=/no/such.urdf").find("/no/such.urdf"), std::string::npos);
}

TEST(RealmanSettings, OutOfRangeValuesNameTheKey) {
  EXPECT_NE(error_of("realman.max_step_rad=0.2").find("realman.max_step_rad"), std::string::npos);
  EXPECT_NE(error_of("realman.reply_timeout_s=0").find("realman.reply_timeout_s"),
            std::string::npos);
  EXPECT_NE(error_of("realman.stream_period_s=0.001").find("realman.stream_period_s"),
            std::string::npos);
  EXPECT_NE(error_of("realman.workspace_min_m=[0,0]").find("realman.workspace_min_m"),
            std::string::npos);
  EXPECT_NE(error_of("realman.workspace_min_m=[0,0,2]").find("below realman.workspace_max_m"),
            std::string::npos);
  EXPECT_NE(error_of("realman.gripper.speed=0").find("realman.gripper.speed"), std::string::npos);
  EXPECT_NE(error_of("realman.port=70000").find("realman.port"), std::string::npos);
}

}  // namespace
}  // namespace gv2r::hw::realman
