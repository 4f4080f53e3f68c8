#include "hardware/realman/realman_gripper.hpp"

#include <gtest/gtest.h>

#include "hardware/realman/realman_error.hpp"
#include "tests/hardware/realman_test_support.hpp"

namespace gv2r::hw::realman {
namespace {

using testing::EmulatedRobot;
using testing::fast_session;
using testing::LogCapture;

RealManGripperOptions fast_gripper() {
  RealManGripperOptions options;
  options.motion_timeout_s = 0.5;
  return options;
}

TEST(RealManGripper, CloseOnAnObjectSendsPickOnWithTheForceMapping) {
  EmulatedRobot robot;
  robot.gripper.set_object_width(0.03);
  auto session = std::make_shared<RmSession>(fast_session(robot.emulator.port(), true));
  RealManGripper gripper(session, fast_gripper());
  gripper.close(10.0);
  const auto received = robot.emulator.received();
  ASSERT_FALSE(received.empty());
  const auto& pick = received.back();
  EXPECT_EQ(pick.text,
            "{\"command\":\"set_gripper_pick_on\",\"speed\":500,\"force\":510,\"block\":true}");
  EXPECT_NEAR(robot.gripper.last_force_n(), 510 / 1000.0 * 19.6, 1e-9);
  EXPECT_TRUE(gripper.holding_object());
  EXPECT_NEAR(gripper.width_m(), 0.03, 0.08 / 1000.0);
  gripper.open();
  EXPECT_EQ(robot.emulator.received_names().back(), "set_gripper_release");
  EXPECT_FALSE(gripper.holding_object());
  EXPECT_NEAR(gripper.width_m(), 0.08, 1e-9);
}

TEST(RealManGripper, ClosingOnNothingIsNotHolding) {
  EmulatedRobot robot;
  auto session = std::make_shared<RmSession>(fast_session(robot.emulator.port(), true));
  RealManGripper gripper(session, fast_gripper());
  gripper.close(5.0);
  EXPECT_FALSE(gripper.holding_object());
  EXPECT_NEAR(gripper.width_m(), 0.0, 1e-9);
}

TEST(RealManGripper, ForceAndPositionUnitsAreClampedToTheWireRanges) {
  EmulatedRobot robot;
  auto session = std::make_shared<RmSession>(fast_session(robot.emulator.port(), false));
  RealManGripper gripper(session, fast_gripper());
  EXPECT_EQ(gripper.force_units(0.0), 50);
  EXPECT_EQ(gripper.force_units(19.6), 1000);
  EXPECT_EQ(gripper.force_units(100.0), 1000);
  EXPECT_EQ(gripper.force_units(9.8), 500);
  EXPECT_EQ(gripper.position_units(0.0), 1);
  EXPECT_EQ(gripper.position_units(0.04), 500);
  EXPECT_EQ(gripper.position_units(1.0), 1000);
}

TEST(RealManGripper, SetOpeningSendsSetGripperPosition) {
  EmulatedRobot robot;
  robot.gripper.close(5.0);
  auto session = std::make_shared<RmSession>(fast_session(robot.emulator.port(), true));
  RealManGripper gripper(session, fast_gripper());
  gripper.set_opening(0.08);
  EXPECT_EQ(robot.emulator.received().back().text,
            "{\"command\":\"set_gripper_position\",\"position\":1000,\"block\":true}");
  EXPECT_NEAR(gripper.width_m(), 0.08, 1e-9);
}

TEST(RealManGripper, DryRunSendsNoGripperMotion) {
  EmulatedRobot robot;
  LogCapture log;
  auto session = std::make_shared<RmSession>(fast_session(robot.emulator.port(), false, &log));
  RealManGripper gripper(session, fast_gripper());
  gripper.close(10.0);
  gripper.open();
  gripper.set_opening(0.02);
  EXPECT_NEAR(gripper.width_m(), 0.08, 1e-9);  // a query, answered
  EXPECT_TRUE(robot.motion_names().empty());
  EXPECT_EQ(robot.gripper.close_count(), 0);
  EXPECT_TRUE(log.contains("[dry-run] not sent: {\"command\":\"set_gripper_pick_on\""));
  EXPECT_TRUE(log.contains("[dry-run] not sent: {\"command\":\"set_gripper_release\""));
  EXPECT_TRUE(log.contains("[dry-run] not sent: {\"command\":\"set_gripper_position\""));
}

TEST(RealManGripper, NoReplyStopsTheArmAndNamesTheCommand) {
  EmulatedRobot robot;
  robot.emulator.set_fault({EmulatorFault::stop_answering, 0});
  auto session = std::make_shared<RmSession>(fast_session(robot.emulator.port(), true));
  RealManGripper gripper(session, fast_gripper());
  try {
    gripper.close(10.0);
    FAIL();
  } catch (const RealmanFault& e) {
    EXPECT_EQ(std::string(e.what()).rfind("set_gripper_pick_on: no acknowledgement", 0), 0u)
        << e.what();
  }
  ASSERT_TRUE(robot.emulator.wait_for_command("set_arm_stop", 1.0));
  EXPECT_THROW(gripper.open(), RealmanFault);
  EXPECT_EQ(robot.motion_names().size(), 1u);
}

TEST(RealManGripper, AnArmFaultAlsoBlocksTheGripper) {
  EmulatedRobot robot;
  robot.emulator.set_fault({EmulatorFault::malformed_json, 0});
  auto session = std::make_shared<RmSession>(fast_session(robot.emulator.port(), true));
  RealManArm arm(session, SafetyGuard(testing::test_limits()), testing::fast_arm_options());
  RealManGripper gripper(session, fast_gripper());
  Eigen::VectorXd q = testing::home();
  q[0] = 0.1;
  EXPECT_THROW(arm.move_to_joints(q, 0.5), RealmanFault);
  try {
    gripper.open();
    FAIL();
  } catch (const RealmanFault& e) {
    EXPECT_NE(
        std::string(e.what()).find("set_gripper_release: refused, the RealMan client is faulted"),
        std::string::npos)
        << e.what();
  }
  EXPECT_EQ(robot.motion_names(), std::vector<std::string>{"movej"});
}

}  // namespace
}  // namespace gv2r::hw::realman
