#include "core/config/config.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "core/common/error.hpp"
#include "core/config/config_schema.hpp"
#include "core/config/default_config.hpp"
#include "core/config/yaml_keys.hpp"
#include "core/io/text_file.hpp"

namespace gv2r::core {
namespace {

// Overlays `src` onto `dst` (both maps) and records every problem instead of stopping at the
// first: a key not in `defaults` (with the closest default key), a mapping where a value
// belongs or the reverse, a value not of the default's kind. Bad values are not merged.
void merge_checked(YAML::Node dst, const YAML::Node& defaults, const YAML::Node& src,
                   const std::string& prefix, const std::string& origin,
                   std::vector<std::string>& problems) {
  if (!src.IsMap()) {
    problems.push_back(origin + ": " + (prefix.empty() ? "document" : prefix) +
                       " must be a mapping of keys to values");
    return;
  }
  for (const auto& item : src) {
    const std::string key = item.first.as<std::string>();
    const std::string full = prefix.empty() ? key : prefix + "." + key;
    if (!defaults.IsMap() || !defaults[key].IsDefined()) {
      problems.push_back(origin + ": unknown key '" + full + "' (did you mean " +
                         closest_key(full) + "?)");
      continue;
    }
    const YAML::Node default_value = defaults[key];
    if (default_value.IsMap()) {
      merge_checked(dst[key], default_value, item.second, full, origin, problems);
    } else if (item.second.IsMap()) {
      problems.push_back(origin + ": key '" + full + "' takes a value, not a mapping");
    } else if (const auto problem = value_problem(full, default_value, item.second)) {
      problems.push_back(origin + ": " + *problem);
    } else {
      dst[key] = YAML::Clone(item.second);
    }
  }
}

void require_unique_keys_under(const YAML::Node& node, const std::string& prefix,
                               const std::string& origin) {
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i)
      require_unique_keys_under(node[i], prefix + "[" + std::to_string(i) + "]", origin);
    return;
  }
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& item : node) {
    const std::string key = item.first.IsScalar() ? item.first.Scalar() : "?";
    const std::string full = prefix.empty() ? key : prefix + "." + key;
    require_input(seen.insert(key).second, origin + ": duplicate key '" + full + "' (line " +
                                               std::to_string(item.first.Mark().line + 1) + ")");
    require_unique_keys_under(item.second, full, origin);
  }
}

void throw_problems(const std::vector<std::string>& problems) {
  if (!problems.empty()) throw InputError(join_problems(problems));
}

}  // namespace

void require_unique_keys(const YAML::Node& node, const std::string& origin) {
  require_unique_keys_under(node, "", origin);
}

std::string join_problems(const std::vector<std::string>& problems) {
  std::string text = problems.size() == 1
                         ? std::string()
                         : "config: " + std::to_string(problems.size()) + " problems: ";
  for (std::size_t i = 0; i < problems.size(); ++i) text += (i > 0 ? "; " : "") + problems[i];
  return text;
}

std::vector<std::string> split_dotted_key(const std::string& dotted_key) {
  std::vector<std::string> parts;
  std::stringstream stream(dotted_key);
  std::string part;
  while (std::getline(stream, part, '.')) parts.push_back(part);
  return parts;
}

Config::Config() : root_(YAML::Load(kDefaultConfigYaml)) {}

void Config::merge_file(const std::filesystem::path& path) {
  std::vector<std::string> problems;
  merge_file(path, problems);
  throw_problems(problems);
}

void Config::merge_file(const std::filesystem::path& path, std::vector<std::string>& problems) {
  const std::optional<std::string> text = read_file_text(path);
  if (!text) {
    problems.push_back(path.string() + ": cannot open config file");
    return;
  }
  merge_yaml(*text, path.string(), problems);
}

void Config::merge_yaml(const std::string& yaml_text, const std::string& origin) {
  std::vector<std::string> problems;
  merge_yaml(yaml_text, origin, problems);
  throw_problems(problems);
}

void Config::merge_yaml(const std::string& yaml_text, const std::string& origin,
                        std::vector<std::string>& problems) {
  YAML::Node user;
  try {
    user = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    problems.push_back(origin + ": not valid YAML (" + e.msg + ")");
    return;
  }
  require_unique_keys(user, origin);
  if (user.IsNull()) return;  // an empty file changes nothing
  merge_checked(root_, YAML::Load(kDefaultConfigYaml), user, "", origin, problems);
}

void Config::set(const std::string& assignment) {
  std::vector<std::string> problems;
  set(assignment, problems);
  throw_problems(problems);
}

void Config::set(const std::string& assignment, std::vector<std::string>& problems) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    problems.push_back("--set " + assignment + ": expected section.key=value");
    return;
  }
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  const auto parts = split_dotted_key(key);
  // Build {a: {b: value}} and merge it with the same checks as a file.
  YAML::Node value_node;
  try {
    value_node = YAML::Load(value);
  } catch (const YAML::Exception&) {
    problems.push_back("--set " + assignment + ": value is not valid YAML");
    return;
  }
  YAML::Node overlay = value_node;
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) {
    YAML::Node wrapper(YAML::NodeType::Map);
    wrapper[*it] = overlay;
    overlay = wrapper;
  }
  merge_checked(root_, YAML::Load(kDefaultConfigYaml), overlay, "", "--set", problems);
}

YAML::Node Config::lookup(const std::string& dotted_key) const {
  YAML::Node node = YAML::Clone(root_);
  for (const auto& part : split_dotted_key(dotted_key)) {
    require_input(node.IsMap() && node[part].IsDefined(),
                  "config: missing key '" + dotted_key + "'");
    node = node[part];
  }
  return node;
}

bool Config::has(const std::string& dotted_key) const {
  YAML::Node node = YAML::Clone(root_);
  for (const auto& part : split_dotted_key(dotted_key)) {
    if (!node.IsMap() || !node[part].IsDefined()) return false;
    node = node[part];
  }
  return true;
}

void Config::throw_bad_value(const std::string& key, const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  throw InputError("config: key '" + key + "' has a value of the wrong type: " + out.c_str());
}

std::string Config::to_yaml() const {
  YAML::Emitter out;
  out << root_;
  return std::string(out.c_str()) + "\n";
}

namespace {

nlohmann::json yaml_to_json(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      nlohmann::json j = nlohmann::json::object();
      for (const auto& item : node) j[item.first.as<std::string>()] = yaml_to_json(item.second);
      return j;
    }
    case YAML::NodeType::Sequence: {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& item : node) j.push_back(yaml_to_json(item));
      return j;
    }
    case YAML::NodeType::Scalar: {
      const std::string text = node.Scalar();
      if (node.Tag() == "!") return text;  // quoted in the YAML: a string
      bool flag = false;
      if (YAML::convert<bool>::decode(node, flag)) return flag;
      long long integer = 0;
      if (YAML::convert<long long>::decode(node, integer)) return integer;
      double number = 0.0;
      if (YAML::convert<double>::decode(node, number)) return number;
      return text;
    }
    default:
      return nullptr;
  }
}

}  // namespace

nlohmann::json Config::to_json() const { return yaml_to_json(root_); }

void Config::write_resolved(const std::filesystem::path& dir) const {
  std::filesystem::create_directories(dir);
  std::ofstream out(dir / "config.yaml");
  out << to_yaml();
  require_input(out.good(), (dir / "config.yaml").string() + ": cannot write");
}

}  // namespace gv2r::core
