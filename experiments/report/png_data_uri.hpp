#pragma once
// Raster images embedded in the report: PNG-encoded (OpenCV) and base64 as a data: URI, so
// the report is one file that needs nothing else.

#include <opencv2/core.hpp>
#include <string>

namespace gv2r::exp {

/// RFC 4648 base64 of `bytes`, with padding.
std::string base64_encode(const std::vector<unsigned char>& bytes);

/// "data:image/png;base64,..." of a BGR or grey 8-bit image; empty for an empty image.
std::string png_data_uri(const cv::Mat& image);

}  // namespace gv2r::exp
