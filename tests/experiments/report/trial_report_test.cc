// The trial report on folders with pieces missing: it is written with a visible note per
// missing piece and the figures it can draw; a folder without trial.json is refused.

#include "experiments/report/trial_report.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/io/json_file.hpp"
#include "core/verify/verification_result.hpp"
#include "tests/experiments/test_support.hpp"
#include "tests/fixtures/input_error.hpp"
#include "tests/fixtures/motions.hpp"

namespace gv2r::exp {
namespace {
namespace fs = std::filesystem;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// trial.json of a trial that verified c0 (frames 3 and 4 invalid: lost anchors), planned
// nothing and executed nothing; no observation, no plan, no videos.
fs::path partial_trial_folder(const std::string& name) {
  const fs::path dir = testing::fresh_dir(name);
  core::VerificationResult result = fixtures::accepted_lift_and_tilt_result(12, 1.5);
  for (int t : {3, 4}) {
    auto& f = result.candidates[0].frames[static_cast<size_t>(t)];
    f.valid = false;
    f.fault = core::FrameFault::lost_anchors;
    f.inliers = 2;
    f.invalid_reason = "2 visible anchors < 4";
  }
  result.candidates[0].r_valid = 10.0 / 12.0;
  result.candidates[0].e_mean = 1.5;
  core::write_json_file(dir / "verify" / "batch0" / "result.json", core::to_json(result));
  const nlohmann::json trial = {
      {"task", "lifting"},
      {"method", "genvid2robot"},
      {"seed", 7},
      {"perturb", "fixed"},
      {"success", false},
      {"failure", "workspace_limit"},
      {"failure_detail", "the induced trajectory is not IK-feasible"},
      {"candidates_drawn", 2},
      {"selected", "c0"},
      {"candidates",
       {{{"name", "c0"},
         {"screen_pass", true},
         {"screen_reason", ""},
         {"accepted", true},
         {"reject_reason", nullptr},
         {"r_valid", 10.0 / 12.0}},
        {{"name", "c1"}, {"screen_pass", false}, {"screen_reason", "wrong object"}}}},
      {"motion_error", nullptr},
      {"execution_error", nullptr},
      {"task_check", nullptr},
      {"timings_s", {{"video", 1.0}, {"anchors", 0.0}, {"total", 1.2}}}};
  core::write_json_file(dir / "trial.json", trial);
  return dir;
}

TEST(TrialReport, FolderWithMissingPiecesGivesNotesAndTheFiguresItCan) {
  const fs::path dir = partial_trial_folder("report_partial");
  const fs::path path = write_trial_report(dir);
  EXPECT_EQ(path, dir / "report.html");
  const std::string html = testing::read_text(path);
  // What the folder has: the outcome, the verification plots of c0, the r_valid chart.
  EXPECT_NE(html.find("workspace_limit"), std::string::npos);
  EXPECT_NE(html.find("id=\"fig-error-c0\""), std::string::npos);
  EXPECT_NE(html.find("id=\"fig-inliers-c0\""), std::string::npos);
  EXPECT_NE(html.find("id=\"fig-rvalid\""), std::string::npos);
  EXPECT_NE(html.find("id=\"fig-timings\""), std::string::npos);
  EXPECT_NE(html.find("id=\"card-c1\""), std::string::npos);
  EXPECT_NE(html.find("wrong object"), std::string::npos);
  // The invalid frames: listed with their fault and reason, and a gap in the error line.
  EXPECT_NE(html.find("<td>3-4</td><td>2</td><td>lost_anchors</td><td>2 visible anchors &lt; 4"),
            std::string::npos);
  const size_t error_plot = html.find("id=\"fig-error-c0\"");
  const std::string error_svg =
      html.substr(error_plot, html.find("</svg>", error_plot) - error_plot);
  EXPECT_EQ(count(error_svg, "<polyline"), 2) << "frames 0-2 and 5-11 as two runs";
  // What it lacks: a visible note each, never a figure drawn from nothing.
  EXPECT_NE(html.find("No first-frame figure: "), std::string::npos);
  EXPECT_NE(html.find("No thumbnails: videogen/candidates/"), std::string::npos);
  EXPECT_NE(html.find("No recovered object motion: "), std::string::npos);
  EXPECT_NE(html.find("No executed TCP motion: "), std::string::npos);
  EXPECT_NE(html.find("No joint trajectory: plan.json"), std::string::npos);
  EXPECT_NE(html.find("No depth-compensation record: "), std::string::npos);
  EXPECT_EQ(html.find("id=\"fig-observation\""), std::string::npos);
  EXPECT_EQ(html.find("id=\"fig-joint-1\""), std::string::npos);
  // Self-contained: no script, nothing fetched.
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);
}

TEST(TrialReport, OutOptionWritesElsewhere) {
  const fs::path dir = partial_trial_folder("report_out");
  const fs::path out = dir / "elsewhere" / "r.html";
  EXPECT_EQ(write_trial_report(dir, out), out);
  EXPECT_TRUE(fs::is_regular_file(out));
  EXPECT_FALSE(fs::exists(dir / "report.html"));
}

TEST(TrialReport, MistypedFieldsGiveNotesNotCrashes) {
  const fs::path dir = testing::fresh_dir("report_mistyped");
  core::write_json_file(
      dir / "trial.json",
      {{"task", "lifting"},
       {"candidates", {{{"name", 3}, {"screen_pass", "yes"}, {"accepted", 1}}, "c9"}},
       {"selected", 4},
       {"task_check", "fine"},
       {"timings_s", {1, 2}},
       {"execution", {{"control", "garbage"}, {"measurements", {{{"t", "x"}}}}}}});
  core::write_json_file(dir / "plan.json", {{"joint_trajectory", {{"points", 5}}}, {"grasp", 1}});
  const std::string html = testing::read_text(write_trial_report(dir));
  EXPECT_NE(html.find("No executed TCP motion: "), std::string::npos);
  EXPECT_NE(html.find("No timings: "), std::string::npos);
  EXPECT_NE(html.find("No recovered object motion: "), std::string::npos);
  EXPECT_NE(html.find("id=\"fig-depth\""), std::string::npos);  // one sample, its t not a number
}

TEST(TrialReport, FolderWithoutTrialJsonIsRefused) {
  const fs::path dir = testing::fresh_dir("report_not_a_trial");
  core::write_json_file(dir / "result.json", nlohmann::json::object());
  EXPECT_EQ(fixtures::input_error_of([&] { write_trial_report(dir); }),
            dir.string() + ": not a trial folder (no trial.json)");
  core::write_json_file(dir / "trial.json", nlohmann::json::array());
  EXPECT_NE(fixtures::input_error_of([&] {
              write_trial_report(dir);
            }).find("trial.json: not a trial record"),
            std::string::npos);
  EXPECT_NE(
      fixtures::input_error_of([&] { write_trial_report(dir / "absent"); }).find("not a folder"),
      std::string::npos);
}

}  // namespace
}  // namespace gv2r::exp
