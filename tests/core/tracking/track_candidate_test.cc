#include "core/tracking/track_candidate.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "core/common/error.hpp"
#include "core/io/npy.hpp"
#include "core/tracking/lk_tracker.hpp"
#include "tests/fixtures/synthetic_video.hpp"

namespace gv2r::core {
namespace {
namespace fs = std::filesystem;

constexpr double kDeg = std::numbers::pi / 180.0;

struct Scenario {
  testing::ObjectScene scene;
  testing::ObjectRenderer renderer{scene};
  testing::SyntheticVideo video =
      testing::turning_object_video(renderer, scene, 8, 6 * kDeg, cv::Point2d(6, 3));
  AnchorSet anchors = renderer.anchors(6, 25, 1);
  VideoSource source() const {
    return VideoSource(video.frames, "c0", video.first.size(), FitMode::none);
  }
};

TEST(TrackCandidate, RunsTheConfiguredTrackerAndCallsBackForEveryFrame) {
  const Scenario s;
  for (const TrackerKind kind : {TrackerKind::lk, TrackerKind::dis}) {
    TrackingParams params;
    params.tracker = kind;
    VideoSource video = s.source();
    std::vector<int> seen;
    const Tracks tracks =
        track_candidate(s.video.first, s.anchors, video, params, [&](int t, const cv::Mat& frame) {
          EXPECT_EQ(frame.size(), s.video.first.size());
          seen.push_back(t);
        });
    EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7})) << tracker_kind_name(kind);
    ASSERT_EQ(tracks.frames, 8);
    ASSERT_EQ(tracks.anchors, 6);
    for (int k = 0; k < 6; ++k) {
      EXPECT_GT(tracks.alpha(7, k), 0.5) << tracker_kind_name(kind);
      EXPECT_LT((tracks.at(7, k) - testing::apply(s.video.motion[7], s.anchors[k].uv)).norm(), 2.0)
          << tracker_kind_name(kind);
    }
  }
  // lk through the entry point is exactly track_lk.
  TrackingParams params;
  VideoSource a = s.source(), b = s.source();
  const Tracks via_entry = track_candidate(s.video.first, s.anchors, a, params);
  const Tracks direct = track_lk(s.video.first, s.anchors, b, params);
  EXPECT_EQ(via_entry.uv, direct.uv);
  EXPECT_EQ(via_entry.confidence, direct.confidence);
}

TEST(TrackCandidate, ExternalReadsNpyFromTheTracksFolder) {
  const Scenario s;
  const fs::path dir = fs::path(GV2R_TEST_OUTPUT_DIR) / "track_candidate";
  fs::remove_all(dir);
  fs::create_directories(dir);
  NpyArray tracks_npy{{8, 6, 2}, {}};
  NpyArray visibility_npy{{8, 6}, {}};
  for (int t = 0; t < 8; ++t) {
    for (int k = 0; k < 6; ++k) {
      const Eigen::Vector2d uv = testing::apply(s.video.motion[t], s.anchors[k].uv);
      tracks_npy.values.push_back(uv.x());
      tracks_npy.values.push_back(uv.y());
      visibility_npy.values.push_back(1.0);
    }
  }
  write_npy(dir / "c0.tracks.npy", tracks_npy, NpyDtype::float32);
  write_npy(dir / "c0.visibility.npy", visibility_npy, NpyDtype::bool8);
  TrackingParams params;
  params.tracker = TrackerKind::external;
  params.external_tracks_dir = dir;
  VideoSource video = s.source();
  const Tracks tracks = track_candidate(s.video.first, s.anchors, video, params);
  ASSERT_EQ(tracks.frames, 8);
  EXPECT_NEAR(tracks.at(5, 3).x(), tracks_npy.values[(5 * 6 + 3) * 2], 1e-4);
  EXPECT_EQ(tracks.alpha(5, 3), 1.0);
  // With a different anchor count the shape no longer fits.
  AnchorSet fewer(s.anchors.begin(), s.anchors.begin() + 5);
  VideoSource again = s.source();
  EXPECT_THROW(track_candidate(s.video.first, fewer, again, params), InputError);
}

}  // namespace
}  // namespace gv2r::core
