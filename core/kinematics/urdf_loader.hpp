#pragma once
// Internal to core/kinematics: parses a URDF with urdfdom and checks what the kinematic chain
// and the gripper model rely on. Not part of the public kinematics API (use
// KinematicChain::from_urdf_file / GripperModel::from_urdf_file instead).

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace gv2r::core::urdf_loader {

/// Parses URDF text. `origin` (normally the file path) prefixes every error message.
/// Throws InputError when the text is not a valid URDF (urdfdom's own reason is included, e.g.
/// the joint whose parent link is missing) or when a limited joint has lower > upper.
urdf::ModelInterfaceSharedPtr parse(const std::string& urdf_xml, const std::string& origin);

/// Reads and parses a file; throws InputError naming the file when it cannot be read.
urdf::ModelInterfaceSharedPtr parse_file(const std::string& path);

/// The child link of the deepest revolute joint below `base_link` (the flange of a serial arm).
/// Throws InputError when there is none or when two branches are equally deep.
std::string last_revolute_link(const urdf::ModelInterface& model, const std::string& base_link,
                               const std::string& origin);

/// The mesh file names of every visual and collision shape (e.g. "package://..."), in link order.
std::vector<std::string> mesh_files(const urdf::ModelInterface& model);

/// urdfdom pose -> Eigen isometry (T_parent_child).
Eigen::Isometry3d to_isometry(const urdf::Pose& pose);
inline Eigen::Vector3d to_vector(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

}  // namespace gv2r::core::urdf_loader
