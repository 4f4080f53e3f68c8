#include "core/anchors/anchor_sampler.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>

#include "core/anchors/local_depth.hpp"
#include "core/common/error.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/tracking/template_support.hpp"
#include "tests/common/shared_data.hpp"

namespace gv2r::core {
namespace {

const std::filesystem::path kRealScene =
    std::filesystem::path(GV2R_SHARED_DATA_DIR) / "rigvid-wateringcan" / "scene";

AnchorParams defaults() { return AnchorParams::from_config(Config()); }

TEST(AnchorSampler, SemanticAnchorsOnTheRealSceneAvoidHolesAndEdges) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const SceneBundle scene = read_scene_bundle(kRealScene);
  const auto params = defaults();
  const AnchorSet anchors = sample_anchors(scene, params);
  // One part, K_m clusters, none dropped as a near-duplicate on this can.
  ASSERT_EQ(anchors.size(), static_cast<size_t>(params.clusters_per_part));
  cv::Mat padded, distance;
  cv::copyMakeBorder(scene.parts[0].mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  for (const auto& a : anchors) {
    const int u = static_cast<int>(a.uv.x()), v = static_cast<int>(a.uv.y());
    const float depth = scene.depth_m.at<float>(v, u);
    EXPECT_GT(depth, 0.0f);
    EXPECT_GT(distance.at<float>(v + 1, u + 1), params.boundary_margin_px);
    // The 3D point is the local estimate on the part's interior, near the pixel's own depth.
    const auto local = local_depth(scene.depth_m, lk_template_support(scene.parts[0].mask), u, v,
                                   params.depth_window_px);
    ASSERT_TRUE(local.has_value());
    EXPECT_NEAR(a.p_camera.z(), *local, 1e-9);
    EXPECT_NEAR(a.p_camera.z(), depth, 0.01);
    EXPECT_TRUE(a.p_camera.isApprox(scene.intrinsics.back_project(u, v, *local), 1e-12));
    for (const auto& b : anchors)
      if (a.id != b.id) {
        EXPECT_GE((a.uv - b.uv).norm(), params.min_separation_px);
      }
  }
}

TEST(AnchorSampler, DeterministicForASeedAndDifferentForAnother) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const SceneBundle scene = read_scene_bundle(kRealScene);
  auto params = defaults();
  const auto a = sample_anchors(scene, params);
  const auto b = sample_anchors(scene, params);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].uv, b[i].uv);
  params.strategy = AnchorStrategy::kRandom;
  const auto r1 = sample_anchors(scene, params);
  params.seed = 99;
  const auto r2 = sample_anchors(scene, params);
  EXPECT_EQ(r1.size(), a.size());  // same count as the semantic strategy
  EXPECT_NE(r1[0].uv, r2[0].uv);
}

TEST(AnchorSampler, UniformMaskAnchorsStayInTheMaskRandomOnesMayNot) {
  GV2R_SKIP_WITHOUT_SHARED_DATA();
  const SceneBundle scene = read_scene_bundle(kRealScene);
  auto params = defaults();
  params.clusters_per_part = 40;
  params.strategy = AnchorStrategy::kUniformMask;
  const auto inside = sample_anchors(scene, params);
  for (const auto& a : inside) EXPECT_EQ(a.part, "can");
  params.strategy = AnchorStrategy::kRandom;
  const auto anywhere = sample_anchors(scene, params);
  EXPECT_GT(std::count_if(anywhere.begin(), anywhere.end(),
                          [](const Anchor& a) { return a.part == "background"; }),
            20);  // the can covers a small part of the image
}

TEST(AnchorSampler, APartSmallerThanKmGivesOneAnchorPerPixel) {
  SceneBundle scene;
  scene.rgb = cv::Mat(40, 40, CV_8UC3, cv::Scalar::all(100));
  scene.depth_m = cv::Mat(40, 40, CV_32F, cv::Scalar(0.7f));
  scene.intrinsics = {40, 40, 50, 50, 20, 20};
  cv::Mat tiny = cv::Mat::zeros(40, 40, CV_8U);
  tiny(cv::Rect(10, 10, 3, 1)).setTo(255);  // 3 pixels, all on the edge of their own mask
  scene.parts.push_back({"tiny", tiny});
  auto params = defaults();
  params.boundary_margin_px = 0.0;
  params.min_separation_px = 0.5;
  params.depth_window_px = 1;  // a 7 px window would hold too few of the part's 3 depths
  EXPECT_EQ(sample_semantic_anchors(scene, params).size(), 3u);
  params.boundary_margin_px = 4.0;  // then nothing is far enough from the edge
  EXPECT_THROW(sample_anchors(scene, params), InputError);
}

TEST(AnchorSampler, ATrackableRadiusMovesTheAnchorOntoTexture) {
  // One part: a 100 px square of uniform grey with a 12 px checkered patch 20 px right of its
  // centre. K_m = 1 puts the centre in the uniform middle, where a tracker has nothing to hold;
  // with a trackable radius (125 px at 640 width = 39 px at this 200 px width) the anchor moves
  // onto the checkers; the depth and 3-D point are those of the new pixel.
  SceneBundle scene;
  scene.rgb = cv::Mat(200, 200, CV_8UC3, cv::Scalar::all(120));
  for (int v = 94; v < 106; ++v)
    for (int u = 114; u < 126; ++u)
      if (((u - 114) / 3 + (v - 94) / 3) % 2 == 0) scene.rgb.at<cv::Vec3b>(v, u) = {20, 20, 20};
  scene.depth_m = cv::Mat(200, 200, CV_32F, cv::Scalar(0.7f));
  scene.intrinsics = {200, 200, 250, 250, 100, 100};
  cv::Mat square = cv::Mat::zeros(200, 200, CV_8U);
  square(cv::Rect(50, 50, 100, 100)).setTo(255);
  scene.parts.push_back({"box", square});
  auto params = defaults();
  params.clusters_per_part = 1;
  const AnchorSet nearest = sample_semantic_anchors(scene, params);
  ASSERT_EQ(nearest.size(), 1u);
  EXPECT_NEAR(nearest[0].uv.x(), 99.5, 2.0);
  params.trackable_radius_px = 125.0;
  const AnchorSet moved = sample_semantic_anchors(scene, params);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_GE(moved[0].uv.x(), 112.0);
  EXPECT_LE(moved[0].uv.x(), 128.0);
  EXPECT_GE(moved[0].uv.y(), 92.0);
  EXPECT_LE(moved[0].uv.y(), 108.0);
  EXPECT_TRUE(moved[0].p_camera.isApprox(
      scene.intrinsics.back_project(moved[0].uv.x(), moved[0].uv.y(), 0.7), 1e-6));
}

TEST(AnchorSampler, UnknownStrategyIsAnInputError) {
  Config config;
  config.set("anchors.strategy=sift");
  EXPECT_THROW(AnchorParams::from_config(config), InputError);
}

TEST(AnchorSampler, AnchorPointsFromTheLocalDepthAreCloserToTheTrueBoxThanOnePixel) {
  // A textured box face (a slanted plane, 0.6 to 0.9 m) seen by a D435-like sensor: Gaussian
  // depth noise of 2.5 mm and holes at 3 % of the pixels.
  constexpr double kSigma = 0.0025;
  SceneBundle scene;
  scene.rgb = cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(120));
  scene.intrinsics = {320, 240, 300, 300, 160, 120};
  const auto truth = [](int u, int v) { return 0.75 + 0.0015 * (u - 160) + 0.0005 * (v - 120); };
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, kSigma);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  scene.depth_m = cv::Mat(240, 320, CV_32F);
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u)
      scene.depth_m.at<float>(v, u) =
          uniform(rng) < 0.03 ? 0.0f : static_cast<float>(truth(u, v) + noise(rng));
  cv::Mat box = cv::Mat::zeros(240, 320, CV_8U);
  box(cv::Rect(40, 30, 240, 180)).setTo(255);
  scene.parts.push_back({"box", box});
  auto params = defaults();
  params.clusters_per_part = 60;
  const auto rms_error = [&](int window_px) {
    params.depth_window_px = window_px;
    const AnchorSet anchors = sample_semantic_anchors(scene, params);
    EXPECT_GE(anchors.size(), 50u);
    double sum2 = 0;
    for (const auto& a : anchors) {
      const Eigen::Vector3d p =
          scene.intrinsics.back_project(a.uv.x(), a.uv.y(), truth(a.uv.x(), a.uv.y()));
      sum2 += (a.p_camera - p).squaredNorm();
    }
    return std::sqrt(sum2 / static_cast<double>(anchors.size()));
  };
  const double pixel = rms_error(1), local = rms_error(7);
  // The point errs along its ray (|ray| < 1.2 here) by the depth error: one pixel has the full
  // sigma; a plane over the ~47 valid depths of a 7x7 window sigma / sqrt(47). With ~60
  // anchors the RMS is known to ~10 %; 1.5 x the bound leaves room for that and the gate.
  EXPECT_GT(pixel, 0.8 * kSigma);
  EXPECT_LT(local, 1.5 * 1.2 * kSigma / std::sqrt(47.0));
}

}  // namespace
}  // namespace gv2r::core
