#include "hardware/realman/urdf_joint_limits.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/error.hpp"

namespace gv2r::hw::realman {
namespace {

TEST(UrdfJointLimits, ReadsTheRm75TableFromTheProjectUrdf) {
  const JointLimits limits = read_joint_limits(default_rm75_urdf_path(), rm75_arm_joint_names());
  ASSERT_EQ(limits.dof(), 7);
  // The RM75 manual: ±3.106, ±2.2689, ±3.106, ±2.356, ±3.106, ±2.234, ±6.28; 3.14 rad/s.
  const double upper[7] = {3.106, 2.2689, 3.106, 2.356, 3.106, 2.234, 6.28};
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(limits.upper_rad[i], upper[i]) << limits.names[i];
    EXPECT_DOUBLE_EQ(limits.lower_rad[i], -upper[i]) << limits.names[i];
    EXPECT_DOUBLE_EQ(limits.velocity_rad_s[i], 3.14) << limits.names[i];
  }
}

TEST(UrdfJointLimits, MissingJointOrFileIsAnInputErrorNamingIt) {
  try {
    read_joint_limits(default_rm75_urdf_path(), {"joint_1", "joint_9"});
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("joint_9"), std::string::npos) << e.what();
  }
  try {
    read_joint_limits("/nonexistent/arm.urdf", rm75_arm_joint_names());
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/arm.urdf"), std::string::npos);
  }
  // A fixed joint has no usable limits.
  EXPECT_THROW(read_joint_limits(default_rm75_urdf_path(), {"tcp_joint"}), core::InputError);
}

}  // namespace
}  // namespace gv2r::hw::realman
