#include "sim/backend/sim_backend.hpp"

#include <algorithm>
#include <cctype>

#include "core/common/error.hpp"

namespace gv2r::sim {

hw::Backend make_sim_backend(std::shared_ptr<Twin> twin) {
  hw::Backend backend;
  backend.camera = std::make_unique<SimCamera>(twin);
  backend.arm = std::make_unique<SimArm>(twin);
  backend.gripper = std::make_unique<SimGripper>(twin);
  return backend;
}

std::shared_ptr<Twin> twin_of(const hw::Backend& backend) {
  const auto* camera = dynamic_cast<const SimCamera*>(backend.camera.get());
  return camera == nullptr ? nullptr : camera->twin();
}

std::uint64_t parse_seed(const std::string& text) {
  const bool digits =
      !text.empty() && text.size() <= 19 &&
      std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
  core::require_input(digits, "--seed " + text + ": expected a non-negative integer");
  return std::stoull(text);
}

void register_backend() {
  hw::register_backend("sim", [](const hw::BackendOptions& options) {
    const std::string task = options.get("task");
    core::require_input(!task.empty(), "--backend sim: a --task is required");
    const std::uint64_t seed = parse_seed(options.get("seed", "0"));
    const LayoutLevel level = parse_layout_level(options.get("perturb", "fixed"));
    auto twin = std::make_shared<Twin>(TwinOptions::from_config(options.config, task, level, seed));
    return make_sim_backend(std::move(twin));
  });
}

}  // namespace gv2r::sim
