#pragma once
// A definition's `section.key: value` configuration overrides, validated against core::Config
// (every key must exist in assets/config/default.yaml and the value must have the default's
// kind) before anything runs.

#include <string>
#include <vector>

#include "core/config/config.hpp"

namespace gv2r::exp {

struct ConfigOverride {
  std::string key;         // dotted, e.g. "verify.filter"
  std::string value_yaml;  // the value as YAML text, e.g. "false", "random", "[1, 2]"
  friend bool operator==(const ConfigOverride&, const ConfigOverride&) = default;
};

/// Empty when `override_` is valid for `reference`; otherwise the problem, naming the key:
/// "unknown config key 'verify.filtr'", "config key 'verify' is a section, not a value",
/// "config key 'verify.filter' takes a boolean (default true), got 'maybe'".
std::string check_config_override(const core::Config& reference, const ConfigOverride& override_);

/// Applies the overrides in order. Throws core::InputError "<where>: <problem>".
void apply_config_overrides(core::Config& config, const std::vector<ConfigOverride>& overrides,
                            const std::string& where);

}  // namespace gv2r::exp
