#include "core/io/text_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/error.hpp"
#include "tests/fixtures/video_files.hpp"

namespace gv2r::core {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return fixtures::fresh_output_dir("text_file", name); }

TEST(TextFile, ReadsEveryByteUnchanged) {
  const fs::path path = scratch("bytes") / "data.bin";
  const std::string bytes("a\r\nb\0c\n\xff", 8);
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(read_file_text(path), bytes);
  EXPECT_EQ(require_file_text(path, "cannot open"), bytes);
}

TEST(TextFile, AnEmptyFileIsEmptyText) {
  const fs::path path = scratch("empty") / "empty.txt";
  std::ofstream(path, std::ios::binary).flush();
  EXPECT_EQ(read_file_text(path), std::string());
}

TEST(TextFile, AMissingFileIsNoTextOrAnInputErrorNamingIt) {
  const fs::path path = scratch("missing") / "absent.yaml";
  EXPECT_EQ(read_file_text(path), std::nullopt);
  try {
    require_file_text(path, "cannot open config file");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": cannot open config file");
  }
}

}  // namespace
}  // namespace gv2r::core
