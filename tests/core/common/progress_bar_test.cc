// The progress bar's text (core/common/progress_bar.hpp): fill, counts, elapsed time and ETA.

#include "core/common/progress_bar.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gv2r::core {
namespace {

TEST(ProgressBar, FillCountsAndEta) {
  // 1 of 4 steps in 2 s: 3 steps left at 2 s each.
  EXPECT_EQ(progress_bar_text("videogen", 1, 4, 2.0, 8), "videogen [##......] 1/4  2.0s  ETA 6.0s");
  EXPECT_EQ(progress_bar_text("x", 4, 4, 12.0, 4), "x [####] 4/4  12s  ETA 0.0s");
  // No step done yet: no ETA; counts beyond the total are clamped.
  EXPECT_EQ(progress_bar_text("x", 0, 4, 1.0, 4), "x [....] 0/4  1.0s  ETA ?");
  EXPECT_EQ(progress_bar_text("x", 9, 4, 1.0, 4), "x [####] 4/4  1.0s  ETA 0.0s");
}

TEST(ProgressBar, Durations) {
  EXPECT_EQ(format_duration(4.24), "4.2s");
  EXPECT_EQ(format_duration(42.0), "42s");
  EXPECT_EQ(format_duration(185.0), "3m05s");
  EXPECT_EQ(format_duration(3720.0), "1h02m");
  EXPECT_EQ(format_duration(NAN), "?");
  EXPECT_EQ(format_duration(-1.0), "?");
}

}  // namespace
}  // namespace gv2r::core
