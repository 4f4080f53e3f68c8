#pragma once
// Split-half consistency of a frame's pose (an addition to the paper): the frame's inliers are
// split in two along the principal axis of their first-frame 3-D positions and each half's
// pose is refined from the frame's pose. A rigid object moves both halves alike; a smoothly
// deforming one (a generated object that wobbles or bends) moves them differently, which a
// single pose averages into a biased motion with small residuals and a small pose spread.
// The halves' disagreement is measured at the whole set's centroid and in units of their
// combined one-sigma spread.

#include <Eigen/Core>
#include <vector>

#include "core/geometry/camera.hpp"
#include "core/geometry/pose.hpp"

namespace gv2r::core {

struct SplitConsistency {
  bool tested = false;          ///< both halves had at least kMinPointsPerHalf points
  double rotation_deg = 0.0;    ///< rotation between the halves' poses
  double translation_mm = 0.0;  ///< distance between the images of the centroid under them
  double rotation_z = 0.0;      ///< rotation_deg over the combined one-sigma
  double translation_z = 0.0;   ///< translation_mm over the combined one-sigma
};

inline constexpr int kMinPointsPerHalf = 5;

/// The halves' poses and their disagreement (see above) for the correspondences of pose T.
/// `depth_spread_m` as in pose_uncertainty (per point; empty = none).
SplitConsistency split_consistency(const Intrinsics& K, const Pose& T,
                                   const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<Eigen::Vector2d>& pixels,
                                   double noise_floor_px,
                                   const std::vector<double>& depth_spread_m = {});

}  // namespace gv2r::core
