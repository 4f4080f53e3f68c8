#include "core/common/log_sinks.hpp"

#include "core/common/progress_bar.hpp"

namespace gv2r::core {

LogLevel max_level(Verbosity verbosity) {
  switch (verbosity) {
    case Verbosity::quiet:
      return LogLevel::final;
    case Verbosity::verbose:
      return LogLevel::detail;
    case Verbosity::normal:
      break;
  }
  return LogLevel::info;
}

ConsoleLogSink::ConsoleLogSink(std::ostream& out, std::ostream& err, Verbosity verbosity, bool bar)
    : out_(out),
      err_(err),
      max_(max_level(verbosity)),
      bar_(bar && verbosity != Verbosity::quiet) {}

bool ConsoleLogSink::wants(LogLevel level) const { return level <= max_; }

void ConsoleLogSink::clear_bar() {
  if (!bar_drawn_) return;
  err_ << "\r\033[K" << std::flush;
  bar_drawn_ = false;
}

void ConsoleLogSink::write(LogLevel level, const std::string& stamp, const std::string& text) {
  if (!wants(level)) return;
  const std::lock_guard<std::mutex> guard(mutex_);
  clear_bar();
  if (level == LogLevel::result || level == LogLevel::final)
    out_ << text << "\n" << std::flush;
  else if (level == LogLevel::error)
    err_ << text << "\n" << std::flush;
  else
    err_ << stamp << " " << text << "\n" << std::flush;
}

void ConsoleLogSink::progress(const std::string& label, int done, int total, double elapsed_s) {
  if (!bar_) return;
  const std::lock_guard<std::mutex> guard(mutex_);
  err_ << "\r\033[K" << progress_bar_text(label, done, total, elapsed_s) << std::flush;
  bar_drawn_ = true;
}

FileLogSink::FileLogSink(std::filesystem::path path, bool append)
    : path_(std::move(path)), append_(append) {}

void FileLogSink::write(LogLevel, const std::string& stamp, const std::string& text) {
  const std::lock_guard<std::mutex> guard(mutex_);
  if (!opened_) {
    opened_ = true;
    std::error_code ignored;
    if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path(), ignored);
    file_.open(path_, std::ios::out | (append_ ? std::ios::app : std::ios::trunc));
  }
  if (file_) file_ << stamp << " " << text << "\n" << std::flush;
}

PrefixLogSink::PrefixLogSink(std::string prefix, std::shared_ptr<LogSink> target, LogLevel max)
    : prefix_(std::move(prefix)), target_(std::move(target)), max_(max) {}

bool PrefixLogSink::wants(LogLevel level) const { return level <= max_ && target_->wants(level); }

void PrefixLogSink::write(LogLevel level, const std::string& stamp, const std::string& text) {
  if (wants(level)) target_->write(level, stamp, prefix_ + " " + text);
}

}  // namespace gv2r::core
