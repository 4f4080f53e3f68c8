#include "core/verify/selection_explanation.hpp"

#include <cmath>
#include <cstdio>

namespace gv2r::core {
namespace {

std::string statistics(const CandidateResult& c) {
  char text[160];
  std::snprintf(text, sizeof(text), "e_mean %.2f px, e_max %.2f px, r_valid %.2f, L_invalid %d",
                c.e_mean, c.e_max, c.r_valid, c.L_invalid);
  return text;
}

}  // namespace

std::string candidate_verdict(const CandidateResult& candidate) {
  if (candidate.accepted) return "accepted, " + statistics(candidate);
  return "rejected: " + candidate.reject_reason.value_or("not accepted") + " (" +
         statistics(candidate) + ")";
}

std::string score_terms(const CandidateResult& c, const VerifyParams& params) {
  char text[200];
  std::snprintf(text, sizeof(text),
                "C %.3f = e_mean %.2f + %.2g x e_max %.2f - %.2g x r_valid %.2f + %.2g x "
                "E_smooth %.3f",
                c.score, c.e_mean, params.lambda_max, c.e_max, params.lambda_valid, c.r_valid,
                params.lambda_smooth, c.smoothness);
  return text;
}

std::string selection_explanation(const std::vector<CandidateResult>& candidates,
                                  const std::optional<std::string>& selected,
                                  const VerifyParams& params) {
  if (!selected) return "selected none: no candidate accepted";
  const CandidateResult* chosen = nullptr;
  const CandidateResult* runner_up = nullptr;
  int accepted = 0;
  for (const CandidateResult& c : candidates) {
    if (c.name == *selected) chosen = &c;
    if (!c.accepted) continue;
    ++accepted;
  }
  if (!chosen) return "selected " + *selected;
  for (const CandidateResult& c : candidates)
    if (c.accepted && &c != chosen && (!runner_up || c.score < runner_up->score)) runner_up = &c;
  std::string text = "selected " + *selected + ": ";
  if (!params.filter) return text + "the first candidate with a motion (verify.filter off)";
  text += accepted == 1 ? "the only accepted candidate, "
                        : "lowest score of " + std::to_string(accepted) + " accepted, ";
  text += score_terms(*chosen, params);
  if (runner_up) text += "; next " + runner_up->name + ", " + score_terms(*runner_up, params);
  return text;
}

std::string frame_detail(const std::string& candidate, const FrameEstimate& f) {
  char text[256];
  if (!f.valid) {
    std::snprintf(text, sizeof(text), "%s t=%d INVALID (%s): %s", candidate.c_str(), f.t,
                  to_string(f.fault), f.invalid_reason.c_str());
    return text;
  }
  std::snprintf(text, sizeof(text), "%s t=%d valid, %d inliers of %d visible, e %.2f px",
                candidate.c_str(), f.t, f.inliers, f.visible, f.reprojection_error_px);
  std::string line = text;
  if (std::isfinite(f.rotation_std_deg) && std::isfinite(f.translation_std_mm)) {
    std::snprintf(text, sizeof(text), ", pose 1-sigma %.2f deg / %.1f mm", f.rotation_std_deg,
                  f.translation_std_mm);
    line += text;
  }
  if (f.resolved_by_continuity) line += ", ambiguous (resolved by continuity)";
  return line;
}

}  // namespace gv2r::core
