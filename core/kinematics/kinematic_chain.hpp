#pragma once
// The arm's serial kinematic chain, parsed from a URDF with urdfdom: base_link -> flange link
// through the movable joints on that path (the RM75's joint_1..joint_7, all revolute), then the
// configured TCP offset (tool_frame.hpp). Fixed joints are
// folded into the neighbouring joint origins. A KinematicChain is immutable after construction
// and safe to share between threads; IK scratch space is a separate IkWorkspace
// (core/kinematics/ik_solver.hpp), as MuJoCo separates mjModel and mjData.
//
// Frames: every pose returned is T_base_<link>, the pose of the link frame in the chain's base
// link frame (for the RM75: base origin, z up). The Jacobian is expressed in the base frame.
// Units: metres, radians, seconds. Joint vectors are ordered base -> tip (joints()).
//
// STABLE PUBLIC HEADER: the MuJoCo twin tests its FK against this class.

#include <urdf_model/types.h>
#include <urdf_world/types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/kinematics/tool_frame.hpp"

namespace gv2r::core {

/// One movable joint of the chain, with its URDF limits.
struct ChainJoint {
  std::string name;
  std::string child_link;
  double lower_rad = 0.0;
  double upper_rad = 0.0;
  double velocity_limit_rad_s = 0.0;
  double effort_limit_nm = 0.0;
};

/// 6 x dof geometric Jacobian: rows 0-2 map joint rates to the linear velocity of the link
/// origin (m/s per rad/s), rows 3-5 to its angular velocity (rad/s per rad/s), both in the base
/// frame.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

class KinematicChain {
 public:
  /// Parses `urdf_path` and extracts the chain `base_link` -> the tool's flange link, with the
  /// TCP (link name "tcp", the tip) at the tool's offset from the flange (tool_frame.hpp).
  /// Throws InputError naming the file and the offending joint or link when the file cannot be
  /// read or is not a valid URDF (e.g. a joint referring to a missing link), when a joint has
  /// limit lower > upper, when either link is missing or the flange is not below the base, when
  /// a movable joint on the chain is not revolute, when the chain has no movable joint, or when
  /// the URDF has a `tcp` link elsewhere than the tool puts it. Mesh shapes are not loaded
  /// (warnings() says so).
  static KinematicChain from_urdf_file(const std::filesystem::path& urdf_path,
                                       const ToolFrame& tool = ToolFrame::defaults(),
                                       const std::string& base_link = "base_link");
  /// Same from URDF text; `origin` names it in error messages.
  static KinematicChain from_urdf_string(const std::string& urdf_xml, const std::string& origin,
                                         const ToolFrame& tool = ToolFrame::defaults(),
                                         const std::string& base_link = "base_link");
  /// The project's RM75 model: <GV2R_ASSETS_DIR>/rm75/rm75.urdf.
  static std::filesystem::path default_urdf_path();

  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<ChainJoint>& joints() const { return joints_; }
  std::vector<std::string> joint_names() const;
  const std::string& base_link() const { return base_link_; }
  const std::string& tip_link() const { return tip_link_; }  ///< "tcp"
  const std::string& flange_link() const { return flange_link_; }
  /// What the URDF holds that the chain does not use (mesh files), one line each.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Where the chain came from (file path or the `origin` given), for messages.
  const std::string& source() const { return source_; }

  Eigen::VectorXd lower_limits() const;
  Eigen::VectorXd upper_limits() const;
  Eigen::VectorXd velocity_limits() const;  ///< rad/s, from the URDF <limit velocity>
  Eigen::VectorXd mid_range() const;        ///< (lower + upper) / 2
  /// An upper bound on the tip's distance from the base origin over all joint values (the sum
  /// of the chain's link offsets), metres. A target farther away is out of reach.
  double reach_m() const;

  /// Throws InputError("<what>: ...") unless q has dof() finite entries.
  void check_joint_vector(const Eigen::VectorXd& q, const std::string& what) const;
  /// Name of the first joint outside [lower - tolerance, upper + tolerance], if any.
  std::optional<std::string> limit_violation(const Eigen::VectorXd& q,
                                             double tolerance_rad = 1e-9) const;
  bool within_limits(const Eigen::VectorXd& q, double tolerance_rad = 1e-9) const {
    return !limit_violation(q, tolerance_rad).has_value();
  }
  Eigen::VectorXd clamp_to_limits(const Eigen::VectorXd& q) const;

  /// Links whose pose fk() can give: every link below the base reached through chain joints
  /// and fixed joints, plus links hanging off other joints (the gripper fingers), which are
  /// evaluated with those joints at position 0.
  std::vector<std::string> link_names() const;
  bool has_link(const std::string& link) const;

  /// T_base_tip. q must have dof() entries (checked by assertion only: validate user input with
  /// check_joint_vector first).
  Pose fk(const Eigen::VectorXd& q) const;
  /// T_base_link. Throws InputError when the link is unknown (see link_names()).
  Pose fk(const Eigen::VectorXd& q, const std::string& link) const;
  /// The frames of all chain joints after their motion (T_base_<child link of joint i>) and the
  /// tip, in one pass. `T_base_joint` is resized to dof().
  void fk_all(const Eigen::VectorXd& q, std::vector<Pose>& T_base_joint, Pose& T_base_tip) const;

  /// Geometric Jacobian of the tip (see Jacobian).
  Jacobian jacobian(const Eigen::VectorXd& q) const;
  /// Geometric Jacobian of a link origin; columns of joints below that link are zero.
  /// Throws InputError when the link is unknown.
  Jacobian jacobian(const Eigen::VectorXd& q, const std::string& link) const;
  /// The same from precomputed fk_all() frames, writing into `J` (6 x dof; no allocation when
  /// J already has that size).
  void jacobian_from_frames(const std::vector<Pose>& T_base_joint, const Pose& T_base_point,
                            int last_joint, Jacobian& J) const;

  /// Yoshikawa manipulability sqrt(det(J J^T)) of the tip Jacobian (0 at a singularity).
  double manipulability(const Eigen::VectorXd& q) const;

 private:
  KinematicChain() = default;
  struct JointModel {
    Pose T_parent_origin;        ///< previous joint's moving frame (or base) -> this joint's origin
    Eigen::Vector3d axis_joint;  ///< unit rotation axis in the joint frame
  };
  struct LinkAttachment {
    int after_joint = -1;  ///< index of the last chain joint above the link; -1: the base
    Pose T_joint_link;     ///< that joint's moving frame (or the base) -> link frame
  };
  const LinkAttachment& attachment(const std::string& link) const;
  // Construction steps of from_urdf_string.
  Pose add_joints(const std::vector<urdf::JointConstSharedPtr>& path);  ///< -> T_last_flange
  void attach_links(const urdf::ModelInterface& model);
  void check_urdf_tcp(const LinkAttachment& urdf_tcp) const;

  std::string source_;
  std::string base_link_;
  std::string tip_link_;
  std::string flange_link_;
  std::vector<std::string> warnings_;
  std::vector<ChainJoint> joints_;
  std::vector<JointModel> models_;
  std::vector<std::pair<std::string, LinkAttachment>> links_;  ///< sorted by name
  LinkAttachment tip_;
};

}  // namespace gv2r::core
