// One source of truth: the executor's option struct is the default configuration.

#include <gtest/gtest.h>

#include "core/config/config.hpp"
#include "hardware/execution/executor.hpp"

namespace gv2r::hw {
namespace {

TEST(ExecutionDefaults, TheOptionStructIsTheDefaultConfiguration) {
  // lifting is not a placing task: no release at the end, as in the struct.
  EXPECT_TRUE(ExecutionOptions::from_config(core::Config(), "lifting") == ExecutionOptions{});
}

}  // namespace
}  // namespace gv2r::hw
