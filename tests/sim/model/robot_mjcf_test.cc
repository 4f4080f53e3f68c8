#include "sim/model/robot_mjcf.hpp"

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/common/random.hpp"
#include "core/io/text_file.hpp"
#include "sim/model/mujoco_handles.hpp"
#include "sim/model/mujoco_state.hpp"

namespace gv2r::sim {
namespace {

RobotDynamicsOptions dynamics() {
  RobotDynamicsOptions options;
  options.kp_nm_per_rad = std::vector<double>(7, 100.0);
  options.damping_nm_s_per_rad = std::vector<double>(7, 1.0);
  options.armature_kg_m2 = std::vector<double>(7, 0.01);
  return options;
}

// The robot alone in an otherwise empty MJCF.
ModelPtr robot_only_model() {
  const RobotMjcf robot = robot_mjcf_from_urdf(default_robot_urdf(), dynamics());
  XmlNode root("mujoco");
  root.add("compiler").set("angle", "radian").set("autolimits", "true");
  root.add("worldbody").add(robot.root_body);
  XmlNode& actuators = root.add("actuator");
  for (const auto& a : robot.actuators) actuators.add(a);
  XmlNode& equality = root.add("equality");
  for (const auto& e : robot.equalities) equality.add(e);
  return load_model_from_xml(root.to_string());
}

// Independent forward kinematics of the URDF: product of joint-origin transforms and joint
// motions, straight from urdfdom's parse.
std::map<std::string, Eigen::Isometry3d> urdf_fk(const urdf::ModelInterface& model,
                                                 const std::map<std::string, double>& q) {
  std::map<std::string, Eigen::Isometry3d> poses;
  std::function<void(const urdf::LinkConstSharedPtr&, const Eigen::Isometry3d&)> walk =
      [&](const urdf::LinkConstSharedPtr& link, const Eigen::Isometry3d& T_base_link) {
        poses[link->name] = T_base_link;
        for (const auto& joint : link->child_joints) {
          const auto& o = joint->parent_to_joint_origin_transform;
          Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
          T.translate(Eigen::Vector3d(o.position.x, o.position.y, o.position.z));
          T.rotate(Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z));
          const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
          double value = q.count(joint->name) ? q.at(joint->name) : 0.0;
          if (joint->mimic)
            value =
                joint->mimic->offset + joint->mimic->multiplier * q.at(joint->mimic->joint_name);
          if (joint->type == urdf::Joint::REVOLUTE) T.rotate(Eigen::AngleAxisd(value, axis));
          if (joint->type == urdf::Joint::PRISMATIC) T.translate(axis * value);
          walk(model.getLink(joint->child_link_name), T_base_link * T);
        }
      };
  walk(model.getRoot(), Eigen::Isometry3d::Identity());
  return poses;
}

TEST(RobotMjcf, ReadsTheGripperDimensionsFromTheUrdf) {
  const RobotDescription robot = read_robot_description(default_robot_urdf());
  ASSERT_EQ(robot.arm_joints.size(), 7u);
  EXPECT_EQ(robot.arm_joints[0].name, "joint_1");
  EXPECT_NEAR(robot.arm_joints[1].upper_rad, 2.2689, 1e-12);
  EXPECT_EQ(robot.flange_link, "link_7");
  EXPECT_EQ(robot.gripper.finger_joint, "finger_left_joint");
  EXPECT_EQ(robot.gripper.mimic_finger_joint, "finger_right_joint");
  EXPECT_NEAR(robot.gripper.max_opening_m, 0.08, 1e-12);
  EXPECT_NEAR(robot.gripper.finger_length_m, 0.05, 1e-12);
  EXPECT_NEAR(robot.gripper.tcp_offset_m, 0.13, 1e-12);
  EXPECT_NEAR(robot.gripper.max_force_n, 40.0, 1e-12);
}

TEST(RobotMjcf, ForwardKinematicsEqualsTheUrdfAtRandomConfigurations) {
  const ModelPtr model = robot_only_model();
  const DataPtr data = make_data(model.get());
  const auto urdf = urdf::parseURDFFile(default_robot_urdf().string());
  ASSERT_TRUE(urdf);
  const RobotDescription robot = read_robot_description(default_robot_urdf());
  core::Random random(42);
  double worst_position = 0.0, worst_rotation = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    std::map<std::string, double> q;
    for (const auto& joint : robot.arm_joints)
      q[joint.name] = random.uniform(joint.lower_rad, joint.upper_rad);
    q[robot.gripper.finger_joint] = random.uniform(0.0, robot.gripper.finger_stroke_m);
    for (const auto& [name, value] : q) {
      const int id = require_id(model.get(), mjOBJ_JOINT, name);
      data->qpos[model->jnt_qposadr[id]] = value;
    }
    // The mimic finger follows through an equality constraint; for kinematics set it too.
    data->qpos[model->jnt_qposadr[require_id(model.get(), mjOBJ_JOINT,
                                             robot.gripper.mimic_finger_joint)]] =
        q[robot.gripper.finger_joint];
    mj_kinematics(model.get(), data.get());
    const auto expected = urdf_fk(*urdf, q);
    for (const auto& [link, T_expected] : expected) {
      const core::Pose T = body_pose(data.get(), require_id(model.get(), mjOBJ_BODY, link));
      worst_position =
          std::max(worst_position, (T.translation() - T_expected.translation()).norm());
      worst_rotation = std::max(worst_rotation, core::rotation_distance(T, T_expected));
    }
    const core::Pose T_tcp = site_pose(data.get(), require_id(model.get(), mjOBJ_SITE, "tcp"));
    worst_position =
        std::max(worst_position, (T_tcp.translation() - expected.at("tcp").translation()).norm());
  }
  EXPECT_LT(worst_position, 1e-6);
  EXPECT_LT(worst_rotation, 1e-6);
}

TEST(RobotMjcf, ZeroPosePointsStraightUpWithTheTcpBeyondTheFlange) {
  const ModelPtr model = robot_only_model();
  const DataPtr data = make_data(model.get());
  mj_kinematics(model.get(), data.get());
  const core::Pose T_flange = body_pose(data.get(), require_id(model.get(), mjOBJ_BODY, "link_7"));
  const core::Pose T_tcp = site_pose(data.get(), require_id(model.get(), mjOBJ_SITE, "tcp"));
  // rm75.md: the flange is 0.8505 m above the base at the zero pose.
  EXPECT_NEAR(T_flange.translation().z(), 0.8505, 1e-9);
  EXPECT_NEAR(T_tcp.translation().z(), 0.8505 + 0.13, 1e-9);
  EXPECT_NEAR(T_tcp.translation().head<2>().norm(), 0.0, 1e-9);
}

TEST(RobotMjcf, EmitsActuatorsAndTheMimicEquality) {
  const ModelPtr model = robot_only_model();
  EXPECT_EQ(model->nu, 9);  // 7 arm position actuators + 2 finger motors
  EXPECT_EQ(model->neq, 1);
  const int a2 = require_id(model.get(), mjOBJ_ACTUATOR, "joint_2");
  EXPECT_NEAR(model->actuator_forcerange[2 * a2 + 1], 60.0, 1e-12);
  EXPECT_NEAR(model->actuator_gainprm[mjNGAIN * a2], 100.0, 1e-12);
  const int j5 = require_id(model.get(), mjOBJ_JOINT, "joint_5");
  EXPECT_TRUE(model->jnt_limited[j5]);
  EXPECT_NEAR(model->jnt_range[2 * j5 + 1], 3.106, 1e-12);
  EXPECT_NEAR(model->body_mass[require_id(model.get(), mjOBJ_BODY, "link_2")], 1.217, 1e-12);
}

TEST(RobotMjcf, RejectsAMissingOrMeshUrdf) {
  EXPECT_THROW(read_robot_description("/nonexistent/robot.urdf"), std::runtime_error);
  const std::filesystem::path dir = std::filesystem::path(GV2R_TEST_OUTPUT_DIR);
  std::filesystem::create_directories(dir);
  const auto path = dir / "mesh.urdf";
  std::string text = core::read_file_text(default_robot_urdf()).value_or(std::string());
  const std::string box = "<geometry><cylinder radius=\"0.06\" length=\"0.12\"/></geometry>";
  for (size_t at = text.find(box); at != std::string::npos; at = text.find(box))
    text.replace(at, box.size(), "<geometry><mesh filename=\"base.stl\"/></geometry>");
  std::ofstream(path) << text;
  EXPECT_THROW(robot_mjcf_from_urdf(path, dynamics()), std::runtime_error);
}

}  // namespace
}  // namespace gv2r::sim
