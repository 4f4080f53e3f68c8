// The semantic screen ORACLE over the stand-in's ground truth: it rejects exactly the
// wrong-semantics candidates at error rate 0 and flips its verdicts at the configured rate.

#include "sim/videogen/semantic_oracle.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "tests/sim/twin_fixture.hpp"

namespace gv2r::sim {
namespace {
namespace fs = std::filesystem;

constexpr int kCandidates = 600;

std::string name_of(int i) {
  std::string name = "c";
  name += std::to_string(i);
  return name;
}

/// Ground-truth files c0..c<n-1>; every third one has a wrong_semantics artifact.
fs::path write_truths(const std::string& name) {
  const fs::path dir = testing::fresh_output_dir(name);
  for (int i = 0; i < kCandidates; ++i) {
    nlohmann::json artifacts = nlohmann::json::array();
    if (i % 3 == 0)
      artifacts.push_back(
          {{"kind", "wrong_semantics"}, {"severity", 1.0}, {"variant", "reversed"}});
    else if (i % 3 == 1)
      artifacts.push_back({{"kind", "nonrigid"}, {"severity", 1.0}, {"variant", ""}});
    core::write_json_file(dir / (name_of(i) + ".json"),
                          {{"name", name_of(i)}, {"artifacts", artifacts}});
  }
  return dir;
}

core::CandidateVideo candidate(int i) { return {name_of(i), "unused.mp4", {}}; }

TEST(OracleSemanticScreen, ImplementsTheScreenAndRejectsWrongSemanticsAtErrorRateZero) {
  const fs::path dir = write_truths("oracle_exact");
  OracleSemanticScreen oracle(dir, {0.0, 0});
  core::SemanticScreen& screen = oracle;
  EXPECT_NE(screen.describe().find("ORACLE"), std::string::npos);
  for (int i = 0; i < kCandidates; ++i) {
    const core::ScreenVerdict verdict = screen.screen(candidate(i), "pour the balls");
    EXPECT_EQ(verdict.pass, i % 3 != 0) << i;
    EXPECT_EQ(verdict.reason.empty(), verdict.pass) << i;
  }
}

TEST(OracleSemanticScreen, FlipsVerdictsAtItsErrorRateDeterministically) {
  const fs::path dir = write_truths("oracle_noisy");
  const double rate = 0.2;
  OracleSemanticScreen oracle(dir, {rate, 3});
  OracleSemanticScreen again(dir, {rate, 3});
  OracleSemanticScreen other_seed(dir, {rate, 4});
  int flipped = 0, flipped_wrong = 0, differs = 0;
  for (int i = 0; i < kCandidates; ++i) {
    const bool pass = oracle.screen(candidate(i), "").pass;
    const bool correct = i % 3 != 0;
    flipped += pass != correct;
    flipped_wrong += (pass != correct) && !correct;
    EXPECT_EQ(pass, again.screen(candidate(i), "").pass) << i;
    EXPECT_EQ(pass, oracle.screen(candidate(i), "").pass) << i;  // the same verdict every time
    differs += pass != other_seed.screen(candidate(i), "").pass;
  }
  const double observed = static_cast<double>(flipped) / kCandidates;
  std::cout << "[oracle] error rate " << rate << ": " << observed << " of " << kCandidates
            << " verdicts flipped (" << flipped_wrong << " wrong-semantics passed)\n";
  EXPECT_NEAR(observed, rate, 0.05);  // ~3 sigma of a binomial(600, 0.2)
  EXPECT_GT(flipped_wrong, 0);
  EXPECT_GT(differs, 0);
}

TEST(OracleSemanticScreen, BadInputIsAnInputError) {
  EXPECT_THROW(OracleSemanticScreen("/tmp", {1.5, 0}), core::InputError);
  const fs::path dir = testing::fresh_output_dir("oracle_bad");
  OracleSemanticScreen oracle(dir, {0.0, 0});
  EXPECT_THROW(oracle.screen(candidate(0), ""), core::InputError);  // missing ground truth
  core::write_json_file(dir / "c0.json", {{"artifacts", {{{"severity", 1.0}}}}});
  EXPECT_THROW(oracle.screen(candidate(0), ""), core::InputError);  // artifact without a kind
  core::Config config;
  config.set("videogen.oracle.error_rate=-0.1");
  EXPECT_THROW(OracleScreenOptions::from_config(config), core::InputError);
}

}  // namespace
}  // namespace gv2r::sim
