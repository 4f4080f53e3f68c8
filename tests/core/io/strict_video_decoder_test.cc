#include "core/io/strict_video_decoder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "core/io/video_source.hpp"
#include "tests/fixtures/cli.hpp"
#include "tests/fixtures/input_error.hpp"
#include "tests/fixtures/synthetic_video.hpp"
#include "tests/fixtures/video_files.hpp"

namespace gv2r::core {
namespace {
namespace fs = std::filesystem;

constexpr int kFrames = 12;
const cv::Size kSize(160, 120);

// A texture sliding 2 px right and 1 px down per frame: every P-frame carries motion vectors
// and residuals, so damage to any of them changes pixels.
std::vector<cv::Mat> sliding_texture() {
  const cv::Mat texture = testing::procedural_texture(kSize, 5);
  std::vector<cv::Mat> frames;
  for (int t = 0; t < kFrames; ++t) {
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 2 * t, 0, 1, t);
    cv::Mat frame;
    cv::warpAffine(texture, frame, shift, kSize, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    frames.push_back(frame);
  }
  return frames;
}

std::vector<cv::Mat> decode_with_opencv(const fs::path& path) {
  cv::VideoCapture capture(path.string(), cv::CAP_FFMPEG);
  std::vector<cv::Mat> frames;
  for (cv::Mat frame; capture.read(frame);) frames.push_back(frame.clone());
  return frames;
}

double max_difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat difference;
  cv::absdiff(a, b, difference);
  double largest = 0;
  cv::minMaxLoc(difference.reshape(1), nullptr, &largest);
  return largest;
}

void overwrite(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(StrictVideoDecoder, CleanVideosHaveNone) {
  const fs::path dir = fixtures::fresh_output_dir("video_damage", "clean");
  fixtures::write_mp4(dir / "c0.mp4", sliding_texture());
  EXPECT_FALSE(find_video_damage(dir / "c0.mp4").has_value());
  {
    cv::VideoWriter writer((dir / "c1.avi").string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                           25, kSize);
    ASSERT_TRUE(writer.isOpened());
    for (const cv::Mat& frame : sliding_texture()) writer.write(frame);
  }
  EXPECT_FALSE(find_video_damage(dir / "c1.avi").has_value());
  EXPECT_FALSE(find_video_damage(dir / "missing.mp4").has_value()) << "opening is not its check";
}

// Zeroed bytes inside a P-frame: OpenCV decodes every frame, the decoder conceals the broken
// macroblocks, and the invented pixels differ from the clean video's. The damage is found at the
// first frame that differs, and VideoSource refuses the file.
TEST(StrictVideoDecoder, ConcealedDamageIsFoundAtTheFirstFrameItChangesAndRefused) {
  const fs::path dir = fixtures::fresh_output_dir("video_damage", "concealed");
  const fs::path path = dir / "c0.mp4";
  fixtures::write_mp4(path, sliding_texture());
  const std::vector<cv::Mat> clean = decode_with_opencv(path);
  ASSERT_EQ(clean.size(), static_cast<size_t>(kFrames));

  std::string bytes = fixtures::read_whole_file(path);
  const size_t at = bytes.size() / 2;
  std::fill(bytes.begin() + static_cast<long>(at), bytes.begin() + static_cast<long>(at + 48),
            '\0');
  overwrite(path, bytes);

  const std::vector<cv::Mat> damaged = decode_with_opencv(path);
  ASSERT_EQ(damaged.size(), clean.size()) << "the damage must be concealed, not end the stream";
  int first_changed = -1;
  for (int t = 0; t < kFrames && first_changed < 0; ++t)
    if (max_difference(clean[t], damaged[t]) > 30) first_changed = t;
  ASSERT_GE(first_changed, 1) << "the zeroed bytes must change a P-frame's pixels";

  const auto damage = find_video_damage(path);
  ASSERT_TRUE(damage.has_value());
  EXPECT_EQ(damage->frame, first_changed) << damage->reason;
  EXPECT_FALSE(damage->reason.empty());

  // VideoSource returns the clean frames before the damage, exactly as decoded, then refuses.
  std::vector<cv::Mat> returned;
  const std::string message = fixtures::input_error_of([&] {
    VideoSource source(path, kSize, FitMode::none);
    for (cv::Mat frame; source.read(frame);) returned.push_back(frame);
  });
  EXPECT_NE(message.find("c0.mp4: frame " + std::to_string(first_changed) + " of 12 is damaged: "),
            std::string::npos)
      << message;
  ASSERT_EQ(returned.size(), static_cast<size_t>(first_changed)) << "no damaged frame returned";
  for (int t = 0; t < first_changed; ++t)
    EXPECT_LE(max_difference(returned[t], clean[t]), 2.0) << "frame " << t << " is the clean one";
}

// The same for an MJPEG stream whose JPEG data is cut short inside one frame's entropy-coded
// segment: the JPEG decoder fills the rest, OpenCV shows the frame, the strict decoder refuses it.
TEST(StrictVideoDecoder, AnMjpegFrameWithMissingDataIsFound) {
  const fs::path dir = fixtures::fresh_output_dir("video_damage", "mjpeg");
  const fs::path path = dir / "c0.avi";
  {
    cv::VideoWriter writer(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, kSize);
    ASSERT_TRUE(writer.isOpened());
    for (const cv::Mat& frame : sliding_texture()) writer.write(frame);
  }
  std::string bytes = fixtures::read_whole_file(path);
  // The sixth JPEG (frame 5): its start of scan FF DA, then bytes replaced by an early EOI.
  size_t soi = 0;
  for (int k = 0; k <= 5; ++k) soi = bytes.find("\xff\xd8\xff", k == 0 ? 0 : soi + 1);
  ASSERT_NE(soi, std::string::npos);
  const size_t sos = bytes.find("\xff\xda", soi);
  ASSERT_NE(sos, std::string::npos);
  bytes[sos + 200] = '\xff';
  bytes[sos + 201] = '\xd9';
  overwrite(path, bytes);
  ASSERT_EQ(decode_with_opencv(path).size(), static_cast<size_t>(kFrames))
      << "OpenCV must still show every frame";

  const auto damage = find_video_damage(path);
  ASSERT_TRUE(damage.has_value());
  EXPECT_EQ(damage->frame, 5) << damage->reason;
}

}  // namespace
}  // namespace gv2r::core
