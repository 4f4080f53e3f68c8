#include "experiments/progress.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace gv2r::exp {
namespace {

TrialRecord finished(int index, bool success) {
  TrialRecord r;
  r.variant = "genvid2robot";
  r.task = "pouring";
  r.perturb = "fixed";
  r.trial_index = index;
  r.seed = 1000 + static_cast<std::uint64_t>(index);
  r.success = success;
  r.failure = success ? core::TrialFailure::none : core::TrialFailure::workspace_limit;
  r.wall_time_s = 2.5;
  return r;
}

TEST(Progress, Durations) {
  EXPECT_EQ(format_duration(4.25), "4.2s");
  EXPECT_EQ(format_duration(42), "42s");
  EXPECT_EQ(format_duration(185), "3m05s");
  EXPECT_EQ(format_duration(3720), "1h02m");
  EXPECT_EQ(format_duration(std::nan("")), "?");
}

TEST(Progress, PlainLinesOnePerTrial) {
  std::ostringstream out;
  ProgressReporter progress(out, ProgressStyle::lines, "main", 2);
  progress.trial_finished(finished(0, true));
  progress.trial_finished(finished(1, false));
  progress.finish();
  const std::string text = out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find("main [1/2] genvid2robot/pouring/fixed/0 seed 1000: success (2.5s, ETA"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("main [2/2] genvid2robot/pouring/fixed/1 seed 1001: workspace_limit"),
            std::string::npos);
}

TEST(Progress, BarRedrawsOneLine) {
  std::ostringstream out;
  ProgressReporter progress(out, ProgressStyle::bar, "main", 4);
  progress.trial_finished(finished(0, true));
  progress.trial_finished(finished(1, false));
  progress.finish();
  const std::string text = out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 2);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
  EXPECT_NE(text.find("main [###############...............] 2/4  50%  ok 1  fail 1"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("ETA"), std::string::npos);
}

TEST(Progress, NoneIsSilent) {
  std::ostringstream out;
  ProgressReporter progress(out, ProgressStyle::none, "main", 1);
  progress.trial_finished(finished(0, true));
  progress.finish();
  EXPECT_TRUE(out.str().empty());
  EXPECT_EQ(progress.done(), 1);
}

}  // namespace
}  // namespace gv2r::exp
