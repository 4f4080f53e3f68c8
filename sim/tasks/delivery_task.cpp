#include "sim/tasks/delivery_task.hpp"

#include <cmath>
#include <cstdio>

#include "sim/model/mujoco_state.hpp"
#include "sim/model/robot_mjcf.hpp"
#include "sim/tasks/task_support.hpp"

namespace gv2r::sim {
namespace {

using G = DeliveryGeometry;

double line_angle(double a, double b) {
  // Angle between two undirected lines with yaws a and b, in [0, pi/2].
  double d = std::fmod(std::fabs(a - b), M_PI);
  return std::min(d, M_PI - d);
}

class DeliveryTask : public Task {
 public:
  explicit DeliveryTask(const TaskParams& params) : Task(params) {
    core::Random random(core::Random::derive(params.seed, 2));
    LayoutSampler layout(params.level, params.layout, params.seed);
    const Placement tool_at = layout.place({0.34, -0.14, 0.0}, 0.09);
    const Placement tray_at = layout.place({0.42, 0.14, 0.0}, 0.10);
    scene_.instruction = "put the spatula onto the tray";
    scene_.manipulated_object = "spatula";

    const TextureSpec tool_texture = object_texture(
        "spatula", {{0.75, 0.55, 0.35}, {0.20, 0.22, 0.25}, {0.85, 0.25, 0.20}}, params, random);
    const TextureSpec tray_texture = object_texture(
        "tray", {{0.60, 0.75, 0.85}, {0.85, 0.85, 0.80}, {0.40, 0.60, 0.40}}, params, random);
    add_texture(scene_, tool_texture);
    add_texture(scene_, tray_texture);

    ObjectBuilder tool("spatula", {tool_at.x, tool_at.y, 0.0}, tool_at.yaw, tool_texture.name);
    tool.density(700).contact(grasp_material());
    tool.box("handle", {G::kHandleHalfLength, G::kHandleHalfWidth, G::kHandleHeight / 2},
             {0, 0, G::kHandleHeight / 2});
    tool.density(2700).contact({{0.6, 0.005, 0.0001}, 3});
    tool.box("head", {G::kHeadHalfLength, G::kHeadHalfWidth, G::kHeadThickness / 2},
             {G::kHeadCentreX, 0, G::kHeadThickness / 2});
    scene_.bodies.push_back(tool.body());
    scene_.objects.push_back(tool.object());

    ObjectBuilder tray("tray", {tray_at.x, tray_at.y, 0.0}, tray_at.yaw, tray_texture.name);
    tray.density(1200);
    tray.box("tray", {G::kTrayHalfLength, G::kTrayHalfWidth, G::kTrayThickness / 2},
             {0, 0, G::kTrayThickness / 2});
    scene_.bodies.push_back(tray.body());
    scene_.objects.push_back(tray.object());
  }

  std::string name() const override { return "delivery"; }

  void bind(const mjModel* model) override {
    tool_body_ = task_body(model, "spatula");
    tray_body_ = task_body(model, "tray");
  }

  TaskOutcome outcome(const mjModel* model, const mjData* data) const override {
    const core::Pose T_base_tool = body_pose(data, tool_body_);
    const core::Pose T_base_tray = body_pose(data, tray_body_);
    const Eigen::Vector3d head_centre = T_base_tool * Eigen::Vector3d(G::kHeadCentreX, 0, 0);
    const Eigen::Vector3d head_in_tray = T_base_tray.inverse() * head_centre;
    const double distance = std::hypot(head_in_tray.x(), head_in_tray.y());
    const double height = head_in_tray.z() - G::kTrayThickness;
    const double angle = line_angle(body_yaw(data, tool_body_), body_yaw(data, tray_body_));
    const bool released = !body_touches_group(model, data, tool_body_, kRobotGeomGroup);
    const double speed = free_body_speed(model, data, tool_body_);
    const auto& s = params_.success;
    TaskOutcome outcome;
    outcome.success = released && speed < s.rest_speed_m_s && distance <= s.delivery_distance_m &&
                      height <= s.delivery_height_m && height > -0.01 &&
                      angle <= s.delivery_angle_rad;
    char line[200];
    std::snprintf(line, sizeof(line),
                  "head %.3f m from the tray centre (max %.3f), %.3f m above it (max %.3f), "
                  "axis off by %.1f deg (max %.1f), %s",
                  distance, s.delivery_distance_m, height, s.delivery_height_m,
                  angle * 180.0 / M_PI, s.delivery_angle_rad * 180.0 / M_PI,
                  released ? "released" : "still held");
    outcome.summary = line;
    outcome.metrics = {{"distance_m", distance},
                       {"height_m", height},
                       {"angle_rad", angle},
                       {"released", released},
                       {"speed_m_s", speed}};
    return outcome;
  }

 private:
  int tool_body_ = -1, tray_body_ = -1;
};

}  // namespace

std::unique_ptr<Task> make_delivery_task(const TaskParams& params) {
  return std::make_unique<DeliveryTask>(params);
}

}  // namespace gv2r::sim
