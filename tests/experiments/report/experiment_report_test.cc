// The experiment report on a small experiment folder written from known trial records: one HTML
// table per definition table with the cells of the Markdown tables, a success chart per success
// table in the methods' colours with successes/trials on every bar, the outcome classes, links
// to the trial reports that exist and a note for the others; an empty run gives notes.

#include "experiments/report/experiment_report.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/json_file.hpp"
#include "experiments/chart_colours.hpp"
#include "experiments/table_builder.hpp"
#include "experiments/table_render.hpp"
#include "experiments/trial_plan.hpp"
#include "experiments/trials_csv.hpp"
#include "tests/experiments/test_support.hpp"
#include "tests/fixtures/input_error.hpp"

namespace gv2r::exp {
namespace {
namespace fs = std::filesystem;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The text between `open` (its first occurrence) and the next `close`, or empty.
std::string between(const std::string& text, const std::string& open, const std::string& close) {
  const size_t at = text.find(open);
  if (at == std::string::npos) return "";
  const size_t end = text.find(close, at);
  return end == std::string::npos ? "" : text.substr(at, end - at);
}

std::string without_tags(const std::string& markup) {
  std::string text;
  bool in_tag = false;
  for (const char c : markup) {
    if (c == '<') in_tag = true;
    if (!in_tag) text += c;
    if (c == '>') in_tag = false;
  }
  return text;
}

// The rows of <table id="table-<name>"> as cell texts (header cells included).
std::vector<std::vector<std::string>> html_rows(const std::string& html, const std::string& name) {
  const std::string table = between(html, "<table id=\"table-" + name + "\">", "</table>");
  std::vector<std::vector<std::string>> rows;
  for (size_t at = table.find("<tr>"); at != std::string::npos; at = table.find("<tr>", at + 1)) {
    const std::string row = table.substr(at, table.find("</tr>", at) - at);
    std::vector<std::string> cells;
    for (size_t c = row.find("<t", 4); c != std::string::npos; c = row.find("<t", c + 1)) {
      const size_t end = row.find("</t", c);
      cells.push_back(without_tags(row.substr(c, end - c)));
      c = end;
    }
    rows.push_back(cells);
  }
  return rows;
}

// The cells of the Markdown table (the rows after the separator), bold marks removed.
std::vector<std::vector<std::string>> markdown_rows(const std::string& markdown) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(markdown);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("| ", 0) != 0) continue;
    std::vector<std::string> cells;
    for (size_t at = 2; at < line.size();) {
      const size_t end = line.find(" |", at);
      std::string cell = line.substr(at, end - at);
      for (size_t b = cell.find("**"); b != std::string::npos; b = cell.find("**"))
        cell.erase(b, 2);
      cells.push_back(cell);
      at = end + 3;
    }
    rows.push_back(cells);
  }
  return rows;
}

// DIR with definition.yaml and trials.csv of every planned trial of the small definition (fake
// outcomes); good/pouring trial 0 has a trial folder with a report, good/pouring trial 1 one
// with trial.json only, and a dry-run-like folder (log.txt only) for bad/lifting trial 0.
// The small definition with the methods genvid2robot (variant good) and rigvid_style (bad),
// for their fixed colours; the outcomes are fake_good's and fake_bad's.
ExperimentDefinition coloured_definition() {
  std::string yaml = testing::small_definition_yaml();
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"fake_good", "genvid2robot"},
                                 {"fake_bad", "rigvid_style"}})
    yaml.replace(yaml.find(from), from.size(), to);
  return parse_definition(yaml, "small.yaml", DefinitionChecks{nullptr, false});
}

fs::path experiment_folder(const std::string& name) {
  const fs::path dir = testing::fresh_dir(name);
  const ExperimentDefinition definition = coloured_definition();
  testing::write_text(dir / "definition.yaml", definition_to_yaml(definition));
  testing::write_text(dir / "config" / "good.yaml", "verify: {filter: true}\n");
  std::vector<TrialRecord> records;
  for (const PlannedTrial& trial : plan_trials(definition)) {
    TrialSpec spec;
    spec.method = trial.method == "genvid2robot" ? "fake_good" : "fake_bad";
    spec.task = trial.id.task;
    spec.trial_index = trial.id.trial_index;
    spec.seed = trial.seed;
    TrialRecord record = testing::fake_outcome(spec);
    record.variant = trial.id.variant;
    record.method = trial.method;
    record.task = trial.id.task;
    record.perturb = trial.id.perturb;
    record.trial_index = trial.id.trial_index;
    record.seed = trial.seed;
    record.commit = records.empty() ? "aaaaaaaaaaaa" : "bbbbbbbbbbbb";
    records.push_back(record);
  }
  write_trials_csv(dir / "trials.csv", records);
  const nlohmann::json trial = {
      {"task", "pouring"}, {"method", "genvid2robot"}, {"candidates", nlohmann::json::array()}};
  core::write_json_file(dir / "trials/good/pouring-fixed-000/trial.json", trial);
  testing::write_text(dir / "trials/good/pouring-fixed-000/report.html", "<html></html>\n");
  core::write_json_file(dir / "trials/good/pouring-fixed-001/trial.json", trial);
  testing::write_text(dir / "trials/bad/lifting-fixed-000/log.txt", "not run\n");
  return dir;
}

TEST(ExperimentReport, SaysWhichBuildsRanTheTrialsAndWhenTheyAreMixed) {
  const fs::path dir = experiment_folder("experiment_report_commits");
  const std::string html = testing::read_text(write_experiment_report(dir, {}, std::cerr));
  const size_t trials = read_trials_csv(dir / "trials.csv").records.size();
  EXPECT_NE(html.find("trials from 2 builds, so the tables mix them: bbbbbbbbbbbb (" +
                      std::to_string(trials - 1) + " trials); aaaaaaaaaaaa (1 trial)"),
            std::string::npos);
  std::vector<TrialRecord> records = read_trials_csv(dir / "trials.csv").records;
  for (TrialRecord& r : records) r.commit = "cccccccccccc";
  write_trials_csv(dir / "trials.csv", records);
  const std::string one = testing::read_text(write_experiment_report(dir, {}, std::cerr));
  EXPECT_NE(one.find("cccccccccccc (every trial)"), std::string::npos);
  EXPECT_EQ(one.find("builds"), std::string::npos);
}

TEST(ExperimentReport, TablesHoldTheCellsOfTheMarkdownTables) {
  const fs::path dir = experiment_folder("experiment_report_tables");
  std::ostringstream log;
  const fs::path path = write_experiment_report(dir, {}, log);
  EXPECT_EQ(path, dir / "report.html");
  const std::string html = testing::read_text(path);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg")) << "nothing fetched";
  EXPECT_NE(html.find("8 of 8 planned trials ran (4 succeeded)"), std::string::npos);
  EXPECT_NE(html.find("test definition"), std::string::npos);
  EXPECT_NE(html.find("href=\"config/good.yaml\""), std::string::npos);

  const ExperimentDefinition definition = coloured_definition();
  const auto records = read_trials_csv(dir / "trials.csv").records;
  ASSERT_EQ(definition.tables.size(), 3u);
  EXPECT_EQ(count(html, "<table id=\"table-"), 3);
  for (const TableSpec& spec : definition.tables) {
    const auto rows = html_rows(html, spec.name);
    const auto expected =
        markdown_rows(render_markdown(definition, build_table(definition, spec, records)));
    ASSERT_FALSE(rows.empty()) << spec.name;
    EXPECT_EQ(rows, expected) << spec.name;
  }
  // The values themselves: Good 2/2 and 1/2, 3/4 overall; Bad 1/2, 0/2, 1/4.
  const auto success = html_rows(html, "success");
  ASSERT_EQ(success.size(), 3u);
  EXPECT_EQ(success[0], (std::vector<std::string>{"Method", "Pouring", "Lifting", "All"}));
  EXPECT_EQ(success[1], (std::vector<std::string>{"Good", "100% (2/2) [34, 100]",
                                                  "50% (1/2) [9, 91]", "75% (3/4) [30, 95]"}));
  EXPECT_EQ(success[2][2], "0% (0/2) [0, 66]");
  // Bold best: Good in every column.
  const std::string table = between(html, "<table id=\"table-success\">", "</table>");
  EXPECT_EQ(count(table, "<strong>"), 3);
  EXPECT_NE(table.find("<strong>75% (3/4) [30, 95]</strong>"), std::string::npos);
}

TEST(ExperimentReport, ChartsUseTheMethodColoursAndLabelEveryBar) {
  const fs::path dir = experiment_folder("experiment_report_charts");
  std::ostringstream log;
  const std::string html = testing::read_text(write_experiment_report(dir, {}, log));
  const std::string good = "fill=\"" + method_colour("genvid2robot") + "\"";
  const std::string bad = "fill=\"" + method_colour("rigvid_style") + "\"";
  ASSERT_NE(method_colour("genvid2robot"), method_colour("rigvid_style"));
  // The success table's chart: 2 variants x (2 tasks + All); every bar has trials.
  const std::string chart = between(
      html, "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"fig-success-success\"", "</svg>");
  ASSERT_FALSE(chart.empty());
  for (const char* label : {">2/2<", ">1/2<", ">0/2<", ">3/4<", ">1/4<", ">100%<", ">0%<"})
    EXPECT_NE(chart.find(label), std::string::npos) << label;
  EXPECT_EQ(count(chart, ">1/2<"), 2);                          // Good lifting, Bad pouring
  EXPECT_GE(count(chart, good), 4) << "3 bars and the legend";  // in Good's colour
  EXPECT_GE(count(chart, bad), 3) << "2 bars (0 % is a line) and the legend";
  EXPECT_NE(chart.find("stroke=\"" + method_colour("rigvid_style") + "\" stroke-width=\"3\""),
            std::string::npos)
      << "the 0 % bar is a visible marker";
  EXPECT_EQ(count(chart, "stroke=\"#000\" stroke-width=\"1.2\""), 6 * 3) << "interval + caps";
  // Per method, pooled: Good 3/4, Bad 1/4, in the same colours.
  const std::string methods = between(html, "id=\"fig-success-methods\"", "</svg>");
  EXPECT_NE(methods.find(">3/4<"), std::string::npos);
  EXPECT_NE(methods.find(">1/4<"), std::string::npos);
  EXPECT_NE(methods.find(good), std::string::npos);
  EXPECT_NE(methods.find(bad), std::string::npos);
  // The success table has variant and task axes: no separate per-task chart; no chart for the
  // metric and outcome tables.
  EXPECT_EQ(count(html, "<svg xmlns"), 3);
  const std::string failures = between(html, "id=\"fig-failures\"", "</svg>");
  for (auto failure : {core::TrialFailure::none, core::TrialFailure::workspace_limit,
                       core::TrialFailure::no_accepted_candidate})
    EXPECT_NE(failures.find("fill=\"" + failure_class_colour(failure) + "\""), std::string::npos);
  EXPECT_EQ(count(failures, ">n=2<"), 4);
}

TEST(ExperimentReport, LinksTheTrialReportsThatExistAndNotesTheOthers) {
  const fs::path dir = experiment_folder("experiment_report_links");
  std::ostringstream log;
  std::string html = testing::read_text(write_experiment_report(dir, {}, log));
  EXPECT_EQ(count(html, "<a href=\"trials/"), 1);
  EXPECT_NE(html.find("<a href=\"trials/good/pouring-fixed-000/report.html\">"), std::string::npos);
  EXPECT_NE(html.find("no report.html yet (genvid2robot report trials/good/pouring-fixed-001)"),
            std::string::npos);
  EXPECT_NE(html.find("no trial record (trial.json) in trials/bad/lifting-fixed-000"),
            std::string::npos);
  EXPECT_NE(html.find("no trial folder trials/bad/pouring-fixed-000"), std::string::npos);
  EXPECT_NE(html.find("7 of 8 recorded trials have no trial report"), std::string::npos);

  // With the trial reports: the folder with trial.json gets one, and its link.
  html = testing::read_text(write_experiment_report(dir, {{}, true, {}}, log));
  EXPECT_TRUE(fs::is_regular_file(dir / "trials/good/pouring-fixed-001/report.html"));
  EXPECT_EQ(count(html, "<a href=\"trials/"), 2);
  EXPECT_NE(html.find("<a href=\"trials/good/pouring-fixed-001/report.html\">"), std::string::npos);

  // A report written elsewhere links back into DIR.
  const fs::path elsewhere = dir / "pages" / "index.html";
  html = testing::read_text(write_experiment_report(dir, {elsewhere, false, {}}, log));
  EXPECT_NE(html.find("<a href=\"../trials/good/pouring-fixed-000/report.html\">"),
            std::string::npos);
}

TEST(ExperimentReport, NoTrialsYetGivesNotesNotACrash) {
  const MethodRegistry registry = testing::fake_registry();
  const fs::path dir = testing::fresh_dir("experiment_report_empty");
  testing::write_text(dir / "definition.yaml",
                      definition_to_yaml(testing::small_definition(registry)));
  std::ostringstream log;
  std::string html = testing::read_text(write_experiment_report(dir, {}, log));
  EXPECT_NE(html.find("No trials.csv in the folder"), std::string::npos);
  EXPECT_NE(html.find("0 of 8 planned trials ran"), std::string::npos);
  EXPECT_NE(html.find("nothing to chart"), std::string::npos);
  EXPECT_EQ(count(html, "<svg"), 0);
  EXPECT_EQ(count(html, "<table id=\"table-"), 3);
  EXPECT_EQ(count(html, "is in trials.csv yet: every cell is –"), 3);

  testing::write_text(dir / "trials.csv", trials_csv_header());
  html = testing::read_text(write_experiment_report(dir, {}, log));
  EXPECT_EQ(html.find("No trials.csv in the folder"), std::string::npos);
  EXPECT_NE(html.find("No planned trial is recorded in trials.csv yet."), std::string::npos);

  // Without definition.yaml it is not an experiment folder.
  fs::remove(dir / "definition.yaml");
  const std::string error =
      fixtures::input_error_of([&] { write_experiment_report(dir, {}, log); });
  EXPECT_NE(error.find((dir / "definition.yaml").string() + ": missing"), std::string::npos)
      << error;
}

}  // namespace
}  // namespace gv2r::exp
