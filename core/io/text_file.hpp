#pragma once
// Reading a whole file into memory: configuration, URDF, experiment definitions and tables.

#include <filesystem>
#include <optional>
#include <string>

namespace gv2r::core {

/// The file's bytes (unchanged: binary mode); nullopt when the file cannot be opened.
std::optional<std::string> read_file_text(const std::filesystem::path& path);

/// The file's bytes. Throws InputError "<path>: <problem>" when the file cannot be opened.
std::string require_file_text(const std::filesystem::path& path, const std::string& problem);

}  // namespace gv2r::core
