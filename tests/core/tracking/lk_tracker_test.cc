#include "core/tracking/lk_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/video/tracking.hpp>

#include "tests/fixtures/synthetic_video.hpp"

namespace gv2r::core {
namespace {
using testing::ObjectRenderer;
using testing::ObjectScene;
using testing::SyntheticVideo;

constexpr double kDeg = std::numbers::pi / 180.0;

TrackingParams default_params() { return TrackingParams{}; }

VideoSource source_of(const SyntheticVideo& video) {
  return VideoSource(video.frames, "synthetic", video.first.size(), FitMode::none);
}

// Largest distance between tracks and the true projections, over frames and anchors.
double max_error(const Tracks& tracks, const AnchorSet& anchors, const SyntheticVideo& video) {
  double worst = 0;
  for (int t = 0; t < tracks.frames; ++t)
    for (int k = 0; k < tracks.anchors; ++k)
      worst = std::max(worst,
                       (tracks.at(t, k) - testing::apply(video.motion[t], anchors[k].uv)).norm());
  return worst;
}

// Plain chained pyramidal LK, frame to frame (the drifting design this tracker replaces).
Tracks chained_lk(const SyntheticVideo& video, const AnchorSet& anchors,
                  const TrackingParams& params) {
  Tracks tracks(static_cast<int>(video.frames.size()), static_cast<int>(anchors.size()));
  std::vector<cv::Point2f> points;
  for (const auto& a : anchors)
    points.emplace_back(static_cast<float>(a.uv.x()), static_cast<float>(a.uv.y()));
  cv::Mat prev;
  cv::cvtColor(video.first, prev, cv::COLOR_BGR2GRAY);
  for (size_t t = 0; t < video.frames.size(); ++t) {
    cv::Mat cur;
    cv::cvtColor(video.frames[t], cur, cv::COLOR_BGR2GRAY);
    std::vector<cv::Point2f> next;
    std::vector<unsigned char> status;
    std::vector<float> error;
    cv::calcOpticalFlowPyrLK(prev, cur, points, next, status, error,
                             cv::Size(params.window_px, params.window_px), params.pyramid_levels,
                             cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                              params.max_iterations, params.epsilon_px));
    points = next;
    for (size_t k = 0; k < anchors.size(); ++k) {
      tracks.at(static_cast<int>(t), static_cast<int>(k)) = Eigen::Vector2d(next[k].x, next[k].y);
      tracks.alpha(static_cast<int>(t), static_cast<int>(k)) = status[k] ? 1.0 : 0.0;
    }
    prev = cur;
  }
  return tracks;
}

TEST(LkTracker, TurningObjectKeepsEveryTrackWithinTwoPixelsWhileChainedLkDrifts) {
  const ObjectScene scene;
  ObjectRenderer renderer(scene);
  const SyntheticVideo video =
      testing::turning_object_video(renderer, scene, 60, 65 * kDeg, cv::Point2d(40, 25));
  const AnchorSet anchors = renderer.anchors(18, 20, 3);
  const TrackingParams params = default_params();

  VideoSource source = source_of(video);
  const Tracks tracks = track_lk(video.first, anchors, source, params);
  ASSERT_EQ(tracks.frames, 60);
  ASSERT_EQ(tracks.anchors, 18);
  for (int t = 0; t < tracks.frames; ++t) {
    for (int k = 0; k < tracks.anchors; ++k) {
      const double error =
          (tracks.at(t, k) - testing::apply(video.motion[t], anchors[k].uv)).norm();
      EXPECT_LT(error, 2.0) << "frame " << t << " anchor " << k;
      EXPECT_GE(tracks.alpha(t, k), params.min_confidence) << "frame " << t << " anchor " << k;
    }
  }
  const double drift_free = max_error(tracks, anchors, video);
  const double chained = max_error(chained_lk(video, anchors, params), anchors, video);
  // Measured: about 0.25 px for this tracker and 9 px for chained LK.
  std::printf("max error: template LK %.3f px, chained LK %.3f px\n", drift_free, chained);
  EXPECT_GT(chained, 2.0);
  EXPECT_GT(chained, 3.0 * drift_free);
}

// An opaque occluder pasted over one anchor for frames [20, 30) moves with it: the chained
// prediction and the backward check follow the occluder, only the I0 template tells.
TEST(LkTracker, OccludedAnchorIsInvisibleWhileCoveredAndReacquiredAfter) {
  const ObjectScene scene;
  ObjectRenderer renderer(scene);
  SyntheticVideo video =
      testing::turning_object_video(renderer, scene, 45, 30 * kDeg, cv::Point2d(20, 10));
  const AnchorSet anchors = renderer.anchors(12, 20, 5);
  const int covered = 4;
  const cv::Mat occluder = testing::procedural_texture(cv::Size(44, 44), 99);
  for (int t = 20; t < 30; ++t) {
    const Eigen::Vector2d p = testing::apply(video.motion[t], anchors[covered].uv);
    occluder.copyTo(video.frames[t](
        cv::Rect(static_cast<int>(p.x()) - 22, static_cast<int>(p.y()) - 22, 44, 44)));
  }
  const TrackingParams params = default_params();
  VideoSource source = source_of(video);
  LkDiagnostics diagnostics;
  const Tracks tracks = track_lk(video.first, anchors, source, params, {}, &diagnostics);
  for (int t = 0; t < tracks.frames; ++t) {
    for (int k = 0; k < tracks.anchors; ++k) {
      const double error =
          (tracks.at(t, k) - testing::apply(video.motion[t], anchors[k].uv)).norm();
      if (k == covered && t >= 20 && t < 30) {
        EXPECT_EQ(tracks.alpha(t, k), 0.0) << "covered anchor visible at frame " << t;
      } else if (k == covered && t < 34) {
        // Re-acquisition attempts back off during a long loss (at most 4 frames apart).
      } else {
        EXPECT_GE(tracks.alpha(t, k), params.min_confidence) << "frame " << t << " anchor " << k;
        EXPECT_LT(error, 2.0) << "frame " << t << " anchor " << k;
      }
    }
  }
  // It came back through re-acquisition against its template, not by chaining.
  int reacquired = 0;
  for (int t = 30; t < tracks.frames; ++t)
    reacquired += diagnostics.reacquired[tracks.index(t, covered)];
  EXPECT_EQ(reacquired, 1);
}

// The object slides out of the right edge and back: anchors outside the image are invisible,
// every anchor reported visible is where it truly is, and all are found again at the end.
TEST(LkTracker, AnchorsLeavingTheImageAreInvisibleAndFoundAgain) {
  const ObjectScene scene;
  ObjectRenderer renderer(scene);
  SyntheticVideo video;
  video.first = renderer.render(cv::Matx23d(1, 0, 0, 0, 1, 0));
  const int frames = 50;
  for (int t = 0; t < frames; ++t) {
    const double s = t < 25 ? t / 24.0 : (frames - 1 - t) / 24.0;  // out and back
    const cv::Matx23d M = testing::turn_about(10 * kDeg * s, scene.centre, {300 * s, 0});
    video.motion.push_back(M);
    video.frames.push_back(renderer.render(M));
  }
  const AnchorSet anchors = renderer.anchors(16, 20, 11);
  const TrackingParams params = default_params();
  VideoSource source = source_of(video);
  const Tracks tracks = track_lk(video.first, anchors, source, params);
  int left_image = 0;
  for (int t = 0; t < frames; ++t) {
    for (int k = 0; k < tracks.anchors; ++k) {
      const Eigen::Vector2d truth = testing::apply(video.motion[t], anchors[k].uv);
      if (truth.x() > 639) {
        ++left_image;
        EXPECT_EQ(tracks.alpha(t, k), 0.0) << "frame " << t << " anchor " << k;
      }
      if (tracks.alpha(t, k) > 0) {
        EXPECT_LT((tracks.at(t, k) - truth).norm(), 2.0) << "frame " << t << " anchor " << k;
      }
    }
  }
  EXPECT_GT(left_image, 20);  // the case really happened
  for (int k = 0; k < tracks.anchors; ++k)
    EXPECT_GE(tracks.alpha(frames - 1, k), params.min_confidence) << "anchor " << k;
}

// Two parts move differently: each anchor follows its own part (no rigid model across
// anchors hides a non-rigid candidate from the verifier).
TEST(LkTracker, TracksEachAnchorOnItsOwnWhenPartsMoveDifferently) {
  ObjectScene left_scene;
  left_scene.centre = {180, 240};
  left_scene.radius = 110;
  ObjectScene right_scene = left_scene;
  right_scene.centre = {460, 240};
  right_scene.seed = 21;
  ObjectRenderer left(left_scene), right(right_scene);
  const AnchorSet left_anchors = left.anchors(6, 20, 1), right_anchors = right.anchors(6, 20, 2);
  AnchorSet anchors = left_anchors;
  anchors.insert(anchors.end(), right_anchors.begin(), right_anchors.end());

  // Composite: the right part is pasted over the left part's frame inside its disc.
  auto render = [&](const cv::Matx23d& Ml, const cv::Matx23d& Mr) {
    cv::Mat frame = left.render(Ml);
    const cv::Mat other = right.render(Mr);
    cv::Mat disc(left_scene.size, CV_8U, cv::Scalar(0)), moved;
    cv::circle(disc, right_scene.centre, static_cast<int>(right_scene.radius), cv::Scalar(255),
               cv::FILLED);
    cv::warpAffine(disc, moved, Mr, left_scene.size, cv::INTER_NEAREST);
    other.copyTo(frame, moved);
    return frame;
  };
  const cv::Matx23d identity(1, 0, 0, 0, 1, 0);
  const cv::Mat first = render(identity, identity);
  std::vector<cv::Mat> frames;
  std::vector<cv::Matx23d> left_motion, right_motion;
  for (int t = 0; t < 30; ++t) {
    const double s = t / 29.0;
    left_motion.push_back(testing::turn_about(25 * kDeg * s, left_scene.centre, {0, 30 * s}));
    right_motion.push_back(
        testing::turn_about(-20 * kDeg * s, right_scene.centre, {10 * s, -30 * s}));
    frames.push_back(render(left_motion.back(), right_motion.back()));
  }
  VideoSource source(frames, "two-parts", first.size(), FitMode::none);
  const Tracks tracks = track_lk(first, anchors, source, default_params());
  for (int t = 0; t < tracks.frames; ++t) {
    for (int k = 0; k < tracks.anchors; ++k) {
      const auto& M = k < 6 ? left_motion[t] : right_motion[t];
      EXPECT_LT((tracks.at(t, k) - testing::apply(M, anchors[k].uv)).norm(), 2.0)
          << "frame " << t << " anchor " << k;
      EXPECT_GT(tracks.alpha(t, k), 0.5);
    }
  }
}

// The real watering can of the shared data (a white, weakly textured object): warped by a
// known 40 degree turn. Flat anchors are invisible; every visible one is where it truly is.
TEST(LkTracker, RealWeaklyTexturedObjectIsTrackedWhereItHasTexture) {
  const std::filesystem::path scene =
      std::filesystem::path(GV2R_SHARED_DATA_DIR) / "rigvid-wateringcan" / "scene";
  const cv::Mat rgb = cv::imread((scene / "rgb.png").string());
  const cv::Mat mask = cv::imread((scene / "masks" / "can.png").string(), cv::IMREAD_GRAYSCALE);
  if (rgb.empty() || mask.empty()) GTEST_SKIP() << "shared data not found in " << scene;
  cv::Mat inner;
  cv::erode(mask > 0, inner, cv::Mat(), {-1, -1}, 12);
  AnchorSet anchors;
  for (int y = 0; y < rgb.rows; y += 37)
    for (int x = 0; x < rgb.cols; x += 37)
      if (inner.at<unsigned char>(y, x)) {
        Anchor a;
        a.id = static_cast<int>(anchors.size());
        a.uv = Eigen::Vector2d(x, y);
        anchors.push_back(a);
      }
  ASSERT_GE(anchors.size(), 20u);
  SyntheticVideo video;
  video.first = rgb;
  for (int t = 0; t < 40; ++t) {
    const cv::Matx23d M =
        testing::turn_about(-40 * kDeg * t / 39.0, {300, 520}, cv::Point2d(2.0 * t, -1.0 * t));
    cv::Mat frame;
    cv::warpAffine(rgb, frame, M, rgb.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    video.motion.push_back(M);
    video.frames.push_back(frame);
  }
  VideoSource source = source_of(video);
  const Tracks tracks = track_lk(video.first, anchors, source, default_params());
  int tracked_to_the_end = 0;
  for (int k = 0; k < tracks.anchors; ++k) {
    for (int t = 0; t < tracks.frames; ++t)
      if (tracks.alpha(t, k) > 0) {
        EXPECT_LT((tracks.at(t, k) - testing::apply(video.motion[t], anchors[k].uv)).norm(), 2.0)
            << "frame " << t << " anchor " << k;
      }
    tracked_to_the_end += tracks.alpha(tracks.frames - 1, k) > 0;
  }
  // Measured: 20 of 34 anchors carry enough texture for a 21 px window.
  EXPECT_GE(tracked_to_the_end, static_cast<int>(anchors.size()) / 2);
}

// Frame 0 of a generated video may be offset from the real frame, and motion may change
// abruptly: the constant-velocity start then fails and the pyramidal LK step takes over.
TEST(LkTracker, FollowsAnOffsetFirstFrameAndASuddenJump) {
  const ObjectScene scene = testing::small_scene();
  ObjectRenderer renderer(scene);
  SyntheticVideo video;
  video.first = renderer.render(cv::Matx23d(1, 0, 0, 0, 1, 0));
  for (int t = 0; t < 20; ++t) {
    const cv::Point2d shift = cv::Point2d(12, -9) + cv::Point2d(t, 0.5 * t) +
                              (t >= 10 ? cv::Point2d(-14, 10) : cv::Point2d(0, 0));
    const cv::Matx23d M = testing::turn_about(0.5 * kDeg * t, scene.centre, shift);
    video.motion.push_back(M);
    video.frames.push_back(renderer.render(M));
  }
  const AnchorSet anchors = renderer.anchors(8, 15, 9);
  VideoSource source = source_of(video);
  const Tracks tracks = track_lk(video.first, anchors, source, default_params());
  for (int t = 0; t < tracks.frames; ++t) {
    for (int k = 0; k < tracks.anchors; ++k) {
      EXPECT_LT((tracks.at(t, k) - testing::apply(video.motion[t], anchors[k].uv)).norm(), 2.0)
          << "frame " << t << " anchor " << k;
      EXPECT_GT(tracks.alpha(t, k), 0.5) << "frame " << t << " anchor " << k;
    }
  }
}

// A generated video may be brighter or darker than the real frame: gain and offset are
// compensated by the template alignment.
TEST(LkTracker, ToleratesABrightnessChangeBetweenTheRealFrameAndTheVideo) {
  const ObjectScene scene = testing::small_scene();
  ObjectRenderer renderer(scene);
  SyntheticVideo video =
      testing::turning_object_video(renderer, scene, 20, 15 * kDeg, cv::Point2d(6, 3));
  for (auto& frame : video.frames) frame.convertTo(frame, CV_8UC3, 0.75, 30);
  const AnchorSet anchors = renderer.anchors(10, 15, 8);
  VideoSource source = source_of(video);
  LkDiagnostics diagnostics;
  const Tracks tracks = track_lk(video.first, anchors, source, default_params(), {}, &diagnostics);
  for (int t = 0; t < tracks.frames; ++t) {
    for (int k = 0; k < tracks.anchors; ++k) {
      EXPECT_LT((tracks.at(t, k) - testing::apply(video.motion[t], anchors[k].uv)).norm(), 2.0);
      EXPECT_GT(tracks.alpha(t, k), 0.5) << "frame " << t << " anchor " << k << " fb "
                                         << diagnostics.fb_error_px[tracks.index(t, k)] << " ncc "
                                         << diagnostics.template_ncc[tracks.index(t, k)];
    }
  }
}

// alpha = min(forward-backward term, template term), as lk_tracker.hpp states; a stricter
// fb_max_error_px lowers alpha exactly through the forward-backward term.
TEST(LkTracker, ConfidenceComesFromTheForwardBackwardErrorAndTheTemplateCorrelation) {
  const ObjectScene scene = testing::small_scene();
  ObjectRenderer renderer(scene);
  const SyntheticVideo video =
      testing::turning_object_video(renderer, scene, 15, 10 * kDeg, cv::Point2d(5, 3));
  const AnchorSet anchors = renderer.anchors(8, 15, 4);
  TrackingParams params = default_params();
  params.min_confidence = 0.0;  // report every alpha
  for (const double fb_max : {2.0, 0.2}) {
    params.fb_max_error_px = fb_max;
    VideoSource source = source_of(video);
    LkDiagnostics diagnostics;
    const Tracks tracks = track_lk(video.first, anchors, source, params, {}, &diagnostics);
    for (size_t i = 0; i < tracks.confidence.size(); ++i) {
      if (diagnostics.reacquired[i]) continue;
      const double fb = diagnostics.fb_error_px[i];
      ASSERT_TRUE(std::isfinite(fb));
      const double alpha_fb = std::clamp(1.0 - fb / fb_max, 0.0, 1.0);
      const double alpha_ncc = std::clamp((diagnostics.template_ncc[i] - params.min_template_ncc) /
                                              (params.full_template_ncc - params.min_template_ncc),
                                          0.0, 1.0);
      EXPECT_NEAR(tracks.confidence[i], std::min(alpha_fb, alpha_ncc), 1e-6);
      if (fb_max == 2.0) {
        EXPECT_LT(fb, 0.5);  // a consistent match backs up to where it began
      }
    }
  }
}

TEST(LkTracker, FlatAndBorderAnchorsAreInvisibleEverywhere) {
  const ObjectScene scene;
  ObjectRenderer renderer(scene);
  // Paint a flat patch on the object; it moves with it but offers LK nothing to hold on to.
  cv::rectangle(renderer.object_texture(), cv::Rect(300, 220, 40, 40), cv::Scalar(90, 120, 60),
                cv::FILLED);
  const SyntheticVideo video =
      testing::turning_object_video(renderer, scene, 10, 5 * kDeg, cv::Point2d(4, 2));
  AnchorSet anchors = renderer.anchors(3, 20, 6);
  Anchor flat = anchors[0];
  flat.uv = Eigen::Vector2d(320, 240);
  Anchor border = anchors[0];
  border.uv = Eigen::Vector2d(3, 3);
  anchors.push_back(flat);
  anchors.push_back(border);
  TrackingParams params = default_params();
  VideoSource source = source_of(video);
  const Tracks tracks = track_lk(video.first, anchors, source, params);
  for (int t = 0; t < tracks.frames; ++t) {
    EXPECT_EQ(tracks.alpha(t, 3), 0.0);
    EXPECT_EQ(tracks.alpha(t, 4), 0.0);
    for (int k = 0; k < 3; ++k) EXPECT_GT(tracks.alpha(t, k), 0.5);
  }
}

int tracked_in_frame(const Tracks& tracks, int t) {
  int count = 0;
  for (int k = 0; k < tracks.anchors; ++k) count += tracks.alpha(t, k) >= 0.5;
  return count;
}

// Largest error over the entries the tracker reports as seen.
double max_seen_error(const Tracks& tracks, const AnchorSet& anchors, const SyntheticVideo& video) {
  double worst = 0;
  for (int t = 0; t < tracks.frames; ++t)
    for (int k = 0; k < tracks.anchors; ++k)
      if (tracks.alpha(t, k) >= 0.5)
        worst = std::max(worst,
                         (tracks.at(t, k) - testing::apply(video.motion[t], anchors[k].uv)).norm());
  return worst;
}

// A patch turning 16 degrees per frame: the translation-only backward check lands 1-5 px off
// every good match and would veto it (0 of 12 anchors seen at the end); the affine backward check
// keeps them, with and without the turn prediction.
TEST(LkTracker, FollowsAnObjectTurningSixteenDegreesPerFrame) {
  const ObjectScene scene = testing::small_scene();
  ObjectRenderer renderer(scene);
  // 16 degrees per frame, 304 degrees in all (a pour's tilt peaks at 14 degrees per frame in
  // a 60-frame candidate).
  const SyntheticVideo video =
      testing::turning_object_video(renderer, scene, 20, 304 * kDeg, cv::Point2d(10, 5));
  const AnchorSet anchors = renderer.anchors(12, 20, 5);
  TrackingParams predicting = default_params();
  predicting.predict_turn = true;
  for (const TrackingParams& params : {default_params(), predicting}) {
    VideoSource source = source_of(video);
    const Tracks tracks = track_lk(video.first, anchors, source, params);
    const int last = tracks.frames - 1;
    std::cout << "[lk turn 16 deg/frame, predict_turn " << params.predict_turn
              << "] anchors seen in the last frame: " << tracked_in_frame(tracks, last) << " of "
              << anchors.size() << "; worst error of seen entries "
              << max_seen_error(tracks, anchors, video) << " px\n";
    EXPECT_GE(tracked_in_frame(tracks, last), 10) << "predict_turn " << params.predict_turn;
    EXPECT_LT(max_seen_error(tracks, anchors, video), 2.0)
        << "predict_turn " << params.predict_turn;
  }
}

TEST(LkTracker, TemplateUpdateFollowsAnAnchorWhoseLookDriftsAwayFromTheFirstFrame) {
  const ObjectScene scene = testing::small_scene();
  ObjectRenderer renderer(scene);
  const cv::Mat look_a = renderer.object_texture().clone();
  const cv::Mat look_b = testing::procedural_texture(scene.size, scene.seed + 5000);
  // The object slides 1.5 px per frame while its texture fades from one look to another.
  SyntheticVideo video;
  video.first = renderer.render(cv::Matx23d(1, 0, 0, 0, 1, 0));
  const int frames = 30;
  for (int t = 0; t < frames; ++t) {
    const double w = static_cast<double>(t) / (frames - 1);
    cv::addWeighted(look_a, 1.0 - w, look_b, w, 0.0, renderer.object_texture());
    const cv::Matx23d M(1, 0, 1.5 * t, 0, 1, 0.5 * t);
    video.motion.push_back(M);
    video.frames.push_back(renderer.render(M));
  }
  const AnchorSet anchors = renderer.anchors(10, 20, 9);
  TrackingParams updating = default_params();
  updating.template_update = true;
  VideoSource a = source_of(video), b = source_of(video);
  const Tracks plain = track_lk(video.first, anchors, a, default_params());
  const Tracks updated = track_lk(video.first, anchors, b, updating);
  const int last = frames - 1;
  std::cout << "[lk template update] anchors seen in the last frame (look fully changed): "
               "default "
            << tracked_in_frame(plain, last) << ", template_update "
            << tracked_in_frame(updated, last) << " of " << anchors.size()
            << "; worst error of seen entries " << max_seen_error(updated, anchors, video)
            << " px\n";
  EXPECT_LE(tracked_in_frame(plain, last), 2);  // I0's look is gone
  EXPECT_GE(tracked_in_frame(updated, last), 5);
  // It drifts (the price of an updated template), but stays well inside RANSAC's 8 px.
  EXPECT_LT(max_seen_error(updated, anchors, video), 5.0);
}

}  // namespace
}  // namespace gv2r::core
