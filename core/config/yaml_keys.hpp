#pragma once
// Duplicate keys in YAML input: yaml-cpp keeps both entries of a repeated key, and a lookup
// would silently see only one of them, so every YAML file a user writes is checked first.

#include <yaml-cpp/yaml.h>

#include <string>

namespace gv2r::core {

/// Throws InputError "<origin>: duplicate key 'a.b' (line N)" when a mapping anywhere in `node`
/// (sequence elements named "key[i]") repeats a key.
void require_unique_keys(const YAML::Node& node, const std::string& origin);

}  // namespace gv2r::core
