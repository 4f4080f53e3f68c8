// Split-half consistency on known correspondences: a rigid object's halves agree within their
// noise; halves turned apart by a known angle are measured at that angle and far beyond their
// spread; too few points per half are not tested.

#include "core/verify/split_consistency.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/random.hpp"

namespace gv2r::core {
namespace {

Intrinsics camera() { return {640, 480, 612.41, 610.65, 314.25, 237.78}; }

std::vector<Eigen::Vector3d> object_points(int n, std::uint64_t seed) {
  Random random(seed);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i)
    points.push_back({random.uniform(-0.06, 0.06), random.uniform(-0.04, 0.04),
                      0.8 + random.uniform(-0.03, 0.03)});
  return points;
}

Pose motion() {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d(0.3, 1, 0.1).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.03, -0.01, 0.02);
  return T;
}

/// Pixels of the points under T, those with x > 0 turned by `bend_deg` about the vertical
/// through (0, 0, 0.8) first; Gaussian noise of `noise_px`.
std::vector<Eigen::Vector2d> pixels(const std::vector<Eigen::Vector3d>& points, const Pose& T,
                                    double bend_deg, double noise_px, std::uint64_t seed) {
  Random random(seed);
  const Eigen::Vector3d pivot(0, 0, 0.8);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(bend_deg * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : points) {
    const Eigen::Vector3d q = p.x() > 0 ? Eigen::Vector3d(pivot + R * (p - pivot)) : p;
    out.push_back(camera().project(T * q) +
                  noise_px * Eigen::Vector2d(random.normal(), random.normal()));
  }
  return out;
}

TEST(SplitConsistency, ARigidObjectsHalvesAgreeWithinTheirNoise) {
  const auto points = object_points(20, 1);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const SplitConsistency s =
        split_consistency(camera(), motion(), points, pixels(points, motion(), 0, 0.5, seed), 0.1);
    ASSERT_TRUE(s.tested);
    EXPECT_LT(std::max(s.rotation_z, s.translation_z), 4.0) << "seed " << seed;
  }
}

TEST(SplitConsistency, HalvesTurnedApartAreMeasuredAtTheirAngle) {
  const auto points = object_points(20, 2);
  const SplitConsistency s =
      split_consistency(camera(), motion(), points, pixels(points, motion(), 4.0, 0.2, 3), 0.1);
  ASSERT_TRUE(s.tested);
  EXPECT_NEAR(s.rotation_deg, 4.0, 1.5);
  EXPECT_GT(s.rotation_z, 3.0);
}

TEST(SplitConsistency, TooFewPointsPerHalfAreNotTested) {
  const auto points = object_points(8, 4);
  const SplitConsistency s =
      split_consistency(camera(), motion(), points, pixels(points, motion(), 4.0, 0.2, 5), 0.1);
  EXPECT_FALSE(s.tested);
}

}  // namespace
}  // namespace gv2r::core
