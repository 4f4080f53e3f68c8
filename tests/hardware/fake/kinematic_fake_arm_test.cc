#include "hardware/fake/kinematic_fake_arm.hpp"

#include <gtest/gtest.h>

namespace gv2r::hw::fake {
namespace {

TEST(KinematicFakeArm, JumpsToTargetsAndRecordsCommands) {
  KinematicFakeArm arm(Eigen::VectorXd::Zero(7), 0.02);
  EXPECT_EQ(arm.dof(), 7);
  EXPECT_DOUBLE_EQ(arm.stream_period_s(), 0.02);
  const Eigen::VectorXd a = Eigen::VectorXd::Constant(7, 0.1);
  const Eigen::VectorXd b = Eigen::VectorXd::Constant(7, 0.2);
  arm.move_to_joints(a, 0.3);
  EXPECT_EQ(arm.joint_state().position_rad, a);
  arm.stream_joint_target(b);
  EXPECT_EQ(arm.position_rad(), b);
  arm.stop();
  const auto commands = arm.commands();
  ASSERT_EQ(commands.size(), 3u);
  EXPECT_EQ(commands[0].kind, "move");
  EXPECT_DOUBLE_EQ(commands[0].speed_fraction, 0.3);
  EXPECT_EQ(commands[1].kind, "stream");
  EXPECT_EQ(commands[2].kind, "stop");
  EXPECT_THROW(arm.move_to_joints(Eigen::VectorXd::Zero(6), 0.5), std::runtime_error);
}

}  // namespace
}  // namespace gv2r::hw::fake
