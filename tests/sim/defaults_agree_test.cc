// One source of truth for every parameter: reading the default configuration
// (assets/config/default.yaml) gives exactly the defaults the twin's, the replay's and the
// video stand-in's parameter structs are declared with, so a struct built in code behaves as a
// run on the defaults.

#include <gtest/gtest.h>

#include "core/config/config.hpp"
#include "sim/replay/replay.hpp"
#include "sim/twin/twin_options.hpp"
#include "sim/videogen/motion_script.hpp"
#include "sim/videogen/semantic_oracle.hpp"
#include "sim/videogen/video_generator.hpp"

namespace gv2r::sim {
namespace {

TEST(DefaultsAgree, TheVideoStandInAndReplayStructsAreTheDefaultConfiguration) {
  const core::Config defaults;
  EXPECT_TRUE(MotionScriptOptions::from_config(defaults) == MotionScriptOptions{})
      << "videogen.script";
  const VideoGenOptions videogen = VideoGenOptions::from_config(defaults);
  EXPECT_TRUE(videogen.artifacts == ArtifactSampling{}) << "videogen (artifact sampling)";
  EXPECT_TRUE(videogen.mono_depth == MonoDepthOptions{}) << "videogen.mono_depth";
  EXPECT_TRUE(videogen.imperfections == ImperfectionOptions{}) << "videogen.imperfections";
  EXPECT_TRUE(videogen == VideoGenOptions{}) << "videogen";
  EXPECT_TRUE(OracleScreenOptions::from_config(defaults) == OracleScreenOptions{})
      << "videogen.oracle";
  EXPECT_TRUE(ReplayOptions::from_config(defaults) == ReplayOptions{}) << "sim.replay";
}

TEST(DefaultsAgree, TheTwinOptionsAreTheDefaultConfiguration) {
  // The task, its layout level and seed are arguments, not keys: they are copied over. lifting
  // has no camera mount of its own (sim.camera_mounts), so it sees the default one.
  const TwinOptions twin =
      TwinOptions::from_config(core::Config(), "lifting", LayoutLevel::kMild, 7);
  TwinOptions expected;
  expected.task = "lifting";
  expected.task_params.level = LayoutLevel::kMild;
  expected.task_params.seed = 7;
  EXPECT_TRUE(twin.physics == expected.physics) << "sim (timestep_s, noslip_iterations, impratio)";
  EXPECT_TRUE(twin.camera == expected.camera) << "sim (camera_fy_px, camera_position_m, ...)";
  EXPECT_TRUE(twin.witness == expected.witness) << "sim (witness_*)";
  EXPECT_TRUE(twin.arm == expected.arm) << "sim.arm";
  EXPECT_TRUE(twin.gripper == expected.gripper) << "sim.gripper";
  EXPECT_TRUE(twin.task_params.layout == expected.task_params.layout) << "sim.layout";
  EXPECT_TRUE(twin.task_params.success == expected.task_params.success) << "sim.success";
  EXPECT_TRUE(twin.depth_noise == expected.depth_noise) << "sensor (depth)";
  EXPECT_TRUE(twin.calibration == expected.calibration) << "sensor (calibration)";
  EXPECT_TRUE(twin == expected) << "sim and sensor";
}

}  // namespace
}  // namespace gv2r::sim
