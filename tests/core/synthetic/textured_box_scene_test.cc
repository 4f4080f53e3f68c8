#include "core/synthetic/textured_box_scene.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace gv2r::core {
namespace {

TEST(TexturedBoxScene, DepthIsMetricAndMasksCoverTheirFaces) {
  const Intrinsics K{320, 240, 306.2, 305.3, 159.5, 119.5};
  const Pose T_camera_object = make_pose({0.0, 0.0, 0.6}, Eigen::Vector3d(1, 1, 0), 0.6);
  const TexturedBoxScene scene(K, {0.12, 0.09, 0.10}, T_camera_object, 1.1, 3);
  const SceneBundle bundle = scene.observation(Pose::Identity());
  ASSERT_GE(bundle.parts.size(), 2u);
  const Eigen::Vector3d half(0.06, 0.045, 0.05);
  for (const auto& part : bundle.parts) {
    int checked = 0;
    for (int v = 0; v < K.height; v += 3)
      for (int u = 0; u < K.width; u += 3) {
        if (!part.mask.at<uchar>(v, u)) continue;
        const Eigen::Vector3d p_object =
            T_camera_object.inverse() * K.back_project(u, v, bundle.depth_m.at<float>(v, u));
        // On the named face, within the 1 mm depth quantisation (plus pixel-edge slack).
        const Eigen::Vector3d ratio = p_object.cwiseQuotient(half);
        const double on_face = part.name == "front" || part.name == "back"   ? std::abs(ratio.z())
                               : part.name == "top" || part.name == "bottom" ? std::abs(ratio.y())
                                                                             : std::abs(ratio.x());
        EXPECT_NEAR(on_face, 1.0, 0.03) << part.name << " at " << u << "," << v;
        EXPECT_LE(ratio.cwiseAbs().maxCoeff(), 1.05) << part.name;
        ++checked;
      }
    EXPECT_GT(checked, 10) << part.name;
  }
  // The wall behind is at its stated depth.
  EXPECT_NEAR(bundle.depth_m.at<float>(2, 2), 1.1f, 0.001f);
}

TEST(TexturedBoxScene, RenderingIsDeterministicAndMovesWithTheMotion) {
  const Intrinsics K{160, 120, 153.1, 152.7, 79.5, 59.5};
  const TexturedBoxScene scene(K, {0.12, 0.09, 0.10},
                               make_pose({0, 0, 0.6}, Eigen::Vector3d::UnitY(), 0.5), 1.1, 1);
  const auto a = scene.render(Pose::Identity());
  const auto b = scene.render(Pose::Identity());
  EXPECT_EQ(cv::norm(a.rgb, b.rgb, cv::NORM_INF), 0.0);
  const auto moved = scene.render(make_pose({0.05, 0, 0}, Eigen::Vector3d::UnitZ(), 0.0));
  cv::Moments m0 = cv::moments(a.part_id > 0, true), m1 = cv::moments(moved.part_id > 0, true);
  // 5 cm to the right at 0.6 m is about 153 * 0.05 / 0.6 = 12.8 px (faces at 0.55-0.65 m).
  EXPECT_NEAR(m1.m10 / m1.m00 - m0.m10 / m0.m00, 12.8, 1.5);
}

}  // namespace
}  // namespace gv2r::core
