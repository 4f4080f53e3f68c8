#pragma once
// Shared checks of the four task test files.

#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "sim/twin/twin.hpp"
#include "tests/sim/scripted_tasks.hpp"
#include "tests/sim/twin_fixture.hpp"

namespace gv2r::sim::testing {

struct LevelSeed {
  LayoutLevel level;
  std::uint64_t seed;
};

inline void PrintTo(const LevelSeed& p, std::ostream* os) {
  *os << layout_level_name(p.level) << " seed " << p.seed;
}

inline std::string level_seed_name(const ::testing::TestParamInfo<LevelSeed>& info) {
  return layout_level_name(info.param.level) + "_seed" + std::to_string(info.param.seed);
}

/// Runs the scripted solution (optionally dropping the object) and returns the outcome after
/// one more second of physics.
inline TaskOutcome run_scripted(const std::string& task, LayoutLevel level, std::uint64_t seed,
                                bool drop = false) {
  Twin twin(test_options(task, level, seed));
  solve_task(twin, drop);
  twin.advance(1.0);
  return twin.task_outcome();
}

inline TaskOutcome run_idle(const std::string& task, std::uint64_t seed) {
  Twin twin(test_options(task, LayoutLevel::kMild, seed));
  twin.advance(3.0);
  return twin.task_outcome();
}

/// Every object's centre is 0.25-0.62 m from the base (the RM75 reaches about 0.61 m), in
/// front of it (x > 0).
inline void expect_objects_in_the_workspace(Twin& twin) {
  for (const auto& name : twin.object_names()) {
    const Eigen::Vector3d p = twin.object_pose(name).translation();
    EXPECT_GT(p.x(), 0.2) << name;
    EXPECT_GT(p.head<2>().norm(), 0.25) << name;
    EXPECT_LT(p.head<2>().norm(), 0.62) << name;
  }
}

}  // namespace gv2r::sim::testing
