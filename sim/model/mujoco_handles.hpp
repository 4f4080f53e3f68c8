#pragma once
// RAII ownership of MuJoCo's model and data, loading a model from MJCF text, and name lookups.

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace gv2r::sim {

struct ModelDeleter {
  void operator()(mjModel* model) const noexcept { mj_deleteModel(model); }
};
struct DataDeleter {
  void operator()(mjData* data) const noexcept { mj_deleteData(data); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Compiles MJCF text (through an in-memory VFS, nothing is written to disk). Throws
/// std::runtime_error with MuJoCo's message when the model does not compile.
ModelPtr load_model_from_xml(const std::string& mjcf_text);

/// Allocates mjData for `model`. Throws std::runtime_error when MuJoCo cannot.
DataPtr make_data(const mjModel* model);

/// Id of the named element of `type` (mjOBJ_BODY, mjOBJ_GEOM, ...). Throws std::runtime_error
/// naming the element when it does not exist.
int require_id(const mjModel* model, mjtObj type, const std::string& name);

/// Name of element `id` of `type`, "" when unnamed.
std::string name_of(const mjModel* model, mjtObj type, int id);

}  // namespace gv2r::sim
