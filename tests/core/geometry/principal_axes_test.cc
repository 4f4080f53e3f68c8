// Principal axes of known point sets: the mean, the variances in ascending order and the axes
// along which the points spread.

#include "core/geometry/principal_axes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gv2r::core {
namespace {

TEST(PrincipalAxes, AFlatBoxOfPointsHasItsNormalFirstAndItsLongSideLast) {
  // A 2 x 6 x 4 grid of points spaced 0.1, 0.1, 0.01 m apart along x, y, z, about (1, 2, 3).
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 4; ++k)
        points.push_back(
            Eigen::Vector3d(1 + 0.1 * (i - 0.5), 2 + 0.1 * (j - 2.5), 3 + 0.01 * (k - 1.5)));
  const PrincipalAxes p = principal_axes(points);
  EXPECT_NEAR((p.mean - Eigen::Vector3d(1, 2, 3)).norm(), 0.0, 1e-12);
  // Variances of evenly spaced values: spacing^2 (n^2 - 1) / 12.
  EXPECT_NEAR(p.variances(0), 0.0001 * 15 / 12, 1e-12);
  EXPECT_NEAR(p.variances(1), 0.01 * 3 / 12, 1e-12);
  EXPECT_NEAR(p.variances(2), 0.01 * 35 / 12, 1e-12);
  EXPECT_NEAR(std::abs(p.axes.col(0).z()), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(p.axes.col(1).x()), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(p.axes.col(2).y()), 1.0, 1e-9);
}

TEST(PrincipalAxes, NoPointsGiveZeroVariances) {
  const PrincipalAxes p = principal_axes({});
  EXPECT_EQ(p.variances, Eigen::Vector3d::Zero());
  EXPECT_EQ(p.mean, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace gv2r::core
