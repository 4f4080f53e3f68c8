#include "experiments/trial_identity.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace gv2r::exp {
namespace {

TEST(TrialIdentity, SeedDependsOnBaseSeedTaskAndIndexOnly) {
  EXPECT_EQ(derive_trial_seed(1000, "pouring", 0), 1000u);
  EXPECT_EQ(derive_trial_seed(1000, "pouring", 19), 1019u);
  EXPECT_EQ(derive_trial_seed(1000, "lifting", 3), 11003u);
  EXPECT_EQ(derive_trial_seed(1000, "sweeping", 3), 31003u);
  EXPECT_EQ(derive_trial_seed(0, "delivery", 0), 20000u);
  EXPECT_THROW(derive_trial_seed(0, "juggling", 0), core::InputError);
  EXPECT_THROW(derive_trial_seed(0, "pouring", kSeedStridePerTask), core::InputError);
}

TEST(TrialIdentity, TrialKeyIsSharedByVariantsAndFolderSafe) {
  const TrialId a{"genvid2robot", "pouring", "mild", 7};
  const TrialId b{"rigvid_style", "pouring", "mild", 7};
  EXPECT_EQ(a.trial_key(), "pouring-mild-007");
  EXPECT_EQ(a.trial_key(), b.trial_key());
  EXPECT_NE(a, b);
  EXPECT_EQ(a.to_string(), "genvid2robot/pouring/mild/7");
}

TEST(TrialIdentity, ShardsPartitionKeyNumbers) {
  const Shard shard = parse_shard("1/3");
  EXPECT_EQ(shard.index, 1);
  EXPECT_EQ(shard.count, 3);
  EXPECT_FALSE(shard.contains_key_number(0));
  EXPECT_TRUE(shard.contains_key_number(1));
  EXPECT_TRUE(shard.contains_key_number(4));
  EXPECT_TRUE(Shard{}.contains_key_number(5));
}

TEST(TrialIdentity, MalformedShardsAreInputErrors) {
  for (const char* text : {"3/3", "-1/2", "1", "a/b", "1/0", "1/2x", ""}) {
    try {
      parse_shard(text);
      ADD_FAILURE() << text;
    } catch (const core::InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--shard " + std::string(text) + ":", 0), 0u)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace gv2r::exp
