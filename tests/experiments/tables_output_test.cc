#include "experiments/tables_output.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "core/common/error.hpp"
#include "experiments/runner.hpp"
#include "test_support.hpp"

namespace gv2r::exp {
namespace {

namespace fs = std::filesystem;

TEST(TablesOutput, RegeneratedFromTrialsCsvAlone) {
  const MethodRegistry registry = testing::fake_registry();
  const auto definition = testing::small_definition(registry);
  const fs::path out = testing::fresh_dir("tables_regenerate");
  std::ostringstream log;
  RunOptions options;
  options.out_dir = out;
  options.progress = ProgressStyle::none;
  options.log = &log;
  options.base_config.set("experiments.gnuplot=\"\"");
  run_experiment(definition, registry, options);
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
  const ChartOptions options = chart_options_from_config(config);
  EXPECT_EQ(options.gnuplot, "gnuplot");
  EXPECT_EQ(options.width_px, 800);
  EXPECT_EQ(options.height_px, 540);
  config.set("experiments.gnuplot=");
  EXPECT_EQ(chart_options_from_config(config).gnuplot, "");
  config.set("experiments.chart_height_px=0");
  EXPECT_THROW(chart_options_from_config(config), core::InputError);
}

}  // namespace
}  // namespace gv2r::exp
