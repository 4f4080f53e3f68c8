// `genvid2robot merge DIR... --out DIR`: combines the trials.csv of several runs of one
// definition (shards, see `experiment --shard`) and regenerates the tables and the experiment
// report.

#include <iostream>

#include "apps/genvid2robot/command_registry.hpp"
#include "experiments/merge.hpp"
#include "experiments/report/experiment_report.hpp"
#include "experiments/tables_output.hpp"

namespace gv2r::app {
namespace {

struct MergeOptions {
  std::vector<std::string> inputs;
  std::string out;
  ConfigOptions config;
};

const bool kRegistered = register_command(
    {"merge", [](CLI::App& app) -> std::function<int()> {
       auto options = std::make_shared<MergeOptions>();
       auto* cmd = app.add_subcommand(
           "merge",
           "Merge the outputs of several runs of one experiment (e.g. its shards): rows sorted "
           "in definition order, identical duplicates collapsed, conflicting duplicates an "
           "error; then the tables and the experiment report (OUT/report.html)");
       cmd->add_option("inputs", options->inputs, "Run folders (each with trials.csv)")->required();
       add_output_dir_option(*cmd, options->out, "Output folder (may be one of the inputs)")
           ->required();
       options->config.add_to(*cmd);
       return [options] {
         std::vector<std::filesystem::path> inputs(options->inputs.begin(), options->inputs.end());
         const auto chart = exp::ChartOptions::from_config(options->config.resolve());
         const auto summary = exp::merge_runs(inputs, options->out, chart, std::cerr);
         exp::write_experiment_report(options->out, {}, std::cerr);
         std::cout << "merged " << summary.inputs << " runs: " << summary.rows_read
                   << " rows read, " << summary.rows_written << " trials written ("
                   << summary.planned << " planned) to " << options->out << "/trials.csv\n";
         return 0;
       };
     }});

}  // namespace
}  // namespace gv2r::app
