// One source of truth: the executor's and the trial's option structs are the default
// configuration.

#include <gtest/gtest.h>

#include "core/config/config.hpp"
#include "hardware/execution/executor.hpp"
#include "hardware/execution/trial_runner.hpp"

namespace gv2r::hw {
namespace {

TEST(ExecutionDefaults, TheOptionStructIsTheDefaultConfiguration) {
  // lifting is not a placing task: no release at the end, as in the struct.
  EXPECT_TRUE(ExecutionOptions::from_config(core::Config(), "lifting") == ExecutionOptions{});
}

TEST(ExecutionDefaults, TheTrialSetupIsTheDefaultConfiguration) {
  // Only run.candidates_per_batch, candidate_budget and write_overlays are keys; the task, the
  // method, the seed, the layout, the output folder and execute are the caller's and keep the
  // struct's values.
  EXPECT_TRUE(TrialSetup::from_config(core::Config()) == TrialSetup{}) << "run";
}

}  // namespace
}  // namespace gv2r::hw
