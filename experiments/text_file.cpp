#include "experiments/text_file.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/common/error.hpp"

namespace gv2r::exp {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  core::require_input(in.good(), path.string() + ": missing or unreadable");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text_atomic(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.good()) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace gv2r::exp
