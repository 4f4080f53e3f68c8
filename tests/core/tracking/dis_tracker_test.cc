#include "core/tracking/dis_tracker.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/fixtures/synthetic_video.hpp"

namespace gv2r::core {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(DisTracker, FollowsASlowlyMovingObjectFromTheRealFrame) {
  const testing::ObjectScene scene = testing::small_scene();
  testing::ObjectRenderer renderer(scene);
  const testing::SyntheticVideo video =
      testing::turning_object_video(renderer, scene, 20, 8 * kDeg, cv::Point2d(10, 5));
  const AnchorSet anchors = renderer.anchors(10, 20, 2);
  VideoSource source(video.frames, "dis", video.first.size(), FitMode::none);
  int callbacks = 0;
  const Tracks tracks = track_dis(video.first, anchors, source, TrackingParams{},
                                  [&](int t, const cv::Mat&) { EXPECT_EQ(t, callbacks++); });
  EXPECT_EQ(callbacks, 20);
  ASSERT_EQ(tracks.frames, 20);
  ASSERT_EQ(tracks.anchors, 10);
  for (int t = 0; t < tracks.frames; ++t) {
    for (int k = 0; k < tracks.anchors; ++k) {
      // Chained flow may lose a point, and drifts slowly (about 2.7 px after 20 frames here).
      if (tracks.alpha(t, k) == 0) continue;
      EXPECT_LT((tracks.at(t, k) - testing::apply(video.motion[t], anchors[k].uv)).norm(), 3.5)
          << "frame " << t << " anchor " << k;
    }
  }
  int visible_at_end = 0;
  for (int k = 0; k < tracks.anchors; ++k) visible_at_end += tracks.alpha(19, k) > 0.5;
  EXPECT_GE(visible_at_end, 8);
}

TEST(DisTracker, AnAnchorLeavingTheImageStaysLost) {
  const testing::ObjectScene scene = testing::small_scene();
  testing::ObjectRenderer renderer(scene);
  const testing::SyntheticVideo video =
      testing::turning_object_video(renderer, scene, 16, 0, cv::Point2d(120, 0), {0, 0});
  AnchorSet anchors = renderer.anchors(1, 30, 2);
  anchors[0].uv = Eigen::Vector2d(220, 120);  // on the object, 120 px later at x = 340
  VideoSource source(video.frames, "dis-out", video.first.size(), FitMode::none);
  const Tracks tracks = track_dis(video.first, anchors, source, TrackingParams{});
  // Followed while inside the image...
  EXPECT_GT(tracks.alpha(4, 0), 0.5);
  EXPECT_LT((tracks.at(4, 0) - testing::apply(video.motion[4], anchors[0].uv)).norm(), 2.0);
  bool lost = false;  // ...and never back once lost
  for (int t = 0; t < tracks.frames; ++t) {
    const double truth_x = testing::apply(video.motion[t], anchors[0].uv).x();
    if (truth_x > scene.size.width - 1) {
      EXPECT_EQ(tracks.alpha(t, 0), 0.0) << "frame " << t;
    }
    if (lost) {
      EXPECT_EQ(tracks.alpha(t, 0), 0.0) << "came back at frame " << t;
    }
    if (tracks.alpha(t, 0) == 0) lost = true;
  }
  EXPECT_TRUE(lost);
}

}  // namespace
}  // namespace gv2r::core
