#pragma once
// The "real" backend: RM75 arm + gripper over RealMan's JSON/TCP protocol and an RGB-D
// camera chosen by option. Registered explicitly by the application:
//
//   gv2r::hw::realman::register_real_backend({.fk_base_tcp = fk});   // at start-up
//   auto backend = gv2r::hw::make_backend("real", options);
//
// BackendOptions::values understood (all strings):
//   robot_host   controller address            (default: config realman.host)
//   robot_port   controller port               (default: config realman.port)
//   execute      "true"/"false"; only "true" lets motion commands reach the arm (default false:
//                dry run, every motion command is logged and none is sent)
//   camera       "replay" (default) | "sim" (the twin's camera behind `genvid2robot sim
//                serve-rm`, over hardware/netcam/) | "realsense" (when built with
//                GV2R_WITH_REALSENSE) | any name added with register_real_camera
//   camera_host  camera=sim: netcam server address (default: robot_host)
//   camera_port  camera=sim: netcam server port (default: robot_port + netcam.port_offset)
//   replay       replay camera source: a scene bundle or a folder of bundles (falls back to
//                the "scene" option)
//   calibration  hand-eye calibration file (hardware/camera_calibration.hpp): required for
//                realsense, overrides the bundles' T_base_camera for replay
//   realsense_serial  which RealSense to open (default: the first found)
// The resolved configuration's `realman` section gives the timeouts, caps and workspace box;
// `netcam` the camera=sim timeouts and port offset.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hardware/backend.hpp"
#include "hardware/realman/safety_guard.hpp"

namespace gv2r::hw::realman {

struct RealBackendHooks {
  /// T_base_tcp of the RM75 (e.g. from core/kinematics). Required when execute is true: the
  /// workspace box is not checked without it, so execution is refused.
  ForwardKinematics fk_base_tcp;
  /// Log sink of the robot session (dry-run commands, faults); empty: std::cerr.
  std::function<void(const std::string&)> log;
};

/// Registers the factory "real" with hw::register_backend.
void register_real_backend(RealBackendHooks hooks = {});

/// What the "real" factory does: validates the options (core::InputError naming the option),
/// builds the camera, reads the joint limits from the URDF, connects to the controller
/// (core::InputError naming robot_host/robot_port when it cannot) and shares one session
/// between the arm and the gripper.
Backend make_real_backend(const BackendOptions& options, const RealBackendHooks& hooks);

/// A camera the real backend can use, built from the backend options.
using RealCameraFactory = std::function<std::unique_ptr<RgbdCamera>(const BackendOptions&)>;
/// Adds (or replaces) a camera choice of the real backend, e.g. "sim" for the twin's camera.
void register_real_camera(const std::string& name, RealCameraFactory factory);
std::vector<std::string> real_camera_names();

/// "true"/"1"/"yes" -> true, "false"/"0"/"no"/"" -> false; anything else is core::InputError
/// naming `option`.
bool parse_flag(const std::string& value, const std::string& option);

}  // namespace gv2r::hw::realman
