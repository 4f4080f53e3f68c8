#include "experiments/baselines/object_trajectory.hpp"

#include <gtest/gtest.h>

#include "experiments/baselines/rekep_style.hpp"

namespace gv2r::exp {
namespace {

TEST(ObjectTrajectory, SubgoalFramesEndAtTheFinalFrame) {
  EXPECT_EQ(subgoal_frames(40, 0), (std::vector<int>{39}));
  EXPECT_EQ(subgoal_frames(40, 1), (std::vector<int>{20, 39}));
  EXPECT_EQ(subgoal_frames(31, 2), (std::vector<int>{10, 20, 30}));
  EXPECT_EQ(subgoal_frames(2, 2), (std::vector<int>{1}));  // duplicates removed
}

TEST(ObjectTrajectory, InterpolationRotatesAboutTheObjectOrigin) {
  // A quarter turn about z through the object origin: half way, the origin stays put and the
  // rotation is an eighth turn (an interpolation of dT about the camera origin would move it).
  const Eigen::Vector3d origin(0.1, 0.0, 0.6);
  core::Pose turn = core::make_pose(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), M_PI / 2);
  turn.translation() = origin - turn.linear() * origin;
  const auto poses =
      interpolate_object_trajectory({0, 10}, {core::Pose::Identity(), turn}, origin, 14);
  ASSERT_EQ(poses.size(), 14u);
  EXPECT_LT((poses[5] * origin - origin).norm(), 1e-12);
  EXPECT_NEAR(core::rotation_angle(poses[5].linear()), M_PI / 4, 1e-9);
  EXPECT_LT(core::rotation_distance(poses[10], turn), 1e-12);
  EXPECT_LT(core::rotation_distance(poses[13], turn), 1e-12);  // held after the last key
  EXPECT_THROW(interpolate_object_trajectory({1, 10}, {turn, turn}, origin, 12),
               std::invalid_argument);
}

TEST(ObjectTrajectory, SmoothingRemovesJitterAndKeepsALinearMotion) {
  const Eigen::Vector3d origin(0.0, 0.0, 0.6);
  std::vector<core::Pose> clean, noisy;
  for (int t = 0; t < 30; ++t) {
    core::Pose T = core::make_pose({0.002 * t, 0.0, 0.0}, Eigen::Vector3d::UnitY(), 0.01 * t);
    T.translation() += origin - T.linear() * origin;
    clean.push_back(T);
    core::Pose jittered = T;
    jittered.translation().y() += (t % 2 ? 0.003 : -0.003);
    noisy.push_back(jittered);
  }
  const auto smoothed = smooth_object_trajectory(noisy, origin, 9, 2);
  double worst_noisy = 0, worst_smoothed = 0;
  for (int t = 4; t < 26; ++t) {
    worst_noisy = std::max(worst_noisy, core::translation_distance(noisy[t], clean[t]));
    worst_smoothed = std::max(worst_smoothed, core::translation_distance(smoothed[t], clean[t]));
  }
  EXPECT_LT(worst_smoothed, 0.25 * worst_noisy);
  EXPECT_EQ(smooth_object_trajectory(noisy, origin, 1, 0).size(), noisy.size());
}

TEST(ObjectTrajectory, BaseFrameMotionConjugatesByTheCameraPose) {
  const core::Pose T_base_camera =
      core::make_pose({0.9, 0.0, 0.4}, Eigen::Vector3d(1, 1, 0).normalized(), 2.0);
  const core::Pose dT_camera = core::make_pose({0.01, 0.02, 0.03}, Eigen::Vector3d::UnitX(), 0.3);
  const auto motion =
      base_frame_motion({core::Pose::Identity(), dT_camera}, {true, false}, T_base_camera);
  ASSERT_EQ(motion.size(), 2u);
  const Eigen::Vector3d p_camera(0.05, -0.02, 0.7);
  EXPECT_LT(
      (motion[1].dT_base * (T_base_camera * p_camera) - T_base_camera * (dT_camera * p_camera))
          .norm(),
      1e-12);
  EXPECT_TRUE(motion[0].verified);
  EXPECT_FALSE(motion[1].verified);
  EXPECT_EQ(motion[1].t, 1);
}

}  // namespace
}  // namespace gv2r::exp
