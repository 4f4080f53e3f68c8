#pragma once
// Phase 4b: the nominal TCP trajectory induced from the verified relative motion.
//   grasp-conditioned (the paper):  T_base_tcp(t) = dT_base(t) * T_base_tcp(0)
//   object-centre copy (baselines):  p_tcp(t) = c(t) + (p_tcp(0) - c(0)), c(t) = dT_base(t) c(0)
// Frames: base frame throughout; dT_base(t) maps first-frame points to frame t
// (core/verify/verification_result.hpp). Units: metres.

#include <Eigen/Core>
#include <vector>

#include "core/anchors/anchor_set.hpp"
#include "core/geometry/pose.hpp"
#include "core/verify/verification_result.hpp"

namespace gv2r::core {

struct TcpSample {
  int t = 0;  ///< frame index of the motion sample
  Pose T_base_tcp = Pose::Identity();
  bool verified = true;  ///< copied from the motion (false: interpolated frame)
};
using TcpTrajectory = std::vector<TcpSample>;

/// T_base_tcp(t) = dT_base(t) * T_base_tcp0 for every motion sample, in order.
TcpTrajectory induce_tcp_trajectory(const std::vector<MotionSample>& motion,
                                    const Pose& T_base_tcp0);

/// The object-centre copy variant: the TCP position follows the moved object centre plus the
/// constant initial offset (not rotated with the object). The orientation is
/// dR_base(t) * R_base_tcp0 when `follow_rotation`, else R_base_tcp0 throughout.
TcpTrajectory induce_object_centre_copy(const std::vector<MotionSample>& motion,
                                        const Eigen::Vector3d& p_base_centre0,
                                        const Pose& T_base_tcp0, bool follow_rotation = true);

/// Mean of the anchors' first-frame points, in the base frame (the object centre c(0) of the
/// copy variant). Throws InputError when there are no anchors.
Eigen::Vector3d anchor_centroid_base(const AnchorSet& anchors, const Pose& T_base_camera);

}  // namespace gv2r::core
