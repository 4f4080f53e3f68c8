// The emulator seen from a raw socket: the reference's message shapes, the controller's
// 10-degree streaming limit, fault injection and delivery modes.

#include "hardware/realman/rm_emulator.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "core/common/error.hpp"
#include "hardware/realman/json_framer.hpp"
#include "tests/hardware/raw_client.hpp"
#include "tests/hardware/realman_test_support.hpp"

namespace gv2r::hw::realman {
namespace {

using testing::EmulatedRobot;
using testing::home;
using testing::RawClient;

TEST(RmEmulator, RefusesNonLoopbackBindAddresses) {
  fake::KinematicFakeArm arm(home());
  fake::KinematicFakeGripper gripper;
  RmEmulatorOptions options;
  options.bind_address = "0.0.0.0";
  EXPECT_THROW(RmEmulator(arm, gripper, options), core::InputError);
}

TEST(RmEmulator, AnswersCurrentArmStateWithTheReferenceShape) {
  fake::KinematicFakeArm arm(home());
  fake::KinematicFakeGripper gripper;
  RmEmulatorOptions options;
  options.fk_base_tcp = testing::linear_fake_fk;
  RmEmulator emulator(arm, gripper, options);
  Eigen::VectorXd q = home();
  q[0] = std::numbers::pi / 2;
  arm.move_to_joints(q, 1.0);
  RawClient client(emulator.port());
  client.send(R"({"command":"get_current_arm_state"})");
  const auto reply = client.next();
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ((*reply)["state"], "current_arm_state");
  const Json& state = (*reply)["arm_state"];
  EXPECT_EQ(state["joint"][0], 90000);
  EXPECT_EQ(state["joint"].size(), 7u);
  ASSERT_EQ(state["pose"].size(), 6u);
  EXPECT_EQ(state["pose"][0], std::llround(0.3 * std::numbers::pi / 2 * 1e6));  // 0.001 mm
  EXPECT_EQ(state["pose"][2], 500000);
  EXPECT_EQ(state["arm_err"], 0);
  EXPECT_EQ(state["sys_err"], 0);
}

TEST(RmEmulator, MovejIsAcknowledgedThenCompletedAndMovesTheArm) {
  EmulatedRobot robot;
  RawClient client(robot.emulator.port());
  client.send(
      R"({"command":"movej","joint":[10000,0,0,0,0,0,0],"v":20,"r":0,"trajectory_connect":0})");
  const auto ack = client.next();
  const auto done = client.next();
  ASSERT_TRUE(ack && done);
  EXPECT_EQ(*ack, Json::parse(R"({"command":"movej","receive_state":true})"));
  EXPECT_EQ(
      *done,
      Json::parse(
          R"({"state":"current_trajectory_state","trajectory_state":true,"device":0,"trajectory_connect":0})"));
  EXPECT_NEAR(robot.arm.position_rad()[0], 10.0 * std::numbers::pi / 180.0, 1e-9);
  ASSERT_EQ(robot.arm.commands().size(), 1u);
  EXPECT_DOUBLE_EQ(robot.arm.commands()[0].speed_fraction, 0.2);
}

TEST(RmEmulator, StreamStepAboveTenDegreesIsRefusedWithAnArmError) {
  EmulatedRobot robot;
  RawClient client(robot.emulator.port());
  client.send(R"({"command":"movej_canfd","joint":[9000,0,0,0,0,0,0],"follow":false})");
  auto reply = client.next();
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ((*reply)["state"], "joint_state");
  EXPECT_EQ((*reply)["arm_err"], 0);
  client.send(R"({"command":"movej_canfd","joint":[20000,0,0,0,0,0,0],"follow":false})");
  reply = client.next();
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ((*reply)["arm_err"], RmEmulator::kStepLimitError);
  EXPECT_NEAR(robot.arm.position_rad()[0], 9.0 * std::numbers::pi / 180.0, 1e-9);
  ASSERT_EQ(robot.emulator.violations().size(), 1u);
}

TEST(RmEmulator, GripperCommandsFollowTheReference) {
  EmulatedRobot robot;
  RawClient client(robot.emulator.port());
  client.send(R"({"command":"set_gripper_pick","speed":500,"force":500,"block":true})");
  EXPECT_EQ(*client.next(), Json::parse(R"({"command":"set_gripper","state":true})"));
  EXPECT_EQ((*client.next())["device"], 1);
  client.send(R"({"command":"get_gripper_state"})");
  const auto state = client.next();
  ASSERT_TRUE(state.has_value());
  EXPECT_EQ((*state)["state"], "gripper_state");
  EXPECT_EQ((*state)["actpos"], 0);
  EXPECT_EQ((*state)["mode"], 2);  // fully closed, nothing held
  client.send(R"({"command":"set_gripper_release","speed":500,"block":false})");
  EXPECT_EQ(*client.next(), Json::parse(R"({"command":"set_gripper","state":true})"));
  EXPECT_FALSE(client.next(0.1).has_value());  // non-blocking: no trajectory state
  EXPECT_NEAR(robot.gripper.width_m(), 0.08, 1e-12);
}

TEST(RmEmulator, Gen3ModeSendsNoStreamReply) {
  fake::KinematicFakeArm arm(home());
  fake::KinematicFakeGripper gripper;
  RmEmulatorOptions options;
  options.reply_to_canfd = false;
  RmEmulator emulator(arm, gripper, options);
  RawClient client(emulator.port());
  client.send(R"({"command":"movej_canfd","joint":[1000,0,0,0,0,0,0],"follow":false})");
  EXPECT_FALSE(client.next(0.1).has_value());
  EXPECT_NEAR(arm.position_rad()[0], std::numbers::pi / 180.0, 1e-9);
}

TEST(RmEmulator, UnknownCommandsAndBadFieldsAreViolationsAnsweredWithAnError) {
  EmulatedRobot robot;
  RawClient client(robot.emulator.port());
  client.send(R"({"command":"fly_to_the_moon"})");
  client.send(R"({"command":"movej","joint":[0,0,0],"v":20,"r":0,"trajectory_connect":0})");
  client.send(R"({"command":"get_current_arm_state"})");
  for (const std::string name : {"fly_to_the_moon", "movej"}) {
    const auto reply = client.next();
    ASSERT_TRUE(reply.has_value()) << name;
    EXPECT_EQ((*reply)["command"], name);
    EXPECT_EQ((*reply)["receive_state"], false);
    EXPECT_TRUE((*reply)["error"].is_string());
  }
  const auto reply = client.next();
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ((*reply)["state"], "current_arm_state");
  const auto violations = robot.emulator.violations();
  ASSERT_EQ(violations.size(), 2u);
  EXPECT_NE(violations[0].find("fly_to_the_moon"), std::string::npos);
  EXPECT_NE(violations[1].find("movej"), std::string::npos);
  EXPECT_TRUE(robot.arm.commands().empty());
}

TEST(RmEmulator, MalformedCommandsGetAnErrorReplyAndTheEmulatorKeepsServing) {
  EmulatedRobot robot;
  RawClient client(robot.emulator.port());
  // A number beyond double, invalid JSON, no command, wrong joint counts and types.
  for (const std::string command :
       {R"({"command":"get_current_arm_state","x":1e999})", R"({"command":"movej",})",
        R"({"joint":[0,0,0,0,0,0,0]})",
        R"({"command":"movej_canfd","joint":[0,0,0,0,0,0,0,0],"follow":false})",
        R"({"command":"movej_canfd","joint":["a",0,0,0,0,0,0],"follow":false})",
        R"({"command":"movej_canfd","joint":null,"follow":false})",
        R"({"command":"movej","joint":[0,0,0,0,0,0,0],"v":1000,"r":0,"trajectory_connect":0})"}) {
    client.send(command);
    const auto reply = client.next();
    ASSERT_TRUE(reply.has_value()) << command;
    EXPECT_EQ((*reply)["receive_state"], false) << command;
    EXPECT_TRUE((*reply)["error"].is_string()) << command;
  }
  client.send(R"({"command":"get_current_arm_state"})");
  const auto state = client.next();
  ASSERT_TRUE(state.has_value());
  EXPECT_EQ((*state)["state"], "current_arm_state");
  EXPECT_EQ(robot.emulator.violations().size(), 7u);
  EXPECT_TRUE(robot.arm.commands().empty());
}

TEST(RmEmulator, StopAnsweringKeepsLoggingButNeverReplies) {
  EmulatedRobot robot;
  robot.emulator.set_fault({EmulatorFault::stop_answering, 1});
  RawClient client(robot.emulator.port());
  client.send(R"({"command":"movej_canfd","joint":[1000,0,0,0,0,0,0],"follow":false})");
  EXPECT_TRUE(client.next().has_value());
  client.send(R"({"command":"movej_canfd","joint":[2000,0,0,0,0,0,0],"follow":false})");
  client.send(R"({"command":"set_arm_stop"})");
  EXPECT_FALSE(client.next(0.15).has_value());
  ASSERT_TRUE(robot.emulator.wait_for_command("set_arm_stop", 1.0));
  EXPECT_NEAR(robot.arm.position_rad()[0], std::numbers::pi / 180.0, 1e-9);  // not moved
  EXPECT_EQ(robot.arm.commands().back().kind, "stop");  // the stop was honoured
}

TEST(RmEmulator, FaultsCountMotionCommandsFromSetFault) {
  EmulatedRobot robot;
  RawClient client(robot.emulator.port());
  client.send(R"({"command":"movej_canfd","joint":[1000,0,0,0,0,0,0],"follow":false})");
  client.send(R"({"command":"movej_canfd","joint":[2000,0,0,0,0,0,0],"follow":false})");
  EXPECT_TRUE(client.next().has_value());
  EXPECT_TRUE(client.next().has_value());
  robot.emulator.set_fault({EmulatorFault::stop_answering, 1});
  client.send(R"({"command":"movej_canfd","joint":[3000,0,0,0,0,0,0],"follow":false})");
  EXPECT_TRUE(client.next().has_value());
  client.send(R"({"command":"movej_canfd","joint":[4000,0,0,0,0,0,0],"follow":false})");
  EXPECT_FALSE(client.next(0.15).has_value());
  EXPECT_NEAR(robot.arm.position_rad()[0], 3.0 * std::numbers::pi / 180.0, 1e-9);
}

TEST(RmEmulator, ArmErrorIsLatchedUntilClearSystemErr) {
  EmulatedRobot robot;
  robot.emulator.set_fault({EmulatorFault::arm_error, 0, 77});
  RawClient client(robot.emulator.port());
  client.send(R"({"command":"movej_canfd","joint":[1000,0,0,0,0,0,0],"follow":false})");
  EXPECT_EQ((*client.next())["arm_err"], 77);
  client.send(R"({"command":"get_current_arm_state"})");
  EXPECT_EQ((*client.next())["arm_state"]["arm_err"], 77);
  client.send(R"({"command":"clear_system_err"})");
  EXPECT_EQ((*client.next())["command"], "clear_system_err");
  client.send(R"({"command":"get_current_arm_state"})");
  EXPECT_EQ((*client.next())["arm_state"]["arm_err"], 0);
}

TEST(RmEmulator, MalformedReplyIsBraceBalancedButInvalid) {
  EmulatedRobot robot;
  robot.emulator.set_fault({EmulatorFault::malformed_json, 0});
  TcpConnection connection = TcpConnection::connect("127.0.0.1", robot.emulator.port(), 1.0);
  connection.send_all(
      "{\"command\":\"movej_canfd\",\"joint\":[0,0,0,0,0,0,0],\"follow\":false}\r\n", 1.0);
  JsonFramer framer;
  std::optional<std::string> text;
  while (!text) {
    auto received = connection.receive_some(1.0);
    ASSERT_EQ(received.status, TcpConnection::ReceiveStatus::data);
    framer.feed(received.bytes);
    text = framer.next();
  }
  EXPECT_FALSE(Json::accept(*text)) << *text;
}

TEST(RmEmulator, CloseConnectionFaultThenAcceptsANewConnection) {
  EmulatedRobot robot;
  robot.emulator.set_fault({EmulatorFault::close_connection, 0});
  RawClient first(robot.emulator.port());
  first.send(R"({"command":"movej_canfd","joint":[0,0,0,0,0,0,0],"follow":false})");
  EXPECT_FALSE(first.next(1.0).has_value());
  RawClient second(robot.emulator.port());
  second.send(R"({"command":"set_arm_stop"})");
  EXPECT_EQ(*second.next(), Json::parse(R"({"command":"set_arm_stop","arm_stop":true})"));
  EXPECT_EQ(robot.emulator.connections(), 2);
}

TEST(RmEmulator, CoalescedDeliveryPutsAckAndCompletionInOneWrite) {
  EmulatedRobot robot;
  robot.emulator.set_delivery({EmulatorDelivery::coalesced, 7, false});
  TcpConnection connection = TcpConnection::connect("127.0.0.1", robot.emulator.port(), 1.0);
  connection.send_all(
      "{\"command\":\"movej\",\"joint\":[0,0,0,0,0,0,0],\"v\":10,\"r\":0,\"trajectory_connect\":0}"
      "\r\n",
      1.0);
  const auto received = connection.receive_some(1.0);
  ASSERT_EQ(received.status, TcpConnection::ReceiveStatus::data);
  JsonFramer framer;
  framer.feed(received.bytes);
  EXPECT_TRUE(framer.next().has_value());
  EXPECT_TRUE(framer.next().has_value()) << "both replies arrive in one read: " << received.bytes;
}

}  // namespace
}  // namespace gv2r::hw::realman
