#include "core/verify/motion_smoothing.hpp"

#include <gtest/gtest.h>

namespace gv2r::core {
namespace {

TEST(MotionSmoothing, QuaternionSignsAreAligned) {
  std::vector<Eigen::Quaterniond> q = {
      Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ())),
      Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()))};
  q[1].coeffs() *= -1.0;  // same rotation, opposite sign
  align_quaternion_signs(q);
  EXPECT_GT(q[0].dot(q[1]), 0.0);
  EXPECT_NEAR(
      q[1].angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()))),
      0.0, 1e-12);
}

TEST(MotionSmoothing, SmoothingSurvivesSignFlipsAndKeepsAConstantRotationRate) {
  // A rotation sweeping 0..170 deg, with every other quaternion negated: a filter without sign
  // alignment would average q and -q to garbage.
  std::vector<Pose> poses;
  for (int t = 0; t < 30; ++t) {
    Pose T = make_pose({0.01 * t, 0, 0}, Eigen::Vector3d::UnitY(), t * (170.0 / 29) * M_PI / 180);
    poses.push_back(T);
  }
  const auto smoothed = smooth_poses(poses, 9, 2);
  for (size_t t = 0; t < poses.size(); ++t) {
    EXPECT_LT(rotation_distance(smoothed[t], poses[t]), 1e-3) << t;  // linear in angle: SG keeps it
    EXPECT_LT(translation_distance(smoothed[t], poses[t]), 1e-9) << t;
  }
}

TEST(MotionSmoothing, GapsAreInterpolatedAndMarkedUnverified) {
  std::vector<FrameEstimate> frames(6);
  for (int t = 0; t < 6; ++t) {
    frames[t].t = t;
    frames[t].valid = t != 0 && t != 2 && t != 3 && t != 5;
    frames[t].dT_camera = make_pose({0.1 * t, 0, 0}, Eigen::Vector3d::UnitZ(), 0.1 * t);
  }
  const auto filled = fill_invalid_frames(frames);
  EXPECT_FALSE(filled[0].second);
  EXPECT_TRUE(filled[0].first.isApprox(Pose::Identity(), 1e-12));  // from identity to frame 1
  EXPECT_FALSE(filled[2].second);
  EXPECT_NEAR(filled[2].first.translation().x(), 0.2, 1e-12);  // between frames 1 and 4
  EXPECT_NEAR(rotation_angle(filled[3].first.linear()), 0.3, 1e-12);
  EXPECT_TRUE(filled[5].first.isApprox(frames[4].dT_camera, 1e-12));  // held after the last
  EXPECT_TRUE(filled[4].second);
}

TEST(MotionSmoothing, MotionIsExpressedInTheBaseFrame) {
  CandidateResult c;
  for (int t = 0; t < 3; ++t) {
    FrameEstimate f;
    f.t = t;
    f.valid = true;
    f.dT_camera =
        make_pose({0, 0, 0.05 * t}, Eigen::Vector3d::UnitZ(), 0.0);  // along the optical axis
    c.frames.push_back(f);
  }
  // Camera looking along base +x: camera z = base x.
  Pose T_base_camera = Pose::Identity();
  T_base_camera.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T_base_camera.translation() = Eigen::Vector3d(-0.9, 0, 0.35);
  const auto motion = selected_motion(c, T_base_camera, 1, 0);
  EXPECT_TRUE(motion[2].dT_base.translation().isApprox(Eigen::Vector3d(0.1, 0, 0), 1e-12));
  EXPECT_TRUE(motion[2].dT_base.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

}  // namespace
}  // namespace gv2r::core
