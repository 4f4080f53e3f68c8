#pragma once
// The log of the current thread (docs/architecture.md "Logs and progress"): stage lines,
// results and per-frame detail. Lines go to the sinks a LogScope installed on this thread (the
// console, an output folder's log.txt); with none installed they go nowhere. Each line is
// stamped with the seconds since the outermost scope of the thread began ("[  1.2 s]").

#include <memory>
#include <string>
#include <vector>

namespace gv2r::core {

enum class LogLevel {
  error = 0,   ///< problems; always shown
  final = 1,   ///< a command's last line (the only other line shown with -q)
  result = 2,  ///< a command's summary
  info = 3,    ///< stages as they start and end (the default)
  detail = 4,  ///< per-frame detail (-v)
};

/// Where log lines go. Implementations must be safe to call from several threads when one
/// sink is installed on several threads (the console of a parallel experiment).
class LogSink {
 public:
  virtual ~LogSink() = default;
  /// Whether lines of `level` are written (callers skip formatting detail nobody reads).
  virtual bool wants(LogLevel level) const = 0;
  /// One line without its newline; `stamp` is "[  1.2 s]".
  virtual void write(LogLevel level, const std::string& stamp, const std::string& text) = 0;
  /// Progress of the running step: `done` of `total`, `elapsed_s` since the step's first
  /// progress call. Ignored unless the sink draws a bar.
  virtual void progress(const std::string& /*label*/, int /*done*/, int /*total*/,
                        double /*elapsed_s*/) {}
};

/// Installs sinks on the calling thread for its lifetime; the previous sinks come back when it
/// ends. Scopes nest: an inner scope replaces the sinks (add the outer ones to keep them).
class LogScope {
 public:
  explicit LogScope(std::vector<std::shared_ptr<LogSink>> sinks);
  ~LogScope();
  LogScope(const LogScope&) = delete;
  LogScope& operator=(const LogScope&) = delete;
  /// Adds a sink to this scope (e.g. log.txt once the output folder is known).
  void add(std::shared_ptr<LogSink> sink);

 private:
  struct State;
  std::unique_ptr<State> previous_;
};

/// The sinks installed on this thread (to hand them to an inner scope).
std::vector<std::shared_ptr<LogSink>> current_log_sinks();

void log_line(LogLevel level, const std::string& text);
inline void log_error(const std::string& text) { log_line(LogLevel::error, text); }
inline void log_final(const std::string& text) { log_line(LogLevel::final, text); }
inline void log_result(const std::string& text) { log_line(LogLevel::result, text); }
inline void log_info(const std::string& text) { log_line(LogLevel::info, text); }
inline void log_detail(const std::string& text) { log_line(LogLevel::detail, text); }
/// Whether any sink of this thread writes lines of `level`.
bool log_enabled(LogLevel level);
/// Progress of the running step (a bar with ETA on a terminal). A call with `done` 0 or a
/// new `label` restarts the step's clock.
void log_progress(const std::string& label, int done, int total);
/// Seconds since this thread's outermost LogScope began (0 without one).
double log_elapsed_s();

/// The pipeline stage this thread entered last (StageLog sets it; "" before any). Kept with or
/// without sinks: a failed run records it in trial.json.
std::string current_stage();
void set_current_stage(const std::string& stage);

}  // namespace gv2r::core
