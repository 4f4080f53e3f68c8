#pragma once
// One stage of a command as it starts and ends (docs/architecture.md "Logs and progress"):
//   [   1.2 s] tracking c3 (4/5) ...
//   [   2.0 s] tracking c3: 40 frames, 18 of 20 anchors visible at the end (0.8 s)
// Entering a stage sets the thread's current_stage() (what a failed run records).

#include <exception>
#include <string>

#include "core/common/stopwatch.hpp"

namespace gv2r::core {

class StageLog {
 public:
  /// Logs "<stage> <what> ..." at info and makes `stage` the thread's current stage.
  explicit StageLog(std::string stage, std::string what = "");
  /// Logs "<label>: <outcome> (<seconds> s)" (or "<label> done (...)" without an outcome).
  void done(const std::string& outcome = "");
  /// Without done(): "<label> failed (...)" when an exception leaves, else "<label> done".
  ~StageLog();
  StageLog(const StageLog&) = delete;
  StageLog& operator=(const StageLog&) = delete;

  double elapsed_s() const { return seconds_since(start_); }
  const std::string& label() const { return label_; }

 private:
  std::string label_;
  SteadyClock::time_point start_;
  int exceptions_at_start_;
  bool done_ = false;
};

}  // namespace gv2r::core
