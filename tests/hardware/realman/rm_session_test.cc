#include "hardware/realman/rm_session.hpp"

#include <gtest/gtest.h>

#include "hardware/realman/loopback_listener.hpp"
#include "hardware/realman/realman_error.hpp"
#include "tests/hardware/realman_test_support.hpp"

namespace gv2r::hw::realman {
namespace {

using testing::EmulatedRobot;
using testing::fast_session;
using testing::LogCapture;

std::vector<ExpectedReply> movej_replies() {
  return {{"acknowledgement", [](const Json& m) { return is_ack_for(m, "movej"); }, 0.3},
          {"trajectory state", [](const Json& m) { return is_trajectory_state_for(m, 0); }, 0.3}};
}

TEST(RmSession, ConnectFailureNamesTheAddressAndSendsNothing) {
  int port = 0;
  {
    LoopbackListener listener("127.0.0.1", 0);
    port = listener.port();
  }
  try {
    RmSession session(fast_session(port, true));
    FAIL();
  } catch (const RealmanError& e) {
    EXPECT_NE(std::string(e.what()).find("connect 127.0.0.1:" + std::to_string(port)),
              std::string::npos)
        << e.what();
  }
}

TEST(RmSession, DryRunLogsMotionCommandsAndSendsOnlyQueries) {
  EmulatedRobot robot;
  LogCapture log;
  RmSession session(fast_session(robot.emulator.port(), false, &log));
  const auto command = movej_command(Eigen::VectorXd::Constant(7, 0.1), 20, 0, 0);
  EXPECT_FALSE(session.motion(command, movej_replies()).has_value());
  EXPECT_TRUE(log.contains("[dry-run] not sent: " + command.dump())) << "dry run must log";
  // A query still goes out; once it is answered, everything sent before it has arrived.
  session.query(get_current_arm_state_command(), is_current_arm_state);
  EXPECT_EQ(robot.names(), std::vector<std::string>{"get_current_arm_state"});
  EXPECT_TRUE(robot.arm.commands().empty());
}

TEST(RmSession, UnsolicitedMessagesAreToleratedAndLogged) {
  EmulatedRobot robot;
  robot.emulator.set_delivery({EmulatorDelivery::coalesced, 7, true});
  LogCapture log;
  RmSession session(fast_session(robot.emulator.port(), true, &log));
  const Json reply = session.query(get_current_arm_state_command(), is_current_arm_state);
  EXPECT_TRUE(is_current_arm_state(reply));
  const auto replies =
      session.motion(movej_command(Eigen::VectorXd::Constant(7, 0.05), 10, 0, 0), movej_replies());
  ASSERT_TRUE(replies.has_value());
  EXPECT_TRUE(is_ack_for((*replies)[0], "movej"));
  // Unsolicited: device-3 states before each reply and a stale device-0 state before the ack.
  EXPECT_GE(session.unsolicited_count(), 3u);
  EXPECT_TRUE(log.contains("unsolicited"));
}

TEST(RmSession, ReplyTimeoutStopsTheArmLatchesAndRefusesLaterMotion) {
  EmulatedRobot robot;
  robot.emulator.set_fault({EmulatorFault::stop_answering, 0});
  RmSession session(fast_session(robot.emulator.port(), true));
  try {
    session.motion(movej_command(Eigen::VectorXd::Constant(7, 0.05), 10, 0, 0), movej_replies());
    FAIL() << "expected RealmanFault";
  } catch (const RealmanFault& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("movej: no acknowledgement within", 0), 0u) << message;
    EXPECT_NE(message.find("set_arm_stop sent"), std::string::npos) << message;
  }
  ASSERT_TRUE(robot.emulator.wait_for_command("set_arm_stop", 1.0));
  EXPECT_TRUE(session.faulted());
  EXPECT_THROW(session.motion(movej_command(Eigen::VectorXd::Zero(7), 10, 0, 0), movej_replies()),
               RealmanFault);
  EXPECT_EQ(robot.motion_names(), std::vector<std::string>{"movej"});
}

TEST(RmSession, StopIsAcknowledgedWithoutLatchingAFault) {
  EmulatedRobot robot;
  RmSession session(fast_session(robot.emulator.port(), true));
  const StopReport stop = session.stop();
  EXPECT_TRUE(stop.acknowledged);
  EXPECT_EQ(stop.description, "arm stopped (set_arm_stop acknowledged)");
  EXPECT_FALSE(session.faulted());
  EXPECT_EQ(robot.arm.commands().back().kind, "stop");
}

TEST(RmSession, LostConnectionStopsTheArmOnAFreshConnection) {
  EmulatedRobot robot;
  robot.emulator.set_fault({EmulatorFault::close_connection, 0});
  RmSession session(fast_session(robot.emulator.port(), true));
  try {
    session.motion(movej_command(Eigen::VectorXd::Constant(7, 0.05), 10, 0, 0), movej_replies());
    FAIL();
  } catch (const RealmanFault& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("connection lost"), std::string::npos) << message;
    EXPECT_NE(message.find("acknowledged) on a new connection"), std::string::npos) << message;
  }
  const auto received = robot.emulator.received();
  ASSERT_EQ(received.size(), 2u);
  EXPECT_EQ(received[1].name, "set_arm_stop");
  EXPECT_EQ(received[1].connection, 2);
}

TEST(RmSession, ControllerInErrorIsAFaultOnTheFirstQuery) {
  EmulatedRobot robot;
  robot.emulator.set_fault({EmulatorFault::arm_error, 0, 0x2002});
  {
    RmSession first(fast_session(robot.emulator.port(), true));
    EXPECT_THROW(first.motion(movej_canfd_command(Eigen::VectorXd::Zero(7), false),
                              {{"joint_state", is_joint_state, 0.3}}),
                 RealmanFault);
  }
  // A new client finds the latched controller error at once and sends no motion.
  RmSession second(fast_session(robot.emulator.port(), true));
  try {
    second.query(get_current_arm_state_command(), is_current_arm_state);
    FAIL();
  } catch (const RealmanFault& e) {
    EXPECT_NE(
        std::string(e.what()).find("get_current_arm_state: the controller reports arm_err=8194"),
        std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(second.faulted());
  EXPECT_EQ(robot.motion_names().size(), 1u);
}

}  // namespace
}  // namespace gv2r::hw::realman
