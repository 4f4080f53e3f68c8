#include "hardware/fake/kinematic_fake_gripper.hpp"

#include <gtest/gtest.h>

namespace gv2r::hw::fake {
namespace {

TEST(KinematicFakeGripper, ClosesOnTheObjectOrFully) {
  KinematicFakeGripper gripper(0.08);
  EXPECT_DOUBLE_EQ(gripper.width_m(), 0.08);
  gripper.close(10.0);
  EXPECT_DOUBLE_EQ(gripper.width_m(), 0.0);
  EXPECT_FALSE(gripper.holding_object());
  gripper.open();
  gripper.set_object_width(0.05);
  gripper.close(12.0);
  EXPECT_DOUBLE_EQ(gripper.width_m(), 0.05);
  EXPECT_TRUE(gripper.holding_object());
  EXPECT_DOUBLE_EQ(gripper.last_force_n(), 12.0);
  EXPECT_EQ(gripper.close_count(), 2);
  gripper.open();
  EXPECT_FALSE(gripper.holding_object());
}

}  // namespace
}  // namespace gv2r::hw::fake
