// The RM75 arm client against the loopback emulator: what goes on the wire, robust reading,
// dry run, safety refusals before motion, and the fault paths.

#include "hardware/realman/realman_arm.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

#include "hardware/realman/realman_error.hpp"
#include "tests/hardware/realman_test_support.hpp"

namespace gv2r::hw::realman {

// Readable parameters in test listings.
void PrintTo(const EmulatorDeliveryPlan& plan, std::ostream* out) {
  *out << "delivery mode " << static_cast<int>(plan.mode) << ", chunk " << plan.split_chunk_bytes
       << (plan.interleave_unsolicited ? ", interleaved" : "");
}

namespace {

using testing::EmulatedRobot;
using testing::fast_arm_options;
using testing::fast_session;
using testing::home;
using testing::LogCapture;
using testing::ramp;
using testing::test_limits;

struct Client {
  std::shared_ptr<RmSession> session;
  RealManArm arm;
  Client(int port, bool execute, LogCapture* log = nullptr, bool with_fk = true)
      : session(std::make_shared<RmSession>(fast_session(port, execute, log))),
        arm(session, SafetyGuard(test_limits(with_fk)), fast_arm_options()) {}
};

Eigen::VectorXd target() {
  Eigen::VectorXd q(7);
  q << 0.1, -0.2, 0.3, -0.4, 0.5, -0.6, 0.7;
  return q;
}

// Every command the client sent is one JSON object terminated by "\r\n", nothing else.
void expect_crlf_framing(const std::string& bytes) {
  ASSERT_FALSE(bytes.empty());
  ASSERT_EQ(bytes.substr(bytes.size() - 2), "\r\n");
  std::size_t start = 0;
  while (start < bytes.size()) {
    const std::size_t end = bytes.find("\r\n", start);
    ASSERT_NE(end, std::string::npos);
    const std::string object = bytes.substr(start, end - start);
    EXPECT_TRUE(nlohmann::json::accept(object)) << object;
    EXPECT_EQ(object.front(), '{');
    start = end + 2;
  }
}

// No motion command reached the emulator after its first set_arm_stop.
void expect_no_motion_after_stop(const std::vector<std::string>& names) {
  const auto stop = std::find(names.begin(), names.end(), "set_arm_stop");
  ASSERT_NE(stop, names.end()) << "the client did not send set_arm_stop";
  for (auto it = stop; it != names.end(); ++it)
    EXPECT_FALSE(is_motion_command(*it)) << *it << " sent after set_arm_stop";
}

TEST(RealManArmWire, MovejCarriesMillidegreesSpeedPercentAndCrlf) {
  EmulatedRobot robot;
  Client client(robot.emulator.port(), true);
  client.arm.move_to_joints(target(), 1.0);
  const auto received = robot.emulator.received();
  const auto movej = std::find_if(received.begin(), received.end(),
                                  [](const auto& c) { return c.name == "movej"; });
  ASSERT_NE(movej, received.end());
  EXPECT_EQ(movej->text.rfind("{\"command\":\"movej\",\"joint\":[", 0), 0u) << movej->text;
  const auto& joints = movej->message["joint"];
  ASSERT_EQ(joints.size(), 7u);
  for (int i = 0; i < 7; ++i) {
    ASSERT_TRUE(joints[i].is_number_integer());
    EXPECT_EQ(joints[i].get<long long>(),
              std::llround(target()[i] * 180.0 / std::numbers::pi * 1000.0));
  }
  // speed_fraction 1 of 3.14 rad/s, capped at 0.5 rad/s = 15 % of 180 deg/s.
  EXPECT_EQ(movej->message["v"], 15);
  EXPECT_EQ(movej->message["r"], 0);
  EXPECT_EQ(movej->message["trajectory_connect"], 0);
  EXPECT_LT((robot.arm.position_rad() - target()).cwiseAbs().maxCoeff(), 1e-5);
  expect_crlf_framing(robot.emulator.received_bytes());
  EXPECT_TRUE(robot.emulator.violations().empty());
}

TEST(RealManArmWire, SpeedPercentIsCappedAndAtLeastOne) {
  EmulatedRobot robot;
  Client client(robot.emulator.port(), true);
  EXPECT_EQ(client.arm.movej_speed_percent(1.0), 15);
  EXPECT_EQ(client.arm.movej_speed_percent(0.1), 9);  // 0.314 rad/s
  EXPECT_EQ(client.arm.movej_speed_percent(1e-6), 1);
}

TEST(RealManArmWire, JointStateIsReadFromTheController) {
  EmulatedRobot robot;
  robot.arm.move_to_joints(target(), 1.0);
  Client client(robot.emulator.port(), false);
  const JointState state = client.arm.joint_state();
  EXPECT_LT((state.position_rad - target()).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(RealManArmWire, StreamSendsOneMovejCanfdPerTarget) {
  EmulatedRobot robot;
  Client client(robot.emulator.port(), true);
  const auto plan = ramp(home(), 1, 0.002, 10);
  for (const auto& q : plan) client.arm.stream_joint_target(q);
  const auto received = robot.emulator.received();
  int canfd = 0;
  for (const auto& command : received) {
    if (command.name != "movej_canfd") continue;
    ++canfd;
    EXPECT_EQ(command.message["follow"], false);
    EXPECT_EQ(command.message["joint"][1].get<long long>(),
              std::llround(0.002 * canfd * 180.0 / std::numbers::pi * 1000.0));
  }
  EXPECT_EQ(canfd, 10);
  EXPECT_LT((robot.arm.position_rad() - plan.back()).cwiseAbs().maxCoeff(), 1e-5);
  expect_crlf_framing(robot.emulator.received_bytes());
}

// Replies split across writes, several in one write, unsolicited messages in between.
class RealManArmDelivery : public ::testing::TestWithParam<EmulatorDeliveryPlan> {};

TEST_P(RealManArmDelivery, ReadsEveryReplyCorrectly) {
  EmulatedRobot robot;
  robot.emulator.set_delivery(GetParam());
  Client client(robot.emulator.port(), true);
  Eigen::VectorXd start = home();
  start[0] = 0.2;
  client.arm.move_to_joints(start, 0.5);
  const auto plan = ramp(start, 0, 0.002, 8);
  for (const auto& q : plan) client.arm.stream_joint_target(q);
  EXPECT_LT((client.arm.joint_state().position_rad - plan.back()).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_FALSE(client.session->faulted());
  if (GetParam().interleave_unsolicited) {
    EXPECT_GE(client.session->unsolicited_count(), 10u);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Modes, RealManArmDelivery,
    ::testing::Values(EmulatorDeliveryPlan{EmulatorDelivery::whole, 7, false},
                      EmulatorDeliveryPlan{EmulatorDelivery::split, 3, false},
                      EmulatorDeliveryPlan{EmulatorDelivery::split, 5, true},
                      EmulatorDeliveryPlan{EmulatorDelivery::coalesced, 7, false},
                      EmulatorDeliveryPlan{EmulatorDelivery::coalesced, 7, true}),
    [](const auto& info) {
      const EmulatorDeliveryPlan& plan = info.param;
      std::string name = plan.mode == EmulatorDelivery::whole ? "whole"
                         : plan.mode == EmulatorDelivery::split
                             ? "split" + std::to_string(plan.split_chunk_bytes)
                             : "coalesced";
      return plan.interleave_unsolicited ? name + "_interleaved" : name;
    });

TEST(RealManArmDryRun, SendsNoMotionCommandAndLogsEveryOne) {
  EmulatedRobot robot;
  LogCapture log;
  Client client(robot.emulator.port(), false, &log);
  client.arm.move_to_joints(target(), 0.5);
  Eigen::VectorXd q = target();
  for (int k = 0; k < 5; ++k) {
    q[6] += 0.002;
    client.arm.stream_joint_target(q);
  }
  client.arm.joint_state();  // a query: answered, so everything sent before it has arrived
  EXPECT_TRUE(robot.motion_names().empty());
  EXPECT_TRUE(robot.arm.commands().empty());
  int dry = 0;
  for (const auto& line : log.lines())
    if (line.rfind("[dry-run] not sent: {\"command\":\"movej", 0) == 0) ++dry;
  EXPECT_EQ(dry, 6);
}

TEST(RealManArmSafety, PlanViolatingJointLimitsIsRefusedBeforeAnyMotion) {
  EmulatedRobot robot;
  Client client(robot.emulator.port(), true);
  auto plan = ramp(home(), 3, 0.002, 20);
  plan[12][3] = 2.4;  // joint_4 limit 2.356
  try {
    client.arm.execute_plan(plan, 0.5);
    FAIL();
  } catch (const SafetyViolation& e) {
    EXPECT_NE(std::string(e.what()).find("point 12: joint_4"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(robot.motion_names().empty());
}

TEST(RealManArmSafety, PlanLeavingTheWorkspaceIsRefusedBeforeAnyMotion) {
  EmulatedRobot robot;
  Client client(robot.emulator.port(), true);
  Eigen::VectorXd start = home();
  start[0] = 0.98;                        // x = 0.294 m, just inside
  auto plan = ramp(start, 0, 0.002, 20);  // reaches x = 0.306 m: outside from point ~10
  try {
    client.arm.execute_plan(plan, 0.5);
    FAIL();
  } catch (const SafetyViolation& e) {
    EXPECT_NE(std::string(e.what()).find("workspace box"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(robot.motion_names().empty());
}

TEST(RealManArmSafety, ValidPlanIsExecuted) {
  EmulatedRobot robot;
  Client client(robot.emulator.port(), true);
  Eigen::VectorXd start = home();
  start[2] = 0.3;
  const auto plan = ramp(start, 2, 0.002, 10);
  ASSERT_TRUE(client.arm.validate_plan(plan).ok());
  client.arm.execute_plan(plan, 0.5);
  const auto motion = robot.motion_names();
  ASSERT_EQ(motion.size(), 10u);
  EXPECT_EQ(motion.front(), "movej");
  EXPECT_EQ(motion.back(), "movej_canfd");
}

TEST(RealManArmSafety, WithoutForwardKinematicsTheJointLimitsStillHold) {
  // Without FK the guard cannot check the box; the joint limits still hold.
  EmulatedRobot robot;
  Client client(robot.emulator.port(), true, nullptr, false);
  Eigen::VectorXd q = home();
  q[1] = 2.3;
  EXPECT_THROW(client.arm.move_to_joints(q, 0.5), SafetyViolation);
  EXPECT_TRUE(robot.motion_names().empty());
}

TEST(RealManArmSafety, OversizedStreamStepIsRefusedAndStopsTheArm) {
  EmulatedRobot robot;
  Client client(robot.emulator.port(), true);
  auto plan = ramp(home(), 4, 0.002, 3);
  for (const auto& q : plan) client.arm.stream_joint_target(q);
  Eigen::VectorXd jump = plan.back();
  jump[4] += 0.05;  // 0.05 rad in 5 ms: far above the 0.5 rad/s cap
  try {
    client.arm.stream_joint_target(jump);
    FAIL();
  } catch (const SafetyViolation& e) {
    EXPECT_NE(std::string(e.what()).find("movej_canfd: refused"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("joint_5"), std::string::npos) << e.what();
  }
  const auto names = robot.names();
  EXPECT_EQ(std::count(names.begin(), names.end(), "movej_canfd"), 3);
  EXPECT_EQ(names.back(), "set_arm_stop");
}

TEST(RealManArmSafety, TargetOutsideTheLimitsIsRefusedByMoveToJoints) {
  EmulatedRobot robot;
  Client client(robot.emulator.port(), true);
  Eigen::VectorXd q = home();
  q[5] = -2.3;  // joint_6 limit 2.234
  EXPECT_THROW(client.arm.move_to_joints(q, 0.5), SafetyViolation);
  EXPECT_THROW(client.arm.move_to_joints(home(), 1.5), SafetyViolation);  // speed fraction > 1
  EXPECT_TRUE(robot.motion_names().empty());
}

// ---- Faults: each time the arm is stopped, the error is clear, no motion follows. --------

struct FaultCase {
  const char* name;
  EmulatorFaultPlan plan;
  const char* expected_reason;
  const char* expected_stop;
};

void PrintTo(const FaultCase& fault, std::ostream* out) { *out << fault.name; }

class RealManArmFault : public ::testing::TestWithParam<FaultCase> {};

TEST_P(RealManArmFault, StopsTheArmReportsAndNeverMovesAgain) {
  const FaultCase& fault = GetParam();
  EmulatedRobot robot;
  robot.emulator.set_fault(fault.plan);
  Client client(robot.emulator.port(), true);
  Eigen::VectorXd start = home();
  start[0] = 0.1;
  client.arm.move_to_joints(start, 0.5);
  const auto plan = ramp(start, 0, 0.002, 20);
  std::string message;
  std::size_t sent_before_fault = 0;
  try {
    for (const auto& q : plan) {
      client.arm.stream_joint_target(q);
      ++sent_before_fault;
    }
    FAIL() << "the fault did not surface";
  } catch (const RealmanFault& e) {
    message = e.what();
  }
  // The fault struck mid-trajectory, at the configured motion command.
  EXPECT_EQ(sent_before_fault, static_cast<std::size_t>(fault.plan.after_motion_commands - 1));
  EXPECT_EQ(message.rfind("movej_canfd: ", 0), 0u) << message;
  EXPECT_NE(message.find(fault.expected_reason), std::string::npos) << message;
  EXPECT_NE(message.find(fault.expected_stop), std::string::npos) << message;
  EXPECT_NE(message.find("no further motion command"), std::string::npos) << message;

  if (fault.plan.accept_reconnect) {
    ASSERT_TRUE(robot.emulator.wait_for_command("set_arm_stop", 1.0));
    expect_no_motion_after_stop(robot.names());
  }
  // Every later motion is refused without sending anything.
  const auto motion_before = robot.motion_names().size();
  EXPECT_THROW(client.arm.stream_joint_target(plan[sent_before_fault]), RealmanFault);
  EXPECT_THROW(client.arm.move_to_joints(home(), 0.5), RealmanFault);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_EQ(robot.motion_names().size(), motion_before);
}

INSTANTIATE_TEST_SUITE_P(
    Faults, RealManArmFault,
    ::testing::Values(FaultCase{"stop_answering",
                                {EmulatorFault::stop_answering, 6},
                                "reply timeout",
                                "set_arm_stop sent, no acknowledgement"},
                      FaultCase{"close_connection",
                                {EmulatorFault::close_connection, 6},
                                "connection lost",
                                "arm stopped (set_arm_stop acknowledged) on a new connection"},
                      FaultCase{"close_no_reconnect",
                                {EmulatorFault::close_connection, 6, 0x1001, false},
                                "connection lost",
                                "EMERGENCY STOP"},
                      FaultCase{"malformed_json",
                                {EmulatorFault::malformed_json, 6},
                                "malformed JSON",
                                "arm stopped (set_arm_stop acknowledged)"},
                      FaultCase{"arm_error",
                                {EmulatorFault::arm_error, 6, 4097},
                                "arm_err=4097",
                                "arm stopped (set_arm_stop acknowledged)"},
                      // Replies the client must not ignore: a number beyond double, a joint
                      // that is not a number, too few joints, a joint no arm can be at.
                      FaultCase{"joint_overflow",
                                {EmulatorFault::raw_reply, 6, 0, true,
                                 R"({"state":"joint_state","joint":[1e999,0,0,0,0,0,0]})"},
                                "number overflow parsing '1e999'",
                                "arm stopped (set_arm_stop acknowledged)"},
                      FaultCase{"joint_not_a_number",
                                {EmulatorFault::raw_reply, 6, 0, true,
                                 R"({"state":"joint_state","joint":["x",0,0,0,0,0,0]})"},
                                "malformed reply (joint_state: field 'joint'",
                                "arm stopped (set_arm_stop acknowledged)"},
                      FaultCase{"six_joints",
                                {EmulatorFault::raw_reply, 6, 0, true,
                                 R"({"state":"joint_state","joint":[0,0,0,0,0,0]})"},
                                "reports 6 joints, the arm model has 7",
                                "arm stopped (set_arm_stop acknowledged)"},
                      FaultCase{"joint_1e23",
                                {EmulatorFault::raw_reply, 6, 0, true,
                                 R"({"state":"joint_state","joint":[1e23,0,0,0,0,0,0]})"},
                                "implausible reply: the controller reports joint_1",
                                "arm stopped (set_arm_stop acknowledged)"},
                      // Within the limits but 0.5 rad from the previous report, 5 ms earlier:
                      // faster than joint_1 can move (3.14 rad/s in the URDF).
                      FaultCase{"joint_jump",
                                {EmulatorFault::raw_reply, 6, 0, true,
                                 R"({"state":"joint_state","joint":[34377,0,0,0,0,0,0]})"},
                                "implausible reply: joint_1 moved",
                                "arm stopped (set_arm_stop acknowledged)"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(RealManArmFaults, ArmErrorDuringMovejStopsTheArm) {
  EmulatedRobot robot;
  robot.emulator.set_fault({EmulatorFault::arm_error, 0, 4100});
  Client client(robot.emulator.port(), true);
  try {
    client.arm.move_to_joints(target(), 0.5);
    FAIL();
  } catch (const RealmanFault& e) {
    EXPECT_EQ(std::string(e.what()).rfind("movej: the controller reports arm_err=4100", 0), 0u)
        << e.what();
  }
  expect_no_motion_after_stop(robot.names());
}

TEST(RealManArmFaults, MovejTimeoutWhileWaitingForCompletionStopsTheArm) {
  EmulatedRobot robot;
  robot.emulator.set_fault({EmulatorFault::stop_answering, 1});
  Client client(robot.emulator.port(), true);
  client.arm.move_to_joints(target(), 0.5);
  try {
    client.arm.move_to_joints(home(), 0.5);
    FAIL();
  } catch (const RealmanFault& e) {
    EXPECT_NE(std::string(e.what()).find("movej: no acknowledgement"), std::string::npos)
        << e.what();
  }
  ASSERT_TRUE(robot.emulator.wait_for_command("set_arm_stop", 1.0));
  expect_no_motion_after_stop(robot.names());
}

}  // namespace
}  // namespace gv2r::hw::realman
