// `genvid2robot sim serve-rm` as a process: it prints its ports, the real backend drives the
// twin behind it over 127.0.0.1 (RealMan JSON + netcam camera), SIGTERM stops it with a
// summary, and bad input is exit code 2 with one line.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/kinematics/kinematic_chain.hpp"
#include "hardware/netcam/netcam_camera.hpp"
#include "hardware/realman/json_framer.hpp"
#include "hardware/realman/loopback_listener.hpp"
#include "hardware/realman/real_backend.hpp"
#include "hardware/realman/rm_protocol.hpp"
#include "hardware/realman/tcp_connection.hpp"
#include "serve_process.hpp"
#include "sim/serve/twin_rm_server.hpp"

namespace gv2r::sim {
namespace {

const std::vector<std::string> kSmallImages = {"--set", "sim.image_width=160", "--set",
                                               "sim.image_height=120"};

std::vector<std::string> with_small_images(std::vector<std::string> arguments) {
  arguments.insert(arguments.end(), kSmallImages.begin(), kSmallImages.end());
  return arguments;
}

TEST(ServeRmCli, RealBackendDrivesTheServedTwinAndSigtermStopsIt) {
  ServeProcess serve(with_small_images(
      {"sim", "serve-rm", "--task", "lifting", "--seed", "3", "--port", "0", "--timeout", "60"}));
  const std::string ready = serve.line();
  std::smatch ports;
  ASSERT_TRUE(std::regex_search(
      ready, ports,
      std::regex(
          "RealMan JSON on 127\\.0\\.0\\.1:(\\d+), camera frames .* on 127\\.0\\.0\\.1:(\\d+)")))
      << ready;
  const int rm_port = std::stoi(ports[1]);
  const int camera_port = std::stoi(ports[2]);
  EXPECT_EQ(camera_port, rm_port + 1);  // netcam.port_offset

  static const auto chain =
      core::KinematicChain::from_urdf_file(core::KinematicChain::default_urdf_path());
  hw::BackendOptions options;
  options.values = {{"robot_host", "127.0.0.1"},
                    {"robot_port", std::to_string(rm_port)},
                    {"execute", "true"},
                    {"camera", "sim"}};
  hw::Backend backend = hw::realman::make_real_backend(
      options, {[](const Eigen::VectorXd& q) { return chain.fk(q); }, [](const std::string&) {}});
  EXPECT_EQ(backend.camera->intrinsics().width, 160);
  EXPECT_EQ(backend.camera->capture().depth_m.rows, 120);

  Eigen::VectorXd target = backend.arm->joint_state().position_rad;
  target[0] += 0.15;
  target[3] -= 0.1;
  backend.arm->move_to_joints(target, 0.5);
  hw::netcam::NetcamClientOptions query;
  query.port = camera_port;
  const auto state = hw::netcam::netcam_query(query, hw::netcam::request(kGetTwinState));
  for (int i = 0; i < 7; ++i)
    EXPECT_NEAR(state["arm_joints_rad"][i].get<double>(), target[i], 0.01) << "joint " << i;
  backend.gripper->close(10.0);
  EXPECT_FALSE(backend.gripper->holding_object());

  serve.terminate();
  const std::string summary = serve.rest();
  EXPECT_EQ(serve.wait(), 0) << summary;
  EXPECT_NE(summary.find("serve-rm: stopped after"), std::string::npos) << summary;
  EXPECT_NE(summary.find("task: task not achieved"), std::string::npos) << summary;
}

// One request on a fresh connection and its first reply line.
std::string exchange(int port, const std::string& request) {
  auto connection = hw::realman::TcpConnection::connect("127.0.0.1", port, 2.0);
  connection.send_all(request + "\r\n", 2.0);
  std::string reply;
  while (reply.find('\n') == std::string::npos) {
    auto received = connection.receive_some(5.0);
    if (received.status != hw::realman::TcpConnection::ReceiveStatus::data) break;
    reply += received.bytes;
  }
  return reply.substr(0, reply.find('\n'));
}

TEST(ServeRmCli, MalformedNumbersGetAnErrorReplyAndNeverAbortTheServer) {
  ServeProcess serve(with_small_images(
      {"sim", "serve-rm", "--task", "lifting", "--seed", "3", "--port", "0", "--timeout", "60"}));
  const std::string ready = serve.line();
  std::smatch ports;
  ASSERT_TRUE(std::regex_search(ready, ports,
                                std::regex("RealMan JSON on 127\\.0\\.0\\.1:(\\d+), camera "
                                           "frames .* on 127\\.0\\.0\\.1:(\\d+)")))
      << ready;
  const int rm_port = std::stoi(ports[1]);
  const int camera_port = std::stoi(ports[2]);
  const auto rm_reply =
      nlohmann::json::parse(exchange(rm_port, R"({"command":"get_current_arm_state","x":1e999})"));
  EXPECT_EQ(rm_reply["receive_state"], false) << rm_reply.dump();
  EXPECT_NE(rm_reply["error"].get<std::string>().find("number overflow"), std::string::npos);
  const auto camera_reply =
      nlohmann::json::parse(exchange(camera_port, R"({"command":"get_camera_info","x":1e999})"));
  EXPECT_TRUE(camera_reply.contains("error")) << camera_reply.dump();
  // Both ports still serve.
  const auto state =
      nlohmann::json::parse(exchange(rm_port, R"({"command":"get_current_arm_state"})"));
  EXPECT_EQ(state["state"], "current_arm_state") << state.dump();
  EXPECT_EQ(nlohmann::json::parse(exchange(camera_port, R"({"command":"get_camera_info"})"))
                .value("width", 0),
            160);
  serve.terminate();
  const std::string summary = serve.rest();
  EXPECT_EQ(serve.wait(), 0) << summary;
}

TEST(ServeRmCli, BadPortIsExitTwoWithOneLine) {
  for (const auto& [port, message] : std::vector<std::pair<std::string, std::string>>{
           {"70000", "--port 70000"}, {"-5", "--port -5"}}) {
    ServeProcess serve(with_small_images({"sim", "serve-rm", "--task", "lifting", "--port", port}));
    const std::string output = serve.rest();
    EXPECT_EQ(serve.wait(), 2) << output;
    EXPECT_NE(output.find(message), std::string::npos) << output;
    EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << output;
  }
}

// The delivery scene at 320x240 for the real-backend runs: `sim videogen` writes O0, five
// candidates and their verdicts into <out>/files, then `sim serve-rm` serves the twin; the
// RealMan and camera ports come from the server's first line.
struct ServedDelivery {
  std::optional<ServeProcess> serve;
  std::string rm_port, camera_port;
};

void serve_delivery(const std::string& out, ServedDelivery& served) {
  const std::vector<std::string> scene = {"--task", "delivery",
                                          "--seed", "1",
                                          "--set",  "sim.image_width=320",
                                          "--set",  "sim.image_height=240"};
  auto with_scene = [&](std::vector<std::string> a) {
    a.insert(a.end(), scene.begin(), scene.end());
    return a;
  };
  ServeProcess videogen(with_scene(
      {"sim", "videogen", "--count", "5", "--out", out + "/files", "--set", "videogen.frames=40"}));
  const std::string videogen_output = videogen.rest();
  ASSERT_EQ(videogen.wait(), 0) << videogen_output;
  served.serve.emplace(with_scene({"sim", "serve-rm", "--port", "0", "--timeout", "120"}));
  const std::string ready = served.serve->line();
  std::smatch ports;
  ASSERT_TRUE(std::regex_search(ready, ports,
                                std::regex("RealMan JSON on 127\\.0\\.0\\.1:(\\d+), camera "
                                           "frames .* on 127\\.0\\.0\\.1:(\\d+)")))
      << ready;
  served.rm_port = ports[1].str();
  served.camera_port = ports[2].str();
}

// `run --backend real --execute` of those files against the controller at `robot_port` (and the
// camera at `camera_port` unless empty). The client-side guard box only has to admit this
// task's plan: placing the head on the tray takes the TCP to within millimetres of the table
// plane, how close depending on where along the handle the grasp is (lowest TCP height -1.2 mm
// with the current grasp, +2.2 mm with one 27 mm from it).
std::vector<std::string> run_real_arguments(const std::string& out, const std::string& robot_port,
                                            const std::string& camera_port, bool execute = true) {
  std::vector<std::string> a = {"run",      "--task",       "delivery",  "--backend",
                                "real",     "--robot-host", "127.0.0.1", "--robot-port",
                                robot_port, "--camera",     "sim"};
  if (!camera_port.empty()) a.insert(a.end(), {"--camera-port", camera_port});
  // At 320x240 the twin's small objects leave the pose of most frames beyond verify.pose_gate's
  // rule (1 deg / 5 mm at one sigma); the real path's mechanics are what is
  // tested.
  a.insert(a.end(), {"--set", "verify.pose_gate=false"});
  a.insert(a.end(),
           {"--scene", out + "/files/observation", "--candidates", out + "/files/candidates",
            "--verdicts", out + "/files/verdicts", "--no-video", "--out", out + "/run", "--set",
            "realman.workspace_min_m=[-0.75,-0.75,-0.01]"});
  if (execute) a.push_back("--execute");
  return a;
}

// `run --backend real` against the twin served on 127.0.0.1 (RealMan
// JSON + the twin's camera) achieves the task, judged from the served twin's physics state
// (evaluation-only query), as `run --backend sim` does. O0, the candidates and the VLM-style
// verdicts come from files, as they would from SAM, the video model and the VLM.
TEST(ServeRmCli, RunBackendRealAgainstTheServedTwinAchievesTheTask) {
  const std::string out =
      std::string(GV2R_TEST_OUTPUT_DIR) + "/run_real_" + std::to_string(getpid());
  ServedDelivery served;
  ASSERT_NO_FATAL_FAILURE(serve_delivery(out, served));
  ServeProcess& serve = *served.serve;
  ServeProcess run(run_real_arguments(out, served.rm_port, ""));
  const std::string run_output = run.rest();
  EXPECT_EQ(run.wait(), 0) << run_output;
  EXPECT_NE(run_output.find("outcome: SUCCESS"), std::string::npos) << run_output;

  hw::netcam::NetcamClientOptions query;
  query.port = std::stoi(served.camera_port);
  const auto outcome =
      hw::netcam::netcam_query(query, {{"command", kGetTaskOutcome}, {"settle_s", 0.5}});
  EXPECT_TRUE(outcome["success"].get<bool>()) << outcome.dump();
  serve.terminate();
  const std::string summary = serve.rest();
  EXPECT_EQ(serve.wait(), 0) << summary;
}

// The twin's arm joints and gripper width (ground truth, evaluation-only query).
std::vector<double> twin_arm_and_gripper(const std::string& camera_port) {
  hw::netcam::NetcamClientOptions query;
  query.port = std::stoi(camera_port);
  const auto state = hw::netcam::netcam_query(query, hw::netcam::request(kGetTwinState));
  std::vector<double> values = state["arm_joints_rad"].get<std::vector<double>>();
  values.push_back(state["gripper_width_m"].get<double>());
  return values;
}

// Without --execute the execution is rehearsed through the client: every motion command is
// checked and logged as not sent, in order with its time, the run ends with the count and
// exit 0, and the served twin has not moved.
TEST(ServeRmCli, RunBackendRealDryRunChecksEveryCommandAndSendsNone) {
  const std::string out =
      std::string(GV2R_TEST_OUTPUT_DIR) + "/run_real_dry_" + std::to_string(getpid());
  ServedDelivery served;
  ASSERT_NO_FATAL_FAILURE(serve_delivery(out, served));
  const std::vector<double> before = twin_arm_and_gripper(served.camera_port);
  ServeProcess run(run_real_arguments(out, served.rm_port, "", false));
  const std::string output = run.rest();
  EXPECT_EQ(run.wait(), 0) << output;
  std::smatch counts;
  ASSERT_TRUE(std::regex_search(
      output, counts, std::regex("dry run: (\\d+) commands checked, 0 sent, plan within limits")))
      << output;
  const int checked = std::stoi(counts[1]);
  EXPECT_GT(checked, 50) << output;  // the approach, the gripper and every streamed target
  const auto logged = [&](const std::string& text) {
    std::size_t n = 0;
    for (std::size_t at = output.find(text); at != std::string::npos;
         at = output.find(text, at + 1))
      ++n;
    return n;
  };
  EXPECT_EQ(logged("[dry-run] not sent: "), static_cast<std::size_t>(checked));
  EXPECT_NE(output.find("[dry-run] not sent: {\"command\":\"movej\""), std::string::npos);
  EXPECT_NE(output.find("(at +0.000 s)"), std::string::npos) << output;
  const std::vector<double> after = twin_arm_and_gripper(served.camera_port);
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < after.size(); ++i) EXPECT_NEAR(after[i], before[i], 1e-6) << i;
  served.serve->terminate();
  served.serve->wait();
}

// A workspace box the plan leaves (its top 5 cm above the base): the dry run names the refused
// command and exits 3.
TEST(ServeRmCli, RunBackendRealDryRunReportsViolationsAndExitsThree) {
  const std::string out =
      std::string(GV2R_TEST_OUTPUT_DIR) + "/run_real_dry_violation_" + std::to_string(getpid());
  ServedDelivery served;
  ASSERT_NO_FATAL_FAILURE(serve_delivery(out, served));
  std::vector<std::string> arguments = run_real_arguments(out, served.rm_port, "", false);
  arguments.insert(arguments.end(), {"--set", "realman.workspace_max_m=[0.75,0.75,0.05]"});
  ServeProcess run(arguments);
  const std::string output = run.rest();
  EXPECT_EQ(run.wait(), 3) << output;
  EXPECT_TRUE(std::regex_search(
      output, std::regex("dry run: \\d+ commands checked, 0 sent, 1 violation of the limits")))
      << output;
  EXPECT_NE(output.find("\n  movej: "), std::string::npos) << output;
  EXPECT_NE(output.find("outside the workspace box"), std::string::npos) << output;
  EXPECT_EQ(output.find("plan within limits"), std::string::npos) << output;
  served.serve->terminate();
  served.serve->wait();
}

// Forwards one client's RealMan JSON connection to the served twin and, after `after_canfd`
// movej_canfd commands, replaces the next joint_state reply by one with a joint of 1e999.
class GarblingProxy {
 public:
  GarblingProxy(int upstream_port, int after_canfd)
      : listener_("127.0.0.1", 0),
        thread_([this, upstream_port, after_canfd] { run(upstream_port, after_canfd); }) {}
  ~GarblingProxy() {
    stopping_ = true;
    thread_.join();
  }
  int port() const { return listener_.port(); }
  bool garbled() const { return garbled_; }
  /// Commands the client sent after the garbled reply.
  std::vector<std::string> commands_after() const {
    std::lock_guard lock(mutex_);
    return after_;
  }

 private:
  void run(int upstream_port, int after_canfd) {
    try {
      std::optional<hw::realman::TcpConnection> client;
      while (!stopping_ && !client) client = listener_.accept(0.05);
      if (!client) return;
      auto server = hw::realman::TcpConnection::connect("127.0.0.1", upstream_port, 2.0);
      hw::realman::JsonFramer from_client, from_server;
      int canfd = 0;
      while (!stopping_ && client->is_open() && server.is_open()) {
        if (!pump(*client, from_client, [&](const std::string& text) {
              const std::string name = hw::realman::command_of(nlohmann::json::parse(text));
              if (name == "movej_canfd") ++canfd;
              if (garbled_) {
                std::lock_guard lock(mutex_);
                after_.push_back(name);
              }
              server.send_all(text + "\r\n", 1.0);
            }))
          break;
        if (!pump(server, from_server, [&](const std::string& text) {
              const bool garble = !garbled_ && canfd >= after_canfd &&
                                  hw::realman::is_joint_state(nlohmann::json::parse(text));
              garbled_ = garbled_ || garble;
              const std::string garbled =
                  R"({"state":"joint_state","joint":[1e999,0,0,0,0,0,0],"arm_err":0})";
              client->send_all((garble ? garbled : text) + "\r\n", 1.0);
            }))
          break;
      }
    } catch (const std::exception&) {
      // The test sees what arrived before (the proxy only ends its own connections).
    }
  }
  // Reads what is there and hands on each complete message; false when `from` closed.
  template <typename Forward>
  static bool pump(hw::realman::TcpConnection& from, hw::realman::JsonFramer& framer,
                   const Forward& forward) {
    auto received = from.receive_some(0.002);
    if (received.status == hw::realman::TcpConnection::ReceiveStatus::closed) return false;
    if (received.status == hw::realman::TcpConnection::ReceiveStatus::data)
      framer.feed(received.bytes);
    while (auto text = framer.next()) forward(*text);
    return true;
  }

  hw::realman::LoopbackListener listener_;
  std::atomic<bool> stopping_{false};
  std::atomic<bool> garbled_{false};
  mutable std::mutex mutex_;
  std::vector<std::string> after_;
  std::thread thread_;
};

// A reply with a joint of 1e999 in the middle of the real backend's streaming: the client
// stops the arm (set_arm_stop reaches the controller, no motion command follows), says the
// stop was acknowledged and the process exits 4, the hardware-fault code.
TEST(ServeRmCli, RunBackendRealStopsTheArmAndExitsFourOnAGarbledReply) {
  const std::string out =
      std::string(GV2R_TEST_OUTPUT_DIR) + "/run_real_fault_" + std::to_string(getpid());
  ServedDelivery served;
  ASSERT_NO_FATAL_FAILURE(serve_delivery(out, served));
  ServeProcess& serve = *served.serve;
  GarblingProxy proxy(std::stoi(served.rm_port), 10);
  ServeProcess run(run_real_arguments(out, std::to_string(proxy.port()), served.camera_port));
  const std::string output = run.rest();
  EXPECT_EQ(run.wait(), 4) << output;
  ASSERT_TRUE(proxy.garbled()) << output;
  EXPECT_NE(output.find("genvid2robot: hardware fault: movej_canfd: malformed JSON from the "
                        "controller"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("number overflow parsing '1e999'"), std::string::npos) << output;
  EXPECT_NE(output.find("stop after the fault: arm stopped (set_arm_stop acknowledged)"),
            std::string::npos)
      << output;
  const auto after = proxy.commands_after();
  ASSERT_FALSE(after.empty());
  EXPECT_EQ(after.front(), "set_arm_stop");
  for (const auto& name : after) EXPECT_FALSE(hw::realman::is_motion_command(name)) << name;
  serve.terminate();
  const std::string summary = serve.rest();
  EXPECT_EQ(serve.wait(), 0) << summary;
}

}  // namespace
}  // namespace gv2r::sim
