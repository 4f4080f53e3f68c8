#include "apps/genvid2robot/command_registry.hpp"

#include "core/common/error.hpp"
#include "core/pipeline/config_check.hpp"

namespace gv2r::app {

std::vector<Command>& command_registry() {
  static std::vector<Command> commands;
  return commands;
}

bool register_command(Command command) {
  command_registry().push_back(std::move(command));
  return true;
}

void ConfigOptions::add_to(CLI::App& command) {
  command.add_option("--config", config_file,
                     "YAML file overriding any subset of the default parameters");
  command
      .add_option("--set", overrides,
                  "Override one parameter, e.g. --set verify.eps_mean_px=4 (repeatable)")
      ->take_all();
}

core::Config ConfigOptions::resolve() const {
  core::Config config;
  std::vector<std::string> problems;
  if (!config_file.empty()) config.merge_file(config_file, problems);
  for (const auto& assignment : overrides) config.set(assignment, problems);
  for (auto& problem : core::config_problems(config)) problems.push_back(std::move(problem));
  if (!problems.empty()) throw core::InputError(core::join_problems(problems));
  return config;
}

}  // namespace gv2r::app
