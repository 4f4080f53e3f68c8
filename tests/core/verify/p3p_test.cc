#include "core/verify/p3p.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gv2r::core {
namespace {

TEST(RealRootsQuartic, FindsSimpleAndMultipleRootsAndLowersTheDegree) {
  std::array<double, 4> roots{};
  // (x - 1)(x - 2)(x + 3)(x - 0.5) = x^4 - 0.5 x^3 - 7 x^2 + 9.5 x - 3
  ASSERT_EQ(real_roots_quartic({-3.0, 9.5, -7.0, -0.5, 1.0}, roots), 4);
  EXPECT_NEAR(roots[0], -3.0, 1e-12);
  EXPECT_NEAR(roots[1], 0.5, 1e-12);
  EXPECT_NEAR(roots[2], 1.0, 1e-12);
  EXPECT_NEAR(roots[3], 2.0, 1e-12);
  EXPECT_EQ(real_roots_quartic({1.0, 0.0, 0.0, 0.0, 1.0}, roots), 0);  // x^4 + 1
  // (x - 1)^2 (x + 2)(x - 3) = x^4 - 3 x^3 - 3 x^2 + 11 x - 6: the double root once.
  ASSERT_EQ(real_roots_quartic({-6.0, 11.0, -3.0, -3.0, 1.0}, roots), 3);
  EXPECT_NEAR(roots[0], -2.0, 1e-12);
  EXPECT_NEAR(roots[1], 1.0, 1e-6);
  EXPECT_NEAR(roots[2], 3.0, 1e-12);
  // A vanishing x^4 term: 2 x^2 - 8 = 0.
  ASSERT_EQ(real_roots_quartic({-8.0, 0.0, 2.0, 0.0, 0.0}, roots), 2);
  EXPECT_NEAR(roots[0], -2.0, 1e-12);
  EXPECT_NEAR(roots[1], 2.0, 1e-12);
  EXPECT_EQ(real_roots_quartic({0.0, 0.0, 0.0, 0.0, 0.0}, roots), 0);
}

TEST(P3p, TheTruePoseIsAmongTheSolutions) {
  // 500 random triples of a 12 cm object 0.4-1.2 m away under random rotations: the true pose
  // is among the solutions to 1e-6 rad and 1e-6 m (tolerance stated; measured ~1e-10).
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-0.06, 0.06), depth(0.4, 1.2), angle(-M_PI, M_PI);
  std::normal_distribution<double> axis(0.0, 1.0);
  int found = 0;
  const int trials = 500;
  for (int trial = 0; trial < trials; ++trial) {
    std::array<Eigen::Vector3d, 3> points, bearings;
    for (auto& p : points) p = {u(rng), u(rng), u(rng)};
    const Pose truth = make_pose({u(rng), u(rng), depth(rng)},
                                 Eigen::Vector3d(axis(rng), axis(rng), axis(rng)), angle(rng));
    for (int i = 0; i < 3; ++i) bearings[i] = (truth * points[i]).normalized();
    std::array<Pose, 4> poses;
    const int n = solve_p3p(points, bearings, poses);
    EXPECT_LE(n, 4);
    bool hit = false;
    for (int s = 0; s < n; ++s) {
      // Every solution puts the three points on their rays.
      for (int i = 0; i < 3; ++i)
        EXPECT_GT((poses[s] * points[i]).normalized().dot(bearings[i]), 1.0 - 1e-9);
      hit = hit || (rotation_distance(poses[s], truth) < 1e-6 &&
                    translation_distance(poses[s], truth) < 1e-6);
    }
    found += hit ? 1 : 0;
  }
  EXPECT_EQ(found, trials);
}

TEST(P3p, DegenerateTriplesHaveNoSolution) {
  std::array<Pose, 4> poses;
  const std::array<Eigen::Vector3d, 3> collinear{
      Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.1, 0, 1), Eigen::Vector3d(0.2, 0, 1)};
  std::array<Eigen::Vector3d, 3> bearings;
  for (int i = 0; i < 3; ++i) bearings[i] = collinear[i].normalized();
  EXPECT_EQ(solve_p3p(collinear, bearings, poses), 0);
  const std::array<Eigen::Vector3d, 3> repeated{Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 1),
                                                Eigen::Vector3d(0.1, 0.1, 1)};
  EXPECT_EQ(solve_p3p(repeated, bearings, poses), 0);
}

}  // namespace
}  // namespace gv2r::core
