#include "core/kinematics/kinematic_chain.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <sstream>

#include "core/common/error.hpp"
#include "core/io/text_file.hpp"
#include "core/kinematics/urdf_loader.hpp"

namespace gv2r::core {
namespace {

const char* joint_type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

// Rotation about a unit axis; the common z axis takes a short path.
Eigen::Matrix3d axis_rotation(const Eigen::Vector3d& axis, double angle) {
  if (axis.x() == 0.0 && axis.y() == 0.0 && axis.z() == 1.0) {
    const double c = std::cos(angle), s = std::sin(angle);
    Eigen::Matrix3d R;
    R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
    return R;
  }
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

// The joints from `base_link` down to `tip_link`, base first.
std::vector<urdf::JointConstSharedPtr> path_to(const urdf::ModelInterface& m,
                                               const std::string& base_link,
                                               const std::string& tip_link,
                                               const std::string& origin) {
  const auto tip = m.getLink(tip_link);
  require_input(tip != nullptr, origin + ": link '" + tip_link + "' not found");
  std::vector<urdf::JointConstSharedPtr> path;
  for (auto link = tip; link->name != base_link;) {
    const auto joint = link->parent_joint;
    require_input(joint != nullptr, origin + ": link '" + tip_link + "' is not below link '" +
                                        base_link + "' (no joint leads from '" + base_link +
                                        "' to '" + link->name + "')");
    path.push_back(joint);
    link = m.getLink(joint->parent_link_name);
    require_input(link != nullptr, origin + ": joint '" + joint->name + "': parent link '" +
                                       joint->parent_link_name + "' not found");
  }
  std::reverse(path.begin(), path.end());
  return path;
}

const char* const kTcpLink = "tcp";

}  // namespace

std::filesystem::path KinematicChain::default_urdf_path() {
  return std::filesystem::path(GV2R_ASSETS_DIR) / "rm75" / "rm75.urdf";
}

KinematicChain KinematicChain::from_urdf_file(const std::filesystem::path& urdf_path,
                                              const ToolFrame& tool, const std::string& base_link) {
  return from_urdf_string(require_file_text(urdf_path, "cannot open URDF file"), urdf_path.string(),
                          tool, base_link);
}

KinematicChain KinematicChain::from_urdf_string(const std::string& urdf_xml,
                                                const std::string& origin, const ToolFrame& tool,
                                                const std::string& base_link) {
  const auto model = urdf_loader::parse(urdf_xml, origin);
  const urdf::ModelInterface& m = *model;
  KinematicChain chain;
  chain.source_ = origin;
  chain.base_link_ = base_link;
  chain.tip_link_ = kTcpLink;
  require_input(m.getLink(base_link) != nullptr, origin + ": link '" + base_link + "' not found");
  chain.flange_link_ = tool.flange_link.empty()
                           ? urdf_loader::last_revolute_link(m, base_link, origin)
                           : tool.flange_link;
  const Pose T_last_flange = chain.add_joints(path_to(m, base_link, chain.flange_link_, origin));
  chain.tip_ = {chain.dof() - 1, T_last_flange * tool.T_flange_tcp};
  chain.attach_links(m);
  if (const auto meshes = urdf_loader::mesh_files(m); !meshes.empty())
    chain.warnings_.push_back(origin + ": " + std::to_string(meshes.size()) + " mesh files (" +
                              meshes.front() +
                              ", ...) are not loaded: the kinematics uses the joint frames only");
  return chain;
}

Pose KinematicChain::add_joints(const std::vector<urdf::JointConstSharedPtr>& path) {
  Pose pending = Pose::Identity();
  const std::string route = base_link_ + " -> " + flange_link_;
  for (const auto& joint : path) {
    const Pose T_origin = urdf_loader::to_isometry(joint->parent_to_joint_origin_transform);
    if (joint->type == urdf::Joint::FIXED) {
      pending = pending * T_origin;
      continue;
    }
    require_input(joint->type == urdf::Joint::REVOLUTE,
                  source_ + ": joint '" + joint->name + "' on the chain " + route + " is " +
                      joint_type_name(joint->type) +
                      "; only revolute joints with limits are supported");
    require_input(joint->limits != nullptr,
                  source_ + ": joint '" + joint->name + "' has no <limit>");
    Eigen::Vector3d axis = urdf_loader::to_vector(joint->axis);
    require_input(axis.norm() > 1e-9, source_ + ": joint '" + joint->name + "' has a zero axis");
    axis.normalize();
    models_.push_back({pending * T_origin, axis});
    joints_.push_back({joint->name, joint->child_link_name, joint->limits->lower,
                       joint->limits->upper, joint->limits->velocity, joint->limits->effort});
    pending = Pose::Identity();
  }
  require_input(!joints_.empty(), source_ + ": the chain " + route + " has no movable joint");
  return pending;
}

void KinematicChain::attach_links(const urdf::ModelInterface& m) {
  const std::vector<std::string> chain_joint_names = joint_names();
  // Every link below the base: attach it to the last chain joint above it.
  std::function<void(const urdf::LinkConstSharedPtr&, LinkAttachment)> visit =
      [&](const urdf::LinkConstSharedPtr& link, LinkAttachment attachment) {
        links_.emplace_back(link->name, attachment);
        for (const auto& joint : link->child_joints) {
          const auto child = m.getLink(joint->child_link_name);
          if (!child) continue;
          const auto it =
              std::find(chain_joint_names.begin(), chain_joint_names.end(), joint->name);
          LinkAttachment next;
          if (it != chain_joint_names.end()) {
            next = {static_cast<int>(it - chain_joint_names.begin()), Pose::Identity()};
          } else {
            // Fixed joints exactly; other joints at position 0 (their origin).
            next = {attachment.after_joint,
                    attachment.T_joint_link *
                        urdf_loader::to_isometry(joint->parent_to_joint_origin_transform)};
          }
          visit(child, next);
        }
      };
  visit(m.getLink(base_link_), {-1, Pose::Identity()});
  const auto urdf_tcp = std::find_if(links_.begin(), links_.end(),
                                     [](const auto& entry) { return entry.first == kTcpLink; });
  if (urdf_tcp == links_.end()) {
    links_.emplace_back(kTcpLink, tip_);
  } else {
    check_urdf_tcp(urdf_tcp->second);
  }
  std::sort(links_.begin(), links_.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
}

void KinematicChain::check_urdf_tcp(const LinkAttachment& urdf_tcp) const {
  const bool same_joint = urdf_tcp.after_joint == tip_.after_joint;
  const double position_m =
      (urdf_tcp.T_joint_link.translation() - tip_.T_joint_link.translation()).norm();
  const double rotation_rad =
      Eigen::AngleAxisd(urdf_tcp.T_joint_link.linear().transpose() * tip_.T_joint_link.linear())
          .angle();
  if (same_joint && position_m < 1e-6 && rotation_rad < 1e-6) return;
  std::ostringstream message;
  message << source_ << ": link 'tcp' is " << position_m << " m and " << rotation_rad
          << " rad from the TCP that robot.tcp_offset_m and robot.tcp_rpy_rad put on link '"
          << flange_link_ << "'" << (same_joint ? "" : " (it moves with another joint)");
  throw InputError(message.str());
}

std::vector<std::string> KinematicChain::joint_names() const {
  std::vector<std::string> names;
  for (const auto& joint : joints_) names.push_back(joint.name);
  return names;
}

Eigen::VectorXd KinematicChain::lower_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[static_cast<size_t>(i)].lower_rad;
  return v;
}

Eigen::VectorXd KinematicChain::upper_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[static_cast<size_t>(i)].upper_rad;
  return v;
}

Eigen::VectorXd KinematicChain::velocity_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[static_cast<size_t>(i)].velocity_limit_rad_s;
  return v;
}

Eigen::VectorXd KinematicChain::mid_range() const {
  return 0.5 * (lower_limits() + upper_limits());
}

double KinematicChain::reach_m() const {
  // Joints only rotate the offsets that follow them: the tip is never farther from the base
  // origin than the sum of the offsets' lengths.
  double reach = tip_.T_joint_link.translation().norm();
  for (const JointModel& model : models_) reach += model.T_parent_origin.translation().norm();
  return reach;
}

void KinematicChain::check_joint_vector(const Eigen::VectorXd& q, const std::string& what) const {
  require_input(q.size() == dof(), what + ": expected " + std::to_string(dof()) +
                                       " joint values, got " + std::to_string(q.size()));
  for (int i = 0; i < dof(); ++i)
    require_input(std::isfinite(q[i]), what + ": joint '" + joints_[static_cast<size_t>(i)].name +
                                           "' is not a finite number");
}

std::optional<std::string> KinematicChain::limit_violation(const Eigen::VectorXd& q,
                                                           double tolerance_rad) const {
  for (int i = 0; i < dof(); ++i) {
    const auto& joint = joints_[static_cast<size_t>(i)];
    if (!(q[i] >= joint.lower_rad - tolerance_rad && q[i] <= joint.upper_rad + tolerance_rad))
      return joint.name;
  }
  return std::nullopt;
}

Eigen::VectorXd KinematicChain::clamp_to_limits(const Eigen::VectorXd& q) const {
  Eigen::VectorXd clamped = q;
  for (int i = 0; i < dof(); ++i) {
    const auto& joint = joints_[static_cast<size_t>(i)];
    clamped[i] = std::clamp(q[i], joint.lower_rad, joint.upper_rad);
  }
  return clamped;
}

std::vector<std::string> KinematicChain::link_names() const {
  std::vector<std::string> names;
  for (const auto& [name, attachment] : links_) names.push_back(name);
  return names;
}

bool KinematicChain::has_link(const std::string& link) const {
  return std::binary_search(links_.begin(), links_.end(), std::pair{link, LinkAttachment{}},
                            [](const auto& a, const auto& b) { return a.first < b.first; });
}

const KinematicChain::LinkAttachment& KinematicChain::attachment(const std::string& link) const {
  const auto it = std::lower_bound(
      links_.begin(), links_.end(), link,
      [](const auto& entry, const std::string& name) { return entry.first < name; });
  if (it == links_.end() || it->first != link) {
    std::string known;
    for (const auto& [name, unused] : links_) known += (known.empty() ? "" : ", ") + name;
    throw InputError("unknown link '" + link + "' (links of " + source_ + ": " + known + ")");
  }
  return it->second;
}

void KinematicChain::fk_all(const Eigen::VectorXd& q, std::vector<Pose>& T_base_joint,
                            Pose& T_base_tip) const {
  assert(q.size() == dof());
  T_base_joint.resize(joints_.size());
  Pose T = Pose::Identity();
  for (size_t i = 0; i < models_.size(); ++i) {
    T = T * models_[i].T_parent_origin;
    T.linear() = T.linear() * axis_rotation(models_[i].axis_joint, q[static_cast<int>(i)]);
    T_base_joint[i] = T;
  }
  T_base_tip = T * tip_.T_joint_link;
}

Pose KinematicChain::fk(const Eigen::VectorXd& q) const {
  std::vector<Pose> frames;
  Pose T_base_tip;
  fk_all(q, frames, T_base_tip);
  return T_base_tip;
}

Pose KinematicChain::fk(const Eigen::VectorXd& q, const std::string& link) const {
  const LinkAttachment& a = attachment(link);
  if (a.after_joint < 0) return a.T_joint_link;
  std::vector<Pose> frames;
  Pose T_base_tip;
  fk_all(q, frames, T_base_tip);
  return frames[static_cast<size_t>(a.after_joint)] * a.T_joint_link;
}

void KinematicChain::jacobian_from_frames(const std::vector<Pose>& T_base_joint,
                                          const Pose& T_base_point, int last_joint,
                                          Jacobian& J) const {
  J.setZero(6, dof());
  const Eigen::Vector3d p_point = T_base_point.translation();
  for (int i = 0; i <= last_joint; ++i) {
    const Pose& T = T_base_joint[static_cast<size_t>(i)];
    const Eigen::Vector3d axis_base = T.linear() * models_[static_cast<size_t>(i)].axis_joint;
    J.block<3, 1>(0, i) = axis_base.cross(p_point - T.translation());
    J.block<3, 1>(3, i) = axis_base;
  }
}

Jacobian KinematicChain::jacobian(const Eigen::VectorXd& q) const {
  std::vector<Pose> frames;
  Pose T_base_tip;
  fk_all(q, frames, T_base_tip);
  Jacobian J(6, dof());
  jacobian_from_frames(frames, T_base_tip, dof() - 1, J);
  return J;
}

Jacobian KinematicChain::jacobian(const Eigen::VectorXd& q, const std::string& link) const {
  const LinkAttachment& a = attachment(link);
  std::vector<Pose> frames;
  Pose T_base_tip;
  fk_all(q, frames, T_base_tip);
  const Pose T_base_link = a.after_joint < 0
                               ? a.T_joint_link
                               : frames[static_cast<size_t>(a.after_joint)] * a.T_joint_link;
  Jacobian J(6, dof());
  jacobian_from_frames(frames, T_base_link, a.after_joint, J);
  return J;
}

double KinematicChain::manipulability(const Eigen::VectorXd& q) const {
  const Jacobian J = jacobian(q);
  const double det = (J * J.transpose()).determinant();
  return std::sqrt(std::max(0.0, det));
}

}  // namespace gv2r::core
