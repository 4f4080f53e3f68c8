#include "core/tracking/anchor_template.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "tests/fixtures/synthetic_video.hpp"

namespace gv2r::core {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Pair {
  FramePyramid first, moved;
  cv::Matx23d M;
};

// A texture and the same texture turned by 20 degrees and shifted (no noise).
Pair rotated_pair() {
  Pair pair;
  const cv::Mat texture = testing::procedural_texture(cv::Size(320, 240), 5);
  pair.M = testing::turn_about(20 * kDeg, {160, 120}, {6.3, -4.2});
  cv::Mat moved;
  cv::warpAffine(texture, moved, pair.M, texture.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  pair.first.build(texture, 21, 3);
  pair.moved.build(moved, 21, 3);
  return pair;
}

TEST(AnchorTemplate, AlignsARotatedShiftedPatchToATenthOfAPixel) {
  const Pair pair = rotated_pair();
  AnchorTemplate::Workspace workspace;
  for (const Eigen::Vector2d& uv : {Eigen::Vector2d(150.3, 110.7), Eigen::Vector2d(190, 140)}) {
    const AnchorTemplate anchor(pair.first, uv, 21);
    ASSERT_TRUE(anchor.textured());
    const Eigen::Vector2d truth = testing::apply(pair.M, uv);
    // Start 2 px off with no rotation: the affine warp must find both.
    AffineWarp warp;
    warp.b = truth + Eigen::Vector2d(2.0, -1.5);
    const TemplateAlignResult result = anchor.align(pair.moved, warp, 0, {}, workspace);
    ASSERT_TRUE(result.converged);
    // Both images are bilinearly resampled, which bounds the attainable accuracy.
    EXPECT_LT((warp.b - truth).norm(), 0.1);
    EXPECT_NEAR(std::atan2(warp.A(1, 0), warp.A(0, 0)), 20 * kDeg, 0.5 * kDeg);
    EXPECT_GT(result.ncc, 0.99);
  }
}

TEST(AnchorTemplate, CoarseToFineWidensTheBasin) {
  const Pair pair = rotated_pair();
  AnchorTemplate::Workspace workspace;
  const Eigen::Vector2d uv(160, 120);
  const AnchorTemplate anchor(pair.first, uv, 21);
  const Eigen::Vector2d truth = testing::apply(pair.M, uv);
  AffineWarp start;
  start.A = Eigen::Rotation2Dd(20 * kDeg).toRotationMatrix();
  start.b = truth + Eigen::Vector2d(9, 7);
  AffineWarp coarse = start;
  ASSERT_TRUE(anchor.align(pair.moved, coarse, 2, {}, workspace).converged);
  EXPECT_LT((coarse.b - truth).norm(), 0.1);
}

TEST(AnchorTemplate, CompensatesGainAndOffset) {
  const cv::Mat texture = testing::procedural_texture(cv::Size(200, 200), 9);
  cv::Mat darker;
  texture.convertTo(darker, CV_8UC3, 0.6, 40);
  FramePyramid first, second;
  first.build(texture, 21, 2);
  second.build(darker, 21, 2);
  const AnchorTemplate anchor(first, {100, 100}, 21);
  AnchorTemplate::Workspace workspace;
  AffineWarp warp;
  warp.b = {101.5, 99.0};
  const TemplateAlignResult result = anchor.align(second, warp, 0, {}, workspace);
  ASSERT_TRUE(result.converged);
  EXPECT_LT((warp.b - Eigen::Vector2d(100, 100)).norm(), 0.05);
  EXPECT_GT(result.ncc, 0.98);
}

TEST(AnchorTemplate, FlatOrBorderPatchesAreNotTrackable) {
  cv::Mat image = testing::procedural_texture(cv::Size(200, 200), 2);
  cv::rectangle(image, cv::Rect(60, 60, 60, 60), cv::Scalar(128, 128, 128), cv::FILLED);
  FramePyramid pyramid;
  pyramid.build(image, 21, 2);
  EXPECT_FALSE(AnchorTemplate(pyramid, {90, 90}, 21).textured());
  EXPECT_FALSE(AnchorTemplate(pyramid, {5, 150}, 21).textured());  // window leaves the image
  EXPECT_TRUE(AnchorTemplate(pyramid, {160, 160}, 21).textured());
  AnchorTemplate::Workspace workspace;
  AffineWarp warp;
  warp.b = {90, 90};
  EXPECT_FALSE(
      AnchorTemplate(pyramid, {90, 90}, 21).align(pyramid, warp, 0, {}, workspace).converged);
}

TEST(AnchorTemplate, CorrelationIsHighAtTheMatchAndLowElsewhere) {
  const Pair pair = rotated_pair();
  AnchorTemplate::Workspace workspace;
  const Eigen::Vector2d uv(170, 100);
  const AnchorTemplate anchor(pair.first, uv, 21);
  AffineWarp at_truth;
  at_truth.A = Eigen::Rotation2Dd(20 * kDeg).toRotationMatrix();
  at_truth.b = testing::apply(pair.M, uv);
  EXPECT_GT(anchor.correlation(pair.moved, at_truth, workspace), 0.99);
  AffineWarp elsewhere = at_truth;
  elsewhere.b += Eigen::Vector2d(40, 25);
  EXPECT_LT(anchor.correlation(pair.moved, elsewhere, workspace), 0.5);
}

TEST(AnchorTemplate, AWindowPartlyOutsideTheFrameStillAlignsOnItsVisiblePart) {
  const cv::Mat texture = testing::procedural_texture(cv::Size(200, 200), 4);
  cv::Mat shifted;
  cv::warpAffine(texture, shifted, cv::Matx23d(1, 0, 93.4, 0, 1, 0), texture.size(),
                 cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  FramePyramid first, second;
  first.build(texture, 21, 1);
  second.build(shifted, 21, 1);
  const AnchorTemplate anchor(first, {100, 100}, 21);  // lands 6.6 px from the right edge
  AnchorTemplate::Workspace workspace;
  AffineWarp warp;
  warp.b = {193.0, 100.5};
  const TemplateAlignResult result = anchor.align(second, warp, 0, {}, workspace);
  ASSERT_TRUE(result.converged);
  EXPECT_LT((warp.b - Eigen::Vector2d(193.4, 100)).norm(), 0.05);
}

// A textured square object over another, static texture; the object turns by 8 degrees and
// shifts by (5.3, -3.8) px. Returns the first frame, the moved frame, the object's mask in the
// first frame and the object's motion.
struct ObjectPair {
  FramePyramid first, moved;
  cv::Mat mask;
  cv::Matx23d M;
};

ObjectPair object_over_background() {
  const cv::Size size(240, 200);
  const cv::Mat background = testing::procedural_texture(size, 9);
  const cv::Mat object = testing::procedural_texture(size, 5);
  ObjectPair pair;
  pair.mask = cv::Mat::zeros(size, CV_8U);
  cv::rectangle(pair.mask, cv::Rect(70, 50, 100, 100), cv::Scalar(255), cv::FILLED);
  pair.M = testing::turn_about(8 * kDeg, {120, 100}, {5.3, -3.8});
  cv::Mat first = background.clone(), moved = background.clone(), moved_object, moved_mask;
  object.copyTo(first, pair.mask);
  cv::warpAffine(object, moved_object, pair.M, size, cv::INTER_LINEAR);
  cv::warpAffine(pair.mask, moved_mask, pair.M, size, cv::INTER_NEAREST);
  moved_object.copyTo(moved, moved_mask);
  pair.first.build(first, 21, 2);
  pair.moved.build(moved, 21, 2);
  return pair;
}

TEST(AnchorTemplate, ASupportMaskKeepsTheStaticBackgroundOutOfTheMatch) {
  const ObjectPair pair = object_over_background();
  AnchorTemplate::Workspace workspace;
  // 4 px inside the object's left edge: 6 of the window's 21 columns show the background.
  const Eigen::Vector2d uv(74, 100);
  const Eigen::Vector2d truth = testing::apply(pair.M, uv);
  // The mask is eroded by 2 px, as the tracker does: pixels at the outline mix both textures.
  cv::Mat support;
  cv::erode(pair.mask, support, cv::Mat(), {-1, -1}, 2);
  const AnchorTemplate masked(pair.first, uv, 21, 0.1, support);
  const AnchorTemplate whole(pair.first, uv, 21, 0.1);
  ASSERT_TRUE(masked.textured());
  AffineWarp masked_warp, whole_warp;
  masked_warp.b = whole_warp.b = truth + Eigen::Vector2d(1.0, -1.0);
  const TemplateAlignResult masked_result = masked.align(pair.moved, masked_warp, 1, {}, workspace);
  ASSERT_TRUE(masked_result.converged);
  EXPECT_LT((masked_warp.b - truth).norm(), 0.1);
  EXPECT_GT(masked_result.ncc, 0.99);
  // The whole window also matches the background, which did not move with the object.
  const TemplateAlignResult whole_result = whole.align(pair.moved, whole_warp, 1, {}, workspace);
  if (whole_result.converged) {
    EXPECT_GT((whole_warp.b - truth).norm(), 3 * (masked_warp.b - truth).norm());
    EXPECT_LT(whole_result.ncc, masked_result.ncc);
  }
  // The correlation at the truth counts the object's pixels only.
  AffineWarp at_truth;
  at_truth.b = truth;
  at_truth.A = Eigen::Rotation2Dd(8 * kDeg).toRotationMatrix();
  EXPECT_GT(masked.correlation(pair.moved, at_truth, workspace), 0.99);
}

TEST(AnchorTemplate, ASupportMaskCoveringTooLittleOfTheWindowIsNotTrackable) {
  const ObjectPair pair = object_over_background();
  // 4 px outside the object: 7 of the window's 21 columns (a third) on it...
  EXPECT_TRUE(AnchorTemplate(pair.first, {66, 100}, 21, 0.1, pair.mask).textured());
  // ...8 px outside: 3 columns (a seventh), under kMinSupportFraction.
  EXPECT_FALSE(AnchorTemplate(pair.first, {62, 100}, 21, 0.1, pair.mask).textured());
  // Without the mask, the background's texture makes both trackable.
  EXPECT_TRUE(AnchorTemplate(pair.first, {62, 100}, 21, 0.1).textured());
}

}  // namespace
}  // namespace gv2r::core
