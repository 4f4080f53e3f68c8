// `genvid2robot tables DIR`: regenerates the tables of a finished (or partial) experiment run
// from DIR/trials.csv alone, without running anything.

#include <iostream>

#include "apps/genvid2robot/command_registry.hpp"
#include "experiments/tables_output.hpp"

namespace gv2r::app {
namespace {

struct TablesOptions {
  std::string dir;
  std::string definition;
  ConfigOptions config;
};

const bool kRegistered = register_command(
    {"tables", [](CLI::App& app) -> std::function<int()> {
       auto options = std::make_shared<TablesOptions>();
       auto* cmd = app.add_subcommand(
           "tables",
           "Regenerate an experiment's tables (Markdown, CSV, LaTeX) and charts (success rates; "
           "failure classes when a table has them) from "
           "DIR/trials.csv (a trial's repeated row counts once; rows that disagree: exit 2)");
       cmd->add_option("dir", options->dir, "Experiment output folder")->required();
       cmd->add_option("--definition", options->definition,
                       "Table layout from this definition instead of DIR/definition.yaml "
                       "(trials it does not plan are ignored)");
       options->config.add_to(*cmd);
       return [options] {
         const auto chart = exp::ChartOptions::from_config(options->config.resolve());
         const auto written =
             exp::regenerate_tables(options->dir, options->definition, chart, std::cerr);
         for (const auto& path : written) std::cout << path.string() << "\n";
         return 0;
       };
     }});

}  // namespace
}  // namespace gv2r::app
