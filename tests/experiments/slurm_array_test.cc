// scripts/slurm-array.sh with a stand-in `sbatch` that runs the submitted jobs at once (array
// tasks one after another with SLURM_ARRAY_TASK_ID set): the merged result must equal an
// unsharded run, and the submissions must carry the array range and the dependency.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>

#include "experiments/trials_csv.hpp"
#include "test_support.hpp"

namespace gv2r::exp {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::write_text;

const char* kFakeSbatch = R"(#!/usr/bin/env bash
# Records its arguments, then runs the job script: an --array=0-K as K+1 tasks in turn.
set -euo pipefail
echo "$*" >>"$(dirname "$0")/sbatch.calls"
array=""
for arg in "$@"; do
  case "$arg" in --array=*) array="${arg#--array=}" ;; esac
done
script="${!#}"
if [ -n "$array" ]; then
  for ((i = ${array%-*}; i <= ${array#*-}; i++)); do SLURM_ARRAY_TASK_ID=$i bash "$script" >/dev/null 2>&1; done
  echo "100;cluster"
else
  bash "$script" >/dev/null 2>&1
  echo 101
fi
)";

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SlurmArray, ShardsThenMergeEqualTheUnshardedRun) {
  const fs::path dir = testing::fresh_dir("slurm_array");
  write_text(dir / "bin" / "sbatch", kFakeSbatch);
  ::chmod((dir / "bin" / "sbatch").c_str(), 0755);
  write_text(dir / "dry.yaml",
             "name: dry\ntasks: [pouring, lifting]\ntrials_per_task: 3\n"
             "variants: [{name: a, method: null_method}, {name: b, method: null_method}]\n");
  const std::string script = (fs::path(GV2R_SOURCE_DIR) / "scripts" / "slurm-array.sh").string();
  const std::string env = "GV2R_BIN='" + std::string(GV2R_CLI_PATH) + "' SBATCH='" +
                          (dir / "bin" / "sbatch").string() + "' SBATCH_OPTIONS='--time=1:00' ";
  const std::string output = (dir / "submit.out").string();
  ASSERT_EQ(
      run(env + "'" + script + "' '" + (dir / "dry.yaml").string() + "' '" +
          (dir / "out").string() + "' 3 --set 'experiments.gnuplot=\"\"' >'" + output + "' 2>&1"),
      0)
      << read_text(output);
  EXPECT_NE(read_text(output).find("submitted array job 100 (3 shards"), std::string::npos)
      << read_text(output);
  EXPECT_NE(read_text(output).find("submitted merge job 101"), std::string::npos);
  const std::string calls = read_text(dir / "bin" / "sbatch.calls");
  EXPECT_NE(calls.find("--parsable --array=0-2 --time=1:00 "), std::string::npos) << calls;
  EXPECT_NE(calls.find("--parsable --dependency=afterok:100 --time=1:00 "), std::string::npos)
      << calls;

  ASSERT_EQ(run("'" + std::string(GV2R_CLI_PATH) + "' experiment '" + (dir / "dry.yaml").string() +
                "' --out '" + (dir / "whole").string() +
                "' --progress none --set 'experiments.gnuplot=\"\"' >/dev/null 2>&1"),
            0);
  std::vector<std::vector<std::string>> whole, merged;
  for (const auto& r : read_trials_csv(dir / "whole" / "trials.csv").records)
    whole.push_back(deterministic_fields(r));
  for (const auto& r : read_trials_csv(dir / "out" / "merged" / "trials.csv").records)
    merged.push_back(deterministic_fields(r));
  EXPECT_EQ(whole.size(), 12u);
  EXPECT_EQ(merged, whole);
  for (int i = 0; i < 3; ++i)
    EXPECT_TRUE(fs::exists(dir / "out" / ("shard-" + std::to_string(i)) / "trials.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "merged" / "success.md"));
}

TEST(SlurmArray, BadArgumentsExitTwo) {
  const fs::path dir = testing::fresh_dir("slurm_array_bad");
  const std::string script = (fs::path(GV2R_SOURCE_DIR) / "scripts" / "slurm-array.sh").string();
  const std::string env = "GV2R_BIN='" + std::string(GV2R_CLI_PATH) + "' SBATCH=true ";
  write_text(dir / "d.yaml", "name: d\n");
  EXPECT_EQ(run(env + "'" + script + "' >/dev/null 2>&1"), 2);
  EXPECT_EQ(run(env + "'" + script + "' '" + (dir / "d.yaml").string() + "' out 0 >/dev/null 2>&1"),
            2);
  EXPECT_EQ(
      run(env + "'" + script + "' '" + (dir / "none.yaml").string() + "' out 2 >/dev/null 2>&1"),
      2);
  EXPECT_EQ(run("GV2R_BIN=/nonexistent SBATCH=true '" + script + "' '" + (dir / "d.yaml").string() +
                "' out 2 >/dev/null 2>&1"),
            2);
}

}  // namespace
}  // namespace gv2r::exp
