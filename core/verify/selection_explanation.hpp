#pragma once
// Why each candidate was accepted or rejected and why the selected one won (the lines `run`
// and `verify` print): the acceptance statistics, the reject reason and the terms of the score
// C_n = e_mean + lambda_max e_max - lambda_v r_valid + lambda_s E_smooth (lower is better).

#include <optional>
#include <string>
#include <vector>

#include "core/verify/verification_result.hpp"
#include "core/verify/verify_params.hpp"

namespace gv2r::core {

/// "accepted, e_mean 0.41 px, e_max 1.20 px, r_valid 1.00, L_invalid 0" or
/// "rejected: <reason> (e_mean ..., r_valid ...)".
std::string candidate_verdict(const CandidateResult& candidate);

/// "C 0.53 = e_mean 0.41 + 0.2 x e_max 1.20 - 1.0 x r_valid 1.00 + 1.0 x E_smooth 0.88".
std::string score_terms(const CandidateResult& candidate, const VerifyParams& params);

/// "selected c3: lowest score of 4 accepted, C 0.53 = ...; next c1, C 0.71 = ...", "selected
/// c3: the only accepted candidate, C ..." or "selected none: no candidate accepted".
std::string selection_explanation(const std::vector<CandidateResult>& candidates,
                                  const std::optional<std::string>& selected,
                                  const VerifyParams& params);

/// One line of per-frame detail: "c3 t=12 valid, 17 inliers of 18 visible, e 0.41 px, pose
/// 1-sigma 0.3 deg / 1.1 mm" or "c3 t=12 INVALID (lost_anchors): <reason>".
std::string frame_detail(const std::string& candidate, const FrameEstimate& frame);

}  // namespace gv2r::core
