#pragma once
// Subcommands register themselves here so that each lives in one file (cmd_<name>.cpp).

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "core/config/config.hpp"

namespace gv2r::app {

/// Adds a subcommand's options to `app` and returns the function that runs it; that
/// function returns the process exit code (0, 2 or 3; docs/architecture.md "Exit codes"; the
/// exit codes 2 and 4 also come from the exceptions main() maps).
using CommandSetup = std::function<std::function<int()>(CLI::App& app)>;

struct Command {
  std::string name;
  CommandSetup setup;
};

std::vector<Command>& command_registry();

/// Use at namespace scope: `static const bool kRegistered = register_command({...});`.
bool register_command(Command command);

/// Adds `--out DIR` to `command`: an output directory, created by the command. Before any
/// command runs, check_output_dirs() refuses a value that names an existing non-directory.
CLI::Option* add_output_dir_option(CLI::App& command, std::string& out,
                                   const std::string& description);
/// Throws InputError ("--out 'PATH': exists and is not a directory") for the parsed command
/// whose output directory is an existing file, symbolic link loop or other non-directory.
void check_output_dirs();

/// The URDF the gripper model is read from: robot.gripper_urdf, or `arm_urdf` when it is empty.
std::string gripper_urdf(const core::Config& config, const std::string& arm_urdf);

/// The `--config FILE` and `--set key=value` options every method command takes.
struct ConfigOptions {
  std::string config_file;
  std::vector<std::string> overrides;
  void add_to(CLI::App& command);
  /// Defaults, then the file, then the overrides, in that order, then the enumeration and
  /// range checks (core/pipeline/config_check.hpp). Throws one InputError listing every
  /// problem (unknown keys with the closest known key, values of the wrong kind, names not
  /// accepted, values out of range).
  core::Config resolve() const;
};

}  // namespace gv2r::app
