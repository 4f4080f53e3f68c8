#include "core/tracking/dense_flow.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/common/error.hpp"
#include "core/common/statistics.hpp"
#include "tests/fixtures/synthetic_video.hpp"

namespace gv2r::core {
namespace {

TEST(DenseFlow, RecoversAGlobalShift) {
  const cv::Mat texture = testing::procedural_texture(cv::Size(320, 240), 12);
  cv::Mat moved;
  cv::warpAffine(texture, moved, cv::Matx23d(1, 0, 3.0, 0, 1, -2.0), texture.size(),
                 cv::INTER_LINEAR, cv::BORDER_REFLECT);
  const cv::Mat flow = dense_flow(texture, moved);
  ASSERT_EQ(flow.type(), CV_32FC2);
  ASSERT_EQ(flow.size(), texture.size());
  // Away from the borders the flow is the shift to a fraction of a pixel.
  std::vector<double> error;
  for (int y = 30; y < 210; y += 10)
    for (int x = 30; x < 290; x += 10)
      error.push_back((sample_flow(flow, {x + 0.5, y + 0.5}) - Eigen::Vector2d(3, -2)).norm());
  EXPECT_LT(median(error, EvenMedian::upper), 0.2);
}

TEST(DenseFlow, SamplesBilinearlyAndClampsAtTheBorder) {
  cv::Mat flow(2, 2, CV_32FC2);
  flow.at<cv::Vec2f>(0, 0) = {0, 0};
  flow.at<cv::Vec2f>(0, 1) = {2, 4};
  flow.at<cv::Vec2f>(1, 0) = {4, 0};
  flow.at<cv::Vec2f>(1, 1) = {6, 4};
  EXPECT_TRUE(sample_flow(flow, {0.5, 0.5}).isApprox(Eigen::Vector2d(3, 2)));
  EXPECT_TRUE(sample_flow(flow, {5, -3}).isApprox(Eigen::Vector2d(2, 4)));
}

TEST(DenseFlow, UnknownPresetIsAnInputError) {
  EXPECT_THROW(DenseFlow("slow"), InputError);
  EXPECT_NO_THROW(DenseFlow("ultrafast"));
}

}  // namespace
}  // namespace gv2r::core
