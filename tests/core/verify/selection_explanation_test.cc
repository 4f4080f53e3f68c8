// Why candidates were accepted or rejected and why the selected one won
// (core/verify/selection_explanation.hpp).

#include "core/verify/selection_explanation.hpp"

#include <gtest/gtest.h>

namespace gv2r::core {
namespace {

CandidateResult candidate(const std::string& name, bool accepted, double e_mean, double e_max,
                          double r_valid, double smoothness, const VerifyParams& p) {
  CandidateResult c;
  c.name = name;
  c.accepted = accepted;
  if (!accepted) c.reject_reason = "r_valid 0.50 < eta_v 0.80";
  c.e_mean = e_mean;
  c.e_max = e_max;
  c.r_valid = r_valid;
  c.smoothness = smoothness;
  c.score = e_mean + p.lambda_max * e_max - p.lambda_valid * r_valid + p.lambda_smooth * smoothness;
  return c;
}

TEST(SelectionExplanation, NamesTheWinnerItsScoreTermsAndTheRunnerUp) {
  const VerifyParams p;
  const std::vector<CandidateResult> all = {candidate("c0", true, 0.9, 2.0, 1.0, 0.5, p),
                                            candidate("c1", false, 0.3, 0.8, 0.5, 0.1, p),
                                            candidate("c2", true, 0.4, 1.0, 1.0, 0.1, p)};
  const std::string text = selection_explanation(all, std::string("c2"), p);
  // c2: 0.4 + 0.2 * 1.0 - 1.0 * 1.0 + 1.0 * 0.1 = -0.3; c0: 0.9 + 0.4 - 1 + 0.5 = 0.8.
  EXPECT_NE(text.find("selected c2: lowest score of 2 accepted, C -0.300 = e_mean 0.40 + 0.2 x "
                      "e_max 1.00 - 1 x r_valid 1.00 + 1 x E_smooth 0.100"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("; next c0, C 0.800"), std::string::npos) << text;
  EXPECT_EQ(text.find("c1"), std::string::npos) << text;  // rejected: not a contender
}

TEST(SelectionExplanation, OnlyOneAcceptedOrNone) {
  const VerifyParams p;
  const std::vector<CandidateResult> one = {candidate("c0", false, 0.3, 0.8, 0.5, 0.1, p),
                                            candidate("c1", true, 0.4, 1.0, 1.0, 0.1, p)};
  EXPECT_EQ(selection_explanation(one, std::string("c1"), p)
                .rfind("selected c1: the only accepted "
                       "candidate, C ",
                       0),
            0u);
  EXPECT_EQ(selection_explanation(one, std::nullopt, p), "selected none: no candidate accepted");
}

TEST(SelectionExplanation, VerdictsSayAcceptedOrRejectedWithTheReason) {
  const VerifyParams p;
  EXPECT_EQ(candidate_verdict(candidate("c0", true, 0.41, 1.2, 1.0, 0.1, p)),
            "accepted, e_mean 0.41 px, e_max 1.20 px, r_valid 1.00, L_invalid 0");
  EXPECT_EQ(candidate_verdict(candidate("c1", false, 0.3, 0.8, 0.5, 0.1, p)),
            "rejected: r_valid 0.50 < eta_v 0.80 (e_mean 0.30 px, e_max 0.80 px, r_valid 0.50, "
            "L_invalid 0)");
}

TEST(SelectionExplanation, FrameDetail) {
  FrameEstimate valid;
  valid.t = 12;
  valid.valid = true;
  valid.inliers = 17;
  valid.visible = 18;
  valid.reprojection_error_px = 0.41;
  valid.rotation_std_deg = 0.3;
  valid.translation_std_mm = 1.1;
  EXPECT_EQ(frame_detail("c3", valid),
            "c3 t=12 valid, 17 inliers of 18 visible, e 0.41 px, pose 1-sigma 0.30 deg / 1.1 mm");
  FrameEstimate invalid;
  invalid.t = 13;
  invalid.fault = FrameFault::lost_anchors;
  invalid.invalid_reason = "3 visible anchors < 4";
  EXPECT_EQ(frame_detail("c3", invalid), "c3 t=13 INVALID (lost_anchors): 3 visible anchors < 4");
}

}  // namespace
}  // namespace gv2r::core
