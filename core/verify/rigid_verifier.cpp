#include "core/verify/rigid_verifier.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/common/subset.hpp"
#include "core/common/text_format.hpp"
#include "core/geometry/principal_axes.hpp"
#include "core/verify/candidate_statistics.hpp"
#include "core/verify/motion_jump.hpp"
#include "core/verify/pnp_solver.hpp"
#include "core/verify/pose_ambiguity.hpp"
#include "core/verify/pose_uncertainty.hpp"
#include "core/verify/split_consistency.hpp"

namespace gv2r::core {
namespace {

void invalidate(FrameEstimate& frame, FrameFault fault, std::string reason) {
  frame.valid = false;
  frame.fault = fault;
  frame.invalid_reason = std::move(reason);
}

// The per-frame rules of Phase 3 over one candidate's tracks. The last verified pose is the
// warm start of the next frame and the reference that resolves an ambiguous one (frame 0 of a
// video is the observation itself, so the chain starts at the identity).
class FrameVerifier {
 public:
  FrameVerifier(const AnchorSet& anchors, const Tracks& tracks, const Intrinsics& K,
                const VerifyParams& params)
      : tracks_(tracks), K_(K), params_(params) {
    for (const auto& a : anchors) {
      anchor_points_.push_back(a.p_camera);
      anchor_spreads_.push_back(a.depth_spread_m);
    }
    options_.inlier_threshold_px = params.ransac_threshold_px;
    options_.ransac_iterations = params.ransac_iterations;
    options_.ransac_confidence = params.ransac_confidence;
    options_.warm_start_min_inlier_ratio = params.warm_start_min_inlier_ratio;
    options_.solver = params.ransac_solver;
    options_.seed = params.ransac_seed;
    survival_inliers_ =
        std::max(4, static_cast<int>(std::ceil(params.min_anchor_survival * tracks.anchors)));
  }

  const std::vector<Eigen::Vector3d>& anchor_points() const { return anchor_points_; }

  FrameEstimate verify(int t) {
    FrameEstimate frame;
    frame.t = t;
    collect_visible(t);
    frame.visible = static_cast<int>(points_.size());
    if (frame.visible < params_.min_anchors) {
      invalidate(frame, FrameFault::lost_anchors, "too few visible anchors");
    } else if (frame.visible < survival_inliers_) {
      // No consensus among these can reach min_anchor_survival of all anchors.
      invalidate(frame, FrameFault::lost_anchors, "too few visible anchors among all anchors");
    } else if (nearly_collinear(points_, params_.degeneracy_min_sigma_m)) {
      invalidate(frame, FrameFault::degenerate, "anchors nearly collinear");
    } else if (solve(frame) && check_ambiguity(frame)) {
      check_conditioning(frame);
    }
    if (frame.valid) {
      last_verified_ = frame.dT_camera;
      last_verified_t_ = t;
    }
    return frame;
  }

 private:
  void collect_visible(int t) {
    points_.clear();
    spreads_.clear();
    pixels_.clear();
    for (int k = 0; k < tracks_.anchors; ++k) {
      const Eigen::Vector2d& q = tracks_.at(t, k);
      if (tracks_.alpha(t, k) < params_.min_confidence || !K_.contains(q.x(), q.y())) continue;
      points_.push_back(anchor_points_[static_cast<size_t>(k)]);
      spreads_.push_back(anchor_spreads_[static_cast<size_t>(k)]);
      pixels_.push_back(q);
    }
  }

  // RANSAC PnP and the inlier rules; true when the frame passes them (frame valid so far).
  bool solve(FrameEstimate& frame) {
    const double visible = static_cast<double>(points_.size());
    options_.min_useful_inliers =
        params_.ransac_early_exit
            ? std::max(survival_inliers_,
                       static_cast<int>(std::ceil(params_.min_inlier_ratio * visible)))
            : 0;
    const Pose* prior = params_.warm_start ? &last_verified_ : nullptr;
    const PnpSolution solution = solve_pnp(K_, points_, pixels_, prior, options_);
    if (!solution.ok) {
      invalidate(frame, FrameFault::reprojection, "PnP failed");
      return false;
    }
    frame.inliers = static_cast<int>(solution.inliers.size());
    if (solution.inliers.size() < params_.min_inlier_ratio * visible) {
      invalidate(frame, FrameFault::reprojection,
                 "too few RANSAC inliers among the visible anchors");
      return false;
    }
    if (solution.inliers.size() < params_.min_anchor_survival * tracks_.anchors) {
      invalidate(frame, FrameFault::reprojection, "too few RANSAC inliers among all anchors");
      return false;
    }
    inlier_points_ = subset(points_, solution.inliers);
    inlier_pixels_ = subset(pixels_, solution.inliers);
    inlier_spreads_ = subset(spreads_, solution.inliers);
    frame.valid = true;
    frame.reprojection_error_px = solution.mean_inlier_error_px;
    frame.dT_camera = solution.dT_camera;
    record_uncertainty(frame);
    return true;
  }

  void record_uncertainty(FrameEstimate& frame) {
    uncertainty_ = pose_uncertainty(K_, frame.dT_camera, inlier_points_, inlier_pixels_,
                                    params_.pose_noise_floor_px, inlier_spreads_);
    frame.rotation_std_deg = uncertainty_.rotation_std_deg;
    frame.translation_std_mm = uncertainty_.translation_std_mm;
  }

  // A second pose that fits as well: take the one continuous with the last verified pose, or
  // count the frame invalid when continuity cannot tell them apart.
  bool check_ambiguity(FrameEstimate& frame) {
    AlternativeSearch search;
    search.sigma_px = uncertainty_.noise_px;
    search.tolerance_deg = params_.motion_tolerance_deg;
    search.tolerance_mm = params_.motion_tolerance_mm;
    const PoseAlternative alternative = alternative_pose(K_, frame.dT_camera, inlier_points_,
                                                         inlier_pixels_, {last_verified_}, search);
    frame.ambiguity_chi2 = alternative.chi2_gap;
    if (!alternative.found || alternative.chi2_gap >= params_.ambiguity_chi2) return true;
    const Eigen::Vector3d c = centroid_of(inlier_points_);
    const double to_best =
        motion_distance(frame.dT_camera, last_verified_, c, params_.motion_tolerance_deg,
                        params_.motion_tolerance_mm);
    const double to_other =
        motion_distance(alternative.dT_camera, last_verified_, c, params_.motion_tolerance_deg,
                        params_.motion_tolerance_mm);
    const bool in_reach = frame.t - last_verified_t_ <= params_.max_invalid_run;
    if (in_reach && to_other <= params_.continuity_ratio * to_best) {
      frame.dT_camera = alternative.dT_camera;
      const auto errors = reprojection_errors(K_, frame.dT_camera, inlier_points_, inlier_pixels_);
      double sum = 0.0;
      for (double e : errors) sum += e;
      frame.reprojection_error_px = sum / static_cast<double>(errors.size());
      record_uncertainty(frame);
      frame.resolved_by_continuity = true;
    } else if (in_reach && to_best <= params_.continuity_ratio * to_other) {
      frame.resolved_by_continuity = true;
    } else {
      invalidate(frame, FrameFault::ambiguous,
                 format_numbers("ambiguous: a pose %.1f tolerances away fits within chi2 %.2f and "
                                "continuity cannot choose",
                                alternative.separation, alternative.chi2_gap));
      return false;
    }
    return true;
  }

  bool check_conditioning(FrameEstimate& frame) {
    if (!params_.pose_gate) return true;
    if (uncertainty_.rotation_std_deg > params_.max_rotation_std_deg ||
        uncertainty_.translation_std_mm > params_.max_translation_std_mm) {
      invalidate(frame, FrameFault::ill_conditioned,
                 format_numbers("ill-conditioned: pose 1-sigma %.2f deg / %.1f mm",
                                uncertainty_.rotation_std_deg, uncertainty_.translation_std_mm));
      return false;
    }
    return !params_.split_check || check_split(frame);
  }

  // The two halves of the inliers must move as one body (split_consistency.hpp).
  bool check_split(FrameEstimate& frame) {
    const SplitConsistency split =
        split_consistency(K_, frame.dT_camera, inlier_points_, inlier_pixels_,
                          params_.pose_noise_floor_px, inlier_spreads_);
    const bool apart = split.rotation_deg > params_.motion_tolerance_deg ||
                       split.translation_mm > params_.motion_tolerance_mm;
    const bool significant =
        split.rotation_z > params_.split_sigma || split.translation_z > params_.split_sigma;
    if (!split.tested || !apart || !significant) return true;
    invalidate(frame, FrameFault::nonrigid,
               format_numbers("non-rigid: the two halves of the anchors move %.1f deg / %.0f mm "
                              "apart",
                              split.rotation_deg, split.translation_mm));
    return false;
  }

  const Tracks& tracks_;
  const Intrinsics& K_;
  const VerifyParams& params_;
  PnpOptions options_;
  int survival_inliers_ = 4;
  std::vector<Eigen::Vector3d> anchor_points_, points_, inlier_points_;
  std::vector<double> anchor_spreads_, spreads_, inlier_spreads_;
  std::vector<Eigen::Vector2d> pixels_, inlier_pixels_;
  PoseUncertainty uncertainty_;
  Pose last_verified_ = Pose::Identity();
  int last_verified_t_ = 0;
};

// True once the candidate can no longer enter A (early rejection).
bool hopeless(const FrameEstimate& frame, int invalid_run, int invalid_frames, int frames,
              const VerifyParams& params) {
  return invalid_run >= params.max_invalid_run ||
         static_cast<double>(frames - invalid_frames) <= params.eta_valid * frames ||
         (frame.valid && frame.reprojection_error_px >= params.eps_max_px);
}

// A generated video starts at the observation it was conditioned on, and its motion is
// measured from there: frame 0 must be verified, and within one motion tolerance of the
// identity. A frame 0 farther away shows another view (e.g. a video framed as a crop of the
// camera image but read as the whole of it), and its motion would start with a jump; an
// invalid frame 0 leaves the same jump unseen, hidden before the first valid frame.
std::optional<std::string> start_failure(const std::vector<FrameEstimate>& frames,
                                         const std::vector<Eigen::Vector3d>& anchor_points,
                                         const VerifyParams& params) {
  if (frames.empty() || frames.front().t != 0) return std::nullopt;
  if (!frames.front().valid)
    return "frame 0 is invalid (" + frames.front().invalid_reason +
           "): the motion cannot be tied to the observation O0";
  const Pose& first = frames.front().dT_camera;
  const Eigen::Vector3d c = centroid_of(anchor_points);
  if (motion_distance(first, Pose::Identity(), c, params.motion_tolerance_deg,
                      params.motion_tolerance_mm) <= 1.0)
    return std::nullopt;
  return format_numbers(
      "frame 0 is %.1f deg / %.0f mm from the observation (the video does not start at O0)",
      rotation_distance(first, Pose::Identity()) * 180.0 / M_PI, (first * c - c).norm() * 1000.0);
}

}  // namespace

bool nearly_collinear(const std::vector<Eigen::Vector3d>& points, double min_sigma_m) {
  if (points.size() < 3) return true;
  // Ascending order: [1] is the second-largest variance.
  return std::sqrt(std::max(0.0, principal_axes(points).variances(1))) < min_sigma_m;
}

CandidateResult verify_candidate(const std::string& name, const AnchorSet& anchors,
                                 const Tracks& tracks, const Intrinsics& K,
                                 const VerifyParams& unscaled) {
  const VerifyParams params = unscaled.at_image_width(K.width);
  CandidateResult result;
  result.name = name;
  FrameVerifier verifier(anchors, tracks, K, params);
  int invalid_frames = 0, invalid_run = 0;
  double visible_sum = 0.0;  // anchors surviving the visibility handling, summed over frames
  std::optional<std::string> stopped;
  for (int t = 0; t < tracks.frames; ++t) {
    const FrameEstimate frame = verifier.verify(t);
    visible_sum += static_cast<double>(frame.visible);
    invalid_frames += frame.valid ? 0 : 1;
    invalid_run = frame.valid ? 0 : invalid_run + 1;
    result.frames.push_back(frame);
    if (params.early_reject && params.filter && t + 1 < tracks.frames &&
        hopeless(frame, invalid_run, invalid_frames, tracks.frames, params)) {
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
  result.smoothness = motion_smoothness_px(result.frames, K, verifier.anchor_points());
  result.score = candidate_score(stats, result.smoothness, params);
  if (params.filter) {
    result.reject_reason = acceptance_failure(stats, params);
    for (const auto& failure :
         {start_failure(result.frames, verifier.anchor_points(), params),
          motion_jump_failure(result.frames, verifier.anchor_points(), params)})
      if (failure)
        result.reject_reason =
            result.reject_reason ? *result.reject_reason + "; " + *failure : *failure;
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
