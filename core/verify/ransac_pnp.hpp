#pragma once
// RANSAC over minimal P3P sets for the per-frame PnP of Phase 3: seeded sampling, every P3P
// solution scored on all points, the adaptive iteration count of RANSAC theory, and a floor on
// the inlier ratio below which a consensus is of no use to the caller (so a frame that cannot
// become valid stops as soon as that is established with the requested confidence). No
// allocation per iteration.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/geometry/camera.hpp"
#include "core/geometry/pose.hpp"

namespace gv2r::core {

struct RansacPnpOptions {
  double inlier_threshold_px = 8.0;  ///< reprojection error below which a point is an inlier
  int max_iterations = 100;          ///< minimal sets drawn at most
  double confidence = 0.99;          ///< probability of drawing one all-inlier set
  /// Consensus size below which the caller has no use for the result (0 = none). Iterations
  /// stop once a consensus of at least this size would have been found with `confidence`.
  int min_useful_inliers = 0;
  uint64_t seed = 0;  ///< the same seed and input give the same result
};

struct RansacPnpResult {
  bool found = false;                 ///< a hypothesis with >= 4 inliers
  Pose dT_camera = Pose::Identity();  ///< best hypothesis (unrefined)
  std::vector<int> inliers;           ///< its inliers, ascending indices into the input
  int iterations = 0;                 ///< minimal sets drawn
};

/// Iterations RANSAC needs to draw one all-inlier minimal set of `sample_size` points with
/// probability `confidence` at inlier ratio `inlier_ratio`, capped at `max_iterations`.
int ransac_iterations_needed(double inlier_ratio, int sample_size, double confidence,
                             int max_iterations);

/// Best pose with pixels ~ Pi(K, dT points) by consensus (more inliers, then lower summed
/// squared inlier error). `initial` (may be null) is scored first as an extra hypothesis.
/// Needs >= 4 points (else not found); never throws.
RansacPnpResult ransac_pnp(const Intrinsics& K, const std::vector<Eigen::Vector3d>& points,
                           const std::vector<Eigen::Vector2d>& pixels,
                           const RansacPnpOptions& options, const Pose* initial = nullptr);

}  // namespace gv2r::core
