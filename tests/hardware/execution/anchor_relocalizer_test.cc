// The held object's anchors found in a live image by their O0 appearance, and the depth
// measurement read there instead of at the anchors' projections.
#include "hardware/execution/anchor_relocalizer.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "hardware/execution/held_object_depth.hpp"

namespace gv2r::hw {
namespace {

constexpr int kWidth = 320, kHeight = 240;

core::Intrinsics camera() {
  core::Intrinsics K;
  K.width = kWidth;
  K.height = kHeight;
  K.fx = K.fy = 300.0;
  K.cx = 160.0;
  K.cy = 120.0;
  return K;
}

// Blurred seeded noise in a textured square (the object) on a flat grey background.
cv::Mat textured_object(unsigned seed) {
  cv::Mat image(kHeight, kWidth, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::Mat noise(120, 120, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.5);
  noise.copyTo(image(cv::Rect(100, 60, 120, 120)));
  return image;
}

cv::Mat shifted(const cv::Mat& image, double du, double dv) {
  cv::Mat out;
  const cv::Matx23d M(1, 0, du, 0, 1, dv);
  cv::warpAffine(image, out, M, image.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

// Depth of the object surface: a plane slanted along u (1 mm per pixel) in front of 1.0 m.
float plane_depth(double u) { return static_cast<float>(0.5 + 0.001 * (u - 100)); }

cv::Mat depth_image(double du, double dz) {
  cv::Mat depth(kHeight, kWidth, CV_32F, cv::Scalar(1.0f));
  for (int v = 60; v < 180; ++v)
    for (int u = 100; u < 220; ++u) {
      const int us = static_cast<int>(std::lround(u + du));
      if (us >= 0 && us < kWidth) depth.at<float>(v, us) = plane_depth(u) + static_cast<float>(dz);
    }
  return depth;
}

core::AnchorSet anchors_on_object() {
  core::AnchorSet anchors;
  const core::Intrinsics K = camera();
  int id = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      core::Anchor a;
      a.id = id++;
      a.part = "body";
      a.uv = Eigen::Vector2d(125 + 35 * i, 85 + 35 * j);
      a.p_camera = K.back_project(a.uv.x(), a.uv.y(), plane_depth(a.uv.x()));
      anchors.push_back(a);
    }
  return anchors;
}

TEST(AnchorRelocalizer, FindsAnchorsDisplacedSidewaysByTheirFirstFrameAppearance) {
  const cv::Mat first = textured_object(7);
  const core::AnchorSet anchors = anchors_on_object();
  AnchorRelocalizer relocalizer(first, anchors, AnchorRelocalizerOptions{});
  std::vector<Eigen::Vector2d> predicted;
  for (const auto& a : anchors) predicted.push_back(a.uv);  // where the plan expects them
  // The object drifts away from its plan over the images, as under a calibration residual.
  const Eigen::Vector2d shift(12.4, -5.3);
  std::vector<std::optional<Eigen::Vector2d>> found;
  for (const double fraction : {0.0, 0.25, 0.5, 0.75, 1.0})
    found =
        relocalizer.locate(shifted(first, fraction * shift.x(), fraction * shift.y()), predicted);
  ASSERT_EQ(found.size(), anchors.size());
  for (size_t k = 0; k < anchors.size(); ++k) {
    ASSERT_TRUE(found[k].has_value()) << "anchor " << k;
    EXPECT_LT((*found[k] - (anchors[k].uv + shift)).norm(), 0.3) << "anchor " << k;
  }
}

TEST(AnchorRelocalizer, AnchorsThatDoNotMatchTheirTemplateAreNotFound) {
  const cv::Mat first = textured_object(7);
  const core::AnchorSet anchors = anchors_on_object();
  AnchorRelocalizer relocalizer(first, anchors, AnchorRelocalizerOptions{});
  cv::Mat live = first.clone();
  // The gripper covers the left column of anchors; another texture replaces the object there.
  const cv::Mat other = textured_object(99);
  other(cv::Rect(100, 60, 45, 120)).copyTo(live(cv::Rect(100, 60, 45, 120)));
  std::vector<Eigen::Vector2d> predicted;
  for (const auto& a : anchors) predicted.push_back(a.uv);
  const auto found = relocalizer.locate(live, predicted);
  for (size_t k = 0; k < anchors.size(); ++k) {
    if (anchors[k].uv.x() < 140)
      EXPECT_FALSE(found[k].has_value()) << "covered anchor " << k;
    else
      EXPECT_TRUE(found[k].has_value()) << "visible anchor " << k;
  }
}

TEST(AnchorRelocalizer, DepthReadWhereTheAnchorsAreFoundIsFreeOfTheSidewaysBias) {
  // The held object is 10 px to the side and 4 mm deeper than planned. Read at the projected
  // positions, the slanted surface adds -10 mm of bias; read where the anchors are found, the
  // measurement is the true 4 mm.
  const cv::Mat first = textured_object(3);
  const core::AnchorSet anchors = anchors_on_object();
  const double du = 10.0, dz = 0.004;
  const cv::Mat live_rgb = shifted(first, du, 0.0);
  const cv::Mat live_depth = depth_image(du, dz);
  std::vector<Eigen::Vector3d> expected;
  std::vector<Eigen::Vector2d> predicted;
  for (const auto& a : anchors) {
    expected.push_back(a.p_camera);
    predicted.push_back(a.uv);
  }
  HeldObjectDepthOptions options;
  AnchorRelocalizer relocalizer(first, anchors, AnchorRelocalizerOptions{});
  relocalizer.locate(first, predicted);  // at rest, as after the grasp
  relocalizer.locate(shifted(first, du / 2, 0.0), predicted);
  const auto found = relocalizer.locate(live_rgb, predicted);
  const auto at_found = measure_held_object_depth(live_depth, camera(), expected, options, &found);
  const auto at_projection = measure_held_object_depth(live_depth, camera(), expected, options);
  ASSERT_TRUE(at_found.has_value());
  ASSERT_TRUE(at_projection.has_value());
  std::printf(
      "depth error read at the found anchors %.2f mm, at their projections %.2f mm (true "
      "%.2f mm)\n",
      1000 * at_found->depth_error_m, 1000 * at_projection->depth_error_m, 1000 * dz);
  EXPECT_NEAR(at_found->depth_error_m, dz, 0.0015);
  EXPECT_GT(std::fabs(at_projection->depth_error_m - dz), 0.005);
}

TEST(AnchorRelocalizer, RejectsImagesOfAnotherSize) {
  const cv::Mat first = textured_object(1);
  const core::AnchorSet anchors = anchors_on_object();
  AnchorRelocalizer relocalizer(first, anchors, AnchorRelocalizerOptions{});
  std::vector<Eigen::Vector2d> predicted(anchors.size(), Eigen::Vector2d(160, 120));
  EXPECT_THROW(relocalizer.locate(cv::Mat(100, 100, CV_8UC3, cv::Scalar(0)), predicted),
               std::invalid_argument);
}

}  // namespace
}  // namespace gv2r::hw
