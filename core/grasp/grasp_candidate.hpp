#pragma once
// A 6-DoF parallel-jaw grasp candidate in the robot base frame, in the project's TCP
// convention (core/kinematics/gripper_model.hpp): origin between the pads, z = approach,
// x = closing direction.

#include <string>

#include "core/geometry/pose.hpp"

namespace gv2r::core {

struct GraspCandidate {
  Pose T_base_tcp = Pose::Identity();
  double width_m = 0.0;  ///< object width across the closing axis (pad distance at contact)
  double score = 0.0;    ///< s_j: antipodal quality in [0, 1] (built-in) or the detector's score
  std::string source;    ///< "antipodal" (built-in sampler) or "anygrasp" (file)
};

}  // namespace gv2r::core
