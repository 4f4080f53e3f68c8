#include "sim/sensor/depth_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gv2r::sim {
namespace {

TEST(DepthNoise, RmsFollowsTheRealSenseModel) {
  const DepthNoiseOptions options;
  // realsense.md: ~4.2 mm at 1 m and ~16.7 mm at 2 m (f 383 px, subpixel 0.08, B 50 mm).
  EXPECT_NEAR(depth_noise_rms_m(1.0, options), 0.0042, 0.0001);
  EXPECT_NEAR(depth_noise_rms_m(2.0, options), 0.0167, 0.0002);
}

TEST(DepthNoise, FlatDepthGetsTheModelledNoiseAndMillimetreSteps) {
  DepthNoiseOptions options;
  options.holes = false;
  const cv::Mat depth(200, 200, CV_32F, cv::Scalar(0.8f));
  core::Random random(1);
  const cv::Mat noisy = apply_depth_noise(depth, options, random);
  cv::Scalar mean, stddev;
  cv::meanStdDev(noisy, mean, stddev);
  EXPECT_NEAR(mean[0], 0.8, 2e-4);
  const double expected = std::hypot(depth_noise_rms_m(0.8, options), 0.001 / std::sqrt(12.0));
  EXPECT_NEAR(stddev[0], expected, 0.05 * expected);
  for (int r = 0; r < noisy.rows; ++r)
    for (int c = 0; c < noisy.cols; ++c) {
      const double mm = noisy.at<float>(r, c) * 1000.0;
      ASSERT_NEAR(mm, std::round(mm), 1e-3);
    }
}

TEST(DepthNoise, HolesAppearOnlyAtSilhouettesAndOutOfRange) {
  DepthNoiseOptions options;
  options.noise = false;
  options.hole_probability = 1.0;
  cv::Mat depth(50, 50, CV_32F, cv::Scalar(0.9f));
  depth(cv::Rect(20, 20, 10, 10)).setTo(0.7f);  // an object in front of a wall
  depth.at<float>(0, 0) = 0.05f;                // nearer than the minimum range
  core::Random random(2);
  const cv::Mat out = apply_depth_noise(depth, options, random);
  EXPECT_EQ(out.at<float>(0, 0), 0.0f);
  EXPECT_EQ(out.at<float>(25, 25), 0.7f);  // inside the object
  EXPECT_EQ(out.at<float>(40, 40), 0.9f);  // inside the wall
  EXPECT_EQ(out.at<float>(20, 25), 0.0f);  // the object's edge
  EXPECT_EQ(out.at<float>(19, 25), 0.0f);  // the wall next to it
  EXPECT_EQ(out.at<float>(17, 25), 0.9f);  // two pixels away: untouched
}

TEST(DepthNoise, EveryEffectSwitchesOffAndTheSeedReproduces) {
  DepthNoiseOptions off;
  off.noise = false;
  off.holes = false;
  off.quantisation_m = 0.0;
  cv::Mat depth(40, 40, CV_32F, cv::Scalar(0.8123f));
  depth(cv::Rect(10, 10, 5, 5)).setTo(0.5f);
  core::Random r1(3), r2(3), r3(4);
  EXPECT_EQ(cv::norm(apply_depth_noise(depth, off, r1), depth, cv::NORM_INF), 0.0);
  const DepthNoiseOptions on;
  core::Random a(5), b(5), c(6);
  const cv::Mat first = apply_depth_noise(depth, on, a);
  EXPECT_EQ(cv::norm(first, apply_depth_noise(depth, on, b), cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(first, apply_depth_noise(depth, on, c), cv::NORM_INF), 0.0);
  (void)r2;
  (void)r3;
}

}  // namespace
}  // namespace gv2r::sim
