#include "core/verify/pose_uncertainty.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>

#include "core/verify/pnp_solver.hpp"
#include "tests/fixtures/pinhole.hpp"

namespace gv2r::core {
namespace {

Intrinsics camera() { return fixtures::d435_camera(); }
using fixtures::project_all;

// `n` points in a box of half-sizes `half` (metres) centred `distance` in front of the camera.
std::vector<Eigen::Vector3d> box_points(int n, const Eigen::Vector3d& half, double distance,
                                        uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i)
    points.emplace_back(half.x() * u(rng), half.y() * u(rng), distance + half.z() * u(rng));
  return points;
}

Pose motion() {
  return make_pose({0.02, -0.03, 0.05}, Eigen::Vector3d(0.3, 1.0, 0.2).normalized(),
                   25.0 * M_PI / 180.0);
}

TEST(PoseUncertainty, PredictsTheScatterOfRefinedPosesUnderPixelNoise) {
  // 10 anchors on a 10 cm object at 0.7 m, 1 px Gaussian noise per coordinate: the predicted
  // one-sigma rotation and centroid errors along the worst directions bound the observed RMS
  // along those directions, and are within 35 % of the observed worst-axis RMS over 400 draws.
  const auto points = box_points(10, {0.05, 0.05, 0.03}, 0.7, 3);
  const Pose truth = motion();
  const auto exact = project_all(truth, points);
  const PoseUncertainty predicted = pose_uncertainty(camera(), truth, points, exact, 1.0);
  ASSERT_TRUE(predicted.determined);
  EXPECT_DOUBLE_EQ(predicted.noise_px, 1.0);  // exact pixels: the floor is the noise

  std::mt19937_64 rng(9);
  std::normal_distribution<double> noise(0.0, 1.0);
  Eigen::Matrix3d rotation_scatter = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d centroid_scatter = Eigen::Matrix3d::Zero();
  const Eigen::Vector3d c = centroid_of(points);
  const int draws = 400;
  for (int d = 0; d < draws; ++d) {
    auto pixels = exact;
    for (auto& q : pixels) q += Eigen::Vector2d(noise(rng), noise(rng));
    const Pose estimate = refine_pose(camera(), truth, points, pixels, 20);
    const Eigen::AngleAxisd delta(estimate.linear() * truth.linear().transpose());
    const Eigen::Vector3d omega = delta.axis() * delta.angle();
    rotation_scatter += omega * omega.transpose() / draws;
    const Eigen::Vector3d dc = estimate * c - truth * c;
    centroid_scatter += dc * dc.transpose() / draws;
  }
  const double observed_rotation_deg =
      std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(rotation_scatter)
                    .eigenvalues()
                    .maxCoeff()) *
      180.0 / M_PI;
  const double observed_centroid_mm =
      std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(centroid_scatter)
                    .eigenvalues()
                    .maxCoeff()) *
      1000.0;
  EXPECT_NEAR(predicted.rotation_std_deg, observed_rotation_deg, 0.35 * observed_rotation_deg);
  EXPECT_NEAR(predicted.translation_std_mm, observed_centroid_mm, 0.35 * observed_centroid_mm);
  std::cout << "[1 px noise] predicted " << predicted.rotation_std_deg << " deg / "
            << predicted.translation_std_mm << " mm, observed " << observed_rotation_deg
            << " deg / " << observed_centroid_mm << " mm\n";
}

TEST(PoseUncertainty, PointsWhoseDepthIsSpreadLoosenThePoseOnceItMovesAlongTheirRays) {
  // An approach (23 cm towards the camera, 6 cm sideways, 1 degree of turn) of 12 anchors at
  // 0.45 m whose tracked points lie off their depth by up to 2 cm along the first-frame ray: the
  // fitted pose absorbs much of that, so the prediction from pixel noise alone (0.1 px floor)
  // falls far short of the observed scatter; with each point's depth spread it is within 35 %.
  // Without motion the rays project where they did: the spreads change nothing.
  const auto points = box_points(12, {0.06, 0.06, 0.03}, 0.45, 5);
  const Pose truth = make_pose({-0.06, -0.04, -0.23}, Eigen::Vector3d(0.2, 1.0, 0.1).normalized(),
                               1.0 * M_PI / 180.0);
  const double spread = 0.02;
  const std::vector<double> spreads(points.size(), spread);
  const auto exact = project_all(truth, points);
  const PoseUncertainty pixel_only = pose_uncertainty(camera(), truth, points, exact, 0.1);
  const PoseUncertainty predicted = pose_uncertainty(camera(), truth, points, exact, 0.1, spreads);
  ASSERT_TRUE(predicted.determined);

  std::mt19937_64 rng(11);
  std::normal_distribution<double> depth_error(0.0, spread);
  Eigen::Matrix3d rotation_scatter = Eigen::Matrix3d::Zero();
  const int draws = 400;
  for (int d = 0; d < draws; ++d) {
    std::vector<Eigen::Vector3d> followed;
    for (const auto& p : points) followed.push_back(p * (1.0 + depth_error(rng) / p.z()));
    const Pose estimate = refine_pose(camera(), truth, points, project_all(truth, followed), 20);
    const Eigen::AngleAxisd delta(estimate.linear() * truth.linear().transpose());
    const Eigen::Vector3d omega = delta.axis() * delta.angle();
    rotation_scatter += omega * omega.transpose() / draws;
  }
  const double observed_deg =
      std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(rotation_scatter)
                    .eigenvalues()
                    .maxCoeff()) *
      180.0 / M_PI;
  EXPECT_LT(pixel_only.rotation_std_deg, 0.5 * observed_deg);
  EXPECT_NEAR(predicted.rotation_std_deg, observed_deg, 0.35 * observed_deg);
  std::cout << "[2 cm depth spread] pixel noise alone " << pixel_only.rotation_std_deg
            << " deg, with the spread " << predicted.rotation_std_deg << " deg, observed "
            << observed_deg << " deg\n";

  const auto at_rest = project_all(Pose::Identity(), points);
  EXPECT_NEAR(
      pose_uncertainty(camera(), Pose::Identity(), points, at_rest, 0.1, spreads).rotation_std_deg,
      pose_uncertainty(camera(), Pose::Identity(), points, at_rest, 0.1).rotation_std_deg, 1e-9);
}

TEST(PoseUncertainty, FewFarNearlyCoplanarAnchorsAreLooselyDetermined) {
  // The same noise: 6 anchors on a 6 cm patch 1 mm thick at 1.0 m leave the pose loose by
  // degrees, while 12 anchors over a 20 cm object at 0.5 m pin it to a fraction of one.
  const auto flat = box_points(6, {0.03, 0.03, 0.001}, 1.0, 5);
  const auto spread = box_points(12, {0.1, 0.1, 0.06}, 0.5, 5);
  const Pose T = motion();
  const auto loose = pose_uncertainty(camera(), T, flat, project_all(T, flat), 0.5);
  const auto tight = pose_uncertainty(camera(), T, spread, project_all(T, spread), 0.5);
  EXPECT_GT(loose.rotation_std_deg, 2.0);
  EXPECT_GT(loose.translation_std_mm, 5.0);
  EXPECT_LT(tight.rotation_std_deg, 0.3);
  EXPECT_LT(tight.translation_std_mm, 1.0);
}

TEST(PoseUncertainty, ResidualsAboveTheFloorSetTheNoise) {
  // 2 px Gaussian noise on 30 anchors: sigma is the 95 % upper bound estimated from the residual
  // of the fit (2n - 6 = 54 degrees of freedom: 2 px x 1.19), not the 0.5 px floor, and the
  // spread grows with it.
  const auto points = box_points(30, {0.05, 0.05, 0.03}, 0.7, 3);
  const Pose T = motion();
  auto pixels = project_all(T, points);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0.0, 2.0);
  for (auto& q : pixels) q += Eigen::Vector2d(noise(rng), noise(rng));
  const Pose fit = refine_pose(camera(), T, points, pixels, 20);
  const auto noisy = pose_uncertainty(camera(), fit, points, pixels, 0.5);
  const auto clean = pose_uncertainty(camera(), T, points, project_all(T, points), 0.5);
  EXPECT_NEAR(noisy.noise_px, 2.0 * std::sqrt(54.0 / chi2_lower_quantile(54.0)), 0.4);
  EXPECT_NEAR(chi2_lower_quantile(54.0), 38.12, 0.2);  // tables: chi^2_0.05(54) = 38.116
  EXPECT_NEAR(chi2_lower_quantile(4.0), 0.711, 0.03);
  EXPECT_NEAR(noisy.rotation_std_deg / clean.rotation_std_deg, noisy.noise_px / 0.5, 0.3);
}

TEST(PoseUncertainty, TooFewPointsOrPointsBehindTheCameraAreUndetermined) {
  const auto points = box_points(2, {0.05, 0.05, 0.03}, 0.7, 3);
  const auto u = pose_uncertainty(camera(), Pose::Identity(), points,
                                  project_all(Pose::Identity(), points), 0.5);
  EXPECT_FALSE(u.determined);
  EXPECT_TRUE(std::isinf(u.rotation_std_deg));
  const auto behind = box_points(6, {0.05, 0.05, 0.03}, -0.7, 3);
  EXPECT_FALSE(pose_uncertainty(camera(), Pose::Identity(), behind,
                                std::vector<Eigen::Vector2d>(6, Eigen::Vector2d(320, 240)), 0.5)
                   .determined);
}

TEST(PoseUncertainty, MotionDistanceIsInTolerancesOfRotationOrCentroidShift) {
  const Eigen::Vector3d c(0.0, 0.0, 0.8);
  const Pose a = Pose::Identity();
  // 1 deg about the centroid: half the 2 deg tolerance; the centroid does not move.
  Pose turn = Pose::Identity();
  turn.linear() = Eigen::AngleAxisd(M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  turn.translation() = c - turn.linear() * c;
  EXPECT_NEAR(motion_distance(a, turn, c, 2.0, 10.0), 0.5, 1e-9);
  // 25 mm of shift: 2.5 tolerances of 10 mm.
  const Pose shift = make_pose({0.0, 0.025, 0.0}, Eigen::Quaterniond::Identity());
  EXPECT_NEAR(motion_distance(a, shift, c, 2.0, 10.0), 2.5, 1e-9);
}

}  // namespace
}  // namespace gv2r::core
