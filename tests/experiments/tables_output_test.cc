#include "experiments/tables_output.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "core/common/error.hpp"
#include "experiments/runner.hpp"
#include "test_support.hpp"

namespace gv2r::exp {
namespace {

namespace fs = std::filesystem;

// The small definition run with the fake methods into a fresh folder `name`, no charts.
fs::path run_small_experiment(const std::string& name, std::ostringstream& log) {
  const MethodRegistry registry = testing::fake_registry();
  const auto definition = testing::small_definition(registry);
  const fs::path out = testing::fresh_dir(name);
  RunOptions options;
  options.out_dir = out;
  options.progress = ProgressStyle::none;
  options.log = &log;
  options.base_config.set("experiments.gnuplot=\"\"");
  run_experiment(definition, registry, options);
  return out;
}

TEST(TablesOutput, RegeneratedFromTrialsCsvAlone) {
  std::ostringstream log;
  const fs::path out = run_small_experiment("tables_regenerate", log);
  const std::string success = testing::read_text(out / "success.md");
  fs::remove(out / "success.md");
  fs::remove(out / "failures.tex");
  const ChartOptions no_chart{"", 100, 100};
  const auto written = regenerate_tables(out, "", no_chart, log);
  EXPECT_EQ(testing::read_text(out / "success.md"), success);
  EXPECT_TRUE(fs::exists(out / "failures.tex"));
  EXPECT_EQ(written.size(), 3u * 3u + 1u);  // 3 tables x (md, csv, tex) + tables.md

  // Another layout over the same trials: only the trials it plans are used.
  testing::write_text(out / "other.yaml",
                      "name: other\ntasks: [lifting]\ntrials_per_task: 2\nbase_seed: 100\n"
                      "variants: [{name: good, method: anything}]\n"
                      "tables: [{name: lifting_only, rows: variant, columns: task}]\n");
  regenerate_tables(out, out / "other.yaml", no_chart, log);
  EXPECT_NE(testing::read_text(out / "lifting_only.md").find("| good | 50% (1/2) [9, 91] |"),
            std::string::npos);
  EXPECT_NE(testing::read_text(out / "lifting_only.md").find("2 of 2 planned trials"),
            std::string::npos);
}

TEST(TablesOutput, ARepeatedTrialRowIsCountedOnceOrRefusedWhenItDiffers) {
  std::ostringstream log;
  const fs::path out = run_small_experiment("tables_repeated_row", log);
  const std::string success = testing::read_text(out / "success.md");
  ASSERT_NE(success.find("8 of 8 planned trials"), std::string::npos) << success;

  const std::string csv = testing::read_text(out / "trials.csv");
  const auto second_row = csv.find('\n') + 1;
  const std::string row = csv.substr(second_row, csv.find('\n', second_row) + 1 - second_row);
  testing::write_text(out / "trials.csv", csv + row);
  const ChartOptions no_chart{"", 100, 100};
  std::ostringstream repeated_log;
  regenerate_tables(out, "", no_chart, repeated_log);
  EXPECT_EQ(testing::read_text(out / "success.md"), success);  // still 8 of 8
  EXPECT_NE(repeated_log.str().find("trials.csv repeats 1 trial row(s) with the same result; "
                                    "each trial is counted once"),
            std::string::npos)
      << repeated_log.str();

  // The same trial with another result: which row is right is unknown.
  std::string changed = row;
  std::size_t begin = 0;  // of the 9th cell, candidates_drawn
  for (int comma = 0; comma < 8; ++comma) begin = changed.find(',', begin) + 1;
  const std::size_t end = changed.find(',', begin);
  changed.replace(begin, end - begin,
                  std::to_string(std::stoi(changed.substr(begin, end - begin)) + 1));
  testing::write_text(out / "trials.csv", csv + changed);
  try {
    regenerate_tables(out, "", no_chart, repeated_log);
    FAIL() << "expected InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(" appears twice in " + (out / "trials.csv").string() +
                                         " with different results (column 'candidates_drawn'"),
              std::string::npos)
        << e.what();
  }
}

TEST(TablesOutput, MissingTrialsCsvIsAnInputError) {
  const fs::path dir = testing::fresh_dir("tables_missing");
  std::ostringstream log;
  try {
    regenerate_tables(dir, "", ChartOptions{}, log);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "trials.csv").string() + ": missing (not an experiment output folder)");
  }
}

TEST(TablesOutput, ChartOptionsFromConfig) {
  core::Config config;
  config.set("experiments.chart_width_px=800");
  const ChartOptions options = ChartOptions::from_config(config);
  EXPECT_EQ(options.gnuplot, "gnuplot");
  EXPECT_EQ(options.width_px, 800);
  EXPECT_EQ(options.height_px, 540);
  config.set("experiments.gnuplot=");
  EXPECT_EQ(ChartOptions::from_config(config).gnuplot, "");
  config.set("experiments.chart_height_px=0");
  EXPECT_THROW(ChartOptions::from_config(config), core::InputError);
}

}  // namespace
}  // namespace gv2r::exp
