#include "sim/sensor/camera_model.hpp"

#include <gtest/gtest.h>

namespace gv2r::sim {
namespace {

TEST(CameraModel, FieldOfViewMatchesTheD435FocalLength) {
  const double fovy = fovy_deg_for(610.65, 480);
  EXPECT_NEAR(fovy, 42.91, 0.01);
  const core::Intrinsics K = mujoco_camera_intrinsics(fovy, 640, 480);
  EXPECT_NEAR(K.fy, 610.65, 1e-9);
  EXPECT_NEAR(K.fx, 610.65, 1e-9);  // MuJoCo renders square pixels
  EXPECT_DOUBLE_EQ(K.cx, 319.5);    // principal point at the image centre
  EXPECT_DOUBLE_EQ(K.cy, 239.5);
  const core::Intrinsics small = mujoco_camera_intrinsics(fovy, 160, 120);
  EXPECT_NEAR(small.fy, 610.65 / 4.0, 1e-9);
  EXPECT_DOUBLE_EQ(small.cx, 79.5);
}

TEST(CameraModel, LookAtGivesAnOpenCvFrame) {
  const Eigen::Vector3d position(1.0, 0.0, 0.5), target(0.0, 0.0, 0.5);
  const core::Pose T = look_at(position, target);
  EXPECT_TRUE(T.linear().isUnitary(1e-12));
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
  // z forward (towards the target), y down (image rows grow downwards), x right.
  EXPECT_TRUE(T.linear().col(2).isApprox(Eigen::Vector3d(-1, 0, 0), 1e-12));
  EXPECT_TRUE(T.linear().col(1).isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
  EXPECT_TRUE(T.linear().col(0).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_THROW(look_at(position, position + Eigen::Vector3d(0, 0, -1)), std::invalid_argument);
}

TEST(CameraModel, MujocoCameraFrameIsTheOpticalFrameTurnedAboutX) {
  const Eigen::Matrix3d R = R_mujoco_camera_opencv();
  EXPECT_TRUE(
      R.isApprox(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix(), 1e-12));
}

}  // namespace
}  // namespace gv2r::sim
