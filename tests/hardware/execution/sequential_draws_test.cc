// The paper's sampling protocol (Table "Generated-trajectory filtering", "Avg. samples"):
// candidates are drawn, screened and verified one at a time until one is accepted or the
// budget is spent, so a trial whose k-th candidate is the first acceptable one draws exactly k.
// Driven through hw::run_trial with a counting source, a screen and an estimator that accepts
// only chosen candidates; the plan stage then ends the trial (no motion to plan), after the
// draws under test.

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/pipeline/motion_estimator.hpp"
#include "hardware/execution/trial_runner.hpp"

namespace gv2r::hw {
namespace {

// c0, c1, ... without end.
class CountingSource final : public core::CandidateSource {
 public:
  std::vector<core::CandidateVideo> draw(std::size_t count) override {
    std::vector<core::CandidateVideo> out;
    for (std::size_t i = 0; i < count; ++i)
      out.push_back({"c" + std::to_string(drawn_++), "unused.mp4", {}});
    draw_sizes.push_back(count);
    return out;
  }
  std::string describe() const override { return "counting"; }
  std::vector<std::size_t> draw_sizes;

 private:
  int drawn_ = 0;
};

class RejectingScreen final : public core::SemanticScreen {
 public:
  explicit RejectingScreen(std::set<std::string> rejected) : rejected_(std::move(rejected)) {}
  core::ScreenVerdict screen(const core::CandidateVideo& c, const std::string&) override {
    if (rejected_.count(c.name)) return {false, "rejected by the test"};
    return {true, ""};
  }
  std::string describe() const override { return "rejects chosen names"; }

 private:
  std::set<std::string> rejected_;
};

// Accepts exactly the candidates named in `acceptable`; records every batch it was given.
class ChosenEstimator final : public core::MotionEstimator {
 public:
  explicit ChosenEstimator(std::set<std::string> acceptable) : acceptable_(std::move(acceptable)) {}
  std::string method() const override { return "chosen"; }
  core::VerifyRun estimate(const core::SceneBundle&, const std::vector<core::CandidateVideo>& batch,
                           const core::Config&, const core::VerifyRunOptions&) override {
    core::VerifyRun run;
    std::vector<std::string> names;
    for (const core::CandidateVideo& c : batch) {
      core::CandidateResult r;
      r.name = c.name;
      r.accepted = acceptable_.count(c.name) > 0;
      if (!r.accepted) r.reject_reason = "e_mean too large";
      if (r.accepted && !run.result.selected) run.result.selected = c.name;
      run.result.candidates.push_back(r);
      names.push_back(c.name);
    }
    batches.push_back(names);
    return run;
  }
  std::vector<std::vector<std::string>> batches;

 private:
  std::set<std::string> acceptable_;
};

struct Draws {
  TrialResult result;
  std::vector<std::size_t> draw_sizes;
  std::vector<std::vector<std::string>> batches;
};

Draws run(const core::Config& config, const std::set<std::string>& acceptable,
          const std::set<std::string>& screened_out = {}) {
  static const auto chain =
      core::KinematicChain::from_urdf_file(core::KinematicChain::default_urdf_path());
  static const auto gripper =
      core::GripperModel::from_urdf_file(core::KinematicChain::default_urdf_path());
  Backend backend;  // never used: the trial ends at the plan stage
  CountingSource source;
  RejectingScreen screen(screened_out);
  ChosenEstimator estimator(acceptable);
  TrialInterfaces in;
  in.backend = &backend;
  in.snapshot = [] { return core::SceneBundle(); };
  in.candidates = &source;
  in.screen = &screen;
  in.estimator = &estimator;
  TrialSetup setup = TrialSetup::from_config(config);
  setup.task = "lifting";
  Draws d;
  d.result = run_trial(in, chain, gripper, config, setup);
  d.draw_sizes = source.draw_sizes;
  d.batches = estimator.batches;
  return d;
}

std::string name(int k) { return "c" + std::to_string(k - 1); }  // the k-th candidate drawn

TEST(SequentialDraws, TheDefaultDrawsOneAtATimeAndStopsAtTheFirstAcceptedCandidate) {
  const core::Config defaults;
  ASSERT_EQ(defaults.get<int>("run.candidates_per_batch"), 1);
  for (int k : {1, 2, 3, 7, 15}) {
    const Draws d = run(defaults, {name(k), name(k + 1), name(k + 4)});
    EXPECT_EQ(d.result.candidates_drawn, k) << k;
    EXPECT_EQ(d.result.screened.size(), static_cast<std::size_t>(k)) << k;
    EXPECT_EQ(d.draw_sizes, std::vector<std::size_t>(k, 1)) << k;
    ASSERT_EQ(d.batches.size(), static_cast<std::size_t>(k)) << k;
    EXPECT_EQ(d.batches.back(), std::vector<std::string>{name(k)}) << k;
    ASSERT_TRUE(d.result.verification.selected.has_value()) << k;
    EXPECT_EQ(*d.result.verification.selected, name(k)) << k;
    EXPECT_NE(d.result.failure, core::TrialFailure::no_accepted_candidate) << k;
  }
}

TEST(SequentialDraws, ACandidateTheScreenRejectsCountsAsDrawnButIsNotVerified) {
  const Draws d = run(core::Config(), {name(2), name(4)}, {name(2)});
  EXPECT_EQ(d.result.candidates_drawn, 4);
  EXPECT_EQ(d.batches, (std::vector<std::vector<std::string>>{{name(1)}, {name(3)}, {name(4)}}));
  ASSERT_TRUE(d.result.verification.selected.has_value());
  EXPECT_EQ(*d.result.verification.selected, name(4));
}

TEST(SequentialDraws, NoAcceptableCandidateSpendsTheBudgetAndFails) {
  const Draws d = run(core::Config(), {name(16)});
  EXPECT_EQ(d.result.candidates_drawn, 15);
  EXPECT_EQ(d.batches.size(), 15u);
  EXPECT_EQ(d.result.failure, core::TrialFailure::no_accepted_candidate);
  EXPECT_FALSE(d.result.verification.selected.has_value());
}

TEST(SequentialDraws, LargerBatchesDrawWholeBatchesPastTheFirstAcceptedCandidate) {
  core::Config config;
  config.set("run.candidates_per_batch=5");
  const Draws second = run(config, {name(2)});
  EXPECT_EQ(second.result.candidates_drawn, 5);  // a multiple of the batch, not 2
  EXPECT_EQ(second.draw_sizes, (std::vector<std::size_t>{5}));
  const Draws seventh = run(config, {name(7)});
  EXPECT_EQ(seventh.result.candidates_drawn, 10);
  config.set("run.candidate_budget=12");
  const Draws none = run(config, {});
  EXPECT_EQ(none.result.candidates_drawn, 12);  // the last batch is cut to the budget
  EXPECT_EQ(none.draw_sizes, (std::vector<std::size_t>{5, 5, 2}));
}

}  // namespace
}  // namespace gv2r::hw
