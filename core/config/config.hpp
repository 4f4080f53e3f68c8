#pragma once
// The resolved configuration: compiled-in defaults (assets/config/default.yaml), then an
// optional user file, then `--set section.key=value` overrides. Every key a user gives must
// exist in the defaults, so a misspelt parameter is an error rather than silently ignored.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gv2r::core {

class Config {
 public:
  /// The compiled-in defaults.
  Config();
  /// Copies are deep: a YAML::Node copy would share the tree, so set() on a copy would change
  /// the original.
  Config(const Config& other) : root_(YAML::Clone(other.root_)) {}
  Config& operator=(const Config& other) {
    if (this != &other) root_ = YAML::Clone(other.root_);
    return *this;
  }
  Config(Config&&) = default;
  Config& operator=(Config&&) = default;

  /// Merges a YAML file over the current values. Throws InputError naming the file and key
  /// of every problem: an unknown key (with the closest known one), or a value that is not of
  /// the kind of its default (config_schema.hpp).
  void merge_file(const std::filesystem::path& path);
  /// Merges YAML text (same rules as merge_file); `origin` names it in error messages.
  void merge_yaml(const std::string& yaml_text, const std::string& origin);
  /// Applies one "section.key=value" override. Throws InputError on unknown key or bad value.
  void set(const std::string& assignment);
  /// The same three, appending each problem to `problems` instead of throwing; the values
  /// without a problem are merged.
  void merge_file(const std::filesystem::path& path, std::vector<std::string>& problems);
  void merge_yaml(const std::string& yaml_text, const std::string& origin,
                  std::vector<std::string>& problems);
  void set(const std::string& assignment, std::vector<std::string>& problems);

  /// Typed access by dotted key ("verify.eps_mean_px"). Throws InputError when the key is
  /// missing or the value does not convert.
  template <typename T>
  T get(const std::string& dotted_key) const {
    const YAML::Node node = lookup(dotted_key);
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      throw_bad_value(dotted_key, node);
    }
  }
  bool has(const std::string& dotted_key) const;
  /// A copy of the value (or section) at a dotted key. Throws InputError when it is missing.
  YAML::Node value_at(const std::string& dotted_key) const { return lookup(dotted_key); }

  /// The whole resolved tree as YAML text (written next to outputs as config.yaml).
  std::string to_yaml() const;
  /// The same tree as JSON (scalars become booleans, integers, numbers or strings), e.g. for
  /// the "config" field of trial.json.
  nlohmann::json to_json() const;
  /// Writes `config.yaml` into `dir`.
  void write_resolved(const std::filesystem::path& dir) const;
  const YAML::Node& root() const { return root_; }

 private:
  YAML::Node lookup(const std::string& dotted_key) const;
  [[noreturn]] static void throw_bad_value(const std::string& key, const YAML::Node& node);
  YAML::Node root_;
};

/// Problems as one line: the problem itself, or "config: N problems: a; b; ...".
std::string join_problems(const std::vector<std::string>& problems);

/// Splits "a.b.c" into {"a","b","c"}.
std::vector<std::string> split_dotted_key(const std::string& dotted_key);

}  // namespace gv2r::core
