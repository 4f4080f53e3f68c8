#include "core/common/log.hpp"

#include <chrono>
#include <cstdio>

namespace gv2r::core {
namespace {

using Clock = std::chrono::steady_clock;

struct ThreadLog {
  std::vector<std::shared_ptr<LogSink>> sinks;
  int depth = 0;
  Clock::time_point start = Clock::now();
  std::string progress_label;
  Clock::time_point progress_start = Clock::now();
  std::string stage;
};

ThreadLog& thread_log() {
  thread_local ThreadLog log;
  return log;
}

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

}  // namespace

struct LogScope::State {
  std::vector<std::shared_ptr<LogSink>> sinks;
};

LogScope::LogScope(std::vector<std::shared_ptr<LogSink>> sinks)
    : previous_(std::make_unique<State>()) {
  ThreadLog& log = thread_log();
  previous_->sinks = std::move(log.sinks);
  log.sinks = std::move(sinks);
  if (log.depth++ == 0) {
    log.start = Clock::now();
    log.stage.clear();
  }
}

LogScope::~LogScope() {
  ThreadLog& log = thread_log();
  log.sinks = std::move(previous_->sinks);
  --log.depth;
}

void LogScope::add(std::shared_ptr<LogSink> sink) {
  if (sink) thread_log().sinks.push_back(std::move(sink));
}

std::vector<std::shared_ptr<LogSink>> current_log_sinks() { return thread_log().sinks; }

bool log_enabled(LogLevel level) {
  for (const auto& sink : thread_log().sinks)
    if (sink->wants(level)) return true;
  return false;
}

double log_elapsed_s() {
  const ThreadLog& log = thread_log();
  return log.depth > 0 ? seconds_between(log.start, Clock::now()) : 0.0;
}

void log_line(LogLevel level, const std::string& text) {
  ThreadLog& log = thread_log();
  if (log.sinks.empty()) return;
  char stamp[32];
  std::snprintf(stamp, sizeof(stamp), "[%6.1f s]", log_elapsed_s());
  for (const auto& sink : log.sinks)
    if (sink->wants(level)) sink->write(level, stamp, text);
}

void log_progress(const std::string& label, int done, int total) {
  ThreadLog& log = thread_log();
  if (log.sinks.empty()) return;
  const auto now = Clock::now();
  if (done <= 0 || label != log.progress_label) {
    log.progress_label = label;
    log.progress_start = now;
  }
  const double elapsed = seconds_between(log.progress_start, now);
  for (const auto& sink : log.sinks) sink->progress(label, done, total, elapsed);
}

std::string current_stage() { return thread_log().stage; }

void set_current_stage(const std::string& stage) { thread_log().stage = stage; }

}  // namespace gv2r::core
