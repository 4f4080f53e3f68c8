// `config`, `run` and `verify` through the real binary: values are checked before any work.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "tests/fixtures/cli.hpp"

namespace {
namespace fs = std::filesystem;
using gv2r::fixtures::run_cli;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ConfigCli, EveryBadValueIsReportedAtOnceWithExit2) {
  const auto result = run_cli(
      "config --set verify.eps_mean_px=abc --set verify.filter=nope "
      "--set 'sim.camera_position_m=[0.7, 0.1]' --set tracking.tracker=cotracker "
      "--set verify.eps_mean=3");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(result.out.empty()) << result.out;
  const std::string& err = result.err;
  EXPECT_TRUE(contains(err, "verify.eps_mean_px: expected a number, got 'abc'")) << err;
  EXPECT_TRUE(contains(err, "verify.filter: expected a boolean (true | false), got 'nope'"));
  EXPECT_TRUE(contains(err, "sim.camera_position_m: expected a list of 3 numbers"));
  EXPECT_TRUE(contains(err,
                       "tracking.tracker: expected one of lk | dis | external, got "
                       "'cotracker'"));
  EXPECT_TRUE(contains(err, "unknown key 'verify.eps_mean' (did you mean verify.eps_mean_px?)"));
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST(ConfigCli, BadValuesInAConfigFileAreRefused) {
  const fs::path dir = fs::path(GV2R_TEST_OUTPUT_DIR) / "config_cli_file";
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "user.yaml");
    out << "tracking:\n  fit_mode: stretch\nverify:\n  ransac_solver: epnp\n";
  }
  const auto result = run_cli("config --config '" + (dir / "user.yaml").string() + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(contains(result.err,
                       "tracking.fit_mode: expected one of none | resize | crop, got "
                       "'stretch'"))
      << result.err;
  EXPECT_TRUE(contains(result.err, "verify.ransac_solver: expected one of p3p | opencv_epnp"));
}

TEST(ConfigCli, GetPrintsTheResolvedValue) {
  auto result = run_cli("config --get verify.eps_mean_px --set verify.eps_mean_px=4.5");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, "4.5\n");
  result = run_cli("config --get sim.camera_position_m");
  EXPECT_EQ(result.out, "[0.78, -0.34, 0.48]\n");
  result = run_cli("config --get verify.eps_mean");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_TRUE(contains(result.err, "did you mean verify.eps_mean_px?")) << result.err;
}

TEST(ConfigCli, DocPrintsTheCommentKindDefaultAndSource) {
  auto result = run_cli("config --doc verify.eps_mean_px");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out,
            "verify.eps_mean_px (a number, default 5.0): epsilon_mean\n"
            "  source: the paper's value: Eq. candidate_acceptance_set, eps_mean = 5 px\n");
  result = run_cli("config --doc tracking.tracker");
  EXPECT_TRUE(contains(result.out, "(a string, default lk): lk (drift-free template LK)"))
      << result.out;
  result = run_cli("config --doc sim.camera_position_m");
  EXPECT_TRUE(contains(result.out, "a list of 3 numbers, default [0.78, -0.34, 0.48]"));
  EXPECT_TRUE(contains(result.out, "source: the project's own: ")) << result.out;
  EXPECT_TRUE(contains(result.out, "(said of all of sim)")) << result.out;
  result = run_cli("config --doc verify.eta_valid");
  EXPECT_TRUE(contains(result.out, "source: the project's own: the paper names eta_v"))
      << result.out;
}

// `run` and `verify` resolve the configuration first: a bad value costs no rendering,
// decoding or output folder.
TEST(ConfigCli, RunAndVerifyRefuseBadValuesBeforeAnyWork) {
  const fs::path out = fs::path(GV2R_TEST_OUTPUT_DIR) / "config_cli_run";
  fs::remove_all(out);
  const auto run = run_cli("run --task pouring --backend sim --seed 1 --out '" + out.string() +
                           "' --set tracking.tracker=cotracker --set verify.eps_mean_px=abc");
  const auto verify =
      run_cli("verify --scene /nonexistent/scene --candidates /nonexistent/c --out '" +
              out.string() + "' --set verify.filter=nope");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(contains(run.err, "tracking.tracker") && contains(run.err, "verify.eps_mean_px"))
      << run.err;
  EXPECT_EQ(verify.exit_code, 2);
  EXPECT_TRUE(contains(verify.err, "verify.filter: expected a boolean")) << verify.err;
  EXPECT_FALSE(fs::exists(out));  // nothing rendered, decoded or written
}

}  // namespace
