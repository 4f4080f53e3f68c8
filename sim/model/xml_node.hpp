#pragma once
// A minimal XML element tree used to emit MJCF text (no parsing; attribute values are escaped).

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace gv2r::sim {

/// Formats a number with enough digits to round-trip a double exactly.
std::string format_number(double value);
/// Space-separated numbers ("0.1 0 0.5").
std::string format_numbers(const std::vector<double>& values);
std::string format_vector(const Eigen::Vector3d& v);

class XmlNode {
 public:
  explicit XmlNode(std::string tag) : tag_(std::move(tag)) {}

  /// Sets (or replaces) an attribute; returns *this for chaining.
  XmlNode& set(const std::string& key, const std::string& value);
  XmlNode& set(const std::string& key, const char* value) { return set(key, std::string(value)); }
  XmlNode& set(const std::string& key, double value) { return set(key, format_number(value)); }
  XmlNode& set(const std::string& key, int value) { return set(key, std::to_string(value)); }
  XmlNode& set(const std::string& key, const Eigen::Vector3d& value) {
    return set(key, format_vector(value));
  }
  XmlNode& set(const std::string& key, const std::vector<double>& values) {
    return set(key, format_numbers(values));
  }

  /// Appends a child element and returns a reference to it (valid until the next add()).
  XmlNode& add(const std::string& tag);
  /// Appends an existing subtree.
  XmlNode& add(XmlNode child);

  const std::string& tag() const { return tag_; }
  /// Value of an attribute, or "" when absent.
  std::string attribute(const std::string& key) const;
  const std::vector<XmlNode>& children() const { return children_; }
  std::vector<XmlNode>& children() { return children_; }

  /// Indented XML text of this element and its subtree.
  std::string to_string(int indent = 0) const;

 private:
  std::string tag_;
  std::vector<std::pair<std::string, std::string>> attributes_;
  std::vector<XmlNode> children_;
};

}  // namespace gv2r::sim
