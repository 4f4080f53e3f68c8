// The motion-continuity rule on recovered motions with known steps: a steady motion, a still
// but noisy one and a steady turn pass; a translation or rotation jump between two frames is
// found and named; a gap of invalid frames spreads its step; the rule can be switched off.

#include "core/verify/motion_jump.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/random.hpp"

namespace gv2r::core {
namespace {

const std::vector<Eigen::Vector3d> kAnchors = {
    {0.0, 0.0, 0.6}, {0.05, 0.0, 0.6}, {0.0, 0.05, 0.62}, {0.05, 0.05, 0.61}};

/// Frames whose motion moves the anchors' centroid by position(t) and turns by angle(t) (rad)
/// about the camera's y axis through the centroid.
template <typename Position, typename Angle>
std::vector<FrameEstimate> frames_of(int count, Position position, Angle angle) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : kAnchors) c += p / static_cast<double>(kAnchors.size());
  std::vector<FrameEstimate> frames;
  for (int t = 0; t < count; ++t) {
    FrameEstimate f;
    f.t = t;
    f.valid = true;
    Pose turn = Pose::Identity();
    turn.linear() = Eigen::AngleAxisd(angle(t), Eigen::Vector3d::UnitY()).toRotationMatrix();
    Pose to_c = Pose::Identity(), from_c = Pose::Identity(), move = Pose::Identity();
    to_c.translation() = c;
    from_c.translation() = -c;
    move.translation() = position(t);
    f.dT_camera = move * to_c * turn * from_c;
    frames.push_back(f);
  }
  return frames;
}

Eigen::Vector3d along_x(double metres) { return Eigen::Vector3d(metres, 0, 0); }

TEST(MotionJump, ASteadyMotionAndASteadyTurnPass) {
  const VerifyParams params;
  const auto steady = frames_of(
      60, [](int t) { return along_x(0.004 * t); }, [](int) { return 0.0; });
  EXPECT_FALSE(motion_jump_failure(steady, kAnchors, params));
  const auto turn = frames_of(
      60, [](int) { return along_x(0); }, [](int t) { return 0.09 * t; });  // 5 deg per frame
  EXPECT_FALSE(motion_jump_failure(turn, kAnchors, params));
  // Starting from rest: 0 mm for ten frames, then 15 mm per frame.
  const auto start = frames_of(
      40, [](int t) { return along_x(t < 10 ? 0.0 : 0.015 * (t - 10)); }, [](int) { return 0.0; });
  EXPECT_FALSE(motion_jump_failure(start, kAnchors, params));
}

TEST(MotionJump, AStillObjectWithPoseNoiseOfAMillimetreAndADegreeIsNoJump) {
  Random random(5);
  std::vector<Eigen::Vector3d> offsets;
  std::vector<double> angles;
  for (int t = 0; t < 60; ++t) {
    offsets.push_back(Eigen::Vector3d(random.normal(), random.normal(), random.normal()) * 0.001);
    angles.push_back(random.normal() * M_PI / 180.0);
  }
  const auto noisy = frames_of(
      60, [&](int t) { return offsets[t]; }, [&](int t) { return angles[t]; });
  EXPECT_FALSE(motion_jump_failure(noisy, kAnchors, VerifyParams{}));
}

TEST(MotionJump, ATeleportIsFoundAndNamedWithItsStep) {
  const auto teleport = frames_of(
      60, [](int t) { return along_x(0.004 * t + (t >= 30 ? 0.08 : 0.0)); },
      [](int) { return 0.0; });
  const auto failure = motion_jump_failure(teleport, kAnchors, VerifyParams{});
  ASSERT_TRUE(failure);
  EXPECT_NE(failure->find("between frames 29 and 30: 84 mm per frame"), std::string::npos)
      << *failure;
  VerifyParams off;
  off.jump_check = false;
  EXPECT_FALSE(motion_jump_failure(teleport, kAnchors, off));
}

TEST(MotionJump, ARotationJumpIsFoundInDegrees) {
  const auto flip = frames_of(
      60, [](int) { return along_x(0); },
      [](int t) { return 0.01 * t + (t >= 20 ? 0.35 : 0.0); });  // 20 deg at once
  const auto failure = motion_jump_failure(flip, kAnchors, VerifyParams{});
  ASSERT_TRUE(failure);
  EXPECT_NE(failure->find("between frames 19 and 20"), std::string::npos) << *failure;
  EXPECT_NE(failure->find("deg per frame"), std::string::npos) << *failure;
}

TEST(MotionJump, AGapOfInvalidFramesSpreadsItsStep) {
  auto frames = frames_of(
      60, [](int t) { return along_x(0.004 * t); }, [](int) { return 0.0; });
  for (int t = 20; t < 30; ++t) frames[t].valid = false;
  EXPECT_FALSE(motion_jump_failure(frames, kAnchors, VerifyParams{}));
  const auto steps =
      motion_steps(frames, (kAnchors[0] + kAnchors[1] + kAnchors[2] + kAnchors[3]) / 4);
  bool spanned = false;
  for (const auto& s : steps)
    if (s.from_t == 19 && s.to_t == 30) {
      spanned = true;
      EXPECT_NEAR(s.translation_mm_per_frame, 4.0, 1e-6);
    }
  EXPECT_TRUE(spanned);
}

}  // namespace
}  // namespace gv2r::core
