#pragma once
// The RM75 + gripper MJCF, generated from the URDF (assets/rm75/rm75.urdf), which stays the
// single source of kinematic truth, of the mass properties and of the gripper dimensions.
// Every URDF link becomes an MJCF body of the same name at the joint origin, every movable
// joint an MJCF joint of the same name; collision shapes become geoms named
// "robot/<link>/<index>" in geom group kRobotGeomGroup.

#include <filesystem>
#include <string>
#include <vector>

#include "sim/model/xml_node.hpp"

namespace gv2r::sim {

/// Geom group of every robot geom (hide it with mjvOption::geomgroup[kRobotGeomGroup] = 0).
inline constexpr int kRobotGeomGroup = 2;

struct ArmJoint {
  std::string name;
  double lower_rad = 0, upper_rad = 0;
  double effort_nm = 0;
  double velocity_rad_s = 0;
};

/// Gripper dimensions, all read from the URDF.
struct GripperDescription {
  std::string finger_joint;        ///< the driven prismatic joint
  std::string mimic_finger_joint;  ///< the prismatic joint that mimics it
  std::vector<std::string> finger_links;
  std::string tcp_link;        ///< "tcp": centre between the finger pads, z = approach
  double finger_stroke_m = 0;  ///< per finger (upper limit of finger_joint)
  double max_opening_m = 0;    ///< between the pads, 2 * stroke
  double max_force_n = 0;      ///< finger joint effort limit
  double max_speed_m_s = 0;    ///< finger joint velocity limit
  double finger_length_m = 0;  ///< along the approach axis
  double tcp_offset_m = 0;     ///< flange -> tcp along the approach axis
};

/// What the rest of the twin needs to know about the robot.
struct RobotDescription {
  std::string name;
  std::string root_link;
  std::vector<ArmJoint> arm_joints;  ///< revolute joints from the base outwards
  std::string flange_link;           ///< child link of the last arm joint
  GripperDescription gripper;
};

/// Actuation and contact parameters the URDF does not carry (config section sim.arm/gripper).
struct RobotDynamicsOptions {
  std::vector<double> kp_nm_per_rad;         ///< position gain per arm joint
  std::vector<double> damping_nm_s_per_rad;  ///< joint damping (integrated implicitly)
  std::vector<double> armature_kg_m2;        ///< reflected rotor inertia per arm joint
  double finger_damping_n_s_per_m = 20.0;
  double finger_armature_kg = 0.05;
  std::vector<double> finger_friction = {1.0, 0.01, 0.001};  ///< slide, torsion, roll
};

/// The robot as MJCF fragments, ready to be placed into a scene.
struct RobotMjcf {
  XmlNode root_body{"body"};        ///< the root link body (static: it has no joint)
  std::vector<XmlNode> actuators;   ///< one per arm joint ("general", PD) + one motor per finger
  std::vector<XmlNode> equalities;  ///< mimic joints
};

/// Parses the URDF and extracts the description. Throws std::runtime_error when the file
/// does not parse or lacks the expected structure (7 revolute joints, two prismatic fingers,
/// a "tcp" link).
RobotDescription read_robot_description(const std::filesystem::path& urdf_path);

/// Emits the MJCF of the URDF at `urdf_path`. Throws std::runtime_error as above and for
/// unsupported geometry (meshes).
RobotMjcf robot_mjcf_from_urdf(const std::filesystem::path& urdf_path,
                               const RobotDynamicsOptions& options);

/// assets/rm75/rm75.urdf of this source tree.
std::filesystem::path default_robot_urdf();

}  // namespace gv2r::sim
