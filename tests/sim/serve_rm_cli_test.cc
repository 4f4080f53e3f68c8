// `genvid2robot sim serve-rm` as a process: it prints its ports, the real backend drives the
// twin behind it over 127.0.0.1 (RealMan JSON + netcam camera), SIGTERM stops it with a
// summary, and bad input is exit code 2 with one line.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <regex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/kinematics/kinematic_chain.hpp"
#include "hardware/netcam/netcam_camera.hpp"
#include "hardware/realman/real_backend.hpp"
#include "sim/serve/twin_rm_server.hpp"

namespace gv2r::sim {
namespace {

// The CLI as a child process with its stdout and stderr on one pipe.
class ServeProcess {
 public:
  explicit ServeProcess(const std::vector<std::string>& arguments) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fds[1], STDOUT_FILENO);
      ::dup2(fds[1], STDERR_FILENO);
      ::close(fds[0]);
      ::close(fds[1]);
      ::unsetenv("DISPLAY");
      std::vector<char*> argv;
      std::vector<std::string> all = {GV2R_CLI_PATH};
      all.insert(all.end(), arguments.begin(), arguments.end());
      for (auto& a : all) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(fds[1]);
    out_ = ::fdopen(fds[0], "r");
  }
  ~ServeProcess() {
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_) ::fclose(out_);
  }
  /// The next output line ("" at end of output).
  std::string line() {
    std::array<char, 1024> buffer{};
    return std::fgets(buffer.data(), buffer.size(), out_) ? std::string(buffer.data()) : "";
  }
  std::string rest() {
    std::string all, next;
    while (!(next = line()).empty()) all += next;
    return all;
  }
  void terminate() { ::kill(pid_, SIGTERM); }
  int wait() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    waited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  bool waited_ = false;
  FILE* out_ = nullptr;
};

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

// Issue "The real backend": `run --backend real` against the twin served on 127.0.0.1 (RealMan
// JSON + the twin's camera) achieves the task, judged from the served twin's physics state
// (evaluation-only query), as `run --backend sim` does. O0, the candidates and the VLM-style
// verdicts come from files, as they would from SAM, the video model and the VLM.
TEST(ServeRmCli, RunBackendRealAgainstTheServedTwinAchievesTheTask) {
  const std::string out =
      std::string(GV2R_TEST_OUTPUT_DIR) + "/run_real_" + std::to_string(getpid());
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

  ServeProcess serve(with_scene({"sim", "serve-rm", "--port", "0", "--timeout", "120"}));
  const std::string ready = serve.line();
  std::smatch ports;
  ASSERT_TRUE(std::regex_search(ready, ports,
                                std::regex("RealMan JSON on 127\\.0\\.0\\.1:(\\d+), camera "
                                           "frames .* on 127\\.0\\.0\\.1:(\\d+)")))
      << ready;
  // The client-side guard box only has to admit this task's plan: placing the head on the tray
  // takes the TCP to within millimetres of the table plane, how close depending on where along
  // the handle the grasp is (lowest TCP height -1.2 mm with the current grasp, +2.2 mm with
  // one 27 mm from it).
  ServeProcess run({"run",
                    "--task",
                    "delivery",
                    "--backend",
                    "real",
                    "--robot-host",
                    "127.0.0.1",
                    "--robot-port",
                    ports[1].str(),
                    "--camera",
                    "sim",
                    "--scene",
                    out + "/files/observation",
                    "--candidates",
                    out + "/files/candidates",
                    "--verdicts",
                    out + "/files/verdicts",
                    "--execute",
                    "--no-video",
                    "--out",
                    out + "/run",
                    "--set",
                    "realman.workspace_min_m=[-0.75,-0.75,-0.01]"});
  const std::string run_output = run.rest();
  EXPECT_EQ(run.wait(), 0) << run_output;
  EXPECT_NE(run_output.find("outcome: SUCCESS"), std::string::npos) << run_output;

  hw::netcam::NetcamClientOptions query;
  query.port = std::stoi(ports[2]);
  const auto outcome =
      hw::netcam::netcam_query(query, {{"command", kGetTaskOutcome}, {"settle_s", 0.5}});
  EXPECT_TRUE(outcome["success"].get<bool>()) << outcome.dump();
  serve.terminate();
  const std::string summary = serve.rest();
  EXPECT_EQ(serve.wait(), 0) << summary;
}

}  // namespace
}  // namespace gv2r::sim
