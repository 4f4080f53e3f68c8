#include "apps/genvid2robot/command_log.hpp"

#include <unistd.h>

#include <iostream>

namespace gv2r::app {

void LogOptions::add_to(CLI::App& command) {
  auto* quiet_flag = command.add_flag("-q,--quiet", quiet,
                                      "Print only errors and the final line (run: the "
                                      "outcome and the report's path; log.txt in the output "
                                      "folder still holds the full log)");
  auto* verbose_flag = command.add_flag("-v,--verbose", verbose,
                                        "Also print per-frame detail (tracking, PnP per frame)");
  quiet_flag->excludes(verbose_flag);
}

core::Verbosity LogOptions::verbosity() const {
  if (quiet) return core::Verbosity::quiet;
  return verbose ? core::Verbosity::verbose : core::Verbosity::normal;
}

CommandLog::CommandLog(const LogOptions& options)
    : console_(std::make_shared<core::ConsoleLogSink>(std::cout, std::cerr, options.verbosity(),
                                                      ::isatty(STDERR_FILENO) != 0)),
      scope_({console_}) {}

void CommandLog::write_to(const std::filesystem::path& folder, bool append) {
  scope_.add(std::make_shared<core::FileLogSink>(folder / "log.txt", append));
}

}  // namespace gv2r::app
