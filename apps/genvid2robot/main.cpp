// genvid2robot: turns generated videos into verified robot trajectories.
// Exit codes: 0 success, 2 bad input or usage, 3 no executable trajectory, 4 hardware fault,
// 1 internal error.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>

#include "apps/genvid2robot/command_registry.hpp"
#include "core/common/build_commit.hpp"
#include "core/common/error.hpp"

int main(int argc, char** argv) {
  // FFmpeg's own log lines (e.g. "moov atom not found") would break the one-line error
  // contract; our messages name the file instead. Set OPENCV_FFMPEG_LOGLEVEL to see them.
  setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", /*overwrite=*/0);
  CLI::App app{
      "genvid2robot: generated videos -> rigid-geometric verification -> robot trajectories.\n"
      "Exit codes: 0 success, 2 bad input, 3 no executable trajectory or task not achieved, 4 "
      "hardware fault (the arm was stopped, or the message says to use the emergency stop), 1 "
      "internal error."};
  app.require_subcommand(1);
  app.set_version_flag(
      "--version", "genvid2robot 0.1.0 (commit " + std::string(gv2r::core::build_commit()) + ")");

  auto& commands = gv2r::app::command_registry();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> runners;
  for (auto& command : commands) {
    // setup() creates the subcommand on `app` and returns its runner.
    auto runner = command.setup(app);
    runners.emplace_back(app.get_subcommand(command.name), std::move(runner));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    gv2r::app::check_output_dirs();
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
  } catch (const gv2r::core::InputError& e) {
    std::cerr << "genvid2robot: error: " << e.what() << "\n";
    return 2;
  } catch (const gv2r::core::HardwareFault& e) {
    std::cerr << "genvid2robot: hardware fault: " << e.what() << "\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "genvid2robot: internal error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
