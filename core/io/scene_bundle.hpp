#pragma once
// The scene bundle: one RGB-D observation O0 on disk (format in docs/architecture.md).

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/camera.hpp"
#include "core/geometry/pose.hpp"

namespace gv2r::core {

struct PartMask {
  std::string name;
  cv::Mat mask;  ///< CV_8U, 255 = pixel belongs to the part
};

struct SceneBundle {
  cv::Mat rgb;      ///< CV_8UC3, OpenCV's BGR channel order in memory
  cv::Mat depth_m;  ///< CV_32F metres, 0 = invalid (also depth.png values beyond 20 m)
  Intrinsics intrinsics;
  double depth_scale = 0.001;  ///< metres per depth.png unit
  Pose T_base_camera = Pose::Identity();
  std::vector<PartMask> parts;  ///< in task.json "parts" order when given, else lexical
  std::string task;             ///< empty when task.json is absent
  std::string instruction;

  /// Union of all part masks (CV_8U, 0/255).
  cv::Mat object_mask() const;
};

/// Fewest pixels of a part mask: a smaller part leaves nothing to sample anchors from.
inline constexpr int kMinPartMaskPixels = 20;

/// Reads and validates a bundle. Every problem found is reported at once in one InputError
/// line that names the file and what is wrong (among them: a part task.json lists without its
/// masks/<part>.png, a mask of fewer than kMinPartMaskPixels pixels or without valid depth).
SceneBundle read_scene_bundle(const std::filesystem::path& dir);

/// Writes a bundle (rgb.png, depth.png, camera.json, masks/, task.json when task is set).
void write_scene_bundle(const std::filesystem::path& dir, const SceneBundle& bundle);

}  // namespace gv2r::core
