#include "hardware/netcam/netcam_server.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "hardware/netcam/netcam_camera.hpp"
#include "hardware/realman/real_backend.hpp"
#include "tests/hardware/realman_test_support.hpp"

namespace gv2r::hw::netcam {
namespace {

// A camera with a fixed 16x12 frame whose stamp counts the captures.
class CountingCamera : public RgbdCamera {
 public:
  RgbdFrame capture() override {
    RgbdFrame frame;
    frame.stamp_s = ++captures;
    frame.rgb = cv::Mat(12, 16, CV_8UC3, cv::Scalar(10, 20, 30));
    frame.depth_m = cv::Mat(12, 16, CV_32F, cv::Scalar(0.75));
    frame.depth_m.at<float>(3, 4) = 0.0f;
    return frame;
  }
  core::Intrinsics intrinsics() const override {
    core::Intrinsics K;
    K.width = 16;
    K.height = 12;
    K.fx = K.fy = 20.0;
    K.cx = 7.5;
    K.cy = 5.5;
    return K;
  }
  core::Pose T_base_camera() const override {
    return core::make_pose({0.5, 0.0, 0.4}, Eigen::Vector3d(1, 0, 0), 2.0);
  }
  int captures = 0;
};

NetcamClientOptions client_for(int port) {
  NetcamClientOptions options;
  options.port = port;
  options.connect_timeout_s = 1.0;
  options.reply_timeout_s = 2.0;
  return options;
}

TEST(NetcamServer, ServesIntrinsicsPoseAndFramesToTheClientCamera) {
  CountingCamera source;
  NetcamServer server(source);
  NetcamCamera camera(client_for(server.port()));
  EXPECT_EQ(camera.intrinsics().width, 16);
  EXPECT_DOUBLE_EQ(camera.intrinsics().cx, 7.5);
  EXPECT_TRUE(camera.T_base_camera().isApprox(source.T_base_camera(), 1e-12));
  for (int k = 1; k <= 3; ++k) {
    const RgbdFrame frame = camera.capture();
    EXPECT_DOUBLE_EQ(frame.stamp_s, k);
    EXPECT_EQ(frame.rgb.at<cv::Vec3b>(11, 15), cv::Vec3b(10, 20, 30));
    EXPECT_FLOAT_EQ(frame.depth_m.at<float>(0, 0), 0.75f);
    EXPECT_FLOAT_EQ(frame.depth_m.at<float>(3, 4), 0.0f);
  }
  EXPECT_EQ(server.received_names(), (std::vector<std::string>{"get_camera_info", "capture_frame",
                                                               "capture_frame", "capture_frame"}));
}

TEST(NetcamServer, AnswersRegisteredQueriesAndReportsUnknownOnesAsErrors) {
  CountingCamera source;
  NetcamServerOptions options;
  options.queries["get_answer"] = [](const Json& request) {
    return OrderedJson{{"command", "get_answer"}, {"value", request.value("x", 0) * 2}};
  };
  options.queries["get_broken"] = [](const Json&) -> OrderedJson {
    throw std::runtime_error("no such state");
  };
  NetcamServer server(source, options);
  // A camera keeps its connection open meanwhile: clients are served concurrently.
  NetcamCamera open_camera(client_for(server.port()));
  const Json reply =
      netcam_query(client_for(server.port()), {{"command", "get_answer"}, {"x", 21}});
  EXPECT_EQ(reply["value"], 42);
  try {
    netcam_query(client_for(server.port()), request("get_nothing"));
    FAIL() << "expected NetcamError";
  } catch (const NetcamError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown command 'get_nothing'"), std::string::npos)
        << e.what();
  }
  try {
    netcam_query(client_for(server.port()), request("get_broken"));
    FAIL() << "expected NetcamError";
  } catch (const NetcamError& e) {
    EXPECT_NE(std::string(e.what()).find("no such state"), std::string::npos) << e.what();
  }
  EXPECT_EQ(open_camera.capture().rgb.cols, 16);
}

TEST(NetcamServer, RefusesNonLoopbackAddressesAndBuiltInNames) {
  CountingCamera source;
  NetcamServerOptions options;
  options.bind_address = "0.0.0.0";
  EXPECT_THROW(NetcamServer(source, options), core::InputError);
  options.bind_address = "127.0.0.1";
  options.queries["capture_frame"] = [](const Json&) { return OrderedJson::object(); };
  EXPECT_THROW(NetcamServer(source, options), core::InputError);
}

TEST(NetcamServer, ClientReportsAnUnreachableServerNamingHostAndPort) {
  int port = 0;
  {
    realman::LoopbackListener probe("127.0.0.1", 0);
    port = probe.port();
  }
  try {
    NetcamCamera camera(client_for(port));
    FAIL() << "expected NetcamError";
  } catch (const NetcamError& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(port)), std::string::npos)
        << e.what();
  }
}

TEST(NetcamServer, RealBackendCameraSimUsesTheFrameServer) {
  realman::testing::EmulatedRobot robot;
  CountingCamera source;
  NetcamServer server(source);
  BackendOptions options;
  options.values = {{"robot_host", "127.0.0.1"},
                    {"robot_port", std::to_string(robot.emulator.port())},
                    {"camera", "sim"},
                    {"camera_port", std::to_string(server.port())}};
  options.config.set("realman.connect_timeout_s=0.5");
  Backend backend = realman::make_real_backend(
      options, {realman::testing::linear_fake_fk, [](const std::string&) {}});
  ASSERT_TRUE(backend.camera);
  EXPECT_EQ(backend.camera->intrinsics().height, 12);
  EXPECT_EQ(backend.camera->capture().rgb.cols, 16);

  // Without camera_port, the camera is looked for at robot_port + netcam.port_offset.
  options.values.erase("camera_port");
  options.config.set("netcam.port_offset=" + std::to_string(server.port() - robot.emulator.port()));
  Backend relative = realman::make_real_backend(options, {});
  EXPECT_EQ(relative.camera->intrinsics().width, 16);

  options.values["camera_port"] = "0";
  try {
    realman::make_real_backend(options, {});
    FAIL() << "expected InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--camera-port 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gv2r::hw::netcam
