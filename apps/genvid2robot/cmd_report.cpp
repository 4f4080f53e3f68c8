// `genvid2robot report DIR [--out FILE] [--urdf FILE] [--trial-reports]`: the report of a trial
// folder (experiments/report/trial_report.hpp) or of an experiment folder
// (experiments/report/experiment_report.hpp), one self-contained HTML file. Exit 0 when written
// (also when pieces of the folder are missing: the report says which), 2 when DIR is neither
// folder or the file cannot be written.

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "apps/genvid2robot/command_registry.hpp"
#include "core/common/error.hpp"
#include "experiments/report/experiment_report.hpp"
#include "experiments/report/trial_report.hpp"

namespace gv2r::app {
namespace {

struct ReportArguments {
  std::string dir;
  std::string out;
  std::string urdf;
  bool trial_reports = false;
};

std::filesystem::path write_report(const ReportArguments& args) {
  const std::filesystem::path dir = args.dir;
  if (std::filesystem::is_regular_file(dir / "trial.json"))
    return exp::write_trial_report(dir, args.out, args.urdf);
  core::require_input(exp::is_experiment_folder(dir),
                      dir.string() +
                          ": not a trial folder (no trial.json) nor an experiment folder (no "
                          "trials.csv and definition.yaml)");
  return exp::write_experiment_report(dir, {args.out, args.trial_reports, args.urdf}, std::cerr);
}

const bool kRegistered = register_command(
    {"report", [](CLI::App& app) -> std::function<int()> {
       auto args = std::make_shared<ReportArguments>();
       auto* cmd = app.add_subcommand(
           "report",
           "Writes the report of a `run` output folder (a trial) or of an `experiment` output "
           "folder: one HTML file (no network, no script). A trial's report shows the outcome, "
           "the first frame with masks, anchors, grasp and TCP path, a contact sheet of the "
           "candidates, per-frame reprojection error, inliers and validity, the recovered (and, "
           "in the twin, true) object motion, the executed TCP and joint trajectories against the "
           "joint limits, and the depth compensation. An experiment's report shows the "
           "experiment and its variants, how many planned trials ran, every table of the "
           "definition, success rates per method (and task) with n/N and 95 % Wilson intervals, "
           "outcome classes as stacked bars, and a link to each trial's report. Missing pieces "
           "are noted in the report. Exit 0 written, 2 neither a trial nor an experiment folder.");
       cmd->add_option("DIR", args->dir,
                       "Output folder of `genvid2robot run` (holds trial.json) or of `genvid2robot "
                       "experiment` (holds trials.csv and definition.yaml)")
           ->required();
       cmd->add_option("--out", args->out, "Report file (default DIR/report.html)");
       cmd->add_option("--urdf", args->urdf,
                       "Robot description for the joint limits (default the RM75 model)");
       cmd->add_flag("--trial-reports", args->trial_reports,
                     "Experiment folder: also write the report of every trial folder that holds "
                     "a trial.json (trials/<variant>/<trial_key>/report.html)");
       return [args] {
         const auto path = write_report(*args);
         std::printf("report: %s\n", path.string().c_str());
         return 0;
       };
     }});

}  // namespace
}  // namespace gv2r::app
