#include "core/verify/pnp_solver.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>

#include "core/common/subset.hpp"
#include "core/verify/ransac_pnp.hpp"
#include "core/verify/reprojection_jacobian.hpp"

namespace gv2r::core {
namespace {

std::vector<int> inliers_of(const std::vector<double>& errors, double threshold) {
  std::vector<int> inliers;
  for (size_t i = 0; i < errors.size(); ++i)
    if (errors[i] < threshold) inliers.push_back(static_cast<int>(i));
  return inliers;
}

// Refines T on the current inliers, re-selects inliers, and refines once more.
PnpSolution refine_and_score(const Intrinsics& K, const Pose& start,
                             const std::vector<Eigen::Vector3d>& points,
                             const std::vector<Eigen::Vector2d>& pixels,
                             const std::vector<int>& initial_inliers, const PnpOptions& options) {
  PnpSolution solution;
  if (initial_inliers.size() < 4) return solution;
  Pose T = refine_pose(K, start, subset(points, initial_inliers), subset(pixels, initial_inliers),
                       options.refine_iterations);
  auto errors = reprojection_errors(K, T, points, pixels);
  auto inliers = inliers_of(errors, options.inlier_threshold_px);
  if (inliers.size() < 4) return solution;
  if (inliers != initial_inliers) {
    T = refine_pose(K, T, subset(points, inliers), subset(pixels, inliers),
                    options.refine_iterations);
    errors = reprojection_errors(K, T, points, pixels);
    inliers = inliers_of(errors, options.inlier_threshold_px);
    if (inliers.size() < 4) return solution;
  }
  double sum = 0.0;
  for (int i : inliers) sum += errors[static_cast<size_t>(i)];
  solution.ok = true;
  solution.dT_camera = T;
  solution.inliers = std::move(inliers);
  solution.mean_inlier_error_px = sum / static_cast<double>(solution.inliers.size());
  return solution;
}

bool better(const PnpSolution& a, const PnpSolution& b) {
  if (!b.ok) return a.ok;
  if (!a.ok) return false;
  if (a.inliers.size() != b.inliers.size()) return a.inliers.size() > b.inliers.size();
  // Both refined to the same optimum differ by rounding only: keep the earlier (warm start).
  return a.mean_inlier_error_px < b.mean_inlier_error_px - 1e-9;
}

// cv::solvePnPRansac with EPnP minimal sets; false when it finds nothing or throws.
bool opencv_ransac(const Intrinsics& K, const std::vector<Eigen::Vector3d>& points,
                   const std::vector<Eigen::Vector2d>& pixels, const PnpOptions& options, Pose& T,
                   std::vector<int>& inliers) {
  std::vector<cv::Point3d> object_points;
  std::vector<cv::Point2d> image_points;
  object_points.reserve(points.size());
  image_points.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    object_points.emplace_back(points[i].x(), points[i].y(), points[i].z());
    image_points.emplace_back(pixels[i].x(), pixels[i].y());
  }
  cv::Mat rvec, tvec;
  try {
    if (!cv::solvePnPRansac(object_points, image_points, K.K_cv(), cv::noArray(), rvec, tvec, false,
                            options.ransac_iterations,
                            static_cast<float>(options.inlier_threshold_px),
                            options.ransac_confidence, inliers, cv::SOLVEPNP_EPNP))
      return false;
  } catch (const cv::Exception&) {
    return false;  // degenerate minimal sets can make EPnP throw; the frame is then invalid
  }
  T = pose_from_rvec_tvec(rvec, tvec);
  return true;
}

}  // namespace

Pose pose_from_rvec_tvec(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  Pose T = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = R(r, c);
    T.translation()(r) = tvec.at<double>(r);
  }
  return T;
}

std::vector<double> reprojection_errors(const Intrinsics& K, const Pose& T,
                                        const std::vector<Eigen::Vector3d>& points,
                                        const std::vector<Eigen::Vector2d>& pixels) {
  std::vector<double> errors(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d p = T * points[i];
    errors[i] =
        p.z() > 1e-6 ? (K.project(p) - pixels[i]).norm() : std::numeric_limits<double>::infinity();
  }
  return errors;
}

Pose refine_pose(const Intrinsics& K, const Pose& start, const std::vector<Eigen::Vector3d>& points,
                 const std::vector<Eigen::Vector2d>& pixels, int iterations) {
  Pose T = start;
  double lambda = 1e-3;
  auto cost_of = [&](const Pose& pose) {
    double cost = 0.0;
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d p = pose * points[i];
      if (p.z() <= 1e-6) return std::numeric_limits<double>::infinity();
      cost += (K.project(p) - pixels[i]).squaredNorm();
    }
    return cost;
  };
  double cost = cost_of(T);
  for (int it = 0; it < iterations; ++it) {
    // Left perturbation T <- exp(xi) T (reprojection_jacobian.hpp).
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d p = T * points[i];
      const Eigen::Matrix<double, 2, 6> J = reprojection_jacobian(K, p);
      const Eigen::Vector2d r = K.project(p) - pixels[i];
      H.noalias() += J.transpose() * J;
      g.noalias() += J.transpose() * r;
    }
    bool improved = false;
    for (int attempt = 0; attempt < 6 && !improved; ++attempt) {
      Eigen::Matrix<double, 6, 6> A = H;
      A.diagonal() *= 1.0 + lambda;
      A.diagonal().array() += 1e-12;
      const Eigen::Matrix<double, 6, 1> step = -A.ldlt().solve(g);
      Pose update = Pose::Identity();
      const double angle = step.head<3>().norm();
      if (angle > 1e-12)
        update.linear() = Eigen::AngleAxisd(angle, step.head<3>() / angle).toRotationMatrix();
      update.translation() = step.tail<3>();
      const Pose candidate = update * T;
      const double candidate_cost = cost_of(candidate);
      if (candidate_cost < cost) {
        const double gain = cost - candidate_cost;
        T = candidate;
        cost = candidate_cost;
        lambda = std::max(lambda * 0.3, 1e-9);
        improved = true;
        if (gain < 1e-10 * (1.0 + cost)) return T;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  return T;
}

PnpSolution solve_pnp(const Intrinsics& K, const std::vector<Eigen::Vector3d>& points,
                      const std::vector<Eigen::Vector2d>& pixels, const Pose* prior,
                      const PnpOptions& options) {
  PnpSolution best;
  const size_t n = points.size();
  if (n < 4) return best;
  if (prior) {
    const auto inliers = inliers_of(reprojection_errors(K, *prior, points, pixels),
                                    options.inlier_threshold_px * 2.0);
    best = refine_and_score(K, *prior, points, pixels, inliers, options);
    if (best.ok && best.inliers.size() >= options.warm_start_min_inlier_ratio * n) return best;
  }
  std::vector<int> ransac_inliers;
  Pose T = Pose::Identity();
  bool found = false;
  if (options.solver == RansacSolver::p3p) {
    RansacPnpOptions ransac_options;
    ransac_options.inlier_threshold_px = options.inlier_threshold_px;
    ransac_options.max_iterations = options.ransac_iterations;
    ransac_options.confidence = options.ransac_confidence;
    ransac_options.min_useful_inliers = options.min_useful_inliers;
    ransac_options.seed = options.seed;
    // A refined warm start that fell short is still the first hypothesis to beat.
    RansacPnpResult ransac =
        ransac_pnp(K, points, pixels, ransac_options, best.ok ? &best.dT_camera : nullptr);
    found = ransac.found;
    T = ransac.dT_camera;
    ransac_inliers = std::move(ransac.inliers);
  } else {
    found = opencv_ransac(K, points, pixels, options, T, ransac_inliers);
  }
  if (found) {
    PnpSolution ransac = refine_and_score(K, T, points, pixels, ransac_inliers, options);
    ransac.used_ransac = true;
    if (better(ransac, best)) best = ransac;
  }
  return best;
}

}  // namespace gv2r::core
