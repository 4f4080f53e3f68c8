#include "experiments/trial.hpp"

namespace gv2r::exp {

double ModuleTimes::pre_execution_s() const {
  double total = 0.0;
  bool any = false;
  for (const double t : {video_s, anchors_s, tracking_s, pnp_s, grasp_s, ik_s}) {
    if (std::isnan(t)) continue;
    total += t;
    any = true;
  }
  return any ? total : kNotMeasured;
}

}  // namespace gv2r::exp
