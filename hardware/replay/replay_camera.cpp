#include "hardware/replay/replay_camera.hpp"

#include <algorithm>

#include "core/common/error.hpp"

namespace gv2r::hw::replay {
namespace fs = std::filesystem;

namespace {

bool same_intrinsics(const core::Intrinsics& a, const core::Intrinsics& b) {
  return a.width == b.width && a.height == b.height && std::abs(a.fx - b.fx) < 1e-6 &&
         std::abs(a.fy - b.fy) < 1e-6 && std::abs(a.cx - b.cx) < 1e-6 &&
         std::abs(a.cy - b.cy) < 1e-6;
}

}  // namespace

ReplayCamera::ReplayCamera(const fs::path& source, ReplayCameraOptions options)
    : options_(std::move(options)) {
  const std::string what = "replay camera source " + source.string();
  core::require_input(fs::is_directory(source), what + ": not a directory");
  core::require_input(options_.frame_period_s > 0.0, what + ": frame period must be > 0");
  if (fs::exists(source / "camera.json")) {
    paths_.push_back(source);
  } else {
    std::vector<std::string> not_bundles;
    for (const auto& entry : fs::directory_iterator(source)) {
      if (!entry.is_directory()) continue;
      if (fs::exists(entry.path() / "camera.json"))
        paths_.push_back(entry.path());
      else
        not_bundles.push_back(entry.path().filename().string());
    }
    std::sort(paths_.begin(), paths_.end());
    std::sort(not_bundles.begin(), not_bundles.end());
    if (!not_bundles.empty()) {
      std::string list;
      for (const auto& name : not_bundles) list += (list.empty() ? "" : ", ") + name;
      throw core::InputError(what +
                             ": sub-directories without camera.json (not scene bundles): " + list);
    }
    core::require_input(!paths_.empty(),
                        what + ": holds no scene bundle (no camera.json, no bundle sub-directory)");
  }
  load(0);
  intrinsics_ = loaded_.intrinsics;
  T_base_camera_first_bundle_ = loaded_.T_base_camera;
  T_base_camera_ =
      options_.calibration ? options_.calibration->T_base_camera : loaded_.T_base_camera;
}

void ReplayCamera::load(std::size_t index) {
  if (loaded_index_ && *loaded_index_ == index) return;
  core::SceneBundle bundle = core::read_scene_bundle(paths_[index]);
  if (loaded_index_) {
    core::require_input(same_intrinsics(bundle.intrinsics, intrinsics_),
                        paths_[index].string() +
                            "/camera.json: intrinsics differ from the first bundle's (" +
                            paths_[0].string() + "): one camera serves all bundles");
    if (!options_.calibration)
      core::require_input(
          core::translation_distance(bundle.T_base_camera, T_base_camera_first_bundle_) < 1e-3 &&
              core::rotation_distance(bundle.T_base_camera, T_base_camera_first_bundle_) < 1e-3,
          paths_[index].string() +
              "/camera.json: T_base_camera differs from the first bundle's; give a calibration "
              "file or record all bundles with the same camera placement");
  }
  loaded_ = std::move(bundle);
  loaded_index_ = index;
}

RgbdFrame ReplayCamera::capture() {
  load(std::min(captures_, paths_.size() - 1));
  RgbdFrame frame;
  frame.stamp_s = static_cast<double>(captures_) * options_.frame_period_s;
  frame.rgb = loaded_.rgb.clone();
  frame.depth_m = loaded_.depth_m.clone();
  ++captures_;
  return frame;
}

}  // namespace gv2r::hw::replay
