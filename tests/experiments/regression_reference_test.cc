// The regression gate's comparison: outcomes exactly, statistics within three standard errors
// of the reference's own trials.

#include "experiments/regression_reference.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/common/error.hpp"

namespace gv2r::exp {
namespace {

TrialRecord trial(int index, double rotation_deg, bool success = true) {
  TrialRecord r;
  r.variant = "genvid2robot";
  r.task = "lifting";
  r.perturb = "fixed";
  r.trial_index = index;
  r.seed = 100 + static_cast<std::uint64_t>(index);
  r.success = success;
  r.failure = success ? core::TrialFailure::none : core::TrialFailure::grasp_failure;
  r.candidates_drawn = 3;
  r.rotation_error_deg = rotation_deg;
  return r;
}

const std::vector<TrialRecord> kRun = {trial(0, 1.0), trial(1, 2.0), trial(2, 3.0),
                                       trial(3, 2.0, false)};

TEST(RegressionReference, ARunAgreesWithItsOwnReference) {
  EXPECT_TRUE(compare_with_reference(make_reference("x", kRun), kRun).empty());
}

TEST(RegressionReference, AChangedOutcomeIsNamedWithItsTrial) {
  std::vector<TrialRecord> changed = kRun;
  changed[1].success = false;
  changed[1].failure = core::TrialFailure::keypoint_loss;
  const auto problems = compare_with_reference(make_reference("x", kRun), changed);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            "genvid2robot/lifting/fixed/1 (seed 101): outcome keypoint_loss, reference success");
}

TEST(RegressionReference, AStatisticMayMoveWithinThreeStandardErrorsOfTheReferencesTrials) {
  // Rotation over the 4 trials: mean 2.0, standard deviation 0.816, so 3 standard errors = 1.22.
  std::vector<TrialRecord> shifted = kRun;
  for (TrialRecord& r : shifted) r.rotation_error_deg += 1.1;
  EXPECT_TRUE(compare_with_reference(make_reference("x", kRun), shifted).empty());
  for (TrialRecord& r : shifted) r.rotation_error_deg += 0.2;
  const auto problems = compare_with_reference(make_reference("x", kRun), shifted);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("genvid2robot rotation_error_deg: mean 3.3 over 4 trials, "
                             "reference 2 over 4 trials"),
            std::string::npos)
      << problems[0];
}

TEST(RegressionReference, StatisticsTheTrialsAgreeOnMustStayTheSame) {
  std::vector<TrialRecord> changed = kRun;
  changed[0].candidates_drawn = 4;  // every reference trial drew 3: no spread to allow for
  const auto problems = compare_with_reference(make_reference("x", kRun), changed);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("candidates_drawn"), std::string::npos);
}

TEST(RegressionReference, MissingAndExtraTrialsAreDifferences) {
  std::vector<TrialRecord> fewer(kRun.begin(), kRun.end() - 1);
  fewer.push_back(trial(7, 2.0, false));
  const auto problems = compare_with_reference(make_reference("x", kRun), fewer);
  EXPECT_NE(std::find(problems.begin(), problems.end(),
                      "genvid2robot/lifting/fixed/7 (seed 107): not in the reference"),
            problems.end());
  EXPECT_NE(std::find(problems.begin(), problems.end(),
                      "genvid2robot/lifting/fixed/3 (seed 103): in the reference (grasp_failure) "
                      "but did not run"),
            problems.end());
}

TEST(RegressionReference, AMalformedReferenceIsRefused) {
  EXPECT_THROW(compare_with_reference(nlohmann::json{{"trials", 3}}, kRun), core::InputError);
}

}  // namespace
}  // namespace gv2r::exp
