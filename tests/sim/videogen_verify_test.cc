// The rigid-geometric verification on the stand-in's videos: a candidate with strong non-rigid
// deformation is rejected while a clean one of the same scene and motion is accepted and selected;
// with the filter off the corrupted one is accepted too. The pipeline side sees only the
// observation bundle and the mp4 files.

#include <gtest/gtest.h>

#include <iostream>

#include "core/io/scene_bundle.hpp"
#include "core/pipeline/verify_run.hpp"
#include "sim/twin/twin.hpp"
#include "sim/videogen/video_generator.hpp"
#include "tests/sim/twin_fixture.hpp"
#include "tests/sim/videogen_test_support.hpp"

namespace gv2r::sim {
namespace {
namespace fs = std::filesystem;

const core::CandidateResult& find(const core::VerificationResult& result, const std::string& name) {
  for (const auto& c : result.candidates)
    if (c.name == name) return c;
  throw std::runtime_error("no candidate " + name);
}

// Renders one candidate per entry of `artifacts` (name -> its forced artifacts; the same
// generator seed, so the same motion script) into <out>/candidates/<name>.mp4 and returns that
// folder.
fs::path write_candidates(
    const std::shared_ptr<Twin>& twin, const core::Config& config, const fs::path& out,
    const std::vector<std::pair<std::string, std::vector<Artifact>>>& artifacts) {
  const fs::path candidates = out / "candidates";
  fs::create_directories(candidates);
  for (const auto& [name, forced] : artifacts) {
    VideoGenOptions options = VideoGenOptions::from_config(config);
    options.forced_artifacts = forced;
    SimVideoGenerator generator(twin, options, out / name);
    fs::copy_file(generator.draw(1).front().video, candidates / (name + ".mp4"));
  }
  return candidates;
}

core::VerifyRun verify_without_overlays(const core::SceneBundle& observation,
                                        const fs::path& candidates, const core::Config& config) {
  core::VerifyRunOptions run_options;
  run_options.write_overlays = false;
  return core::run_verify(observation, candidates, config, run_options);
}

TEST(VideoGenVerify, StrongNonRigidIsRejectedACleanCandidateOfTheSameSceneAccepted) {
  // The defaults at the twin's 640x480. With the paper's rules alone (verify.pose_gate=false)
  // at 320x240, this warp of the lid's 12 anchors is accepted: every visible anchor follows it
  // and a rigid pose fits them within 1.6 px (r_valid 0.83); the conditioning rule refuses it
  // (its pose spread grows with the residuals) where the reprojection error does not.
  core::Config config;
  config.set("videogen.frames=24");
  auto twin =
      std::make_shared<Twin>(TwinOptions::from_config(config, "lifting", LayoutLevel::kFixed, 1));
  const core::SceneBundle observation = twin->observation();
  const fs::path candidates = write_candidates(
      twin, config, testing::fresh_output_dir("videogen_verify"),
      {{"clean", {}}, {"nonrigid", {testing::artifact(ArtifactKind::kNonRigid, 1.0, 1, 23)}}});
  const core::VerifyRun run = verify_without_overlays(observation, candidates, config);
  const auto& clean = find(run.result, "clean");
  const auto& nonrigid = find(run.result, "nonrigid");
  std::cout << "[videogen verify] clean: e_mean " << clean.e_mean << " px, e_max " << clean.e_max
            << " px, r_valid " << clean.r_valid << "; nonrigid: e_mean " << nonrigid.e_mean
            << " px, e_max " << nonrigid.e_max << " px, r_valid " << nonrigid.r_valid << " ("
            << nonrigid.reject_reason.value_or("accepted") << ")\n";
  EXPECT_TRUE(clean.accepted) << clean.reject_reason.value_or("");
  EXPECT_FALSE(nonrigid.accepted);
  ASSERT_TRUE(run.result.selected.has_value());
  EXPECT_EQ(*run.result.selected, "clean");

  core::Config unfiltered = config;
  unfiltered.set("verify.filter=false");
  const core::VerifyRun off = verify_without_overlays(observation, candidates, unfiltered);
  EXPECT_TRUE(find(off.result, "nonrigid").accepted);
}

// The selection among accepted candidates: a clean candidate and one of the same motion script
// with the stand-in's scale artifact (the object's image grows and shrinks about its centre,
// which a 2-D tracker follows and a rigid motion can partly explain by depth). At the twin's
// 640x480 with the default rules, the clean candidate must be selected, and the scaled one,
// when accepted at all, must score worse (a higher C_n).
TEST(VideoGenVerify, ACleanCandidateIsSelectedOverAScaleArtifactOfTheSameMotion) {
  core::Config config;
  config.set("videogen.frames=40");
  auto twin =
      std::make_shared<Twin>(TwinOptions::from_config(config, "lifting", LayoutLevel::kFixed, 1));
  const fs::path candidates = write_candidates(
      twin, config, testing::fresh_output_dir("videogen_verify_scale"),
      {{"clean", {}}, {"scaled", {testing::artifact(ArtifactKind::kScale, 1.0, 1, 39)}}});
  const core::VerifyRun run = verify_without_overlays(twin->observation(), candidates, config);
  const auto& clean = find(run.result, "clean");
  const auto& scaled = find(run.result, "scaled");
  std::cout << "[videogen verify] clean: score " << clean.score << " r_valid " << clean.r_valid
            << "; scaled: " << (scaled.accepted ? "accepted" : "rejected") << " score "
            << scaled.score << " r_valid " << scaled.r_valid << "\n";
  ASSERT_TRUE(clean.accepted) << clean.reject_reason.value_or("");
  ASSERT_TRUE(run.result.selected.has_value());
  EXPECT_EQ(*run.result.selected, "clean");
  if (scaled.accepted) {
    EXPECT_GT(scaled.score, clean.score);  // C_n: lower is better
  }
}

// A teleport: the lid jumps 8.6 cm sideways between two frames and is rigid on both sides, so
// every frame's PnP fits (the frame of the jump itself may be lost). The motion-continuity
// rule refuses it (the step is over 100x its neighbours'); without that rule the gate accepts
// it.
TEST(VideoGenVerify, ATeleportIsRejectedByTheContinuityRuleAndAcceptedWithoutIt) {
  core::Config config;
  config.set("videogen.frames=40");
  auto twin =
      std::make_shared<Twin>(TwinOptions::from_config(config, "lifting", LayoutLevel::kFixed, 1));
  const fs::path candidates =
      write_candidates(twin, config, testing::fresh_output_dir("videogen_verify_teleport"),
                       {{"teleport", {testing::artifact(ArtifactKind::kTeleport, 0.72, 26, 39)}}});
  const core::VerifyRun run = verify_without_overlays(twin->observation(), candidates, config);
  const auto& teleport = find(run.result, "teleport");
  std::cout << "[videogen verify] teleport: " << teleport.reject_reason.value_or("accepted")
            << "\n";
  EXPECT_FALSE(teleport.accepted);
  EXPECT_NE(teleport.reject_reason.value_or("").find("the motion jumps between frames 25 and 2"),
            std::string::npos)
      << teleport.reject_reason.value_or("accepted");

  core::Config without = config;
  without.set("verify.jump_check=false");
  const core::VerifyRun off = verify_without_overlays(twin->observation(), candidates, without);
  EXPECT_TRUE(find(off.result, "teleport").accepted)
      << find(off.result, "teleport").reject_reason.value_or("");
}

}  // namespace
}  // namespace gv2r::sim
