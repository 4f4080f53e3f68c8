#include "sim/model/collision_guard.hpp"

#include <mujoco/mujoco.h>

#include <mutex>

namespace gv2r::sim {
namespace {

mjfCollision original_box_box = nullptr;

int guarded_box_box(const mjModel* m, const mjData* d, mjContact* con, int g1, int g2,
                    mjtNum margin) {
  const int count = original_box_box(m, d, con, g1, g2, margin);
  int kept = 0;
  for (int i = 0; i < count; ++i)
    if (con[i].dist > -kMaxBoxPenetrationM) con[kept++] = con[i];
  return kept;
}

}  // namespace

void install_box_box_guard() {
  static std::once_flag once;
  std::call_once(once, [] {
    original_box_box = mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX];
    mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX] = guarded_box_box;
  });
}

}  // namespace gv2r::sim
