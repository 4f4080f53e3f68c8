#include "core/verify/pose_ambiguity.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "core/geometry/principal_axes.hpp"
#include "core/verify/pnp_solver.hpp"
#include "core/verify/pose_uncertainty.hpp"

namespace gv2r::core {
namespace {

double sum_of_squares(const Intrinsics& K, const Pose& T,
                      const std::vector<Eigen::Vector3d>& points,
                      const std::vector<Eigen::Vector2d>& pixels) {
  double sum = 0.0;
  for (double e : reprojection_errors(K, T, points, pixels)) sum += e * e;
  return sum;
}

// The two IPPE poses of the points projected onto their plane of least variance (IPPE needs
// exactly coplanar points; the refinement afterwards uses the true ones).
std::vector<Pose> planar_seeds(const Intrinsics& K, const std::vector<Eigen::Vector3d>& points,
                               const std::vector<Eigen::Vector2d>& pixels) {
  const PrincipalAxes principal = principal_axes(points);
  const Eigen::Vector3d& mean = principal.mean;
  const Eigen::Vector3d normal = principal.axes.col(0);
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d q = points[i] - normal * normal.dot(points[i] - mean);
    object.emplace_back(q.x(), q.y(), q.z());
    image.emplace_back(pixels[i].x(), pixels[i].y());
  }
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    cv::solvePnPGeneric(object, image, K.K_cv(), cv::noArray(), rvecs, tvecs, false,
                        cv::SOLVEPNP_IPPE);
  } catch (const cv::Exception&) {
    return {};  // a degenerate flattened set: no planar seeds
  }
  std::vector<Pose> seeds;
  for (size_t i = 0; i < rvecs.size() && i < tvecs.size(); ++i)
    seeds.push_back(pose_from_rvec_tvec(rvecs[i], tvecs[i]));
  return seeds;
}

}  // namespace

PoseAlternative alternative_pose(const Intrinsics& K, const Pose& best,
                                 const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<Eigen::Vector2d>& pixels,
                                 const std::vector<Pose>& seeds, const AlternativeSearch& search) {
  PoseAlternative alternative;
  if (points.size() < 4 || pixels.size() != points.size()) return alternative;
  std::vector<Pose> starts = planar_seeds(K, points, pixels);
  starts.insert(starts.end(), seeds.begin(), seeds.end());
  const Eigen::Vector3d centroid = centroid_of(points);
  const double best_ssr = sum_of_squares(K, best, points, pixels);
  const double variance = search.sigma_px * search.sigma_px;
  for (const Pose& start : starts) {
    const Pose T = refine_pose(K, start, points, pixels, search.refine_iterations);
    const double separation =
        motion_distance(T, best, centroid, search.tolerance_deg, search.tolerance_mm);
    if (!(separation >= 1.0)) continue;  // the same minimum (or a non-finite pose)
    const double gap = (sum_of_squares(K, T, points, pixels) - best_ssr) / variance;
    if (std::isfinite(gap) && gap < alternative.chi2_gap) {
      alternative.found = true;
      alternative.dT_camera = T;
      alternative.chi2_gap = gap;
      alternative.separation = separation;
    }
  }
  return alternative;
}

}  // namespace gv2r::core
