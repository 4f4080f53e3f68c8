#include "core/common/text_strip.hpp"

#include <opencv2/imgproc.hpp>

namespace gv2r::core {

int draw_text_strip(cv::Mat& image, const std::string& text, double font_scale,
                    const cv::Scalar& colour, int top) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font_scale, 1, &baseline);
  const int height = size.height + baseline + 6;
  cv::rectangle(image, cv::Rect(0, top, image.cols, height), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(image, text, cv::Point(4, top + size.height + 3), cv::FONT_HERSHEY_SIMPLEX,
              font_scale, colour, 1, cv::LINE_AA);
  return height;
}

}  // namespace gv2r::core
