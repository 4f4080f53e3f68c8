// The imperfections of generated video, each model against its own ground truth on synthetic
// frames: the wobble moves object points where its field says and by about its bound, flicker
// and exposure drift change brightness by their strengths, motion blur smears along the motion
// by the shutter fraction, ghosting blends by the interpolation phase, the jitter shifts the
// image by the recorded offset, compression loses what a JPEG at that quality loses.

#include "sim/videogen/imperfections.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "core/common/error.hpp"
#include "core/config/config.hpp"

namespace gv2r::sim {
namespace {

constexpr int kWidth = 640, kHeight = 480;

/// Only the given model on, quality factor exactly 1.
ImperfectionOptions only(void (*set)(ImperfectionOptions&)) {
  ImperfectionOptions o = ImperfectionOptions::none();
  o.quality_min = o.quality_max = 1.0;
  set(o);
  return o;
}

/// A 160 x 120 object at (240, 180), as the renderer's segmentation gives it.
ObjectRegion square_region(cv::Point offset = {0, 0}) {
  core::PartMask part;
  part.name = "body";
  part.mask = cv::Mat::zeros(kHeight, kWidth, CV_8U);
  cv::rectangle(part.mask, cv::Rect(cv::Point(240, 180) + offset, cv::Size(160, 120)),
                cv::Scalar(255), cv::FILLED);
  return object_region({part});
}

cv::Point2d blob_centroid(const cv::Mat& bgr, const cv::Rect& window) {
  cv::Mat grey;
  cv::cvtColor(bgr(window), grey, cv::COLOR_BGR2GRAY);
  const cv::Moments m = cv::moments(grey);
  return {window.x + m.m10 / m.m00, window.y + m.m01 / m.m00};
}

TEST(Imperfections, TheWobbleMovesObjectPointsWhereItsFieldSaysAndByAboutItsBound) {
  const double a = 4.0;
  const ObjectRegion region = square_region();
  const CandidateImperfections imp(only([](ImperfectionOptions& o) { o.wobble_px = 4.0; }), 7, 60,
                                   10.0);
  double largest = 0;
  for (int t = 1; t < 60; ++t)
    for (int v = 190; v < 300; v += 10)
      for (int u = 250; u < 400; u += 10) {
        const cv::Point2d d = imp.object_displacement(t, region, {double(u), double(v)}, kWidth);
        largest = std::max(largest, std::hypot(d.x, d.y));
      }
  EXPECT_LE(largest, a + 1e-9);
  EXPECT_GT(largest, 0.6 * a);
  // Small bright dots on the dark object end up displaced by the field (first order).
  for (const cv::Point2d dot :
       {cv::Point2d(280, 210), cv::Point2d(320, 240), cv::Point2d(370, 280)})
    for (const int t : {6, 20, 41}) {
      cv::Mat frame(kHeight, kWidth, CV_8UC3, cv::Scalar(20, 20, 20));
      cv::circle(frame, dot, 3, cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA);
      imp.apply_to_object(t, region, frame);
      const cv::Rect window(cv::Point(dot) - cv::Point(12, 12), cv::Size(25, 25));
      cv::Mat dark(frame.size(), frame.type(), cv::Scalar(20, 20, 20));
      cv::Mat lifted = frame - dark;
      const cv::Point2d moved = blob_centroid(lifted, window) - dot;
      const cv::Point2d expected = imp.object_displacement(t, region, dot, kWidth);
      EXPECT_NEAR(moved.x, expected.x, 0.3) << "t " << t << " dot " << dot;
      EXPECT_NEAR(moved.y, expected.y, 0.3) << "t " << t << " dot " << dot;
    }
}

TEST(Imperfections, TheWobbleAlsoMovesTheOutline) {
  const ObjectRegion region = square_region();
  const CandidateImperfections imp(only([](ImperfectionOptions& o) { o.wobble_px = 4.0; }), 3, 60,
                                   10.0);
  cv::Mat frame(kHeight, kWidth, CV_8UC3, cv::Scalar(0, 0, 0));
  frame.setTo(cv::Scalar(255, 255, 255), region.mask);
  cv::Mat original = frame.clone();
  imp.apply_to_object(12, region, frame);
  cv::Mat diff;
  cv::absdiff(frame, original, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  // Changed pixels lie on the outline (within the bound), none far from it.
  cv::Mat far;
  cv::Mat ring = cv::Mat::zeros(region.mask.size(), CV_8U);
  cv::dilate(region.mask, far, cv::Mat(), {-1, -1}, 6);
  cv::Mat inner;
  cv::erode(region.mask, inner, cv::Mat(), {-1, -1}, 6);
  ring = far - inner;
  EXPECT_GT(cv::countNonZero(diff > 64), 100);
  cv::Mat off_ring;
  cv::bitwise_and(diff > 64, ~ring, off_ring);
  EXPECT_EQ(cv::countNonZero(off_ring), 0);
}

TEST(Imperfections, FlickerAndExposureDriftChangeBrightnessByTheirStrengths) {
  const ObjectRegion region = square_region();
  const int frames = 300;
  CandidateImperfections flicker(only([](ImperfectionOptions& o) { o.flicker = 0.05; }), 5, frames,
                                 10.0);
  double sum_sq = 0;
  for (int t = 1; t < frames; ++t) {
    cv::Mat frame(kHeight, kWidth, CV_8UC3, cv::Scalar(100, 100, 100));
    flicker.apply_to_object(t, region, frame);
    const double ratio = cv::mean(frame, region.mask)[0] / 100.0;
    sum_sq += (ratio - 1) * (ratio - 1);
    EXPECT_NEAR(cv::mean(frame, ~region.mask)[0], 100.0, 1e-9) << "background untouched";
  }
  EXPECT_NEAR(std::sqrt(sum_sq / (frames - 1)), 0.05, 0.01);

  CandidateImperfections drift(only([](ImperfectionOptions& o) { o.exposure_drift = 0.1; }), 5, 60,
                               10.0);
  double largest = 0;
  for (int t = 0; t < 60; ++t) {
    cv::Mat frame(kHeight, kWidth, CV_8UC3, cv::Scalar(100, 100, 100));
    drift.apply_to_image(t, region, frame);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(cv::mean(frame)[c], 100.0 * drift.gain(t, c), 0.51) << "t " << t << " c " << c;
      EXPECT_LE(std::abs(drift.gain(t, c) - 1), 0.1 * t / 59.0 + 1e-12);
      largest = std::max(largest, std::abs(drift.gain(t, c) - 1));
    }
  }
  EXPECT_GT(largest, 0.03);
}

TEST(Imperfections, MotionBlurSmearsAlongTheMotionByTheShutterFraction) {
  CandidateImperfections imp(only([](ImperfectionOptions& o) { o.blur_shutter = 0.5; }), 1, 10,
                             10.0);
  cv::Mat first(kHeight, kWidth, CV_8UC3, cv::Scalar(0, 0, 0));
  const ObjectRegion before = square_region(), after = square_region({12, 0});
  first.setTo(cv::Scalar(255, 255, 255), before.mask);
  imp.apply_to_image(0, before, first);
  cv::Mat frame(kHeight, kWidth, CV_8UC3, cv::Scalar(0, 0, 0));
  frame.setTo(cv::Scalar(255, 255, 255), after.mask);
  imp.apply_to_image(1, after, frame);
  // Partly lit pixels across the left edge along a row (motion: +12 px in x) and down a column
  // across the top edge (no motion in y).
  auto partial = [](const cv::Mat& line) {
    int n = 0;
    for (int i = 0; i < static_cast<int>(line.total()); ++i) {
      const int value = line.at<cv::Vec3b>(i)[0];
      n += value > 12 && value < 243;
    }
    return n;
  };
  const int across = partial(frame.row(240).colRange(230, 280).clone().reshape(3, 1));
  const int down = partial(frame.col(320).rowRange(170, 200).clone().reshape(3, 1));
  EXPECT_NEAR(across, 6, 2);  // 0.5 * 12 px
  EXPECT_LE(down, 1);
}

TEST(Imperfections, GhostingBlendsByTheInterpolationPhase) {
  CandidateImperfections imp(only([](ImperfectionOptions& o) { o.native_fps = 5.0; }), 1, 10, 10.0);
  const ObjectRegion region = square_region();
  EXPECT_DOUBLE_EQ(imp.ghost_weight(1), 0.5);
  EXPECT_DOUBLE_EQ(imp.ghost_weight(2), 0.0);
  cv::Mat black(kHeight, kWidth, CV_8UC3, cv::Scalar(0, 0, 0));
  imp.apply_to_image(0, region, black);
  cv::Mat white(kHeight, kWidth, CV_8UC3, cv::Scalar(200, 200, 200));
  imp.apply_to_image(1, region, white);
  EXPECT_NEAR(cv::mean(white)[0], 100.0, 0.51);
  const CandidateImperfections native(only([](ImperfectionOptions& o) { o.native_fps = 30.0; }), 1,
                                      10, 10.0);
  for (int t = 0; t < 10; ++t) EXPECT_EQ(native.ghost_weight(t), 0.0);
}

TEST(Imperfections, CameraJitterShiftsTheImageByTheRecordedOffset) {
  const int frames = 200;
  CandidateImperfections imp(only([](ImperfectionOptions& o) { o.jitter_px = 0.6; }), 11, frames,
                             10.0);
  cv::Mat texture(kHeight, kWidth, CV_8UC1);
  cv::RNG(4).fill(texture, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(texture, texture, {0, 0}, 2.0);
  cv::Mat texture_bgr;
  cv::cvtColor(texture, texture_bgr, cv::COLOR_GRAY2BGR);
  const ObjectRegion region = square_region();
  double sum_sq = 0;
  for (int t = 0; t < frames; ++t) {
    cv::Mat frame = texture_bgr.clone();
    imp.apply_to_image(t, region, frame);
    const auto record = imp.frame_record(t, kWidth).at("jitter_px");
    const cv::Point2d recorded(record[0].get<double>(), record[1].get<double>());
    sum_sq += recorded.dot(recorded);
    if (t % 20 != 0) continue;
    // The shift measured by ECC image alignment (sub-pixel) is the recorded one.
    cv::Mat grey;
    cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    const cv::Rect inner(40, 40, kWidth - 80, kHeight - 80);
    cv::Mat warp = cv::Mat::eye(2, 3, CV_32F);
    cv::findTransformECC(texture(inner), grey(inner), warp, cv::MOTION_TRANSLATION);
    EXPECT_NEAR(warp.at<float>(0, 2), recorded.x, 0.05) << "t " << t;
    EXPECT_NEAR(warp.at<float>(1, 2), recorded.y, 0.05) << "t " << t;
  }
  // RMS per axis 0.6 px: the offset's RMS length is 0.6 * sqrt(2), within the walk's spread.
  EXPECT_NEAR(std::sqrt(sum_sq / frames), 0.6 * std::sqrt(2.0), 0.3);
}

TEST(Imperfections, CompressionLosesWhatAJpegAtThatQualityLoses) {
  cv::Mat texture(kHeight, kWidth, CV_8UC3);
  cv::RNG(9).fill(texture, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(texture, texture, {0, 0}, 1.5);
  const ObjectRegion region = square_region();
  CandidateImperfections low(only([](ImperfectionOptions& o) { o.jpeg_quality = 30; }), 1, 3, 10.0);
  CandidateImperfections high(only([](ImperfectionOptions& o) { o.jpeg_quality = 95; }), 1, 3,
                              10.0);
  cv::Mat a = texture.clone(), b = texture.clone(), first = texture.clone();
  low.apply_to_image(0, region, first);
  EXPECT_EQ(cv::norm(first, texture, cv::NORM_INF), 0.0) << "frame 0 is the real first frame";
  high.apply_to_image(0, region, first);
  low.apply_to_image(1, region, a);
  high.apply_to_image(1, region, b);
  const double psnr_low = cv::PSNR(a, texture), psnr_high = cv::PSNR(b, texture);
  EXPECT_GT(psnr_low, 20.0);
  EXPECT_LT(psnr_low, psnr_high - 3.0);
  EXPECT_LT(psnr_high, 60.0);
}

TEST(Imperfections, TheQualityFactorScalesEveryStrengthAndNoneLeavesFramesUnchanged) {
  ImperfectionOptions o;
  o.wobble_px = 2.5;
  o.quality_min = 0.5, o.quality_max = 1.5;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const CandidateImperfections imp(o, seed, 10, 10.0);
    EXPECT_GE(imp.quality(), 0.5);
    EXPECT_LE(imp.quality(), 1.5);
    EXPECT_DOUBLE_EQ(imp.to_json().at("wobble_px").get<double>(), o.wobble_px * imp.quality());
  }
  CandidateImperfections none(ImperfectionOptions::none(), 1, 5, 10.0);
  const ObjectRegion region = square_region();
  cv::Mat texture(kHeight, kWidth, CV_8UC3);
  cv::RNG(2).fill(texture, cv::RNG::UNIFORM, 0, 255);
  for (int t = 0; t < 5; ++t) {
    cv::Mat frame = texture.clone();
    none.apply_to_object(t, region, frame);
    none.apply_to_image(t, region, frame);
    EXPECT_EQ(cv::norm(frame, texture, cv::NORM_INF), 0.0) << "t " << t;
  }
}

TEST(Imperfections, TheGroundTruthRecordSaysWhetherACandidateCarriesAny) {
  EXPECT_FALSE(carries_imperfections(
      CandidateImperfections(ImperfectionOptions::none(), 1, 5, 10.0).to_json()));
  EXPECT_TRUE(carries_imperfections(
      CandidateImperfections(only([](ImperfectionOptions& o) { o.boil_px = 0.5; }), 1, 5, 10.0)
          .to_json()));
  EXPECT_TRUE(carries_imperfections(
      CandidateImperfections(only([](ImperfectionOptions& o) { o.jpeg_quality = 70; }), 1, 5, 10.0)
          .to_json()));
}

TEST(Imperfections, BadStrengthsAreInputErrorsNamingTheKey) {
  for (const auto& [key, value] : {std::pair{"wobble_px", "-1"},
                                   {"jpeg_quality", "101"},
                                   {"native_fps", "0"},
                                   {"quality_min", "2"}}) {
    core::Config config;
    config.set(std::string("videogen.imperfections.") + key + "=" + value);
    try {
      ImperfectionOptions::from_config(config);
      ADD_FAILURE() << key << " = " << value << " accepted";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace gv2r::sim
