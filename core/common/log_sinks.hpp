#pragma once
// The sinks of core/common/log.hpp: the console (stage lines on the error stream, a progress
// bar when it is a terminal, the summary on the output stream), a log file that keeps every
// level (an output folder's log.txt), and a prefix for lines forwarded from a parallel trial.

#include <filesystem>
#include <fstream>
#include <mutex>
#include <ostream>

#include "core/common/log.hpp"

namespace gv2r::core {

/// -q: errors and the final line; default: + summary and stages; -v: + per-frame detail.
enum class Verbosity { quiet, normal, verbose };
LogLevel max_level(Verbosity verbosity);

class ConsoleLogSink final : public LogSink {
 public:
  /// result and final lines go to `out` unstamped; error, info and detail to `err` (info and
  /// detail stamped). `bar`: draw progress in place on `err` (a terminal), else ignore it.
  ConsoleLogSink(std::ostream& out, std::ostream& err, Verbosity verbosity, bool bar);
  bool wants(LogLevel level) const override;
  void write(LogLevel level, const std::string& stamp, const std::string& text) override;
  void progress(const std::string& label, int done, int total, double elapsed_s) override;

 private:
  void clear_bar();
  std::ostream& out_;
  std::ostream& err_;
  LogLevel max_;
  bool bar_;
  bool bar_drawn_ = false;
  std::mutex mutex_;
};

/// Every line of every level, stamped, written to `path` (its folder is created on the first
/// line; an existing file is replaced, or appended to with `append`; a file that cannot be
/// opened is skipped silently: the log never fails a run).
class FileLogSink final : public LogSink {
 public:
  explicit FileLogSink(std::filesystem::path path, bool append = false);
  bool wants(LogLevel) const override { return true; }
  void write(LogLevel level, const std::string& stamp, const std::string& text) override;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  bool append_;
  std::ofstream file_;
  bool opened_ = false;
  std::mutex mutex_;
};

/// Forwards lines up to `max` to `target` as "<prefix> <text>" (no progress).
class PrefixLogSink final : public LogSink {
 public:
  PrefixLogSink(std::string prefix, std::shared_ptr<LogSink> target, LogLevel max);
  bool wants(LogLevel level) const override;
  void write(LogLevel level, const std::string& stamp, const std::string& text) override;

 private:
  std::string prefix_;
  std::shared_ptr<LogSink> target_;
  LogLevel max_;
};

}  // namespace gv2r::core
