#include "core/kinematics/gripper_model.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/common/error.hpp"
#include "core/io/text_file.hpp"
#include "core/kinematics/kinematic_chain.hpp"

namespace gv2r::core {
namespace {

std::string rm75_urdf_text() {
  return require_file_text(KinematicChain::default_urdf_path(), "cannot open URDF file");
}

std::string replaced_all(std::string text, const std::string& from, const std::string& to) {
  size_t count = 0;
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
    ++count;
  }
  EXPECT_GT(count, 0u) << from;
  return text;
}

TEST(GripperModel, ReadsStrokeFingersAndTcpFromTheUrdf) {
  const GripperModel gripper = GripperModel::from_urdf_file(KinematicChain::default_urdf_path());
  // finger_left_joint 0..0.04 m with a mirrored mimic: pads 0..0.08 m apart.
  EXPECT_NEAR(gripper.min_opening_m, 0.0, 1e-12);
  EXPECT_NEAR(gripper.max_opening_m, 0.08, 1e-12);
  // tcp_joint: 0.13 m along the flange z axis, same orientation.
  EXPECT_LT((gripper.T_flange_tcp.translation() - Eigen::Vector3d(0, 0, 0.13)).norm(), 1e-12);
  EXPECT_LT((gripper.T_flange_tcp.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  // Fingers: 0.012 x 0.025 x 0.05 boxes from the palm at 0.09 m to 0.14 m beyond the flange.
  EXPECT_NEAR(gripper.finger_length_m, 0.05, 1e-12);
  EXPECT_NEAR(gripper.finger_width_m, 0.025, 1e-12);
  EXPECT_NEAR(gripper.finger_thickness_m, 0.012, 1e-12);
  EXPECT_NEAR(gripper.fingertip_z_m, 0.01, 1e-12);
  EXPECT_NEAR(gripper.finger_root_z_m, -0.04, 1e-12);
  // Body: flange disc, housing cylinder, palm box.
  EXPECT_EQ(gripper.body_boxes_tcp.size(), 3u);
}

TEST(GripperModel, PlacesTheFingerPadsAtTheRequestedOpening) {
  const GripperModel gripper = GripperModel::from_urdf_file(KinematicChain::default_urdf_path());
  const auto boxes = gripper.finger_boxes_tcp(0.05);
  // [0] on +x: inner face at +0.025; [1] mirrored.
  EXPECT_NEAR(boxes[0].T_frame_box.translation().x() - boxes[0].size_m.x() / 2, 0.025, 1e-12);
  EXPECT_NEAR(boxes[1].T_frame_box.translation().x() + boxes[1].size_m.x() / 2, -0.025, 1e-12);
  EXPECT_NEAR(gripper.finger_joint_position(0.05), 0.025, 1e-12);
  // Openings beyond the stroke are clamped.
  EXPECT_NEAR(gripper.finger_joint_position(0.2), 0.04, 1e-12);
}

TEST(GripperModel, ChangingTheUrdfChangesTheModel) {
  // Replace the stroke and TCP offset in the URDF only: the model follows.
  std::string urdf =
      replaced_all(rm75_urdf_text(), "lower=\"0\" upper=\"0.04\"", "lower=\"0\" upper=\"0.05\"");
  urdf = replaced_all(urdf, "<origin xyz=\"0 0 0.13\" rpy=\"0 0 0\"/>",
                      "<origin xyz=\"0 0 0.15\" rpy=\"0 0 0\"/>");
  const GripperModel gripper = GripperModel::from_urdf_string(urdf, "measured.urdf");
  EXPECT_NEAR(gripper.max_opening_m, 0.10, 1e-12);
  EXPECT_NEAR(gripper.T_flange_tcp.translation().z(), 0.15, 1e-12);
  EXPECT_NEAR(gripper.fingertip_z_m, -0.01, 1e-12);
}

TEST(GripperModel, MissingOrWrongFingerJointsAreInputErrors) {
  const std::string urdf = rm75_urdf_text();
  try {
    GripperModel::from_urdf_string(
        urdf, "g.urdf", GripperSpec{"link_7", "tcp", "finger_joint", "finger_right_joint"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("g.urdf"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'finger_joint'"), std::string::npos);
  }
  EXPECT_THROW(GripperModel::from_urdf_string(
                   urdf, "g.urdf", GripperSpec{"link_7", "tcp", "joint_7", "finger_right_joint"}),
               InputError);
  // A follower that does not mimic the driver.
  EXPECT_THROW(
      GripperModel::from_urdf_string(
          replaced_all(urdf, "<mimic joint=\"finger_left_joint\"", "<mimic joint=\"joint_7\""),
          "g.urdf"),
      InputError);
}

}  // namespace
}  // namespace gv2r::core
