#include "core/verify/candidate_statistics.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/text_format.hpp"

namespace gv2r::core {
namespace {}  // namespace

CandidateStatistics compute_statistics(const std::vector<FrameEstimate>& frames) {
  CandidateStatistics stats;
  int run = 0;
  double sum = 0.0;
  for (const auto& f : frames) {
    if (f.valid) {
      ++stats.valid_frames;
      sum += f.reprojection_error_px;
      stats.e_max = std::max(stats.e_max, f.reprojection_error_px);
      run = 0;
    } else {
      stats.L_invalid = std::max(stats.L_invalid, ++run);
    }
  }
  if (!frames.empty()) stats.r_valid = static_cast<double>(stats.valid_frames) / frames.size();
  if (stats.valid_frames > 0) stats.e_mean = sum / stats.valid_frames;
  return stats;
}

std::string invalid_frame_summary(const std::vector<FrameEstimate>& frames) {
  constexpr FrameFault kOrder[] = {FrameFault::lost_anchors,    FrameFault::degenerate,
                                   FrameFault::reprojection,    FrameFault::ambiguous,
                                   FrameFault::ill_conditioned, FrameFault::nonrigid};
  std::string summary;
  for (FrameFault fault : kOrder) {
    const auto n = std::count_if(frames.begin(), frames.end(), [fault](const FrameEstimate& f) {
      return !f.valid && f.fault == fault;
    });
    if (n > 0)
      summary += (summary.empty() ? "" : ", ") + std::to_string(n) + " " + to_string(fault);
  }
  return summary;
}

PoseSpread worst_pose_spread(const std::vector<FrameEstimate>& frames) {
  PoseSpread spread;
  bool any = false;
  for (const auto& f : frames) {
    if (!f.valid || !std::isfinite(f.rotation_std_deg)) continue;
    spread.rotation_std_deg = std::max(spread.rotation_std_deg, f.rotation_std_deg);
    spread.translation_std_mm = std::max(spread.translation_std_mm, f.translation_std_mm);
    any = true;
  }
  if (!any) spread.rotation_std_deg = spread.translation_std_mm = std::nan("");
  return spread;
}

std::optional<std::string> acceptance_failure(const CandidateStatistics& stats,
                                              const VerifyParams& params) {
  if (stats.valid_frames == 0) return std::string("no valid frame");
  std::vector<std::string> failures;
  if (!(stats.e_mean < params.eps_mean_px))
    failures.push_back(
        format_numbers("e_mean %.2f px >= eps_mean %.2f", stats.e_mean, params.eps_mean_px));
  if (!(stats.e_max < params.eps_max_px))
    failures.push_back(
        format_numbers("e_max %.2f px >= eps_max %.2f", stats.e_max, params.eps_max_px));
  if (!(stats.r_valid > params.eta_valid))
    failures.push_back(
        format_numbers("r_valid %.3f <= eta_v %.3f", stats.r_valid, params.eta_valid));
  if (!(stats.L_invalid < params.max_invalid_run))
    failures.push_back(
        format_numbers("L_invalid %.0f >= L_max %.0f", stats.L_invalid, params.max_invalid_run));
  if (failures.empty()) return std::nullopt;
  std::string joined;
  for (const auto& f : failures) joined += (joined.empty() ? "" : "; ") + f;
  return joined;
}

double motion_smoothness_px(const std::vector<FrameEstimate>& frames, const Intrinsics& K,
                            const std::vector<Eigen::Vector3d>& anchor_points) {
  double sum = 0.0;
  int count = 0;
  for (size_t t = 1; t + 1 < frames.size(); ++t) {
    if (!frames[t - 1].valid || !frames[t].valid || !frames[t + 1].valid) continue;
    double jerk = 0.0;
    for (const auto& p : anchor_points) {
      const Eigen::Vector2d a = K.project(frames[t - 1].dT_camera * p);
      const Eigen::Vector2d b = K.project(frames[t].dT_camera * p);
      const Eigen::Vector2d c = K.project(frames[t + 1].dT_camera * p);
      jerk += (a - 2.0 * b + c).norm();
    }
    sum += jerk / std::max<size_t>(1, anchor_points.size());
    ++count;
  }
  return count > 0 ? sum / count : 0.0;
}

double candidate_score(const CandidateStatistics& stats, double smoothness_px,
                       const VerifyParams& params) {
  return stats.e_mean + params.lambda_max * stats.e_max - params.lambda_valid * stats.r_valid +
         params.lambda_smooth * smoothness_px;
}

}  // namespace gv2r::core
