#pragma once
// An RgbdCamera that serves recorded scene bundles (core::read_scene_bundle), so the real
// backend runs without a camera: a single bundle served on every capture, or a folder of
// bundles served in lexical order, the last one repeated once they are used up. Intrinsics
// and T_base_camera come from the bundles (camera.json) unless a calibration file overrides
// T_base_camera.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

#include "core/io/scene_bundle.hpp"
#include "hardware/camera.hpp"
#include "hardware/camera_calibration.hpp"

namespace gv2r::hw::replay {

struct ReplayCameraOptions {
  std::optional<CameraCalibration> calibration;  ///< overrides the bundles' T_base_camera
  double frame_period_s = 1.0 / 30.0;            ///< stamp_s of capture k is k * frame_period_s
};

class ReplayCamera : public RgbdCamera {
 public:
  /// `source`: a bundle directory (it holds camera.json) or a folder of bundle directories.
  /// Reads the first bundle now. Throws core::InputError naming the path when the source is
  /// missing, holds no bundle, a sub-directory is not a bundle, or the first bundle is invalid.
  explicit ReplayCamera(const std::filesystem::path& source, ReplayCameraOptions options = {});

  /// The next bundle's rgb and depth (copies). Throws core::InputError when a later bundle is
  /// invalid or its intrinsics (or, without a calibration, its T_base_camera) differ from the
  /// first bundle's.
  RgbdFrame capture() override;
  core::Intrinsics intrinsics() const override { return intrinsics_; }
  core::Pose T_base_camera() const override { return T_base_camera_; }

  const std::vector<std::filesystem::path>& bundle_paths() const { return paths_; }
  std::size_t captures() const { return captures_; }

 private:
  void load(std::size_t index);

  std::vector<std::filesystem::path> paths_;
  ReplayCameraOptions options_;
  core::Intrinsics intrinsics_;
  core::Pose T_base_camera_ = core::Pose::Identity();
  core::Pose T_base_camera_first_bundle_ = core::Pose::Identity();
  std::optional<std::size_t> loaded_index_;
  core::SceneBundle loaded_;
  std::size_t captures_ = 0;
};

}  // namespace gv2r::hw::replay
