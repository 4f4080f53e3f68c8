#include "experiments/runner.hpp"

#include <atomic>
#include <chrono>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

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

}  // namespace

RunSummary run_experiment(ExperimentDefinition definition, const MethodRegistry& methods,
                          const RunOptions& options) {
  std::ostream& log = options.log ? *options.log : std::cerr;
  const auto started = std::chrono::steady_clock::now();
  core::require_input(!options.out_dir.empty(), "experiment: --out is required");
  core::require_input(options.workers >= 1,
                      "-j " + std::to_string(options.workers) + ": need at least one worker");
  core::require_input(options.retry_errors ? options.resume : true,
                      "--retry-errors needs --resume");
  if (options.trials_per_task > 0) {
    core::require_input(options.trials_per_task <= kSeedStridePerTask,
                        "--trials-per-task " + std::to_string(options.trials_per_task) +
                            ": at most " + std::to_string(kSeedStridePerTask));
    definition.trials_per_task = options.trials_per_task;
  }
  for (std::size_t i = 0; i < definition.variants.size(); ++i)
    methods.get(definition.variants[i].method,
                definition.name + ": variants[" + std::to_string(i) + "].method");
  const bool keep_shared = options.base_config.get<bool>("experiments.keep_shared_dirs");
  const ChartOptions chart = chart_options_from_config(options.base_config);

  // The resolved config of every variant, as text: each trial parses its own copy, so
  // concurrent trials never share YAML nodes.
  std::map<std::string, std::string> variant_configs;
  for (const auto& variant : definition.variants)
    variant_configs[variant.name] =
        resolve_variant_config(options.base_config, definition, variant).to_yaml();

  const fs::path& out = options.out_dir;
  const fs::path csv_path = out / "trials.csv";
  const fs::path definition_path = out / "definition.yaml";
  std::vector<TrialRecord> existing;
  if (fs::exists(csv_path)) {
    core::require_input(options.resume, csv_path.string() +
                                            " exists: pass --resume to continue that run, or "
                                            "choose another --out");
    if (fs::exists(definition_path)) {
      const auto previous = read_definition_file(definition_path, DefinitionChecks{nullptr, false});
      core::require_input(comparable_definition(previous) == comparable_definition(definition),
                          definition_path.string() +
                              ": that run used a different definition; resume it with the same "
                              "one, or choose another --out");
    }
    for (const auto& [name, text] : variant_configs) {
      const fs::path path = out / "config" / (name + ".yaml");
      core::require_input(!fs::exists(path) || comparable_variant_config(read_text(path)) ==
                                                   comparable_variant_config(text),
                          path.string() +
                              ": that run used a different configuration (--config/--set or "
                              "overrides); resume with the same, or choose another --out");
    }
    TrialsCsv csv = read_trials_csv(csv_path);
    if (csv.dropped_partial_line)
      log << "warning: " << csv_path.string() << " ended in a torn row; it is run again\n";
    existing = combine_trial_records({{csv_path.string(), std::move(csv.records)}});
    if (options.retry_errors)
      std::erase_if(existing,
                    [](const TrialRecord& r) { return r.failure == core::TrialFailure::error; });
    // A clean file (no torn row, no retried errors) before appending to it.
    write_trials_csv(csv_path, existing);
  }
  fs::create_directories(out);
  write_text_atomic(definition_path, definition_to_yaml(definition));
  for (const auto& [name, text] : variant_configs)
    write_text_atomic(out / "config" / (name + ".yaml"), text);

  // What is left to do, with one shared folder per trial key.
  RunSummary summary;
  const std::vector<PlannedTrial> plan = plan_trials(definition, options.shard);
  summary.planned = static_cast<int>(plan.size());
  std::set<TrialId> done;
  for (const auto& record : existing) done.insert(record.id());
  for (const auto& trial : plan) summary.already_done += done.count(trial.id) ? 1 : 0;
  const ReusedTrials reused = find_reusable_trials(options.reuse_dirs, plan, variant_configs, done);
  summary.reused = static_cast<int>(reused.records.size());
  for (const auto& record : reused.records) done.insert(record.id());
  std::vector<PlannedTrial> pending;
  for (const auto& trial : plan)
    if (!done.count(trial.id)) pending.push_back(trial);
  std::map<std::string, std::shared_ptr<SharedTrialDir>> shared_dirs;
  std::map<std::string, int> remaining_per_key;
  for (const auto& trial : pending) {
    auto& dir = shared_dirs[trial.trial_key];
    if (!dir) dir = std::make_shared<SharedTrialDir>(out / "shared" / trial.trial_key);
    ++remaining_per_key[trial.trial_key];
  }
  // Shared folders left by a killed run whose trials all finished meanwhile are not needed.
  if (!keep_shared)
    for (const auto& trial : plan)
      if (!remaining_per_key.count(trial.trial_key)) {
        std::error_code ignored;
        fs::remove_all(out / "shared" / trial.trial_key, ignored);
      }

  TrialsCsvAppender appender(csv_path);
  for (const auto& record : reused.records) appender.append(record);
  for (const auto& [dir, count] : reused.taken_per_dir)
    log << definition.name << ": " << count << " trials taken from " << dir.string()
        << " (same variant, seed and configuration)\n";
  core::log_info(definition.name + ": " + std::to_string(summary.planned) + " trials planned, " +
                 std::to_string(pending.size()) + " to run on " +
                 std::to_string(std::max(1, options.workers)) + " workers");
  ProgressReporter progress(log, options.progress, definition.name,
                            static_cast<int>(pending.size()));
  if (summary.already_done > 0)
    log << definition.name << ": " << summary.already_done << " of " << summary.planned
        << " trials already in " << csv_path.string() << "\n";

  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex state_mutex;  // progress, summary, remaining_per_key, fatal
  std::exception_ptr fatal;
  auto worker = [&] {
    while (!stop.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= pending.size()) return;
      const PlannedTrial& trial = pending[i];
      TrialSpec spec;
      spec.experiment = definition.name;
      spec.variant = trial.id.variant;
      spec.method = trial.method;
      spec.task = trial.id.task;
      spec.perturb = trial.id.perturb;
      spec.trial_index = trial.id.trial_index;
      spec.seed = trial.seed;
      spec.trial_key = trial.trial_key;
      spec.trial_dir = out / "trials" / trial.id.variant / trial.trial_key;
      spec.shared = shared_dirs.at(trial.trial_key);
      const auto trial_started = std::chrono::steady_clock::now();
      TrialRecord record;
      core::LogScope trial_log(trial_log_sinks(spec.trial_dir, trial.id, options.trial_console));
      try {
        core::Config config;
        config.merge_yaml(variant_configs.at(trial.id.variant),
                          "resolved config of variant " + trial.id.variant);
        record = methods.get(trial.method, "variant " + trial.id.variant).run(spec, config);
        check_outcome(record);
      } catch (const AbortRun&) {
        const std::lock_guard<std::mutex> guard(state_mutex);
        if (!fatal) fatal = std::current_exception();
        stop = true;
        return;
      } catch (const core::InputError&) {
        const std::lock_guard<std::mutex> guard(state_mutex);
        if (!fatal) fatal = std::current_exception();
        stop = true;
        return;
      } catch (const std::exception& e) {
        record = error_record(e.what());
      } catch (...) {
        record = error_record("non-standard exception");
      }
      fill_identity(record, trial);
      record.wall_time_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - trial_started).count();
      try {
        appender.append(record);
      } catch (...) {
        const std::lock_guard<std::mutex> guard(state_mutex);
        if (!fatal) fatal = std::current_exception();
        stop = true;
        return;
      }
      const std::lock_guard<std::mutex> guard(state_mutex);
      progress.trial_finished(record);
      ++summary.ran;
      summary.succeeded += record.success ? 1 : 0;
      if (--remaining_per_key[trial.trial_key] == 0 && !keep_shared) {
        std::error_code ignored;
        fs::remove_all(out / "shared" / trial.trial_key, ignored);
      }
    }
  };
  const int worker_count = std::max(1, std::min(options.workers, static_cast<int>(pending.size())));
  std::vector<std::thread> workers;
  for (int w = 0; w < worker_count; ++w) workers.emplace_back(worker);
  for (auto& thread : workers) thread.join();
  progress.finish();
  if (fatal) std::rethrow_exception(fatal);

  // The finished file, sorted, so the same definition gives the same trials.csv.
  TrialsCsv csv = read_trials_csv(csv_path);
  std::vector<TrialRecord> records =
      combine_trial_records({{csv_path.string(), std::move(csv.records)}});
  sort_in_definition_order(definition, records);
  write_trials_csv(csv_path, records);
  {
    std::error_code ignored;
    if (fs::is_empty(out / "shared", ignored)) fs::remove(out / "shared", ignored);
  }
  for (const auto& record : records)
    if (record.failure == core::TrialFailure::error && is_planned(definition, record.id()))
      ++summary.errors;
  if (options.write_tables) {
    core::StageLog stage("tables", "of " + std::to_string(records.size()) + " trials");
    write_tables(out, definition, records, chart, log);
  }
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return summary;
}

}  // namespace gv2r::exp
