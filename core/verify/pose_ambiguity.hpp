#pragma once
// A second pose that explains a frame's correspondences almost as well as the best one. A few
// nearly coplanar anchors seen from afar have two minima of the reprojection error (the planar
// ambiguity: the plane tilted one way or the mirror way about the line of sight) that reproject
// within a fraction of a pixel of each other; RANSAC or a warm start may land in either. This
// finds the other one so the verifier can resolve the frame by temporal continuity or count it
// invalid, instead of silently taking whichever came first.

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "core/geometry/camera.hpp"
#include "core/geometry/pose.hpp"

namespace gv2r::core {

struct PoseAlternative {
  bool found = false;
  Pose dT_camera = Pose::Identity();
  /// (SSR_alternative - SSR_best) / sigma^2: how many units of noise variance the best fits
  /// better. Small values mean the data cannot tell the two poses apart.
  double chi2_gap = std::numeric_limits<double>::infinity();
  /// motion_distance from the best pose, in tolerances (>= 1 when found).
  double separation = 0.0;
};

struct AlternativeSearch {
  double sigma_px = 1.0;       ///< reprojection noise per image coordinate (pose_uncertainty)
  double tolerance_deg = 2.0;  ///< poses closer than this (and tolerance_mm) are one motion
  double tolerance_mm = 10.0;
  int refine_iterations = 10;
};

/// The lowest-error local minimum at least one tolerance away from `best`, among the two IPPE
/// poses of the correspondences flattened onto their plane of least variance and the given
/// extra `seeds` (e.g. the last verified pose), each refined by Levenberg-Marquardt on the full
/// 3-D points. Needs >= 4 correspondences (else not found); never throws.
PoseAlternative alternative_pose(const Intrinsics& K, const Pose& best,
                                 const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<Eigen::Vector2d>& pixels,
                                 const std::vector<Pose>& seeds, const AlternativeSearch& search);

}  // namespace gv2r::core
