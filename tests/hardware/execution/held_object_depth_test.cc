#include "hardware/execution/held_object_depth.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gv2r::hw {
namespace {

core::Intrinsics camera() {
  core::Intrinsics K;
  K.width = 320;
  K.height = 240;
  K.fx = K.fy = 300.0;
  K.cx = 160.0;
  K.cy = 120.0;
  return K;
}

// A fronto-parallel object patch at `object_z` over a background at 1.0 m, with noise.
cv::Mat depth_image(double object_z, double noise_m, unsigned seed) {
  cv::Mat depth(240, 320, CV_32F, cv::Scalar(1.0f));
  depth(cv::Rect(100, 60, 120, 120)).setTo(cv::Scalar(static_cast<float>(object_z)));
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, static_cast<float>(noise_m));
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) depth.at<float>(v, u) += noise(rng);
  return depth;
}

std::vector<Eigen::Vector3d> anchors_on_patch(double z) {
  std::vector<Eigen::Vector3d> p;
  const core::Intrinsics K = camera();
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const double u = 110 + 25 * i, v = 70 + 25 * j;
      p.emplace_back((u - K.cx) / K.fx * z, (v - K.cy) / K.fy * z, z);
    }
  return p;
}

TEST(HeldObjectDepth, MeasuresTheDepthOffsetOfTheHeldObject) {
  // The object is 6 mm farther than expected; 1 mm sensor noise.
  const auto result = measure_held_object_depth(depth_image(0.606, 0.001, 1), camera(),
                                                anchors_on_patch(0.600), {});
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->anchors_used, 25);
  EXPECT_NEAR(result->depth_error_m, 0.006, 0.0005);
}

TEST(HeldObjectDepth, AnchorsOnAnotherSurfaceAreGatedOut) {
  std::vector<Eigen::Vector3d> expected = anchors_on_patch(0.600);
  // Three anchors whose projections fall on the background (0.4 m behind the object).
  expected.push_back({-0.25, -0.18, 0.6});
  expected.push_back({0.25, 0.18, 0.6});
  expected.push_back({0.25, -0.18, 0.6});
  const auto result =
      measure_held_object_depth(depth_image(0.603, 0.0005, 2), camera(), expected, {});
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->anchors_used, 25);
  EXPECT_NEAR(result->depth_error_m, 0.003, 0.0005);
}

TEST(HeldObjectDepth, TooFewUsableAnchorsOrDepthHolesGiveNoMeasurement) {
  cv::Mat holes = depth_image(0.6, 0.0, 3);
  holes(cv::Rect(100, 60, 120, 120)).setTo(cv::Scalar(0.0f));  // no depth on the object
  EXPECT_FALSE(measure_held_object_depth(holes, camera(), anchors_on_patch(0.6), {}).has_value());
  // Two anchors on the object, three required.
  const std::vector<Eigen::Vector3d> all = anchors_on_patch(0.6);
  const std::vector<Eigen::Vector3d> two(all.begin(), all.begin() + 2);
  HeldObjectDepthOptions options;
  options.min_anchors = 3;
  EXPECT_FALSE(measure_held_object_depth(depth_image(0.6, 0.0, 4), camera(), two, options));
  // Behind the camera or projecting outside the image: skipped, not a crash.
  const std::vector<Eigen::Vector3d> outside = {{0, 0, -1.0}, {5.0, 0, 0.5}, {0, 5.0, 0.5}};
  EXPECT_FALSE(measure_held_object_depth(depth_image(0.6, 0.0, 5), camera(), outside, {}));
}

}  // namespace
}  // namespace gv2r::hw
