#pragma once
// The text of a one-line progress bar with elapsed time and ETA, and the duration format of
// progress lines ("4.2s", "42s", "3m05s", "1h02m").

#include <string>

namespace gv2r::core {

/// "4.2s", "42s", "3m05s", "1h02m"; "?" when not finite or negative.
std::string format_duration(double seconds);

/// "tracking c3 [#########...............] 12/40  1.2s  ETA 2.8s"; the ETA is the mean time per
/// step times the steps left ("?" before the first step).
std::string progress_bar_text(const std::string& label, int done, int total, double elapsed_s,
                              int width = 24);

}  // namespace gv2r::core
