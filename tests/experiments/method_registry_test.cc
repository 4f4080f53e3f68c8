#include "experiments/method_registry.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/common/error.hpp"

namespace gv2r::exp {
namespace {

Method trivial(const std::string& name) {
  return {name, "test", [](const TrialSpec&, const core::Config&) { return TrialRecord{}; }};
}

TEST(MethodRegistry, FindsRegisteredMethods) {
  MethodRegistry registry;
  registry.add(trivial("b_method"));
  registry.add(trivial("a_method"));
  EXPECT_NE(registry.find("a_method"), nullptr);
  EXPECT_EQ(registry.find("c_method"), nullptr);
  EXPECT_EQ(registry.names(), (std::vector<std::string>{"a_method", "b_method"}));
  EXPECT_EQ(&registry.get("b_method", "x"), registry.find("b_method"));
}

TEST(MethodRegistry, UnknownMethodListsTheRegisteredOnes) {
  MethodRegistry registry;
  registry.add(trivial("genvid2robot"));
  try {
    registry.get("rekep", "def.yaml: variants[0].method");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "def.yaml: variants[0].method: unknown method 'rekep' (registered: genvid2robot)");
  }
}

TEST(MethodRegistry, ProgrammingErrorsAreLogicErrors) {
  MethodRegistry registry;
  registry.add(trivial("m"));
  EXPECT_THROW(registry.add(trivial("m")), std::logic_error);
  EXPECT_THROW(registry.add(trivial("")), std::logic_error);
  EXPECT_THROW(registry.add(Method{"n", "no function", nullptr}), std::logic_error);
}

TEST(MethodRegistry, GlobalRegistryHasTheNullMethod) {
  const Method* null_method = MethodRegistry::global().find(kNullMethodName);
  ASSERT_NE(null_method, nullptr);
  const TrialRecord record = null_method->run(TrialSpec{}, core::Config{});
  EXPECT_FALSE(record.success);
  EXPECT_EQ(record.failure, core::TrialFailure::not_run);
  EXPECT_EQ(record.candidates_drawn, 0);
}

}  // namespace
}  // namespace gv2r::exp
