#pragma once
// Every parameter of the twin, with defaults; TwinOptions::from_config() reads them from the
// config sections `sim` and `sensor` (assets/config/default.yaml documents units).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "sim/model/robot_mjcf.hpp"
#include "sim/model/scene_mjcf.hpp"
#include "sim/sensor/calibration_residual.hpp"
#include "sim/sensor/depth_noise.hpp"
#include "sim/tasks/task.hpp"

namespace gv2r::sim {

struct ArmControlOptions {
  std::vector<double> kp_nm_per_rad = {3000, 3000, 1500, 1500, 600, 600, 300};
  std::vector<double> damping_nm_s_per_rad = {60, 60, 30, 30, 10, 10, 6};
  std::vector<double> armature_kg_m2 = {0.15, 0.15, 0.08, 0.08, 0.03, 0.03, 0.02};
  /// Adds qfrc_bias (gravity + Coriolis of the arm and gripper) as a joint feed-forward; the
  /// position loop only has to carry payloads and track. (MuJoCo 2.2.2 has no gravcomp.)
  bool gravity_compensation = true;
  std::vector<double> home_rad = {0.0, 0.05, 0.0, 1.4, 0.0, 1.7, 0.0};
  double stream_period_s = 0.01;        ///< period of stream_joint_target
  double max_stream_step_rad = 0.1745;  ///< like the real controller: 10 deg per period at most
  double move_tolerance_rad = 0.02;     ///< blocking moves must end this close to the target
  double move_settle_s = 1.0;           ///< ... within this time after the profile ends
  bool operator==(const ArmControlOptions&) const = default;
};

struct GripperControlOptions {
  double kp_n_per_m = 3000.0;  ///< finger position gain (force clamped to the command)
  double damping_n_s_per_m = 20.0;
  double armature_kg = 0.05;
  double default_force_n = 20.0;  ///< grip force of close() when none is given
  double closed_width_m = 0.003;  ///< narrower than this counts as closed on nothing
  double timeout_s = 2.0;         ///< blocking open/close give up after this
  bool operator==(const GripperControlOptions&) const = default;
};

struct TwinOptions {
  std::string task = "pouring";
  TaskParams task_params;
  PhysicsOptions physics;
  CameraMount camera;
  CameraMount witness{{0.40, 1.10, 0.70}, {0.35, 0.0, 0.12}, 50.0};  ///< third-person view
  int image_width = 640;
  int image_height = 480;
  ArmControlOptions arm;
  GripperControlOptions gripper;
  DepthNoiseOptions depth_noise;
  CalibrationResidualOptions calibration;
  double initial_settle_s = 0.5;  ///< physics run before time 0 so that objects come to rest
  std::uint64_t sensor_seed = 0;  ///< mixed with the scene seed for depth noise and residual
  std::filesystem::path urdf = default_robot_urdf();

  /// Reads sections `sim` and `sensor`. Throws core::InputError for bad values (naming the key).
  static TwinOptions from_config(const core::Config& config, const std::string& task,
                                 LayoutLevel level, std::uint64_t seed);
  bool operator==(const TwinOptions&) const = default;
};

}  // namespace gv2r::sim
