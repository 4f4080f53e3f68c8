#include "sim/tasks/task.hpp"

#include "core/common/error.hpp"
#include "sim/tasks/delivery_task.hpp"
#include "sim/tasks/lifting_task.hpp"
#include "sim/tasks/pouring_task.hpp"
#include "sim/tasks/sweeping_task.hpp"

namespace gv2r::sim {

const std::vector<std::string>& task_names() {
  static const std::vector<std::string> names = {"pouring", "lifting", "delivery", "sweeping"};
  return names;
}

std::unique_ptr<Task> make_task(const std::string& name, const TaskParams& params) {
  if (name == "pouring") return make_pouring_task(params);
  if (name == "lifting") return make_lifting_task(params);
  if (name == "delivery") return make_delivery_task(params);
  if (name == "sweeping") return make_sweeping_task(params);
  throw core::InputError("--task " + name +
                         ": unknown task (pouring, lifting, delivery, sweeping)");
}

}  // namespace gv2r::sim
