#pragma once
// Physical plausibility of a recovered motion against the table the object stood on in O0 (an
// addition to the paper, `verify.support_check`). A rigid object cannot pass through its
// support. A motion that sinks the object's first-frame points into the support plane is a
// tracking or generation artefact, e.g. a video whose object shrinks reads as the object moving
// away from the camera, which for a camera looking down at a table is down into it.
//
// The support plane is fitted to O0's depth below and beside the object (the lower part of the
// image, object masks excluded; core/geometry/support_plane.hpp). Object points are O0's depth
// pixels inside the object mask, on a grid of at most about 2000 points. At every valid frame t
// the points move by dT_camera(t) and the height of their lowest tenth above the plane is
// compared with its height in O0 (a quantile, so that single depth outliers do not decide). An
// object standing on the plane in O0 (lowest tenth within 5 cm of it) cannot move down at all;
// one above it may move down to the plane. A frame that puts the object deeper than the
// allowed penetration violates the support.

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/plane_fit.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/verify/verification_result.hpp"

namespace gv2r::core {

class SupportCheck {
 public:
  /// The check for `scene`, or nullopt when no support plane can be fitted (no table in the
  /// lower part of the image) or the object mask holds too few valid depth pixels.
  static std::optional<SupportCheck> from_scene(const SceneBundle& scene,
                                                const cv::Mat& object_mask);
  SupportCheck(std::vector<Eigen::Vector3d> object_points, const Plane& support);

  /// A reason naming the first valid frame of `candidate` whose motion sinks the object more
  /// than `max_penetration_m` into the support plane; nullopt when no frame does.
  std::optional<std::string> violation(const CandidateResult& candidate,
                                       double max_penetration_m) const;

  const Plane& support() const { return support_; }
  const std::vector<Eigen::Vector3d>& object_points() const { return object_points_; }

 private:
  /// Signed distance above the plane of the lowest tenth of the points moved by `motion`.
  double low_quantile_height(const Pose& motion) const;

  std::vector<Eigen::Vector3d> object_points_;
  Plane support_;
};

}  // namespace gv2r::core
