#pragma once
// Per-frame relative pose of the first-frame anchor set from tracked pixels: RANSAC PnP (our
// P3P RANSAC, ransac_pnp.hpp, or OpenCV's solvePnPRansac with EPnP minimal sets) with an
// optional warm start from the previous frame's pose, then Levenberg-Marquardt refinement on
// the inliers.

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry/camera.hpp"
#include "core/geometry/pose.hpp"

namespace gv2r::core {

/// Which RANSAC draws the hypotheses.
enum class RansacSolver {
  p3p,          ///< ransac_pnp: P3P minimal sets, adaptive iteration count, seeded
  opencv_epnp,  ///< cv::solvePnPRansac with SOLVEPNP_EPNP (the straightforward way)
};

struct PnpOptions {
  double inlier_threshold_px = 8.0;
  int ransac_iterations = 200;  ///< at most (p3p stops earlier, see ransac_pnp.hpp)
  double ransac_confidence = 0.99;
  RansacSolver solver = RansacSolver::p3p;
  uint64_t seed = 0;  ///< of the p3p sampling
  /// Consensus size below which the caller rejects the frame anyway (0 = none); lets the p3p
  /// RANSAC stop once such a consensus has been ruled out with ransac_confidence.
  int min_useful_inliers = 0;
  /// When a prior pose is given and, after refinement, it explains at least this fraction of
  /// the points within the threshold, RANSAC is skipped (the common case in a smooth video).
  double warm_start_min_inlier_ratio = 0.9;
  int refine_iterations = 10;
};

struct PnpSolution {
  bool ok = false;
  Pose dT_camera = Pose::Identity();  ///< maps first-frame anchors to frame t
  std::vector<int> inliers;           ///< indices into the input points
  double mean_inlier_error_px = 0.0;  ///< e_{n,t}
  bool used_ransac = false;
};

/// The pose of an OpenCV rotation vector and translation (CV_64F, as solvePnP returns them).
Pose pose_from_rvec_tvec(const cv::Mat& rvec, const cv::Mat& tvec);

/// Reprojection residuals |q_i - Pi(K, T p_i)| in pixels (infinity for points behind the camera).
std::vector<double> reprojection_errors(const Intrinsics& K, const Pose& T,
                                        const std::vector<Eigen::Vector3d>& points,
                                        const std::vector<Eigen::Vector2d>& pixels);

/// Levenberg-Marquardt on the reprojection error of the given correspondences, starting at T.
Pose refine_pose(const Intrinsics& K, const Pose& T, const std::vector<Eigen::Vector3d>& points,
                 const std::vector<Eigen::Vector2d>& pixels, int iterations);

/// Solves for dT with p_pixels ~ Pi(K, dT p_points); needs >= 4 points. `prior` (may be null)
/// is the warm-start hypothesis.
PnpSolution solve_pnp(const Intrinsics& K, const std::vector<Eigen::Vector3d>& points,
                      const std::vector<Eigen::Vector2d>& pixels, const Pose* prior,
                      const PnpOptions& options);

}  // namespace gv2r::core
