#include "core/trajectory/tcp_induction.hpp"

#include "core/common/error.hpp"

namespace gv2r::core {

TcpTrajectory induce_tcp_trajectory(const std::vector<MotionSample>& motion,
                                    const Pose& T_base_tcp0) {
  TcpTrajectory trajectory;
  trajectory.reserve(motion.size());
  for (const auto& sample : motion)
    trajectory.push_back({sample.t, sample.dT_base * T_base_tcp0, sample.verified});
  return trajectory;
}

TcpTrajectory induce_object_centre_copy(const std::vector<MotionSample>& motion,
                                        const Eigen::Vector3d& p_base_centre0,
                                        const Pose& T_base_tcp0, bool follow_rotation) {
  const Eigen::Vector3d offset_base = T_base_tcp0.translation() - p_base_centre0;
  TcpTrajectory trajectory;
  trajectory.reserve(motion.size());
  for (const auto& sample : motion) {
    Pose T = T_base_tcp0;
    T.translation() = sample.dT_base * p_base_centre0 + offset_base;
    if (follow_rotation) T.linear() = sample.dT_base.linear() * T_base_tcp0.linear();
    trajectory.push_back({sample.t, T, sample.verified});
  }
  return trajectory;
}

Eigen::Vector3d anchor_centroid_base(const AnchorSet& anchors, const Pose& T_base_camera) {
  require_input(!anchors.empty(), "anchor centroid: the anchor set is empty");
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& anchor : anchors) sum += anchor.p_camera;
  return T_base_camera * (sum / static_cast<double>(anchors.size()));
}

}  // namespace gv2r::core
