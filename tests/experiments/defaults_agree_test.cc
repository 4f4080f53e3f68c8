// One source of truth for every parameter: reading the default configuration
// (assets/config/default.yaml) gives exactly the defaults the baselines' and the charts'
// parameter structs are declared with, so a struct built in code behaves as a run on the
// defaults.

#include <gtest/gtest.h>

#include "core/config/config.hpp"
#include "experiments/baselines/baseline_params.hpp"
#include "experiments/chart_options.hpp"

namespace gv2r::exp {
namespace {

TEST(DefaultsAgree, TheExperimentParameterStructsAreTheDefaultConfiguration) {
  const core::Config defaults;
  EXPECT_TRUE(RigvidParams::from_config(defaults) == RigvidParams{}) << "baselines.rigvid";
  EXPECT_TRUE(NovaflowParams::from_config(defaults) == NovaflowParams{}) << "baselines.novaflow";
  EXPECT_TRUE(RekepParams::from_config(defaults) == RekepParams{}) << "baselines.rekep";
  EXPECT_TRUE(ChartOptions::from_config(defaults) == ChartOptions{}) << "experiments";
}

}  // namespace
}  // namespace gv2r::exp
