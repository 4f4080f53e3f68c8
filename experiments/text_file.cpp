#include "experiments/text_file.hpp"

#include <fstream>
#include <stdexcept>

#include "core/common/error.hpp"
#include "core/io/text_file.hpp"

namespace gv2r::exp {

std::string read_text(const std::filesystem::path& path) {
  return core::require_file_text(path, "missing or unreadable");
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
