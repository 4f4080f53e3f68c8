#pragma once
// Progress of a run on stderr: a one-line bar with counts and ETA redrawn in place when the
// stream is a terminal, one plain line per finished trial otherwise (logs, CI, Slurm).

#include <chrono>
#include <ostream>
#include <string>

#include "experiments/trial.hpp"

namespace gv2r::exp {

enum class ProgressStyle { bar, lines, none };

/// `bar` when file descriptor `fd` is a terminal, else `lines`.
ProgressStyle progress_style_for_fd(int fd);

/// "4.2s", "42s", "3m05s", "1h02m"; "?" when not finite.
std::string format_duration(double seconds);

class ProgressReporter {
 public:
  /// `total`: trials this run will execute (already finished ones are not counted).
  ProgressReporter(std::ostream& out, ProgressStyle style, std::string experiment, int total);
  /// Call once per finished trial, from one thread at a time.
  void trial_finished(const TrialRecord& record);
  /// Ends the bar's line.
  void finish();

  int done() const { return done_; }

 private:
  std::string eta_text() const;
  std::ostream& out_;
  ProgressStyle style_;
  std::string experiment_;
  int total_ = 0;
  int done_ = 0;
  int succeeded_ = 0;
  int errors_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace gv2r::exp
