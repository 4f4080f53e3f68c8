#include "apps/genvid2robot/command_registry.hpp"

#include <filesystem>
#include <system_error>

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

namespace {

struct OutputDir {
  const CLI::App* command;
  const std::string* value;
};

std::vector<OutputDir>& output_dirs() {
  static std::vector<OutputDir> dirs;
  return dirs;
}

}  // namespace

CLI::Option* add_output_dir_option(CLI::App& command, std::string& out,
                                   const std::string& description) {
  output_dirs().push_back({&command, &out});
  return command.add_option("--out", out, description);
}

void check_output_dirs() {
  for (const auto& [command, value] : output_dirs()) {
    if (!command->parsed() || value->empty()) continue;
    std::error_code ec;
    if (std::filesystem::symlink_status(*value, ec).type() == std::filesystem::file_type::not_found)
      continue;  // created by the command
    const auto status = std::filesystem::status(*value, ec);
    if (ec)  // a dangling link or a link loop
      throw core::InputError("--out '" + *value + "': " + ec.message());
    if (!std::filesystem::is_directory(status))
      throw core::InputError("--out '" + *value + "': exists and is not a directory");
  }
}

std::string gripper_urdf(const core::Config& config, const std::string& arm_urdf) {
  const auto configured = config.get<std::string>("robot.gripper_urdf");
  return configured.empty() ? arm_urdf : configured;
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
