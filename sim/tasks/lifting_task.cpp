#include "sim/tasks/lifting_task.hpp"

#include <algorithm>
#include <cstdio>

#include "sim/model/mujoco_state.hpp"
#include "sim/tasks/task_support.hpp"

namespace gv2r::sim {
namespace {

using G = LiftingGeometry;

class LiftingTask : public Task {
 public:
  explicit LiftingTask(const TaskParams& params) : Task(params) {
    core::Random random(core::Random::derive(params.seed, 2));
    LayoutSampler layout(params.level, params.layout, params.seed);
    const Placement pot_at = layout.place({0.34, 0.03, 0.0}, 0.09);
    // The lid turns with its own yaw on the pot (the knob's orientation varies).
    core::Random lid_random(core::Random::derive(params.seed, 3));
    const double lid_yaw =
        pot_at.yaw + lid_random.uniform(-1.0, 1.0) * params.layout.range(params.level).yaw_rad;
    scene_.instruction = "lift the lid off the pot";
    scene_.manipulated_object = "lid";

    const TextureSpec pot_texture = object_texture(
        "pot", {{0.55, 0.57, 0.60}, {0.30, 0.32, 0.35}, {0.70, 0.25, 0.20}}, params, random);
    const TextureSpec lid_texture = object_texture(
        "lid", {{0.80, 0.80, 0.78}, {0.45, 0.55, 0.65}, {0.85, 0.70, 0.40}}, params, random);
    add_texture(scene_, pot_texture);
    add_texture(scene_, lid_texture);

    ObjectBuilder pot("pot", {pot_at.x, pot_at.y, 0.0}, pot_at.yaw, pot_texture.name);
    pot.density(2500);
    const double outer = G::kPotInnerRadius + G::kPotWall;
    const double floor = pot.container_floor("body", outer, 0.004);
    pot.wall_ring("body", 16, G::kPotInnerRadius, G::kPotWall, floor, G::kPotHeight - 0.006);
    pot.wall_ring("rim", 16, G::kPotInnerRadius, G::kPotWall, G::kPotHeight - 0.006, G::kPotHeight);
    pot.box("handles", {0.012, 0.02, 0.006}, {0, outer + 0.012, G::kPotHeight - 0.02});
    pot.box("handles", {0.012, 0.02, 0.006}, {0, -outer - 0.012, G::kPotHeight - 0.02});
    scene_.bodies.push_back(pot.body());
    scene_.objects.push_back(pot.object());

    // Lid frame: origin on the rim plane at the pot axis, z up.
    ObjectBuilder lid("lid", {pot_at.x, pot_at.y, G::kPotHeight + 0.0005}, lid_yaw,
                      lid_texture.name);
    lid.density(900);
    lid.cylinder("lid", G::kLidRadius, G::kLidThickness / 2, {0, 0, G::kLidThickness / 2});
    lid.contact(grasp_material());
    lid.cylinder("knob", G::kKnobRadius, G::kKnobHeight / 2,
                 {0, 0, G::kLidThickness + G::kKnobHeight / 2});
    // The lip sits inside the pot opening; it is part of the lid but small and rarely seen.
    lid.contact({{0.3, 0.005, 0.0001}, 3});
    lid.cylinder("lid", G::kPotInnerRadius - G::kLipPlay, 0.004, {0, 0, -0.004});
    scene_.bodies.push_back(lid.body());
    scene_.objects.push_back(lid.object());
  }

  std::string name() const override { return "lifting"; }

  void bind(const mjModel* model) override {
    pot_body_ = task_body(model, "pot");
    lid_body_ = task_body(model, "lid");
  }

  void reset() override {
    streak_start_s_ = -1.0;
    best_hold_s_ = 0.0;
    max_height_m_ = 0.0;
  }

  void observe(const mjModel* /*model*/, const mjData* data) override {
    const double height = lid_height(data);
    max_height_m_ = std::max(max_height_m_, height);
    if (height >= params_.success.lifting_height_m) {
      if (streak_start_s_ < 0.0) streak_start_s_ = data->time;
      best_hold_s_ = std::max(best_hold_s_, data->time - streak_start_s_);
    } else {
      streak_start_s_ = -1.0;
    }
  }

  TaskOutcome outcome(const mjModel* /*model*/, const mjData* data) const override {
    TaskOutcome outcome;
    const double needed = params_.success.lifting_hold_s;
    // The tolerance absorbs the step quantisation of the held time.
    outcome.success = best_hold_s_ >= needed - 1e-6;
    char line[160];
    std::snprintf(line, sizeof(line),
                  "lid held >= %.3f m above the rim for %.2f s (need %.2f s); max height %.3f m",
                  params_.success.lifting_height_m, best_hold_s_, needed, max_height_m_);
    outcome.summary = line;
    outcome.metrics = {{"held_s", best_hold_s_},
                       {"max_height_m", max_height_m_},
                       {"height_now_m", lid_height(data)}};
    return outcome;
  }

 private:
  // Lid underside above the pot rim (both from the body frames).
  double lid_height(const mjData* data) const {
    const double rim_z = data->xpos[3 * pot_body_ + 2] + G::kPotHeight;
    return data->xpos[3 * lid_body_ + 2] - rim_z;
  }
  int pot_body_ = -1, lid_body_ = -1;
  double streak_start_s_ = -1.0, best_hold_s_ = 0.0, max_height_m_ = 0.0;
};

}  // namespace

std::unique_ptr<Task> make_lifting_task(const TaskParams& params) {
  return std::make_unique<LiftingTask>(params);
}

}  // namespace gv2r::sim
