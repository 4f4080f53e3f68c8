// The failure-analysis chart (experiments/failure_chart.hpp): stacked bars of outcome classes,
// one fixed colour per class, n on every bar; drawn for definitions with a failure table.

#include "experiments/failure_chart.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "experiments/chart_colours.hpp"
#include "test_support.hpp"

namespace gv2r::exp {
namespace {

// Pouring: good succeeds once and hits the workspace limit once; bad loses its keypoints twice.
std::vector<TrialRecord> records() {
  std::vector<TrialRecord> result;
  for (const char* variant : {"good", "bad"})
    for (int i = 0; i < 2; ++i) {
      TrialRecord r;
      r.variant = variant;
      r.task = "pouring";
      r.perturb = "fixed";
      r.trial_index = i;
      const bool good = std::string(variant) == "good";
      r.failure = good ? (i == 0 ? core::TrialFailure::none : core::TrialFailure::workspace_limit)
                       : core::TrialFailure::keypoint_loss;
      r.success = r.failure == core::TrialFailure::none;
      result.push_back(r);
    }
  return result;
}

TEST(FailureChart, ChosenForDefinitionsWithAFailureTable) {
  const MethodRegistry registry = testing::fake_registry();
  auto definition = testing::small_definition(registry);
  EXPECT_TRUE(wants_failure_chart(definition));
  EXPECT_TRUE(wants_success_chart(definition));
  definition.tables.erase(definition.tables.begin(), definition.tables.begin() + 2);
  EXPECT_TRUE(wants_failure_chart(definition));  // only the failure table: a failure analysis
  EXPECT_FALSE(wants_success_chart(definition));
}

TEST(FailureChart, DataCountsEachClassPerBarWithN) {
  const MethodRegistry registry = testing::fake_registry();
  const auto definition = testing::small_definition(registry);
  const std::string data = failure_chart_data(definition, records());
  // Classes: success, then the failure classes that occur, in declaration order.
  EXPECT_NE(data.find("# bar success keypoint_loss workspace_limit n"), std::string::npos) << data;
  EXPECT_NE(data.find("\"Pouring / Good\" 1 0 1 2\n"), std::string::npos) << data;
  EXPECT_NE(data.find("\"Pouring / bad\" 0 2 0 2\n"), std::string::npos) << data;
  EXPECT_NE(data.find("\"Lifting / Good\" 0 0 0 0\n"), std::string::npos) << data;
}

TEST(FailureChart, ScriptStacksTheClassesInTheirColoursAndLabelsN) {
  const MethodRegistry registry = testing::fake_registry();
  const auto definition = testing::small_definition(registry);
  const std::string gp =
      failure_chart_script(definition, records(), "f.dat", "f.png", ChartOptions{});
  EXPECT_NE(gp.find("set style histogram rowstacked"), std::string::npos) << gp;
  EXPECT_EQ(gp.find("Success rate"), std::string::npos) << gp;
  EXPECT_NE(gp.find("\"f.dat\" using 2:xtic(1) lc rgb \"" +
                    failure_class_colour(core::TrialFailure::none) + "\" title \"success\""),
            std::string::npos)
      << gp;
  EXPECT_NE(
      gp.find("'' using 3 lc rgb \"" + failure_class_colour(core::TrialFailure::keypoint_loss) +
              "\" title \"keypoint_loss\""),
      std::string::npos)
      << gp;
  EXPECT_NE(
      gp.find("'' using 4 lc rgb \"" + failure_class_colour(core::TrialFailure::workspace_limit) +
              "\" title \"workspace_limit\""),
      std::string::npos)
      << gp;
  EXPECT_NE(gp.find("'' using 0:5:(sprintf(\"n=%d\", $5)) with labels"), std::string::npos) << gp;
}

TEST(FailureChart, GnuplotDrawsThePng) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "gnuplot not installed (scripts/install-deps.sh installs gnuplot-nox)";
  const auto dir = testing::fresh_dir("failure_chart_png");
  const MethodRegistry registry = testing::fake_registry();
  const auto definition = testing::small_definition(registry);
  std::ostringstream log;
  ASSERT_TRUE(write_failure_chart(dir, definition, records(), ChartOptions{}, log)) << log.str();
  const std::string png = testing::read_text(dir / "failure_classes.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

}  // namespace
}  // namespace gv2r::exp
