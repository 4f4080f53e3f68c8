#include "core/tracking/lk_anchor_usability.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "core/anchors/anchor_sampler.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/io/video_source.hpp"
#include "core/tracking/lk_tracker.hpp"

namespace gv2r::core {
namespace {

// A textured body (100 x 120 px) with a thin handle: a bar 9 px high sticking 70 px out of its
// right side. The handle's own pixels fill under a quarter of a 21 px window once the mask
// loses two pixels at its outline, so only handle positions next to the body are trackable.
SceneBundle body_with_handle() {
  SceneBundle scene;
  scene.rgb = cv::Mat(240, 320, CV_8UC3);
  cv::setRNGSeed(5);
  cv::randu(scene.rgb, cv::Scalar::all(0), cv::Scalar::all(255));
  cv::GaussianBlur(scene.rgb, scene.rgb, {3, 3}, 0.8);
  scene.depth_m = cv::Mat(240, 320, CV_32F, cv::Scalar(0.7f));
  scene.intrinsics = {320, 240, 300, 300, 160, 120};
  cv::Mat body = cv::Mat::zeros(240, 320, CV_8U), handle = cv::Mat::zeros(240, 320, CV_8U);
  body(cv::Rect(60, 60, 100, 120)).setTo(255);
  handle(cv::Rect(160, 110, 70, 9)).setTo(255);
  scene.parts.push_back({"body", body});
  scene.parts.push_back({"handle", handle});
  return scene;
}

// Alpha of every anchor in frame 0 of a still video of I0 itself, tracked by the lk tracker.
std::vector<double> frame0_alpha(const SceneBundle& scene, const AnchorSet& anchors) {
  const std::vector<cv::Mat> frames(2, scene.rgb);
  VideoSource video(frames, "still", scene.rgb.size(), FitMode::none);
  const Tracks tracks =
      track_lk(scene.rgb, anchors, video, TrackingParams{}, {}, nullptr, scene.object_mask());
  std::vector<double> alpha;
  for (int k = 0; k < tracks.anchors; ++k) alpha.push_back(tracks.alpha(0, k));
  return alpha;
}

size_t count_part(const AnchorSet& anchors, const std::string& part) {
  return static_cast<size_t>(std::count_if(anchors.begin(), anchors.end(),
                                           [&](const Anchor& a) { return a.part == part; }));
}

TEST(LkAnchorUsability, AThinHandleGetsOnlyAnchorsTheTrackerSeesAtFrameZero) {
  const SceneBundle scene = body_with_handle();
  AnchorParams params = AnchorParams::from_config(Config());
  params.clusters_per_part = 5;
  // Without the rule, handle anchors far from the body are invisible from the start.
  const AnchorSet blind = sample_semantic_anchors(scene, params);
  const auto blind_alpha = frame0_alpha(scene, blind);
  EXPECT_TRUE(std::any_of(blind_alpha.begin(), blind_alpha.end(), [](double a) { return a == 0; }));
  ASSERT_GE(count_part(blind, "handle"), 2u);

  const auto usable = tracker_anchor_usability(scene.rgb, TrackingParams{}, scene.object_mask());
  ASSERT_TRUE(static_cast<bool>(usable));
  const AnchorSet anchors = sample_semantic_anchors(scene, params, usable);
  const auto alpha = frame0_alpha(scene, anchors);
  for (size_t k = 0; k < anchors.size(); ++k)
    EXPECT_GT(alpha[k], 0.5) << anchors[k].part << " " << anchors[k].uv.transpose();
  EXPECT_GE(count_part(anchors, "handle"), 1u);  // moved next to the body, not dropped
  EXPECT_EQ(count_part(anchors, "body"), 5u);    // K_m on the body as before
  for (const auto& a : anchors)
    if (a.part == "handle") {
      EXPECT_TRUE(
          scene.parts[1].mask.at<uchar>(static_cast<int>(a.uv.y()), static_cast<int>(a.uv.x())));
    }
}

TEST(LkAnchorUsability, IsTheTrackersOwnVerdictAndAppliesToLkOnly) {
  const SceneBundle scene = body_with_handle();
  const cv::Mat mask = scene.object_mask();
  const LkAnchorUsability rule(scene.rgb, TrackingParams{}, mask);
  AnchorSet probes;
  for (int u = 150; u < 235; u += 5) probes.push_back({0, "p", {u, 114.0}, {0, 0, 0.7}});
  const auto alpha = frame0_alpha(scene, probes);
  int usable = 0;
  for (size_t k = 0; k < probes.size(); ++k) {
    EXPECT_EQ(rule.usable(probes[k].uv), alpha[k] > 0) << probes[k].uv.transpose();
    usable += rule.usable(probes[k].uv);
  }
  EXPECT_GT(usable, 0);
  EXPECT_LT(usable, static_cast<int>(probes.size()));
  // Without mask_templates the whole window counts: the bar is trackable along its length.
  TrackingParams unmasked;
  unmasked.mask_templates = false;
  EXPECT_TRUE(LkAnchorUsability(scene.rgb, unmasked, mask).usable({220, 114}));
  TrackingParams dis;
  dis.tracker = TrackerKind::dis;
  EXPECT_FALSE(static_cast<bool>(tracker_anchor_usability(scene.rgb, dis, mask)));
}

}  // namespace
}  // namespace gv2r::core
