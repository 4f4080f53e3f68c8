#include "experiments/baselines/baseline_estimators.hpp"

#include <algorithm>

#include "core/common/error.hpp"
#include "experiments/baselines/novaflow_style.hpp"
#include "experiments/baselines/rekep_style.hpp"
#include "experiments/baselines/rigvid_style.hpp"

namespace gv2r::exp {

std::unique_ptr<core::MotionEstimator> make_baseline_estimator(const std::string& method) {
  if (method == "rigvid_style") return make_rigvid_style_estimator();
  if (method == "novaflow_style") return make_novaflow_style_estimator();
  if (method == "rekep_style") return make_rekep_style_estimator();
  std::string valid;
  for (const auto& name : baseline_method_names()) valid += (valid.empty() ? "" : ", ") + name;
  throw core::InputError("unknown baseline method '" + method + "' (valid: " + valid + ")");
}

std::vector<std::string> baseline_method_names() {
  return {"novaflow_style", "rekep_style", "rigvid_style"};
}

bool is_baseline_method(const std::string& method) {
  const auto names = baseline_method_names();
  return std::find(names.begin(), names.end(), method) != names.end();
}

}  // namespace gv2r::exp
