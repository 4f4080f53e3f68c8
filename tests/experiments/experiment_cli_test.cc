// The `experiment`, `merge` and `tables` commands of the genvid2robot binary, run as a user
// would, with the built-in dry-run method `null_method`.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>

#include "experiments/trials_csv.hpp"
#include "test_support.hpp"
#include "tests/fixtures/cli.hpp"

namespace gv2r::exp {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::write_text;

using fixtures::CliResult;
using fixtures::run_cli;

const std::string kDryRun =
    "name: dry\n"
    "tasks: [pouring, lifting]\n"
    "trials_per_task: 2\n"
    "base_seed: 5\n"
    "variants:\n"
    "  - {name: a, method: null_method}\n"
    "  - {name: b, method: null_method, overrides: {verify.filter: false}}\n"
    "tables:\n"
    "  - {name: success, rows: variant, columns: task}\n"
    "  - {name: outcomes, rows: failure, columns: variant, total_row: true}\n";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(ExperimentCli, QuietPrintsTheFinalLineOnlyAndLogTxtKeepsTheRun) {
  const fs::path dir = testing::fresh_dir("cli_quiet");
  write_text(dir / "dry.yaml", kDryRun);
  const CliResult result =
      run_cli("experiment '" + (dir / "dry.yaml").string() + "' --out '" + (dir / "run").string() +
                  "' -q --set 'experiments.gnuplot=\"\"'",
              dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");  // no progress lines
  EXPECT_EQ(std::count(result.out.begin(), result.out.end(), '\n'), 1) << result.out;
  EXPECT_EQ(result.out.rfind("dry: 8 trials planned, 0 already done, 8 run", 0), 0u) << result.out;
  const std::string log = read_text(dir / "run" / "log.txt");
  for (const char* line : {"] dry: 8 trials planned, 8 to run on 1 workers",
                           "] tables of 8 trials ...", "] dry: 8 trials planned, 0 already done"})
    EXPECT_NE(log.find(line), std::string::npos) << line << " in\n" << log;
}

TEST(ExperimentCli, DryRunWritesTrialsAndTables) {
  const fs::path dir = testing::fresh_dir("cli_dry_run");
  write_text(dir / "dry.yaml", kDryRun);
  const CliResult result =
      run_cli("experiment '" + (dir / "dry.yaml").string() + "' --out '" + (dir / "run").string() +
                  "' -j 2 --set 'experiments.gnuplot=\"\"'",
              dir);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("dry: 8 trials planned, 0 already done, 8 run (0 succeeded)"),
            std::string::npos)
      << result.out;
  // Not a terminal: plain progress lines.
  EXPECT_NE(result.err.find("dry [8/8] "), std::string::npos) << result.err;
  const auto records = read_trials_csv(dir / "run" / "trials.csv").records;
  ASSERT_EQ(records.size(), 8u);
  for (const auto& record : records) EXPECT_EQ(record.failure, core::TrialFailure::not_run);
  EXPECT_NE(read_text(dir / "run" / "outcomes.md").find("| Not run | 4 | 4 |"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "run" / "definition.yaml"));
  EXPECT_TRUE(fs::exists(dir / "run" / "config" / "b.yaml"));
  // The experiment report, with both tables and a note per trial (a dry run has no folders).
  const std::string report = read_text(dir / "run" / "report.html");
  EXPECT_NE(report.find("<table id=\"table-success\">"), std::string::npos);
  EXPECT_NE(report.find("<table id=\"table-outcomes\">"), std::string::npos);
  int notes = 0;
  for (size_t at = report.find("no trial folder trials/"); at != std::string::npos;
       at = report.find("no trial folder trials/", at + 1))
    ++notes;
  EXPECT_EQ(notes, 8);

  // Without --resume an existing run is refused; with it nothing is left to do.
  const std::string again = "experiment '" + (dir / "dry.yaml").string() + "' --out '" +
                            (dir / "run").string() + "' --progress none";
  CliResult refused = run_cli(again, dir);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("exists: pass --resume"), std::string::npos) << refused.err;
  CliResult resumed = run_cli(again + " --resume", dir);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("8 already done, 0 run"), std::string::npos) << resumed.out;

  // tables regenerates from trials.csv alone.
  fs::remove(dir / "run" / "success.md");
  const CliResult tables =
      run_cli("tables '" + (dir / "run").string() + "' --set 'experiments.gnuplot=\"\"'", dir);
  EXPECT_EQ(tables.exit_code, 0) << tables.err;
  EXPECT_TRUE(fs::exists(dir / "run" / "success.md"));
}

TEST(ExperimentCli, ShardsMergeIntoTheWholeRun) {
  const fs::path dir = testing::fresh_dir("cli_shards");
  write_text(dir / "dry.yaml", kDryRun);
  const std::string common = "experiment '" + (dir / "dry.yaml").string() +
                             "' --progress none --set 'experiments.gnuplot=\"\"' --out '";
  ASSERT_EQ(run_cli(common + (dir / "whole").string() + "'", dir).exit_code, 0);
  for (const char* shard : {"0", "1"}) {
    const std::string shard_dir = (dir / (std::string("s") + shard)).string();
    ASSERT_EQ(run_cli(common + shard_dir + "' --shard " + shard + "/2", dir).exit_code, 0);
  }
  const CliResult merged =
      run_cli("merge '" + (dir / "s0").string() + "' '" + (dir / "s1").string() + "' --out '" +
                  (dir / "merged").string() + "' --set 'experiments.gnuplot=\"\"'",
              dir);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_NE(merged.out.find("8 trials written (8 planned)"), std::string::npos) << merged.out;
  EXPECT_NE(read_text(dir / "merged" / "report.html").find("8 of 8 planned trials ran"),
            std::string::npos);
  std::vector<std::vector<std::string>> whole, combined;
  for (const auto& r : read_trials_csv(dir / "whole" / "trials.csv").records)
    whole.push_back(deterministic_fields(r));
  for (const auto& r : read_trials_csv(dir / "merged" / "trials.csv").records)
    combined.push_back(deterministic_fields(r));
  EXPECT_EQ(combined, whole);
  const CliResult bad_shard = run_cli(common + (dir / "x").string() + "' --shard 2/2", dir);
  EXPECT_EQ(bad_shard.exit_code, 2);
  EXPECT_NE(bad_shard.err.find("--shard 2/2: need 0 <= i < N"), std::string::npos);
}

// Each malformed definition: exit 2 and one line "genvid2robot: error: <file>: <key>: ...".
TEST(ExperimentCli, MalformedDefinitionsExitTwoWithOneLineNamingTheKey) {
  const fs::path dir = testing::fresh_dir("cli_malformed");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {replaced(kDryRun, "{name: a, method: null_method}", "{name: a, method: rekep_styl}"),
       "variants[0].method: unknown method 'rekep_styl' (registered: "},
      {replaced(kDryRun, "base_seed: 5", "base_sed: 5"), "unknown key 'base_sed'"},
      {replaced(kDryRun, "trials_per_task: 2", "trials_per_task: 0"),
       "trials_per_task: must be between 1 and 10000, got 0"},
      {replaced(kDryRun, "verify.filter: false", "verify.filtr: false"),
       "variants[1].overrides: unknown config key 'verify.filtr'"},
      {replaced(kDryRun, "verify.filter: false", "verify.filter: sometimes"),
       "variants[1].overrides: config key 'verify.filter' takes a boolean"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path file = dir / ("bad" + std::to_string(i) + ".yaml");
    write_text(file, cases[i].first);
    const CliResult result =
        run_cli("experiment '" + file.string() + "' --out '" + (dir / "out").string() + "'", dir);
    EXPECT_EQ(result.exit_code, 2) << cases[i].second;
    EXPECT_EQ(result.err.rfind("genvid2robot: error: " + file.string() + ": " + cases[i].second, 0),
              0u)
        << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "trials.csv"));
  }
  const CliResult missing = run_cli(
      "experiment '" + (dir / "none.yaml").string() + "' --out '" + (dir / "o").string() + "'",
      dir);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("none.yaml: cannot open experiment definition"), std::string::npos);
}

}  // namespace
}  // namespace gv2r::exp
