#include "experiments/failure_class.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace gv2r::exp {
namespace {

TEST(FailureClass, NamesRoundTrip) {
  for (const FailureClass failure : all_failure_classes())
    EXPECT_EQ(parse_failure_class(to_string(failure), "x"), failure);
  EXPECT_EQ(to_string(FailureClass::workspace_limit), "workspace_limit");
  EXPECT_EQ(all_failure_classes().front(), FailureClass::none);
}

TEST(FailureClass, UnknownNameIsAnInputErrorNamingIt) {
  try {
    parse_failure_class("ik_infeasible", "trials.csv:3");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "trials.csv:3: unknown failure class 'ik_infeasible'");
  }
}

}  // namespace
}  // namespace gv2r::exp
