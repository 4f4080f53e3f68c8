#include "sim/evaluation/oracle_tracks.hpp"

#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/geometry/pose.hpp"

namespace gv2r::sim {

core::Tracks oracle_tracks(const nlohmann::json& ground_truth, const core::AnchorSet& anchors,
                           const core::Intrinsics& intrinsics) {
  const std::string what = "ground truth";
  if (!ground_truth.contains("motion") || !ground_truth["motion"].is_array() ||
      ground_truth["motion"].empty())
    throw core::InputError(what + ": missing or empty array 'motion'");
  const auto& motion = ground_truth["motion"];
  const int frames = static_cast<int>(motion.size());
  const int K = static_cast<int>(anchors.size());
  core::Tracks tracks(frames, K);
  for (int t = 0; t < frames; ++t) {
    const auto& frame = motion[static_cast<size_t>(t)];
    if (!frame.contains("t") || !frame.contains("dT_camera"))
      throw core::InputError(what + ": motion entry " + std::to_string(t) +
                             " without 't' or 'dT_camera'");
    if (frame["t"].get<int>() != t)
      throw core::InputError(what + ": motion entry " + std::to_string(t) + " has t " +
                             std::to_string(frame["t"].get<int>()) + ", expected frames 0..T-1");
    const core::Pose dT_camera = core::pose_from_row_major(
        frame["dT_camera"].get<std::vector<double>>(), what + " dT_camera");
    for (int k = 0; k < K; ++k) {
      const Eigen::Vector3d p = dT_camera * anchors[static_cast<size_t>(k)].p_camera;
      if (p.z() <= 1e-6) continue;  // behind the camera: not seen (uv stays 0, alpha 0)
      const Eigen::Vector2d uv = intrinsics.project(p);
      tracks.at(t, k) = uv;
      tracks.alpha(t, k) = intrinsics.contains(uv.x(), uv.y()) ? 1.0 : 0.0;
    }
  }
  return tracks;
}

}  // namespace gv2r::sim
