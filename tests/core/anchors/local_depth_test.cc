#include "core/anchors/local_depth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <random>

#include "core/io/scene_bundle.hpp"
#include "core/tracking/template_support.hpp"
#include "tests/common/shared_data.hpp"

namespace gv2r::core {
namespace {

constexpr double kSigma = 0.0025;  // a D435's depth noise at 0.8 m
constexpr int kWindow = 7;

// A slanted plane seen in depth: 0.77 m at the centre, 0.4 mm more per column, 0.2 mm less per
// row (about 25 degrees of slant at 600 px focal length).
double true_depth(int u, int v) { return 0.77 + 0.0004 * (u - 100) - 0.0002 * (v - 100); }

cv::Mat noisy_plane(double sigma, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  cv::Mat depth(200, 200, CV_32F);
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u)
      depth.at<float>(v, u) = static_cast<float>(true_depth(u, v) + noise(rng));
  return depth;
}

TEST(LocalDepth, APlaneFitAveragesTheNoiseDownByTheRootOfTheWindowsPixelCount) {
  const cv::Mat depth = noisy_plane(kSigma, 7);
  double plane2 = 0, pixel2 = 0;
  int n = 0;
  for (int v = 20; v < 180; v += 8)
    for (int u = 20; u < 180; u += 8, ++n) {
      const auto d = local_depth(depth, cv::Mat(), u, v, kWindow);
      ASSERT_TRUE(d.has_value());
      plane2 += std::pow(*d - true_depth(u, v), 2);
      pixel2 += std::pow(depth.at<float>(v, u) - true_depth(u, v), 2);
    }
  // A least-squares plane over N symmetric pixels has its centre value's standard deviation at
  // sigma / sqrt(N); the 3-sigma gate removes only a few good depths. 400 samples pin the RMS
  // to a few percent, so 1.3 x that bound fails for any estimator not averaging ~49 pixels.
  const double bound = kSigma / std::sqrt(kWindow * kWindow);
  EXPECT_LT(std::sqrt(plane2 / n), 1.3 * bound);
  EXPECT_GT(std::sqrt(pixel2 / n), 0.8 * kSigma);  // one pixel keeps the full noise
}

TEST(LocalDepth, AHoleAtThePixelAndFlyingPixelsAroundItStillGiveThePlane) {
  cv::Mat depth = noisy_plane(kSigma, 8);
  const int u = 100, v = 100;
  depth.at<float>(v, u) = 0.0f;                   // hole at the anchor's pixel
  depth.at<float>(v - 1, u + 2) = 0.0f;           // and one more
  depth.at<float>(v + 2, u + 1) = 1.5f;           // flying pixels: far behind ...
  depth.at<float>(v - 3, u - 3) = 0.30f;          // ... and far in front
  depth.at<float>(v + 1, u - 2) = 0.77f + 0.05f;  // 5 cm off
  const auto d = local_depth(depth, cv::Mat(), u, v, kWindow);
  ASSERT_TRUE(d.has_value());
  // 44 good depths remain: 4 standard deviations of their plane's centre value.
  EXPECT_NEAR(*d, true_depth(u, v), 4.0 * kSigma / std::sqrt(44.0));
}

TEST(LocalDepth, DepthsOffTheMaskDoNotCount) {
  cv::Mat depth = noisy_plane(0.0, 1);
  cv::Mat mask(depth.size(), CV_8U, cv::Scalar(255));
  // The left half of the window is background 30 cm behind the object.
  for (int v = 90; v < 110; ++v)
    for (int u = 90; u < 99; ++u) {
      depth.at<float>(v, u) = 1.07f;
      mask.at<uchar>(v, u) = 0;
    }
  const auto on_mask = local_depth(depth, mask, 100, 100, kWindow);
  ASSERT_TRUE(on_mask.has_value());
  EXPECT_NEAR(*on_mask, true_depth(100, 100), 1e-5);
}

TEST(LocalDepth, TooFewValidDepthsGiveNoEstimateAndWindowOneIsThePixel) {
  cv::Mat depth = noisy_plane(kSigma, 9);
  cv::Mat sparse = cv::Mat::zeros(depth.size(), CV_32F);
  // 12 of the 49 window pixels valid: under a quarter (12.25).
  for (int k = 0; k < 12; ++k) sparse.at<float>(97 + k / 7, 97 + k % 7) = depth.at<float>(97, 97);
  EXPECT_FALSE(local_depth(sparse, cv::Mat(), 100, 100, kWindow).has_value());
  sparse.at<float>(99, 98) = depth.at<float>(99, 98);  // 13: a quarter
  EXPECT_TRUE(local_depth(sparse, cv::Mat(), 100, 100, kWindow).has_value());
  const auto one = local_depth(depth, cv::Mat(), 50, 60, 1);
  ASSERT_TRUE(one.has_value());
  EXPECT_EQ(*one, static_cast<double>(depth.at<float>(60, 50)));
  depth.at<float>(60, 50) = 0.0f;
  EXPECT_FALSE(local_depth(depth, cv::Mat(), 50, 60, 1).has_value());
}

// The real can's interior (its mask eroded as the tracker erodes its templates' support), every
// 9th pixel: a 3x3 hole punched at the pixel.
TEST(LocalDepth, AWindowOverOneSlantedSurfaceHasNoDepthSpreadOneOverTwoDepthsHasTheirs) {
  // A slanted plane: the spread is its noise (0.5 mm), however far it slants. Half the window
  // 4 cm behind the other half, the anchor on the front: about the RMS of the residuals about
  // the best plane through both halves plus the front's offset from it (about 2 cm).
  const int window = 21;
  const cv::Mat plane = noisy_plane(0.0005, 3);
  EXPECT_LT(window_depth_spread(plane, cv::Mat(), 100, 100, window, true_depth(100, 100)), 0.001);
  cv::Mat step = plane.clone();
  for (int v = 0; v < step.rows; ++v)
    for (int u = 101; u < step.cols; ++u) step.at<float>(v, u) += 0.04f;
  const double spread =
      window_depth_spread(step, cv::Mat(), 100, 100, window, true_depth(100, 100));
  EXPECT_GT(spread, 0.015);
  EXPECT_LT(spread, 0.03);
  // Off the mask the back half does not count.
  cv::Mat front(step.size(), CV_8U, cv::Scalar(0));
  front.colRange(0, 101).setTo(255);
  EXPECT_LT(window_depth_spread(step, front, 100, 100, window, true_depth(100, 100)), 0.001);
}

TEST(LocalDepth, OnTheRealCanAHoleAtAPixelChangesItsEstimateByLittle) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const SceneBundle scene = read_scene_bundle(shared_data::shared_real_scene());
  const cv::Mat mask = lk_template_support(scene.parts[0].mask);
  int checked = 0;
  double change2 = 0;
  for (int v = 0; v < mask.rows; v += 9)
    for (int u = 0; u < mask.cols; u += 9) {
      if (!mask.at<uchar>(v, u)) continue;
      const auto full = local_depth(scene.depth_m, mask, u, v, kWindow);
      if (!full) continue;
      cv::Mat punched = scene.depth_m.clone();
      punched(cv::Rect(u - 1, v - 1, 3, 3) & cv::Rect(0, 0, mask.cols, mask.rows)).setTo(0.0f);
      const auto without = local_depth(punched, mask, u, v, kWindow);
      ASSERT_TRUE(without.has_value()) << u << "," << v;
      change2 += std::pow(*without - *full, 2);
      ++checked;
    }
  ASSERT_GT(checked, 100);
  // Removing 9 of ~49 depths moves the estimate by well under the sensor's noise (0.3 mm RMS
  // over ~850 pixels of the can's interior). On the uneroded mask the same check fails by far:
  // its outline holds background depths (1.2 m behind the can) that win some windows.
  EXPECT_LT(std::sqrt(change2 / checked), 0.001);
}

}  // namespace
}  // namespace gv2r::core
