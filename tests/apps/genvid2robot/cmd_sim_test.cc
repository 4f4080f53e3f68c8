// `genvid2robot sim snapshot|replay|videogen|oracle-tracks` from the command line: outputs, exit
// codes, messages.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>

#include "core/anchors/anchor_sampler.hpp"
#include "core/config/config.hpp"
#include "core/io/json_file.hpp"
#include "core/io/npy.hpp"
#include "core/io/scene_bundle.hpp"
#include "tests/fixtures/cli.hpp"

namespace {

namespace fs = std::filesystem;

using gv2r::fixtures::CliResult;

// Small images and no display: the suite must run headless and fast.
CliResult run(const std::string& arguments) {
  ::unsetenv("DISPLAY");  // inherited by the child process
  return gv2r::fixtures::run_cli(arguments +
                                 " --set sim.image_width=160 --set sim.image_height=120");
}

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::path(GV2R_TEST_OUTPUT_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

TEST(CmdSim, SnapshotWritesABundleTheCoreReads) {
  const fs::path out = fresh("sim_snapshot");
  const CliResult r =
      run("sim snapshot --task lifting --seed 4 --perturb moderate --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output();
  const gv2r::core::SceneBundle bundle = gv2r::core::read_scene_bundle(out);
  EXPECT_EQ(bundle.task, "lifting");
  EXPECT_EQ(bundle.rgb.cols, 160);
  ASSERT_FALSE(bundle.parts.empty());
  EXPECT_EQ(bundle.parts[0].name, "lid");
  EXPECT_TRUE(fs::exists(out / "config.yaml"));
}

TEST(CmdSim, ReplayWritesTheResultAndAVideoAndSaysTheTaskWasNotAchieved) {
  const fs::path out = fresh("sim_replay");
  fs::create_directories(out);
  std::ofstream(out / "joints.json") << R"({"points": [{"t": 0, "q": [0, 0.05, 0, 1.4, 0, 1.7, 0]},
                        {"t": 1, "q": [0.3, 0.05, 0, 1.4, 0, 1.7, 0], "gripper": "close"}]})";
  const CliResult r = run("sim replay --task sweeping --seed 1 --joints " +
                          (out / "joints.json").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output();  // a valid run; the block is not in the zone
  const auto result = gv2r::core::read_json_file(out / "result.json");
  EXPECT_EQ(result["success"], false);
  EXPECT_EQ(result["task"], "sweeping");
  EXPECT_EQ(result["video"], "replay.mp4");
  cv::VideoCapture video((out / "replay.mp4").string());
  ASSERT_TRUE(video.isOpened());
  EXPECT_EQ(static_cast<int>(video.get(cv::CAP_PROP_FRAME_COUNT)),
            result["video_frames"].get<int>());
  EXPECT_GT(result["video_frames"].get<int>(), 20);
}

TEST(CmdSim, VideogenWritesCandidatesGroundTruthMonoDepthAndTheObservation) {
  const fs::path out = fresh("sim_videogen");
  const CliResult r = run("sim videogen --task sweeping --seed 2 --perturb mild --count 2 --out " +
                          out.string() + " --set videogen.frames=8");
  ASSERT_EQ(r.exit_code, 0) << r.output();
  const gv2r::core::SceneBundle bundle = gv2r::core::read_scene_bundle(out / "observation");
  EXPECT_EQ(bundle.task, "sweeping");
  EXPECT_EQ(bundle.rgb.cols, 160);
  for (const std::string name : {"c0", "c1"}) {
    cv::VideoCapture video((out / "candidates" / (name + ".mp4")).string());
    ASSERT_TRUE(video.isOpened()) << name;
    EXPECT_EQ(static_cast<int>(video.get(cv::CAP_PROP_FRAME_COUNT)), 8);
    EXPECT_EQ(static_cast<int>(video.get(cv::CAP_PROP_FRAME_WIDTH)), 160);
    const auto gt = gv2r::core::read_json_file(out / "ground_truth" / (name + ".json"));
    EXPECT_EQ(gt["object"], "brush");
    EXPECT_EQ(gt["motion"].size(), 8u);
    EXPECT_TRUE(fs::exists(out / "mono_depth" / name / "0007.png"));
  }
  EXPECT_FALSE(fs::exists(out / "candidates" / "c2.mp4"));
  EXPECT_TRUE(fs::exists(out / "config.yaml"));
  EXPECT_FALSE(fs::exists(out / "contact_sheets"));
}

TEST(CmdSim, VideogenWritesAContactSheetPerCandidateOnRequest) {
  const fs::path out = fresh("sim_videogen_sheets");
  const CliResult r = run("sim videogen --task lifting --seed 1 --count 2 --contact-sheet --out " +
                          out.string() + " --set videogen.frames=8");
  ASSERT_EQ(r.exit_code, 0) << r.output();
  for (const std::string name : {"c0", "c1"}) {
    const cv::Mat sheet = cv::imread((out / "contact_sheets" / (name + ".png")).string());
    ASSERT_FALSE(sheet.empty()) << name;
    EXPECT_EQ(sheet.cols, 8 * 160) << name;  // kContactSheetFrames thumbnails
  }
}

TEST(CmdSim, OracleTracksWritesTrueTracksBesideTheVideosAndNamesWhatIsMissing) {
  const fs::path out = fresh("sim_oracle");
  CliResult r = run("sim videogen --task delivery --seed 1 --count 3 --out " + out.string() +
                    " --set videogen.frames=8");
  ASSERT_EQ(r.exit_code, 0) << r.output();
  const gv2r::core::SceneBundle bundle = gv2r::core::read_scene_bundle(out / "observation");
  const auto anchors = gv2r::core::sample_anchors(
      bundle, gv2r::core::AnchorParams::from_config(gv2r::core::Config()));
  gv2r::core::write_anchors_json(out / "anchors.json", anchors);
  const std::string common = "sim oracle-tracks --ground-truth " + (out / "ground_truth").string() +
                             " --anchors " + (out / "anchors.json").string() + " --scene " +
                             (out / "observation").string() + " --out " + (out / "oracle").string();
  r = gv2r::fixtures::run_cli(common + " --candidates " + (out / "candidates").string());
  ASSERT_EQ(r.exit_code, 0) << r.output();
  EXPECT_NE(r.output().find("ORACLE"), std::string::npos) << r.output();
  for (const std::string name : {"c0", "c1", "c2"}) {
    const auto tracks = gv2r::core::read_npy(out / "oracle" / (name + ".tracks.npy"));
    const auto visibility = gv2r::core::read_npy(out / "oracle" / (name + ".visibility.npy"));
    const std::vector<int64_t> shape{8, static_cast<int64_t>(anchors.size()), 2};
    EXPECT_EQ(tracks.shape, shape);
    EXPECT_EQ(visibility.shape, std::vector<int64_t>(shape.begin(), shape.end() - 1));
    EXPECT_TRUE(fs::exists(out / "oracle" / (name + ".mp4")));
  }
  // Frame 0 of a candidate is where the anchors are in O0.
  const auto tracks = gv2r::core::read_npy(out / "oracle" / "c0.tracks.npy");
  EXPECT_NEAR(tracks.values[0], anchors[0].uv.x(), 0.5);
  EXPECT_NEAR(tracks.values[1], anchors[0].uv.y(), 0.5);

  // --clean-only writes exactly the candidates whose ground truth says clean.
  r = gv2r::fixtures::run_cli(common + "-clean --clean-only");
  ASSERT_EQ(r.exit_code, 0) << r.output();
  int clean_count = 0;
  for (const std::string name : {"c0", "c1", "c2"}) {
    const bool clean =
        gv2r::core::read_json_file(out / "ground_truth" / (name + ".json")).value("clean", false);
    EXPECT_EQ(fs::exists(out / "oracle-clean" / (name + ".tracks.npy")), clean) << name;
    clean_count += clean;
  }
  EXPECT_GE(clean_count, 1);
  EXPECT_LE(clean_count, 2);  // the seeded artifacts spare some candidates, not all
  fs::remove(out / "candidates" / "c1.mp4");
  r = gv2r::fixtures::run_cli(common + " --candidates " + (out / "candidates").string());
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_NE(r.output().find("no c1.mp4"), std::string::npos) << r.output();
  r = gv2r::fixtures::run_cli("sim oracle-tracks --ground-truth " + (out / "nowhere").string() +
                              " --anchors a.json --scene s --out o");
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_NE(r.output().find("nowhere: not a directory"), std::string::npos) << r.output();
}

TEST(CmdSim, BadInputIsExitTwoWithOneLine) {
  const fs::path out = fresh("sim_bad");
  struct Case {
    std::string arguments, message;
  };
  for (const Case& c : {
           Case{"sim snapshot --task juggling --seed 1 --out " + out.string(),
                "genvid2robot: error: --task juggling: unknown task (pouring, lifting, delivery, "
                "sweeping)"},
           Case{"sim snapshot --task pouring --seed 1 --perturb wild --out " + out.string(),
                "genvid2robot: error: --perturb wild: unknown perturbation level (fixed, mild, "
                "moderate)"},
           Case{"sim replay --task pouring --seed 1 --joints /nonexistent.json --out " +
                    out.string(),
                "genvid2robot: error: /nonexistent.json"},
           Case{"sim snapshot --task pouring --out " + out.string(), "--seed is required"},
           Case{"sim snapshot --task pouring --seed -1 --out " + out.string(),
                "genvid2robot: error: --seed -1: expected a non-negative integer"},
           Case{"sim videogen --task pouring --count 0 --out " + out.string(),
                "genvid2robot: error: --count: must be at least 1 (got 0)"},
           Case{"sim videogen --task pouring --count 1 --out " + out.string() +
                    " --set videogen.frames=2",
                "genvid2robot: error: config videogen.frames: must be at least 8"},
           Case{"sim videogen --task juggling --count 1 --out " + out.string(),
                "genvid2robot: error: --task juggling: unknown task"},
           Case{"sim videogen --task pouring --out " + out.string(), "--count is required"},
           Case{"sim snapshot --task pouring --seed 1 --out " + out.string() +
                    " --set sim.timestep_s=-1",
                "genvid2robot: error: config: key 'sim.timestep_s' must be positive"},
       }) {
    const CliResult r = run(c.arguments);
    EXPECT_EQ(r.exit_code, 2) << c.arguments << "\n" << r.output();
    EXPECT_NE(r.output().find(c.message), std::string::npos) << r.output();
  }
  // A trajectory file with a bad field names it.
  fs::create_directories(out);
  std::ofstream(out / "bad.json") << R"({"points": [{"t": 0, "q": [0, 0, 0]}]})";
  const CliResult r = run("sim replay --task pouring --seed 1 --joints " +
                          (out / "bad.json").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output().find("bad.json: points[0].q: expected an array of 7 joint values (rad)"),
            std::string::npos)
      << r.output();
  EXPECT_EQ(std::ranges::count(r.output(), '\n'), 1) << r.output();
}

}  // namespace
