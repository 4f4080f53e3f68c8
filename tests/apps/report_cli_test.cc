// `genvid2robot report` and the reports `run` and `experiment` write: refused on a folder that is
// neither a trial nor an experiment (exit 2), and a small twin trial's report and a dry-run
// experiment's report rendered by headless Chromium (installed by scripts/install-deps.sh): a
// non-blank screenshot and every figure element in the DOM.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <string>

#include "experiments/report/execution_film.hpp"
#include "tests/fixtures/cli.hpp"

namespace gv2r {
namespace {
namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::path(GV2R_TEST_OUTPUT_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(ReportCli, NotATrialFolderIsExit2) {
  const fs::path dir = fresh("report_cli_empty");
  const auto r = fixtures::run_cli("report '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output();
  EXPECT_NE(
      r.err.find(dir.string() + ": not a trial folder (no trial.json) nor an experiment folder (no "
                                "trials.csv and definition.yaml)"),
      std::string::npos)
      << r.err;
  // trials.csv without its definition: an experiment folder that lacks definition.yaml.
  std::ofstream(dir / "trials.csv") << "variant\n";
  const auto half = fixtures::run_cli("report '" + dir.string() + "'");
  EXPECT_EQ(half.exit_code, 2) << half.output();
  EXPECT_NE(half.err.find((dir / "definition.yaml").string() + ": missing"), std::string::npos)
      << half.err;
  const auto missing = fixtures::run_cli("report");
  EXPECT_EQ(missing.exit_code, 2) << missing.output();
}

// The first of `names` found on PATH (empty when none).
std::string find_program(std::initializer_list<const char*> names) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (const char* name : names) {
    size_t start = 0;
    while (start <= dirs.size()) {
      const size_t end = std::min(dirs.find(':', start), dirs.size());
      const fs::path candidate = fs::path(dirs.substr(start, end - start)) / name;
      if (!candidate.parent_path().empty() && fs::exists(candidate)) return candidate.string();
      start = end + 1;
    }
  }
  return "";
}

int run_shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
}

// Renders `html` with headless Chromium: checks that its screenshot (1200 x `height`) is not
// blank and returns the DOM after rendering.
std::string render_in_chromium(const std::string& chromium, const fs::path& html,
                               const fs::path& dir, int height) {
  const std::string flags =
      " --headless --no-sandbox --disable-gpu --no-first-run "
      "--hide-scrollbars --user-data-dir='" +
      (dir / "profile").string() + "' ";
  const fs::path png = dir / "screenshot.png";
  const std::string url = "'file://" + fs::absolute(html).string() + "'";
  EXPECT_EQ(
      run_shell("timeout 60 '" + chromium + "'" + flags + "--screenshot='" + png.string() +
                "' --window-size=1200," + std::to_string(height) + " " + url + " >/dev/null 2>&1"),
      0);
  const cv::Mat shot = cv::imread(png.string(), cv::IMREAD_COLOR);
  EXPECT_FALSE(shot.empty()) << png;
  if (shot.empty()) return "";
  EXPECT_EQ(shot.cols, 1200);
  cv::Mat grey;
  cv::cvtColor(shot, grey, cv::COLOR_BGR2GRAY);
  double lo = 0, hi = 0;
  cv::minMaxLoc(grey, &lo, &hi);
  EXPECT_GT(hi - lo, 100) << "the screenshot is blank";
  cv::Scalar mean, stddev;
  cv::meanStdDev(grey, mean, stddev);
  EXPECT_GT(stddev[0], 10.0) << "the screenshot is nearly a single colour";
  const fs::path dom = dir / "dom.html";
  EXPECT_EQ(run_shell("timeout 60 '" + chromium + "'" + flags + "--dump-dom " + url + " >'" +
                      dom.string() + "' 2>/dev/null"),
            0);
  return fixtures::read_whole_file(dom);
}

// The rendered <svg id="`id`..."> holds more than `min_size` characters of drawing.
void expect_figure(const std::string& dom, const std::string& id, size_t min_size = 1000) {
  const bool prefix = id.back() == '-';
  const size_t at = dom.find("id=\"" + id + (prefix ? "" : "\""));
  ASSERT_NE(at, std::string::npos) << id << " missing from the rendered page";
  const size_t end = dom.find("</svg>", at);
  ASSERT_NE(end, std::string::npos) << id;
  EXPECT_GT(end - at, min_size) << id << " is nearly empty";
}

// The twin trial of the CI tests (320x240, 40 frames, the paper's verification rules).
const char* kSmallTrial =
    "run --task lifting --backend sim --seed 2 --set sim.image_width=320 --set "
    "sim.image_height=240 --set videogen.frames=40 --set run.candidates_per_batch=3 --set "
    "run.candidate_budget=3 --set verify.pose_gate=false";

TEST(ReportCli, TrialReportRendersInHeadlessChromium) {
  const std::string chromium = find_program({"chromium", "chromium-browser"});
  ASSERT_FALSE(chromium.empty())
      << "chromium is not installed: run scripts/install-deps.sh (it installs the Debian "
         "packages chromium and fonts-dejavu-core this test renders the report with)";
  const fs::path dir = fresh("report_cli_trial");
  const fs::path trial = dir / "trial";
  const auto run = fixtures::run_cli(std::string(kSmallTrial) + " --out '" + trial.string() + "'");
  ASSERT_TRUE(run.exit_code == 0 || run.exit_code == 3) << run.output();
  // run writes the report itself and prints its path last.
  const std::string last = run.out.substr(run.out.rfind('\n', run.out.size() - 2) + 1);
  EXPECT_EQ(last, "report: " + (trial / "report.html").string() + "\n") << run.out;
  EXPECT_TRUE(fs::is_regular_file(trial / "report.html"));

  const fs::path html = dir / "report.html";
  const auto report =
      fixtures::run_cli("report '" + trial.string() + "' --out '" + html.string() + "'");
  ASSERT_EQ(report.exit_code, 0) << report.output();
  EXPECT_EQ(report.out, "report: " + html.string() + "\n");

  const std::string text = render_in_chromium(chromium, html, dir, 3000);
  // (fig-error-<c>, fig-inliers-<c>: the first estimated candidate's)
  for (const std::string id :
       {"fig-observation", "fig-timings", "fig-rvalid", "fig-error-", "fig-inliers-"})
    expect_figure(text, id);
  const size_t sheet = text.find("id=\"fig-candidates\"");
  ASSERT_NE(sheet, std::string::npos);
  EXPECT_NE(text.find("class=\"card", sheet), std::string::npos);
  EXPECT_NE(text.find("<img alt=", sheet), std::string::npos) << "no candidate thumbnail";
  EXPECT_NE(text.find("data:image/png;base64,"), std::string::npos);
  ASSERT_NE(text.find("id=\"summary\""), std::string::npos);
  EXPECT_EQ(text.find("<script"), std::string::npos);
  // Every figure the trial has data for, or the note that says why not.
  const bool executed = text.find("id=\"fig-tcp\"") != std::string::npos;
  EXPECT_TRUE(executed || text.find("No executed TCP motion") != std::string::npos);
  if (executed) {
    for (const std::string id : {"fig-joint-1", "fig-joint-7", "fig-depth",
                                 "fig-motion-translation", "fig-motion-rotation"})
      EXPECT_NE(text.find("id=\"" + id + "\""), std::string::npos) << id;
    // The execution as filmed, by the camera and by the twin's third-person camera.
    for (const std::string id : {"fig-film-execution", "fig-film-witness"}) {
      const size_t film = text.find("id=\"" + id + "\"");
      ASSERT_NE(film, std::string::npos) << id;
      const size_t film_end = text.find("</div>", film);
      int images = 0;
      for (size_t at = text.find("<img", film); at < film_end; at = text.find("<img", at + 1))
        ++images;
      EXPECT_EQ(images, exp::kFilmFrames) << id;
    }
  }
}

// A dry-run experiment (method null_method: every trial not_run) writes its report; rendered, it
// shows the tables, the success charts (0 % bars) and the outcome classes.
TEST(ReportCli, ExperimentReportRendersInHeadlessChromium) {
  const std::string chromium = find_program({"chromium", "chromium-browser"});
  ASSERT_FALSE(chromium.empty()) << "chromium is not installed: run scripts/install-deps.sh";
  const fs::path dir = fresh("report_cli_experiment");
  std::ofstream(dir / "dry.yaml") << "name: dry\n"
                                     "description: a dry run\n"
                                     "tasks: [pouring, lifting]\n"
                                     "trials_per_task: 2\n"
                                     "variants:\n"
                                     "  - {name: genvid2robot, method: null_method}\n"
                                     "  - {name: unfiltered, method: null_method,\n"
                                     "     overrides: {verify.filter: false}}\n"
                                     "tables:\n"
                                     "  - {name: success, rows: variant, columns: task}\n"
                                     "  - {name: outcomes, rows: failure, columns: variant}\n";
  const fs::path run = dir / "run";
  const auto experiment =
      fixtures::run_cli("experiment '" + (dir / "dry.yaml").string() + "' --out '" + run.string() +
                        "' -q --set 'experiments.gnuplot=\"\"'");
  ASSERT_EQ(experiment.exit_code, 0) << experiment.output();
  ASSERT_TRUE(fs::is_regular_file(run / "report.html"));
  const auto report = fixtures::run_cli("report '" + run.string() + "'");
  ASSERT_EQ(report.exit_code, 0) << report.output();
  EXPECT_EQ(report.out, "report: " + (run / "report.html").string() + "\n");

  const std::string text = render_in_chromium(chromium, run / "report.html", dir, 2400);
  for (const std::string id : {"fig-success-methods", "fig-success-success", "fig-failures"})
    expect_figure(text, id);
  for (const std::string id : {"table-success", "table-outcomes", "trials", "variants"})
    EXPECT_NE(text.find("id=\"" + id + "\""), std::string::npos) << id;
  EXPECT_NE(text.find(">0/2<"), std::string::npos) << "n/N labels";
  EXPECT_NE(text.find("8 of 8 planned trials ran (0 succeeded)"), std::string::npos);
  EXPECT_NE(text.find("no trial folder trials/genvid2robot/pouring-fixed-000"), std::string::npos);
  EXPECT_EQ(text.find("<script"), std::string::npos);
}

// `experiment --trial-reports` on one small twin trial: the trial's report is written in its
// folder and the experiment report links to it (relative).
TEST(ReportCli, ExperimentWritesAndLinksTheTrialReports) {
  const fs::path dir = fresh("report_cli_experiment_trials");
  std::ofstream(dir / "one.yaml") << "name: one\n"
                                     "tasks: [lifting]\n"
                                     "trials_per_task: 1\n"
                                     "variants:\n"
                                     "  - {name: genvid2robot, method: genvid2robot}\n";
  const std::string small =
      " --set sim.image_width=320 --set sim.image_height=240 --set videogen.frames=40 --set "
      "run.candidates_per_batch=3 --set run.candidate_budget=3 --set verify.pose_gate=false";
  const fs::path run = dir / "run";
  const auto experiment =
      fixtures::run_cli("experiment '" + (dir / "one.yaml").string() + "' --out '" + run.string() +
                        "' -q --trial-reports --set 'experiments.gnuplot=\"\"'" + small);
  ASSERT_EQ(experiment.exit_code, 0) << experiment.output();
  const fs::path trial_report =
      run / "trials" / "genvid2robot" / "lifting-fixed-000" / "report.html";
  ASSERT_TRUE(fs::is_regular_file(trial_report));
  EXPECT_NE(fixtures::read_whole_file(trial_report).find("id=\"summary\""), std::string::npos);
  const std::string page = fixtures::read_whole_file(run / "report.html");
  EXPECT_NE(page.find("<a href=\"trials/genvid2robot/lifting-fixed-000/report.html\">"),
            std::string::npos);
  EXPECT_NE(page.find("1 of 1 planned trials ran"), std::string::npos);
}

}  // namespace
}  // namespace gv2r
