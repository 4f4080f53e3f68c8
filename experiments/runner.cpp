#include "experiments/runner.hpp"

#include <atomic>
#include <chrono>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "core/common/build_commit.hpp"
#include "core/common/error.hpp"
#include "core/common/log_sinks.hpp"
#include "core/common/stage_log.hpp"
#include "experiments/merge.hpp"
#include "experiments/tables_output.hpp"
#include "experiments/text_file.hpp"
#include "experiments/trial_plan.hpp"
#include "experiments/trial_reuse.hpp"
#include "experiments/trials_csv.hpp"

namespace gv2r::exp {
namespace {

namespace fs = std::filesystem;

// The definition as compared on resume: only what decides the trials and their results. The
// trial count may change (a run can be extended), and so may the presentation (description,
// labels, tables), which only the tables read.
std::string comparable_definition(ExperimentDefinition definition) {
  definition.trials_per_task = 0;
  definition.description.clear();
  definition.paper.clear();
  definition.tables.clear();
  definition.chart = true;
  for (auto& variant : definition.variants) variant.label.clear();
  return definition_to_yaml(definition);
}

// A trial function's answer must be consistent; otherwise the trial counts as an error.
void check_outcome(TrialRecord& record) {
  if (record.success == (record.failure == core::TrialFailure::none)) return;
  record.error =
      "trial function returned success=" + std::string(record.success ? "true" : "false") +
      " with failure class '" + std::string(to_string(record.failure)) + "'";
  record.success = false;
  record.failure = core::TrialFailure::error;
}

TrialRecord error_record(const std::string& message) {
  TrialRecord record;
  record.success = false;
  record.failure = core::TrialFailure::error;
  record.error = message.empty() ? "unknown error" : message;
  return record;
}

void fill_identity(TrialRecord& record, const PlannedTrial& trial) {
  record.variant = trial.id.variant;
  record.method = trial.method;
  record.task = trial.id.task;
  record.perturb = trial.id.perturb;
  record.trial_index = trial.id.trial_index;
  record.seed = trial.seed;
}

// A trial's log: its folder's log.txt and, when given, the console, prefixed with its id.
std::vector<std::shared_ptr<core::LogSink>> trial_log_sinks(
    const fs::path& trial_dir, const TrialId& id, const std::shared_ptr<core::LogSink>& console) {
  std::vector<std::shared_ptr<core::LogSink>> sinks{
      std::make_shared<core::FileLogSink>(trial_dir / "log.txt")};
  if (console)
    sinks.push_back(
        std::make_shared<core::PrefixLogSink>(id.to_string(), console, core::LogLevel::detail));
  return sinks;
}

// One run of an experiment definition: the steps of run_experiment (runner.hpp).
class ExperimentRun {
 public:
  ExperimentRun(ExperimentDefinition definition, const MethodRegistry& methods,
                const RunOptions& options)
      : definition_(std::move(definition)),
        methods_(methods),
        options_(options),
        log_(options.log ? *options.log : std::cerr),
        out_(options.out_dir),
        csv_path_(out_ / "trials.csv"),
        definition_path_(out_ / "definition.yaml") {}

  RunSummary run() {
    const auto started = std::chrono::steady_clock::now();
    check_options();
    keep_shared_ = options_.base_config.get<bool>("experiments.keep_shared_dirs");
    const ChartOptions chart = ChartOptions::from_config(options_.base_config);
    // The resolved config of every variant, as text: each trial parses its own copy, so
    // concurrent trials never share YAML nodes.
    for (const auto& variant : definition_.variants)
      variant_configs_[variant.name] =
          resolve_variant_config(options_.base_config, definition_, variant).to_yaml();
    if (fs::exists(csv_path_)) resume();
    fs::create_directories(out_);
    write_text_atomic(definition_path_, definition_to_yaml(definition_));
    for (const auto& [name, text] : variant_configs_)
      write_text_atomic(out_ / "config" / (name + ".yaml"), text);
    run_pending();
    finish(chart);
    summary_.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return summary_;
  }

 private:
  void check_options() {
    core::require_input(!out_.empty(), "experiment: --out is required");
    core::require_input(options_.workers >= 1,
                        "-j " + std::to_string(options_.workers) + ": need at least one worker");
    core::require_input(options_.retry_errors ? options_.resume : true,
                        "--retry-errors needs --resume");
    if (options_.trials_per_task > 0) {
      core::require_input(options_.trials_per_task <= kSeedStridePerTask,
                          "--trials-per-task " + std::to_string(options_.trials_per_task) +
                              ": at most " + std::to_string(kSeedStridePerTask));
      definition_.trials_per_task = options_.trials_per_task;
    }
    for (std::size_t i = 0; i < definition_.variants.size(); ++i)
      methods_.get(definition_.variants[i].method,
                   definition_.name + ": variants[" + std::to_string(i) + "].method");
  }

  // An earlier run's trials.csv: continued only with --resume and the same definition and
  // configurations; its records count as done.
  void resume() {
    core::require_input(options_.resume, csv_path_.string() +
                                             " exists: pass --resume to continue that run, or "
                                             "choose another --out");
    if (fs::exists(definition_path_)) {
      const auto previous =
          read_definition_file(definition_path_, DefinitionChecks{nullptr, false});
      core::require_input(comparable_definition(previous) == comparable_definition(definition_),
                          definition_path_.string() +
                              ": that run used a different definition; resume it with the same "
                              "one, or choose another --out");
    }
    for (const auto& [name, text] : variant_configs_) {
      const fs::path path = out_ / "config" / (name + ".yaml");
      core::require_input(!fs::exists(path) || comparable_variant_config(read_text(path)) ==
                                                   comparable_variant_config(text),
                          path.string() +
                              ": that run used a different configuration (--config/--set or "
                              "overrides); resume with the same, or choose another --out");
    }
    TrialsCsv csv = read_trials_csv(csv_path_);
    if (csv.dropped_partial_line)
      log_ << "warning: " << csv_path_.string() << " ended in a torn row; it is run again\n";
    existing_ = combine_trial_records({{csv_path_.string(), std::move(csv.records)}});
    if (options_.retry_errors)
      std::erase_if(existing_,
                    [](const TrialRecord& r) { return r.failure == core::TrialFailure::error; });
    // A clean file (no torn row, no retried errors) before appending to it.
    write_trials_csv(csv_path_, existing_);
  }

  // What is left to do (neither in trials.csv nor reusable), with one shared folder per trial
  // key; the reusable records are appended at once.
  std::vector<PlannedTrial> plan_pending(TrialsCsvAppender& appender) {
    const std::vector<PlannedTrial> plan = plan_trials(definition_, options_.shard);
    summary_.planned = static_cast<int>(plan.size());
    std::set<TrialId> done;
    for (const auto& record : existing_) done.insert(record.id());
    for (const auto& trial : plan) summary_.already_done += done.count(trial.id) ? 1 : 0;
    const ReusedTrials reused =
        find_reusable_trials(options_.reuse_dirs, plan, variant_configs_, done);
    summary_.reused = static_cast<int>(reused.records.size());
    for (const auto& record : reused.records) done.insert(record.id());
    std::vector<PlannedTrial> pending;
    for (const auto& trial : plan)
      if (!done.count(trial.id)) pending.push_back(trial);
    for (const auto& trial : pending) {
      auto& dir = shared_dirs_[trial.trial_key];
      if (!dir) dir = std::make_shared<SharedTrialDir>(out_ / "shared" / trial.trial_key);
      ++remaining_per_key_[trial.trial_key];
    }
    // Shared folders left by a killed run whose trials all finished meanwhile are not needed.
    if (!keep_shared_)
      for (const auto& trial : plan)
        if (!remaining_per_key_.count(trial.trial_key)) remove_shared(trial.trial_key);
    for (const auto& record : reused.records) appender.append(record);
    for (const auto& [dir, count] : reused.taken_per_dir)
      log_ << definition_.name << ": " << count << " trials taken from " << dir.string()
           << " (same variant, seed and configuration)\n";
    return pending;
  }

  // Runs the pending trials on the workers, each finished trial appended to trials.csv.
  void run_pending() {
    TrialsCsvAppender appender(csv_path_);
    pending_ = plan_pending(appender);
    core::log_info(definition_.name + ": " + std::to_string(summary_.planned) +
                   " trials planned, " + std::to_string(pending_.size()) + " to run on " +
                   std::to_string(std::max(1, options_.workers)) + " workers");
    ProgressReporter progress(log_, options_.progress, definition_.name,
                              static_cast<int>(pending_.size()));
    if (summary_.already_done > 0)
      log_ << definition_.name << ": " << summary_.already_done << " of " << summary_.planned
           << " trials already in " << csv_path_.string() << "\n";
    const auto worker = [&] {
      while (!stop_.load()) {
        const std::size_t i = next_.fetch_add(1);
        if (i >= pending_.size() || !run_one(pending_[i], appender, progress)) return;
      }
    };
    const int worker_count =
        std::max(1, std::min(options_.workers, static_cast<int>(pending_.size())));
    std::vector<std::thread> workers;
    for (int w = 0; w < worker_count; ++w) workers.emplace_back(worker);
    for (auto& thread : workers) thread.join();
    progress.finish();
    if (fatal_) std::rethrow_exception(fatal_);
  }

  // One trial; false (and the run stopped) on an error that ends the whole run.
  bool run_one(const PlannedTrial& trial, TrialsCsvAppender& appender, ProgressReporter& progress) {
    const TrialSpec spec = spec_of(trial);
    const auto trial_started = std::chrono::steady_clock::now();
    TrialRecord record;
    core::LogScope trial_log(trial_log_sinks(spec.trial_dir, trial.id, options_.trial_console));
    try {
      core::Config config;
      config.merge_yaml(variant_configs_.at(trial.id.variant),
                        "resolved config of variant " + trial.id.variant);
      record = methods_.get(trial.method, "variant " + trial.id.variant).run(spec, config);
      check_outcome(record);
    } catch (const AbortRun&) {
      return abort_run();
    } catch (const core::InputError&) {
      return abort_run();
    } catch (const std::exception& e) {
      record = error_record(e.what());
    } catch (...) {
      record = error_record("non-standard exception");
    }
    fill_identity(record, trial);
    record.commit = std::string(core::build_commit());
    record.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - trial_started).count();
    try {
      appender.append(record);
    } catch (...) {
      return abort_run();
    }
    const std::lock_guard<std::mutex> guard(state_mutex_);
    progress.trial_finished(record);
    ++summary_.ran;
    summary_.succeeded += record.success ? 1 : 0;
    if (--remaining_per_key_[trial.trial_key] == 0 && !keep_shared_) remove_shared(trial.trial_key);
    return true;
  }

  TrialSpec spec_of(const PlannedTrial& trial) const {
    TrialSpec spec;
    spec.experiment = definition_.name;
    spec.variant = trial.id.variant;
    spec.method = trial.method;
    spec.task = trial.id.task;
    spec.perturb = trial.id.perturb;
    spec.trial_index = trial.id.trial_index;
    spec.seed = trial.seed;
    spec.trial_key = trial.trial_key;
    spec.trial_dir = out_ / "trials" / trial.id.variant / trial.trial_key;
    spec.shared = shared_dirs_.at(trial.trial_key);
    return spec;
  }

  // Keeps the first error that ends the run (called inside its catch block) and stops it.
  bool abort_run() {
    const std::lock_guard<std::mutex> guard(state_mutex_);
    if (!fatal_) fatal_ = std::current_exception();
    stop_ = true;
    return false;
  }

  void remove_shared(const std::string& trial_key) const {
    std::error_code ignored;
    fs::remove_all(out_ / "shared" / trial_key, ignored);
  }

  // The finished file, sorted, so that the same definition gives the same trials.csv; then
  // the error count and the tables.
  void finish(const ChartOptions& chart) {
    TrialsCsv csv = read_trials_csv(csv_path_);
    std::vector<TrialRecord> records =
        combine_trial_records({{csv_path_.string(), std::move(csv.records)}});
    sort_in_definition_order(definition_, records);
    write_trials_csv(csv_path_, records);
    {
      std::error_code ignored;
      if (fs::is_empty(out_ / "shared", ignored)) fs::remove(out_ / "shared", ignored);
    }
    for (const auto& record : records)
      if (record.failure == core::TrialFailure::error && is_planned(definition_, record.id()))
        ++summary_.errors;
    if (options_.write_tables) {
      core::StageLog stage("tables", "of " + std::to_string(records.size()) + " trials");
      write_tables(out_, definition_, records, chart, log_);
    }
  }

  ExperimentDefinition definition_;
  const MethodRegistry& methods_;
  const RunOptions& options_;
  std::ostream& log_;
  const fs::path out_, csv_path_, definition_path_;
  bool keep_shared_ = false;
  std::map<std::string, std::string> variant_configs_;
  std::vector<TrialRecord> existing_;
  RunSummary summary_;
  std::vector<PlannedTrial> pending_;
  std::map<std::string, std::shared_ptr<SharedTrialDir>> shared_dirs_;
  std::map<std::string, int> remaining_per_key_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> stop_{false};
  std::mutex state_mutex_;  // progress, summary_, remaining_per_key_, fatal_
  std::exception_ptr fatal_;
};

}  // namespace

RunSummary run_experiment(ExperimentDefinition definition, const MethodRegistry& methods,
                          const RunOptions& options) {
  return ExperimentRun(std::move(definition), methods, options).run();
}

}  // namespace gv2r::exp
