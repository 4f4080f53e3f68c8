#pragma once
// What each configuration key accepts, read from the compiled-in defaults
// (assets/config/default.yaml): the kind of a key is the kind of its default value, and a list
// keeps its default length unless it is one of the variable-length lists.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace gv2r::core {

enum class ValueKind { boolean, integer, number, string, number_list, string_list };

/// The kind of a default value (a scalar that decodes as a bool, an integer, a number, else a
/// string; a sequence of numbers or of strings).
ValueKind value_kind_of(const YAML::Node& default_value);

/// "a boolean (true | false)", "an integer", "a list of 3 numbers", ...; `length` 0 = any.
std::string describe_kind(ValueKind kind, std::size_t length);

/// The problem with `value` for `key` whose default is `default_value`, or nothing when it
/// fits: "verify.eps_mean_px: expected a number, got 'abc'".
std::optional<std::string> value_problem(const std::string& key, const YAML::Node& default_value,
                                         const YAML::Node& value);

/// Every leaf key of the defaults, dotted ("verify.eps_mean_px"), in file order.
const std::vector<std::string>& default_leaf_keys();

/// Levenshtein distance between two strings.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The default key closest to `key` by edit distance (ties: the first in file order).
std::string closest_key(const std::string& key);

/// The comment of `key` in default.yaml (the text after '#' on its line and on the comment
/// lines that continue it) without its provenance tag, or nothing when the key does not exist.
std::optional<std::string> key_comment(const std::string& key);

/// Where a default value comes from. default.yaml is the one place this is written: a key's
/// comment carries a tag "[paper: <equation or section of the paper>]" or "[ours: <the reason
/// or measurement behind the value>]"; a key without a tag takes the tag of its nearest
/// enclosing section (e.g. every key of `sim`, the twin, is the project's own).
struct KeyProvenance {
  bool from_paper = false;  ///< true: the paper's value; false: the project's own choice
  std::string detail;       ///< the tag's text after "paper:" / "ours:"
  std::string declared_at;  ///< the key whose comment holds the tag (the key or a section)
};

/// The provenance of `key`; nothing when the key does not exist or no tag covers it.
std::optional<KeyProvenance> key_provenance(const std::string& key);

/// One line: "the paper's value: Eq. ..." or "the project's own: ... (said of all of sim)".
std::string describe_provenance(const KeyProvenance& provenance, const std::string& key);

/// A node as one line of YAML flow text ("[1, 2]", "abc").
std::string flow_text(const YAML::Node& node);

}  // namespace gv2r::core
