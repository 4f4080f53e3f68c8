#include "core/tracking/frame_pyramid.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/fixtures/synthetic_video.hpp"

namespace gv2r::core {
namespace {

TEST(FramePyramid, BuildsGrayLevelsHalvingInSize) {
  FramePyramid pyramid;
  pyramid.build(testing::procedural_texture(cv::Size(320, 240), 1), 21, 3);
  EXPECT_EQ(pyramid.max_level(), 3);
  EXPECT_EQ(pyramid.size(), cv::Size(320, 240));
  EXPECT_EQ(pyramid.level(0).type(), CV_8UC1);
  EXPECT_EQ(pyramid.level(2).size(), cv::Size(80, 60));
}

TEST(FramePyramid, StopsBeforeALevelGetsSmallerThanTheWindow) {
  FramePyramid pyramid;
  pyramid.build(testing::procedural_texture(cv::Size(100, 80), 1), 21, 5);
  EXPECT_EQ(pyramid.max_level(), 1);  // 50x40 fits a 21 px window, 25x20 would not
  EXPECT_THROW(pyramid.build(cv::Mat(10, 10, CV_32F), 21, 3), std::invalid_argument);
}

}  // namespace
}  // namespace gv2r::core
