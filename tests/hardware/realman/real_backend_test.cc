#include "hardware/realman/real_backend.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "hardware/realman/loopback_listener.hpp"
#include "hardware/replay/replay_camera.hpp"
#include "tests/hardware/realman_test_support.hpp"
#include "tests/common/shared_data.hpp"

namespace gv2r::hw::realman {
namespace {

using testing::EmulatedRobot;
using testing::LogCapture;

const std::string kRealScene =
    (std::filesystem::path(GV2R_SHARED_DATA_DIR) / "rigvid-wateringcan" / "scene").string();

BackendOptions options_for(int port, const std::string& execute) {
  BackendOptions options;
  options.values = {{"robot_host", "127.0.0.1"},
                    {"robot_port", std::to_string(port)},
                    {"execute", execute},
                    {"camera", "replay"},
                    {"replay", kRealScene}};
  options.config.set("realman.reply_timeout_s=0.3");
  options.config.set("realman.stop_timeout_s=0.3");
  options.config.set("realman.connect_timeout_s=0.5");
  options.config.set("realman.motion_timeout_s=0.5");
  options.config.set("realman.stream_period_s=0.005");
  options.config.set("realman.workspace_min_m=[-0.3,-0.3,0.2]");
  options.config.set("realman.workspace_max_m=[0.3,0.3,0.8]");
  return options;
}

std::string error_of(const BackendOptions& options, const RealBackendHooks& hooks = {}) {
  try {
    make_real_backend(options, hooks);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RealBackend, DryRunBackendReadsStateAndSendsNoMotion) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  EmulatedRobot robot;
  LogCapture log;
  Backend backend = make_real_backend(options_for(robot.emulator.port(), "false"),
                                      {testing::linear_fake_fk, log.sink()});
  ASSERT_TRUE(backend.camera && backend.arm && backend.gripper);
  EXPECT_NEAR(backend.camera->intrinsics().fx, 748.421326, 1e-6);
  EXPECT_EQ(backend.arm->dof(), 7);
  EXPECT_DOUBLE_EQ(backend.arm->stream_period_s(), 0.005);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[0] = 0.2;
  backend.arm->move_to_joints(q, 0.5);
  backend.gripper->close(10.0);
  EXPECT_NEAR(backend.gripper->width_m(), 0.08, 1e-9);
  EXPECT_TRUE(robot.motion_names().empty());
  EXPECT_TRUE(log.contains("dry run"));
}

TEST(RealBackend, ExecuteMovesTheArmAndSharesOneConnection) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  EmulatedRobot robot;
  Backend backend = make_real_backend(options_for(robot.emulator.port(), "true"),
                                      {testing::linear_fake_fk, [](const std::string&) {}});
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[0] = 0.2;
  backend.arm->move_to_joints(q, 0.5);
  backend.gripper->open();
  EXPECT_EQ(robot.motion_names(), (std::vector<std::string>{"movej", "set_gripper_release"}));
  EXPECT_NEAR(robot.arm.position_rad()[0], 0.2, 1e-5);
  EXPECT_EQ(robot.emulator.connections(), 1);
}

TEST(RealBackend, ExecuteWithoutForwardKinematicsIsRefused) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  EmulatedRobot robot;
  EXPECT_NE(error_of(options_for(robot.emulator.port(), "true")).find("--execute: refused"),
            std::string::npos);
  EXPECT_TRUE(robot.names().empty());
}

TEST(RealBackend, BadOptionsAreInputErrorsNamingTheOption) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  EmulatedRobot robot;
  BackendOptions options = options_for(robot.emulator.port(), "false");
  options.values["execute"] = "maybe";
  EXPECT_NE(error_of(options).find("--execute maybe"), std::string::npos);
  options = options_for(robot.emulator.port(), "false");
  options.values["robot_port"] = "80x";
  EXPECT_NE(error_of(options).find("--robot-port 80x"), std::string::npos);
  options = options_for(robot.emulator.port(), "false");
  options.values["camera"] = "kinect";
  const std::string camera_error = error_of(options);
  EXPECT_NE(camera_error.find("--camera kinect"), std::string::npos) << camera_error;
  EXPECT_NE(camera_error.find("replay"), std::string::npos) << camera_error;
  options = options_for(robot.emulator.port(), "false");
  options.values.erase("replay");
  EXPECT_NE(error_of(options).find("--camera replay: needs"), std::string::npos);
  options = options_for(robot.emulator.port(), "false");
  options.values["calibration"] = "/nonexistent/calibration.json";
  EXPECT_NE(error_of(options).find("/nonexistent/calibration.json"), std::string::npos);
}

TEST(RealBackend, UnreachableControllerNamesHostAndPort) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  int port = 0;
  {
    LoopbackListener listener("127.0.0.1", 0);
    port = listener.port();
  }
  const std::string error = error_of(options_for(port, "false"));
  EXPECT_NE(error.find("--robot-host 127.0.0.1 --robot-port " + std::to_string(port)),
            std::string::npos)
      << error;
}

TEST(RealBackend, RegisteredFactoryAndExtraCameras) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  EmulatedRobot robot;
  register_real_backend({testing::linear_fake_fk, [](const std::string&) {}});
  const auto names = backend_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "real"), names.end());
  bool built = false;
  register_real_camera("test_camera", [&](const BackendOptions& options) {
    built = true;
    return std::make_unique<replay::ReplayCamera>(options.get("replay"));
  });
  BackendOptions options = options_for(robot.emulator.port(), "false");
  options.values["camera"] = "test_camera";
  Backend backend = make_backend("real", options);
  EXPECT_TRUE(built);
  EXPECT_EQ(backend.camera->intrinsics().width, 1280);
}

}  // namespace
}  // namespace gv2r::hw::realman
