#pragma once
// Phase 1 output: the sparse first-frame anchor set P_c^0 (pixels + metric camera-frame points).

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace gv2r::core {

struct Anchor {
  int id = 0;
  std::string part;          ///< part mask the anchor was sampled from
  Eigen::Vector2d uv;        ///< pixel in the real first frame I0
  Eigen::Vector3d p_camera;  ///< back-projected point, metres, camera frame of O0
  /// Spread of the depths (metres) its tracking window covers about p_camera's
  /// (window_depth_spread, local_depth.hpp): how far along its ray the point a window tracker
  /// follows may lie. 0 = unknown or a single surface.
  double depth_spread_m = 0.0;
};

using AnchorSet = std::vector<Anchor>;

/// anchors.json: {"anchors":[{"id","part","uv":[u,v],"p_camera":[x,y,z],"depth_spread_m"}...]}
/// ("depth_spread_m" optional on reading, 0 when absent).
void write_anchors_json(const std::filesystem::path& path, const AnchorSet& anchors);
/// Reads anchors.json; throws InputError naming the file and field.
AnchorSet read_anchors_json(const std::filesystem::path& path);

}  // namespace gv2r::core
