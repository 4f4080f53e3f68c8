#include "experiments/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gv2r::exp {
namespace {

std::vector<const TrialRecord*> pointers(const std::vector<TrialRecord>& records) {
  std::vector<const TrialRecord*> result;
  for (const auto& r : records) result.push_back(&r);
  return result;
}

TEST(Metrics, CatalogueIdsAreUniqueAndFindable) {
  for (const auto& metric : metric_catalogue()) {
    EXPECT_EQ(find_metric(metric.id), &metric);
    EXPECT_FALSE(metric.label.empty());
  }
  EXPECT_EQ(find_metric("nonsense"), nullptr);
  EXPECT_NE(metric_names().find("pass_rate"), std::string::npos);
}

TEST(Metrics, SuccessRateWithWilsonInterval) {
  std::vector<TrialRecord> records(4);
  records[0].success = records[1].success = records[2].success = true;
  const MetricValue value = aggregate_metric(*find_metric("success"), pointers(records));
  EXPECT_TRUE(value.has_value);
  EXPECT_EQ(value.n, 4);
  EXPECT_EQ(value.count, 3);
  EXPECT_DOUBLE_EQ(value.value, 0.75);
  EXPECT_NEAR(value.ci_low, 0.3006, 1e-4);  // Wilson 3/4
  EXPECT_NEAR(value.ci_high, 0.9544, 1e-4);
  EXPECT_FALSE(aggregate_metric(*find_metric("success"), {}).has_value);
}

TEST(Metrics, MeansSkipUnmeasuredTrials) {
  std::vector<TrialRecord> records(3);
  records[0].reprojection_error_px = 2.0;
  records[1].reprojection_error_px = 4.0;  // records[2] did not measure it
  const MetricValue value =
      aggregate_metric(*find_metric("reprojection_error_px"), pointers(records));
  EXPECT_EQ(value.n, 2);
  EXPECT_DOUBLE_EQ(value.value, 3.0);
  EXPECT_FALSE(aggregate_metric(*find_metric("rotation_error_deg"), pointers(records)).has_value);
}

TEST(Metrics, PassRateIsARatioOfSums) {
  std::vector<TrialRecord> records(2);
  records[0].candidates_drawn = 1;
  records[0].candidates_accepted = 1;
  records[1].candidates_drawn = 3;
  records[1].candidates_accepted = 1;
  const MetricValue value = aggregate_metric(*find_metric("pass_rate"), pointers(records));
  EXPECT_DOUBLE_EQ(value.value, 0.5);  // 2 / 4, not the mean of 1 and 1/3
  EXPECT_EQ(value.n, 4);
  EXPECT_DOUBLE_EQ(value.count, 2.0);
  EXPECT_DOUBLE_EQ(aggregate_metric(*find_metric("candidates_drawn"), pointers(records)).value,
                   2.0);
}

TEST(Metrics, ScreenErrorRatesAreRatiosOverTheTrialsThatMeasuredThem) {
  std::vector<TrialRecord> records(3);
  records[0].candidates_drawn = 4;  // 1 wrong (passed), 3 right (1 failed)
  records[0].semantically_wrong = 1;
  records[0].screen_false_accepts = 1;
  records[0].screen_false_rejects = 1;
  records[0].selected_wrong_semantics = true;
  records[1].candidates_drawn = 5;  // 3 wrong (none passed), 2 right (none failed)
  records[1].semantically_wrong = 3;
  records[1].screen_false_accepts = 0;
  records[1].screen_false_rejects = 0;
  records[1].selected_wrong_semantics = false;
  records[2].candidates_drawn = 7;  // not measured (real videos): left out of every sum
  const MetricValue accepts =
      aggregate_metric(*find_metric("screen_false_accept_rate"), pointers(records));
  EXPECT_DOUBLE_EQ(accepts.value, 0.25);  // 1 of 4 wrong ones
  EXPECT_EQ(accepts.n, 4);
  const MetricValue rejects =
      aggregate_metric(*find_metric("screen_false_reject_rate"), pointers(records));
  EXPECT_DOUBLE_EQ(rejects.value, 0.2);  // 1 of 5 right ones
  EXPECT_EQ(rejects.n, 5);
  const MetricValue selected =
      aggregate_metric(*find_metric("wrong_semantics_selected"), pointers(records));
  EXPECT_DOUBLE_EQ(selected.value, 0.5);
  EXPECT_EQ(selected.n, 2);
  EXPECT_FALSE(aggregate_metric(*find_metric("screen_false_accept_rate"), {&records[2]}).has_value);
}

TEST(Metrics, PreExecutionTimeSumsTheMeasuredModules) {
  TrialRecord record;
  EXPECT_TRUE(std::isnan(record.times.pre_execution_s()));
  record.times.video_s = 1.0;
  record.times.pnp_s = 0.5;
  record.times.execution_s = 10.0;  // not pre-execution
  EXPECT_DOUBLE_EQ(record.times.pre_execution_s(), 1.5);
  EXPECT_DOUBLE_EQ(aggregate_metric(*find_metric("time_pre_execution_s"), {&record}).value, 1.5);
}

}  // namespace
}  // namespace gv2r::exp
