// The semantic screen's columns of trials.csv, written by a real twin experiment: present,
// and each row's counts those of its trial.json (the screen's verdicts against the stand-in's
// ground truth); the screening metrics tabulate them.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/fixtures/cli.hpp"

namespace gv2r {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

// trials.csv as rows of column -> cell (no quoted cells in these trials: no error message).
std::vector<std::map<std::string, std::string>> read_rows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    EXPECT_EQ(cells.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

TEST(ExperimentScreenColumns, EachRowCountsItsTrialsScreenVerdictsAgainstTheGroundTruth) {
  const fs::path dir = fs::path(GV2R_TEST_OUTPUT_DIR) / "experiment_screen_columns";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "screen.yaml")
      << "name: screen\n"
         "tasks: [lifting]\n"
         "trials_per_task: 3\n"
         "variants:\n"
         "  - {name: genvid2robot, method: genvid2robot}\n"
         "tables:\n"
         "  - {name: screening, rows: variant, columns: metric,\n"
         "     metrics: [screen_false_accept_rate, screen_false_reject_rate, "
         "wrong_semantics_selected]}\n";
  // Many wrong-semantics candidates and a screen that errs often, at the CI's size.
  const std::string small =
      " --set sim.image_width=320 --set sim.image_height=240 --set videogen.frames=40"
      " --set run.candidate_budget=4 --set verify.pose_gate=false"
      " --set videogen.artifact_weights.wrong_semantics=6"
      " --set videogen.oracle.false_accept_rate=0.5 --set videogen.oracle.false_reject_rate=0.3";
  const fs::path run = dir / "run";
  const auto experiment =
      fixtures::run_cli("experiment '" + (dir / "screen.yaml").string() + "' --out '" +
                        run.string() + "' -q -j 2 --set 'experiments.gnuplot=\"\"'" + small);
  ASSERT_EQ(experiment.exit_code, 0) << experiment.output();
  const auto rows = read_rows(run / "trials.csv");
  ASSERT_EQ(rows.size(), 3u);
  int wrong_total = 0, false_accepts_total = 0;
  for (const auto& row : rows) {
    for (const char* column : {"screen_rejected", "semantically_wrong", "screen_false_accepts",
                               "screen_false_rejects", "selected_wrong_semantics"})
      ASSERT_EQ(row.count(column), 1u) << column;
    const fs::path trial_json =
        run / "trials" / "genvid2robot" / ("lifting-fixed-00" + row.at("trial")) / "trial.json";
    const nlohmann::json j = nlohmann::json::parse(fixtures::read_whole_file(trial_json));
    const nlohmann::json& candidates = j["candidates"];
    const nlohmann::json& truths = j["evaluation"]["candidates"];
    ASSERT_EQ(candidates.size(), truths.size());
    EXPECT_EQ(std::to_string(candidates.size()), row.at("candidates_drawn"));
    int rejected = 0, wrong = 0, false_accepts = 0, false_rejects = 0;
    std::string selected_wrong;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      ASSERT_EQ(candidates[i]["name"], truths[i]["name"]);
      const bool pass = candidates[i]["screen_pass"].get<bool>();
      const bool is_wrong = truths[i]["wrong_semantics"].get<bool>();
      rejected += !pass;
      wrong += is_wrong;
      false_accepts += is_wrong && pass;
      false_rejects += !is_wrong && !pass;
      if (j["selected"] == candidates[i]["name"]) selected_wrong = is_wrong ? "true" : "false";
    }
    EXPECT_EQ(row.at("screen_rejected"), std::to_string(rejected));
    EXPECT_EQ(row.at("semantically_wrong"), std::to_string(wrong));
    EXPECT_EQ(row.at("screen_false_accepts"), std::to_string(false_accepts));
    EXPECT_EQ(row.at("screen_false_rejects"), std::to_string(false_rejects));
    EXPECT_EQ(row.at("selected_wrong_semantics"), selected_wrong);
    wrong_total += wrong;
    false_accepts_total += false_accepts;
  }
  EXPECT_GT(wrong_total, 0) << "no wrong-semantics candidate drawn: the test shows nothing";
  const std::string table = fixtures::read_whole_file(run / "screening.md");
  EXPECT_NE(table.find("Screen false accepts"), std::string::npos) << table;
  EXPECT_NE(table.find("Screen false rejects"), std::string::npos) << table;
  std::cout << "[screen] " << false_accepts_total << " false accepts of " << wrong_total
            << " wrong candidates\n"
            << table;
}

}  // namespace
}  // namespace gv2r
