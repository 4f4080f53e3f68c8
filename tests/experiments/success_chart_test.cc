#include "experiments/success_chart.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "test_support.hpp"

namespace gv2r::exp {
namespace {

std::vector<TrialRecord> records() {
  std::vector<TrialRecord> result;
  for (const char* variant : {"good", "bad"})
    for (int i = 0; i < 2; ++i) {
      TrialRecord r;
      r.variant = variant;
      r.task = "pouring";
      r.perturb = "fixed";
      r.trial_index = i;
      r.success = std::string(variant) == "good" || i == 0;
      r.failure = r.success ? FailureClass::none : FailureClass::grasp_failure;
      result.push_back(r);
    }
  return result;
}

TEST(SuccessChart, DataHasRateAndIntervalPerTaskAndVariant) {
  const MethodRegistry registry = testing::fake_registry();
  const auto definition = testing::small_definition(registry);
  const std::string data = success_chart_data(definition, records());
  // good 2/2 -> 100 [34.24, 100]; bad 1/2 -> 50 [9.45, 90.55]; lifting has no trials.
  EXPECT_NE(data.find("\"Pouring\" 100.00 34.24 100.00 50.00 9.45 90.55\n"), std::string::npos)
      << data;
  EXPECT_NE(data.find("\"Lifting\" NaN NaN NaN NaN NaN NaN\n"), std::string::npos) << data;
}

TEST(SuccessChart, ScriptPlotsEveryVariant) {
  const MethodRegistry registry = testing::fake_registry();
  const auto definition = testing::small_definition(registry);
  const std::string gp = success_chart_script(definition, "d.dat", "c.png", ChartOptions{});
  EXPECT_NE(gp.find("set output \"c.png\""), std::string::npos);
  EXPECT_NE(gp.find("\"d.dat\" using 2:3:4:xtic(1) title \"Good\""), std::string::npos) << gp;
  EXPECT_NE(gp.find("'' using 5:6:7 title \"bad\""), std::string::npos) << gp;
}

TEST(SuccessChart, MissingGnuplotIsAWarningNotAFailure) {
  const auto dir = testing::fresh_dir("chart_missing_gnuplot");
  const MethodRegistry registry = testing::fake_registry();
  const auto definition = testing::small_definition(registry);
  ChartOptions options;
  options.gnuplot = "/nonexistent/gnuplot";
  std::ostringstream log;
  EXPECT_FALSE(write_success_chart(dir, definition, records(), options, log));
  EXPECT_NE(log.str().find("warning: /nonexistent/gnuplot not found"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "success_rates.gp"));
  EXPECT_FALSE(std::filesystem::exists(dir / "success_rates.png"));
}

TEST(SuccessChart, GnuplotDrawsThePng) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "gnuplot not installed (scripts/install-deps.sh installs gnuplot-nox)";
  const auto dir = testing::fresh_dir("chart_png");
  const MethodRegistry registry = testing::fake_registry();
  const auto definition = testing::small_definition(registry);
  std::ostringstream log;
  ASSERT_TRUE(write_success_chart(dir, definition, records(), ChartOptions{}, log)) << log.str();
  const std::string png = testing::read_text(dir / "success_rates.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

}  // namespace
}  // namespace gv2r::exp
