#include "core/common/stage_log.hpp"

#include <cstdio>

#include "core/common/log.hpp"

namespace gv2r::core {
namespace {

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof(text), "(%.1f s)", s);
  return text;
}

}  // namespace

StageLog::StageLog(std::string stage, std::string what)
    : label_(what.empty() ? stage : stage + " " + what),
      start_(SteadyClock::now()),
      exceptions_at_start_(std::uncaught_exceptions()) {
  set_current_stage(stage);
  log_info(label_ + " ...");
}

void StageLog::done(const std::string& outcome) {
  if (done_) return;
  done_ = true;
  log_info(outcome.empty() ? label_ + " done " + seconds_text(elapsed_s())
                           : label_ + ": " + outcome + " " + seconds_text(elapsed_s()));
}

StageLog::~StageLog() {
  if (done_) return;
  if (std::uncaught_exceptions() > exceptions_at_start_)
    log_info(label_ + " failed " + seconds_text(elapsed_s()));
  else
    done();
}

}  // namespace gv2r::core
