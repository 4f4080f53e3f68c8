#include "experiments/baselines/depth_alignment.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "core/common/error.hpp"

namespace gv2r::exp {
namespace {

// A tilted plane of real depth (0.55 .. 0.70 m across the image) and its estimate e = a d + b.
struct Planes {
  cv::Mat real_m, estimated;
};

Planes tilted_plane(double a, double b, double noise, uint64_t seed) {
  Planes p{cv::Mat(60, 80, CV_32F), cv::Mat(60, 80, CV_32F)};
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  for (int v = 0; v < 60; ++v)
    for (int u = 0; u < 80; ++u) {
      const double d = 0.55 + 0.0015 * u + 0.0005 * v;
      p.real_m.at<float>(v, u) = static_cast<float>(d);
      p.estimated.at<float>(v, u) = static_cast<float>(a * d + b + n(rng));
    }
  return p;
}

TEST(DepthAlignment, AffineFitRecoversAlphaAndBeta) {
  const Planes p = tilted_plane(2.5, 0.3, 0.0, 1);
  const cv::Mat mask(60, 80, CV_8U, cv::Scalar(255));
  const auto map = fit_affine_depth(p.estimated, p.real_m, mask, {40, 30}, 21, 20);
  ASSERT_TRUE(map.has_value());
  EXPECT_NEAR(map->alpha, 1.0 / 2.5, 1e-4);
  EXPECT_NEAR(map->beta, -0.3 / 2.5, 1e-4);
  EXPECT_EQ(map->pixels, 21 * 21);
  const cv::Mat metric = map->apply(p.estimated);
  EXPECT_NEAR(metric.at<float>(5, 70), p.real_m.at<float>(5, 70), 1e-4);  // outside the window
}

TEST(DepthAlignment, WindowKeepsOnlyMaskPixelsValidInBoth) {
  Planes p = tilted_plane(1.0, 0.0, 0.0, 2);
  cv::Mat mask(60, 80, CV_8U, cv::Scalar(0));
  mask(cv::Rect(30, 20, 20, 20)).setTo(255);
  p.estimated.at<float>(30, 40) = 0.0f;  // invalid estimate
  p.real_m.at<float>(31, 40) = 0.0f;     // invalid real depth
  // The 5 x 5 window holds 25 mask pixels, 2 of them invalid: 23 pairs.
  EXPECT_FALSE(fit_affine_depth(p.estimated, p.real_m, mask, {40, 30}, 5, 24).has_value());
  const auto map23 = fit_affine_depth(p.estimated, p.real_m, mask, {40, 30}, 5, 23);
  ASSERT_TRUE(map23.has_value());
  EXPECT_EQ(map23->pixels, 23);
  // A window at the mask corner sees only the mask's quarter of it.
  const auto corner = fit_affine_depth(p.estimated, p.real_m, mask, {30, 20}, 5, 2);
  ASSERT_TRUE(corner.has_value());
  EXPECT_EQ(corner->pixels, 9);
}

TEST(DepthAlignment, NoisyAffineFitIsCloseOnTheWholeMask) {
  const Planes p = tilted_plane(1.7, 0.15, 0.002, 3);
  const cv::Mat mask(60, 80, CV_8U, cv::Scalar(255));
  const auto map = fit_affine_depth(p.estimated, p.real_m, mask, {40, 30}, 0, 20);
  ASSERT_TRUE(map.has_value());
  EXPECT_NEAR(1.0 / map->alpha, 1.7, 0.02);
  EXPECT_NEAR(-map->beta / map->alpha, 0.15, 0.015);
}

TEST(DepthAlignment, ConstantOrInvertedEstimatesGiveNoMap) {
  const cv::Mat mask(60, 80, CV_8U, cv::Scalar(255));
  const Planes flat{tilted_plane(1.0, 0.0, 0.0, 4).real_m,
                    cv::Mat(60, 80, CV_32F, cv::Scalar(3.0))};
  EXPECT_FALSE(fit_affine_depth(flat.estimated, flat.real_m, mask, {40, 30}, 21, 20).has_value());
  const Planes inverted = tilted_plane(-1.0, 2.0, 0.0, 5);
  EXPECT_FALSE(
      fit_affine_depth(inverted.estimated, inverted.real_m, mask, {40, 30}, 21, 20).has_value());
}

TEST(DepthAlignment, MedianScaleIsExactWithoutOffsetAndBiasedWithOne) {
  const cv::Mat mask(60, 80, CV_8U, cv::Scalar(255));
  const Planes scaled = tilted_plane(2.0, 0.0, 0.0, 6);
  const auto exact = fit_median_scale(scaled.estimated, scaled.real_m, mask);
  ASSERT_TRUE(exact.has_value());
  EXPECT_NEAR(exact->alpha, 0.5, 1e-5);
  EXPECT_EQ(exact->beta, 0.0);
  // With an offset the median depth stays right but the relief is compressed by a m / (a m + b).
  const Planes offset = tilted_plane(2.0, 0.5, 0.0, 7);
  const auto biased = fit_median_scale(offset.estimated, offset.real_m, mask);
  ASSERT_TRUE(biased.has_value());
  const cv::Mat metric = biased->apply(offset.estimated);
  const double near_relief = metric.at<float>(59, 79) - metric.at<float>(0, 0);
  const double true_relief = offset.real_m.at<float>(59, 79) - offset.real_m.at<float>(0, 0);
  const double median_m = 0.55 + 0.0015 * 40 + 0.0005 * 30;
  EXPECT_NEAR(near_relief / true_relief, 2.0 * median_m / (2.0 * median_m + 0.5), 0.01);
  EXPECT_FALSE(fit_median_scale(cv::Mat(60, 80, CV_32F, cv::Scalar(0)), offset.real_m, mask));
}

TEST(DepthAlignment, MaskMedianPixelStaysInsideAConcaveMask) {
  cv::Mat ring(60, 80, CV_8U, cv::Scalar(0));
  cv::circle(ring, {40, 30}, 20, cv::Scalar(255), 3);
  const Eigen::Vector2i centre = mask_median_pixel(ring);
  EXPECT_TRUE(ring.at<uchar>(centre.y(), centre.x()));
  cv::Mat square(60, 80, CV_8U, cv::Scalar(0));
  square(cv::Rect(10, 20, 11, 11)).setTo(255);
  EXPECT_EQ(mask_median_pixel(square), Eigen::Vector2i(15, 25));
  EXPECT_THROW(mask_median_pixel(cv::Mat(60, 80, CV_8U, cv::Scalar(0))), core::InputError);
}

}  // namespace
}  // namespace gv2r::exp
