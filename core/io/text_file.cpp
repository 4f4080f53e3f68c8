#include "core/io/text_file.hpp"

#include <fstream>
#include <sstream>

#include "core/common/error.hpp"

namespace gv2r::core {

std::optional<std::string> read_file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in.good()) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string require_file_text(const std::filesystem::path& path, const std::string& problem) {
  std::optional<std::string> text = read_file_text(path);
  require_input(text.has_value(), path.string() + ": " + problem);
  return std::move(*text);
}

}  // namespace gv2r::core
