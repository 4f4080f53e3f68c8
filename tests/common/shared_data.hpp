#pragma once
// Real RGB-D data that is not part of the repository (the scene bundle
// rigvid-wateringcan/scene, a RealSense frame of a white watering can). It is found through
// one variable, GV2R_SHARED_DATA_DIR (a CMake cache variable, defaulting to the environment
// variable of that name, else to ../shared/data beside the source tree; README.md, "Optional
// real data"). A test that needs it starts with GV2R_SKIP_WITHOUT_SHARED_DATA(): ctest then
// reports it as skipped, naming the variable, instead of failing.
#include <gtest/gtest.h>

#include <filesystem>

namespace gv2r::shared_data {

// The real scene bundle under GV2R_SHARED_DATA_DIR (it may not exist).
inline std::filesystem::path shared_real_scene() {
  return std::filesystem::path(GV2R_SHARED_DATA_DIR) / "rigvid-wateringcan" / "scene";
}

inline bool shared_real_scene_exists() {
  return std::filesystem::is_regular_file(shared_real_scene() / "camera.json");
}

}  // namespace gv2r::shared_data

// Skips the current test when the real scene bundle is absent (a macro: GTEST_SKIP returns
// from the function it is written in).
#define GV2R_SKIP_WITHOUT_SHARED_DATA()                                                      \
  if (!::gv2r::shared_data::shared_real_scene_exists())                                      \
  GTEST_SKIP() << "needs the real scene bundle " << ::gv2r::shared_data::shared_real_scene() \
               << ": set GV2R_SHARED_DATA_DIR (cmake -DGV2R_SHARED_DATA_DIR=DIR, or the "    \
                  "environment variable at configure time) to the folder holding "           \
                  "rigvid-wateringcan/"
