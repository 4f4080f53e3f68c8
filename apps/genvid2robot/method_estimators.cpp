#include "apps/genvid2robot/method_estimators.hpp"

#include <utility>
#include <vector>

#include "core/common/error.hpp"
#include "experiments/baselines/novaflow_style.hpp"
#include "experiments/baselines/rekep_style.hpp"
#include "experiments/baselines/rigvid_style.hpp"

namespace gv2r::app {
namespace {

using Factory = std::unique_ptr<core::MotionEstimator> (*)();

const std::vector<std::pair<std::string, Factory>>& factories() {
  static const std::vector<std::pair<std::string, Factory>> known = {
      {"genvid2robot", &core::make_rigid_verification_estimator},
      {"rigvid_style", &exp::make_rigvid_style_estimator},
      {"novaflow_style", &exp::make_novaflow_style_estimator},
      {"rekep_style", &exp::make_rekep_style_estimator},
  };
  return known;
}

}  // namespace

std::unique_ptr<core::MotionEstimator> make_method_estimator(const std::string& method) {
  for (const auto& [name, factory] : factories())
    if (name == method) return factory();
  throw core::InputError("--method " + method + ": unknown method (known: " + method_names_help() +
                         ")");
}

std::string method_names_help() {
  std::string names;
  for (const auto& [name, factory] : factories()) names += (names.empty() ? "" : " | ") + name;
  return names;
}

}  // namespace gv2r::app
