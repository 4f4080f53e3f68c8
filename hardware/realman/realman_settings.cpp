#include "hardware/realman/realman_settings.hpp"

#include <cmath>
#include <vector>

#include "core/common/error.hpp"
#include "core/kinematics/gripper_model.hpp"
#include "hardware/realman/urdf_joint_limits.hpp"

namespace gv2r::hw::realman {
namespace {

double positive(const core::Config& config, const std::string& key) {
  const auto value = config.get<double>(key);
  core::require_input(std::isfinite(value) && value > 0.0, key + ": must be > 0");
  return value;
}

Eigen::Vector3d vector3(const core::Config& config, const std::string& key) {
  const auto values = config.get<std::vector<double>>(key);
  core::require_input(values.size() == 3, key + ": must be 3 numbers [x, y, z] in metres");
  return Eigen::Vector3d(values[0], values[1], values[2]);
}

}  // namespace

RealmanSettings realman_settings(const core::Config& config) {
  RealmanSettings s;
  s.session.host = config.get<std::string>("realman.host");
  s.session.port = config.get<int>("realman.port");
  core::require_input(s.session.port > 0 && s.session.port <= 65535,
                      "realman.port: must be in 1..65535");
  s.session.connect_timeout_s = positive(config, "realman.connect_timeout_s");
  s.session.reply_timeout_s = positive(config, "realman.reply_timeout_s");
  s.session.stop_timeout_s = positive(config, "realman.stop_timeout_s");
  s.session.log_sent_commands = config.get<bool>("realman.log_sent_commands");
  s.session.execute = false;

  s.arm.motion_timeout_s = positive(config, "realman.motion_timeout_s");
  s.arm.stream_period_s = positive(config, "realman.stream_period_s");
  core::require_input(
      s.arm.stream_period_s >= 0.002,
      "realman.stream_period_s: must be >= 0.002 s (the fastest controller period)");
  s.arm.stream_replies = config.get<bool>("realman.stream_replies");
  s.arm.stream_follow = config.get<bool>("realman.stream_follow");
  s.arm.blend_radius_percent = config.get<int>("realman.blend_radius_percent");
  core::require_input(s.arm.blend_radius_percent >= 0 && s.arm.blend_radius_percent <= 100,
                      "realman.blend_radius_percent: must be in 0..100");

  s.max_joint_speed_rad_s = positive(config, "realman.max_joint_speed_rad_s");
  s.max_step_rad = positive(config, "realman.max_step_rad");
  core::require_input(s.max_step_rad <= SafetyGuard::kControllerStepLimitRad + 1e-9,
                      "realman.max_step_rad: must be <= 10 deg = 0.1745 rad (controller limit)");
  s.joint_limit_margin_rad = config.get<double>("realman.joint_limit_margin_rad");
  core::require_input(s.joint_limit_margin_rad >= 0.0,
                      "realman.joint_limit_margin_rad: must be >= 0");
  s.workspace_base.min_m = vector3(config, "realman.workspace_min_m");
  s.workspace_base.max_m = vector3(config, "realman.workspace_max_m");
  core::require_input(
      (s.workspace_base.min_m.array() < s.workspace_base.max_m.array()).all(),
      "realman.workspace_min_m: must be below realman.workspace_max_m on every axis");
  const auto urdf = config.get<std::string>("realman.urdf");
  s.urdf_path = urdf.empty() ? default_rm75_urdf_path() : std::filesystem::path(urdf);

  // The opening at gripper position 1000 is the stroke of the arm model: the URDF is the single
  // place gripper dimensions are written (measured values replace them there).
  s.gripper.stroke_m = core::GripperModel::from_urdf_file(s.urdf_path).max_opening_m;
  core::require_input(s.gripper.stroke_m > 0.0,
                      s.urdf_path.string() + ": gripper stroke (finger upper limit) must be > 0");
  s.gripper.force_full_scale_n = positive(config, "realman.gripper.force_full_scale_n");
  s.gripper.speed = config.get<int>("realman.gripper.speed");
  core::require_input(s.gripper.speed >= 1 && s.gripper.speed <= 1000,
                      "realman.gripper.speed: must be in 1..1000");
  s.gripper.continuous_pick = config.get<bool>("realman.gripper.continuous_pick");
  s.gripper.motion_timeout_s = positive(config, "realman.gripper.motion_timeout_s");
  return s;
}

SafetyLimits safety_limits(const RealmanSettings& settings, ForwardKinematics fk_base_tcp) {
  SafetyLimits limits;
  limits.joints = read_joint_limits(settings.urdf_path, rm75_arm_joint_names());
  limits.joint_limit_margin_rad = settings.joint_limit_margin_rad;
  limits.max_joint_speed_rad_s = settings.max_joint_speed_rad_s;
  limits.max_step_rad = settings.max_step_rad;
  limits.workspace_base = settings.workspace_base;
  limits.fk_base_tcp = std::move(fk_base_tcp);
  return limits;
}

}  // namespace gv2r::hw::realman
