#include "core/anchors/kmeans.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gv2r::core {
namespace {

std::vector<Eigen::Vector3d> three_blobs(uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 0.01);
  const Eigen::Vector3d centres[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0.5}};
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 300; ++i)
    points.push_back(centres[i % 3] + Eigen::Vector3d(n(rng), n(rng), n(rng)));
  return points;
}

TEST(KMeans, FindsSeparatedClusters) {
  const auto result = kmeans(three_blobs(1), 3, 50, 3, 42);
  ASSERT_EQ(result.centres.size(), 3u);
  for (const Eigen::Vector3d& expected :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0.5)}) {
    double best = 1e9;
    for (const auto& c : result.centres) best = std::min(best, (c - expected).norm());
    EXPECT_LT(best, 0.01);
  }
}

TEST(KMeans, IsDeterministicForASeed) {
  const auto points = three_blobs(2);
  const auto a = kmeans(points, 5, 50, 3, 7);
  const auto b = kmeans(points, 5, 50, 3, 7);
  ASSERT_EQ(a.centres.size(), b.centres.size());
  for (size_t i = 0; i < a.centres.size(); ++i) EXPECT_EQ(a.centres[i], b.centres[i]);
  EXPECT_EQ(a.labels, b.labels);
}

TEST(KMeans, FewerPointsThanClustersGivesOneClusterPerDistinctPoint) {
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {1, 1, 1}, {1, 1, 1}};
  const auto result = kmeans(points, 5, 10, 1, 0);
  EXPECT_EQ(result.centres.size(), 2u);
  EXPECT_DOUBLE_EQ(result.inertia, 0.0);
  EXPECT_TRUE(kmeans({}, 5, 10, 1, 0).centres.empty());
}

}  // namespace
}  // namespace gv2r::core
