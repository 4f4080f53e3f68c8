// `genvid2robot run` through the real binary: its log (stage lines, -q, log.txt with the
// verbose log) and the trial.json a failed run leaves (the failure and the stage it reached).
// Small scenes (320x240, 40 frames, one batch of 3) so that a trial takes seconds.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/fixtures/cli.hpp"

namespace {
namespace fs = std::filesystem;

using gv2r::fixtures::read_whole_file;
using gv2r::fixtures::run_cli;

const char* const kSmall =
    " --set sim.image_width=320 --set sim.image_height=240 --set videogen.frames=40"
    " --set run.candidates_per_batch=3 --set run.candidate_budget=3 --set verify.pose_gate=false"
    " --no-video";

fs::path fresh(const std::string& name) {
  const fs::path dir =
      fs::path(GV2R_TEST_OUTPUT_DIR) / ("run_cli_" + name + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(RunCli, QuietPrintsTheOutcomeAndReportOnlyAndLogTxtHoldsEveryStageAndFrame) {
  const fs::path out = fresh("quiet");
  const auto r =
      run_cli("run --task lifting --backend sim --seed 1 -q --out '" + out.string() + "'" + kSmall);
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.output();
  EXPECT_EQ(r.err, "");
  // The outcome, then the report's path as the last line.
  EXPECT_EQ(std::ranges::count(r.out, '\n'), 2) << r.out;
  EXPECT_EQ(r.out.rfind("outcome: ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\nreport: " + (out / "report.html").string() + "\n"), std::string::npos)
      << r.out;

  const std::string log = read_whole_file(out / "log.txt");
  std::size_t at = 0;
  for (const std::string line :
       {"] snapshot ...", "] snapshot: 320x240, parts ",
        "] videogen 3 candidates (1-3 of budget 3)",
        "] screen c0: ", "] estimate batch 0: ", "] anchors: ", "] tracking c", "] verification c",
        "] selection: selected ", "] candidates: 3 drawn, "}) {
    const std::size_t found = log.find(line, at);
    EXPECT_NE(found, std::string::npos) << line << " after " << at << " in\n" << log;
    if (found != std::string::npos) at = found;
  }
  EXPECT_NE(log.find(" t=1 "), std::string::npos) << log;  // per-frame detail
  EXPECT_NE(log.find("] outcome: "), std::string::npos) << log;
  // Every candidate's verdict in the summary (in log.txt: -q kept it off the console).
  for (const char* name : {"]   c0: ", "]   c1: ", "]   c2: "})
    EXPECT_NE(log.find(name), std::string::npos) << name << " in\n" << log;

  const auto trial = nlohmann::json::parse(read_whole_file(out / "trial.json"));
  const std::string stage = trial.at("stage").get<std::string>();
  if (trial.at("success").get<bool>())
    EXPECT_EQ(stage, "task_check");
  else
    EXPECT_FALSE(stage.empty()) << trial.dump();
}

TEST(RunCli, ARunThatFailsLateLeavesTrialJsonWithTheFailureAndTheStage) {
  const fs::path out = fresh("broken");
  const fs::path candidates = fresh("broken_candidates");
  fs::create_directories(candidates);
  std::ofstream(candidates / "a.mp4") << "this is not a video";
  const auto r = run_cli("run --task lifting --backend sim --seed 1 --candidates '" +
                         candidates.string() + "' --out '" + out.string() + "'" + kSmall);
  EXPECT_EQ(r.exit_code, 2) << r.output();
  // The stages it went through on stderr, then the one-line error, last.
  EXPECT_NE(r.err.find("] snapshot ..."), std::string::npos) << r.err;
  const std::string tail = r.err.substr(r.err.rfind('\n', r.err.size() - 2) + 1);
  EXPECT_EQ(tail.rfind("genvid2robot: error: ", 0), 0u) << r.err;
  EXPECT_NE(tail.find("a.mp4"), std::string::npos) << r.err;

  ASSERT_TRUE(fs::exists(out / "trial.json")) << r.err;
  const auto trial = nlohmann::json::parse(read_whole_file(out / "trial.json"));
  EXPECT_FALSE(trial.at("success").get<bool>());
  EXPECT_EQ(trial.at("failure"), "error");
  EXPECT_EQ(trial.at("error_kind"), "bad_input");
  EXPECT_NE(trial.at("failure_detail").get<std::string>().find("a.mp4"), std::string::npos)
      << trial.dump();
  const std::string stage = trial.at("stage").get<std::string>();
  EXPECT_EQ(stage, "tracking");  // the video is decoded when it is opened for tracking
  EXPECT_EQ(trial.at("task"), "lifting");
  EXPECT_EQ(trial.at("seed"), 1);
  // log.txt has the stage that failed.
  const std::string log = read_whole_file(out / "log.txt");
  EXPECT_NE(log.find("failed ("), std::string::npos) << log;
  EXPECT_NE(log.find("trial.json: failed at stage " + stage), std::string::npos) << log;
}

}  // namespace
