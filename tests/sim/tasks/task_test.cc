#include "sim/tasks/task.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace gv2r::sim {
namespace {

TEST(Task, FourPaperTasksEachWithATexturedManipulatedObject) {
  EXPECT_EQ(task_names(), (std::vector<std::string>{"pouring", "lifting", "delivery", "sweeping"}));
  for (const auto& name : task_names()) {
    TaskParams params;
    params.seed = 5;
    const auto task = make_task(name, params);
    EXPECT_EQ(task->name(), name);
    const TaskScene& scene = task->scene();
    EXPECT_FALSE(scene.instruction.empty());
    bool found = false;
    for (const auto& object : scene.objects) {
      if (object.name != scene.manipulated_object) continue;
      found = true;
      EXPECT_GE(object.parts.size(), 2u) << name;
    }
    EXPECT_TRUE(found) << name;
    bool textured = false;
    for (const auto& texture : scene.textures)
      textured |= texture.name == "tex/" + scene.manipulated_object;
    EXPECT_TRUE(textured) << name;
  }
}

TEST(Task, TexturesDependOnTheSeed) {
  TaskParams a, b;
  a.seed = 1;
  b.seed = 2;
  EXPECT_NE(make_task("lifting", a)->scene().textures[0].seed,
            make_task("lifting", b)->scene().textures[0].seed);
  EXPECT_EQ(make_task("lifting", a)->scene().textures[0].seed,
            make_task("lifting", a)->scene().textures[0].seed);
}

TEST(Task, RejectsUnknownNamesAndTooFewSpheres) {
  try {
    make_task("juggling", TaskParams{});
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "--task juggling: unknown task (pouring, lifting, delivery, sweeping)");
  }
  TaskParams params;
  params.success.pouring_spheres = 8;
  EXPECT_THROW(make_task("pouring", params), core::InputError);
}

}  // namespace
}  // namespace gv2r::sim
