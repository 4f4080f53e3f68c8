#pragma once
// A task of the paper (pouring, lifting, delivery, sweeping): its scene (objects built from
// primitives, named parts, seeded textures, perturbed layout) and its success check, which is
// computed from the physics state only (mjModel + mjData), never from images.

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/model/xml_node.hpp"
#include "sim/render/procedural_texture.hpp"
#include "sim/tasks/layout.hpp"
#include "sim/tasks/object_builder.hpp"

namespace gv2r::sim {

/// Success thresholds of the four checks (config section sim.success).
struct SuccessThresholds {
  int pouring_spheres = 12;           ///< spheres in the cup at the start (>= 10)
  double pouring_min_fraction = 0.5;  ///< fraction that must end inside the bowl
  double lifting_height_m = 0.08;     ///< lid bottom above the pot rim
  double lifting_hold_s = 1.0;        ///< ... continuously for this long
  double delivery_distance_m = 0.04;  ///< tool head centre to target centre, horizontal
  double delivery_angle_rad = 0.349;  ///< tool axis to target axis (20 deg)
  double delivery_height_m = 0.02;    ///< head bottom above the target surface, at most
  double rest_speed_m_s = 0.05;       ///< objects slower than this are at rest
  bool operator==(const SuccessThresholds&) const = default;
};

struct TaskParams {
  LayoutLevel level = LayoutLevel::kFixed;
  std::uint64_t seed = 0;
  LayoutOptions layout;
  SuccessThresholds success;
  int texture_size_px = 128;
  bool operator==(const TaskParams&) const = default;
};

/// What a task adds to the MJCF and what the twin must know about it.
struct TaskScene {
  std::string instruction;
  std::vector<XmlNode> assets;  ///< textures and materials
  std::vector<XmlNode> bodies;  ///< worldbody children (objects, zones)
  std::vector<TextureSpec> textures;
  std::vector<SceneObject> objects;
  std::string manipulated_object;  ///< the object the robot moves (its parts go to the bundle)
};

struct TaskOutcome {
  bool success = false;
  std::string summary;     ///< one line, e.g. "7 of 12 spheres in the bowl (need 6)"
  nlohmann::json metrics;  ///< task-specific numbers
};

class Task {
 public:
  virtual ~Task() = default;
  virtual std::string name() const = 0;
  const TaskScene& scene() const { return scene_; }
  const TaskParams& params() const { return params_; }
  /// Resolves element names to ids in the compiled model (called once by the twin).
  virtual void bind(const mjModel* model) = 0;
  /// Forgets time-dependent history (called when the episode starts).
  virtual void reset() {}
  /// Called after every physics step, for criteria that depend on time.
  virtual void observe(const mjModel* /*model*/, const mjData* /*data*/) {}
  /// The check on the current state (and the history seen by observe()).
  virtual TaskOutcome outcome(const mjModel* model, const mjData* data) const = 0;

 protected:
  explicit Task(const TaskParams& params) : params_(params) {}
  TaskParams params_;
  TaskScene scene_;
};

/// "pouring", "lifting", "delivery", "sweeping".
const std::vector<std::string>& task_names();

/// Builds the task scene for (name, level, seed). Throws core::InputError for an unknown name.
std::unique_ptr<Task> make_task(const std::string& name, const TaskParams& params);

}  // namespace gv2r::sim
