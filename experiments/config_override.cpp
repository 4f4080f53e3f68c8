#include "experiments/config_override.hpp"

#include <yaml-cpp/yaml.h>

#include "core/common/error.hpp"

namespace gv2r::exp {
namespace {

enum class ValueKind { boolean, number, text, sequence, any };

bool is_bool_text(const std::string& text) {
  return text == "true" || text == "false" || text == "True" || text == "False" || text == "TRUE" ||
         text == "FALSE";
}

bool converts_to_number(const YAML::Node& node) {
  if (!node.IsScalar()) return false;
  try {
    node.as<double>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

ValueKind kind_of_default(const YAML::Node& node) {
  if (node.IsSequence()) return ValueKind::sequence;
  if (!node.IsScalar()) return ValueKind::any;
  if (is_bool_text(node.Scalar())) return ValueKind::boolean;
  if (converts_to_number(node)) return ValueKind::number;
  return ValueKind::text;
}

std::string shown(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

}  // namespace

std::string check_config_override(const core::Config& reference, const ConfigOverride& override_) {
  const auto parts = core::split_dotted_key(override_.key);
  YAML::Node value;
  try {
    value = YAML::Load(override_.value_yaml);
  } catch (const YAML::Exception&) {
    return "config key '" + override_.key + "': value is not valid YAML";
  }
  // Walk the defaults with const access only (a non-const operator[] would insert keys).
  const YAML::Node& root = reference.root();
  std::vector<YAML::Node> chain{root};
  for (const auto& part : parts) {
    const YAML::Node& parent = chain.back();
    const YAML::Node child = part.empty() || !parent.IsMap() ? YAML::Node() : parent[part];
    if (part.empty() || !parent.IsMap() || !child.IsDefined())
      return "unknown config key '" + override_.key + "'";
    chain.push_back(child);
  }
  const YAML::Node& target = chain.back();
  if (parts.empty() || target.IsMap())
    return "config key '" + override_.key + "' is a section, not a value";
  const std::string got = "got '" + shown(value) + "'";
  switch (kind_of_default(target)) {
    case ValueKind::boolean:
      if (!value.IsScalar() || !is_bool_text(value.Scalar()))
        return "config key '" + override_.key + "' takes a boolean (default " + shown(target) +
               "), " + got;
      break;
    case ValueKind::number:
      if (!converts_to_number(value))
        return "config key '" + override_.key + "' takes a number (default " + shown(target) +
               "), " + got;
      break;
    case ValueKind::text:
      if (!value.IsScalar())
        return "config key '" + override_.key + "' takes a single value (default " + shown(target) +
               "), " + got;
      break;
    case ValueKind::sequence:
      if (!value.IsSequence())
        return "config key '" + override_.key + "' takes a list (default " + shown(target) + "), " +
               got;
      break;
    case ValueKind::any:
      break;
  }
  return {};
}

void apply_config_overrides(core::Config& config, const std::vector<ConfigOverride>& overrides,
                            const std::string& where) {
  for (const auto& override_ : overrides) {
    const std::string problem = check_config_override(config, override_);
    core::require_input(problem.empty(), where + ": " + problem);
    YAML::Node overlay = YAML::Load(override_.value_yaml);
    const auto parts = core::split_dotted_key(override_.key);
    for (auto it = parts.rbegin(); it != parts.rend(); ++it) {
      YAML::Node wrapper(YAML::NodeType::Map);
      wrapper[*it] = overlay;
      overlay = wrapper;
    }
    YAML::Emitter out;
    out << overlay;
    config.merge_yaml(out.c_str(), where);
  }
}

}  // namespace gv2r::exp
