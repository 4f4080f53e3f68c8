#include "core/kinematics/gripper_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "core/common/error.hpp"
#include "core/io/text_file.hpp"
#include "core/kinematics/urdf_loader.hpp"

namespace gv2r::core {
namespace {

// T_ancestor_link through fixed joints only; throws when a movable joint or the root is met.
Pose fixed_transform(const urdf::ModelInterface& model, const std::string& ancestor,
                     const std::string& link_name, const std::string& origin) {
  Pose T = Pose::Identity();
  auto link = model.getLink(link_name);
  require_input(link != nullptr, origin + ": link '" + link_name + "' not found");
  while (link->name != ancestor) {
    const auto joint = link->parent_joint;
    require_input(joint != nullptr,
                  origin + ": link '" + link_name + "' is not below link '" + ancestor + "'");
    require_input(joint->type == urdf::Joint::FIXED, origin + ": joint '" + joint->name +
                                                         "' between '" + ancestor + "' and '" +
                                                         link_name + "' must be fixed");
    T = urdf_loader::to_isometry(joint->parent_to_joint_origin_transform) * T;
    link = model.getLink(joint->parent_link_name);
    require_input(link != nullptr, origin + ": link '" + joint->parent_link_name + "' not found");
  }
  return T;
}

Eigen::Matrix<double, 3, 8> box_corners(const OrientedBox& box) {
  Eigen::Matrix<double, 3, 8> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    corners.col(i) = box.T_frame_box * sign.cwiseProduct(box.size_m);
  }
  return corners;
}

// A finger: its joint, the box of its link in the TCP frame at joint position 0, and the
// box displacement per unit joint position.
struct FingerGeometry {
  OrientedBox box_at_zero_tcp;
  Eigen::Vector3d motion_per_unit_tcp;
};

FingerGeometry finger_geometry(const urdf::ModelInterface& model, const urdf::Joint& joint,
                               const Pose& T_tcp_flange, const std::string& flange_link,
                               const std::string& origin) {
  const Pose T_flange_parent = fixed_transform(model, flange_link, joint.parent_link_name, origin);
  const Pose T_parent_origin = urdf_loader::to_isometry(joint.parent_to_joint_origin_transform);
  const auto child = model.getLink(joint.child_link_name);
  require_input(child != nullptr, origin + ": joint '" + joint.name + "': child link '" +
                                      joint.child_link_name + "' not found");
  const urdf::Collision* box_collision = nullptr;
  for (const auto& collision : child->collision_array)
    if (collision && collision->geometry && collision->geometry->type == urdf::Geometry::BOX) {
      box_collision = collision.get();
      break;
    }
  require_input(box_collision != nullptr, origin + ": finger link '" + child->name +
                                              "' needs a <box> collision shape (the finger pad)");
  const auto& dim = static_cast<const urdf::Box&>(*box_collision->geometry).dim;
  Eigen::Vector3d axis = urdf_loader::to_vector(joint.axis);
  require_input(axis.norm() > 1e-9, origin + ": joint '" + joint.name + "' has a zero axis");
  axis.normalize();
  const Pose T_tcp_origin = T_tcp_flange * T_flange_parent * T_parent_origin;
  FingerGeometry finger;
  finger.box_at_zero_tcp.T_frame_box =
      T_tcp_origin * urdf_loader::to_isometry(box_collision->origin);
  finger.box_at_zero_tcp.size_m = {dim.x, dim.y, dim.z};
  finger.motion_per_unit_tcp = T_tcp_origin.linear() * axis;
  return finger;
}

const urdf::Joint& prismatic_joint(const urdf::ModelInterface& model, const std::string& name,
                                   const std::string& origin) {
  const auto joint = model.getJoint(name);
  require_input(joint != nullptr, origin + ": joint '" + name + "' not found");
  require_input(joint->type == urdf::Joint::PRISMATIC,
                origin + ": joint '" + name + "' must be prismatic (a finger)");
  require_input(joint->limits != nullptr, origin + ": joint '" + name + "' has no <limit>");
  return *joint;
}

// The driver finger and its mimic, both in the driver's joint position, [0] the +x finger;
// and the driver's joint limits.
struct FingerPair {
  std::array<FingerGeometry, 2> fingers;
  double lower = 0.0, upper = 0.0;
};

// The tcp x of a finger box's centre at joint position q.
double centre_x(const FingerGeometry& f, double q) {
  return (f.box_at_zero_tcp.T_frame_box.translation() + f.motion_per_unit_tcp * q).x();
}

FingerPair finger_pair(const urdf::ModelInterface& model, const GripperSpec& spec,
                       const Pose& T_tcp_flange, const std::string& origin) {
  const urdf::Joint& driver = prismatic_joint(model, spec.finger_joint, origin);
  const urdf::Joint& follower = prismatic_joint(model, spec.mimic_finger_joint, origin);
  require_input(follower.mimic != nullptr && follower.mimic->joint_name == spec.finger_joint,
                origin + ": joint '" + spec.mimic_finger_joint + "' must <mimic> joint '" +
                    spec.finger_joint + "'");
  const double multiplier = follower.mimic->multiplier;
  const double offset = follower.mimic->offset;
  FingerGeometry a = finger_geometry(model, driver, T_tcp_flange, spec.flange_link, origin);
  FingerGeometry b = finger_geometry(model, follower, T_tcp_flange, spec.flange_link, origin);
  // Express the follower in the driver's joint position: box(q) = box0 + motion * (m q + o).
  b.box_at_zero_tcp.T_frame_box.pretranslate(b.motion_per_unit_tcp * offset);
  b.motion_per_unit_tcp *= multiplier;

  FingerPair pair;
  pair.upper = driver.limits->upper;
  pair.lower = driver.limits->lower;
  if (centre_x(a, pair.upper) < centre_x(b, pair.upper)) std::swap(a, b);  // a: the +x finger
  pair.fingers = {a, b};
  return pair;
}

// Both fingers move along the tcp x axis and open symmetrically about the tcp.
void require_symmetric_along_x(const FingerPair& pair, const GripperSpec& spec,
                               const std::string& origin) {
  for (const FingerGeometry& f : pair.fingers) {
    const Eigen::Vector3d direction = f.motion_per_unit_tcp.normalized();
    require_input(f.motion_per_unit_tcp.norm() > 1e-9 && std::abs(direction.x()) > 1.0 - 1e-6,
                  origin + ": finger joints '" + spec.finger_joint + "'/'" +
                      spec.mimic_finger_joint + "' must move along the tcp x axis");
  }
  const auto& [a, b] = pair.fingers;
  for (double q : {pair.lower, pair.upper})
    require_input(std::abs(centre_x(a, q) + centre_x(b, q)) < 1e-6,
                  origin + ": fingers of '" + spec.finger_joint + "'/'" + spec.mimic_finger_joint +
                      "' do not open symmetrically about the tcp");
}

// Pad distance: the +x finger's inner face minus the -x finger's inner face.
double pad_opening(const FingerPair& pair, double q) {
  const auto& [a, b] = pair.fingers;
  OrientedBox pa = a.box_at_zero_tcp, pb = b.box_at_zero_tcp;
  pa.T_frame_box.pretranslate(a.motion_per_unit_tcp * q);
  pb.T_frame_box.pretranslate(b.motion_per_unit_tcp * q);
  return box_corners(pa).row(0).minCoeff() - box_corners(pb).row(0).maxCoeff();
}

// The stroke and the finger model of `gripper`; throws when the fingers do not open as the
// driver joint grows or overlap at its lower limit.
void set_fingers(const FingerPair& pair, const GripperSpec& spec, const std::string& origin,
                 GripperModel& gripper) {
  gripper.opening_at_zero_m = pad_opening(pair, 0.0);
  gripper.opening_per_joint_unit = pad_opening(pair, 1.0) - pad_opening(pair, 0.0);
  require_input(gripper.opening_per_joint_unit > 1e-9,
                origin + ": joint '" + spec.finger_joint + "' must open the gripper when it grows");
  gripper.min_opening_m = pad_opening(pair, pair.lower);
  gripper.max_opening_m = pad_opening(pair, pair.upper);
  require_input(gripper.min_opening_m >= -1e-9,
                origin + ": fingers of '" + spec.finger_joint + "' overlap at the lower limit");
  gripper.finger_joint_lower = pair.lower;
  gripper.finger_joint_upper = pair.upper;
  const auto& [a, b] = pair.fingers;
  gripper.fingers_at_zero_tcp = {a.box_at_zero_tcp, b.box_at_zero_tcp};
  gripper.finger_motion_per_unit_tcp = {a.motion_per_unit_tcp, b.motion_per_unit_tcp};

  const auto corners = box_corners(a.box_at_zero_tcp);
  gripper.finger_thickness_m = corners.row(0).maxCoeff() - corners.row(0).minCoeff();
  gripper.finger_width_m = corners.row(1).maxCoeff() - corners.row(1).minCoeff();
  gripper.fingertip_z_m = corners.row(2).maxCoeff();
  gripper.finger_root_z_m = corners.row(2).minCoeff();
  gripper.finger_length_m = gripper.fingertip_z_m - gripper.finger_root_z_m;
}

// Full side lengths of the box that a collision geometry is (a box) or that bounds it
// (cylinder, sphere); nothing for meshes (not used by this project's URDF).
std::optional<Eigen::Vector3d> bounding_box_size(const urdf::Geometry& geometry) {
  if (geometry.type == urdf::Geometry::BOX) {
    const auto& dim = static_cast<const urdf::Box&>(geometry).dim;
    return Eigen::Vector3d(dim.x, dim.y, dim.z);
  }
  if (geometry.type == urdf::Geometry::CYLINDER) {
    const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
    return Eigen::Vector3d(2 * cylinder.radius, 2 * cylinder.radius, cylinder.length);
  }
  if (geometry.type == urdf::Geometry::SPHERE) {
    const double r = static_cast<const urdf::Sphere&>(geometry).radius;
    return Eigen::Vector3d(2 * r, 2 * r, 2 * r);
  }
  return std::nullopt;
}

// Appends the collision shapes of `link` (at T_tcp_link) and of the links fixed below it.
void add_body_boxes(const urdf::ModelInterface& model, const urdf::LinkConstSharedPtr& link,
                    const Pose& T_tcp_link, std::vector<OrientedBox>& boxes) {
  for (const auto& collision : link->collision_array) {
    if (!collision || !collision->geometry) continue;
    const auto size = bounding_box_size(*collision->geometry);
    if (!size) continue;
    OrientedBox box;
    box.T_frame_box = T_tcp_link * urdf_loader::to_isometry(collision->origin);
    box.size_m = *size;
    boxes.push_back(box);
  }
  for (const auto& joint : link->child_joints) {
    if (joint->type != urdf::Joint::FIXED) continue;
    const auto child = model.getLink(joint->child_link_name);
    if (child)
      add_body_boxes(model, child,
                     T_tcp_link * urdf_loader::to_isometry(joint->parent_to_joint_origin_transform),
                     boxes);
  }
}

}  // namespace

GripperModel GripperModel::from_urdf_file(const std::filesystem::path& urdf_path,
                                          const GripperSpec& spec) {
  return from_urdf_string(require_file_text(urdf_path, "cannot open URDF file"), urdf_path.string(),
                          spec);
}

GripperModel GripperModel::from_urdf_string(const std::string& urdf_xml, const std::string& origin,
                                            const GripperSpec& spec) {
  const auto model_ptr = urdf_loader::parse(urdf_xml, origin);
  const urdf::ModelInterface& model = *model_ptr;
  require_input(model.getLink(spec.flange_link) != nullptr,
                origin + ": link '" + spec.flange_link + "' not found");
  GripperModel gripper;
  gripper.T_flange_tcp = fixed_transform(model, spec.flange_link, spec.tcp_link, origin);
  const Pose T_tcp_flange = gripper.T_flange_tcp.inverse();

  const FingerPair fingers = finger_pair(model, spec, T_tcp_flange, origin);
  require_symmetric_along_x(fingers, spec, origin);
  set_fingers(fingers, spec, origin, gripper);
  // Body: every collision shape of the links fixed to the flange (not the fingers).
  add_body_boxes(model, model.getLink(spec.flange_link), T_tcp_flange, gripper.body_boxes_tcp);
  return gripper;
}

double GripperModel::finger_joint_position(double opening_m) const {
  const double q = (opening_m - opening_at_zero_m) / opening_per_joint_unit;
  return std::clamp(q, finger_joint_lower, finger_joint_upper);
}

std::array<OrientedBox, 2> GripperModel::finger_boxes_tcp(double opening_m) const {
  const double q = finger_joint_position(opening_m);
  std::array<OrientedBox, 2> boxes = fingers_at_zero_tcp;
  for (size_t i = 0; i < 2; ++i)
    boxes[i].T_frame_box.pretranslate(finger_motion_per_unit_tcp[i] * q);
  return boxes;
}

}  // namespace gv2r::core
