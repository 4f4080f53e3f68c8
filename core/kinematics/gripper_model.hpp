#pragma once
// The parallel-jaw gripper as the URDF describes it: TCP offset, stroke, finger and body
// geometry. The URDF (assets/rm75/rm75.urdf) is the only place gripper dimensions are written;
// everything here is read from the parsed model so measured values replace them in one place.
//
// TCP frame convention (docs/architecture.md, the URDF's `tcp` link): origin between the finger
// pads, z = approach direction (out of the flange), x = closing direction, y = z cross x. Units:
// metres.

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry/pose.hpp"

namespace gv2r::core {

/// A solid box: centre pose and full side lengths, both in the frame it is given in.
struct OrientedBox {
  Pose T_frame_box = Pose::Identity();
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
};

/// Names of the URDF elements the gripper model reads.
struct GripperSpec {
  std::string flange_link = "link_7";
  std::string tcp_link = "tcp";
  std::string finger_joint = "finger_left_joint";         ///< prismatic, drives the opening
  std::string mimic_finger_joint = "finger_right_joint";  ///< prismatic, <mimic> of finger_joint
};

struct GripperModel {
  Pose T_flange_tcp = Pose::Identity();
  double min_opening_m = 0.0;       ///< distance between the finger pads at the lower finger limit
  double max_opening_m = 0.0;       ///< ... at the upper finger limit: the usable stroke
  double finger_length_m = 0.0;     ///< extent of a finger along the approach (tcp z)
  double finger_width_m = 0.0;      ///< extent along tcp y
  double finger_thickness_m = 0.0;  ///< extent along the closing axis (tcp x)
  double fingertip_z_m = 0.0;       ///< tcp z of the fingertips (> 0: tips beyond the TCP)
  double finger_root_z_m = 0.0;     ///< tcp z where the fingers leave the palm
  /// Collision shapes rigidly attached to the flange (palm, housing, flange disc; cylinders as
  /// their bounding boxes), in the TCP frame (T_frame_box = T_tcp_box).
  std::vector<OrientedBox> body_boxes_tcp;

  /// Reads the model from a URDF. Throws InputError naming the file and the joint or link when
  /// the URDF is invalid, a named joint/link is missing, a finger joint is not prismatic, the
  /// finger link has no box collision shape, or the fingers do not open symmetrically.
  static GripperModel from_urdf_file(const std::filesystem::path& urdf_path,
                                     const GripperSpec& spec = {});
  static GripperModel from_urdf_string(const std::string& urdf_xml, const std::string& origin,
                                       const GripperSpec& spec = {});

  /// The two finger boxes in the TCP frame with the pads `opening_m` apart (clamped to the
  /// stroke): [0] on the +x side, [1] on the -x side.
  std::array<OrientedBox, 2> finger_boxes_tcp(double opening_m) const;
  /// The finger joint position that gives `opening_m` (clamped to the joint limits).
  double finger_joint_position(double opening_m) const;

  // Finger model filled by from_urdf_*: the boxes at finger joint position 0 ([0] the +x
  // finger, [1] the -x finger) and how far each moves per unit of the finger joint (TCP frame).
  std::array<OrientedBox, 2> fingers_at_zero_tcp{};
  std::array<Eigen::Vector3d, 2> finger_motion_per_unit_tcp{Eigen::Vector3d::Zero(),
                                                            Eigen::Vector3d::Zero()};
  double opening_at_zero_m = 0.0;       ///< pad distance at finger joint position 0
  double opening_per_joint_unit = 0.0;  ///< d(opening)/d(finger joint position)
  double finger_joint_lower = 0.0;
  double finger_joint_upper = 0.0;
};

}  // namespace gv2r::core
