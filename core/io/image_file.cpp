#include "core/io/image_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <system_error>

namespace gv2r::core {
namespace {

uint32_t big_endian_u32(const std::array<unsigned char, 33>& bytes, size_t at) {
  return (uint32_t{bytes[at]} << 24) | (uint32_t{bytes[at + 1]} << 16) |
         (uint32_t{bytes[at + 2]} << 8) | uint32_t{bytes[at + 3]};
}

// Samples per pixel of a PNG colour type (0 gray, 2 RGB, 3 palette, 4 gray+alpha, 6 RGBA).
int png_channels(unsigned char color_type) {
  switch (color_type) {
    case 2:
      return 3;
    case 4:
      return 2;
    case 6:
      return 4;
    default:
      return 1;
  }
}

}  // namespace

std::optional<std::string> png_header_problem(const std::filesystem::path& path) {
  std::array<unsigned char, 33> header{};
  std::ifstream in(path, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(header.data()), header.size())) return std::nullopt;
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!std::equal(std::begin(kSignature), std::end(kSignature), header.begin()) ||
      std::string(header.begin() + 12, header.begin() + 16) != "IHDR")
    return std::nullopt;
  const uint32_t width = big_endian_u32(header, 16), height = big_endian_u32(header, 20);
  const std::string claimed = std::to_string(width) + "x" + std::to_string(height);
  if (width == 0 || height == 0)
    return path.string() + ": PNG header claims a " + claimed + " image";
  std::error_code ec;
  const double file_bytes = static_cast<double>(std::filesystem::file_size(path, ec));
  const double bits = std::max(1, static_cast<int>(header[24])) * png_channels(header[25]);
  const double raw_bytes = static_cast<double>(height) * (1.0 + std::ceil(width * bits / 8.0));
  if (!ec && raw_bytes > kMaxDeflateRatio * file_bytes)
    return path.string() + ": PNG header claims a " + claimed + " image, more than its " +
           std::to_string(static_cast<long long>(file_bytes)) + " bytes can hold";
  return std::nullopt;
}

cv::Mat read_image_file(const std::filesystem::path& path, int flags, std::string& problem) {
  if (const auto header = png_header_problem(path)) {
    problem = *header;
    return {};
  }
  cv::Mat image;
  try {
    image = cv::imread(path.string(), flags);
  } catch (const cv::Exception& e) {
    std::string reason = e.err;
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    problem = path.string() + ": image refused by the decoder (" + reason + ")";
    return {};
  }
  if (image.empty()) problem = path.string() + ": missing or unreadable image";
  return image;
}

}  // namespace gv2r::core
