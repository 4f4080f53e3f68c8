#pragma once
// Assembles the full MJCF of one trial: physics options, the table (top surface at base
// z = 0, the RM75 base at the origin), the fixed RGB-D camera, the robot generated from the
// URDF, and the task's objects.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/model/robot_mjcf.hpp"
#include "sim/render/procedural_texture.hpp"
#include "sim/sensor/camera_model.hpp"
#include "sim/tasks/task.hpp"

namespace gv2r::sim {

/// Name of the RGB-D camera in the MJCF.
inline constexpr const char* kCameraName = "rgbd";
/// Name of the third-person witness camera (evaluation views only, never the pipeline's).
inline constexpr const char* kWitnessCameraName = "witness";

struct PhysicsOptions {
  double timestep_s = 0.002;
  int noslip_iterations = 0;
  double impratio = 10.0;
  bool operator==(const PhysicsOptions&) const = default;
};

struct CameraMount {
  Eigen::Vector3d position_m{0.78, -0.34, 0.48};  ///< base frame
  Eigen::Vector3d target_m{0.38, 0.0, 0.07};      ///< point on the optical axis
  /// Vertical field of view: the D435 colour camera's (fy 610.65 px at 480 rows).
  double fovy_deg = fovy_deg_for(610.65, 480);
  bool operator==(const CameraMount&) const = default;
};

struct SceneMjcfOptions {
  PhysicsOptions physics;
  CameraMount camera;
  /// The third-person witness camera (kWitnessCameraName), rendered at the image size.
  CameraMount witness{{0.40, 1.10, 0.70}, {0.35, 0.0, 0.12}, 50.0};
  int image_width = 640;  ///< offscreen buffer size
  int image_height = 480;
  RobotDynamicsOptions robot;
  std::filesystem::path urdf = default_robot_urdf();
  std::uint64_t seed = 0;  ///< table texture
  int texture_size_px = 128;
};

struct SceneMjcf {
  std::string xml;
  std::vector<TextureSpec> textures;  ///< to install into the compiled model
};

/// Throws std::runtime_error when the URDF cannot be converted.
SceneMjcf build_scene_mjcf(const SceneMjcfOptions& options, const TaskScene& task);

}  // namespace gv2r::sim
