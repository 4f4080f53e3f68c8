#include "core/grasp/grasp_scene.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/common/error.hpp"
#include "tests/fixtures/synthetic_rgbd.hpp"

namespace gv2r::core {
namespace {

class BoxScene : public ::testing::Test {
 protected:
  const fixtures::Box box;  // 0.10 (x) x 0.05 (y) x 0.08 (z) at (0.4, 0)
  const SceneBundle bundle =
      fixtures::render_on_table(box, fixtures::default_camera(), fixtures::vga_intrinsics());
  const GraspScene scene =
      GraspScene::from_bundle(bundle, GraspSceneOptions::from_config(Config()));
};

TEST_F(BoxScene, FindsTheTablePlane) {
  ASSERT_TRUE(scene.table().has_value());
  EXPECT_GT(scene.table()->normal.z(), 0.9999);
  EXPECT_NEAR(scene.table()->offset, 0.0, 1e-4);
}

TEST_F(BoxScene, ObjectPointsLieOnTheBoxWithOutwardNormals) {
  const auto& points = scene.object_points();
  ASSERT_GT(points.size(), 500u);
  EXPECT_LE(points.size(), 3000u);
  int top = 0, front = 0, silhouette = 0;
  for (const auto& p : points) {
    // On the box surface (within a millimetre).
    const Eigen::Vector3d local = p.p_base - Eigen::Vector3d(0.4, 0.0, 0.04);
    EXPECT_LT((local.cwiseAbs() - Eigen::Vector3d(0.05, 0.025, 0.04)).maxCoeff(), 1e-3);
    EXPECT_TRUE(bundle.parts[0].mask.at<uint8_t>(p.v, p.u));
    if (!p.has_normal) continue;
    EXPECT_NEAR(p.n_base.norm(), 1.0, 1e-9);
    if (p.silhouette) {
      ++silhouette;
      // Seen edge-on: perpendicular to the viewing ray.
      const Eigen::Vector3d ray = (p.p_base - bundle.T_base_camera.translation()).normalized();
      EXPECT_LT(std::abs(p.n_base.dot(ray)), 1e-6);
      continue;
    }
    // Points near an edge (the 5 mm plane-fit radius, stretched on the obliquely seen top face)
    // blend the two faces' normals.
    const Eigen::Vector3d to_face =
        (local.cwiseAbs() - Eigen::Vector3d(0.05, 0.025, 0.04)).cwiseAbs();
    if ((to_face.array() < 0.01).count() > 1) continue;
    if (std::abs(local.z() - 0.04) < 1e-6) {
      ++top;
      EXPECT_GT(p.n_base.z(), 0.99);
    } else if (std::abs(local.x() - 0.05) < 1e-6) {
      ++front;
      EXPECT_GT(p.n_base.x(), 0.99);  // the face towards the camera
    }
  }
  EXPECT_GT(top, 100);
  EXPECT_GT(front, 100);
  EXPECT_GT(silhouette, 50);
}

TEST_F(BoxScene, OccupancyFollowsTheSingleViewRules) {
  EXPECT_TRUE(scene.occupied({0.4, 0.0, 0.04}));    // inside the box (behind its surface)
  EXPECT_TRUE(scene.occupied({0.45, 0.0, 0.04}));   // on the face towards the camera
  EXPECT_FALSE(scene.occupied({0.4, 0.0, 0.15}));   // above it
  EXPECT_FALSE(scene.occupied({0.52, 0.0, 0.04}));  // between the box and the camera
  EXPECT_FALSE(scene.occupied({0.4, 0.10, 0.04}));  // beside it
  EXPECT_TRUE(scene.occupied({0.4, 0.10, -0.01}));  // just under the table surface
  EXPECT_FALSE(scene.occupied({0.4, 0.10, -0.2}));  // far under the table: not known solid
  EXPECT_FALSE(scene.occupied({5.0, 0.0, 0.0}));    // behind the camera
}

TEST_F(BoxScene, VisitsThePointsInsideABox) {
  // A 2 cm cube on the top face centre: every visited point is in it and in the mask.
  Pose T_base_cube = Pose::Identity();
  T_base_cube.translation() = Eigen::Vector3d(0.4, 0.0, 0.08);
  int count = 0;
  scene.for_each_point_in_box(
      T_base_cube, Eigen::Vector3d::Constant(0.02), 1, [&](const Eigen::Vector3d& p, bool in_mask) {
        ++count;
        EXPECT_TRUE(in_mask);
        EXPECT_LT((p - T_base_cube.translation()).cwiseAbs().maxCoeff(), 0.01 + 1e-9);
      });
  EXPECT_GT(count, 50);
}

// A knob on a lid: a short cylinder whose mask also covers the table around it (as a lid's
// would). The knob's silhouette against the farther surface lies inside the mask; it is an
// occluding contour all the same, and its points take the edge-on normal.
TEST(GraspScene, OccludingContoursInsideTheMaskAreSilhouettes) {
  const fixtures::Cylinder knob{{0.4, 0.0}, 0.014, 0.03};
  SceneBundle bundle =
      fixtures::render_on_table(knob, fixtures::default_camera(), fixtures::vga_intrinsics());
  cv::Mat& mask = bundle.parts[0].mask;
  cv::dilate(mask, mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, {81, 81}));
  cv::Mat interior;  // farther than the band from the mask edge
  cv::erode(mask, interior, cv::getStructuringElement(cv::MORPH_ELLIPSE, {11, 11}));
  const GraspScene scene =
      GraspScene::from_bundle(bundle, GraspSceneOptions::from_config(Config()));
  int left = 0, right = 0;
  double sum_alignment = 0.0;
  for (const auto& p : scene.object_points()) {
    if (!p.silhouette) continue;
    const Eigen::Vector3d ray = (p.p_base - bundle.T_base_camera.translation()).normalized();
    EXPECT_LT(std::abs(p.n_base.dot(ray)), 1e-6);
    // Only the nearer side of a depth jump is a contour: never the table behind the knob.
    if (interior.at<uint8_t>(p.v, p.u)) {
      EXPECT_GT(p.p_base.z(), 0.002) << "table point (" << p.u << ", " << p.v << ")";
    }
    const Eigen::Vector2d radial = p.p_base.head<2>() - knob.centre_xy;
    const bool side =
        std::abs(radial.norm() - knob.radius_m) < 1.5e-3 && p.p_base.z() < knob.height_m - 3e-3;
    if (!side) continue;
    // The band reaches a few pixels inside the limb, where the true normal has turned towards
    // the camera (and, near the base, the contour direction bends): a loose bound per point,
    // a tight one on average.
    const Eigen::Vector3d true_normal(radial.x() / radial.norm(), radial.y() / radial.norm(), 0.0);
    const double alignment = p.n_base.dot(true_normal);
    EXPECT_GT(alignment, std::cos(70.0 * M_PI / 180.0)) << "pixel (" << p.u << ", " << p.v << ")";
    sum_alignment += alignment;
    (p.p_base.y() > 0.0 ? left : right) += 1;
  }
  // Both limbs of the knob (the camera looks along -x).
  EXPECT_GE(left, 10);
  EXPECT_GE(right, 10);
  EXPECT_GT(sum_alignment / std::max(1, left + right), std::cos(30.0 * M_PI / 180.0));
}

TEST(GraspScene, RejectsMismatchedInputs) {
  const Intrinsics K = fixtures::vga_intrinsics();
  const cv::Mat depth = cv::Mat::zeros(K.height, K.width, CV_32F);
  const GraspSceneOptions options;
  EXPECT_THROW(GraspScene(depth, K, Pose::Identity(), cv::Mat::zeros(10, 10, CV_8U), options),
               InputError);
  EXPECT_THROW(GraspScene(cv::Mat::zeros(K.height, K.width, CV_16U), K, Pose::Identity(),
                          cv::Mat::zeros(K.height, K.width, CV_8U), options),
               InputError);
  // An empty mask is valid and has no object points.
  const GraspScene empty(depth, K, Pose::Identity(), cv::Mat::zeros(K.height, K.width, CV_8U),
                         options);
  EXPECT_TRUE(empty.object_points().empty());
  EXPECT_FALSE(empty.table().has_value());
}

}  // namespace
}  // namespace gv2r::core
