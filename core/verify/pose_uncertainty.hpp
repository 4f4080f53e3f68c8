#pragma once
// How well one frame's PnP pose is determined by its correspondences: the Gauss-Newton
// covariance of the 6-DoF pose, Sigma = sigma^2 (J^T J)^-1, with J the reprojection Jacobian of
// the inliers at the refined pose (reprojection_jacobian.hpp) and sigma the reprojection noise
// per image coordinate: the 95 % upper confidence bound of the noise estimated from the
// residuals (their sum of squares over the 5 % quantile of chi^2 with 2n - 6 degrees of
// freedom, so that a few anchors that happen to fit well do not claim a precise pose), and never
// below a floor. A small reprojection error does not prove a determined pose:
// few, close or nearly coplanar anchors leave directions of the pose (rotation about an axis in
// the image plane traded against translation) along which every anchor moves by a fraction of a
// pixel. Sigma measures exactly that.
//
// A tracker follows a window, not a pixel: where the window covers surfaces at several depths
// (leaves, a handle before a body), the point it follows lies somewhere among those depths, not
// necessarily at the anchor's own. That error is coherent over the frames -- it grows with the
// motion and the fitted pose absorbs much of it, so the residuals do not show it. Given each
// point's depth spread s (metres, along its first-frame ray), its correspondence's covariance
// is sigma^2 I + s^2 j j^T, with j the image motion per metre of first-frame depth under T
// (zero while T moves nothing along the rays, e.g. at the first frame); the PnP refinement
// weighs all pixels alike, so Sigma = H^-1 (sum J^T C J) H^-1 with H = sum J^T J.

#include <Eigen/Core>
#include <vector>

#include "core/geometry/camera.hpp"
#include "core/geometry/pose.hpp"

namespace gv2r::core {

struct PoseUncertainty {
  double noise_px = 0.0;  ///< sigma used, per image coordinate (px)
  /// One standard deviation of the rotation along its least determined axis (degrees).
  double rotation_std_deg = 0.0;
  /// One standard deviation of the anchors' centroid position along its least determined
  /// direction (millimetres): the object's translation, free of the lever arm of the camera
  /// origin.
  double translation_std_mm = 0.0;
  /// False when J^T J is singular (fewer than 3 points, or a degenerate configuration): the
  /// standard deviations are then infinite.
  bool determined = false;
};

/// Uncertainty of T (p_pixels ~ Pi(K, T p_points)) from the given correspondences (the frame's
/// inliers; first-frame points). `noise_floor_px` bounds sigma from below: a tracker's
/// localisation error is never zero even where the residual of a few anchors happens to be.
/// `depth_spread_m` (per point, same order; empty = none) is each point's depth spread s.
PoseUncertainty pose_uncertainty(const Intrinsics& K, const Pose& T,
                                 const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<Eigen::Vector2d>& pixels, double noise_floor_px,
                                 const std::vector<double>& depth_spread_m = {});

/// Difference between two poses of the same anchor set in units of a tolerance: the larger of
/// their relative rotation over `tolerance_deg` and the distance between the images of the
/// first-frame centroid `centroid` over `tolerance_mm`. Below 1 the poses are the same motion
/// for every purpose downstream.
double motion_distance(const Pose& a, const Pose& b, const Eigen::Vector3d& centroid,
                       double tolerance_deg, double tolerance_mm);

/// The 5 % quantile of the chi^2 distribution with `dof` degrees of freedom (Wilson-Hilferty
/// approximation: within 3 % for dof >= 4, below the exact value, so on the safe side, for 2).
double chi2_lower_quantile(double dof);

/// Mean of the points (zero for none).
Eigen::Vector3d centroid_of(const std::vector<Eigen::Vector3d>& points);

}  // namespace gv2r::core
