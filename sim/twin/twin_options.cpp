#include "sim/twin/twin_options.hpp"

#include <cmath>

#include "core/common/error.hpp"
#include "sim/sensor/camera_model.hpp"

namespace gv2r::sim {
namespace {

std::vector<double> vector_of(const core::Config& config, const std::string& key, size_t size) {
  const auto values = config.get<std::vector<double>>(key);
  core::require_input(values.size() == size,
                      "config: key '" + key + "' needs " + std::to_string(size) + " numbers");
  for (const double v : values)
    core::require_input(std::isfinite(v), "config: key '" + key + "' must hold finite numbers");
  return values;
}

double positive(const core::Config& config, const std::string& key) {
  const double value = config.get<double>(key);
  core::require_input(std::isfinite(value) && value > 0.0,
                      "config: key '" + key + "' must be positive");
  return value;
}

double non_negative(const core::Config& config, const std::string& key) {
  const double value = config.get<double>(key);
  core::require_input(std::isfinite(value) && value >= 0.0,
                      "config: key '" + key + "' must not be negative");
  return value;
}

Eigen::Vector3d point_of(const core::Config& config, const std::string& key) {
  const auto v = vector_of(config, key, 3);
  return {v[0], v[1], v[2]};
}

// The image size and the camera.
void read_camera(const core::Config& config, const std::string& task, TwinOptions& o) {
  o.image_width = config.get<int>("sim.image_width");
  o.image_height = config.get<int>("sim.image_height");
  core::require_input(o.image_width >= 16 && o.image_width <= 4096 && o.image_height >= 16 &&
                          o.image_height <= 4096,
                      "config: sim.image_width/image_height must be within 16..4096 px");
  o.camera.fovy_deg = fovy_deg_for(positive(config, "sim.camera_fy_px"), 480);
  // A task with its own mount (sim.camera_mounts.<task>) uses it instead of the default one.
  const std::string mount = "sim.camera_mounts." + task;
  const bool own_mount = config.has(mount + ".position_m");
  const std::string position_key = own_mount ? mount + ".position_m" : "sim.camera_position_m";
  const std::string target_key = own_mount ? mount + ".target_m" : "sim.camera_target_m";
  o.camera.position_m = point_of(config, position_key);
  o.camera.target_m = point_of(config, target_key);
  core::require_input((o.camera.target_m - o.camera.position_m).head<2>().norm() > 1e-3,
                      "config: " + target_key + " must not be straight below or above the camera");
  o.witness.position_m = point_of(config, "sim.witness_position_m");
  o.witness.target_m = point_of(config, "sim.witness_target_m");
  o.witness.fovy_deg = positive(config, "sim.witness_fovy_deg");
  core::require_input((o.witness.target_m - o.witness.position_m).head<2>().norm() > 1e-3 &&
                          o.witness.fovy_deg < 170.0,
                      "config: sim.witness_target_m must not be straight below or above "
                      "sim.witness_position_m, and sim.witness_fovy_deg must be below 170");
}

void read_physics(const core::Config& config, PhysicsOptions& physics) {
  physics.timestep_s = positive(config, "sim.timestep_s");
  physics.noslip_iterations = config.get<int>("sim.noslip_iterations");
  core::require_input(physics.noslip_iterations >= 0,
                      "config: key 'sim.noslip_iterations' must not be negative");
  physics.impratio = positive(config, "sim.impratio");
}

void read_arm(const core::Config& config, double timestep_s, ArmControlOptions& arm) {
  arm.kp_nm_per_rad = vector_of(config, "sim.arm.kp_nm_per_rad", 7);
  arm.damping_nm_s_per_rad = vector_of(config, "sim.arm.damping_nm_s_per_rad", 7);
  arm.armature_kg_m2 = vector_of(config, "sim.arm.armature_kg_m2", 7);
  arm.gravity_compensation = config.get<bool>("sim.arm.gravity_compensation");
  arm.home_rad = vector_of(config, "sim.arm.home_rad", 7);
  arm.stream_period_s = positive(config, "sim.arm.stream_period_s");
  core::require_input(arm.stream_period_s >= timestep_s,
                      "config: sim.arm.stream_period_s must be at least sim.timestep_s");
  arm.max_stream_step_rad = positive(config, "sim.arm.max_stream_step_rad");
  arm.move_tolerance_rad = positive(config, "sim.arm.move_tolerance_rad");
  arm.move_settle_s = non_negative(config, "sim.arm.move_settle_s");
  for (const double kp : arm.kp_nm_per_rad)
    core::require_input(kp > 0.0, "config: sim.arm.kp_nm_per_rad must be positive");
}

void read_gripper(const core::Config& config, GripperControlOptions& gripper) {
  gripper.kp_n_per_m = positive(config, "sim.gripper.kp_n_per_m");
  gripper.damping_n_s_per_m = non_negative(config, "sim.gripper.damping_n_s_per_m");
  gripper.armature_kg = non_negative(config, "sim.gripper.armature_kg");
  gripper.default_force_n = positive(config, "sim.gripper.default_force_n");
  gripper.closed_width_m = non_negative(config, "sim.gripper.closed_width_m");
  gripper.timeout_s = positive(config, "sim.gripper.timeout_s");
}

// The layout perturbation and the success criteria of the task.
void read_task_params(const core::Config& config, TaskParams& params) {
  params.layout.mild = {non_negative(config, "sim.layout.mild_position_m"),
                        non_negative(config, "sim.layout.mild_yaw_rad")};
  params.layout.moderate = {non_negative(config, "sim.layout.moderate_position_m"),
                            non_negative(config, "sim.layout.moderate_yaw_rad")};
  auto& s = params.success;
  s.pouring_spheres = config.get<int>("sim.success.pouring_spheres");
  s.pouring_min_fraction = positive(config, "sim.success.pouring_min_fraction");
  s.lifting_height_m = positive(config, "sim.success.lifting_height_m");
  s.lifting_hold_s = non_negative(config, "sim.success.lifting_hold_s");
  s.delivery_distance_m = positive(config, "sim.success.delivery_distance_m");
  s.delivery_angle_rad = positive(config, "sim.success.delivery_angle_rad");
  s.delivery_height_m = positive(config, "sim.success.delivery_height_m");
  s.rest_speed_m_s = positive(config, "sim.success.rest_speed_m_s");
}

void read_depth_noise(const core::Config& config, DepthNoiseOptions& noise) {
  noise.noise = config.get<bool>("sensor.depth_noise");
  noise.subpixel_px = non_negative(config, "sensor.depth_subpixel_px");
  noise.baseline_m = positive(config, "sensor.depth_baseline_m");
  noise.focal_px = positive(config, "sensor.depth_focal_px");
  noise.quantisation_m = non_negative(config, "sensor.depth_quantisation_m");
  noise.holes = config.get<bool>("sensor.depth_holes");
  noise.hole_jump_m = positive(config, "sensor.hole_jump_m");
  noise.hole_probability = non_negative(config, "sensor.hole_probability");
  core::require_input(noise.hole_probability <= 1.0,
                      "config: key 'sensor.hole_probability' must be within 0..1");
  noise.min_range_m = non_negative(config, "sensor.depth_min_m");
  noise.max_range_m = positive(config, "sensor.depth_max_m");
}

}  // namespace

TwinOptions TwinOptions::from_config(const core::Config& config, const std::string& task,
                                     LayoutLevel level, std::uint64_t seed) {
  TwinOptions o;
  o.task = task;
  read_camera(config, task, o);
  read_physics(config, o.physics);
  o.initial_settle_s = non_negative(config, "sim.initial_settle_s");
  const int texture_size = config.get<int>("sim.texture_size_px");
  core::require_input(texture_size >= 8 && texture_size <= 1024,
                      "config: key 'sim.texture_size_px' must be within 8..1024");
  read_arm(config, o.physics.timestep_s, o.arm);
  read_gripper(config, o.gripper);
  o.task_params.level = level;
  o.task_params.seed = seed;
  o.task_params.texture_size_px = texture_size;
  read_task_params(config, o.task_params);
  read_depth_noise(config, o.depth_noise);

  o.calibration.enabled = config.get<bool>("sensor.calibration_residual");
  o.calibration.translation_m = non_negative(config, "sensor.calibration_translation_m");
  o.calibration.rotation_rad = non_negative(config, "sensor.calibration_rotation_rad");
  // The sensor seed is mixed into the scene seed by the twin.
  const auto sensor_seed = config.get<std::uint64_t>("sensor.seed");
  o.sensor_seed = sensor_seed;
  return o;
}

}  // namespace gv2r::sim
