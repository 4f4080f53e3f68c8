#include "experiments/shared_trial_dir.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "test_support.hpp"

namespace gv2r::exp {
namespace {

TEST(SharedTrialDir, MakesOnceForConcurrentVariants) {
  const auto root = testing::fresh_dir("shared_trial_dir_once");
  SharedTrialDir shared(root / "pouring-fixed-000");
  std::atomic<int> made{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      shared.ensure([&](const std::filesystem::path& dir) {
        ++made;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        testing::write_text(dir / "c0.mp4", "video");
      });
      // Every caller sees the finished files.
      EXPECT_EQ(testing::read_text(shared.path() / "c0.mp4"), "video");
    });
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(made.load(), 1);
}

TEST(SharedTrialDir, ACompletedFolderIsReusedByALaterRun) {
  const auto root = testing::fresh_dir("shared_trial_dir_reuse");
  int made = 0;
  auto make = [&](const std::filesystem::path& dir) {
    ++made;
    testing::write_text(dir / "c0.mp4", "video");
  };
  SharedTrialDir(root / "k").ensure(make);
  SharedTrialDir(root / "k").ensure(make);  // e.g. a resumed run
  EXPECT_EQ(made, 1);
}

TEST(SharedTrialDir, AnInterruptedMakeStartsOver) {
  const auto root = testing::fresh_dir("shared_trial_dir_interrupted");
  SharedTrialDir shared(root / "k");
  EXPECT_THROW(shared.ensure([](const std::filesystem::path& dir) {
    testing::write_text(dir / "half.mp4", "torn");
    throw std::runtime_error("killed");
  }),
               std::runtime_error);
  int made = 0;
  shared.ensure([&](const std::filesystem::path& dir) {
    ++made;
    EXPECT_FALSE(std::filesystem::exists(dir / "half.mp4"));
  });
  EXPECT_EQ(made, 1);
}

}  // namespace
}  // namespace gv2r::exp
