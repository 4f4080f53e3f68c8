#include "core/grasp/anygrasp_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/common/error.hpp"
#include "core/io/npy.hpp"
#include "core/kinematics/kinematic_chain.hpp"

namespace gv2r::core {
namespace {
namespace fs = std::filesystem;

fs::path out_path(const std::string& name) {
  fs::create_directories(GV2R_TEST_OUTPUT_DIR);
  return fs::path(GV2R_TEST_OUTPUT_DIR) / name;
}

const GripperModel& rm75_gripper() {
  static const GripperModel gripper =
      GripperModel::from_urdf_file(KinematicChain::default_urdf_path());
  return gripper;
}

// One graspnetAPI row: score, width, height, depth, R (row-major), t, object_id.
std::vector<double> row(double score, double width, double depth, const Eigen::Matrix3d& R,
                        const Eigen::Vector3d& t) {
  std::vector<double> r = {score, width, 0.02, depth};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.push_back(R(i, j));
  r.insert(r.end(), {t.x(), t.y(), t.z(), -1.0});
  return r;
}

std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

TEST(AnyGraspReader, ConvertsToTheTcpConventionInTheBaseFrame) {
  // Grasp 0: graspnet frame = camera frame, so approach = camera x, closing = camera y.
  // Grasp 1: approach along camera +z (into the scene), closing along camera x.
  Eigen::Matrix3d R1;
  R1.col(0) = Eigen::Vector3d(0, 0, 1);
  R1.col(1) = Eigen::Vector3d(1, 0, 0);
  R1.col(2) = R1.col(0).cross(R1.col(1));
  NpyArray array{{2, 17}, {}};
  for (const auto& r : {row(0.9, 0.05, 0.02, Eigen::Matrix3d::Identity(), {0.1, 0.0, 0.5}),
                        row(0.4, 0.03, 0.03, R1, {0.0, 0.1, 0.6})})
    array.values.insert(array.values.end(), r.begin(), r.end());
  const auto path = out_path("grasps.npy");
  write_npy(path, array, false);

  Pose T_base_camera = Pose::Identity();
  T_base_camera.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  const auto candidates = read_anygrasp_npy(path, T_base_camera, rm75_gripper());
  ASSERT_EQ(candidates.size(), 2u);
  const double tip = rm75_gripper().fingertip_z_m;  // 0.01 m: the TCP sits this far behind the tips

  const GraspCandidate& g0 = candidates[0];
  EXPECT_EQ(g0.source, "anygrasp");
  EXPECT_DOUBLE_EQ(g0.score, 0.9);
  EXPECT_DOUBLE_EQ(g0.width_m, 0.05);
  EXPECT_LT((g0.T_base_tcp.linear().col(2) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);  // approach
  EXPECT_LT((g0.T_base_tcp.linear().col(0) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);  // closing
  EXPECT_NEAR(g0.T_base_tcp.linear().determinant(), 1.0, 1e-12);
  // Fingertips where graspnet puts them: depth beyond the translation along the approach.
  const Eigen::Vector3d tips_camera =
      Eigen::Vector3d(0.1, 0.0, 0.5) + 0.02 * Eigen::Vector3d::UnitX();
  EXPECT_LT((g0.T_base_tcp * Eigen::Vector3d(0, 0, tip) - (T_base_camera * tips_camera)).norm(),
            1e-12);

  const GraspCandidate& g1 = candidates[1];
  EXPECT_LT((g1.T_base_tcp.linear().col(2) - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
  EXPECT_LT((g1.T_base_tcp.linear().col(0) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((g1.T_base_tcp.translation() - Eigen::Vector3d(1.0, 0.1, 0.6 + 0.03 - tip)).norm(),
            1e-12);
}

TEST(AnyGraspReader, ReadsFloat32AndEmptyGroups) {
  NpyArray array{{1, 17}, row(0.5, 0.04, 0.02, Eigen::Matrix3d::Identity(), {0, 0, 0.4})};
  const auto path = out_path("grasps32.npy");
  write_npy(path, array, true);
  EXPECT_EQ(read_anygrasp_npy(path, Pose::Identity(), rm75_gripper()).size(), 1u);
  const auto empty = out_path("empty.npy");
  write_npy(empty, NpyArray{{0, 17}, {}}, true);
  EXPECT_TRUE(read_anygrasp_npy(empty, Pose::Identity(), rm75_gripper()).empty());
}

TEST(AnyGraspReader, WrongShapesAndBadRowsAreInputErrors) {
  const auto path = out_path("bad_shape.npy");
  write_npy(path, NpyArray{{3, 16}, std::vector<double>(48, 0.0)}, true);
  std::string message =
      input_error_of([&] { read_anygrasp_npy(path, Pose::Identity(), rm75_gripper()); });
  EXPECT_NE(message.find("bad_shape.npy"), std::string::npos) << message;
  EXPECT_NE(message.find("N x 17"), std::string::npos) << message;
  EXPECT_NE(message.find("(3, 16)"), std::string::npos) << message;

  write_npy(path, NpyArray{{17}, std::vector<double>(17, 0.0)}, true);
  EXPECT_THROW(read_anygrasp_npy(path, Pose::Identity(), rm75_gripper()), InputError);

  // A scaled rotation in row 1.
  const auto bad_rotation = out_path("bad_rotation.npy");
  NpyArray array{{2, 17}, {}};
  for (const auto& r : {row(0.9, 0.05, 0.02, Eigen::Matrix3d::Identity(), {0, 0, 0.5}),
                        row(0.9, 0.05, 0.02, 2.0 * Eigen::Matrix3d::Identity(), {0, 0, 0.5})})
    array.values.insert(array.values.end(), r.begin(), r.end());
  write_npy(bad_rotation, array, false);
  message =
      input_error_of([&] { read_anygrasp_npy(bad_rotation, Pose::Identity(), rm75_gripper()); });
  EXPECT_NE(message.find("row 1"), std::string::npos) << message;

  // Missing file.
  EXPECT_THROW(read_anygrasp_npy(out_path("missing.npy"), Pose::Identity(), rm75_gripper()),
               InputError);
}

}  // namespace
}  // namespace gv2r::core
