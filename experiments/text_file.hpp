#pragma once
// Whole-file text I/O of the run folders (definition.yaml, config/<variant>.yaml).

#include <filesystem>
#include <string>

namespace gv2r::exp {

/// The file's bytes. Throws core::InputError "<path>: missing or unreadable".
std::string read_text(const std::filesystem::path& path);

/// Writes `text` to a temporary file beside `path` and renames it over `path` (creating the
/// parent folders): readers never see a partial file. Throws std::runtime_error on failure.
void write_text_atomic(const std::filesystem::path& path, const std::string& text);

}  // namespace gv2r::exp
