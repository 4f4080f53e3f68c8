#include "sim/tasks/sweeping_task.hpp"

#include <cmath>
#include <cstdio>

#include "sim/model/mujoco_handles.hpp"
#include "sim/model/mujoco_state.hpp"
#include "sim/tasks/task_support.hpp"

namespace gv2r::sim {
namespace {

using G = SweepingGeometry;

class SweepingTask : public Task {
 public:
  explicit SweepingTask(const TaskParams& params) : Task(params) {
    core::Random random(core::Random::derive(params.seed, 2));
    LayoutSampler layout(params.level, params.layout, params.seed);
    const Placement zone_at = layout.place({0.32, 0.13, 0.0}, 0.07);
    const Placement block_at = layout.place({0.32, -0.04, 0.0}, 0.03);
    const Placement brush_at = layout.place({0.32, -0.19, M_PI / 2}, 0.07);
    scene_.instruction = "sweep the block into the green square with the brush";
    scene_.manipulated_object = "brush";

    const TextureSpec brush_texture = object_texture(
        "brush", {{0.85, 0.65, 0.40}, {0.30, 0.45, 0.70}, {0.80, 0.30, 0.30}}, params, random);
    const TextureSpec block_texture = object_texture(
        "block", {{0.95, 0.85, 0.30}, {0.85, 0.40, 0.60}, {0.40, 0.80, 0.85}}, params, random);
    add_texture(scene_, brush_texture);
    add_texture(scene_, block_texture);

    ObjectBuilder brush("brush", {brush_at.x, brush_at.y, 0.0}, brush_at.yaw, brush_texture.name);
    brush.density(600).contact(grasp_material());
    brush.box("handle", {G::kHandleHalfLength, G::kHandleHalfWidth, G::kHandleHeight / 2},
              {0, 0, G::kHandleHeight / 2});
    brush.contact({{0.5, 0.005, 0.0001}, 3});
    brush.box("head", {G::kHeadHalfDepth, G::kHeadHalfWidth, G::kHeadHeight / 2},
              {G::kHeadCentreX, 0, G::kHeadHeight / 2});
    scene_.bodies.push_back(brush.body());
    scene_.objects.push_back(brush.object());

    ObjectBuilder block("block", {block_at.x, block_at.y, 0.0}, block_at.yaw, block_texture.name);
    block.density(800).contact({{0.5, 0.005, 0.0001}, 3});
    block.box("block", Eigen::Vector3d::Constant(G::kBlockHalfSize), {0, 0, G::kBlockHalfSize});
    scene_.bodies.push_back(block.body());
    scene_.objects.push_back(block.object());

    // The zone is paint on the table: drawn, never touched.
    XmlNode zone("geom");
    zone.set("name", "zone")
        .set("type", "box")
        .set("size", Eigen::Vector3d(G::kZoneHalfSize, G::kZoneHalfSize, 0.0005))
        .set("pos", Eigen::Vector3d(zone_at.x, zone_at.y, 0.0005))
        .set("quat", format_numbers({std::cos(zone_at.yaw / 2), 0, 0, std::sin(zone_at.yaw / 2)}))
        .set("rgba", "0.15 0.70 0.25 1")
        .set("contype", 0)
        .set("conaffinity", 0)
        .set("group", kSceneGeomGroup);
    scene_.bodies.push_back(zone);
  }

  std::string name() const override { return "sweeping"; }

  void bind(const mjModel* model) override {
    block_body_ = task_body(model, "block");
    zone_geom_ = require_id(model, mjOBJ_GEOM, "zone");
  }

  TaskOutcome outcome(const mjModel* model, const mjData* data) const override {
    const core::Pose T_base_zone = geom_pose(data, zone_geom_);
    const Eigen::Vector3d p_base(data->xpos[3 * block_body_], data->xpos[3 * block_body_ + 1],
                                 data->xpos[3 * block_body_ + 2]);
    const Eigen::Vector3d p_zone = T_base_zone.inverse() * p_base;
    const bool inside =
        std::fabs(p_zone.x()) <= G::kZoneHalfSize && std::fabs(p_zone.y()) <= G::kZoneHalfSize;
    const bool on_table = p_base.z() < 0.03;
    const double speed = free_body_speed(model, data, block_body_);
    TaskOutcome outcome;
    outcome.success = inside && on_table && speed < params_.success.rest_speed_m_s;
    const double distance = std::hypot(p_zone.x(), p_zone.y());
    char line[160];
    std::snprintf(line, sizeof(line),
                  "block %s the zone (%.3f m from its centre, half size %.3f)%s",
                  inside ? "inside" : "outside", distance, G::kZoneHalfSize,
                  on_table ? "" : ", not on the table");
    outcome.summary = line;
    outcome.metrics = {{"inside", inside},
                       {"distance_to_centre_m", distance},
                       {"on_table", on_table},
                       {"speed_m_s", speed}};
    return outcome;
  }

 private:
  int block_body_ = -1, zone_geom_ = -1;
};

}  // namespace

std::unique_ptr<Task> make_sweeping_task(const TaskParams& params) {
  return std::make_unique<SweepingTask>(params);
}

}  // namespace gv2r::sim
