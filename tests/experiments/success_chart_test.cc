#include "experiments/success_chart.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "experiments/chart_colours.hpp"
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
      r.failure = r.success ? core::TrialFailure::none : core::TrialFailure::grasp_failure;
      result.push_back(r);
    }
  return result;
}

TEST(SuccessChart, DataHasRateIntervalAndCountsPerTaskAndVariant) {
  const MethodRegistry registry = testing::fake_registry();
  const auto definition = testing::small_definition(registry);
  const std::string data = success_chart_data(definition, records());
  // good 2/2 -> 100 [34.24, 100]; bad 1/2 -> 50 [9.45, 90.55]; lifting has no trials.
  EXPECT_NE(data.find("# variant good (method fake_good)\n0 \"Pouring\" 100.00 34.24 100.00 2 2 "
                      "\"2/2\"\n1 \"Lifting\" NaN NaN NaN 0 0 \"0/0\"\n"),
            std::string::npos)
      << data;
  EXPECT_NE(data.find("\n\n\n# variant bad (method fake_bad)\n0 \"Pouring\" 50.00 9.45 90.55 1 2 "
                      "\"1/2\"\n"),
            std::string::npos)
      << data;
}

// The plot clause of `title` in a script (from the bar with that title to the next bar).
std::string bar_clause(const std::string& gp, const std::string& title) {
  const std::size_t end = gp.find("title \"" + title + "\"");
  if (end == std::string::npos) return "";
  const std::size_t start = gp.rfind("using", end);
  return gp.substr(start, end - start);
}

std::string colour_of(const std::string& clause) {
  const std::size_t at = clause.find("lc rgb \"#");
  return at == std::string::npos ? "" : clause.substr(at + 8, 7);
}

TEST(SuccessChart, AMethodHasTheSameColourWhateverTheVariantOrder) {
  const MethodRegistry registry = testing::fake_registry();
  auto definition = testing::small_definition(registry);
  definition.variants[0].method = "genvid2robot";
  definition.variants[1].method = "rekep_style";
  const std::string first = success_chart_script(definition, "d.dat", "c.png", ChartOptions{});
  std::swap(definition.variants[0], definition.variants[1]);
  const std::string swapped = success_chart_script(definition, "d.dat", "c.png", ChartOptions{});
  EXPECT_EQ(colour_of(bar_clause(first, "Good")), method_colour("genvid2robot"));
  EXPECT_EQ(colour_of(bar_clause(swapped, "Good")), method_colour("genvid2robot"));
  EXPECT_EQ(colour_of(bar_clause(first, "bad")), colour_of(bar_clause(swapped, "bad")));
  EXPECT_NE(method_colour("genvid2robot"), method_colour("rekep_style"));
  // The swapped order reads its data block by index: Good is block 1 there.
  EXPECT_NE(
      swapped.find("'' index 1 using ($1 + 0.2000):3:(bar_width) with boxes lc rgb \"" +
                   method_colour("genvid2robot") + "\" fs solid 0.85 border -1 title \"Good\""),
      std::string::npos)
      << swapped;
}

TEST(SuccessChart, TwoVariantsOfOneMethodShareItsColourAndDifferByFill) {
  const MethodRegistry registry = testing::fake_registry();
  auto definition = testing::small_definition(registry);
  definition.variants[1].method = definition.variants[0].method;
  const std::string gp = success_chart_script(definition, "d.dat", "c.png", ChartOptions{});
  EXPECT_EQ(colour_of(bar_clause(gp, "Good")), colour_of(bar_clause(gp, "bad")));
  EXPECT_NE(bar_clause(gp, "Good").find("fs solid"), std::string::npos) << gp;
  EXPECT_NE(bar_clause(gp, "bad").find("fs pattern"), std::string::npos) << gp;
}

TEST(SuccessChart, ZeroBarsAreVisibleAndEveryBarHasItsIntervalAndCount) {
  const MethodRegistry registry = testing::fake_registry();
  const auto definition = testing::small_definition(registry);
  const std::string gp = success_chart_script(definition, "d.dat", "c.png", ChartOptions{});
  for (const std::string index : {"index 0", "index 1"}) {
    const std::string x = index == "index 0" ? "($1 + -0.2000)" : "($1 + 0.2000)";
    // Wilson interval: columns 4 and 5 as error bars.
    EXPECT_NE(gp.find(index + " using " + x + ":3:4:5 with yerrorbars"), std::string::npos) << gp;
    // A 0 % bar: an outlined box of 1 % height in the variant's colour.
    const std::size_t zero = gp.find(index + " using " + x + ":($3 == 0 ? 1.0 : 1/0)");
    ASSERT_NE(zero, std::string::npos) << gp;
    const std::string clause = gp.substr(zero, gp.find("notitle", zero) - zero);
    EXPECT_NE(clause.find("fs empty border lc rgb \"" + colour_of(clause) + "\""),
              std::string::npos)
        << clause;
    EXPECT_NE(
        gp.find(index + " using " + x + ":($3 == 0 ? 1.0 : 1/0):(bar_width) with boxes lc rgb "),
        std::string::npos)
        << gp;
    // The label: the rate and successes/trials (column 8), above the interval.
    EXPECT_NE(gp.find(index + " using " + x +
                      ":($5 + 2):(sprintf(\"%.0f%%\\n%s\", $3, stringcolumn(8))) with labels"),
              std::string::npos)
        << gp;
  }
  EXPECT_NE(gp.find("set xtics (\"Pouring\" 0, \"Lifting\" 1)"), std::string::npos) << gp;
  // A 0 % bar in the data: rate 0 with its count, so the outline and "0/2" are drawn.
  std::vector<TrialRecord> none = records();
  for (auto& r : none) r.success = false;
  EXPECT_NE(success_chart_data(definition, none).find("0 \"Pouring\" 0.00 0.00 65.76 0 2 \"0/2\""),
            std::string::npos);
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
