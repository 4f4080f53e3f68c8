#include "hardware/realman/real_backend.hpp"

#include <map>

#include "core/common/error.hpp"
#include "hardware/camera_calibration.hpp"
#include "hardware/netcam/netcam_camera.hpp"
#include "hardware/realman/realman_arm.hpp"
#include "hardware/realman/realman_error.hpp"
#include "hardware/realman/realman_gripper.hpp"
#include "hardware/realman/realman_settings.hpp"
#include "hardware/replay/replay_camera.hpp"
#ifdef GV2R_WITH_REALSENSE
#include "hardware/realsense/realsense_camera.hpp"
#endif

namespace gv2r::hw::realman {
namespace {

int parse_port(const std::string& value, const std::string& option);

// camera=sim: the twin's camera behind `genvid2robot sim serve-rm`, over the netcam protocol
// (hardware/netcam/), by default on the robot host at robot_port + netcam.port_offset.
std::unique_ptr<RgbdCamera> make_netcam_camera(const BackendOptions& options) {
  netcam::NetcamClientOptions client;
  client.host = options.get(
      "camera_host", options.get("robot_host", options.config.get<std::string>("realman.host")));
  const std::string robot_port = options.get("robot_port");
  const int base_port = robot_port.empty() ? options.config.get<int>("realman.port")
                                           : parse_port(robot_port, "robot-port");
  const std::string camera_port = options.get("camera_port");
  client.port = camera_port.empty() ? base_port + options.config.get<int>("netcam.port_offset")
                                    : parse_port(camera_port, "camera-port");
  client.connect_timeout_s = options.config.get<double>("netcam.connect_timeout_s");
  client.reply_timeout_s = options.config.get<double>("netcam.reply_timeout_s");
  try {
    return std::make_unique<netcam::NetcamCamera>(client);
  } catch (const netcam::NetcamError& e) {
    throw core::InputError("--camera sim (" + client.host + ":" + std::to_string(client.port) +
                           "): " + e.what());
  }
}

std::map<std::string, RealCameraFactory>& camera_factories() {
  static std::map<std::string, RealCameraFactory> factories = [] {
    std::map<std::string, RealCameraFactory> built_in;
    built_in["replay"] = [](const BackendOptions& options) -> std::unique_ptr<RgbdCamera> {
      std::string source = options.get("replay", options.get("scene"));
      core::require_input(!source.empty(),
                          "--camera replay: needs a scene bundle or folder of bundles (option "
                          "'replay' or 'scene')");
      replay::ReplayCameraOptions replay_options;
      const std::string calibration = options.get("calibration");
      if (!calibration.empty()) replay_options.calibration = read_camera_calibration(calibration);
      return std::make_unique<replay::ReplayCamera>(source, replay_options);
    };
    built_in["sim"] = make_netcam_camera;
#ifdef GV2R_WITH_REALSENSE
    built_in["realsense"] = [](const BackendOptions& options) -> std::unique_ptr<RgbdCamera> {
      const std::string calibration = options.get("calibration");
      core::require_input(!calibration.empty(),
                          "--camera realsense: needs --calibration FILE (T_base_camera)");
      realsense::RealsenseOptions realsense_options;
      realsense_options.serial = options.get("realsense_serial");
      return std::make_unique<realsense::RealsenseCamera>(read_camera_calibration(calibration),
                                                          realsense_options);
    };
#endif
    return built_in;
  }();
  return factories;
}

int parse_port(const std::string& value, const std::string& option) {
  std::size_t used = 0;
  int port = 0;
  try {
    port = std::stoi(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  core::require_input(used == value.size() && port > 0 && port <= 65535,
                      "--" + option + " " + value + ": must be an integer in 1..65535");
  return port;
}

}  // namespace

bool parse_flag(const std::string& value, const std::string& option) {
  if (value == "true" || value == "1" || value == "yes") return true;
  if (value == "false" || value == "0" || value == "no" || value.empty()) return false;
  throw core::InputError("--" + option + " " + value + ": expected true or false");
}

void register_real_camera(const std::string& name, RealCameraFactory factory) {
  camera_factories()[name] = std::move(factory);
}

std::vector<std::string> real_camera_names() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : camera_factories()) names.push_back(name);
  return names;
}

Backend make_real_backend(const BackendOptions& options, const RealBackendHooks& hooks) {
  RealmanSettings settings = realman_settings(options.config);
  if (const auto host = options.get("robot_host"); !host.empty()) settings.session.host = host;
  if (const auto port = options.get("robot_port"); !port.empty())
    settings.session.port = parse_port(port, "robot-port");
  settings.session.execute = parse_flag(options.get("execute", "false"), "execute");
  settings.session.log = hooks.log;
  core::require_input(!settings.session.execute || static_cast<bool>(hooks.fk_base_tcp),
                      "--execute: refused, the real backend was registered without forward "
                      "kinematics, so the workspace box cannot be enforced");

  const std::string camera_name = options.get("camera", "replay");
  const auto camera_factory = camera_factories().find(camera_name);
  if (camera_factory == camera_factories().end()) {
    std::string known;
    for (const auto& name : real_camera_names()) known += (known.empty() ? "" : ", ") + name;
    throw core::InputError("--camera " + camera_name +
                           ": unknown camera for the real backend (known: " + known + ")");
  }

  Backend backend;
  backend.camera = camera_factory->second(options);
  SafetyGuard guard(safety_limits(settings, hooks.fk_base_tcp));
  std::shared_ptr<RmSession> session;
  try {
    session = std::make_shared<RmSession>(settings.session);
  } catch (const RealmanError& e) {
    throw core::InputError("--robot-host " + settings.session.host + " --robot-port " +
                           std::to_string(settings.session.port) + ": " + e.what());
  }
  if (!guard.checks_workspace())
    session->log("[rm] warning: no forward kinematics, the workspace box is not checked (dry run)");
  backend.arm = std::make_unique<RealManArm>(session, std::move(guard), settings.arm);
  backend.gripper = std::make_unique<RealManGripper>(session, settings.gripper);
  return backend;
}

void register_real_backend(RealBackendHooks hooks) {
  register_backend(
      "real", [hooks](const BackendOptions& options) { return make_real_backend(options, hooks); });
}

}  // namespace gv2r::hw::realman
