#pragma once
// Reading an image file (PNG, JPEG, ...) with OpenCV, refusing before any allocation a PNG
// whose header claims more pixels than its bytes can hold, and turning OpenCV's own refusals
// (an image beyond its size limit) into a problem message instead of an exception.

#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace gv2r::core {

/// Largest ratio of decoded to compressed size deflate reaches (zlib: about 1032:1).
inline constexpr double kMaxDeflateRatio = 1032.0;

/// What is wrong with a PNG's header (IHDR): a zero side, or a raw image larger than
/// kMaxDeflateRatio times the file ("header claims 100000x100000 ..."). Nothing for files that
/// are not PNG or whose header is fine (the decoder checks the rest).
std::optional<std::string> png_header_problem(const std::filesystem::path& path);

/// cv::imread(path, flags) after png_header_problem; an empty Mat with `problem` set ("<path>:
/// ...") when the file is missing, unreadable or refused.
cv::Mat read_image_file(const std::filesystem::path& path, int flags, std::string& problem);

}  // namespace gv2r::core
