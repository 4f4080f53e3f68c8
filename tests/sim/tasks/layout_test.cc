#include "sim/tasks/layout.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"

namespace gv2r::sim {
namespace {

TEST(Layout, ParsesTheThreeLevels) {
  EXPECT_EQ(parse_layout_level("fixed"), LayoutLevel::kFixed);
  EXPECT_EQ(parse_layout_level("mild"), LayoutLevel::kMild);
  EXPECT_EQ(parse_layout_level("moderate"), LayoutLevel::kModerate);
  EXPECT_EQ(layout_level_name(LayoutLevel::kModerate), "moderate");
  try {
    parse_layout_level("wild");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "--perturb wild: unknown perturbation level (fixed, mild, moderate)");
  }
}

TEST(Layout, FixedIsNominalAndPerturbationsStayInTheirRanges) {
  const LayoutOptions options;
  const Placement nominal{0.4, -0.1, 0.3};
  EXPECT_EQ(LayoutSampler(LayoutLevel::kFixed, options, 9).place(nominal, 0.05).x, nominal.x);
  for (const LayoutLevel level : {LayoutLevel::kMild, LayoutLevel::kModerate}) {
    const LayoutRange range = options.range(level);
    double largest = 0.0;
    for (std::uint64_t seed = 0; seed < 200; ++seed) {
      const Placement p = LayoutSampler(level, options, seed).place(nominal, 0.05);
      EXPECT_LE(std::fabs(p.x - nominal.x), range.position_m);
      EXPECT_LE(std::fabs(p.y - nominal.y), range.position_m);
      EXPECT_LE(std::fabs(p.yaw - nominal.yaw), range.yaw_rad);
      largest = std::max(largest, std::fabs(p.x - nominal.x));
    }
    EXPECT_GT(largest, 0.8 * range.position_m);  // the range is actually used
  }
}

TEST(Layout, IsReproducibleAndKeepsObjectsApart) {
  const LayoutOptions options;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    LayoutSampler a(LayoutLevel::kModerate, options, seed),
        b(LayoutLevel::kModerate, options, seed);
    const Placement a1 = a.place({0.4, -0.1, 0}, 0.07), a2 = a.place({0.4, 0.14, 0}, 0.08);
    const Placement b1 = b.place({0.4, -0.1, 0}, 0.07), b2 = b.place({0.4, 0.14, 0}, 0.08);
    EXPECT_EQ(a1.x, b1.x);
    EXPECT_EQ(a2.yaw, b2.yaw);
    EXPECT_GE(std::hypot(a1.x - a2.x, a1.y - a2.y), 0.07 + 0.08 + 0.02 - 1e-12);
  }
}

}  // namespace
}  // namespace gv2r::sim
