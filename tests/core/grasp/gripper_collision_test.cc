#include "core/grasp/gripper_collision.hpp"

#include <gtest/gtest.h>

#include "core/kinematics/kinematic_chain.hpp"
#include "tests/fixtures/synthetic_rgbd.hpp"

namespace gv2r::core {
namespace {

Pose top_down_at(const Eigen::Vector3d& p_base) {
  // Approach (z) straight down, closing (x) along base y.
  Pose T = Pose::Identity();
  T.linear().col(0) = Eigen::Vector3d(0, 1, 0);
  T.linear().col(1) = Eigen::Vector3d(1, 0, 0);
  T.linear().col(2) = Eigen::Vector3d(0, 0, -1);
  T.translation() = p_base;
  return T;
}

TEST(BoxSurfaceProbes, CoverEveryFace) {
  const auto probes = box_surface_probes(Eigen::Vector3d(0.02, 0.01, 0.04), 0.005);
  const Eigen::Vector3d half(0.01, 0.005, 0.02);
  int on_face[3][2] = {};
  for (const auto& p : probes) {
    EXPECT_LE((p.cwiseAbs() - half).maxCoeff(), 1e-12);  // never outside the box
    for (int axis = 0; axis < 3; ++axis)
      if (std::abs(std::abs(p[axis]) - half[axis]) < 1e-12) ++on_face[axis][p[axis] > 0];
  }
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) EXPECT_GT(on_face[axis][side], 0);
}

class GripperAgainstBox : public ::testing::Test {
 protected:
  const SceneBundle bundle = fixtures::render_on_table(fixtures::Box{}, fixtures::default_camera(),
                                                       fixtures::vga_intrinsics());
  const GraspScene scene =
      GraspScene::from_bundle(bundle, GraspSceneOptions::from_config(Config()));
  const GripperModel gripper = GripperModel::from_urdf_file(KinematicChain::default_urdf_path());
  const GripperProbes probes{gripper, 0.008};
};

TEST_F(GripperAgainstBox, OpenFingersAroundTheNarrowSideAreFree) {
  // TCP 5 mm below the top face, fingers 7 cm apart across the 5 cm side.
  const GripperCollision c =
      probes.check(scene, top_down_at({0.4, 0.0, 0.075}), 0.07, 0.005, false);
  EXPECT_EQ(c.probes, static_cast<int>(probes.probe_count()));
  EXPECT_FALSE(c.collides()) << c.colliding;
  EXPECT_EQ(c.fraction(), 0.0);
}

TEST_F(GripperAgainstBox, FingersClosedOnTheObjectCollide) {
  const GripperCollision c =
      probes.check(scene, top_down_at({0.4, 0.0, 0.075}), 0.03, 0.005, false);
  EXPECT_TRUE(c.collides());
  EXPECT_GT(c.fraction(), 0.0);
  EXPECT_LT(c.fraction(), 0.5);
  // stop_at_first ends at the first hit.
  EXPECT_EQ(probes.check(scene, top_down_at({0.4, 0.0, 0.075}), 0.03, 0.005, true).colliding, 1);
}

TEST_F(GripperAgainstBox, TheTableCountsAsCollision) {
  // Beside the box, fingertips 1 cm into the table.
  const GripperCollision c = probes.check(scene, top_down_at({0.4, 0.15, 0.0}), 0.07, 0.005, false);
  EXPECT_TRUE(c.collides());
  // High above everything: free.
  EXPECT_FALSE(probes.check(scene, top_down_at({0.4, 0.15, 0.3}), 0.07, 0.005, false).collides());
}

}  // namespace
}  // namespace gv2r::core
