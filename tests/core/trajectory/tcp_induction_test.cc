#include "core/trajectory/tcp_induction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"

namespace gv2r::core {
namespace {

Pose rotation_about(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double angle) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  T.translation() = centre - T.linear() * centre;  // rotation about `centre`
  return T;
}

TEST(TcpInduction, AppliesTheRelativeMotionToTheGraspPose) {
  Pose T_base_tcp0 =
      make_pose(Eigen::Vector3d(0.4, 0.0, 0.1),
                Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())));
  std::vector<MotionSample> motion;
  motion.push_back({0, Pose::Identity(), true});
  Pose lift = Pose::Identity();
  lift.translation() = Eigen::Vector3d(0, 0, 0.1);
  motion.push_back({1, lift, true});
  motion.push_back(
      {2, rotation_about(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), M_PI / 2), false});

  const TcpTrajectory tcp = induce_tcp_trajectory(motion, T_base_tcp0);
  ASSERT_EQ(tcp.size(), 3u);
  EXPECT_LT((tcp[0].T_base_tcp.matrix() - T_base_tcp0.matrix()).norm(), 1e-15);
  // Lift: 10 cm up, same orientation.
  EXPECT_LT((tcp[1].T_base_tcp.translation() - Eigen::Vector3d(0.4, 0.0, 0.2)).norm(), 1e-15);
  EXPECT_LT((tcp[1].T_base_tcp.linear() - T_base_tcp0.linear()).norm(), 1e-15);
  // Quarter turn about the base z axis: (0.4, 0, 0.1) -> (0, 0.4, 0.1), x axis -> y axis.
  EXPECT_LT((tcp[2].T_base_tcp.translation() - Eigen::Vector3d(0.0, 0.4, 0.1)).norm(), 1e-12);
  EXPECT_LT((tcp[2].T_base_tcp.linear().col(0) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);
  EXPECT_EQ(tcp[2].t, 2);
  EXPECT_FALSE(tcp[2].verified);
  EXPECT_TRUE(tcp[1].verified);
}

TEST(TcpInduction, ObjectCentreCopyKeepsTheInitialOffset) {
  // The object turns 90 degrees about its own centre (0.5, 0, 0.1): its centre does not move,
  // so the copied TCP position does not move either, while the grasp-conditioned TCP swings.
  const Eigen::Vector3d centre(0.5, 0.0, 0.1);
  const Pose T_base_tcp0 =
      make_pose(Eigen::Vector3d(0.45, 0.0, 0.1), Eigen::Quaterniond::Identity());
  const std::vector<MotionSample> motion = {
      {0, Pose::Identity(), true},
      {1, rotation_about(centre, Eigen::Vector3d::UnitZ(), M_PI / 2), true}};
  const TcpTrajectory copy = induce_object_centre_copy(motion, centre, T_base_tcp0);
  EXPECT_LT((copy[1].T_base_tcp.translation() - Eigen::Vector3d(0.45, 0.0, 0.1)).norm(), 1e-12);
  EXPECT_LT((copy[1].T_base_tcp.linear().col(0) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);
  const TcpTrajectory fixed = induce_object_centre_copy(motion, centre, T_base_tcp0, false);
  EXPECT_LT((fixed[1].T_base_tcp.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  const TcpTrajectory grasped = induce_tcp_trajectory(motion, T_base_tcp0);
  EXPECT_LT((grasped[1].T_base_tcp.translation() - Eigen::Vector3d(0.5, -0.05, 0.1)).norm(), 1e-12);

  // A pure translation moves both variants the same way.
  Pose shift = Pose::Identity();
  shift.translation() = Eigen::Vector3d(0.0, 0.1, 0.05);
  const TcpTrajectory moved = induce_object_centre_copy({{0, shift, true}}, centre, T_base_tcp0);
  EXPECT_LT((moved[0].T_base_tcp.translation() - Eigen::Vector3d(0.45, 0.1, 0.15)).norm(), 1e-12);
}

TEST(TcpInduction, AnchorCentroidIsInTheBaseFrame) {
  AnchorSet anchors = {{0, "body", {0, 0}, {0.0, 0.0, 1.0}}, {1, "body", {0, 0}, {0.2, 0.0, 1.0}}};
  Pose T_base_camera = Pose::Identity();
  T_base_camera.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  EXPECT_LT((anchor_centroid_base(anchors, T_base_camera) - Eigen::Vector3d(0.1, 0.0, 1.5)).norm(),
            1e-15);
  EXPECT_THROW(anchor_centroid_base({}, T_base_camera), InputError);
}

}  // namespace
}  // namespace gv2r::core
