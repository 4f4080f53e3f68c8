#pragma once
// Checks of a resolved configuration before any work: every key of an enumeration holds one
// of its accepted names, and the core sections pass their own parsers' range checks.

#include <functional>
#include <string>
#include <vector>

#include "core/config/config.hpp"

namespace gv2r::core {

/// A key that accepts fixed names. `parse` is the parser the pipeline reads it with (throws
/// InputError on any other name); empty when the key is read by name comparison.
struct ConfigChoice {
  std::string key;
  std::vector<std::string> names;
  std::function<void(const std::string&)> parse;
};

/// Every enumeration key of assets/config/default.yaml with its accepted names.
const std::vector<ConfigChoice>& config_choices();

/// "tracking.tracker: expected one of lk | dis | external, got 'cotracker'" for every
/// enumeration key whose value is not an accepted name, then every bound the parsers leave
/// unchecked ("verify.eps_mean_px: expected a number > 0, got -3"; thresholds, ratios, weights
/// and the run's candidate counts), then the first range problem of each core section
/// (anchors, tracking, verify, ik, trajectory, depth_compensation, grasp).
std::vector<std::string> config_problems(const Config& config);

/// Throws InputError listing every problem of config_problems().
void check_config(const Config& config);

}  // namespace gv2r::core
