#pragma once
// The log of `run`, `verify` and `experiment` (core/common/log.hpp): -q / -v, the console
// (stage lines and a progress bar on stderr when it is a terminal, plain lines otherwise; the
// summary on stdout) and DIR/log.txt, which keeps the verbose log whatever -q/-v say.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>

#include "core/common/log.hpp"
#include "core/common/log_sinks.hpp"

namespace gv2r::app {

struct LogOptions {
  bool quiet = false;
  bool verbose = false;
  /// Adds -q,--quiet and -v,--verbose (they exclude each other).
  void add_to(CLI::App& command);
  core::Verbosity verbosity() const;
};

class CommandLog {
 public:
  explicit CommandLog(const LogOptions& options);
  /// From now on every line also goes to `folder`/log.txt (verbose level), replacing an older
  /// log.txt or, with `append` (a resumed experiment), continuing it.
  void write_to(const std::filesystem::path& folder, bool append = false);
  /// The console sink (e.g. to forward a parallel trial's lines to it).
  std::shared_ptr<core::LogSink> console() const { return console_; }

 private:
  std::shared_ptr<core::LogSink> console_;
  core::LogScope scope_;
};

}  // namespace gv2r::app
