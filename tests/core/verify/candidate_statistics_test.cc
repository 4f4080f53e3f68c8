#include "core/verify/candidate_statistics.hpp"

#include <gtest/gtest.h>

#include "core/config/config.hpp"

namespace gv2r::core {
namespace {

std::vector<FrameEstimate> frames_from(const std::vector<double>& errors) {
  // Negative error = invalid frame.
  std::vector<FrameEstimate> frames;
  for (size_t t = 0; t < errors.size(); ++t) {
    FrameEstimate f;
    f.t = static_cast<int>(t);
    f.valid = errors[t] >= 0.0;
    f.reprojection_error_px = f.valid ? errors[t] : 0.0;
    frames.push_back(f);
  }
  return frames;
}

TEST(CandidateStatistics, HandComputedExample) {
  // 10 frames: 3 invalid in a row, 1 alone; valid errors 1,2,3,2,4,6 -> mean 3, max 6.
  const auto stats = compute_statistics(frames_from({1, 2, -1, -1, -1, 3, 2, -1, 4, 6}));
  EXPECT_EQ(stats.valid_frames, 6);
  EXPECT_DOUBLE_EQ(stats.r_valid, 0.6);
  EXPECT_EQ(stats.L_invalid, 3);
  EXPECT_DOUBLE_EQ(stats.e_mean, 3.0);
  EXPECT_DOUBLE_EQ(stats.e_max, 6.0);
}

TEST(CandidateStatistics, AcceptanceUsesStrictInequalitiesOfThePaper) {
  VerifyParams p = VerifyParams::from_config(Config());
  CandidateStatistics s;
  s.valid_frames = 10;
  s.r_valid = 0.9;
  s.L_invalid = 2;
  s.e_mean = 4.99;
  s.e_max = 11.99;
  EXPECT_FALSE(acceptance_failure(s, p).has_value());
  s.e_mean = 5.0;  // e_mean < eps_mean is required
  EXPECT_NE(acceptance_failure(s, p)->find("e_mean 5.00 px >= eps_mean 5.00"), std::string::npos);
  s.e_mean = 3.0;
  s.e_max = 12.0;
  EXPECT_NE(acceptance_failure(s, p)->find("e_max"), std::string::npos);
  s.e_max = 3.0;
  s.r_valid = 0.8;  // r_valid > eta_v is required
  EXPECT_NE(acceptance_failure(s, p)->find("r_valid"), std::string::npos);
  s.r_valid = 0.95;
  s.L_invalid = 10;  // L_invalid < L_max is required
  EXPECT_NE(acceptance_failure(s, p)->find("L_invalid"), std::string::npos);
  s.valid_frames = 0;
  EXPECT_EQ(*acceptance_failure(s, p), "no valid frame");
}

TEST(CandidateStatistics, ScoreIsTheWeightedSum) {
  VerifyParams p;
  p.lambda_max = 0.5;
  p.lambda_valid = 2.0;
  p.lambda_smooth = 3.0;
  CandidateStatistics s;
  s.e_mean = 2.0;
  s.e_max = 4.0;
  s.r_valid = 0.5;
  EXPECT_DOUBLE_EQ(candidate_score(s, 0.1, p), 2.0 + 2.0 - 1.0 + 0.3);
}

TEST(CandidateStatistics, SmoothnessIsZeroForConstantVelocityAndPositiveForJitter) {
  const Intrinsics K{640, 480, 600, 600, 320, 240};
  const std::vector<Eigen::Vector3d> points = {{0, 0, 1}, {0.1, 0, 1}, {0, 0.1, 1.1}};
  std::vector<FrameEstimate> frames(5);
  for (int t = 0; t < 5; ++t) {
    frames[t].valid = true;
    frames[t].dT_camera = Pose::Identity();
    frames[t].dT_camera.translation() = Eigen::Vector3d(0.01 * t, 0, 0);  // constant velocity in x
  }
  EXPECT_NEAR(motion_smoothness_px(frames, K, points), 0.0, 0.2);  // perspective makes it ~0
  frames[2].dT_camera.translation().y() = 0.01;                    // a 6 px jolt
  EXPECT_GT(motion_smoothness_px(frames, K, points), 2.0);
}

}  // namespace
}  // namespace gv2r::core
