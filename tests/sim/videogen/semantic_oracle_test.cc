// The semantic screen ORACLE over the stand-in's ground truth: at false accept and false reject
// rates 0 it rejects exactly the wrong-semantics candidates; otherwise it errs at each rate,
// deterministically per candidate name.

#include "sim/videogen/semantic_oracle.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "tests/sim/twin_fixture.hpp"

namespace gv2r::sim {
namespace {
namespace fs = std::filesystem;

std::string name_of(int i) {
  std::string name = "c";
  name += std::to_string(i);
  return name;
}

bool wrong(int i, int period) { return i % period == 0; }

/// Ground-truth files c0..c<count-1>; every period-th one has a wrong_semantics artifact, every
/// other one of the rest a nonrigid one.
fs::path write_truths(const std::string& name, int count, int period) {
  const fs::path dir = testing::fresh_output_dir(name);
  for (int i = 0; i < count; ++i) {
    nlohmann::json artifacts = nlohmann::json::array();
    if (wrong(i, period))
      artifacts.push_back(
          {{"kind", "wrong_semantics"}, {"severity", 1.0}, {"variant", "reversed"}});
    else if (i % 2 == 1)
      artifacts.push_back({{"kind", "nonrigid"}, {"severity", 1.0}, {"variant", ""}});
    core::write_json_file(dir / (name_of(i) + ".json"),
                          {{"name", name_of(i)}, {"artifacts", artifacts}});
  }
  return dir;
}

core::CandidateVideo candidate(int i) { return {name_of(i), "unused.mp4", {}}; }

OracleScreenOptions rates(double false_accept, double false_reject, std::uint64_t seed = 0) {
  OracleScreenOptions o;
  o.false_accept_rate = false_accept;
  o.false_reject_rate = false_reject;
  o.seed = seed;
  return o;
}

TEST(OracleSemanticScreen, ImplementsTheScreenAndIsTheExactOracleAtRatesZero) {
  constexpr int kCount = 600;
  const fs::path dir = write_truths("oracle_exact", kCount, 3);
  OracleSemanticScreen oracle(dir, rates(0.0, 0.0));
  core::SemanticScreen& screen = oracle;
  EXPECT_EQ(screen.describe(),
            "semantic ORACLE over sim videogen ground truth (false accept 0, false reject 0, "
            "seed 0)");
  for (int i = 0; i < kCount; ++i) {
    const core::ScreenVerdict verdict = screen.screen(candidate(i), "pour the balls");
    EXPECT_EQ(verdict.pass, !wrong(i, 3)) << i;
    EXPECT_EQ(verdict.reason.empty(), verdict.pass) << i;
  }
}

TEST(OracleSemanticScreen, AnIdentityChangeIsASemanticFailureAndATeleportIsNot) {
  const fs::path dir = testing::fresh_output_dir("oracle_identity");
  for (const std::string kind : {"identity", "teleport", "duplicate"})
    core::write_json_file(
        dir / (kind + ".json"),
        {{"name", kind},
         {"artifacts",
          nlohmann::json::array({{{"kind", kind}, {"severity", 1.0}, {"variant", ""}}})}});
  OracleSemanticScreen oracle(dir, rates(0.0, 0.0));
  const core::ScreenVerdict identity =
      oracle.screen({"identity", "unused.mp4", {}}, "lift the lid");
  EXPECT_FALSE(identity.pass);
  EXPECT_EQ(identity.reason, "wrong object: it changes identity mid-video");
  EXPECT_TRUE(oracle.screen({"teleport", "unused.mp4", {}}, "lift the lid").pass);
  EXPECT_TRUE(oracle.screen({"duplicate", "unused.mp4", {}}, "lift the lid").pass);
}

TEST(OracleSemanticScreen, TheDefaultsAreAnImperfectScreenItsDescriptionNames) {
  const OracleScreenOptions defaults;
  EXPECT_EQ(defaults.false_accept_rate, 0.1);
  EXPECT_EQ(defaults.false_reject_rate, 0.05);
  EXPECT_EQ(OracleSemanticScreen("/tmp", defaults).describe(),
            "semantic ORACLE over sim videogen ground truth (false accept 0.1, false reject 0.05, "
            "seed 0)");
}

struct ErrorCounts {
  int wrong = 0, right = 0, false_accepts = 0, false_rejects = 0;
};

ErrorCounts count_errors(OracleSemanticScreen& oracle, int count, int period) {
  ErrorCounts n;
  for (int i = 0; i < count; ++i) {
    const core::ScreenVerdict v = oracle.screen(candidate(i), "");
    if (wrong(i, period)) {
      ++n.wrong;
      n.false_accepts += v.pass ? 1 : 0;
      if (!v.pass) {
        EXPECT_NE(v.reason.find("wrong semantics"), std::string::npos) << v.reason;
      }
    } else {
      ++n.right;
      n.false_rejects += v.pass ? 0 : 1;
      if (!v.pass) {
        EXPECT_NE(v.reason.find("false reject"), std::string::npos) << v.reason;
      }
    }
  }
  return n;
}

// Observed rate within 4 sigma of a binomial(n, rate).
void expect_rate(int errors, int n, double rate, const char* what) {
  ASSERT_GT(n, 0);
  const double observed = static_cast<double>(errors) / n;
  const double sigma = std::sqrt(rate * (1 - rate) / n);
  std::cout << "[oracle] " << what << " rate " << rate << ": " << observed << " of " << n << "\n";
  EXPECT_NEAR(observed, rate, 4 * sigma) << what;
}

TEST(OracleSemanticScreen, ErrsAtEachOfItsRatesWithinABinomialInterval) {
  constexpr int kCount = 4000;  // 2000 wrong, 2000 right
  const fs::path dir = write_truths("oracle_rates", kCount, 2);
  for (const auto& [false_accept, false_reject] :
       {std::pair{0.1, 0.05}, std::pair{0.3, 0.02}, std::pair{0.5, 0.5}}) {
    OracleSemanticScreen oracle(dir, rates(false_accept, false_reject, 3));
    const ErrorCounts n = count_errors(oracle, kCount, 2);
    ASSERT_EQ(n.wrong, 2000);
    ASSERT_EQ(n.right, 2000);
    expect_rate(n.false_accepts, n.wrong, false_accept, "false accept");
    expect_rate(n.false_rejects, n.right, false_reject, "false reject");
  }
}

TEST(OracleSemanticScreen, EachRateErrsOnlyOnItsOwnKindOfCandidate) {
  constexpr int kCount = 600;
  const fs::path dir = write_truths("oracle_one_sided", kCount, 2);
  OracleSemanticScreen accepts_only(dir, rates(0.4, 0.0));
  const ErrorCounts a = count_errors(accepts_only, kCount, 2);
  EXPECT_GT(a.false_accepts, 0);
  EXPECT_EQ(a.false_rejects, 0);
  OracleSemanticScreen rejects_only(dir, rates(0.0, 0.4));
  const ErrorCounts r = count_errors(rejects_only, kCount, 2);
  EXPECT_EQ(r.false_accepts, 0);
  EXPECT_GT(r.false_rejects, 0);
}

TEST(OracleSemanticScreen, AVerdictIsTheSameEveryTimeAndChangesWithTheSeed) {
  constexpr int kCount = 600;
  const fs::path dir = write_truths("oracle_seeded", kCount, 3);
  OracleSemanticScreen oracle(dir, rates(0.2, 0.2, 3));
  OracleSemanticScreen again(dir, rates(0.2, 0.2, 3));
  OracleSemanticScreen other_seed(dir, rates(0.2, 0.2, 4));
  int differs = 0;
  for (int i = 0; i < kCount; ++i) {
    const bool pass = oracle.screen(candidate(i), "").pass;
    EXPECT_EQ(pass, again.screen(candidate(i), "").pass) << i;
    EXPECT_EQ(pass, oracle.screen(candidate(i), "").pass) << i;
    differs += pass != other_seed.screen(candidate(i), "").pass;
  }
  EXPECT_GT(differs, 0);
}

TEST(OracleSemanticScreen, BadInputIsAnInputError) {
  for (const auto& [false_accept, false_reject] :
       {std::pair{-0.1, 0.0}, std::pair{1.5, 0.0}, std::pair{0.0, -0.1}, std::pair{0.0, 1.01},
        std::pair{std::nan(""), 0.0}}) {
    EXPECT_THROW(OracleSemanticScreen("/tmp", rates(false_accept, false_reject)), core::InputError)
        << false_accept << " " << false_reject;
  }
  EXPECT_NO_THROW(OracleSemanticScreen("/tmp", rates(1.0, 1.0)));
  const fs::path dir = testing::fresh_output_dir("oracle_bad");
  OracleSemanticScreen oracle(dir, rates(0.0, 0.0));
  EXPECT_THROW(oracle.screen(candidate(0), ""), core::InputError);  // missing ground truth
  core::write_json_file(dir / "c0.json", {{"artifacts", {{{"severity", 1.0}}}}});
  EXPECT_THROW(oracle.screen(candidate(0), ""), core::InputError);  // artifact without a kind
  for (const char* bad :
       {"videogen.oracle.false_accept_rate=-0.1", "videogen.oracle.false_accept_rate=1.5",
        "videogen.oracle.false_reject_rate=-0.1", "videogen.oracle.false_reject_rate=2"}) {
    core::Config config;
    config.set(bad);
    EXPECT_THROW(OracleScreenOptions::from_config(config), core::InputError) << bad;
  }
}

}  // namespace
}  // namespace gv2r::sim
