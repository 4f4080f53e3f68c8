#pragma once
// Trajectory-level statistics of one candidate exactly as the paper defines them
// (Eq. valid_ratio_invalid_segment, reprojection_statistics, acceptance set A, score C_n).

#include <optional>
#include <string>
#include <vector>

#include "core/geometry/camera.hpp"
#include "core/verify/verification_result.hpp"
#include "core/verify/verify_params.hpp"

namespace gv2r::core {

struct CandidateStatistics {
  double r_valid = 0.0;  ///< |T_valid| / T
  int L_invalid = 0;     ///< longest run of consecutive invalid frames
  double e_mean = 0.0;   ///< mean of e_{n,t} over valid frames (px); 0 when none is valid
  double e_max = 0.0;    ///< max of e_{n,t} over valid frames (px)
  int valid_frames = 0;
};

CandidateStatistics compute_statistics(const std::vector<FrameEstimate>& frames);

/// Invalid frames counted by fault, in FrameFault order, e.g. "12 lost_anchors, 3 ambiguous"
/// (empty when every frame is valid).
std::string invalid_frame_summary(const std::vector<FrameEstimate>& frames);

/// The largest pose standard deviations over the valid frames (NaN when none was estimated).
struct PoseSpread {
  double rotation_std_deg = 0.0;
  double translation_std_mm = 0.0;
};
PoseSpread worst_pose_spread(const std::vector<FrameEstimate>& frames);

/// Why the candidate is outside the acceptance set A, or nullopt when it is inside:
/// e_mean < eps_mean, e_max < eps_max, r_valid > eta_v, L_invalid < L_max (and at least one
/// valid frame). Every failed condition is named with its value.
std::optional<std::string> acceptance_failure(const CandidateStatistics& stats,
                                              const VerifyParams& params);

/// E_smooth: mean over interior frames t with t-1, t, t+1 valid of the mean second difference
/// (pixels) of the anchors reprojected by the recovered motion -- the image-space jerk of the
/// recovered rigid motion, in the same unit as the residual terms of C_n.
double motion_smoothness_px(const std::vector<FrameEstimate>& frames, const Intrinsics& K,
                            const std::vector<Eigen::Vector3d>& anchor_points);

/// C_n = e_mean + lambda_max e_max - lambda_v r_valid + lambda_s E_smooth (lower is better).
double candidate_score(const CandidateStatistics& stats, double smoothness_px,
                       const VerifyParams& params);

}  // namespace gv2r::core
