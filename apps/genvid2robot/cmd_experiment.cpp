// `genvid2robot experiment FILE.yaml --out DIR`: runs every trial of an experiment definition
// (experiments/*.yaml) on worker threads, appends each finished trial to DIR/trials.csv and
// writes the tables and the experiment report (DIR/report.html; with --trial-reports also each
// trial's report). Exit 0 when every trial ran (whatever its outcome), 1 when a trial
// function raised an internal error (recorded in trials.csv), 2 on a bad definition or usage.
// With --reference FILE the run is then compared with a committed reference (the regression
// gate, experiments/regression_reference.hpp): exit 3 with every difference named when it
// differs; --update-reference writes FILE from the run instead.

#include <unistd.h>

#include <sstream>
#include <string>
#include <vector>

#include "apps/genvid2robot/command_log.hpp"
#include "apps/genvid2robot/command_registry.hpp"
#include "core/common/error.hpp"
#include "core/common/stage_log.hpp"
#include "core/io/json_file.hpp"
#include "experiments/definition.hpp"
#include "experiments/method_registry.hpp"
#include "experiments/progress.hpp"
#include "experiments/regression_reference.hpp"
#include "experiments/report/experiment_report.hpp"
#include "experiments/runner.hpp"
#include "experiments/tables_output.hpp"

namespace gv2r::app {
namespace {

struct ExperimentOptions {
  std::string definition;
  std::string out;
  int workers = 1;
  bool resume = false;
  std::vector<std::string> reuse;
  bool retry_errors = false;
  std::string shard;
  int trials_per_task = 0;
  std::string progress = "auto";
  bool trial_reports = false;
  std::string reference;
  bool update_reference = false;
  ConfigOptions config;
  LogOptions log;
};

exp::ProgressStyle progress_style(const std::string& name) {
  if (name == "auto") return exp::progress_style_for_fd(STDERR_FILENO);
  if (name == "bar") return exp::ProgressStyle::bar;
  if (name == "lines") return exp::ProgressStyle::lines;
  if (name == "none") return exp::ProgressStyle::none;
  throw core::InputError("--progress " + name + ": expected auto, bar, lines or none");
}

// The regression gate after the run: 0 when the trials agree with the reference (or it was
// written), 3 with each difference logged when they do not.
int check_reference(const ExperimentOptions& options, const std::string& experiment) {
  std::ostringstream warnings;
  const std::vector<exp::TrialRecord> records =
      exp::read_experiment_trials(std::filesystem::path(options.out) / "trials.csv", warnings);
  if (options.update_reference) {
    core::write_json_file(options.reference, exp::make_reference(experiment, records));
    core::log_final("reference of " + std::to_string(records.size()) + " trials written to " +
                    options.reference);
    return 0;
  }
  const std::vector<std::string> problems =
      exp::compare_with_reference(core::read_json_file(options.reference), records);
  if (problems.empty()) {
    core::log_final(experiment + ": the " + std::to_string(records.size()) +
                    " trials agree with the reference " + options.reference);
    return 0;
  }
  for (const std::string& problem : problems) core::log_error("regression: " + problem);
  core::log_error("genvid2robot: " + std::to_string(problems.size()) +
                  " differences from the reference " + options.reference +
                  " (a deliberate change: run again with --update-reference)");
  return 3;
}

int run(const ExperimentOptions& options) {
  CommandLog log(options.log);
  core::require_input(options.reference.empty() || options.update_reference ||
                          std::filesystem::is_regular_file(options.reference),
                      "--reference " + options.reference + ": no such file");
  const auto& methods = exp::MethodRegistry::global();
  exp::ExperimentDefinition definition =
      exp::read_definition_file(options.definition, exp::DefinitionChecks{&methods, true});
  exp::RunOptions run;
  run.out_dir = options.out;
  run.workers = options.workers;
  run.resume = options.resume;
  run.retry_errors = options.retry_errors;
  for (const auto& dir : options.reuse) run.reuse_dirs.emplace_back(dir);
  if (!options.shard.empty()) run.shard = exp::parse_shard(options.shard);
  core::require_input(options.trials_per_task >= 0, "--trials-per-task must be positive");
  run.trials_per_task = options.trials_per_task;
  run.base_config = options.config.resolve();
  run.progress = options.log.quiet ? exp::ProgressStyle::none : progress_style(options.progress);
  if (options.log.verbose) run.trial_console = log.console();
  log.write_to(options.out, /*append=*/options.resume);
  const exp::RunSummary summary = exp::run_experiment(definition, methods, run);
  {
    core::StageLog stage("report", options.trial_reports ? "with the trial reports" : "");
    exp::write_experiment_report(options.out, {{}, options.trial_reports, {}}, std::cerr);
  }
  std::ostringstream line;
  line << definition.name << ": " << summary.planned << " trials planned";
  if (run.shard.count > 1) line << " in shard " << options.shard;
  line << ", " << summary.already_done << " already done, ";
  if (!run.reuse_dirs.empty()) line << summary.reused << " taken from --reuse, ";
  line << summary.ran << " run (" << summary.succeeded << " succeeded) in "
       << exp::format_duration(summary.wall_time_s) << "; results in " << options.out;
  core::log_final(line.str());
  if (summary.errors > 0) {
    core::log_error("genvid2robot: " + std::to_string(summary.errors) +
                    " trials raised an internal error (see the error column of " + options.out +
                    "/trials.csv); run them again with --resume --retry-errors");
    return 1;
  }
  return options.reference.empty() ? 0 : check_reference(options, definition.name);
}

const bool kRegistered = register_command(
    {"experiment", [](CLI::App& app) -> std::function<int()> {
       auto options = std::make_shared<ExperimentOptions>();
       auto* cmd = app.add_subcommand(
           "experiment",
           "Run an experiment definition (experiments/*.yaml): every trial of every variant, "
           "in parallel, each finished trial appended to DIR/trials.csv, then the tables "
           "(Markdown, CSV, LaTeX), the charts and the experiment report DIR/report.html (tables, "
           "charts and links to the trial reports; `genvid2robot report DIR` rewrites it). "
           "DIR/log.txt keeps the run's log and each "
           "trial folder its own log.txt (-v also prints the trials' stage lines, prefixed with "
           "the trial). Method '" +
               std::string(exp::kNullMethodName) +
               "' is a built-in dry run that executes nothing (every trial: not_run). Exit 0 "
               "when every trial ran (whatever its outcome), 1 when a trial raised an internal "
               "error, 2 on a bad definition or usage, 3 when --reference FILE differs from the "
               "run (each difference named).");
       cmd->add_option("definition", options->definition, "Experiment definition (YAML)")
           ->required();
       add_output_dir_option(*cmd, options->out, "Output folder")->required();
       cmd->add_option("-j,--jobs", options->workers, "Trials run concurrently (worker threads)")
           ->capture_default_str();
       cmd->add_flag("--resume", options->resume,
                     "Continue the run in --out: skip the trials already in its trials.csv");
       cmd->add_flag("--retry-errors", options->retry_errors,
                     "With --resume: run again the trials recorded with an internal error");
       cmd->add_option("--reuse", options->reuse,
                       "Take finished trials from another run's folder instead of running them: "
                       "rows of the same variant, task, level, trial and seed whose variant was "
                       "resolved to the same configuration (repeatable)");
       cmd->add_option("--shard", options->shard,
                       "Run only slice i of N (i/N, 0 <= i < N; all variants of a trial stay "
                       "in one slice); combine the slices with `genvid2robot merge`");
       cmd->add_option("--trials-per-task", options->trials_per_task,
                       "Replace the definition's trials per task (quick runs)");
       cmd->add_option("--progress", options->progress,
                       "auto (a bar on a terminal, lines otherwise), bar, lines or none")
           ->capture_default_str();
       cmd->add_flag("--trial-reports", options->trial_reports,
                     "Also write each trial's report (trials/<variant>/<trial_key>/report.html, "
                     "linked from DIR/report.html)");
       auto* reference =
           cmd->add_option("--reference", options->reference,
                           "Compare the run with this reference (the regression gate): every "
                           "trial's outcome, and each variant's mean statistics within 3 "
                           "standard errors of the reference's trials; exit 3 naming each "
                           "difference");
       cmd->add_flag("--update-reference", options->update_reference,
                     "Write the --reference file from this run instead of comparing")
           ->needs(reference);
       options->config.add_to(*cmd);
       options->log.add_to(*cmd);
       return [options] { return run(*options); };
     }});

}  // namespace
}  // namespace gv2r::app
