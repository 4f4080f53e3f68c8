#include "core/geometry/rigid_fit.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gv2r::core {
namespace {

std::vector<Eigen::Vector3d> random_points(int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) points.emplace_back(u(rng), u(rng), 0.6 + u(rng));
  return points;
}

TEST(RigidFit, RecoversAKnownTransformExactly) {
  const Pose truth =
      make_pose({0.05, -0.02, 0.1}, Eigen::Vector3d(0.3, 1.0, 0.2).normalized(), 1.2);
  const auto from = random_points(20, 1);
  std::vector<Eigen::Vector3d> to;
  for (const auto& p : from) to.push_back(truth * p);
  const auto fit = fit_rigid_transform(from, to);
  ASSERT_TRUE(fit.has_value());
  // Matrices compared directly: an acos-based angle resolves only ~1e-8 rad near zero.
  EXPECT_LT((fit->T.linear() - truth.linear()).norm(), 1e-9);
  EXPECT_LT(translation_distance(fit->T, truth), 1e-9);
  EXPECT_LT(fit->rms_error_m, 1e-9);
  EXPECT_NEAR(fit->T.linear().determinant(), 1.0, 1e-12);
}

TEST(RigidFit, NoisyPointsGiveSmallErrorAndTheirRms) {
  const Pose truth = make_pose({0.0, 0.03, -0.05}, Eigen::Vector3d::UnitZ(), 0.7);
  const auto from = random_points(400, 2);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.001);
  std::vector<Eigen::Vector3d> to;
  for (const auto& p : from)
    to.push_back(truth * p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  const auto fit = fit_rigid_transform(from, to);
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT(rotation_distance(fit->T, truth), 0.005);     // rad
  EXPECT_LT(translation_distance(fit->T, truth), 0.001);  // m
  EXPECT_NEAR(fit->rms_error_m, std::sqrt(3.0) * 0.001, 0.0003);
}

TEST(RigidFit, ZeroWeightsExcludeOutliers) {
  const Pose truth = make_pose({0.1, 0.0, 0.0}, Eigen::Vector3d::UnitX(), -0.4);
  const auto from = random_points(10, 4);
  std::vector<Eigen::Vector3d> to;
  std::vector<double> weights;
  for (size_t i = 0; i < from.size(); ++i) {
    const bool outlier = i % 3 == 0;
    to.push_back(truth * from[i] +
                 (outlier ? Eigen::Vector3d(0.5, -0.3, 0.2) : Eigen::Vector3d::Zero()));
    weights.push_back(outlier ? 0.0 : 1.0);
  }
  const auto fit = fit_rigid_transform(from, to, weights);
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT((fit->T.linear() - truth.linear()).norm(), 1e-9);
  EXPECT_LT(translation_distance(fit->T, truth), 1e-9);
}

TEST(RigidFit, ANearReflectionIsFittedByAProperRotation) {
  // Planar points mirrored through their plane: the best proper rotation still exists.
  std::vector<Eigen::Vector3d> from{{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0.1, 0.1, 0.001}};
  std::vector<Eigen::Vector3d> to;
  for (const auto& p : from) to.emplace_back(p.x(), p.y(), -p.z());
  const auto fit = fit_rigid_transform(from, to);
  ASSERT_TRUE(fit.has_value());
  EXPECT_NEAR(fit->T.linear().determinant(), 1.0, 1e-12);
}

TEST(RigidFit, DegenerateInputsGiveNoFit) {
  EXPECT_FALSE(fit_rigid_transform({{0, 0, 1}, {1, 0, 1}}, {{0, 0, 1}, {1, 0, 1}}).has_value());
  const std::vector<Eigen::Vector3d> line{{0, 0, 1}, {0.1, 0, 1}, {0.2, 0, 1}, {0.3, 0, 1}};
  EXPECT_FALSE(fit_rigid_transform(line, line).has_value());
  const auto from = random_points(5, 5);
  EXPECT_FALSE(fit_rigid_transform(from, from, {1, 1, 0, 0, 0}).has_value());
  EXPECT_THROW(fit_rigid_transform(from, {from[0]}), std::invalid_argument);
}

}  // namespace
}  // namespace gv2r::core
