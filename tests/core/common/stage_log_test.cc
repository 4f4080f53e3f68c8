// StageLog (core/common/stage_log.hpp): a line when a stage starts and one when it ends, with
// its outcome and time, "failed" when an exception leaves it, and the thread's current stage.

#include "core/common/stage_log.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "core/common/log.hpp"
#include "core/common/log_sinks.hpp"

namespace gv2r::core {
namespace {

class StageLogTest : public ::testing::Test {
 protected:
  std::ostringstream out_, err_;
  LogScope scope_{{std::make_shared<ConsoleLogSink>(out_, err_, Verbosity::normal, false)}};
};

TEST_F(StageLogTest, StartAndEndLinesWithTheOutcomeAndTime) {
  {
    StageLog stage("tracking", "c3 (4/5)");
    EXPECT_EQ(current_stage(), "tracking");
    stage.done("40 frames");
  }
  const std::string text = err_.str();
  EXPECT_NE(text.find("] tracking c3 (4/5) ...\n"), std::string::npos) << text;
  EXPECT_NE(text.find("] tracking c3 (4/5): 40 frames (0.0 s)\n"), std::string::npos) << text;
  EXPECT_EQ(out_.str(), "");
}

TEST_F(StageLogTest, WithoutAnOutcomeItSaysDoneAndAnExceptionSaysFailed) {
  { StageLog stage("anchors"); }
  EXPECT_NE(err_.str().find("] anchors done (0.0 s)\n"), std::string::npos) << err_.str();
  EXPECT_THROW(
      {
        StageLog stage("plan");
        throw std::runtime_error("boom");
      },
      std::runtime_error);
  EXPECT_NE(err_.str().find("] plan failed (0.0 s)\n"), std::string::npos) << err_.str();
  EXPECT_EQ(current_stage(), "plan");  // what a failed run records
}

}  // namespace
}  // namespace gv2r::core
