#include "core/pipeline/trial_failure.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "core/common/error.hpp"

namespace gv2r::core {
namespace {

TEST(TrialFailure, EveryValueRoundTripsThroughItsName) {
  ASSERT_EQ(all_trial_failures().size(), 8u);
  for (const TrialFailure failure : all_trial_failures())
    EXPECT_EQ(parse_trial_failure(to_string(failure), "x"), failure) << to_string(failure);
}

TEST(TrialFailure, NamesAreTheOnesWrittenToTrialJsonAndTrialsCsv) {
  // Existing output folders hold these exact bytes; renaming one would make them unreadable.
  std::vector<std::string> names;
  for (const TrialFailure failure : all_trial_failures()) names.emplace_back(to_string(failure));
  EXPECT_EQ(names, (std::vector<std::string>{"none", "no_accepted_candidate", "keypoint_loss",
                                             "workspace_limit", "grasp_failure",
                                             "task_not_achieved", "not_run", "error"}));
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  EXPECT_EQ(all_trial_failures().front(), TrialFailure::none);
  EXPECT_EQ(all_trial_failures().back(), TrialFailure::error);
}

std::string parse_error(std::string_view text) {
  try {
    parse_trial_failure(text, "trials.csv:3");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrialFailure, UnknownNameIsRefusedNamingItAndTheKnownOnes) {
  EXPECT_EQ(parse_error("ik_infeasible"),
            "trials.csv:3: unknown failure class 'ik_infeasible' (known: none, "
            "no_accepted_candidate, keypoint_loss, workspace_limit, grasp_failure, "
            "task_not_achieved, not_run, error)");
  // Names match exactly: no case folding, no trimming, no executor-only names.
  for (const char* text : {"", "Grasp_failure", " error", "backend_fault", "no_grasp"})
    EXPECT_EQ(parse_error(text).rfind(
                  std::string("trials.csv:3: unknown failure class '") + text + "'", 0),
              0u)
        << text;
}

}  // namespace
}  // namespace gv2r::core
