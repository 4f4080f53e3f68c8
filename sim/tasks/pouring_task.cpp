#include "sim/tasks/pouring_task.hpp"

#include <cmath>
#include <tuple>

#include "core/common/error.hpp"
#include "sim/model/mujoco_state.hpp"
#include "sim/tasks/task_support.hpp"

namespace gv2r::sim {
namespace {

using G = PouringGeometry;

class PouringTask : public Task {
 public:
  explicit PouringTask(const TaskParams& params) : Task(params) {
    core::require_input(
        params.success.pouring_spheres >= 10 && params.success.pouring_spheres <= 24,
        "sim.success.pouring_spheres: must be between 10 and 24");
    core::Random random(core::Random::derive(params.seed, 2));
    LayoutSampler layout(params.level, params.layout, params.seed);
    // The cup pours towards the bowl about the camera's viewing direction (its mount stands low
    // on the robot's right and looks along the tilt axis, sim.camera_mounts.pouring): the
    // tilt then turns the cup in the image rather than away from it, and a side grasp from
    // the robot's side, whose approach is the tilt axis, makes the tilt a roll of the wrist.
    // The handle points away from the bowl. Both stand 0.58 m / 0.43 m out so that the
    // lifted, tilted cup does not fold the elbow to its limit (joint 4).
    const Placement cup_at = layout.place({G::kCupX, G::kCupY, G::kCupYaw}, 0.065);
    const Placement bowl_at = layout.place({G::kBowlX, G::kBowlY, 0.0}, 0.085);
    scene_.instruction = "pour the balls from the cup into the bowl";
    scene_.manipulated_object = "cup";

    const TextureSpec cup_texture = object_texture(
        "cup", {{0.92, 0.90, 0.85}, {0.85, 0.80, 0.65}, {0.75, 0.85, 0.92}}, params, random);
    const TextureSpec bowl_texture = object_texture(
        "bowl", {{0.80, 0.55, 0.35}, {0.60, 0.70, 0.80}, {0.90, 0.90, 0.90}}, params, random);
    add_texture(scene_, cup_texture);
    add_texture(scene_, bowl_texture);

    add_cup(cup_at, cup_texture.name);
    add_spheres(cup_at, params.success.pouring_spheres);
    add_bowl(bowl_at, bowl_texture.name);
    add_far_table();
  }

  std::string name() const override { return "pouring"; }

  void bind(const mjModel* model) override {
    bowl_body_ = task_body(model, "bowl");
    sphere_bodies_.clear();
    for (const auto& name : sphere_names_) sphere_bodies_.push_back(task_body(model, name));
  }

  TaskOutcome outcome(const mjModel* /*model*/, const mjData* data) const override {
    const core::Pose T_base_bowl = body_pose(data, bowl_body_);
    int inside = 0;
    for (const int body : sphere_bodies_) {
      const Eigen::Vector3d p_bowl =
          T_base_bowl.inverse() *
          Eigen::Vector3d(data->xpos[3 * body], data->xpos[3 * body + 1], data->xpos[3 * body + 2]);
      if (std::hypot(p_bowl.x(), p_bowl.y()) < G::kBowlInnerRadius && p_bowl.z() > 0.0 &&
          p_bowl.z() < G::kBowlHeight + G::kInBowlAboveRim)
        ++inside;
    }
    const int total = static_cast<int>(sphere_bodies_.size());
    const int needed =
        static_cast<int>(std::ceil(params_.success.pouring_min_fraction * total - 1e-9));
    TaskOutcome outcome;
    outcome.success = inside >= needed;
    outcome.summary = std::to_string(inside) + " of " + std::to_string(total) +
                      " spheres in the bowl (need " + std::to_string(needed) + ")";
    outcome.metrics = {{"spheres_in_bowl", inside}, {"spheres_total", total}, {"needed", needed}};
    return outcome;
  }

 private:
  void add_cup(const Placement& cup_at, const std::string& texture) {
    const double outer = G::kCupInnerRadius + G::kCupWall;
    ObjectBuilder cup("cup", {cup_at.x, cup_at.y, 0.0}, cup_at.yaw, texture);
    cup.density(1100).contact(grasp_material());
    const double cup_floor = cup.container_floor("body", outer, 0.003);
    cup.wall_ring("body", 12, G::kCupInnerRadius, G::kCupWall, cup_floor, G::kCupHeight - 0.006);
    cup.wall_ring("rim", 12, G::kCupInnerRadius, G::kCupWall, G::kCupHeight - 0.006, G::kCupHeight);
    // The handle points along the cup's +x axis.
    cup.box("handle", {0.012, 0.004, 0.004}, {outer + 0.010, 0, 0.068});
    cup.box("handle", {0.012, 0.004, 0.004}, {outer + 0.010, 0, 0.022});
    cup.box("handle", {0.004, 0.004, 0.027}, {outer + 0.020, 0, 0.045});
    scene_.bodies.push_back(cup.body());
    scene_.objects.push_back(cup.object());
  }

  // Spheres in layers of four, each layer turned by 45 degrees.
  void add_spheres(const Placement& cup_at, int count) {
    for (int i = 0; i < count; ++i) {
      const int layer = i / 4;
      const double angle = M_PI / 2.0 * (i % 4) + (layer % 2) * M_PI / 4.0 + cup_at.yaw;
      const double r = 0.012;
      const Eigen::Vector3d p(cup_at.x + r * std::cos(angle), cup_at.y + r * std::sin(angle),
                              0.005 + G::kSphereRadius + 0.0005 + layer * 0.0155);
      const std::string name = "sphere_" + std::string(i < 10 ? "0" : "") + std::to_string(i);
      ObjectBuilder sphere(name, p, 0.0, "");
      sphere.density(2500).contact({{0.4, 0.005, 0.0001}, 3});
      sphere.sphere("ball", G::kSphereRadius, {0, 0, 0})
          .set("rgba", i % 2 ? "0.95 0.35 0.10 1" : "0.15 0.45 0.95 1");
      scene_.bodies.push_back(sphere.body());
      scene_.objects.push_back(sphere.object());
      sphere_names_.push_back(name);
    }
  }

  void add_bowl(const Placement& bowl_at, const std::string& texture) {
    ObjectBuilder bowl("bowl", {bowl_at.x, bowl_at.y, 0.0}, bowl_at.yaw, texture);
    bowl.density(1500);
    const double bowl_floor =
        bowl.container_floor("body", G::kBowlInnerRadius + G::kBowlWall, 0.004);
    bowl.wall_ring("body", 16, G::kBowlInnerRadius, G::kBowlWall, bowl_floor, G::kBowlHeight);
    scene_.bodies.push_back(bowl.body());
    scene_.objects.push_back(bowl.object());
  }

  // Drawn only: the table continued beyond its far edges (x > 1.0, y > 0.6, out to x 1.8 /
  // y 1.5). From pouring's low camera the lifted cup is otherwise seen against the void
  // beyond the floor, which changes the look of every anchor near its silhouette. Pouring's
  // own, so that the other tasks' images stay as they were.
  void add_far_table() {
    for (const auto& [name, size, pos] :
         {std::tuple{"table_far_x", "0.4 1.05 0.02", "1.4 0.45 -0.02"},
          std::tuple{"table_far_y", "0.65 0.45 0.02", "0.35 1.05 -0.02"}}) {
      XmlNode geom("geom");
      geom.set("name", name)
          .set("type", "box")
          .set("size", size)
          .set("pos", pos)
          .set("material", kTableMaterial)
          .set("group", kSceneGeomGroup)
          .set("contype", 0)
          .set("conaffinity", 0);
      scene_.bodies.push_back(geom);
    }
  }

  std::vector<std::string> sphere_names_;
  std::vector<int> sphere_bodies_;
  int bowl_body_ = -1;
};

}  // namespace

std::unique_ptr<Task> make_pouring_task(const TaskParams& params) {
  return std::make_unique<PouringTask>(params);
}

}  // namespace gv2r::sim
