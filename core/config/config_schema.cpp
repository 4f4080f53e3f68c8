#include "core/config/config_schema.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/config/default_config.hpp"

namespace gv2r::core {
namespace {

// Lists whose length is the user's choice; every other list keeps its default length.
const std::set<std::string> kVariableLengthLists = {"grasp.insertion_depths_m",
                                                    "execution.release_tasks"};

bool is_bool(const YAML::Node& node) {
  bool flag = false;
  return node.IsScalar() && node.Tag() != "!" && YAML::convert<bool>::decode(node, flag);
}

bool is_integer(const YAML::Node& node) {
  long long integer = 0;
  return node.IsScalar() && node.Tag() != "!" && !is_bool(node) &&
         YAML::convert<long long>::decode(node, integer);
}

bool is_number(const YAML::Node& node) {
  double number = 0.0;
  return node.IsScalar() && node.Tag() != "!" && !is_bool(node) &&
         YAML::convert<double>::decode(node, number) && std::isfinite(number);
}

bool fits(ValueKind kind, const YAML::Node& value, std::size_t length) {
  switch (kind) {
    case ValueKind::boolean:
      return is_bool(value);
    case ValueKind::integer:
      return is_integer(value);
    case ValueKind::number:
      return is_number(value);
    case ValueKind::string:
      return value.IsScalar() || value.IsNull();  // `--set key=` gives the empty string
    case ValueKind::number_list:
    case ValueKind::string_list:
      if (!value.IsSequence() || (length > 0 && value.size() != length)) return false;
      for (const auto& item : value)
        if (kind == ValueKind::number_list ? !is_number(item) : !item.IsScalar()) return false;
      return true;
  }
  return false;
}

void collect_leaves(const YAML::Node& node, const std::string& prefix,
                    std::vector<std::string>& keys) {
  for (const auto& item : node) {
    const std::string full = prefix + item.first.as<std::string>();
    if (item.second.IsMap())
      collect_leaves(item.second, full + ".", keys);
    else
      keys.push_back(full);
  }
}

}  // namespace

ValueKind value_kind_of(const YAML::Node& default_value) {
  if (default_value.IsSequence()) {
    for (const auto& item : default_value)
      if (!is_number(item)) return ValueKind::string_list;
    return ValueKind::number_list;
  }
  if (is_bool(default_value)) return ValueKind::boolean;
  const std::string text = default_value.IsScalar() ? default_value.Scalar() : "";
  if (is_integer(default_value) && text.find_first_of(".eE") == std::string::npos)
    return ValueKind::integer;
  if (is_number(default_value)) return ValueKind::number;
  return ValueKind::string;
}

std::string describe_kind(ValueKind kind, std::size_t length) {
  const std::string count = length > 0 ? std::to_string(length) + " " : "";
  switch (kind) {
    case ValueKind::boolean:
      return "a boolean (true | false)";
    case ValueKind::integer:
      return "an integer";
    case ValueKind::number:
      return "a number";
    case ValueKind::string:
      return "a string";
    case ValueKind::number_list:
      return "a list of " + count + "numbers";
    case ValueKind::string_list:
      return "a list of " + count + "strings";
  }
  return "a value";
}

std::string flow_text(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

std::optional<std::string> value_problem(const std::string& key, const YAML::Node& default_value,
                                         const YAML::Node& value) {
  const ValueKind kind = value_kind_of(default_value);
  const bool listed = kind == ValueKind::number_list || kind == ValueKind::string_list;
  const std::size_t length = listed && !kVariableLengthLists.count(key) ? default_value.size() : 0;
  if (fits(kind, value, length)) return std::nullopt;
  std::string message = key + ": expected " + describe_kind(kind, length) + ", got '";
  message += flow_text(value);
  message += "'";
  if (listed && value.IsSequence()) message += " (" + std::to_string(value.size()) + " elements)";
  return message;
}

const std::vector<std::string>& default_leaf_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> all;
    collect_leaves(YAML::Load(kDefaultConfigYaml), "", all);
    return all;
  }();
  return keys;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string closest_key(const std::string& key) {
  const auto& keys = default_leaf_keys();
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const auto& candidate : keys) {
    const std::size_t distance = edit_distance(key, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

namespace {

struct YamlLine {
  std::size_t indent = 0;
  std::string key;      ///< empty for a comment-only or blank line
  std::string comment;  ///< text after '#', trimmed
};

std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

YamlLine parse_line(const std::string& line) {
  YamlLine parsed;
  parsed.indent = std::min(line.find_first_not_of(' '), line.size());
  const auto hash = line.find('#');
  if (hash != std::string::npos) {
    parsed.comment = trim(line.substr(hash + 1));
    parsed.indent = std::min(parsed.indent, hash);
  }
  const std::string body = line.substr(0, hash);
  const auto colon = body.find(':');
  if (colon != std::string::npos) parsed.key = trim(body.substr(0, colon));
  return parsed;
}

// The whole comment of `key` in default.yaml, provenance tag included.
std::optional<std::string> raw_key_comment(const std::string& key) {
  std::istringstream text(kDefaultConfigYaml);
  std::vector<std::pair<std::size_t, std::string>> path;  // (indent, key) of open sections
  std::string line;
  std::optional<std::string> comment;
  std::size_t key_indent = 0;
  while (std::getline(text, line)) {
    const YamlLine parsed = parse_line(line);
    if (parsed.key.empty()) {
      const bool continues = comment && !parsed.comment.empty() && parsed.indent > key_indent;
      if (!continues) {
        if (comment && !trim(line).empty()) break;
        continue;
      }
      *comment += (comment->empty() ? "" : " ") + parsed.comment;
      continue;
    }
    if (comment) break;
    while (!path.empty() && path.back().first >= parsed.indent) path.pop_back();
    path.emplace_back(parsed.indent, parsed.key);
    std::string dotted;
    for (const auto& [indent, part] : path) dotted += (dotted.empty() ? "" : ".") + part;
    if (dotted == key) {
      comment = parsed.comment;
      key_indent = parsed.indent;
    }
  }
  return comment;
}

struct SourceTag {
  std::string text;                ///< the comment without the tag
  std::optional<std::string> tag;  ///< "paper: ..." or "ours: ...", brackets removed
};

// Splits "epsilon_mean [paper: Eq. x]" into the text and the tag; brackets may nest inside
// the tag ("[ours: lambda_d in [0.3, 0.5]]").
SourceTag split_source_tag(const std::string& comment) {
  for (const char* opening : {"[paper:", "[ours:"}) {
    const auto begin = comment.find(opening);
    if (begin == std::string::npos) continue;
    int depth = 0;
    for (std::size_t end = begin; end < comment.size(); ++end) {
      depth += comment[end] == '[' ? 1 : comment[end] == ']' ? -1 : 0;
      if (depth != 0) continue;
      std::string text = trim(comment.substr(0, begin));
      const std::string after = trim(comment.substr(end + 1));
      if (!after.empty()) text += (text.empty() ? "" : " ") + after;
      return {text, trim(comment.substr(begin + 1, end - begin - 1))};
    }
  }
  return {comment, std::nullopt};
}

}  // namespace

std::optional<std::string> key_comment(const std::string& key) {
  const auto comment = raw_key_comment(key);
  if (!comment) return std::nullopt;
  return split_source_tag(*comment).text;
}

std::optional<KeyProvenance> key_provenance(const std::string& key) {
  if (!raw_key_comment(key)) return std::nullopt;
  // The key's own tag, else the tag of the nearest enclosing section that has one.
  for (std::string at = key; !at.empty();) {
    if (const auto tag = split_source_tag(raw_key_comment(at).value_or("")).tag) {
      const bool paper = tag->rfind("paper:", 0) == 0;
      return KeyProvenance{paper, trim(tag->substr(paper ? 6 : 5)), at};
    }
    const auto dot = at.rfind('.');
    at = dot == std::string::npos ? "" : at.substr(0, dot);
  }
  return std::nullopt;
}

std::string describe_provenance(const KeyProvenance& provenance, const std::string& key) {
  std::string text = provenance.from_paper ? "the paper's value: " : "the project's own: ";
  text += provenance.detail;
  if (provenance.declared_at != key) text += " (said of all of " + provenance.declared_at + ")";
  return text;
}

}  // namespace gv2r::core
