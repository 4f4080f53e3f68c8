#include "core/grasp/antipodal_sampler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/kinematics/kinematic_chain.hpp"
#include "tests/common/shared_data.hpp"
#include "tests/fixtures/synthetic_rgbd.hpp"

namespace gv2r::core {
namespace {

const GripperModel& rm75_gripper() {
  static const GripperModel gripper =
      GripperModel::from_urdf_file(KinematicChain::default_urdf_path());
  return gripper;
}

std::vector<GraspCandidate> sample(const SceneBundle& bundle, const Config& config = Config()) {
  const GraspScene scene = GraspScene::from_bundle(bundle, GraspSceneOptions::from_config(config));
  return sample_antipodal_grasps(scene, rm75_gripper(), AntipodalOptions::from_config(config));
}

// Every candidate must fit the stroke, approach from above or the side, and hold its TCP (the
// point between the pads) within 1 cm of the object's bounding box `lo`..`hi` (base frame).
void expect_valid(const std::vector<GraspCandidate>& candidates, const Eigen::Vector3d& lo,
                  const Eigen::Vector3d& hi) {
  const double clearance = Config().get<double>("grasp.finger_clearance_m");
  for (const auto& c : candidates) {
    EXPECT_EQ(c.source, "antipodal");
    EXPECT_GT(c.score, 0.0);
    EXPECT_LE(c.score, 1.0);
    EXPECT_LE(c.width_m + 2 * clearance, rm75_gripper().max_opening_m + 1e-12);
    EXPECT_LE(c.T_base_tcp.linear().col(2).z(), std::sin(10.0 * M_PI / 180.0) + 1e-12);
    EXPECT_NEAR(c.T_base_tcp.linear().determinant(), 1.0, 1e-9);
    const Eigen::Vector3d p = c.T_base_tcp.translation();
    const Eigen::Vector3d outside = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
    EXPECT_LT(outside.norm(), 0.01) << p.transpose();
  }
}

// The best candidate's TCP projects into the object mask.
void expect_in_mask(const GraspCandidate& c, const SceneBundle& bundle) {
  const Eigen::Vector3d p_camera = bundle.T_base_camera.inverse() * c.T_base_tcp.translation();
  const Eigen::Vector2d uv = bundle.intrinsics.project(p_camera);
  EXPECT_TRUE(bundle.parts[0].mask.at<uint8_t>(static_cast<int>(std::lround(uv.y())),
                                               static_cast<int>(std::lround(uv.x()))));
}

TEST(AntipodalSampler, GraspsTheBoxAcrossItsNarrowSide) {
  const fixtures::Box box;  // 0.10 x 0.05 x 0.08: only the 5 cm side fits the 8 cm stroke
  const SceneBundle bundle =
      fixtures::render_on_table(box, fixtures::default_camera(), fixtures::vga_intrinsics());
  const auto candidates = sample(bundle);
  ASSERT_FALSE(candidates.empty());
  expect_valid(candidates, {0.35, -0.025, 0.0}, {0.45, 0.025, 0.08});
  for (size_t i = 1; i < candidates.size(); ++i)
    EXPECT_GE(candidates[i - 1].score, candidates[i].score);
  const GraspCandidate& best = candidates.front();
  expect_in_mask(best, bundle);
  // Closing along base y (the narrow side), within 10 degrees; width 5 cm within 3 mm.
  EXPECT_GT(std::abs(best.T_base_tcp.linear().col(0).y()), std::cos(10.0 * M_PI / 180.0));
  EXPECT_NEAR(best.width_m, 0.05, 0.003);
  EXPECT_GT(best.score, 0.8);
  // Over the box.
  EXPECT_LT(std::abs(best.T_base_tcp.translation().x() - 0.4), 0.05);
  EXPECT_LT(std::abs(best.T_base_tcp.translation().y()), 0.01);
}

TEST(AntipodalSampler, GraspsTheCylinderAcrossItsDiameter) {
  const fixtures::Cylinder cylinder;  // radius 2.5 cm, 12 cm tall: the axis does not fit
  const SceneBundle bundle =
      fixtures::render_on_table(cylinder, fixtures::default_camera(), fixtures::vga_intrinsics());
  const auto candidates = sample(bundle);
  ASSERT_FALSE(candidates.empty());
  expect_valid(candidates, {0.375, -0.025, 0.0}, {0.425, 0.025, 0.12});
  const GraspCandidate& best = candidates.front();
  expect_in_mask(best, bundle);
  EXPECT_LT(std::abs(best.T_base_tcp.linear().col(0).z()),
            std::sin(10.0 * M_PI / 180.0));  // horizontal
  EXPECT_NEAR(best.width_m, 0.05, 0.003);
  // Antipodal across the diameter: the jaws meet the cylinder on the two lines where its surface
  // is extreme along the closing axis, i.e. its axis shifted by +-r along that (horizontal)
  // axis; in the TCP frame these lines have the axis' y and z, so a stretch of the axis must
  // lie on the pads (|y| within the half width, z within the finger span), with 2 mm to spare.
  const Pose T_tcp_base = best.T_base_tcp.inverse();
  const GripperModel& g = rm75_gripper();
  bool on_pads = false;
  for (double z = 0.0; z <= cylinder.height_m; z += 0.001) {
    const Eigen::Vector3d on_axis =
        T_tcp_base * Eigen::Vector3d(cylinder.centre_xy.x(), cylinder.centre_xy.y(), z);
    if (std::abs(on_axis.y()) <= 0.5 * g.finger_width_m - 0.002 &&
        on_axis.z() >= g.finger_root_z_m + 0.002 && on_axis.z() <= g.fingertip_z_m - 0.002)
      on_pads = true;
  }
  EXPECT_TRUE(on_pads);
}

TEST(AntipodalSampler, ObjectsWiderThanTheStrokeGetNoGrasp) {
  fixtures::Box wide;
  wide.size_m = {0.12, 0.11, 0.10};
  const SceneBundle bundle =
      fixtures::render_on_table(wide, fixtures::default_camera(), fixtures::vga_intrinsics());
  EXPECT_TRUE(sample(bundle).empty());
}

TEST(AntipodalSampler, AMaskThatExcludesTheObjectYieldsNoGrasp) {
  SceneBundle bundle = fixtures::render_on_table(fixtures::Box{}, fixtures::default_camera(),
                                                 fixtures::vga_intrinsics());
  // A mask on bare table beside the box.
  cv::Mat mask = cv::Mat::zeros(bundle.depth_m.size(), CV_8U);
  mask(cv::Rect(20, 350, 120, 100)).setTo(255);
  ASSERT_EQ(cv::countNonZero(mask & bundle.parts[0].mask), 0);
  bundle.parts[0].mask = mask;
  EXPECT_TRUE(sample(bundle).empty());
  // No mask at all: nothing to sample.
  bundle.parts[0].mask = cv::Mat::zeros(bundle.depth_m.size(), CV_8U);
  EXPECT_TRUE(sample(bundle).empty());
}

TEST(AntipodalSampler, IsDeterministicForASeed) {
  const SceneBundle bundle = fixtures::render_on_table(
      fixtures::Cylinder{}, fixtures::default_camera(), fixtures::vga_intrinsics());
  const auto a = sample(bundle), b = sample(bundle);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].T_base_tcp.matrix(), b[i].T_base_tcp.matrix());
    EXPECT_EQ(a[i].score, b[i].score);
  }
  Config other;
  other.set("grasp.seed=5");
  const auto c = sample(bundle, other);
  ASSERT_FALSE(c.empty());
  EXPECT_NE(c.front().T_base_tcp.matrix(), a.front().T_base_tcp.matrix());
}

TEST(AntipodalSampler, SuppressesNearDuplicates) {
  const SceneBundle bundle = fixtures::render_on_table(fixtures::Box{}, fixtures::default_camera(),
                                                       fixtures::vga_intrinsics());
  const auto candidates = sample(bundle);
  for (size_t i = 0; i < candidates.size(); ++i)
    for (size_t j = i + 1; j < candidates.size(); ++j)
      EXPECT_FALSE(translation_distance(candidates[i].T_base_tcp, candidates[j].T_base_tcp) <
                       0.01 &&
                   grasp_rotation_distance(candidates[i].T_base_tcp, candidates[j].T_base_tcp) <
                       15.0 * M_PI / 180.0);
  EXPECT_LE(candidates.size(), 40u);
}

TEST(GraspRotationDistance, TreatsAHalfTurnAboutTheApproachAsTheSameGrasp) {
  const Pose a = Pose::Identity();
  Pose b = Pose::Identity();
  b.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(grasp_rotation_distance(a, b), 0.0, 1e-9);
  b.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_NEAR(grasp_rotation_distance(a, b), 0.3, 1e-9);
}

}  // namespace
}  // namespace gv2r::core

namespace gv2r::core {
namespace {

TEST(AntipodalSampler, FindsGraspsOnTheRealWateringCan) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  // Real 1280x720 RGB-D with sensor holes, 1 mm depth steps and an imprecise mask edge.
  const SceneBundle bundle =
      read_scene_bundle(std::string(GV2R_SHARED_DATA_DIR) + "/rigvid-wateringcan/scene");
  AntipodalStats stats;
  const GraspScene scene =
      GraspScene::from_bundle(bundle, GraspSceneOptions::from_config(Config()));
  const auto candidates = sample_antipodal_grasps(scene, rm75_gripper(),
                                                  AntipodalOptions::from_config(Config()), &stats);
  ASSERT_FALSE(candidates.empty());
  EXPECT_EQ(stats.kept, static_cast<long>(candidates.size()));
  EXPECT_GT(stats.too_wide, 0);  // the can's body is wider than the 8 cm stroke
  cv::Mat near_mask;
  cv::dilate(bundle.object_mask(), near_mask, cv::Mat::ones(21, 21, CV_8U));
  for (const auto& c : candidates) {
    EXPECT_LE(c.width_m + 0.02, rm75_gripper().max_opening_m + 1e-12);
    const Eigen::Vector2d uv =
        bundle.intrinsics.project(bundle.T_base_camera.inverse() * c.T_base_tcp.translation());
    EXPECT_TRUE(near_mask.at<uint8_t>(static_cast<int>(std::lround(uv.y())),
                                      static_cast<int>(std::lround(uv.x()))));
  }
}

}  // namespace
}  // namespace gv2r::core
