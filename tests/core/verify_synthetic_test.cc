// End to end on rendered video: the synthetic textured box (core/synthetic) encoded as mp4,
// decoded, tracked by the built-in LK tracker and verified.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/config/config.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/pipeline/verify_run.hpp"
#include "core/synthetic/synthetic_candidates.hpp"
#include "core/tracking/track_candidate.hpp"
#include "core/verify/rigid_verifier.hpp"

namespace gv2r::core {
namespace {
namespace fs = std::filesystem;

class VerifySynthetic : public ::testing::Test {
 protected:
  static void TearDownTestSuite() { fs::remove_all(out_); }
  static void SetUpTestSuite() {
    out_ =
        fs::path(GV2R_TEST_OUTPUT_DIR) /
        ("verify_synthetic" + std::to_string(getpid()));  // ctest runs tests as parallel processes
    fs::remove_all(out_);
    SyntheticCaseOptions options;
    options.width = 320;
    options.height = 240;
    options.frames = 48;
    options.seed = 4;
    case_ = write_synthetic_case(out_ / "case", options);
    VerifyRunOptions run_options;
    run_options.out_dir = out_ / "verify";
    run_ =
        run_verify(read_scene_bundle(case_.scene_dir), case_.candidates_dir, Config(), run_options);
  }
  const CandidateResult& candidate(const std::string& name) {
    for (const auto& c : run_.result.candidates)
      if (c.name == name) return c;
    throw std::runtime_error("no candidate " + name);
  }
  static fs::path out_;
  static SyntheticCase case_;
  static VerifyRun run_;
};
fs::path VerifySynthetic::out_;
SyntheticCase VerifySynthetic::case_;
VerifyRun VerifySynthetic::run_;

TEST_F(VerifySynthetic, RigidCandidateIsAcceptedAndSelected) {
  const auto& rigid = candidate("rigid");
  EXPECT_TRUE(rigid.accepted) << rigid.reject_reason.value_or("");
  EXPECT_LT(rigid.e_mean, 2.0);
  ASSERT_TRUE(run_.result.selected.has_value());
  EXPECT_EQ(*run_.result.selected, "rigid");
}

TEST_F(VerifySynthetic, RecoveredMotionMatchesTheTruth) {
  // Tolerances for a 12 cm box at 0.62 m seen at 320x240 through mp4 compression: rotation
  // within 3 deg and the box centre within 15 mm at every frame of the smoothed motion.
  ASSERT_EQ(run_.result.motion.size(), case_.true_dT_camera.size());
  const Pose T_camera_base = case_.T_base_camera.inverse();
  const Eigen::Vector3d centre_camera(0.0, 0.02, 0.62);
  double worst_deg = 0, worst_mm = 0;
  for (size_t t = 0; t < case_.true_dT_camera.size(); ++t) {
    const Pose dT_camera = T_camera_base * run_.result.motion[t].dT_base * case_.T_base_camera;
    worst_deg =
        std::max(worst_deg, rotation_distance(dT_camera, case_.true_dT_camera[t]) * 180 / M_PI);
    worst_mm = std::max(
        worst_mm,
        1000 * (dT_camera * centre_camera - case_.true_dT_camera[t] * centre_camera).norm());
  }
  std::cout << "[synthetic rigid, 50 deg] worst rotation error " << worst_deg
            << " deg, worst centre error " << worst_mm << " mm\n";
  EXPECT_LT(worst_deg, 3.0);
  EXPECT_LT(worst_mm, 15.0);
}

TEST_F(VerifySynthetic, NonRigidCandidateIsRejected) {
  const auto& nonrigid = candidate("nonrigid");
  EXPECT_FALSE(nonrigid.accepted);
  std::cout << "[nonrigid] " << nonrigid.reject_reason.value_or("") << "\n";
}

TEST_F(VerifySynthetic, LongOcclusionIsRejectedByLInvalid) {
  const auto& occluded = candidate("occluded");
  EXPECT_FALSE(occluded.accepted);
  EXPECT_GE(occluded.L_invalid, 10);
  ASSERT_TRUE(occluded.reject_reason.has_value());
  EXPECT_NE(occluded.reject_reason->find("L_invalid"), std::string::npos)
      << *occluded.reject_reason;
}

TEST_F(VerifySynthetic, RansacShortcutsNeverChangeAVerdict) {
  // The same tracked frames of all three candidates (two corrupted: there the warm start fails
  // and RANSAC runs on most frames) verified four ways: the default (p3p, warm start, early
  // exit once a valid frame is ruled out), p3p without the early exit, p3p with neither
  // shortcut (full adaptive RANSAC on every frame), and cv::solvePnPRansac. Every candidate's
  // verdict is the same, every frame's validity too on the rigid one (stated tolerance: none;
  // corrupted ones: at most 4 frames), and an accepted
  // candidate's e_mean within 0.01 px (the same inliers refined the same way).
  const SceneBundle scene = read_scene_bundle(case_.scene_dir);
  const Config config;
  const VerifyParams defaults = VerifyParams::from_config(config);
  VerifyParams no_exit = defaults;
  no_exit.ransac_early_exit = false;
  VerifyParams full = no_exit;
  full.warm_start = false;
  VerifyParams opencv = defaults;
  opencv.ransac_solver = RansacSolver::opencv_epnp;
  int corrupted_invalid_frames = 0;
  for (const auto& c : list_candidates(case_.candidates_dir)) {
    VideoSource video(c, {scene.rgb.cols, scene.rgb.rows}, FitMode::none);
    const Tracks tracks =
        track_candidate(scene.rgb, run_.result.anchors, video, TrackingParams::from_config(config));
    const auto reference =
        verify_candidate(c.name, run_.result.anchors, tracks, scene.intrinsics, defaults);
    EXPECT_EQ(reference.accepted, candidate(c.name).accepted) << c.name;  // as run_verify
    if (c.name != "rigid")
      for (const auto& f : reference.frames) corrupted_invalid_frames += f.valid ? 0 : 1;
    for (const VerifyParams* other : {&no_exit, &full, &opencv}) {
      const auto result =
          verify_candidate(c.name, run_.result.anchors, tracks, scene.intrinsics, *other);
      EXPECT_EQ(result.accepted, reference.accepted) << c.name;
      // (A corrupted candidate's consensus may fall on another part: e_mean is not compared.)
      if (reference.accepted) {
        EXPECT_NEAR(result.e_mean, reference.e_mean, 0.01) << c.name;
      }
      ASSERT_EQ(result.frames.size(), reference.frames.size()) << c.name;
      // On a corrupted candidate two RANSAC paths may settle on consensus sets of different
      // parts, and then on different sides of the ambiguity rule: a few frames may differ.
      int differing = 0;
      for (size_t t = 0; t < result.frames.size(); ++t)
        differing += result.frames[t].valid != reference.frames[t].valid ? 1 : 0;
      EXPECT_LE(differing, c.name == "rigid" ? 0 : 4) << c.name;
    }
  }
  EXPECT_GT(corrupted_invalid_frames, 10);  // the shortcuts were exercised on failing frames
}

TEST_F(VerifySynthetic, OutputsAreWritten) {
  for (const char* f : {"result.json", "anchors.json", "anchors_overlay.png", "config.yaml",
                        "overlays/rigid.mp4", "overlays/nonrigid.mp4"})
    EXPECT_TRUE(fs::exists(out_ / "verify" / f)) << f;
}

}  // namespace
}  // namespace gv2r::core
