#pragma once
// Runs an experiment: every planned trial of a definition (or of one shard of it) on a pool
// of worker threads, each finished trial appended at once to DIR/trials.csv, then the tables.
//
// Output folder:
//   definition.yaml        the resolved definition (defaults filled in, --trials-per-task applied)
//   config/<variant>.yaml  the resolved configuration of each variant
//   trials.csv             one row per finished trial (trials_csv.hpp); the tables' only input
//                          (rows taken from --reuse folders are copied into it)
//   trials/<variant>/<trial_key>/  each trial's own folder (TrialSpec::trial_dir; the method fills
//   it) shared/<trial_key>/    the folder all variants of a trial share (SharedTrialDir), removed
//                          after the trial's last variant unless experiments.keep_shared_dirs
//   <table>.md/.csv/.tex, tables.md, success_rates.png   (tables_output.hpp)
//   report.html            the experiment report, written by the `experiment` command after the
//                          run (experiments/report/experiment_report.hpp)

#include <filesystem>
#include <memory>
#include <ostream>
#include <vector>

#include "core/common/log.hpp"
#include "core/config/config.hpp"
#include "experiments/definition.hpp"
#include "experiments/method_registry.hpp"
#include "experiments/progress.hpp"
#include "experiments/trial_identity.hpp"

namespace gv2r::exp {

struct RunOptions {
  std::filesystem::path out_dir;
  int workers = 1;            // -j N: trials run concurrently
  bool resume = false;        // continue DIR: skip trials already in trials.csv
  bool retry_errors = false;  // with resume: run again the trials recorded with an error
  Shard shard;                // run only this slice
  int trials_per_task = 0;    // > 0: replaces the definition's (quick runs)
  core::Config base_config;   // defaults + the user's --config/--set; the `experiments` section
                              // configures the runner and the tables
  ProgressStyle progress = ProgressStyle::lines;
  std::ostream* log = nullptr;  // progress and warnings; nullptr = std::cerr
  /// Each trial's log (core/common/log.hpp) goes to its folder's log.txt and, when set, to this
  /// sink, each line prefixed with the trial's id (e.g. the console with -v).
  std::shared_ptr<core::LogSink> trial_console;
  bool write_tables = true;  // tables after the run (from the whole trials.csv)
  /// --reuse DIR: finished trials taken from these runs instead of run (trial_reuse.hpp)
  std::vector<std::filesystem::path> reuse_dirs;
};

struct RunSummary {
  int planned = 0;       // trials of the definition in this shard
  int already_done = 0;  // found in trials.csv (resume)
  int reused = 0;        // taken from the --reuse folders
  int ran = 0;           // run now
  int succeeded = 0;     // of those run now
  int errors = 0;        // rows of planned trials in trials.csv whose trial function threw
  double wall_time_s = 0.0;
};

/// Runs the definition's trials with the methods of `methods` (each variant's method must be
/// registered; see TrialFunction for the concurrency contract). Throws core::InputError when
/// DIR/trials.csv exists without `resume`, when a resumed DIR was made by a different
/// definition (tasks, seeds, levels, variants, methods, overrides; the trial count, captions,
/// labels and tables may change) or config (but for the `experiments` section), and when a
/// trial function throws core::InputError; rethrows AbortRun. In those last two cases the
/// trials finished before stay in trials.csv.
RunSummary run_experiment(ExperimentDefinition definition, const MethodRegistry& methods,
                          const RunOptions& options);

}  // namespace gv2r::exp
