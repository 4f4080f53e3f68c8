#include "core/io/video_source.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <utility>

#include "core/common/error.hpp"
#include "core/io/text_file.hpp"
#include "tests/fixtures/input_error.hpp"
#include "tests/fixtures/synthetic_video.hpp"
#include "tests/fixtures/video_files.hpp"

namespace gv2r::core {
namespace {
namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  return fixtures::fresh_output_dir("video_source", name);
}

// Frames with a moving bright dot on a texture, so that content and order can be checked.
std::vector<cv::Mat> dot_frames(int count, cv::Size size) {
  const cv::Mat texture = testing::procedural_texture(size, 3) * 0.5;
  std::vector<cv::Mat> frames;
  for (int t = 0; t < count; ++t) {
    cv::Mat frame = texture.clone();
    cv::circle(frame, cv::Point(size.width / 4 + 4 * t, size.height / 2), 4,
               cv::Scalar(255, 255, 255), cv::FILLED);
    frames.push_back(frame);
  }
  return frames;
}

using fixtures::write_mp4;
const auto write_folder = fixtures::write_frame_folder;

cv::Point brightest(const cv::Mat& frame_bgr) {
  cv::Mat gray;
  cv::cvtColor(frame_bgr, gray, cv::COLOR_BGR2GRAY);
  cv::GaussianBlur(gray, gray, cv::Size(5, 5), 0);
  cv::Point location;
  cv::minMaxLoc(gray, nullptr, nullptr, nullptr, &location);
  return location;
}

const auto error_of = fixtures::input_error_of;

TEST(VideoSource, ReadsAnMp4FrameByFrameAtTheCameraSize) {
  const fs::path path = fresh_dir("mp4") / "c0.mp4";
  const auto frames = dot_frames(20, cv::Size(160, 120));
  write_mp4(path, frames);
  VideoSource video(path, cv::Size(160, 120), FitMode::none);
  EXPECT_EQ(video.name(), "c0");
  ASSERT_TRUE(video.frame_count().has_value());
  EXPECT_EQ(*video.frame_count(), 20);
  ASSERT_TRUE(video.fps().has_value());
  EXPECT_NEAR(*video.fps(), 25.0, 1e-6);
  EXPECT_EQ(video.video_size(), cv::Size(160, 120));
  cv::Mat frame;
  int t = 0;
  while (video.read(frame)) {
    ASSERT_EQ(frame.type(), CV_8UC3);
    ASSERT_EQ(frame.size(), cv::Size(160, 120));
    // mp4v is lossy: content within a few gray levels, the dot where it was drawn.
    EXPECT_LT(cv::norm(frame, frames[static_cast<size_t>(t)], cv::NORM_L1) / frame.total() / 3,
              6.0);
    EXPECT_LE(cv::norm(brightest(frame) - cv::Point(40 + 4 * t, 60)), 1.5) << "frame " << t;
    ++t;
  }
  EXPECT_EQ(t, 20);
  EXPECT_EQ(video.frames_read(), 20);
  EXPECT_FALSE(video.read(frame));
}

TEST(VideoSource, ReadsOtherContainers) {
  const fs::path path = fresh_dir("avi") / "c5.avi";
  const auto frames = dot_frames(6, cv::Size(160, 120));
  {
    cv::VideoWriter writer(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10,
                           cv::Size(160, 120));
    ASSERT_TRUE(writer.isOpened());
    for (const auto& frame : frames) writer.write(frame);
  }
  VideoSource video(path, cv::Size(160, 120), FitMode::none);
  cv::Mat frame;
  int t = 0;
  while (video.read(frame)) {
    EXPECT_LE(cv::norm(brightest(frame) - cv::Point(40 + 4 * t, 60)), 1.5) << "frame " << t;
    ++t;
  }
  EXPECT_EQ(t, 6);
}

// `frames` as an MJPG AVI; returns the file's bytes.
std::string write_mjpg_avi(const fs::path& path, const std::vector<cv::Mat>& frames) {
  {
    cv::VideoWriter writer(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10,
                           frames[0].size());
    EXPECT_TRUE(writer.isOpened()) << path;
    for (const auto& frame : frames) writer.write(frame);
  }
  return read_file_text(path).value_or(std::string());
}

void overwrite(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Reads `path` to its end; returns the InputError message ("" when none) and the frames read.
// The error reading `path` to its end gives (or "") and the frames read before it; `ahead`:
// with decode_ahead().
std::pair<std::string, int> read_to_end(const fs::path& path, bool ahead = false) {
  int frames = 0;
  const std::string message = error_of([&] {
    VideoSource video(path, cv::Size(160, 120), FitMode::none);
    if (ahead) video.decode_ahead(3);
    cv::Mat frame;
    while (video.read(frame)) ++frames;
  });
  return {message, frames};
}

TEST(VideoSource, ATruncatedVideoIsRefusedNotShortened) {
  const fs::path path = fresh_dir("truncated") / "c0.avi";
  const std::string bytes = write_mjpg_avi(path, dot_frames(30, cv::Size(160, 120)));
  ASSERT_EQ(read_to_end(path), std::make_pair(std::string(), 30));
  overwrite(path, bytes.substr(0, bytes.size() * 6 / 10));  // 60 % of the file
  const auto [message, frames] = read_to_end(path);
  // 60 % of 30 equal frames: frame 17 is the one the file ends in.
  EXPECT_NE(message.find("c0.avi: frame 17 of 30 is damaged: the file ends inside it (truncated)"),
            std::string::npos)
      << message;
  EXPECT_EQ(frames, 17) << "the clean frames before it, no more";
}

TEST(VideoSource, FramesThatFailToDecodeInTheMiddleAreAnError) {
  const fs::path path = fresh_dir("corrupted") / "c1.avi";
  std::string bytes = write_mjpg_avi(path, dot_frames(30, cv::Size(160, 120)));
  cv::RNG rng(7);
  const size_t begin = bytes.size() / 2 - 10000;
  for (size_t i = begin; i < begin + 20000; ++i) bytes[i] = static_cast<char>(rng.uniform(0, 256));
  overwrite(path, bytes);
  const auto [message, frames] = read_to_end(path);
  EXPECT_NE(message.find("c1.avi: frame "), std::string::npos) << message;
  EXPECT_NE(message.find(" of 30 is damaged: "), std::string::npos) << message;
  const size_t at = message.find("c1.avi: frame ") + std::string("c1.avi: frame ").size();
  EXPECT_EQ(frames, std::stoi(message.substr(at))) << "the clean frames before it, no more";
  EXPECT_GE(frames, 5) << "the damage is in the middle of the file";
}

TEST(VideoSource, NonMonotoneFrameTimestampsAreRefused) {
  const fs::path dir = fresh_dir("timestamps");
  const auto frames = dot_frames(8, cv::Size(64, 48));
  fixtures::write_mkv_with_timestamps(dir / "ordered.mkv", frames,
                                      {0, 40, 80, 120, 160, 200, 240, 280});
  EXPECT_EQ(read_to_end(dir / "ordered.mkv"), std::make_pair(std::string(), 8));
  // Frame 4 stamped after frame 5: the frame order is not the time order.
  fixtures::write_mkv_with_timestamps(dir / "swapped.mkv", frames,
                                      {0, 40, 80, 120, 250, 200, 240, 280});
  const auto [message, read] = read_to_end(dir / "swapped.mkv");
  EXPECT_NE(message.find("swapped.mkv: frame 5 has timestamp 200 ms, before frame 4 at 250 ms"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("non-monotone"), std::string::npos) << message;
  EXPECT_LE(read, 5);  // frames 0-4 at most (decoding runs one frame ahead)
}

TEST(VideoSource, DecodingAheadGivesTheSameFramesAndTheSameErrorsAtTheSameFrame) {
  const fs::path dir = fresh_dir("ahead");
  const auto frames = dot_frames(20, cv::Size(160, 120));
  write_mp4(dir / "c0.mp4", frames);
  VideoSource direct(dir / "c0.mp4", cv::Size(160, 120), FitMode::none);
  VideoSource ahead(dir / "c0.mp4", cv::Size(160, 120), FitMode::none);
  ahead.decode_ahead(4);
  cv::Mat a, b;
  int t = 0;
  while (direct.read(a)) {
    ASSERT_TRUE(ahead.read(b)) << "frame " << t;
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << "frame " << t;
    EXPECT_EQ(ahead.frames_read(), ++t);
  }
  EXPECT_FALSE(ahead.read(b));
  EXPECT_EQ(t, 20);

  // A damaged file: the same message after the same clean frames.
  std::string bytes = write_mjpg_avi(dir / "c1.avi", dot_frames(30, cv::Size(160, 120)));
  cv::RNG rng(7);
  const size_t begin = bytes.size() / 2 - 10000;
  for (size_t i = begin; i < begin + 20000; ++i) bytes[i] = static_cast<char>(rng.uniform(0, 256));
  overwrite(dir / "c1.avi", bytes);
  const auto damaged = read_to_end(dir / "c1.avi");
  ASSERT_FALSE(damaged.first.empty());
  EXPECT_EQ(read_to_end(dir / "c1.avi", true), damaged);
  overwrite(dir / "c2.avi", bytes.substr(0, bytes.size() * 6 / 10));
  EXPECT_EQ(read_to_end(dir / "c2.avi", true), read_to_end(dir / "c2.avi"));
}

TEST(VideoSource, AMovedSourceThatDecodedAheadGoesOnWithTheNextFrame) {
  const fs::path path = fresh_dir("ahead_moved") / "c0.mp4";
  write_mp4(path, dot_frames(20, cv::Size(160, 120)));
  VideoSource reference(path, cv::Size(160, 120), FitMode::none);
  std::vector<cv::Mat> expected;
  for (cv::Mat f; reference.read(f);) expected.push_back(f);
  VideoSource first(path, cv::Size(160, 120), FitMode::none);
  first.decode_ahead(5);
  cv::Mat frame;
  for (int t = 0; t < 7; ++t) ASSERT_TRUE(first.read(frame));
  VideoSource moved = std::move(first);  // stops the thread; its decoded frames come first
  int t = 7;
  while (moved.read(frame)) {
    ASSERT_LT(t, 20);
    EXPECT_EQ(cv::norm(frame, expected[static_cast<size_t>(t)], cv::NORM_INF), 0.0) << t;
    ++t;
  }
  EXPECT_EQ(t, 20);
  EXPECT_EQ(moved.frames_read(), 20);
}

TEST(VideoSource, ReadsAFrameFolderInOrderExactly) {
  const fs::path dir = fresh_dir("folder") / "c1";
  auto frames = dot_frames(5, cv::Size(80, 60));
  write_folder(dir, frames);
  cv::Mat gray;  // a gray frame image is read as BGR
  cv::cvtColor(frames[4], gray, cv::COLOR_BGR2GRAY);
  cv::imwrite((dir / "frame_0004.png").string(), gray);
  cv::cvtColor(gray, frames[4], cv::COLOR_GRAY2BGR);
  std::ofstream(dir / "notes.txt") << "not a frame";
  VideoSource video(dir, cv::Size(80, 60), FitMode::none);
  EXPECT_EQ(video.name(), "c1");
  EXPECT_EQ(video.frame_count().value(), 5);
  EXPECT_FALSE(video.fps().has_value());
  cv::Mat frame;
  std::vector<cv::Mat> kept;
  while (video.read(frame)) kept.push_back(frame);  // frames the caller keeps stay intact
  ASSERT_EQ(kept.size(), 5u);
  for (size_t t = 0; t < kept.size(); ++t)
    EXPECT_EQ(cv::norm(kept[t], frames[t], cv::NORM_INF), 0.0) << "frame " << t;
}

TEST(VideoSource, ReadsUnpaddedFrameNumbersInNumericOrder) {
  const fs::path dir = fresh_dir("unpadded") / "c2";
  fs::create_directories(dir);
  const auto frames = dot_frames(12, cv::Size(80, 60));
  // 0.png ... 11.png: in text order 10.png and 11.png would come right after 1.png.
  for (size_t t = 0; t < frames.size(); ++t)
    cv::imwrite((dir / (std::to_string(t) + ".png")).string(), frames[t]);
  VideoSource video(dir, cv::Size(80, 60), FitMode::none);
  ASSERT_EQ(video.frame_count().value(), 12);
  cv::Mat frame;
  for (size_t t = 0; t < frames.size(); ++t) {
    ASSERT_TRUE(video.read(frame));
    EXPECT_EQ(cv::norm(frame, frames[t], cv::NORM_INF), 0.0) << "frame " << t;
  }
}

TEST(VideoSource, ResizesAVideoOfTheSameAspectAndMapsItsPixels) {
  const fs::path dir = fresh_dir("resize") / "c2";
  write_folder(dir, dot_frames(3, cv::Size(320, 240)));
  VideoSource video(dir, cv::Size(160, 120), FitMode::none);
  EXPECT_EQ(video.video_size(), cv::Size(320, 240));
  // Pixel centres: u_cam = (u_vid + 0.5) / 2 - 0.5.
  const Eigen::Vector2d mapped = video.video_to_camera().apply({80, 120});
  EXPECT_NEAR(mapped.x(), 39.75, 1e-9);
  EXPECT_NEAR(mapped.y(), 59.75, 1e-9);
  cv::Mat frame;
  ASSERT_TRUE(video.read(frame));
  EXPECT_EQ(frame.size(), cv::Size(160, 120));
  EXPECT_LE(cv::norm(brightest(frame) - cv::Point(40, 60)), 1.0);
  // Within the 0.5 % aspect tolerance a size that only rounds differently is resized too.
  const fs::path near_dir = fresh_dir("near") / "c3";
  write_folder(near_dir, dot_frames(2, cv::Size(641, 480)));
  EXPECT_NO_THROW(VideoSource(near_dir, cv::Size(640, 480), FitMode::none));
}

TEST(VideoSource, AnotherAspectIsAnErrorWithoutAFitModeAndCropsOrStretchesWithOne) {
  const fs::path dir = fresh_dir("aspect") / "wide";
  write_folder(dir, dot_frames(3, cv::Size(320, 180)));  // 16:9 into a 4:3 camera
  const std::string message =
      error_of([&] { VideoSource(dir, cv::Size(160, 120), FitMode::none); });
  EXPECT_NE(message.find(dir.string()), std::string::npos) << message;
  EXPECT_NE(message.find("aspect"), std::string::npos) << message;
  EXPECT_NE(message.find("fit_mode"), std::string::npos) << message;

  // crop: the centred 240x180 window, scaled by 2/3.
  VideoSource cropped(dir, cv::Size(160, 120), FitMode::crop);
  const Eigen::Vector2d c = cropped.video_to_camera().apply({40, 90});
  EXPECT_NEAR(c.x(), (40 - 40 + 0.5) * 160.0 / 240 - 0.5, 1e-9);
  EXPECT_NEAR(c.y(), (90 + 0.5) * 120.0 / 180 - 0.5, 1e-9);
  cv::Mat frame;
  ASSERT_TRUE(cropped.read(frame));
  EXPECT_EQ(frame.size(), cv::Size(160, 120));
  EXPECT_LE(cv::norm(brightest(frame) - cv::Point(27, 60)), 1.0);  // dot at video (80, 90)

  // resize: x by 1/2, y by 2/3.
  VideoSource stretched(dir, cv::Size(160, 120), FitMode::resize);
  const Eigen::Vector2d s = stretched.video_to_camera().apply({80, 90});
  EXPECT_NEAR(s.x(), 80.5 / 2 - 0.5, 1e-9);
  EXPECT_NEAR(s.y(), 90.5 * 120.0 / 180 - 0.5, 1e-9);
  ASSERT_TRUE(stretched.read(frame));
  EXPECT_EQ(frame.size(), cv::Size(160, 120));
  EXPECT_LE(cv::norm(brightest(frame) - cv::Point(40, 60)), 1.0);
}

TEST(VideoSource, OneFrameVideosAreErrors) {
  const fs::path dir = fresh_dir("one");
  write_mp4(dir / "single.mp4", dot_frames(1, cv::Size(64, 48)));
  std::string message =
      error_of([&] { VideoSource(dir / "single.mp4", cv::Size(64, 48), FitMode::none); });
  EXPECT_NE(message.find("single.mp4"), std::string::npos) << message;
  EXPECT_NE(message.find("only one frame"), std::string::npos) << message;
  write_folder(dir / "single", dot_frames(1, cv::Size(64, 48)));
  message = error_of([&] { VideoSource(dir / "single", cv::Size(64, 48), FitMode::none); });
  EXPECT_NE(message.find("only one frame"), std::string::npos) << message;
}

TEST(VideoSource, EmptyAndUnopenableVideosAreErrors) {
  const fs::path dir = fresh_dir("bad");
  write_mp4(dir / "empty.mp4", {});
  std::string message =
      error_of([&] { VideoSource(dir / "empty.mp4", cv::Size(64, 48), FitMode::none); });
  EXPECT_NE(message.find("empty.mp4"), std::string::npos) << message;
  EXPECT_TRUE(message.find("empty") != std::string::npos ||
              message.find("cannot be opened") != std::string::npos)
      << message;

  std::ofstream(dir / "garbage.mp4") << "this is not a video";
  message = error_of([&] { VideoSource(dir / "garbage.mp4", cv::Size(64, 48), FitMode::none); });
  EXPECT_NE(message.find("garbage.mp4"), std::string::npos) << message;
  EXPECT_NE(message.find("cannot be opened"), std::string::npos) << message;

  message = error_of([&] { VideoSource(dir / "missing.mp4", cv::Size(64, 48), FitMode::none); });
  EXPECT_NE(message.find("missing.mp4: video file not found"), std::string::npos) << message;

  fs::create_directories(dir / "no-frames");
  message = error_of([&] { VideoSource(dir / "no-frames", cv::Size(64, 48), FitMode::none); });
  EXPECT_NE(message.find("no frame image"), std::string::npos) << message;

  // Frames of one folder must share a size.
  const auto frames = dot_frames(3, cv::Size(64, 48));
  write_folder(dir / "mixed", frames);
  cv::imwrite((dir / "mixed" / "frame_0002.png").string(), dot_frames(1, cv::Size(32, 24))[0]);
  VideoSource mixed(dir / "mixed", cv::Size(64, 48), FitMode::none);
  cv::Mat frame;
  ASSERT_TRUE(mixed.read(frame));
  ASSERT_TRUE(mixed.read(frame));
  message = error_of([&] { mixed.read(frame); });
  EXPECT_NE(message.find("frame_0002.png"), std::string::npos) << message;
}

TEST(VideoSource, InMemoryFramesStreamWithTheSameRules) {
  VideoSource video(dot_frames(4, cv::Size(320, 240)), "rendered", cv::Size(160, 120),
                    FitMode::none);
  EXPECT_EQ(video.name(), "rendered");
  EXPECT_EQ(video.frame_count().value(), 4);
  VideoSource moved = std::move(video);
  cv::Mat frame;
  int count = 0;
  while (moved.read(frame)) {
    EXPECT_EQ(frame.size(), cv::Size(160, 120));
    ++count;
  }
  EXPECT_EQ(count, 4);
  EXPECT_THROW(VideoSource(dot_frames(1, cv::Size(64, 48)), "one", cv::Size(64, 48), FitMode::none),
               InputError);
}

TEST(ListCandidates, FindsVideosAndFrameFoldersSortedByNameIgnoringOtherFiles) {
  const fs::path dir = fresh_dir("candidates");
  write_mp4(dir / "b.mp4", dot_frames(2, cv::Size(64, 48)));
  write_folder(dir / "a", dot_frames(2, cv::Size(64, 48)));
  std::ofstream(dir / "a.tracks.npy") << "x";
  std::ofstream(dir / "notes.txt") << "x";
  fs::create_directories(dir / "empty-subfolder");
  std::ofstream(dir / "C.AVI") << "x";  // extensions are case-insensitive
  const auto candidates = list_candidates(dir);
  ASSERT_EQ(candidates.size(), 3u);
  EXPECT_EQ(candidates[0].name, "C");
  EXPECT_EQ(candidates[1].name, "a");
  EXPECT_TRUE(candidates[1].is_frame_folder);
  EXPECT_EQ(candidates[2].name, "b");
  EXPECT_FALSE(candidates[2].is_frame_folder);
  EXPECT_EQ(candidates[2].path, dir / "b.mp4");
}

TEST(ListCandidates, ASymbolicLinkLoopIsAnErrorNamingIt) {
  const fs::path dir = fresh_dir("link-loop");
  write_mp4(dir / "c.mp4", dot_frames(2, cv::Size(64, 48)));
  fs::create_symlink("b.mp4", dir / "a.mp4");
  fs::create_symlink("a.mp4", dir / "b.mp4");
  const std::string message = error_of([&] { list_candidates(dir); });
  EXPECT_NE(message.find("symbolic link cannot be followed"), std::string::npos) << message;
  EXPECT_NE(message.find(".mp4"), std::string::npos) << message;
  // A loop among a frame folder's images is refused too.
  fs::remove(dir / "a.mp4");
  fs::remove(dir / "b.mp4");
  write_folder(dir / "f", dot_frames(2, cv::Size(64, 48)));
  fs::create_symlink("9.png", dir / "f" / "9.png");
  EXPECT_NE(error_of([&] { list_candidates(dir); }).find("f/9.png: symbolic link"),
            std::string::npos);
  // A dangling link that is not named like a candidate (an editor's lock file) is ignored.
  fs::remove(dir / "f" / "9.png");
  fs::create_symlink("nowhere", dir / ".#notes");
  EXPECT_EQ(list_candidates(dir).size(), 2u);
}

TEST(ListCandidates, ADirectoryWithoutVideosIsAnErrorNamingIt) {
  const fs::path dir = fresh_dir("no-videos");
  std::ofstream(dir / "anchors.json") << "{}";
  std::string message = error_of([&] { list_candidates(dir); });
  EXPECT_NE(message.find(dir.string()), std::string::npos) << message;
  EXPECT_NE(message.find("no candidate video"), std::string::npos) << message;
  message = error_of([&] { list_candidates(dir / "missing"); });
  EXPECT_NE(message.find("not found"), std::string::npos) << message;
  write_mp4(dir / "x.mp4", dot_frames(2, cv::Size(64, 48)));
  write_folder(dir / "x", dot_frames(2, cv::Size(64, 48)));
  message = error_of([&] { list_candidates(dir); });
  EXPECT_NE(message.find("two candidates are named 'x'"), std::string::npos) << message;
}

TEST(FitMode, ParsesItsNamesAndRejectsOthers) {
  EXPECT_EQ(parse_fit_mode("none"), FitMode::none);
  EXPECT_EQ(parse_fit_mode("crop"), FitMode::crop);
  EXPECT_EQ(parse_fit_mode("resize"), FitMode::resize);
  EXPECT_STREQ(fit_mode_name(FitMode::crop), "crop");
  EXPECT_THROW(parse_fit_mode("stretch"), InputError);
}

}  // namespace
}  // namespace gv2r::core
