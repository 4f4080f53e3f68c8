// Pouring with the tracking ORACLE (sim/evaluation/oracle_tracks.hpp): every stage after
// tracking -- verification, the side grasp from the robot's side, TCP induction, IK over a
// tilt past 90 degrees, execution with depth compensation and the physics task check -- on
// the anchors' true tracks, i.e. without the tracker's errors (the end-to-end pouring trial on
// the built-in tracker is SimTrial.PouringSucceedsEndToEnd). The pipeline reads the oracle's
// tracks only through the external-tracks reader; success is the spheres' physics state.
// Measured with `sim oracle-tracks` at 480x360: seeds 1-7 pour (12 of 12 spheres at seed 1).

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "core/anchors/anchor_sampler.hpp"
#include "core/io/json_file.hpp"
#include "core/pipeline/motion_estimator.hpp"
#include "core/tracking/external_tracks.hpp"
#include "sim/evaluation/oracle_tracks.hpp"
#include "sim/trial/sim_trial.hpp"
#include "sim/twin/twin.hpp"
#include "sim/videogen/video_generator.hpp"
#include "tests/sim/twin_fixture.hpp"

namespace gv2r::sim {
namespace {
namespace fs = std::filesystem;

TEST(PouringOracleTrial, TheCupIsTiltedPastNinetyDegreesAndTheSpheresLandInTheBowl) {
  // 480x360 (at 320x240 the cup holds 2 anchors) and the default 60 frames.
  core::Config config;
  for (const char* s : {"sim.image_width=480", "sim.image_height=360"}) config.set(s);
  const std::uint64_t seed = 1;
  const fs::path out = testing::fresh_output_dir("pouring_oracle_trial");

  // The trial's own scene (same task, seed and configuration), for the oracle's inputs.
  auto twin = std::make_shared<Twin>(
      TwinOptions::from_config(config, "pouring", LayoutLevel::kFixed, seed));
  const core::SceneBundle observation = twin->observation();
  const core::AnchorSet anchors =
      core::sample_anchors(observation, core::AnchorParams::from_config(config));
  ASSERT_GE(anchors.size(), 4u);
  SimVideoGenerator generator(twin, VideoGenOptions::from_config(config), out / "generated");
  const fs::path candidates = out / "oracle";
  fs::create_directories(candidates);
  // The clean ones of the first six candidates, as `sim oracle-tracks --clean-only` writes
  // them.
  int clean = 0;
  for (const core::CandidateVideo& video : generator.draw(6)) {
    const nlohmann::json gt = read_ground_truth(generator.ground_truth_dir(), video.name);
    if (!gt["clean"].get<bool>()) continue;
    ++clean;
    const core::Tracks tracks = oracle_tracks(gt, anchors, observation.intrinsics);
    core::write_external_tracks(
        {candidates / (video.name + ".tracks.npy"), candidates / (video.name + ".visibility.npy")},
        tracks);
    fs::copy_file(video.video, candidates / video.video.filename());
  }
  ASSERT_GE(clean, 1);

  core::Config trial_config = config;
  trial_config.set("tracking.tracker=external");
  const auto chain =
      core::KinematicChain::from_urdf_file(core::KinematicChain::default_urdf_path());
  const auto gripper =
      core::GripperModel::from_urdf_file(core::KinematicChain::default_urdf_path());
  auto estimator = core::make_rigid_verification_estimator();
  SimTrialRequest request;
  request.task = "pouring";
  request.seed = seed;
  request.out_dir = out / "trial";
  request.candidates_dir = candidates;
  request.write_execution_video = false;
  const SimTrialOutcome o = run_sim_trial(request, trial_config, *estimator, chain, gripper);
  const auto& j = o.trial_json;

  // The pipeline sampled the same anchors from its own observation of the same scene.
  const core::AnchorSet used =
      core::read_anchors_json(out / "trial" / "verify" / "batch0" / "anchors.json");
  ASSERT_EQ(used.size(), anchors.size());
  for (size_t k = 0; k < used.size(); ++k) EXPECT_LT((used[k].uv - anchors[k].uv).norm(), 1e-9);

  const auto T = core::read_json_file(out / "trial" / "plan.json")["grasp"]["T_base_tcp"];
  std::printf("[pouring oracle seed 1] %s; failure %s; grasp approach (%.2f, %.2f, %.2f)\n",
              j["task_check"].dump().c_str(), j["failure"].dump().c_str(), T[2].get<double>(),
              T[6].get<double>(), T[10].get<double>());
  ASSERT_TRUE(o.result.success) << j.dump();
  EXPECT_GE(j["task_check"]["metrics"]["spheres_in_bowl"].get<int>(),
            j["task_check"]["metrics"]["needed"].get<int>());
  // The selected motion tilts the cup past 90 degrees (the script's 100-125).
  const nlohmann::json gt =
      read_ground_truth(generator.ground_truth_dir(), j["selected"].get<std::string>());
  EXPECT_GT(gt["script"]["tilt_rad"].get<double>(), 100.0 * M_PI / 180.0 - 1e-9);
}

}  // namespace
}  // namespace gv2r::sim
