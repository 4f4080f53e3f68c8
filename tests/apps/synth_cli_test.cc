// The `synth --from-scene` command through the real binary: a case verify reads, and one-line
// errors for bad options.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "tests/fixtures/cli.hpp"

namespace {
namespace fs = std::filesystem;

using gv2r::fixtures::run_cli;

fs::path shared_scene() { return fs::path(GV2R_SHARED_DATA_DIR) / "rigvid-wateringcan" / "scene"; }

std::string synth_from_scene(const fs::path& out, const std::string& extra) {
  return "synth --out " + out.string() + " --from-scene " + shared_scene().string() +
         " --width 320 --height 180 --frames 6 " + extra;
}

TEST(SynthCli, FromSceneWritesACaseThatVerifyReads) {
  if (!fs::exists(shared_scene() / "rgb.png"))
    GTEST_SKIP() << "the real frame rigvid-wateringcan/scene is not in GV2R_SHARED_DATA_DIR ("
                 << GV2R_SHARED_DATA_DIR << ")";
  const fs::path out = fs::path(GV2R_TEST_OUTPUT_DIR) / ("synth_cli" + std::to_string(getpid()));
  fs::remove_all(out);
  const auto synth = run_cli(synth_from_scene(out, "--object cloth_patch --motions lift,bend"));
  ASSERT_EQ(synth.exit_code, 0) << synth.output();
  EXPECT_NE(synth.out.find("(320x180)"), std::string::npos) << synth.out;
  EXPECT_TRUE(fs::exists(out / "gt.json"));
  EXPECT_TRUE(fs::exists(out / "candidates" / "lift.mp4"));
  EXPECT_TRUE(fs::exists(out / "candidates" / "bend.mp4"));
  const auto verify = run_cli("verify --scene " + (out / "scene").string() + " --candidates " +
                              (out / "candidates").string() + " --out " +
                              (out / "verify").string() + " --no-overlays");
  EXPECT_TRUE(verify.exit_code == 0 || verify.exit_code == 3) << verify.output();
  EXPECT_TRUE(fs::exists(out / "verify" / "result.json"));
  fs::remove_all(out);
}

TEST(SynthCli, FromSceneBadOptionsExitTwoWithOneLine) {
  if (!fs::exists(shared_scene() / "rgb.png"))
    GTEST_SKIP() << "the real frame rigvid-wateringcan/scene is not in GV2R_SHARED_DATA_DIR ("
                 << GV2R_SHARED_DATA_DIR << ")";
  const fs::path out = fs::path(GV2R_TEST_OUTPUT_DIR) / ("synth_bad" + std::to_string(getpid()));
  for (const auto& [extra, needle] :
       {std::pair<std::string, std::string>{"--object teapot", "teapot"},
        {"--aspect 4x3", "--aspect"},
        {"--framing sideways", "--framing"},
        {"--motions lift,wobble", "wobble"}}) {
    const auto r = run_cli(synth_from_scene(out, extra));
    EXPECT_EQ(r.exit_code, 2) << extra << ": " << r.output();
    EXPECT_NE(r.output().find(needle), std::string::npos) << r.output();
    EXPECT_EQ(std::ranges::count(r.output(), '\n'), 1) << r.output();
  }
  fs::remove_all(out);
}

}  // namespace
