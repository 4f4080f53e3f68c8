#pragma once
// Collision of the gripper model (core/kinematics/gripper_model.hpp) with the observed scene:
// probe points spread over the surfaces of the finger boxes (at a given opening) and of the
// body boxes are posed at a TCP pose and tested against the scene's single-view occupancy and
// the table plane (core/grasp/grasp_scene.hpp).

#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/grasp/grasp_scene.hpp"
#include "core/kinematics/gripper_model.hpp"

namespace gv2r::core {

struct GripperCollision {
  int probes = 0;     ///< probes tested
  int colliding = 0;  ///< probes in occupied space or closer to the table than the clearance
  /// E_c of the grasp score: the colliding fraction of the probes, in [0, 1].
  double fraction() const { return probes > 0 ? static_cast<double>(colliding) / probes : 0.0; }
  bool collides() const { return colliding > 0; }
};

/// Probe points of the gripper in the TCP frame, built once per gripper model.
class GripperProbes {
 public:
  /// `spacing_m`: largest distance between neighbouring probes on a box face (> 0).
  GripperProbes(const GripperModel& gripper, double spacing_m);

  /// Tests the gripper at T_base_tcp with the pads `opening_m` apart. Fingers are tested
  /// before the body; with `stop_at_first` the test ends at the first colliding probe.
  GripperCollision check(const GraspScene& scene, const Pose& T_base_tcp, double opening_m,
                         double table_clearance_m, bool stop_at_first) const;

  size_t probe_count() const;

 private:
  const GripperModel* gripper_;
  std::vector<Eigen::Vector3d> finger_probes_box_[2];  ///< in each finger box's own frame
  std::vector<Eigen::Vector3d> body_probes_tcp_;
};

/// Probe points on the six faces of a box of `size_m` centred at its frame origin.
std::vector<Eigen::Vector3d> box_surface_probes(const Eigen::Vector3d& size_m, double spacing_m);

}  // namespace gv2r::core
