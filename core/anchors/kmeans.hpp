#pragma once
// Seeded, deterministic KMeans (k-means++ initialisation, Lloyd iterations) on small point
// sets. Used by Phase 1 on the depth-aware features [u/W, v/H, D/d_s]. Written here instead of
// cv::kmeans so that the result depends only on the seed, not on OpenCV's global RNG state.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace gv2r::core {

struct KMeansResult {
  std::vector<Eigen::Vector3d> centres;
  std::vector<int> labels;  ///< per input point, index into centres
  double inertia = 0.0;     ///< sum of squared distances to the assigned centres
};

/// Clusters `points` into min(k, number of distinct points) clusters. The best of `attempts`
/// runs (lowest inertia) is returned; the same inputs and seed always give the same result.
/// k <= 0 or an empty input gives an empty result.
KMeansResult kmeans(const std::vector<Eigen::Vector3d>& points, int k, int iterations, int attempts,
                    uint64_t seed);

}  // namespace gv2r::core
