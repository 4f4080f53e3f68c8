// The execution video: one mp4 frame per camera read, and on a frame of the follow phase the
// measurement made in it (anchors predicted and found, e_d and correction).

#include "hardware/execution/execution_video.hpp"

#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include "tests/fixtures/video_files.hpp"

namespace gv2r::hw {
namespace {

RgbdFrame grey_frame() {
  return {0.0, cv::Mat(240, 320, CV_8UC3, cv::Scalar(128, 128, 128)),
          cv::Mat::zeros(240, 320, CV_32F)};
}

ExecutionSample sample_with_anchors() {
  ExecutionSample s;
  s.t_s = 1.2;
  s.measured = true;
  s.depth_error_m = 0.004;
  s.anchors_used = 1;
  s.predicted_uv = {{100.0, 120.0}, {200.0, 150.0}};
  s.found_uv = {Eigen::Vector2d(110.0, 124.0), std::nullopt};
  return s;
}

TEST(ExecutionVideo, DrawsEachMeasurementOnTheFrameItWasMadeIn) {
  cv::Mat drawn = grey_frame().rgb.clone();
  draw_execution_sample(drawn, sample_with_anchors());
  const cv::Mat untouched = grey_frame().rgb;
  // The found anchor's ring (green), the lost anchor's cross (red), the caption strip (black).
  const cv::Vec3b ring = drawn.at<cv::Vec3b>(124, 110 + std::max(3, 240 / 80));
  EXPECT_GT(ring[1], 150);
  EXPECT_LT(ring[2], 120);
  const cv::Vec3b lost = drawn.at<cv::Vec3b>(150, 200);
  EXPECT_GT(lost[2], 180);
  EXPECT_LT(lost[1], 100);
  EXPECT_EQ(drawn.at<cv::Vec3b>(2, 300), cv::Vec3b(0, 0, 0));
  // Far from every mark the image is unchanged.
  EXPECT_EQ(drawn.at<cv::Vec3b>(200, 40), untouched.at<cv::Vec3b>(200, 40));

  const auto dir = fixtures::fresh_output_dir("ExecutionVideo", "measurements");
  {
    ExecutionVideo video(dir / "execution.mp4", 10.0);
    video.on_frame(grey_frame());  // before the follow phase: no measurement
    video.on_frame(grey_frame());
    video.on_sample(sample_with_anchors());
    video.on_frame(grey_frame());
    video.flush();
    EXPECT_EQ(video.frames(), 3);
  }
  cv::VideoCapture capture((dir / "execution.mp4").string());
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_COUNT)), 3);
  cv::Mat frame;
  ASSERT_TRUE(capture.read(frame));
  EXPECT_LT(cv::norm(frame.at<cv::Vec3b>(2, 300), cv::Vec3b(128, 128, 128)), 20.0);
  ASSERT_TRUE(capture.read(frame));  // the measured one: its caption strip is dark
  EXPECT_LT(frame.at<cv::Vec3b>(2, 300)[0], 40);
}

}  // namespace
}  // namespace gv2r::hw
