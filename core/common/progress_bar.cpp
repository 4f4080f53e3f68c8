#include "core/common/progress_bar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gv2r::core {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buffer[32];
  if (seconds < 10.0)
    std::snprintf(buffer, sizeof(buffer), "%.1fs", seconds);
  else if (s < 60)
    std::snprintf(buffer, sizeof(buffer), "%lds", s);
  else if (s < 3600)
    std::snprintf(buffer, sizeof(buffer), "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buffer, sizeof(buffer), "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  return buffer;
}

std::string progress_bar_text(const std::string& label, int done, int total, double elapsed_s,
                              int width) {
  const int clamped = std::clamp(done, 0, std::max(total, 0));
  const int filled = total > 0 ? width * clamped / total : width;
  const double eta = clamped > 0 ? elapsed_s / clamped * (total - clamped) : NAN;
  return label + " [" + std::string(static_cast<size_t>(filled), '#') +
         std::string(static_cast<size_t>(width - filled), '.') + "] " + std::to_string(clamped) +
         "/" + std::to_string(total) + "  " + format_duration(elapsed_s) + "  ETA " +
         format_duration(eta);
}

}  // namespace gv2r::core
