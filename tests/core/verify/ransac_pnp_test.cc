#include "core/verify/ransac_pnp.hpp"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <random>

#include "core/verify/pnp_solver.hpp"

namespace gv2r::core {
namespace {

Intrinsics camera() { return {640, 480, 612.41, 610.65, 314.25, 237.78}; }

struct Case {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> pixels;
  std::vector<int> true_inliers;
  Pose truth;
};

// 18 points on a 12 cm object 0.8 m away, a random pose, 1 px Gaussian noise, and `outliers`
// points moved 25-80 px off (so far beyond the 8 px threshold that the inlier set is unique).
Case noisy_case(uint64_t seed, int outliers) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.06, 0.06), angle(-0.8, 0.8);
  std::uniform_real_distribution<double> magnitude(25.0, 80.0), direction(0.0, 2 * M_PI);
  std::normal_distribution<double> noise(0.0, 1.0), axis(0.0, 1.0);
  const auto K = camera();
  Case c;
  c.truth = make_pose({u(rng), u(rng), 0.1 + u(rng)},
                      Eigen::Vector3d(axis(rng), axis(rng), axis(rng)), angle(rng));
  for (int i = 0; i < 18; ++i) {
    c.points.emplace_back(u(rng), u(rng), 0.8 + u(rng));
    Eigen::Vector2d q =
        K.project(c.truth * c.points.back()) + Eigen::Vector2d(noise(rng), noise(rng));
    if (i % 18 < outliers) {
      const double m = magnitude(rng), d = direction(rng);
      q += Eigen::Vector2d(m * std::cos(d), m * std::sin(d));
    } else {
      c.true_inliers.push_back(i);
    }
    c.pixels.push_back(q);
  }
  return c;
}

TEST(RansacIterationsNeeded, FollowsRansacTheory) {
  // log(1 - 0.99) / log(1 - 0.5^3) = 34.49 -> 35.
  EXPECT_EQ(ransac_iterations_needed(0.5, 3, 0.99, 100), 35);
  EXPECT_EQ(ransac_iterations_needed(0.5, 3, 0.99, 20), 20);
  // log(0.01) / log(1 - 0.8^3) = 6.46 -> 7.
  EXPECT_EQ(ransac_iterations_needed(0.8, 3, 0.99, 100), 7);
  EXPECT_EQ(ransac_iterations_needed(1.0, 3, 0.99, 100), 1);
  EXPECT_EQ(ransac_iterations_needed(0.0, 3, 0.99, 100), 100);
}

TEST(RansacPnp, FindsTheSameInliersAndPoseAsOpenCv) {
  // 40 cases with 1 px noise and 5 of 18 (28 %) outliers. Stated tolerances: the inlier set
  // equals cv::solvePnPRansac's (default flags, 8 px, 100 iterations) and the true one in every
  // case; after the same LM refinement on the inliers (solve_pnp) the p3p and opencv_epnp poses
  // agree to 1e-6 rad / 1e-6 m and are within 3 deg (rotation) / 30 mm (object centre, mostly
  // depth) of the truth (measured: 1.8 deg, 19 mm); the raw three-point hypotheses within 10 deg.
  const auto K = camera();
  for (uint64_t seed = 0; seed < 40; ++seed) {
    const Case c = noisy_case(seed, 5);
    RansacPnpOptions options;
    options.seed = seed;
    const RansacPnpResult ours = ransac_pnp(K, c.points, c.pixels, options);
    ASSERT_TRUE(ours.found) << seed;
    EXPECT_EQ(ours.inliers, c.true_inliers) << seed;
    EXPECT_LT(rotation_distance(ours.dT_camera, c.truth) * 180 / M_PI, 10.0) << seed;

    std::vector<cv::Point3d> object;
    std::vector<cv::Point2d> image;
    for (size_t i = 0; i < c.points.size(); ++i) {
      object.emplace_back(c.points[i].x(), c.points[i].y(), c.points[i].z());
      image.emplace_back(c.pixels[i].x(), c.pixels[i].y());
    }
    cv::Mat rvec, tvec;
    std::vector<int> opencv_inliers;
    ASSERT_TRUE(cv::solvePnPRansac(object, image, K.K_cv(), cv::noArray(), rvec, tvec, false, 100,
                                   8.0f, 0.99, opencv_inliers));
    EXPECT_EQ(ours.inliers, opencv_inliers) << seed;

    PnpOptions p3p, epnp;
    p3p.seed = seed;
    epnp.solver = RansacSolver::opencv_epnp;
    const PnpSolution a = solve_pnp(K, c.points, c.pixels, nullptr, p3p);
    const PnpSolution b = solve_pnp(K, c.points, c.pixels, nullptr, epnp);
    ASSERT_TRUE(a.ok && b.ok) << seed;
    EXPECT_EQ(a.inliers, b.inliers) << seed;
    EXPECT_LT(rotation_distance(a.dT_camera, b.dT_camera), 1e-6) << seed;
    EXPECT_LT(translation_distance(a.dT_camera, b.dT_camera), 1e-6) << seed;
    EXPECT_NEAR(a.mean_inlier_error_px, b.mean_inlier_error_px, 1e-6) << seed;
    const Eigen::Vector3d centre(0.0, 0.0, 0.8);  // of the object
    EXPECT_LT(rotation_distance(a.dT_camera, c.truth) * 180 / M_PI, 3.0) << seed;
    EXPECT_LT((a.dT_camera * centre - c.truth * centre).norm(), 0.030) << seed;
  }
}

TEST(RansacPnp, IsDeterministicPerSeed) {
  const auto K = camera();
  const Case c = noisy_case(7, 6);
  RansacPnpOptions options;
  options.seed = 3;
  const RansacPnpResult first = ransac_pnp(K, c.points, c.pixels, options);
  const RansacPnpResult again = ransac_pnp(K, c.points, c.pixels, options);
  ASSERT_TRUE(first.found);
  EXPECT_EQ(first.inliers, again.inliers);
  EXPECT_EQ(first.iterations, again.iterations);
  EXPECT_EQ(first.dT_camera.matrix(), again.dT_camera.matrix());  // bitwise
  options.seed = 4;  // another seed draws other sets but reaches the same consensus
  const RansacPnpResult other = ransac_pnp(K, c.points, c.pixels, options);
  EXPECT_EQ(other.inliers, first.inliers);
}

TEST(RansacPnp, StopsAdaptivelyAndWhenNoUsefulConsensusCanExist) {
  const auto K = camera();
  // Without outliers and noise the first minimal set explains every point: one iteration.
  Case clean = noisy_case(9, 0);
  for (size_t i = 0; i < clean.points.size(); ++i)
    clean.pixels[i] = K.project(clean.truth * clean.points[i]);
  RansacPnpOptions options;
  const RansacPnpResult quick = ransac_pnp(K, clean.points, clean.pixels, options);
  ASSERT_TRUE(quick.found);
  EXPECT_EQ(quick.iterations, 1);
  EXPECT_EQ(quick.inliers.size(), 18u);
  // Pixels with no rigid explanation: without a floor all 100 iterations run; with the
  // caller's floor of 9 of 18 inliers RANSAC stops after the 35 iterations that would have
  // found such a consensus with 99 % probability.
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> x(0, 640), y(0, 480);
  std::vector<Eigen::Vector2d> scattered;
  for (size_t i = 0; i < clean.points.size(); ++i) scattered.emplace_back(x(rng), y(rng));
  EXPECT_EQ(ransac_pnp(K, clean.points, scattered, options).iterations, 100);
  options.min_useful_inliers = 9;
  const RansacPnpResult hopeless = ransac_pnp(K, clean.points, scattered, options);
  EXPECT_EQ(hopeless.iterations, 35);
  EXPECT_LT(hopeless.inliers.size(), 9u);
  // A good initial hypothesis counts: with it the bound is reached at once.
  options.min_useful_inliers = 0;
  EXPECT_EQ(ransac_pnp(K, clean.points, clean.pixels, options, &clean.truth).iterations, 1);
}

TEST(RansacPnp, TooFewPointsAreNotFound) {
  const auto K = camera();
  const Case c = noisy_case(1, 0);
  const std::vector<Eigen::Vector3d> three(c.points.begin(), c.points.begin() + 3);
  const std::vector<Eigen::Vector2d> pixels(c.pixels.begin(), c.pixels.begin() + 3);
  EXPECT_FALSE(ransac_pnp(K, three, pixels, {}).found);
}

}  // namespace
}  // namespace gv2r::core
