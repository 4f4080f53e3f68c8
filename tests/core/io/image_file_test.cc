#include "core/io/image_file.hpp"
#include "core/io/text_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>

namespace gv2r::core {
namespace {
namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(GV2R_TEST_OUTPUT_DIR) / "image_file" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string bytes_of(const fs::path& path) { return read_file_text(path).value_or(std::string()); }

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(ImageFile, ReadsAPngAndAHighlyCompressedOne) {
  const fs::path dir = fresh_dir("plain");
  cv::imwrite((dir / "a.png").string(), cv::Mat(48, 64, CV_16U, cv::Scalar(700)));
  cv::imwrite((dir / "flat.png").string(), cv::Mat(1000, 1000, CV_8U, cv::Scalar(0)));
  std::string problem;
  const cv::Mat a = read_image_file(dir / "a.png", cv::IMREAD_UNCHANGED, problem);
  EXPECT_EQ(a.size(), cv::Size(64, 48));
  EXPECT_EQ(a.type(), CV_16UC1);
  EXPECT_EQ(read_image_file(dir / "flat.png", cv::IMREAD_GRAYSCALE, problem).size(),
            cv::Size(1000, 1000))
      << problem;
  EXPECT_FALSE(png_header_problem(dir / "flat.png").has_value());
}

TEST(ImageFile, AHeaderClaimingMoreThanTheFileHoldsIsRefusedBeforeDecoding) {
  const fs::path dir = fresh_dir("huge");
  cv::imwrite((dir / "a.png").string(), cv::Mat(48, 64, CV_16U, cv::Scalar(700)));
  std::string bytes = bytes_of(dir / "a.png");
  // IHDR width and height (big-endian, bytes 16-23): 100000 x 100000.
  for (size_t at : {16u, 20u}) {
    bytes[at] = 0;
    bytes[at + 1] = 0x01;
    bytes[at + 2] = static_cast<char>(0x86);
    bytes[at + 3] = static_cast<char>(0xa0);
  }
  write_bytes(dir / "huge.png", bytes);
  std::string problem;
  EXPECT_TRUE(read_image_file(dir / "huge.png", cv::IMREAD_UNCHANGED, problem).empty());
  EXPECT_NE(problem.find("huge.png: PNG header claims a 100000x100000 image, more than its"),
            std::string::npos)
      << problem;
  bytes[16] = bytes[17] = bytes[18] = bytes[19] = 0;
  write_bytes(dir / "zero.png", bytes);
  EXPECT_NE(png_header_problem(dir / "zero.png").value_or("").find("claims a 0x100000 image"),
            std::string::npos);
}

TEST(ImageFile, MissingAndDamagedFilesAreProblemsNotExceptions) {
  const fs::path dir = fresh_dir("damaged");
  std::string problem;
  EXPECT_TRUE(read_image_file(dir / "none.png", cv::IMREAD_COLOR, problem).empty());
  EXPECT_NE(problem.find("none.png: missing or unreadable image"), std::string::npos) << problem;
  cv::Mat noise(120, 160, CV_16U);
  cv::randu(noise, 0, 65535);
  cv::imwrite((dir / "noise.png").string(), noise);
  std::string bytes = bytes_of(dir / "noise.png");
  bytes.erase(bytes.size() / 2, 4);  // the decoder fails part-way through the pixel data
  write_bytes(dir / "cut.png", bytes);
  problem.clear();
  EXPECT_TRUE(read_image_file(dir / "cut.png", cv::IMREAD_UNCHANGED, problem).empty());
  EXPECT_NE(problem.find("cut.png: missing or unreadable image"), std::string::npos) << problem;
}

}  // namespace
}  // namespace gv2r::core
