#include "sim/model/xml_node.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/common/xml_escape.hpp"

namespace gv2r::sim {

std::string format_number(double value) {
  if (value == 0.0) return "0";  // also turns -0 into 0
  char buffer[32];
  // 17 significant digits round-trip any double; %g drops trailing zeros.
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  // Prefer the shortest representation that parses back to the same value.
  for (int precision = 6; precision < 17; ++precision) {
    char shorter[32];
    std::snprintf(shorter, sizeof(shorter), "%.*g", precision, value);
    if (std::strtod(shorter, nullptr) == value) return shorter;
  }
  return buffer;
}

std::string format_numbers(const std::vector<double>& values) {
  std::string out;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out.push_back(' ');
    out.append(format_number(values[i]));
  }
  return out;
}

std::string format_vector(const Eigen::Vector3d& v) {
  return format_numbers({v.x(), v.y(), v.z()});
}

XmlNode& XmlNode::set(const std::string& key, const std::string& value) {
  for (auto& [k, v] : attributes_) {
    if (k == key) {
      v = value;
      return *this;
    }
  }
  attributes_.emplace_back(key, value);
  return *this;
}

XmlNode& XmlNode::add(const std::string& tag) {
  children_.emplace_back(tag);
  return children_.back();
}

XmlNode& XmlNode::add(XmlNode child) {
  children_.push_back(std::move(child));
  return children_.back();
}

std::string XmlNode::attribute(const std::string& key) const {
  for (const auto& [k, v] : attributes_)
    if (k == key) return v;
  return "";
}

std::string XmlNode::to_string(int indent) const {
  std::ostringstream out;
  const std::string pad(indent * 2, ' ');
  out << pad << "<" << tag_;
  for (const auto& [k, v] : attributes_) out << " " << k << "=\"" << core::escape_xml(v) << "\"";
  if (children_.empty()) {
    out << "/>\n";
    return out.str();
  }
  out << ">\n";
  for (const auto& child : children_) out << child.to_string(indent + 1);
  out << pad << "</" << tag_ << ">\n";
  return out.str();
}

}  // namespace gv2r::sim
