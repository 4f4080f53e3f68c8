#include "experiments/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

#include "core/common/progress_bar.hpp"

namespace gv2r::exp {

ProgressStyle progress_style_for_fd(int fd) {
  return ::isatty(fd) ? ProgressStyle::bar : ProgressStyle::lines;
}

std::string format_duration(double seconds) { return core::format_duration(seconds); }

ProgressReporter::ProgressReporter(std::ostream& out, ProgressStyle style, std::string experiment,
                                   int total)
    : out_(out),
      style_(style),
      experiment_(std::move(experiment)),
      total_(total),
      start_(std::chrono::steady_clock::now()) {}

std::string ProgressReporter::eta_text() const {
  if (done_ == 0) return "?";
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return format_duration(elapsed / done_ * (total_ - done_));
}

void ProgressReporter::trial_finished(const TrialRecord& record) {
  ++done_;
  succeeded_ += record.success ? 1 : 0;
  errors_ += record.failure == core::TrialFailure::error ? 1 : 0;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (style_ == ProgressStyle::none) return;
  if (style_ == ProgressStyle::bar) {
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? kWidth * done_ / total_ : kWidth;
    const std::string errors = errors_ > 0 ? " (errors " + std::to_string(errors_) + ")" : "";
    char line[256];
    std::snprintf(line, sizeof(line), "\r%s [%s%s] %d/%d %3d%%  ok %d  fail %d%s  %s  ETA %s   ",
                  experiment_.c_str(), std::string(filled, '#').c_str(),
                  std::string(kWidth - filled, '.').c_str(), done_, total_,
                  total_ > 0 ? 100 * done_ / total_ : 100, succeeded_, done_ - succeeded_,
                  errors.c_str(), format_duration(elapsed).c_str(), eta_text().c_str());
    out_ << line << std::flush;
    return;
  }
  std::string outcome = record.success ? "success" : std::string(to_string(record.failure));
  if (!record.error.empty()) outcome += ": " + record.error;
  out_ << experiment_ << " [" << done_ << "/" << total_ << "] " << record.id().to_string()
       << " seed " << record.seed << ": " << outcome << " (" << format_duration(record.wall_time_s)
       << ", ETA " << eta_text() << ")\n"
       << std::flush;
}

void ProgressReporter::finish() {
  if (style_ == ProgressStyle::bar && done_ > 0) out_ << "\n" << std::flush;
}

}  // namespace gv2r::exp
