#include "core/verify/rigid_verifier.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/verify/candidate_statistics.hpp"
#include "core/verify/pnp_solver.hpp"

namespace gv2r::core {

bool nearly_collinear(const std::vector<Eigen::Vector3d>& points, double min_sigma_m) {
  if (points.size() < 3) return true;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) covariance += (p - mean) * (p - mean).transpose();
  covariance /= static_cast<double>(points.size());
  const Eigen::Vector3d eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvalues();
  // Ascending order: [1] is the second-largest variance.
  return std::sqrt(std::max(0.0, eigenvalues(1))) < min_sigma_m;
}

CandidateResult verify_candidate(const std::string& name, const AnchorSet& anchors,
                                 const Tracks& tracks, const Intrinsics& K,
                                 const VerifyParams& params) {
  CandidateResult result;
  result.name = name;
  PnpOptions options;
  options.inlier_threshold_px = params.ransac_threshold_px;
  options.ransac_iterations = params.ransac_iterations;
  options.ransac_confidence = params.ransac_confidence;
  options.warm_start_min_inlier_ratio = params.warm_start_min_inlier_ratio;
  options.solver = params.ransac_solver;
  options.seed = params.ransac_seed;
  // A frame needs this many inliers to be valid whatever its visible count (the rules below).
  const int survival_inliers =
      std::max(4, static_cast<int>(std::ceil(params.min_anchor_survival * tracks.anchors)));
  int invalid_frames = 0, invalid_run = 0;
  double visible_sum = 0.0;  // anchors surviving the visibility handling, summed over frames
  std::optional<std::string> stopped;

  std::vector<Eigen::Vector3d> anchor_points;
  for (const auto& a : anchors) anchor_points.push_back(a.p_camera);

  Pose prior = Pose::Identity();  // frame 0 of a video corresponds to the observation
  bool have_prior = params.warm_start;
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> pixels;
  for (int t = 0; t < tracks.frames; ++t) {
    FrameEstimate frame;
    frame.t = t;
    points.clear();
    pixels.clear();
    for (int k = 0; k < tracks.anchors; ++k) {
      const Eigen::Vector2d& q = tracks.at(t, k);
      if (tracks.alpha(t, k) < params.min_confidence || !K.contains(q.x(), q.y())) continue;
      points.push_back(anchor_points[static_cast<size_t>(k)]);
      pixels.push_back(q);
    }
    frame.visible = static_cast<int>(points.size());
    visible_sum += static_cast<double>(points.size());
    if (static_cast<int>(points.size()) < params.min_anchors) {
      frame.invalid_reason = "too few visible anchors";
    } else if (nearly_collinear(points, params.degeneracy_min_sigma_m)) {
      frame.invalid_reason = "anchors nearly collinear";
    } else {
      options.min_useful_inliers =
          params.ransac_early_exit
              ? std::max(survival_inliers,
                         static_cast<int>(std::ceil(params.min_inlier_ratio *
                                                    static_cast<double>(points.size()))))
              : 0;
      const PnpSolution solution =
          solve_pnp(K, points, pixels, have_prior ? &prior : nullptr, options);
      if (!solution.ok) {
        frame.invalid_reason = "PnP failed";
      } else if (solution.inliers.size() < params.min_inlier_ratio * points.size()) {
        frame.invalid_reason = "too few RANSAC inliers among the visible anchors";
        frame.inliers = static_cast<int>(solution.inliers.size());
      } else if (solution.inliers.size() < params.min_anchor_survival * tracks.anchors) {
        frame.invalid_reason = "too few RANSAC inliers among all anchors";
        frame.inliers = static_cast<int>(solution.inliers.size());
      } else {
        frame.valid = true;
        frame.inliers = static_cast<int>(solution.inliers.size());
        frame.reprojection_error_px = solution.mean_inlier_error_px;
        frame.dT_camera = solution.dT_camera;
        prior = solution.dT_camera;
        have_prior = params.warm_start;
      }
    }
    invalid_frames += frame.valid ? 0 : 1;
    invalid_run = frame.valid ? 0 : invalid_run + 1;
    const bool hopeless =
        invalid_run >= params.max_invalid_run ||
        static_cast<double>(tracks.frames - invalid_frames) <= params.eta_valid * tracks.frames ||
        (frame.valid && frame.reprojection_error_px >= params.eps_max_px);
    result.frames.push_back(frame);
    if (params.early_reject && params.filter && hopeless && t + 1 < tracks.frames) {
      stopped = "stopped early after frame " + std::to_string(t + 1) + " of " +
                std::to_string(tracks.frames) + " (statistics over those frames)";
      break;
    }
  }

  const CandidateStatistics stats = compute_statistics(result.frames);
  result.e_mean = stats.e_mean;
  result.e_max = stats.e_max;
  result.r_valid = stats.r_valid;
  result.L_invalid = stats.L_invalid;
  if (!result.frames.empty() && tracks.anchors > 0)
    result.anchor_survival =
        visible_sum / (static_cast<double>(result.frames.size()) * tracks.anchors);
  result.smoothness = motion_smoothness_px(result.frames, K, anchor_points);
  result.score = candidate_score(stats, result.smoothness, params);
  if (params.filter) {
    result.reject_reason = acceptance_failure(stats, params);
    if (stopped) result.reject_reason = *stopped + ": " + result.reject_reason.value_or("");
  } else if (stats.valid_frames < 2) {
    result.reject_reason = "fewer than 2 valid frames: no motion to transfer";
  }
  result.accepted = !result.reject_reason.has_value();
  return result;
}

int select_candidate(const std::vector<CandidateResult>& candidates, const VerifyParams& params) {
  int best = -1;
  for (size_t i = 0; i < candidates.size(); ++i) {
    if (!candidates[i].accepted) continue;
    if (!params.filter) return static_cast<int>(i);
    if (best < 0 || candidates[i].score < candidates[static_cast<size_t>(best)].score)
      best = static_cast<int>(i);
  }
  return best;
}

}  // namespace gv2r::core
