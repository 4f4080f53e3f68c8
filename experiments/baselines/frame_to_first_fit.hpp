#pragma once
// Per-frame relative pose of tracked points lifted to 3D with a (calibrated) depth video: the
// least-squares rigid fit (Kabsch/Umeyama, core/geometry/rigid_fit.hpp) of the points lifted
// in frame t onto the same points lifted in frame 0. It is the RIGVid-style stand-in for
// FoundationPose (a model-based 6D tracker; we have no mesh, the tracked points play its role)
// and NovaFlow's frame-to-first Kabsch/SVD on 3D flow. There is no reprojection gate: every
// frame with enough lifted points gets a pose.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "core/geometry/camera.hpp"
#include "core/tracking/tracks.hpp"
#include "core/verify/verification_result.hpp"

namespace gv2r::exp {

/// The camera-frame point of each track in frame t: pixel rounded to the nearest pixel of
/// `depth_m` (CV_32F metres, 0 = invalid), back-projected with K. Nullopt for tracks whose
/// confidence is below `min_confidence`, that lie outside the image or hit invalid depth.
std::vector<std::optional<Eigen::Vector3d>> lift_tracks(const core::Tracks& tracks, int t,
                                                        const cv::Mat& depth_m,
                                                        const core::Intrinsics& K,
                                                        double min_confidence);

/// Fits frames one at a time against the points lifted in frame 0 (the first call).
class FrameToFirstFit {
 public:
  /// `min_points` (>= 3): points lifted in both frame 0 and frame t a pose needs.
  FrameToFirstFit(const core::Intrinsics& K, int min_points);

  /// Adds frame t (0, 1, 2, ... in order) from its lifted points (lift_tracks) and tracked
  /// pixels. The estimate: valid when >= min_points points are lifted in both frames and
  /// not degenerate; dT_camera maps frame-0 points onto frame-t points; inliers = points
  /// used; reprojection_error_px = mean |uv_t - Pi(dT p_0)| over them (a diagnostic only).
  /// Frame 0 is the identity when it has enough points.
  core::FrameEstimate add(int t, const std::vector<std::optional<Eigen::Vector3d>>& points,
                          const core::Tracks& tracks);

 private:
  core::Intrinsics K_;
  int min_points_;
  std::vector<std::optional<Eigen::Vector3d>> first_;
};

}  // namespace gv2r::exp
