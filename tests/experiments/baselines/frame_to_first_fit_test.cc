#include "experiments/baselines/frame_to_first_fit.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gv2r::exp {
namespace {

const core::Intrinsics kK{320, 240, 306.2, 305.3, 157.1, 118.9};

// Points on a 10 cm cube face-on at 0.6 m: frame 0 and the same points moved by `dT`, tracked
// exactly, with per-frame depth images holding each point's true z at its rounded pixel.
struct Moved {
  core::Tracks tracks;
  std::vector<cv::Mat> depth_m;
};

Moved moved_points(const std::vector<Eigen::Vector3d>& points, const core::Pose& dT) {
  Moved m{core::Tracks(2, static_cast<int>(points.size())), {}};
  for (int t = 0; t < 2; ++t) {
    cv::Mat depth(240, 320, CV_32F, cv::Scalar(0));
    for (size_t k = 0; k < points.size(); ++k) {
      const Eigen::Vector3d p = t == 0 ? points[k] : dT * points[k];
      const Eigen::Vector2d uv = kK.project(p);
      m.tracks.at(t, static_cast<int>(k)) = uv;
      m.tracks.alpha(t, static_cast<int>(k)) = 1.0;
      depth.at<float>(static_cast<int>(std::lround(uv.y())),
                      static_cast<int>(std::lround(uv.x()))) = static_cast<float>(p.z());
    }
    m.depth_m.push_back(depth);
  }
  return m;
}

std::vector<Eigen::Vector3d> cube_points(int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) points.emplace_back(u(rng), u(rng), 0.6 + u(rng));
  return points;
}

TEST(FrameToFirstFit, RecoversTheMotionOfLiftedTracks) {
  const core::Pose dT =
      core::make_pose({0.02, -0.01, 0.03}, Eigen::Vector3d(0, 1, 0.3).normalized(), 0.3);
  const Moved m = moved_points(cube_points(30, 1), dT);
  FrameToFirstFit fit(kK, 4);
  const auto first = fit.add(0, lift_tracks(m.tracks, 0, m.depth_m[0], kK, 0.5), m.tracks);
  EXPECT_TRUE(first.valid);
  EXPECT_TRUE(first.dT_camera.isApprox(core::Pose::Identity()));
  const auto second = fit.add(1, lift_tracks(m.tracks, 1, m.depth_m[1], kK, 0.5), m.tracks);
  ASSERT_TRUE(second.valid) << second.invalid_reason;
  EXPECT_EQ(second.inliers, 30);
  // Lifting at exact pixels with exact depth: only float depth rounding remains.
  EXPECT_LT(core::rotation_distance(second.dT_camera, dT), 1e-4);
  EXPECT_LT(core::translation_distance(second.dT_camera, dT), 1e-4);
  EXPECT_LT(second.reprojection_error_px, 0.01);
}

TEST(FrameToFirstFit, LowConfidenceOrInvalidDepthDropsPointsUntilTooFew) {
  const Moved moved = moved_points(cube_points(6, 2), core::Pose::Identity());
  core::Tracks tracks = moved.tracks;
  tracks.alpha(1, 0) = 0.2;  // below min_confidence
  tracks.alpha(1, 1) = 0.0;
  cv::Mat depth1 = moved.depth_m[1].clone();
  const Eigen::Vector2d uv2 = tracks.at(1, 2);
  depth1.at<float>(static_cast<int>(std::lround(uv2.y())), static_cast<int>(std::lround(uv2.x()))) =
      0.0f;
  const auto lifted = lift_tracks(tracks, 1, depth1, kK, 0.5);
  EXPECT_FALSE(lifted[0] || lifted[1] || lifted[2]);
  EXPECT_TRUE(lifted[3] && lifted[4] && lifted[5]);
  FrameToFirstFit fit(kK, 4);
  fit.add(0, lift_tracks(tracks, 0, moved.depth_m[0], kK, 0.5), tracks);
  const auto estimate = fit.add(1, lifted, tracks);
  EXPECT_FALSE(estimate.valid);
  EXPECT_NE(estimate.invalid_reason.find("only 3 points"), std::string::npos)
      << estimate.invalid_reason;
  EXPECT_THROW(FrameToFirstFit(kK, 2), std::invalid_argument);
}

}  // namespace
}  // namespace gv2r::exp
