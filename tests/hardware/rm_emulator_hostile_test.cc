// The emulator under hostile input: concurrent clients are served independently (an idle
// connection locks no one out), an over-long message gets an error reply and the connection
// is closed, every malformed command gets an error reply, the step-limit arm_err is latched
// until cleared, and through all of it the emulator keeps serving.

#include <gtest/gtest.h>

#include <numbers>
#include <thread>

#include "hardware/realman/rm_emulator.hpp"
#include "raw_client.hpp"
#include "realman_test_support.hpp"

namespace gv2r::hw::realman {
namespace {

using testing::EmulatedRobot;
using testing::RawClient;

// A movej the emulator completes: ack then trajectory state.
void expect_movej_completes(RawClient& client, int joint1_mdeg) {
  client.send(R"({"command":"movej","joint":[)" + std::to_string(joint1_mdeg) +
              R"(,0,0,0,0,0,0],"v":20,"r":0,"trajectory_connect":0})");
  const auto ack = client.next();
  const auto done = client.next();
  ASSERT_TRUE(ack && done);
  EXPECT_EQ((*ack)["receive_state"], true);
  EXPECT_EQ((*done)["trajectory_state"], true);
}

TEST(RmEmulatorHostile, AnIdleConnectionLocksNoOneOut) {
  EmulatedRobot robot;
  RawClient idle(robot.emulator.port());  // connects and never sends
  RawClient active(robot.emulator.port());
  expect_movej_completes(active, 5000);
  EXPECT_NEAR(robot.arm.position_rad()[0], 5.0 * std::numbers::pi / 180.0, 1e-9);
  idle.send(R"({"command":"get_joint_degree"})");  // the idle one is still served too
  const auto reply = idle.next();
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ((*reply)["joint"][0], 5000);
  EXPECT_EQ(robot.emulator.connections(), 2);
}

TEST(RmEmulatorHostile, ConcurrentClientsAreEachAnsweredOnTheirOwnConnection) {
  EmulatedRobot robot;
  constexpr int kClients = 4;
  std::vector<std::thread> threads;
  std::vector<int> answered(kClients, 0);
  for (int c = 0; c < kClients; ++c) {
    threads.emplace_back([&, c] {
      RawClient client(robot.emulator.port());
      for (int k = 0; k < 20; ++k) {
        client.send(R"({"command":"get_current_arm_state"})");
        const auto reply = client.next(2.0);
        if (reply && (*reply)["state"] == "current_arm_state") ++answered[c];
      }
    });
  }
  for (auto& t : threads) t.join();
  for (int c = 0; c < kClients; ++c) EXPECT_EQ(answered[c], 20) << "client " << c;
}

TEST(RmEmulatorHostile, AnOverLongMessageGetsAnErrorReplyThenTheConnectionCloses) {
  EmulatedRobot robot;
  RawClient client(robot.emulator.port());
  // An object that never closes, longer than max_message_bytes (16 KiB).
  client.connection().send_all("{\"command\":\"" + std::string(20000, 'a'), 2.0);
  const auto reply = client.next();
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ((*reply)["receive_state"], false);
  EXPECT_NE((*reply)["error"].get<std::string>().find("too long"), std::string::npos);
  EXPECT_FALSE(client.next(1.0).has_value());
  EXPECT_TRUE(client.closed());
  RawClient next(robot.emulator.port());  // and the emulator still serves
  expect_movej_completes(next, 1000);
}

TEST(RmEmulatorHostile, MoreClientsThanAllowedAreRefusedWithAReply) {
  fake::KinematicFakeArm arm(testing::home());
  fake::KinematicFakeGripper gripper;
  RmEmulatorOptions options;
  options.max_clients = 2;
  RmEmulator emulator(arm, gripper, options);
  RawClient a(emulator.port()), b(emulator.port());
  a.send(R"({"command":"get_joint_degree"})");
  b.send(R"({"command":"get_joint_degree"})");
  ASSERT_TRUE(a.next() && b.next());  // both are being served
  RawClient c(emulator.port());
  const auto refusal = c.next();
  ASSERT_TRUE(refusal.has_value());
  EXPECT_NE((*refusal)["error"].get<std::string>().find("too many connections"), std::string::npos);
  EXPECT_FALSE(c.next(0.5).has_value());
  EXPECT_TRUE(c.closed());
}

TEST(RmEmulatorHostile, EveryMalformedCommandIsAnsweredAndNothingMoves) {
  EmulatedRobot robot;
  RawClient client(robot.emulator.port());
  const std::vector<std::string> hostile = {
      R"({"command":"movej","joint":[0,0,0,0,0,0],"v":20,"r":0,"trajectory_connect":0})",
      R"({"command":"movej","joint":[0,0,0,0,0,0,0,0],"v":20,"r":0,"trajectory_connect":0})",
      R"({"command":"movej","joint":["0",0,0,0,0,0,0],"v":20,"r":0,"trajectory_connect":0})",
      R"({"command":"movej","joint":[null,0,0,0,0,0,0],"v":20,"r":0,"trajectory_connect":0})",
      R"({"command":"movej","joint":null,"v":20,"r":0,"trajectory_connect":0})",
      R"({"command":"movej","joint":[0,0,0,0,0,0,0],"v":-50,"r":0,"trajectory_connect":0})",
      R"({"command":"movej","joint":[0,0,0,0,0,0,0],"v":1000,"r":0,"trajectory_connect":0})",
      R"({"command":"movej","joint":[0,0,0,0,0,0,0],"v":1e999,"r":0,"trajectory_connect":0})",
      R"({"command":"movej","joint":[1e999,0,0,0,0,0,0],"v":20,"r":0,"trajectory_connect":0})",
      R"({"command":"movej","joint":[1e300,0,0,0,0,0,0],"v":20,"r":0,"trajectory_connect":0})",
      R"({"command":"movej","joint":[0,0,0,0,0,0,0],"v":"20","r":0,"trajectory_connect":0})",
      R"({"command":"movej_canfd","joint":[-1e300,0,0,0,0,0,0],"follow":false})",
      R"({"command":"movej_canfd","joint":[0,0,0,0,0,0,0],"follow":"yes"})",
      R"({"command":"movej_p","pose":[1e300,0,0,0,0,0],"v":20,"r":0})",
      R"({"command":"set_gripper_position","position":5000,"block":true})",
      R"({"command":"set_gripper_pick_on","speed":500,"force":-1,"block":true})",
      R"({"command":"set_joint_max_speed","joint_max_speed":[1,"fast"]})",
      R"({"command":"set_realtime_push","cycle":0,"enable":true})",
      R"({"command":42})",
      R"({"command":"no_such_command"})",
      R"({})",
      R"({"command":"movej",})",
      R"([1,2,3])",
      R"(not json at all)",
      R"({"nested":)" + std::string(2000, '[') + std::string(2000, ']') + "}",
  };
  for (const auto& command : hostile) {
    client.send(command);
    const auto reply = client.next();
    ASSERT_TRUE(reply.has_value()) << command.substr(0, 80);
    EXPECT_EQ((*reply)["receive_state"], false) << command.substr(0, 80);
    EXPECT_TRUE((*reply)["error"].is_string()) << command.substr(0, 80);
  }
  EXPECT_TRUE(robot.arm.commands().empty());
  expect_movej_completes(client, 2000);  // still serving, on the same connection
}

TEST(RmEmulatorHostile, TheStepLimitErrorIsLatchedInCurrentArmStateUntilCleared) {
  EmulatedRobot robot;
  RawClient client(robot.emulator.port());
  client.send(R"({"command":"movej_canfd","joint":[20000,0,0,0,0,0,0],"follow":false})");
  EXPECT_EQ((*client.next())["arm_err"], 20481);
  client.send(R"({"command":"get_current_arm_state"})");
  EXPECT_EQ((*client.next())["arm_state"]["arm_err"], 20481);
  // A valid small step is not executed while the error is latched.
  client.send(R"({"command":"movej_canfd","joint":[1000,0,0,0,0,0,0],"follow":false})");
  EXPECT_EQ((*client.next())["arm_err"], 20481);
  EXPECT_TRUE(robot.arm.commands().empty());
  client.send(R"({"command":"clear_system_err"})");
  EXPECT_EQ((*client.next())["clear_state"], true);
  client.send(R"({"command":"get_current_arm_state"})");
  EXPECT_EQ((*client.next())["arm_state"]["arm_err"], 0);
  client.send(R"({"command":"movej_canfd","joint":[1000,0,0,0,0,0,0],"follow":false})");
  EXPECT_EQ((*client.next())["arm_err"], 0);
  EXPECT_NEAR(robot.arm.position_rad()[0], std::numbers::pi / 180.0, 1e-9);
}

}  // namespace
}  // namespace gv2r::hw::realman
