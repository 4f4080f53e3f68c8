#include "core/verify/pose_ambiguity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/verify/pnp_solver.hpp"
#include "core/verify/pose_uncertainty.hpp"
#include "tests/fixtures/pinhole.hpp"

namespace gv2r::core {
namespace {

Intrinsics camera() { return fixtures::d435_camera(); }
using fixtures::project_all;

// `n` points on a square patch of half-size `half`, tilted 20 deg, `distance` ahead.
std::vector<Eigen::Vector3d> patch(int n, double half, double thickness, double distance) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitX()).toRotationMatrix();
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i)
    points.push_back(Eigen::Vector3d(0.02, 0.03, distance) +
                     tilt * Eigen::Vector3d(half * u(rng), half * u(rng), thickness * u(rng)));
  return points;
}

double sum_of_squares(const Pose& T, const std::vector<Eigen::Vector3d>& points,
                      const std::vector<Eigen::Vector2d>& pixels) {
  double sum = 0.0;
  for (double e : reprojection_errors(camera(), T, points, pixels)) sum += e * e;
  return sum;
}

TEST(PoseAmbiguity, FindsTheMirrorPoseOfAFarPlanarPatch) {
  // 8 anchors on a 12 cm flat patch at 1.2 m: the mirror pose about the line of sight is a
  // second minimum tens of degrees away that reprojects within a fraction of a pixel.
  const auto points = patch(8, 0.06, 0.0, 1.2);
  const Pose truth = Pose::Identity();
  const auto pixels = project_all(truth, points);
  AlternativeSearch search;
  search.sigma_px = 0.5;
  const PoseAlternative alternative = alternative_pose(camera(), truth, points, pixels, {}, search);
  ASSERT_TRUE(alternative.found);
  EXPECT_GT(rotation_distance(alternative.dT_camera, truth) * 180.0 / M_PI, 20.0);
  EXPECT_GE(alternative.separation, 1.0);
  const double rms = std::sqrt(sum_of_squares(alternative.dT_camera, points, pixels) / 8.0);
  EXPECT_LT(rms, 0.5);
  EXPECT_NEAR(alternative.chi2_gap, sum_of_squares(alternative.dT_camera, points, pixels) / 0.25,
              1e-9);
  EXPECT_LT(alternative.chi2_gap, 9.0);
  // It is a minimum: refinement from it stays there.
  const Pose again = refine_pose(camera(), alternative.dT_camera, points, pixels, 20);
  EXPECT_LT(rotation_distance(again, alternative.dT_camera) * 180.0 / M_PI, 0.05);
}

TEST(PoseAmbiguity, ASpreadObjectNearbyHasNoIndistinguishableAlternative) {
  // 12 anchors over a 16 cm deep object at 0.5 m: any other minimum fits far worse.
  auto points = patch(12, 0.08, 0.08, 0.5);
  const Pose truth = make_pose({0.01, 0.0, 0.02}, Eigen::Vector3d::UnitY(), 0.3);
  const auto pixels = project_all(truth, points);
  AlternativeSearch search;
  search.sigma_px = 0.5;
  const PoseAlternative alternative =
      alternative_pose(camera(), truth, points, pixels, {Pose::Identity()}, search);
  EXPECT_TRUE(!alternative.found || alternative.chi2_gap > 100.0) << alternative.chi2_gap;
}

TEST(PoseAmbiguity, ASeedNearTheBestIsTheSameMinimum) {
  const auto points = patch(8, 0.06, 0.0, 0.6);
  const Pose truth = Pose::Identity();
  const auto pixels = project_all(truth, points);
  const Pose near = make_pose({0.002, 0.0, 0.0}, Eigen::Vector3d::UnitX(), 0.01);
  AlternativeSearch search;
  const PoseAlternative alternative =
      alternative_pose(camera(), truth, points, pixels, {near}, search);
  // Whatever IPPE offers, the seed near the best converges to it and is not an alternative.
  if (alternative.found) {
    EXPECT_GT(rotation_distance(alternative.dT_camera, truth), 0.03);
  }
  EXPECT_FALSE(alternative_pose(camera(), truth, {points[0], points[1], points[2]},
                                {pixels[0], pixels[1], pixels[2]}, {}, search)
                   .found);  // three points: not searched
}

}  // namespace
}  // namespace gv2r::core
