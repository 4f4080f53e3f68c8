// The thread log (core/common/log.hpp) and its sinks (log_sinks.hpp): which levels reach the
// console at -q / default / -v, that log.txt keeps every level, the stamp, the progress bar only
// on a terminal, and scopes that nest and stay per thread.

#include "core/common/log.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/common/log_sinks.hpp"

namespace gv2r::core {
namespace {

struct Console {
  std::ostringstream out, err;
  std::shared_ptr<ConsoleLogSink> sink(Verbosity verbosity, bool bar = false) {
    return std::make_shared<ConsoleLogSink>(out, err, verbosity, bar);
  }
};

void log_every_level() {
  log_error("E");
  log_final("F");
  log_result("R");
  log_info("I");
  log_detail("D");
}

TEST(Log, QuietShowsOnlyErrorsAndTheFinalLine) {
  Console console;
  {
    LogScope scope({console.sink(Verbosity::quiet)});
    log_every_level();
  }
  EXPECT_EQ(console.out.str(), "F\n");
  EXPECT_EQ(console.err.str(), "E\n");
}

TEST(Log, DefaultAddsTheSummaryAndStampedStagesButNoDetail) {
  Console console;
  {
    LogScope scope({console.sink(Verbosity::normal)});
    EXPECT_FALSE(log_enabled(LogLevel::detail));
    log_every_level();
  }
  EXPECT_EQ(console.out.str(), "F\nR\n");
  // "[   0.0 s] I": the seconds since the scope began.
  EXPECT_NE(console.err.str().find("E\n[   0.0 s] I\n"), std::string::npos) << console.err.str();
  EXPECT_EQ(console.err.str().find("D"), std::string::npos);
}

TEST(Log, VerboseShowsDetailAndTheLogFileKeepsEveryLevelWhateverTheConsole) {
  const auto path = std::filesystem::path(GV2R_TEST_OUTPUT_DIR) / "log_test" / "sub" / "log.txt";
  std::filesystem::remove_all(path.parent_path());
  Console verbose, quiet;
  {
    LogScope scope({verbose.sink(Verbosity::verbose), quiet.sink(Verbosity::quiet)});
    scope.add(std::make_shared<FileLogSink>(path));
    EXPECT_TRUE(log_enabled(LogLevel::detail));
    log_every_level();
  }
  EXPECT_NE(verbose.err.str().find("] D\n"), std::string::npos) << verbose.err.str();
  EXPECT_EQ(quiet.err.str(), "E\n");
  std::ifstream in(path);  // its folder was created
  std::stringstream text;
  text << in.rdbuf();
  for (const char* line : {"] E\n", "] F\n", "] R\n", "] I\n", "] D\n"})
    EXPECT_NE(text.str().find(line), std::string::npos) << line << " in " << text.str();
}

TEST(Log, ProgressIsABarOnATerminalAndNothingOtherwise) {
  Console terminal, plain;
  {
    LogScope scope({terminal.sink(Verbosity::normal, /*bar=*/true),
                    plain.sink(Verbosity::normal, /*bar=*/false)});
    log_progress("tracking c1", 0, 4);
    log_progress("tracking c1", 2, 4);
    log_info("after");
  }
  EXPECT_EQ(plain.err.str().find("tracking c1"), std::string::npos) << plain.err.str();
  const std::string bar = terminal.err.str();
  EXPECT_NE(bar.find("\r\033[Ktracking c1 ["), std::string::npos) << bar;  // redrawn in place
  EXPECT_NE(bar.find("2/4"), std::string::npos) << bar;
  EXPECT_NE(bar.find("ETA"), std::string::npos) << bar;
  // The bar is cleared before the next line.
  EXPECT_NE(bar.find("\r\033[K[   0.0 s] after\n"), std::string::npos) << bar;
}

TEST(Log, ScopesNestAndEachThreadHasItsOwn) {
  Console outer, inner, other;
  {
    LogScope scope({outer.sink(Verbosity::normal)});
    {
      LogScope nested({inner.sink(Verbosity::normal)});
      log_info("inner");
    }
    std::thread([&] {
      log_info("lost: no sink on this thread");
      LogScope own({other.sink(Verbosity::normal)});
      log_info("other");
    }).join();
    log_info("outer");
  }
  log_info("after every scope");  // goes nowhere
  EXPECT_EQ(outer.err.str().find("inner"), std::string::npos);
  EXPECT_NE(outer.err.str().find("outer"), std::string::npos);
  EXPECT_NE(inner.err.str().find("inner"), std::string::npos);
  EXPECT_EQ(other.err.str(), "[   0.0 s] other\n");
}

TEST(Log, PrefixSinkForwardsUpToItsLevel) {
  Console console;
  auto target = console.sink(Verbosity::verbose);
  {
    LogScope scope({std::make_shared<PrefixLogSink>("t1", target, LogLevel::info)});
    log_info("stage");
    log_detail("frame");
  }
  EXPECT_EQ(console.err.str(), "[   0.0 s] t1 stage\n");
}

}  // namespace
}  // namespace gv2r::core
