// `genvid2robot report TRIAL_DIR [--out FILE] [--urdf FILE]`: the trial report, one
// self-contained HTML file (experiments/report/trial_report.hpp). Exit 0 when written (also
// when pieces of the folder are missing: the report says which), 2 when TRIAL_DIR is not a
// trial folder or the file cannot be written.

#include <cstdio>

#include "apps/genvid2robot/command_registry.hpp"
#include "experiments/report/trial_report.hpp"

namespace gv2r::app {
namespace {

struct ReportArguments {
  std::string trial_dir;
  std::string out;
  std::string urdf;
};

const bool kRegistered = register_command(
    {"report", [](CLI::App& app) -> std::function<int()> {
       auto args = std::make_shared<ReportArguments>();
       auto* cmd = app.add_subcommand(
           "report",
           "Writes the trial report of a `run` output folder: one HTML file (no network, no "
           "script) with the outcome, the first frame with masks, anchors, grasp and TCP path, "
           "a contact sheet of the candidates, per-frame reprojection error, inliers and "
           "validity, the recovered (and, in the twin, true) object motion, the executed TCP "
           "and joint trajectories against the joint limits, and the depth compensation. "
           "Missing pieces are noted in the report. Exit 0 written, 2 not a trial folder.");
       cmd->add_option("TRIAL_DIR", args->trial_dir, "Output folder of `genvid2robot run`")
           ->required();
       cmd->add_option("--out", args->out, "Report file (default TRIAL_DIR/report.html)");
       cmd->add_option("--urdf", args->urdf,
                       "Robot description for the joint limits (default the RM75 model)");
       return [args] {
         const auto path = exp::write_trial_report(args->trial_dir, args->out, args->urdf);
         std::printf("report: %s\n", path.string().c_str());
         return 0;
       };
     }});

}  // namespace
}  // namespace gv2r::app
