#include "core/geometry/plane_fit.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gv2r::core {
namespace {

TEST(PlaneFit, FindsThePlaneAmongOutliers) {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> coordinate(-0.5, 0.5);
  std::normal_distribution<double> noise(0.0, 0.001);
  const Eigen::Vector3d normal = Eigen::Vector3d(0.1, -1.0, 0.2).normalized();
  const double offset = 0.3;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 600; ++i) {
    Eigen::Vector3d p(coordinate(random), coordinate(random), coordinate(random));
    if (i % 3 != 0) p -= (normal.dot(p) + offset + noise(random)) * normal;  // 2/3 on the plane
    points.push_back(p);
  }
  const auto fit = fit_plane_ransac(points, 0.005);
  ASSERT_TRUE(fit.has_value());
  const double sign = fit->plane.normal.dot(normal) > 0 ? 1.0 : -1.0;
  EXPECT_GT(sign * fit->plane.normal.dot(normal), 0.9999);
  EXPECT_NEAR(sign * fit->plane.offset, offset, 0.002);
  EXPECT_GE(fit->inliers, 400);
}

TEST(PlaneFit, NeedsThreePointsThatSpanAPlane) {
  EXPECT_FALSE(fit_plane_ransac({{0, 0, 0}, {1, 0, 0}}, 0.01).has_value());
  EXPECT_FALSE(fit_plane_ransac({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, 0.01).has_value());
}

}  // namespace
}  // namespace gv2r::core
