#include "sim/model/robot_mjcf.hpp"

#include <urdf_parser/urdf_parser.h>
#include <Eigen/Geometry>
#include <stdexcept>

namespace gv2r::sim {
namespace {

urdf::ModelInterfaceSharedPtr parse(const std::filesystem::path& path) {
  auto model = urdf::parseURDFFile(path.string());
  if (!model) throw std::runtime_error(path.string() + ": cannot parse the URDF");
  return model;
}

Eigen::Vector3d to_eigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }
Eigen::Quaterniond to_eigen(const urdf::Rotation& r) { return {r.w, r.x, r.y, r.z}; }

std::string format_quat(const Eigen::Quaterniond& q) {
  return format_numbers({q.w(), q.x(), q.y(), q.z()});
}

// Joints of the chain from the root, depth first, in the URDF's child order.
void collect_joints(const urdf::LinkConstSharedPtr& link,
                    std::vector<urdf::JointConstSharedPtr>& out) {
  for (const auto& joint : link->child_joints) {
    out.push_back(joint);
    for (const auto& child : link->child_links)
      if (child->name == joint->child_link_name) collect_joints(child, out);
  }
}

void set_geometry(XmlNode& geom, const urdf::Geometry& geometry, const std::string& where) {
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      geom.set("type", "box").set("size", Eigen::Vector3d(to_eigen(box.dim) / 2.0));
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(geometry);
      geom.set("type", "cylinder").set("size", std::vector<double>{cyl.radius, cyl.length / 2.0});
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
      geom.set("type", "sphere").set("size", std::vector<double>{sphere.radius});
      break;
    }
    default:
      throw std::runtime_error(where + ": only box, cylinder and sphere geometry is supported");
  }
}

void set_pose(XmlNode& node, const urdf::Pose& pose) {
  node.set("pos", to_eigen(pose.position));
  node.set("quat", format_quat(to_eigen(pose.rotation)));
}

std::string colour_of(const urdf::Link& link, size_t index) {
  const urdf::VisualSharedPtr visual =
      index < link.visual_array.size() ? link.visual_array[index] : link.visual;
  if (visual && visual->material) {
    const auto& c = visual->material->color;
    return format_numbers({c.r, c.g, c.b, c.a});
  }
  return "0.7 0.7 0.7 1";
}

void check_dynamics_options(const RobotDynamicsOptions& options,
                            const RobotDescription& description) {
  if (options.kp_nm_per_rad.size() != description.arm_joints.size() ||
      options.damping_nm_s_per_rad.size() != description.arm_joints.size() ||
      options.armature_kg_m2.size() != description.arm_joints.size())
    throw std::runtime_error(
        "robot dynamics options need one gain, damping and armature per arm joint");
}

void add_inertial(const urdf::Inertial& in, XmlNode& body) {
  // Inertia is rotated into the link frame so that no inertial quat is needed.
  const Eigen::Matrix3d R = to_eigen(in.origin.rotation).toRotationMatrix();
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Matrix3d I_link = R * I * R.transpose();
  body.add("inertial")
      .set("pos", to_eigen(in.origin.position))
      .set("mass", in.mass)
      .set("fullinertia", std::vector<double>{I_link(0, 0), I_link(1, 1), I_link(2, 2),
                                              I_link(0, 1), I_link(0, 2), I_link(1, 2)});
}

// Builds the MJCF body tree of the URDF, link by link from the root.
class BodyTreeBuilder {
 public:
  BodyTreeBuilder(const urdf::ModelInterface& model, const RobotDescription& description,
                  const RobotDynamicsOptions& options, const std::string& where)
      : model_(model), description_(description), options_(options), where_(where) {}

  // Builds the body of `link` (pose relative to its parent already set by the caller).
  void build(const urdf::LinkConstSharedPtr& link, XmlNode& body) const {
    body.set("name", link->name);
    if (link->inertial) add_inertial(*link->inertial, body);
    add_geoms(*link, body);
    if (link->name == description_.gripper.tcp_link)
      body.add("site").set("name", "tcp").set("size", std::vector<double>{0.005}).set("group", 5);
    for (const auto& joint : link->child_joints) {
      const auto child = model_.getLink(joint->child_link_name);
      XmlNode& child_body = body.add("body");
      set_pose(child_body, joint->parent_to_joint_origin_transform);
      if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::PRISMATIC) {
        add_joint(*joint, child_body);
      } else if (joint->type != urdf::Joint::FIXED) {
        throw std::runtime_error(where_ + ": joint " + joint->name +
                                 " has an unsupported type (revolute, prismatic, fixed only)");
      }
      build(child, child_body);
    }
  }

 private:
  bool is_finger(const std::string& link) const {
    for (const auto& f : description_.gripper.finger_links)
      if (f == link) return true;
    return false;
  }

  void add_geoms(const urdf::Link& link, XmlNode& body) const {
    const bool finger = is_finger(link.name);
    for (size_t i = 0; i < link.collision_array.size(); ++i) {
      const auto& collision = *link.collision_array[i];
      XmlNode& geom = add_geom(link, i, *collision.geometry, collision.origin, body);
      // Robot geoms touch the scene but not each other (contype 2 / conaffinity 1).
      geom.set("contype", 2).set("conaffinity", 1);
      if (finger) geom.set("condim", 4).set("friction", options_.finger_friction);
    }
    // Visuals without a matching collision element are drawn but never collide.
    for (size_t i = link.collision_array.size(); i < link.visual_array.size(); ++i) {
      const auto& visual = *link.visual_array[i];
      add_geom(link, i, *visual.geometry, visual.origin, body)
          .set("contype", 0)
          .set("conaffinity", 0);
    }
  }

  // Geom i of `link` in the robot's geom group, named and coloured; contacts are the caller's.
  XmlNode& add_geom(const urdf::Link& link, size_t i, const urdf::Geometry& geometry,
                    const urdf::Pose& origin, XmlNode& body) const {
    XmlNode& geom = body.add("geom");
    geom.set("name", "robot/" + link.name + "/" + std::to_string(i));
    set_geometry(geom, geometry, where_ + ": link " + link.name);
    set_pose(geom, origin);
    geom.set("group", kRobotGeomGroup);
    geom.set("rgba", colour_of(link, i));
    return geom;
  }

  // A revolute (arm) or prismatic (finger) joint with its damping and armature.
  void add_joint(const urdf::Joint& joint, XmlNode& child_body) const {
    XmlNode& j = child_body.add("joint");
    j.set("name", joint.name)
        .set("type", joint.type == urdf::Joint::REVOLUTE ? "hinge" : "slide")
        .set("axis", to_eigen(joint.axis))
        .set("range", std::vector<double>{joint.limits->lower, joint.limits->upper});
    if (joint.type == urdf::Joint::REVOLUTE) {
      size_t index = 0;
      while (description_.arm_joints[index].name != joint.name) ++index;
      j.set("damping", options_.damping_nm_s_per_rad[index])
          .set("armature", options_.armature_kg_m2[index]);
    } else {
      j.set("damping", options_.finger_damping_n_s_per_m)
          .set("armature", options_.finger_armature_kg);
    }
  }

  const urdf::ModelInterface& model_;
  const RobotDescription& description_;
  const RobotDynamicsOptions& options_;
  const std::string& where_;
};

// One PD position actuator per arm joint.
void add_arm_actuators(const RobotDescription& description, const RobotDynamicsOptions& options,
                       RobotMjcf& robot) {
  for (size_t i = 0; i < description.arm_joints.size(); ++i) {
    const auto& joint = description.arm_joints[i];
    const double kp = options.kp_nm_per_rad[i];
    XmlNode actuator("general");
    actuator.set("name", joint.name)
        .set("joint", joint.name)
        .set("gaintype", "fixed")
        .set("gainprm", std::vector<double>{kp})
        .set("biastype", "affine")
        .set("biasprm", std::vector<double>{0.0, -kp, 0.0})
        .set("forcerange", std::vector<double>{-joint.effort_nm, joint.effort_nm});
    robot.actuators.push_back(actuator);
  }
}

// One force motor per finger, and the equality that makes the mimic finger follow.
void add_gripper_actuation(const urdf::ModelInterface& model, const GripperDescription& gripper,
                           RobotMjcf& robot) {
  for (const auto& finger : {gripper.finger_joint, gripper.mimic_finger_joint}) {
    XmlNode motor("motor");
    motor.set("name", finger)
        .set("joint", finger)
        .set("forcerange", std::vector<double>{-gripper.max_force_n, gripper.max_force_n});
    robot.actuators.push_back(motor);
  }
  const auto mimic = model.getJoint(gripper.mimic_finger_joint)->mimic;
  XmlNode equality("joint");
  equality.set("name", gripper.mimic_finger_joint + "_mimic")
      .set("joint1", gripper.mimic_finger_joint)
      .set("joint2", mimic->joint_name)
      .set("polycoef", std::vector<double>{mimic->offset, mimic->multiplier, 0, 0, 0})
      .set("solref", std::vector<double>{0.005, 1.0});
  robot.equalities.push_back(equality);
}

}  // namespace

std::filesystem::path default_robot_urdf() {
  return std::filesystem::path(GV2R_ASSETS_DIR) / "rm75" / "rm75.urdf";
}

RobotDescription read_robot_description(const std::filesystem::path& urdf_path) {
  const auto model = parse(urdf_path);
  const std::string where = urdf_path.string();
  RobotDescription description;
  description.name = model->getName();
  description.root_link = model->getRoot()->name;
  std::vector<urdf::JointConstSharedPtr> joints;
  collect_joints(model->getRoot(), joints);
  for (const auto& joint : joints) {
    if (joint->type == urdf::Joint::REVOLUTE) {
      if (!joint->limits)
        throw std::runtime_error(where + ": joint " + joint->name + " has no limits");
      description.arm_joints.push_back({joint->name, joint->limits->lower, joint->limits->upper,
                                        joint->limits->effort, joint->limits->velocity});
      description.flange_link = joint->child_link_name;
    } else if (joint->type == urdf::Joint::PRISMATIC) {
      auto& gripper = description.gripper;
      gripper.finger_links.push_back(joint->child_link_name);
      if (joint->mimic) {
        gripper.mimic_finger_joint = joint->name;
        continue;
      }
      gripper.finger_joint = joint->name;
      gripper.finger_stroke_m = joint->limits->upper;
      gripper.max_opening_m = 2.0 * joint->limits->upper;
      gripper.max_force_n = joint->limits->effort;
      gripper.max_speed_m_s = joint->limits->velocity;
      const auto finger = model->getLink(joint->child_link_name);
      if (!finger->collision || finger->collision->geometry->type != urdf::Geometry::BOX)
        throw std::runtime_error(where + ": finger link " + finger->name +
                                 " needs a box collision");
      gripper.finger_length_m = static_cast<const urdf::Box&>(*finger->collision->geometry).dim.z;
    }
  }
  auto& gripper = description.gripper;
  const auto tcp = model->getLink("tcp");
  if (!tcp) throw std::runtime_error(where + ": no link named 'tcp'");
  gripper.tcp_link = "tcp";
  // The tcp offset is the distance from the flange along the chain of fixed joints.
  Eigen::Isometry3d T_flange_tcp = Eigen::Isometry3d::Identity();
  for (auto link = tcp; link && link->name != description.flange_link; link = link->getParent()) {
    const auto& origin = link->parent_joint->parent_to_joint_origin_transform;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = to_eigen(origin.rotation).toRotationMatrix();
    T.translation() = to_eigen(origin.position);
    T_flange_tcp = T * T_flange_tcp;
  }
  gripper.tcp_offset_m = T_flange_tcp.translation().norm();
  if (description.arm_joints.size() != 7 || gripper.finger_joint.empty() ||
      gripper.mimic_finger_joint.empty())
    throw std::runtime_error(where +
                             ": expected 7 revolute arm joints and two prismatic finger joints "
                             "(one mimicking the other)");
  return description;
}

RobotMjcf robot_mjcf_from_urdf(const std::filesystem::path& urdf_path,
                               const RobotDynamicsOptions& options) {
  const auto model = parse(urdf_path);
  const RobotDescription description = read_robot_description(urdf_path);
  const std::string where = urdf_path.string();
  check_dynamics_options(options, description);
  RobotMjcf robot;
  BodyTreeBuilder(*model, description, options, where).build(model->getRoot(), robot.root_body);
  add_arm_actuators(description, options, robot);
  add_gripper_actuation(*model, description.gripper, robot);
  return robot;
}

}  // namespace gv2r::sim
