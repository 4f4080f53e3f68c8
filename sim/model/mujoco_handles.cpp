#include "sim/model/mujoco_handles.hpp"

#include <cstring>
#include <stdexcept>

namespace gv2r::sim {
namespace {

// mjVFS is large (it holds the file table inline), so it lives on the heap.
struct VfsDeleter {
  void operator()(mjVFS* vfs) const noexcept {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

}  // namespace

ModelPtr load_model_from_xml(const std::string& mjcf_text) {
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const char* kName = "gv2r_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(mjcf_text.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot allocate the in-memory model file");
  const int index = mj_findFileVFS(vfs.get(), kName);
  std::memcpy(vfs->filedata[index], mjcf_text.data(), mjcf_text.size());
  char error[1024] = "";
  mjModel* model = mj_loadXML(kName, vfs.get(), error, sizeof(error));
  if (model == nullptr)
    throw std::runtime_error(std::string("MuJoCo: model does not compile: ") + error);
  return ModelPtr(model);
}

DataPtr make_data(const mjModel* model) {
  mjData* data = mj_makeData(model);
  if (data == nullptr) throw std::runtime_error("MuJoCo: cannot allocate mjData");
  return DataPtr(data);
}

int require_id(const mjModel* model, mjtObj type, const std::string& name) {
  const int id = mj_name2id(model, type, name.c_str());
  if (id < 0)
    throw std::runtime_error("MuJoCo model has no " + std::string(mju_type2Str(type)) + " named '" +
                             name + "'");
  return id;
}

std::string name_of(const mjModel* model, mjtObj type, int id) {
  const char* name = mj_id2name(model, type, id);
  return name == nullptr ? "" : name;
}

}  // namespace gv2r::sim
