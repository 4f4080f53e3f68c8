// The tracking oracle (sim/evaluation/oracle_tracks.hpp): the anchors' projection through the
// ground-truth motion, checked against hand-computed pixels and against the built-in tracker
// on a clean rendered candidate (the two must agree where the tracker is confident, which ties
// the oracle's frame and pixel conventions to the video's pixels).

#include "sim/evaluation/oracle_tracks.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "core/anchors/anchor_sampler.hpp"
#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "core/tracking/external_tracks.hpp"
#include "core/tracking/track_candidate.hpp"
#include "sim/twin/twin.hpp"
#include "sim/videogen/video_generator.hpp"
#include "tests/fixtures/synthetic_rgbd.hpp"
#include "tests/sim/twin_fixture.hpp"
#include "tests/sim/videogen_test_support.hpp"

namespace gv2r::sim {
namespace {
namespace fs = std::filesystem;

std::vector<double> row_major(const core::Pose& T) {
  std::vector<double> out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out.push_back(T.matrix()(r, c));
  return out;
}

// 320x240, fx = fy = 300, principal point (159.5, 119.5).
core::Intrinsics small_camera() { return fixtures::vga_intrinsics().scaled_to(320, 240); }

TEST(OracleTracks, ProjectsTheAnchorsThroughTheTrueMotionAndHidesWhatLeavesTheView) {
  core::Pose shifted = core::Pose::Identity();
  shifted.translation() = Eigen::Vector3d(0.01, 0.0, 0.0);
  core::Pose turned = core::Pose::Identity();
  turned.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  core::Pose far_away = core::Pose::Identity();
  far_away.translation() = Eigen::Vector3d(0.0, 0.0, -1.0);  // everything behind the camera
  nlohmann::json gt;
  gt["motion"] = nlohmann::json::array();
  int t = 0;
  for (const core::Pose& T : {core::Pose(core::Pose::Identity()), shifted, turned, far_away})
    gt["motion"].push_back({{"t", t++}, {"dT_camera", row_major(T)}});
  core::AnchorSet anchors(2);
  anchors[0].p_camera = Eigen::Vector3d(0.0, 0.0, 0.5);
  anchors[1].p_camera = Eigen::Vector3d(0.3, 0.0, 0.5);  // near the right edge
  const core::Intrinsics K = small_camera();

  const core::Tracks tracks = oracle_tracks(gt, anchors, K);
  ASSERT_EQ(tracks.frames, 4);
  ASSERT_EQ(tracks.anchors, 2);
  EXPECT_NEAR(tracks.at(0, 0).x(), 159.5, 1e-9);
  EXPECT_NEAR(tracks.at(0, 0).y(), 119.5, 1e-9);
  EXPECT_NEAR(tracks.at(0, 1).x(), 159.5 + 300.0 * 0.3 / 0.5, 1e-9);  // 339.5: outside
  EXPECT_EQ(tracks.alpha(0, 0), 1.0);
  EXPECT_EQ(tracks.alpha(0, 1), 0.0);
  EXPECT_NEAR(tracks.at(1, 0).x(), 159.5 + 300.0 * 0.01 / 0.5, 1e-9);  // 6 px to the right
  const Eigen::Vector3d p = turned * anchors[0].p_camera;
  EXPECT_NEAR(tracks.at(2, 0).x(), 159.5 + 300.0 * p.x() / p.z(), 1e-9);
  EXPECT_EQ(tracks.alpha(2, 0), 1.0);
  EXPECT_EQ(tracks.alpha(3, 0), 0.0);
  EXPECT_EQ(tracks.alpha(3, 1), 0.0);
}

TEST(OracleTracks, RejectsGroundTruthWithoutAnOrderedMotion) {
  const core::AnchorSet anchors(1);
  EXPECT_THROW(oracle_tracks(nlohmann::json::object(), anchors, small_camera()), core::InputError);
  nlohmann::json gt;
  gt["motion"] = {{{"t", 1}, {"dT_camera", row_major(core::Pose::Identity())}}};
  try {
    oracle_tracks(gt, anchors, small_camera());
    FAIL() << "frames not 0..T-1 accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected frames 0..T-1"), std::string::npos) << e.what();
  }
}

TEST(OracleTracks, AgreesWithTheTrackerOnACleanRenderedCandidateAndRoundTripsItsFiles) {
  core::Config config;
  config.set("sim.image_width=320");
  config.set("sim.image_height=240");
  config.set("videogen.frames=20");
  auto twin =
      std::make_shared<Twin>(TwinOptions::from_config(config, "lifting", LayoutLevel::kFixed, 1));
  const fs::path out = testing::fresh_output_dir("oracle_tracks");
  const core::SceneBundle observation = twin->observation();
  VideoGenOptions options = VideoGenOptions::from_config(config);
  options.forced_artifacts = std::vector<Artifact>{};  // clean
  SimVideoGenerator generator(twin, options, out);
  const core::CandidateVideo candidate = generator.draw(1).front();
  const core::AnchorSet anchors =
      core::sample_anchors(observation, core::AnchorParams::from_config(config));
  ASSERT_GE(anchors.size(), 4u);

  const core::Tracks oracle =
      oracle_tracks(read_ground_truth(generator.ground_truth_dir(), candidate.name), anchors,
                    observation.intrinsics);
  const core::TrackingParams params = core::TrackingParams::from_config(config);
  core::VideoSource video(candidate.video, observation.rgb.size(), params.fit_mode);
  const core::Tracks tracked = core::track_candidate(observation.rgb, anchors, video, params);
  ASSERT_EQ(tracked.frames, oracle.frames);
  double sum = 0.0;
  int count = 0;
  for (int t = 0; t < oracle.frames; ++t)
    for (int k = 0; k < oracle.anchors; ++k)
      if (tracked.alpha(t, k) >= 0.5 && oracle.alpha(t, k) > 0.0) {
        sum += (tracked.at(t, k) - oracle.at(t, k)).norm();
        ++count;
      }
  const double mean_px = count > 0 ? sum / count : 1e9;
  std::cout << "[oracle tracks] lifting seed 1, 320x240: tracker vs oracle " << mean_px
            << " px mean over " << count << " confident anchor-frames of "
            << oracle.frames * oracle.anchors << "\n";
  int seen = 0;
  for (const double alpha : oracle.confidence) seen += alpha > 0.0;
  EXPECT_EQ(seen, oracle.frames * oracle.anchors);  // the lid stays in view
  EXPECT_GE(count, 2 * oracle.frames);              // the tracker keeps some anchors throughout
  EXPECT_LT(mean_px, 1.0);

  // Written in the CoTracker format, read back through the external-tracks reader.
  const core::ExternalTrackFiles files{out / "oracle" / (candidate.name + ".tracks.npy"),
                                       out / "oracle" / (candidate.name + ".visibility.npy")};
  core::write_external_tracks(files, oracle);
  core::VideoSource again(candidate.video, observation.rgb.size(), params.fit_mode);
  const core::Tracks read =
      core::read_external_tracks(files, static_cast<int>(anchors.size()), again);
  ASSERT_EQ(read.frames, oracle.frames);
  for (size_t i = 0; i < oracle.uv.size(); ++i) {
    if (oracle.confidence[i] == 0.0) continue;
    EXPECT_NEAR(read.uv[i].x(), oracle.uv[i].x(), 1e-3);
    EXPECT_NEAR(read.uv[i].y(), oracle.uv[i].y(), 1e-3);
    EXPECT_EQ(read.confidence[i], 1.0);
  }
}

}  // namespace
}  // namespace gv2r::sim
