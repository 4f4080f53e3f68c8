#include "sim/serve/twin_rm_server.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/kinematics/kinematic_chain.hpp"
#include "hardware/netcam/netcam_camera.hpp"
#include "hardware/realman/real_backend.hpp"
#include "hardware/realman/realman_error.hpp"
#include "sim/tasks/lifting_task.hpp"
#include "tests/sim/scripted_tasks.hpp"
#include "tests/sim/twin_fixture.hpp"

namespace gv2r::sim {
namespace {

// Wire resolution of a joint: 0.001 degree.
constexpr double kWireRad = 0.001 * 3.14159265358979 / 180.0;

std::shared_ptr<Twin> make_twin() {
  TwinOptions options = testing::noiseless(testing::test_options("lifting"));
  options.arm.stream_period_s = 0.02;  // = realman.stream_period_s, as serve-rm sets it
  return std::make_shared<Twin>(options);
}

hw::BackendOptions real_options(const TwinRmServer& server, bool execute) {
  hw::BackendOptions options;
  options.values = {{"robot_host", "127.0.0.1"},
                    {"robot_port", std::to_string(server.rm_port())},
                    {"execute", execute ? "true" : "false"},
                    {"camera", "sim"}};
  return options;
}

hw::realman::RealBackendHooks hooks() {
  static const auto chain =
      core::KinematicChain::from_urdf_file(core::KinematicChain::default_urdf_path());
  return {[](const Eigen::VectorXd& q) { return chain.fk(q); }, [](const std::string&) {}};
}

hw::netcam::NetcamClientOptions query_client(const TwinRmServer& server) {
  hw::netcam::NetcamClientOptions options;
  options.port = server.camera_port();
  return options;
}

TEST(TwinRmServer, RealClientMovesStreamsAndGripsTheTwin) {
  auto twin = make_twin();
  TwinRmServer server(twin);
  EXPECT_EQ(server.camera_port(), server.rm_port() + 1);
  hw::Backend backend = hw::realman::make_real_backend(real_options(server, true), hooks());

  // State: the client reads the twin's joints (to the wire's 0.001 degree).
  const Eigen::VectorXd q0 = backend.arm->joint_state().position_rad;
  const Eigen::VectorXd q0_twin = server.with_twin([](Twin& t) { return t.arm_position(); });
  EXPECT_LT((q0 - q0_twin).cwiseAbs().maxCoeff(), kWireRad);

  // Blocking move: the twin ends within 0.01 rad of the target on every joint.
  Eigen::VectorXd target = q0;
  target.head(4) += Eigen::Vector4d(0.2, -0.1, 0.1, 0.15);
  const double t_before = server.with_twin([](Twin& t) { return t.time_s(); });
  backend.arm->move_to_joints(target, 0.5);
  Eigen::VectorXd q_twin = server.with_twin([](Twin& t) { return t.arm_position(); });
  EXPECT_LT((q_twin - target).cwiseAbs().maxCoeff(), 0.01) << q_twin.transpose();
  // The move took simulated time (0.2 rad at <= 0.5 rad/s: > 0.4 s).
  EXPECT_GT(server.with_twin([](Twin& t) { return t.time_s(); }) - t_before, 0.4);

  // Streamed sequence: 30 periods of 8 mrad on joints 1 and 7 (the client's cap is 10 mrad per
  // 20 ms period); the twin tracks the last target within 0.01 rad.
  Eigen::VectorXd streamed = target;
  const double t_stream = server.with_twin([](Twin& t) { return t.time_s(); });
  for (int k = 0; k < 30; ++k) {
    streamed[0] += 0.008;
    streamed[6] -= 0.008;
    backend.arm->stream_joint_target(streamed);
  }
  q_twin = server.with_twin([](Twin& t) { return t.arm_position(); });
  EXPECT_LT((q_twin - streamed).cwiseAbs().maxCoeff(), 0.01) << q_twin.transpose();
  // While streaming, the twin's reference is the last target (to the wire's resolution) and
  // the measured joints lag behind it (contrast: after a stop the two coincide, see below).
  const Eigen::VectorXd reference =
      server.with_twin([](Twin& t) { return t.save_state().arm_reference; });
  EXPECT_LT((reference - streamed).cwiseAbs().maxCoeff(), kWireRad);
  EXPECT_GT((reference - q_twin).cwiseAbs().maxCoeff(), 1e-6);
  // One movej_canfd = one 20 ms twin period.
  EXPECT_NEAR(server.with_twin([](Twin& t) { return t.time_s(); }) - t_stream, 30 * 0.02, 1e-6);
  EXPECT_LT((backend.arm->joint_state().position_rad - q_twin).cwiseAbs().maxCoeff(), kWireRad);

  // Gripper: closing on nothing closes the fingers, opening opens them fully (0.08 m).
  backend.gripper->close(10.0);
  EXPECT_LT(server.with_twin([](Twin& t) { return t.gripper_width_m(); }), 0.005);
  EXPECT_FALSE(backend.gripper->holding_object());
  backend.gripper->open();
  EXPECT_NEAR(server.with_twin([](Twin& t) { return t.gripper_width_m(); }), 0.08, 0.002);
  EXPECT_NEAR(backend.gripper->width_m(), 0.08, 0.002);

  // Camera: the twin's intrinsics, calibrated pose and frames.
  const core::Intrinsics K = server.with_twin([](Twin& t) { return t.intrinsics(); });
  EXPECT_EQ(backend.camera->intrinsics().width, K.width);
  EXPECT_DOUBLE_EQ(backend.camera->intrinsics().fx, K.fx);
  const core::Pose T_reported =
      server.with_twin([](Twin& t) { return t.T_base_camera_reported(); });
  EXPECT_TRUE(backend.camera->T_base_camera().isApprox(T_reported, 1e-12));
  const hw::RgbdFrame frame = backend.camera->capture();
  EXPECT_EQ(frame.rgb.cols, K.width);
  EXPECT_EQ(frame.depth_m.rows, K.height);
  double max_depth = 0.0;
  cv::minMaxLoc(frame.depth_m, nullptr, &max_depth);
  EXPECT_GT(max_depth, 0.3);  // the table is 0.5-1.2 m from the camera

  // Emulator-only queries (evaluation): ground truth and the task check.
  const auto state =
      hw::netcam::netcam_query(query_client(server), hw::netcam::request(kGetTwinState));
  ASSERT_EQ(state["arm_joints_rad"].size(), 7u);
  EXPECT_NEAR(state["arm_joints_rad"][0].get<double>(), q_twin[0], 1e-3);
  EXPECT_TRUE(state["objects"].contains("pot"));
  const auto outcome = hw::netcam::netcam_query(query_client(server),
                                                {{"command", kGetTaskOutcome}, {"settle_s", 0.1}});
  EXPECT_FALSE(outcome["success"].get<bool>());  // nothing was lifted
  EXPECT_FALSE(outcome["summary"].get<std::string>().empty());
  EXPECT_THROW(hw::netcam::netcam_query(query_client(server),
                                        {{"command", kGetTaskOutcome}, {"settle_s", -1.0}}),
               hw::netcam::NetcamError);
}

TEST(TwinRmServer, DryRunLeavesTheTwinWhereItIs) {
  auto twin = make_twin();
  TwinRmServer server(twin);
  hw::Backend backend = hw::realman::make_real_backend(real_options(server, false), hooks());
  const Eigen::VectorXd q0 = backend.arm->joint_state().position_rad;
  Eigen::VectorXd target = q0;
  target[0] += 0.3;
  backend.arm->move_to_joints(target, 0.5);
  backend.gripper->close(10.0);
  const Eigen::VectorXd q_twin = server.with_twin([](Twin& t) { return t.arm_position(); });
  EXPECT_LT((q_twin - q0).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_NEAR(server.with_twin([](Twin& t) { return t.gripper_width_m(); }), 0.08, 0.002);
  for (const auto& name : server.emulator().received_names())
    EXPECT_FALSE(hw::realman::is_motion_command(name)) << name;
}

// Faults of the emulator mid-stream, with the twin behind it: the client stops the arm, and
// the stop reaches the twin (its position reference is where the arm was stopped, not the
// last streamed target), the twin holds, and no motion command follows. (The client's side
// of each fault is covered against the kinematic fake in tests/hardware/realman/realman_arm_test.cc.)
struct TwinFault {
  const char* name;
  hw::realman::EmulatorFault fault;
  const char* expected_reason;
};

void PrintTo(const TwinFault& fault, std::ostream* out) { *out << fault.name; }

class TwinRmServerFault : public ::testing::TestWithParam<TwinFault> {};

TEST_P(TwinRmServerFault, StopsTheTwinReportsAndNoMotionFollows) {
  auto twin = make_twin();
  TwinRmServer server(twin);
  hw::BackendOptions options = real_options(server, true);
  options.config.set("realman.reply_timeout_s=0.3");
  options.config.set("realman.stop_timeout_s=0.5");
  hw::Backend backend = hw::realman::make_real_backend(options, hooks());
  Eigen::VectorXd q = backend.arm->joint_state().position_rad;
  server.emulator().set_fault({GetParam().fault, 6, 4097});
  std::string message;
  int streamed = 0;
  try {
    for (int k = 0; k < 12; ++k) {
      q[1] += 0.008;
      backend.arm->stream_joint_target(q);
      ++streamed;
    }
    FAIL() << "the fault did not surface";
  } catch (const hw::realman::RealmanFault& e) {
    message = e.what();
  }
  EXPECT_EQ(streamed, 6);
  EXPECT_NE(message.find(GetParam().expected_reason), std::string::npos) << message;
  EXPECT_NE(message.find("no further motion command"), std::string::npos) << message;

  ASSERT_TRUE(server.emulator().wait_for_command("set_arm_stop", 1.0));
  const auto names = server.emulator().received_names();
  const auto stop = std::find(names.begin(), names.end(), "set_arm_stop");
  for (auto it = stop; it != names.end(); ++it)
    EXPECT_FALSE(hw::realman::is_motion_command(*it)) << *it;
  EXPECT_THROW(backend.arm->move_to_joints(q, 0.5), hw::realman::RealmanFault);
  EXPECT_THROW(backend.gripper->close(10.0), hw::realman::RealmanFault);
  EXPECT_EQ(server.emulator().received_names().size(), names.size());

  // The twin was stopped where it was: reference = measured joints, and it stays there.
  const auto [lag, drift] = server.with_twin([](Twin& t) {
    const Eigen::VectorXd before = t.arm_position();
    const double lag = (t.save_state().arm_reference - before).cwiseAbs().maxCoeff();
    t.advance(0.2);
    return std::pair{lag, (t.arm_position() - before).cwiseAbs().maxCoeff()};
  });
  EXPECT_LT(lag, 1e-9);
  EXPECT_LT(drift, 2e-3);
}

INSTANTIATE_TEST_SUITE_P(
    Faults, TwinRmServerFault,
    ::testing::Values(
        TwinFault{"stop_answering", hw::realman::EmulatorFault::stop_answering, "reply timeout"},
        TwinFault{"close_connection", hw::realman::EmulatorFault::close_connection,
                  "connection lost"},
        TwinFault{"malformed_json", hw::realman::EmulatorFault::malformed_json, "malformed JSON"},
        TwinFault{"arm_error", hw::realman::EmulatorFault::arm_error, "arm_err=4097"}),
    [](const auto& info) { return std::string(info.param.name); });

// Streams the tcp along a straight line (quintic timing) through the real client, solving
// the IK on the twin's model each period (test-only knowledge of the scene).
Eigen::VectorXd stream_line(hw::Arm& arm, testing::TwinIk& ik, Eigen::VectorXd q,
                            const core::Pose& T_to, double duration_s) {
  const core::Pose T_from = ik.fk(q);
  const int steps = static_cast<int>(std::lround(duration_s / arm.stream_period_s()));
  for (int k = 1; k <= steps; ++k) {
    const double tau = static_cast<double>(k) / steps;
    const double s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
    q = ik.solve_or_fail(core::interpolate(T_from, T_to, s), q);
    arm.stream_joint_target(q);
  }
  return q;
}

TEST(TwinRmServer, RealBackendGraspsAndLiftsTheLidThroughTheGripperMessages) {
  auto twin = make_twin();
  TwinRmServer server(twin);
  hw::Backend backend = hw::realman::make_real_backend(real_options(server, true), hooks());
  testing::TwinIk ik(*twin);  // its own mjData on the twin's (immutable) model
  const core::Pose T_lid = server.with_twin([](Twin& t) { return t.object_pose("lid"); });
  Eigen::VectorXd q = backend.arm->joint_state().position_rad;
  const double yaw =
      testing::closest_angle(testing::yaw_of(T_lid), M_PI / 2, testing::yaw_of(ik.fk(q)));
  const Eigen::Vector3d knob =
      T_lid.translation() + Eigen::Vector3d(0, 0, LiftingGeometry::kLidThickness + 0.02);

  // movej above the knob, stream down, pick (set_gripper_pick_on), stream up and hold.
  q = ik.solve_or_fail(testing::top_down(knob + Eigen::Vector3d(0, 0, 0.08), yaw), q);
  backend.arm->move_to_joints(q, 0.5);
  q = stream_line(*backend.arm, ik, q, testing::top_down(knob, yaw), 1.6);
  backend.gripper->close(testing::kGripForceN);
  EXPECT_TRUE(backend.gripper->holding_object());
  EXPECT_TRUE(server.with_twin([](Twin& t) { return t.gripper_holding(); }));
  q = stream_line(*backend.arm, ik, q, testing::top_down(knob + Eigen::Vector3d(0, 0, 0.13), yaw),
                  2.6);
  for (int k = 0; k < 80; ++k) backend.arm->stream_joint_target(q);  // hold 1.6 s

  // The lid came up with the gripper and the twin's task check passes.
  const double lift = server.with_twin([](Twin& t) {
    return t.object_pose("lid").translation().z();
  }) - T_lid.translation().z();
  EXPECT_GT(lift, 0.1);
  EXPECT_TRUE(server.with_twin([](Twin& t) { return t.gripper_holding(); }));
  const TaskOutcome outcome = server.with_twin([](Twin& t) { return t.task_outcome(); });
  EXPECT_TRUE(outcome.success) << outcome.summary;
  const auto names = server.emulator().received_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "set_gripper_pick_on"), names.end());
  EXPECT_TRUE(server.emulator().violations().empty());
}

TEST(TwinRmServer, NetcamFramesEqualTheTwinsObservation) {
  auto twin = make_twin();
  TwinRmServer server(twin);
  hw::netcam::NetcamClientOptions client = query_client(server);
  hw::netcam::NetcamCamera camera(client);
  const core::SceneBundle observation = server.with_twin([](Twin& t) { return t.observation(); });
  EXPECT_EQ(camera.intrinsics().width, observation.intrinsics.width);
  EXPECT_EQ(camera.intrinsics().height, observation.intrinsics.height);
  EXPECT_DOUBLE_EQ(camera.intrinsics().fx, observation.intrinsics.fx);
  EXPECT_DOUBLE_EQ(camera.intrinsics().fy, observation.intrinsics.fy);
  EXPECT_DOUBLE_EQ(camera.intrinsics().cx, observation.intrinsics.cx);
  EXPECT_DOUBLE_EQ(camera.intrinsics().cy, observation.intrinsics.cy);
  EXPECT_TRUE(camera.T_base_camera().isApprox(observation.T_base_camera, 1e-12));
  const hw::RgbdFrame frame = camera.capture();
  ASSERT_EQ(frame.rgb.size(), observation.rgb.size());
  ASSERT_EQ(frame.depth_m.type(), CV_32F);
  EXPECT_EQ(cv::norm(frame.rgb, observation.rgb, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(frame.depth_m, observation.depth_m, cv::NORM_INF), 0.0);
  EXPECT_DOUBLE_EQ(frame.stamp_s, server.with_twin([](Twin& t) { return t.time_s(); }));
  // The table and the scene fill most of the view (noiseless: no holes).
  EXPECT_GT(cv::countNonZero(frame.depth_m > 0.2f), static_cast<int>(frame.depth_m.total() / 2));
}

}  // namespace
}  // namespace gv2r::sim
