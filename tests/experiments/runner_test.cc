#include "experiments/runner.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "core/common/error.hpp"
#include "experiments/merge.hpp"
#include "experiments/trials_csv.hpp"
#include "experiments/wilson_interval.hpp"
#include "test_support.hpp"

namespace gv2r::exp {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::read_text;

struct Fixture {
  MethodRegistry registry = testing::fake_registry();
  ExperimentDefinition definition = testing::small_definition(registry);
  std::ostringstream log;

  RunOptions options(const fs::path& out, int workers = 2) {
    RunOptions run;
    run.out_dir = out;
    run.workers = workers;
    run.progress = ProgressStyle::none;
    run.log = &log;
    run.base_config.set("experiments.gnuplot=\"\"");  // the chart has its own tests
    return run;
  }
};

std::vector<std::vector<std::string>> deterministic_rows(const fs::path& csv) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& record : read_trials_csv(csv).records)
    rows.push_back(deterministic_fields(record));
  return rows;
}

// The fake methods, counting their calls in `calls`.
MethodRegistry counting_registry(std::atomic<int>& calls) {
  MethodRegistry counting;
  for (const char* name : {"fake_good", "fake_bad"})
    counting.add({name, "counts", [&calls](const TrialSpec& spec, const core::Config&) {
                    ++calls;
                    return testing::fake_outcome(spec);
                  }});
  return counting;
}

// Every planned trial appears exactly once.
void expect_each_trial_once(const ExperimentDefinition& definition, const fs::path& csv) {
  const auto records = read_trials_csv(csv).records;
  std::multiset<TrialId> ids;
  for (const auto& record : records) ids.insert(record.id());
  EXPECT_EQ(records.size(), static_cast<std::size_t>(definition.planned_trial_count()));
  for (const auto& id : ids) EXPECT_EQ(ids.count(id), 1u) << id.to_string();
}

// The column `column` of the table CSV line for (row, col).
std::vector<std::string> table_csv_cell(const fs::path& file, const std::string& row,
                                        const std::string& col) {
  std::istringstream lines(read_text(file));
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> fields;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ',')) fields.push_back(field);
    if (fields.size() >= 3 && fields[1] == row && fields[2] == col) return fields;
  }
  ADD_FAILURE() << "no cell " << row << "," << col << " in " << file;
  return {};
}

TEST(Runner, SmallDefinitionRunsAndItsTablesMatchTrialsCsv) {
  Fixture f;
  const fs::path out = fresh_dir("runner_small");
  const RunSummary summary = run_experiment(f.definition, f.registry, f.options(out));
  EXPECT_EQ(summary.planned, 8);
  EXPECT_EQ(summary.ran, 8);
  EXPECT_EQ(summary.already_done, 0);
  EXPECT_EQ(summary.errors, 0);
  EXPECT_EQ(summary.succeeded, 4);

  const auto records = read_trials_csv(out / "trials.csv").records;
  ASSERT_EQ(records.size(), 8u);
  // Sorted in definition order; the seed depends on task and index, not on the variant.
  EXPECT_EQ(records[0].id(), (TrialId{"good", "pouring", "fixed", 0}));
  EXPECT_EQ(records[7].id(), (TrialId{"bad", "lifting", "fixed", 1}));
  EXPECT_EQ(records[0].seed, records[4].seed);
  for (const auto& record : records) EXPECT_GE(record.wall_time_s, 0.0);

  // Recount success per (variant, task) from trials.csv and compare with the table's CSV.
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> counts;
  for (const auto& r : records) {
    auto& [successes, trials] = counts[{r.variant, r.task}];
    successes += r.success ? 1 : 0;
    ++trials;
  }
  for (const auto& [key, count] : counts) {
    const auto cell = table_csv_cell(out / "success.csv", key.first, key.second);
    ASSERT_GE(cell.size(), 10u);  // the quoted text cell holds commas
    EXPECT_EQ(cell[4], std::to_string(count.second));
    EXPECT_EQ(std::stoi(cell[5]), count.first);
    EXPECT_DOUBLE_EQ(std::stod(cell[6]), double(count.first) / count.second);
    const auto interval = wilson_interval(count.first, count.second);
    EXPECT_NEAR(std::stod(cell[7]), interval.low, 1e-12);
    EXPECT_NEAR(std::stod(cell[8]), interval.high, 1e-12);
  }
  // By hand: good on lifting is 1 of 2 -> 50 %, Wilson [0.0945, 0.9055].
  const auto lifting = table_csv_cell(out / "success.csv", "good", "lifting");
  EXPECT_NEAR(std::stod(lifting[7]), 0.0945, 1e-4);
  EXPECT_NEAR(std::stod(lifting[8]), 0.9055, 1e-4);
  const std::string md = read_text(out / "success.md");
  EXPECT_NE(md.find("| Good | **100% (2/2) [34, 100]** | **50% (1/2) [9, 91]** | **75% (3/4) "
                    "[30, 95]** |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| bad | 50% (1/2) [9, 91] | 0% (0/2) [0, 66] | 25% (1/4) [5, 70] |"),
            std::string::npos)
      << md;
  EXPECT_NE(read_text(out / "success.tex").find("\\toprule"), std::string::npos);
  EXPECT_NE(read_text(out / "tables.md").find("## failures"), std::string::npos);
  // Diagnostics: mean reprojection error of "bad" = mean over its rows.
  double sum = 0;
  for (const auto& r : records)
    if (r.variant == "bad") sum += r.reprojection_error_px;
  EXPECT_NEAR(std::stod(table_csv_cell(out / "diagnostics.csv", "bad", "reprojection_error_px")[6]),
              sum / 4, 1e-12);

  // The resolved definition and configs are beside the outputs.
  EXPECT_EQ(read_text(out / "definition.yaml"), definition_to_yaml(f.definition));
  core::Config bad;
  bad.merge_file(out / "config" / "bad.yaml");
  EXPECT_FALSE(bad.get<bool>("verify.filter"));
  EXPECT_FALSE(fs::exists(out / "shared"));
}

TEST(Runner, TrialFunctionGetsTheVariantsResolvedConfigAndSpec) {
  Fixture f;
  std::mutex mutex;
  std::map<std::string, bool> filter_by_variant;
  std::set<fs::path> trial_dirs;
  f.registry = MethodRegistry();
  for (const char* name : {"fake_good", "fake_bad"})
    f.registry.add({name, "test", [&](const TrialSpec& spec, const core::Config& config) {
                      const std::lock_guard<std::mutex> guard(mutex);
                      filter_by_variant[spec.variant] = config.get<bool>("verify.filter");
                      trial_dirs.insert(spec.trial_dir);
                      EXPECT_EQ(spec.experiment, "small");
                      EXPECT_EQ(spec.seed, derive_trial_seed(100, spec.task, spec.trial_index));
                      EXPECT_EQ(spec.trial_key,
                                make_trial_key(spec.task, spec.perturb, spec.trial_index));
                      EXPECT_NE(spec.shared, nullptr);
                      return testing::fake_outcome(spec);
                    }});
  const fs::path out = fresh_dir("runner_config");
  run_experiment(f.definition, f.registry, f.options(out));
  EXPECT_TRUE(filter_by_variant.at("good"));
  EXPECT_FALSE(filter_by_variant.at("bad"));
  EXPECT_EQ(trial_dirs.size(), 8u);
  EXPECT_TRUE(trial_dirs.count(out / "trials" / "bad" / "lifting-fixed-001"));
}

TEST(Runner, SameDefinitionGivesTheSameTrialsWhateverTheWorkerCount) {
  Fixture f;
  const fs::path one = fresh_dir("runner_j1");
  const fs::path three = fresh_dir("runner_j3");
  run_experiment(f.definition, f.registry, f.options(one, 1));
  run_experiment(f.definition, f.registry, f.options(three, 3));
  EXPECT_EQ(deterministic_rows(one / "trials.csv"), deterministic_rows(three / "trials.csv"));
  EXPECT_EQ(read_text(one / "success.md"), read_text(three / "success.md"));
}

TEST(Runner, TwoShardsMergedEqualOneUnshardedRun) {
  Fixture f;
  f.definition.trials_per_task = 3;  // 6 trial keys: uneven work per shard is fine too
  const fs::path whole = fresh_dir("runner_unsharded");
  run_experiment(f.definition, f.registry, f.options(whole));
  std::vector<fs::path> shards;
  std::set<std::string> keys_seen;
  for (int i = 0; i < 2; ++i) {
    const fs::path dir = fresh_dir("runner_shard_" + std::to_string(i));
    RunOptions options = f.options(dir);
    options.shard = Shard{i, 2};
    const RunSummary summary = run_experiment(f.definition, f.registry, options);
    EXPECT_EQ(summary.planned, 6);
    // All variants of a trial are in one shard, and no trial is in two shards.
    std::map<std::string, std::set<std::string>> keys_by_variant;
    for (const auto& record : read_trials_csv(dir / "trials.csv").records)
      keys_by_variant[record.variant].insert(record.id().trial_key());
    EXPECT_EQ(keys_by_variant["good"], keys_by_variant["bad"]);
    for (const auto& key : keys_by_variant["good"]) {
      EXPECT_TRUE(keys_seen.insert(key).second) << key;
    }
    shards.push_back(dir);
  }
  const fs::path merged = fresh_dir("runner_merged");
  std::ostringstream log;
  ChartOptions no_chart;
  no_chart.gnuplot = "";
  const MergeSummary summary = merge_runs(shards, merged, no_chart, log);
  EXPECT_EQ(summary.rows_written, 12);
  EXPECT_EQ(deterministic_rows(merged / "trials.csv"), deterministic_rows(whole / "trials.csv"));
  for (const char* table : {"success.md", "diagnostics.md", "failures.md", "success.csv"})
    EXPECT_EQ(read_text(merged / table), read_text(whole / table)) << table;
}

TEST(Runner, AbortedRunResumesWithEveryTrialExactlyOnce) {
  Fixture f;
  const fs::path out = fresh_dir("runner_abort");
  std::atomic<int> calls{0};
  MethodRegistry aborting;
  for (const char* name : {"fake_good", "fake_bad"})
    aborting.add({name, "aborts after 3 trials", [&](const TrialSpec& spec, const core::Config&) {
                    if (++calls > 3) throw AbortRun("simulated kill");
                    return testing::fake_outcome(spec);
                  }});
  EXPECT_THROW(run_experiment(f.definition, aborting, f.options(out)), AbortRun);
  const auto partial = read_trials_csv(out / "trials.csv").records;
  EXPECT_EQ(partial.size(), 3u);

  RunOptions resume = f.options(out);
  resume.resume = true;
  std::atomic<int> resumed_calls{0};
  const MethodRegistry counting = counting_registry(resumed_calls);
  const RunSummary summary = run_experiment(f.definition, counting, resume);
  EXPECT_EQ(summary.already_done, 3);
  EXPECT_EQ(summary.ran, 5);
  EXPECT_EQ(resumed_calls.load(), 5);
  expect_each_trial_once(f.definition, out / "trials.csv");
  // And the result equals an uninterrupted run.
  const fs::path clean = fresh_dir("runner_abort_clean");
  run_experiment(f.definition, f.registry, f.options(clean));
  EXPECT_EQ(deterministic_rows(out / "trials.csv"), deterministic_rows(clean / "trials.csv"));
}

TEST(Runner, KilledProcessLeavesAValidCsvAndResumes) {
  Fixture f;
  const fs::path out = fresh_dir("runner_sigkill");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The child finishes 3 trials, then hangs in every further trial until it is killed.
    std::atomic<int> calls{0};
    MethodRegistry hanging;
    for (const char* name : {"fake_good", "fake_bad"})
      hanging.add({name, "hangs", [&](const TrialSpec& spec, const core::Config&) {
                     if (++calls > 3) std::this_thread::sleep_for(std::chrono::seconds(60));
                     return testing::fake_outcome(spec);
                   }});
    try {
      run_experiment(f.definition, hanging, f.options(out));
    } catch (...) {
    }
    ::_exit(0);
  }
  // Wait (at most 30 s) until 3 rows are on disk, then kill -9 the run.
  std::size_t rows = 0;
  for (int i = 0; i < 600 && rows < 3; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    rows = read_trials_csv(out / "trials.csv").records.size();
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const TrialsCsv killed = read_trials_csv(out / "trials.csv");
  EXPECT_EQ(killed.records.size(), 3u);
  EXPECT_FALSE(killed.dropped_partial_line);

  RunOptions resume = f.options(out);
  resume.resume = true;
  const RunSummary summary = run_experiment(f.definition, f.registry, resume);
  EXPECT_EQ(summary.already_done, 3);
  EXPECT_EQ(summary.ran, 5);
  expect_each_trial_once(f.definition, out / "trials.csv");
}

TEST(Runner, AThrowingTrialIsRecordedAndCanBeRetried) {
  Fixture f;
  const fs::path out = fresh_dir("runner_trial_error");
  MethodRegistry flaky;
  for (const char* name : {"fake_good", "fake_bad"})
    flaky.add({name, "throws once", [](const TrialSpec& spec, const core::Config&) {
                 if (spec.variant == "good" && spec.task == "lifting" && spec.trial_index == 0)
                   throw std::runtime_error("tracker crashed,\nbadly");
                 return testing::fake_outcome(spec);
               }});
  const RunSummary summary = run_experiment(f.definition, flaky, f.options(out));
  EXPECT_EQ(summary.ran, 8);
  EXPECT_EQ(summary.errors, 1);
  const auto records = read_trials_csv(out / "trials.csv").records;
  const auto it = std::find_if(records.begin(), records.end(), [](const TrialRecord& r) {
    return r.failure == core::TrialFailure::error;
  });
  ASSERT_NE(it, records.end());
  EXPECT_EQ(it->id(), (TrialId{"good", "lifting", "fixed", 0}));
  EXPECT_EQ(it->error, "tracker crashed, badly");
  EXPECT_FALSE(it->success);

  RunOptions retry = f.options(out);
  retry.resume = true;
  retry.retry_errors = true;
  const RunSummary retried = run_experiment(f.definition, f.registry, retry);
  EXPECT_EQ(retried.ran, 1);
  EXPECT_EQ(retried.errors, 0);
  expect_each_trial_once(f.definition, out / "trials.csv");
}

TEST(Runner, InconsistentOutcomeIsRecordedAsAnError) {
  Fixture f;
  MethodRegistry liar;
  for (const char* name : {"fake_good", "fake_bad"})
    liar.add({name, "success with a failure class", [](const TrialSpec&, const core::Config&) {
                TrialRecord record;
                record.success = true;
                record.failure = core::TrialFailure::grasp_failure;
                return record;
              }});
  const fs::path out = fresh_dir("runner_inconsistent");
  EXPECT_EQ(run_experiment(f.definition, liar, f.options(out)).errors, 8);
  const auto records = read_trials_csv(out / "trials.csv").records;
  EXPECT_EQ(records[0].error,
            "trial function returned success=true with failure class 'grasp_failure'");
}

TEST(Runner, InputErrorFromATrialStopsTheRun) {
  Fixture f;
  MethodRegistry bad_config;
  for (const char* name : {"fake_good", "fake_bad"})
    bad_config.add({name, "bad config", [](const TrialSpec&, const core::Config& config) {
                      config.get<double>("anchors.strategy");  // not a number: InputError
                      return TrialRecord{};
                    }});
  const fs::path out = fresh_dir("runner_input_error");
  EXPECT_THROW(run_experiment(f.definition, bad_config, f.options(out)), core::InputError);
}

TEST(Runner, ResumeRules) {
  Fixture f;
  const fs::path out = fresh_dir("runner_resume_rules");
  run_experiment(f.definition, f.registry, f.options(out));
  // An existing run is not overwritten.
  try {
    run_experiment(f.definition, f.registry, f.options(out));
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (out / "trials.csv").string() +
                  " exists: pass --resume to continue that run, or choose another --out");
  }
  RunOptions resume = f.options(out);
  resume.resume = true;
  // Nothing left to do.
  EXPECT_EQ(run_experiment(f.definition, f.registry, resume).ran, 0);
  // Another definition or config cannot resume it...
  ExperimentDefinition other = f.definition;
  other.base_seed = 5;
  EXPECT_THROW(run_experiment(other, f.registry, resume), core::InputError);
  other = f.definition;
  other.variants[1].overrides.clear();
  EXPECT_THROW(run_experiment(other, f.registry, resume), core::InputError);
  // ... but new captions and labels can (they only change the tables).
  other = f.definition;
  other.tables[0].caption = "A better caption";
  other.variants[0].label = "Very good";
  EXPECT_EQ(run_experiment(other, f.registry, resume).ran, 0);
  EXPECT_NE(read_text(out / "success.md").find("## A better caption"), std::string::npos);
  EXPECT_NE(read_text(out / "success.md").find("| Very good |"), std::string::npos);
  // (A fresh RunOptions: copies of core::Config share their YAML nodes.)
  RunOptions other_config = f.options(out);
  other_config.resume = true;
  other_config.base_config.set("verify.eps_mean_px=4");
  EXPECT_THROW(run_experiment(f.definition, f.registry, other_config), core::InputError);
  // The runner's own settings (the experiments section) may change; more trials extend it.
  RunOptions extend = f.options(out);
  extend.resume = true;
  extend.base_config.set("experiments.chart_width_px=500");
  extend.trials_per_task = 3;
  const RunSummary summary = run_experiment(f.definition, f.registry, extend);
  EXPECT_EQ(summary.already_done, 8);
  EXPECT_EQ(summary.ran, 4);
  EXPECT_EQ(read_trials_csv(out / "trials.csv").records.size(), 12u);
  RunOptions bad = f.options(out);
  bad.retry_errors = true;
  EXPECT_THROW(run_experiment(f.definition, f.registry, bad), core::InputError);
  bad = f.options(out);
  bad.workers = 0;
  EXPECT_THROW(run_experiment(f.definition, f.registry, bad), core::InputError);
}

// Trials another run already holds (same variant, seed and resolved configuration) are taken
// from it, not run again; a run with another configuration of a variant gives none of its
// trials.
TEST(Runner, TrialsOfAnotherRunWithTheSameConfigurationAreTakenNotRun) {
  Fixture f;
  const fs::path source = fresh_dir("runner_reuse_source");
  run_experiment(f.definition, f.registry, f.options(source));

  std::atomic<int> calls{0};
  const MethodRegistry counting = counting_registry(calls);
  // One more trial per task than the source holds: only those are run.
  const fs::path out = fresh_dir("runner_reuse");
  RunOptions reuse = f.options(out);
  reuse.reuse_dirs = {source};
  reuse.trials_per_task = 3;
  const RunSummary summary = run_experiment(f.definition, counting, reuse);
  EXPECT_EQ(summary.reused, 8);
  EXPECT_EQ(summary.already_done, 0);
  EXPECT_EQ(summary.ran, 4);
  EXPECT_EQ(calls.load(), 4);
  expect_each_trial_once(
      [&] {
        ExperimentDefinition d = f.definition;
        d.trials_per_task = 3;
        return d;
      }(),
      out / "trials.csv");
  const fs::path clean = fresh_dir("runner_reuse_clean");
  RunOptions whole = f.options(clean);
  whole.trials_per_task = 3;
  run_experiment(f.definition, f.registry, whole);
  EXPECT_EQ(deterministic_rows(out / "trials.csv"), deterministic_rows(clean / "trials.csv"));

  // Another configuration of one variant: only the other variant's trials are taken.
  ExperimentDefinition other = f.definition;
  other.variants[1].overrides.clear();
  calls = 0;
  const fs::path changed = fresh_dir("runner_reuse_changed");
  RunOptions changed_options = f.options(changed);
  changed_options.reuse_dirs = {source};
  const RunSummary partial = run_experiment(other, counting, changed_options);
  EXPECT_EQ(partial.reused, 4);
  EXPECT_EQ(partial.ran, 4);
  EXPECT_EQ(calls.load(), 4);

  RunOptions missing = f.options(fresh_dir("runner_reuse_missing"));
  missing.reuse_dirs = {fresh_dir("runner_reuse_empty")};
  try {
    run_experiment(f.definition, f.registry, missing);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--reuse"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no trials.csv"), std::string::npos) << e.what();
  }
}

TEST(Runner, SharedTrialFolderIsMadeOncePerTrialAndDroppedAfterItsLastVariant) {
  Fixture f;
  std::atomic<int> made{0};
  MethodRegistry caching;
  for (const char* name : {"fake_good", "fake_bad"})
    caching.add({name, "generates candidates once per trial",
                 [&](const TrialSpec& spec, const core::Config&) {
                   spec.shared->ensure([&](const fs::path& dir) {
                     ++made;
                     testing::write_text(dir / "c0.mp4", std::to_string(spec.seed));
                   });
                   EXPECT_EQ(read_text(spec.shared->path() / "c0.mp4"), std::to_string(spec.seed));
                   return testing::fake_outcome(spec);
                 }});
  const fs::path out = fresh_dir("runner_shared");
  run_experiment(f.definition, caching, f.options(out, 3));
  EXPECT_EQ(made.load(), 4);  // 4 trials, 2 variants each
  EXPECT_FALSE(fs::exists(out / "shared"));

  made = 0;
  const fs::path kept = fresh_dir("runner_shared_kept");
  RunOptions keep = f.options(kept);
  keep.base_config.set("experiments.keep_shared_dirs=true");
  run_experiment(f.definition, caching, keep);
  EXPECT_EQ(made.load(), 4);
  EXPECT_TRUE(fs::exists(kept / "shared" / "lifting-fixed-001" / "c0.mp4"));
}

TEST(Runner, UnregisteredMethodIsAnInputError) {
  Fixture f;
  MethodRegistry empty;
  EXPECT_THROW(run_experiment(f.definition, empty, f.options(fresh_dir("runner_no_method"))),
               core::InputError);
}

}  // namespace
}  // namespace gv2r::exp
