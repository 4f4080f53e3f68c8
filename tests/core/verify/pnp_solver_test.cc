#include "core/verify/pnp_solver.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gv2r::core {
namespace {

Intrinsics camera() { return {640, 480, 612.41, 610.65, 314.25, 237.78}; }

std::vector<Eigen::Vector3d> object_points(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.06, 0.06);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) points.emplace_back(u(rng), u(rng), 0.7 + u(rng));
  return points;
}

TEST(PnpSolver, RecoversAPoseExactlyWithoutNoise) {
  const auto K = camera();
  const auto points = object_points(18, 1);
  const Pose truth = make_pose({0.05, -0.02, 0.1}, Eigen::Vector3d(0.3, 1, 0.2), 0.8);
  std::vector<Eigen::Vector2d> pixels;
  for (const auto& p : points) pixels.push_back(K.project(truth * p));
  const PnpSolution s = solve_pnp(K, points, pixels, nullptr, {});
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.inliers.size(), 18u);
  EXPECT_LT(rotation_distance(s.dT_camera, truth), 1e-6);
  EXPECT_LT(translation_distance(s.dT_camera, truth), 1e-6);
  EXPECT_LT(s.mean_inlier_error_px, 1e-6);
}

TEST(PnpSolver, WarmStartAndRansacAgreeAndOutliersAreExcluded) {
  const auto K = camera();
  const auto points = object_points(18, 2);
  const Pose truth = make_pose({0.02, 0.01, 0.05}, Eigen::Vector3d(1, 0, 0), 0.3);
  std::vector<Eigen::Vector2d> pixels;
  for (const auto& p : points) pixels.push_back(K.project(truth * p));
  pixels[3] += Eigen::Vector2d(40, -25);
  pixels[11] += Eigen::Vector2d(-30, 50);
  const Pose near_truth = make_pose({0.025, 0.01, 0.05}, Eigen::Vector3d(1, 0, 0), 0.32);
  const PnpSolution warm = solve_pnp(K, points, pixels, &near_truth, {});
  const PnpSolution cold = solve_pnp(K, points, pixels, nullptr, {});
  for (const auto* s : {&warm, &cold}) {
    ASSERT_TRUE(s->ok);
    EXPECT_EQ(s->inliers.size(), 16u);
    EXPECT_EQ(std::count(s->inliers.begin(), s->inliers.end(), 3), 0);
    EXPECT_LT(rotation_distance(s->dT_camera, truth), 1e-6);
  }
  EXPECT_FALSE(warm.used_ransac);
  EXPECT_TRUE(cold.used_ransac);
  // A prior far from the truth must not trap the solver: RANSAC takes over.
  const Pose far_prior = make_pose({0.3, 0.0, 0.0}, Eigen::Vector3d(0, 1, 0), 1.5);
  const PnpSolution rescued = solve_pnp(K, points, pixels, &far_prior, {});
  ASSERT_TRUE(rescued.ok);
  EXPECT_TRUE(rescued.used_ransac);
  EXPECT_LT(rotation_distance(rescued.dT_camera, truth), 1e-6);
}

TEST(PnpSolver, TooFewPointsFail) {
  const auto K = camera();
  const auto points = object_points(3, 3);
  std::vector<Eigen::Vector2d> pixels;
  for (const auto& p : points) pixels.push_back(K.project(p));
  EXPECT_FALSE(solve_pnp(K, points, pixels, nullptr, {}).ok);
}

}  // namespace
}  // namespace gv2r::core
