// Conformance of every message the client sends and parses with
// RealMan's JSON protocol documentation: field names and order, units, "\r\n" framing.

#include "hardware/realman/rm_protocol.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace gv2r::hw::realman {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::VectorXd joints_deg(std::initializer_list<double> degrees) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(degrees.size()));
  Eigen::Index i = 0;
  for (double d : degrees) q[i++] = d * kDeg;
  return q;
}

TEST(RmProtocolUnits, JointsAreIntegerMillidegrees) {
  EXPECT_EQ(joint_rad_to_wire(90.0 * kDeg), 90000);
  EXPECT_EQ(joint_rad_to_wire(-12.3456 * kDeg), -12346);  // rounded to nearest 0.001 deg
  EXPECT_EQ(joint_rad_to_wire(0.1), 5730);                // 0.1 rad = 5.72958 deg
  EXPECT_NEAR(joint_wire_to_rad(90000), std::numbers::pi / 2, 1e-12);
  EXPECT_THROW(joint_rad_to_wire(std::nan("")), ProtocolError);
}

TEST(RmProtocolUnits, PositionsAreIntegerMicrometresAndEulerMilliradians) {
  EXPECT_EQ(position_m_to_wire(0.1), 100000);  // the reference's example
  EXPECT_EQ(position_m_to_wire(-0.2505), -250500);
  EXPECT_NEAR(position_wire_to_m(100000), 0.1, 1e-15);
  EXPECT_EQ(euler_rad_to_wire(3.1416), 3142);
  EXPECT_NEAR(euler_wire_to_rad(-1571), -1.571, 1e-15);
}

TEST(RmProtocolCommands, MovejMatchesTheReference) {
  const auto command = movej_command(joints_deg({10, -20, 30.5, 0, 45, 90, -180}), 50, 0, 0);
  EXPECT_EQ(frame(command),
            "{\"command\":\"movej\",\"joint\":[10000,-20000,30500,0,45000,90000,-180000],"
            "\"v\":50,\"r\":0,\"trajectory_connect\":0}\r\n");
}

TEST(RmProtocolCommands, MovejCanfdMatchesTheReference) {
  EXPECT_EQ(frame(movej_canfd_command(joints_deg({1, 2, 3, 4, 5, 6, 7}), false)),
            "{\"command\":\"movej_canfd\",\"joint\":[1000,2000,3000,4000,5000,6000,7000],"
            "\"follow\":false}\r\n");
}

TEST(RmProtocolCommands, StateStopAndGripperCommandsMatchTheReference) {
  EXPECT_EQ(frame(get_current_arm_state_command()), "{\"command\":\"get_current_arm_state\"}\r\n");
  EXPECT_EQ(frame(set_arm_stop_command()), "{\"command\":\"set_arm_stop\"}\r\n");
  EXPECT_EQ(frame(get_gripper_state_command()), "{\"command\":\"get_gripper_state\"}\r\n");
  EXPECT_EQ(frame(set_gripper_position_command(500, true)),
            "{\"command\":\"set_gripper_position\",\"position\":500,\"block\":true}\r\n");
  EXPECT_EQ(frame(set_gripper_pick_command(500, 200, true, false)),
            "{\"command\":\"set_gripper_pick\",\"speed\":500,\"force\":200,\"block\":true}\r\n");
  EXPECT_EQ(
      frame(set_gripper_pick_command(300, 1000, false, true)),
      "{\"command\":\"set_gripper_pick_on\",\"speed\":300,\"force\":1000,\"block\":false}\r\n");
  EXPECT_EQ(frame(set_gripper_release_command(500, true)),
            "{\"command\":\"set_gripper_release\",\"speed\":500,\"block\":true}\r\n");
}

TEST(RmProtocolCommands, MotionCommandsAreRecognised) {
  for (const char* name :
       {"movej", "movel", "moves", "movec", "movej_p", "movej_canfd", "movep_canfd",
        "set_gripper_position", "set_gripper_pick", "set_gripper_pick_on", "set_gripper_release"})
    EXPECT_TRUE(is_motion_command(name)) << name;
  for (const char* name : {"get_current_arm_state", "set_arm_stop", "get_gripper_state",
                           "clear_system_err", "set_gripper_route"})
    EXPECT_FALSE(is_motion_command(name)) << name;
}

TEST(RmProtocolReplies, ReferenceExamplesDecode) {
  const Json ack = Json::parse(R"({"command":"movej","receive_state":true})");
  EXPECT_TRUE(is_ack_for(ack, "movej"));
  EXPECT_FALSE(is_ack_for(ack, "movej_canfd"));
  EXPECT_TRUE(decode_command_ack(ack).accepted);

  const Json done = Json::parse(
      R"({"state":"current_trajectory_state","trajectory_state":true,"device":0,"trajectory_connect":1})");
  ASSERT_TRUE(is_trajectory_state(done));
  EXPECT_TRUE(is_trajectory_state_for(done, 0));
  EXPECT_FALSE(is_trajectory_state_for(done, 1));
  const TrajectoryState state = decode_trajectory_state(done);
  EXPECT_TRUE(state.succeeded);
  EXPECT_EQ(state.device, 0);
  EXPECT_EQ(state.trajectory_connect, 1);

  const Json gripper_ack = Json::parse(R"({"command":"set_gripper","state":true})");
  EXPECT_TRUE(is_ack_for(gripper_ack, "set_gripper_release"));
  EXPECT_TRUE(is_ack_for(gripper_ack, "set_gripper_pick_on"));
  EXPECT_FALSE(is_ack_for(gripper_ack, "movej"));
  EXPECT_FALSE(
      decode_command_ack(Json::parse(R"({"command":"set_gripper","state":false})")).accepted);
}

TEST(RmProtocolReplies, CurrentArmStateUsesWireUnits) {
  const Json message = Json::parse(
      R"({"state":"current_arm_state","arm_state":{"joint":[90000,0,-45000,0,0,0,1000],)"
      R"("pose":[100000,-20000,850500,3142,0,-1571],"arm_err":0,"sys_err":0}})");
  ASSERT_TRUE(is_current_arm_state(message));
  const ArmState state = decode_current_arm_state(message);
  ASSERT_EQ(state.joint_rad.size(), 7);
  EXPECT_NEAR(state.joint_rad[0], std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(state.joint_rad[2], -std::numbers::pi / 4, 1e-12);
  EXPECT_NEAR(state.pose.position_m.x(), 0.1, 1e-12);
  EXPECT_NEAR(state.pose.position_m.z(), 0.8505, 1e-12);
  EXPECT_NEAR(state.pose.euler_rad.x(), 3.142, 1e-12);
  EXPECT_NEAR(state.pose.euler_rad.z(), -1.571, 1e-12);
  EXPECT_FALSE(reported_error(message).has_value());
}

TEST(RmProtocolReplies, JointStateAndErrorsAreFound) {
  const Json reply =
      Json::parse(R"({"state":"joint_state","joint":[1000,0,0,0,0,0,0],"arm_err":0})");
  ASSERT_TRUE(is_joint_state(reply));
  EXPECT_NEAR(decode_joint_state(reply).joint_rad[0], kDeg, 1e-12);
  EXPECT_FALSE(reported_error(reply).has_value());

  EXPECT_EQ(*reported_error(Json::parse(R"({"state":"joint_state","joint":[0],"arm_err":4097})")),
            "arm_err=4097");
  EXPECT_EQ(
      *reported_error(Json::parse(
          R"({"state":"current_arm_state","arm_state":{"joint":[0],"arm_err":0,"sys_err":12}})")),
      "sys_err=12");
  EXPECT_EQ(*reported_error(Json::parse(R"({"state":"pose_state","pose":[],"arm_err":3})")),
            "arm_err=3");
}

TEST(RmProtocolReplies, GripperStateAtTopLevelOrNested) {
  const Json flat = Json::parse(
      R"({"state":"gripper_state","enable":true,"status":1,"error":0,"mode":6,"current_force":850,"temperature":31,"actpos":420})");
  const Json nested = Json::parse(
      R"({"command":"get_gripper_state","gripper_state":{"enable":1,"status":1,"error":0,"mode":6,"current_force":850,"temperature":31,"actpos":420}})");
  for (const Json& message : {flat, nested}) {
    ASSERT_TRUE(is_gripper_state(message));
    const GripperState state = decode_gripper_state(message);
    EXPECT_TRUE(state.enabled);
    EXPECT_EQ(state.mode, 6);
    EXPECT_EQ(state.current_force_g, 850);
    EXPECT_EQ(state.actpos, 420);
  }
}

TEST(RmProtocolReplies, MalformedFieldsThrowProtocolErrorNamingTheField) {
  try {
    decode_current_arm_state(
        Json::parse(R"({"state":"current_arm_state","arm_state":{"joint":"x"}})"));
    FAIL() << "expected ProtocolError";
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("'joint'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(decode_current_arm_state(Json::parse(R"({"state":"current_arm_state"})")),
               ProtocolError);
  EXPECT_THROW(decode_trajectory_state(Json::parse(R"({"state":"current_trajectory_state"})")),
               ProtocolError);
  EXPECT_THROW(decode_gripper_state(Json::parse(R"({"state":"gripper_state"})")), ProtocolError);
}

TEST(RmProtocolReplies, EmulatorMessagesRoundTrip) {
  const Eigen::VectorXd q = joints_deg({1, -2, 3, -4, 5, -6, 7});
  WirePose pose;
  pose.position_m = Eigen::Vector3d(0.1, -0.2, 0.3);
  pose.euler_rad = Eigen::Vector3d(0.1, 0.2, 0.3);
  const Json state = Json::parse(current_arm_state_message(q, pose, 0, 0).dump());
  const ArmState decoded = decode_current_arm_state(state);
  EXPECT_LT((decoded.joint_rad - q).cwiseAbs().maxCoeff(), 1e-5 * kDeg);
  EXPECT_LT((decoded.pose.position_m - pose.position_m).norm(), 1e-6);
  EXPECT_LT((decoded.pose.euler_rad - pose.euler_rad).norm(), 1e-3);
  EXPECT_EQ(
      current_arm_state_message(q, pose, 0, 0).dump().rfind("{\"state\":\"current_arm_state\"", 0),
      0u);
  EXPECT_EQ(trajectory_state_message(true, 0, 1).dump(),
            "{\"state\":\"current_trajectory_state\",\"trajectory_state\":true,\"device\":0,"
            "\"trajectory_connect\":1}");
  EXPECT_EQ(command_ack_message("movej", "receive_state", true).dump(),
            "{\"command\":\"movej\",\"receive_state\":true}");
}

TEST(RmProtocolReplies, WirePoseConventionIsRzRyRx) {
  WirePose pose;
  pose.position_m = Eigen::Vector3d(0.4, 0.0, 0.2);
  pose.euler_rad = Eigen::Vector3d(0.3, -0.2, 1.1);
  const core::Pose T = pose_from(pose);
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_LT((T.rotation() - expected).norm(), 1e-12);
  const WirePose back = wire_pose_from(T);
  EXPECT_LT((pose_from(back).matrix() - T.matrix()).norm(), 1e-9);
}

}  // namespace
}  // namespace gv2r::hw::realman
