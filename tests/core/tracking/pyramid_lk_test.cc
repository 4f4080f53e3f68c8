#include "core/tracking/pyramid_lk.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/fixtures/synthetic_video.hpp"

namespace gv2r::core {
namespace {

std::vector<cv::Point2f> grid_points() {
  std::vector<cv::Point2f> points;
  for (int y = 40; y < 220; y += 30)
    for (int x = 40; x < 300; x += 30) points.emplace_back(x + 0.3f, y + 0.6f);
  return points;
}

TEST(ForwardBackwardLk, AConsistentMotionBacktracksToItsStart) {
  const cv::Mat texture = testing::procedural_texture(cv::Size(320, 240), 8);
  cv::Mat moved;
  cv::warpAffine(texture, moved, cv::Matx23d(1, 0, 7.25, 0, 1, -3.5), texture.size(),
                 cv::INTER_LINEAR, cv::BORDER_REFLECT);
  FramePyramid a, b;
  a.build(texture, 21, 3);
  b.build(moved, 21, 3);
  const auto points = grid_points();
  std::vector<cv::Point2f> tracked;
  std::vector<float> fb_error;
  forward_backward_lk(a, b, points, tracked, fb_error, {});
  ASSERT_EQ(tracked.size(), points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    EXPECT_LT(cv::norm(tracked[i] - (points[i] + cv::Point2f(7.25f, -3.5f))), 0.1);
    EXPECT_LT(fb_error[i], 0.1);
  }
}

TEST(ForwardBackwardLk, UnrelatedContentGivesLargeErrors) {
  FramePyramid a, b;
  a.build(testing::procedural_texture(cv::Size(320, 240), 8), 21, 3);
  b.build(testing::procedural_texture(cv::Size(320, 240), 9), 21, 3);
  const auto points = grid_points();
  std::vector<cv::Point2f> tracked;
  std::vector<float> fb_error;
  forward_backward_lk(a, b, points, tracked, fb_error, {});
  int large = 0;
  for (const float e : fb_error) large += !(e < 2.0f);  // includes lost (infinite)
  EXPECT_GT(large, static_cast<int>(points.size()) * 3 / 4);
}

TEST(ForwardBackwardLk, PointsLeavingTheImageAreLost) {
  // The content slides 30 px to the right and out; x = 300 would be at 330.
  const cv::Mat texture = testing::procedural_texture(cv::Size(320, 240), 8);
  cv::Mat moved;
  cv::warpAffine(texture, moved, cv::Matx23d(1, 0, 30, 0, 1, 0), texture.size(), cv::INTER_LINEAR,
                 cv::BORDER_CONSTANT);
  FramePyramid a, b;
  a.build(texture, 21, 3);
  b.build(moved, 21, 3);
  std::vector<cv::Point2f> tracked;
  std::vector<unsigned char> found;
  track_points_lk(a, b, {cv::Point2f(300, 120)}, tracked, found, {});
  EXPECT_FALSE(found[0]) << tracked[0];
}

TEST(PyramidLk, FindsLargeShiftsThroughThePyramidAndIgnoresABrightnessOffset) {
  const cv::Mat texture = testing::procedural_texture(cv::Size(320, 240), 8);
  cv::Mat moved;
  cv::warpAffine(texture, moved, cv::Matx23d(1, 0, -23.6, 0, 1, 17.2), texture.size(),
                 cv::INTER_LINEAR, cv::BORDER_REFLECT);
  moved += cv::Scalar::all(25);
  FramePyramid a, b;
  a.build(texture, 21, 3);
  b.build(moved, 21, 3);
  const std::vector<cv::Point2f> points = {{120.5f, 100.2f}, {200.0f, 90.0f}, {150.0f, 150.0f}};
  std::vector<cv::Point2f> tracked;
  std::vector<unsigned char> found;
  track_points_lk(a, b, points, tracked, found, {});
  for (size_t i = 0; i < points.size(); ++i) {
    ASSERT_TRUE(found[i]);
    EXPECT_LT(cv::norm(tracked[i] - (points[i] + cv::Point2f(-23.6f, 17.2f))), 0.1);
  }
  // Without the coarse levels the same shift is out of reach.
  PyramidLkOptions single_level;
  single_level.max_level = 0;
  track_points_lk(a, b, points, tracked, found, single_level);
  int close = 0;
  for (size_t i = 0; i < points.size(); ++i)
    close += found[i] && cv::norm(tracked[i] - (points[i] + cv::Point2f(-23.6f, 17.2f))) < 0.5;
  EXPECT_EQ(close, 0);
}

TEST(PyramidLk, AFlatWindowIsNotFound) {
  cv::Mat flat(240, 320, CV_8UC3, cv::Scalar(100, 100, 100));
  FramePyramid a, b;
  a.build(flat, 21, 3);
  b.build(flat, 21, 3);
  std::vector<cv::Point2f> tracked;
  std::vector<unsigned char> found;
  track_points_lk(a, b, {cv::Point2f(160, 120)}, tracked, found, {});
  EXPECT_FALSE(found[0]);
}

}  // namespace
}  // namespace gv2r::core
