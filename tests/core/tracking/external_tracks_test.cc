#include "core/tracking/external_tracks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <opencv2/imgcodecs.hpp>

#include "core/common/error.hpp"
#include "core/io/npy.hpp"
#include "tests/fixtures/input_error.hpp"
#include "tests/fixtures/video_files.hpp"

namespace gv2r::core {
namespace {
namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  return fixtures::fresh_output_dir("external_tracks", name);
}

// A frame-folder candidate `<dir>/<name>/` of `frames` gray frames of `size`.
void write_candidate(const fs::path& dir, const std::string& name, int frames, cv::Size size) {
  std::vector<cv::Mat> images;
  for (int t = 0; t < frames; ++t) images.emplace_back(size, CV_8UC3, cv::Scalar(t, t, t));
  fixtures::write_frame_folder(dir / name, images);
}

// tracks[t, k] = (10 t + 20 k, 5 t + 2 k) in video pixels.
NpyArray track_array(int64_t T, int64_t K, int64_t last = 2) {
  NpyArray a{{T, K, last}, {}};
  for (int64_t t = 0; t < T; ++t)
    for (int64_t k = 0; k < K; ++k)
      for (int64_t c = 0; c < last; ++c)
        a.values.push_back(c == 0 ? 10.0 * t + 20 * k : 5.0 * t + 2 * k);
  return a;
}

NpyArray visibility_array(int64_t T, int64_t K, double value = 1.0) {
  return NpyArray{{T, K}, std::vector<double>(static_cast<size_t>(T * K), value)};
}

const auto error_of = fixtures::input_error_of;

struct Fixture {
  fs::path dir;
  ExternalTrackFiles files;
};

Fixture setup(const std::string& test, cv::Size video_size = {64, 48}) {
  Fixture f;
  f.dir = fresh_dir(test);
  write_candidate(f.dir, "c0", 4, video_size);
  f.files = {f.dir / "c0.tracks.npy", f.dir / "c0.visibility.npy"};
  return f;
}

TEST(ExternalTracks, FindsTheFilesNextToTheCandidateOrInAGivenFolder) {
  const Fixture f = setup("paths");
  VideoSource video(f.dir / "c0", {64, 48}, FitMode::none);
  EXPECT_EQ(external_track_files(video).tracks, f.dir / "c0.tracks.npy");
  EXPECT_EQ(external_track_files(video).visibility, f.dir / "c0.visibility.npy");
  EXPECT_EQ(external_track_files(video, "/elsewhere").tracks, fs::path("/elsewhere/c0.tracks.npy"));
  VideoSource slash(f.dir / "c0" / "", {64, 48}, FitMode::none);
  EXPECT_EQ(external_track_files(slash).tracks, f.dir / "c0.tracks.npy");
}

TEST(ExternalTracks, ReadsFloatTracksWithBoolVisibilityAndStreamsTheVideo) {
  const Fixture f = setup("good");
  write_npy(f.files.tracks, track_array(4, 3), NpyDtype::float32);
  NpyArray visibility = visibility_array(4, 3);
  visibility.values[4] = 0;  // t = 1, k = 1 hidden
  write_npy(f.files.visibility, visibility, NpyDtype::bool8);
  VideoSource video(f.dir / "c0", {64, 48}, FitMode::none);
  int frames_seen = 0;
  const Tracks tracks = read_external_tracks(f.files, 3, video, [&](int t, const cv::Mat& frame) {
    EXPECT_EQ(t, frames_seen++);
    EXPECT_EQ(frame.at<cv::Vec3b>(0, 0)[0], t);
  });
  EXPECT_EQ(frames_seen, 4);
  ASSERT_EQ(tracks.frames, 4);
  ASSERT_EQ(tracks.anchors, 3);
  EXPECT_TRUE(tracks.at(2, 1).isApprox(Eigen::Vector2d(40, 12)));
  EXPECT_EQ(tracks.alpha(2, 1), 1.0);
  EXPECT_EQ(tracks.alpha(1, 1), 0.0);
  EXPECT_EQ(tracks.alpha(0, 0), 1.0);
  // (70, 19) lies outside the 64x48 camera image.
  EXPECT_EQ(tracks.alpha(3, 2), 0.0);
  EXPECT_EQ(tracks.alpha(3, 0), 1.0);  // (30, 15) inside
}

TEST(ExternalTracks, MapsVideoPixelsToCameraPixels) {
  const Fixture f = setup("mapped", {128, 96});  // twice the camera size
  write_npy(f.files.tracks, track_array(4, 2), NpyDtype::float64);
  NpyArray visibility = visibility_array(4, 2, 0.75);
  write_npy(f.files.visibility, visibility, NpyDtype::float64);
  VideoSource video(f.dir / "c0", {64, 48}, FitMode::none);
  const Tracks tracks = read_external_tracks(f.files, 2, video);
  // u_cam = (u_vid + 0.5) / 2 - 0.5: video (40, 12) -> camera (19.75, 5.75).
  EXPECT_TRUE(tracks.at(2, 1).isApprox(Eigen::Vector2d(19.75, 5.75)));
  EXPECT_DOUBLE_EQ(tracks.alpha(2, 1), 0.75);
}

TEST(ExternalTracks, AcceptsUint8Visibility) {
  const Fixture f = setup("uint8");
  write_npy(f.files.tracks, track_array(4, 2), NpyDtype::float32);
  NpyArray visibility = visibility_array(4, 2, 255);
  visibility.values[0] = 0;
  write_npy(f.files.visibility, visibility, NpyDtype::uint8);
  VideoSource video(f.dir / "c0", {64, 48}, FitMode::none);
  const Tracks tracks = read_external_tracks(f.files, 2, video);
  EXPECT_EQ(tracks.alpha(0, 0), 0.0);
  EXPECT_EQ(tracks.alpha(0, 1), 1.0);
}

// CoTracker's own output keeps its batch axis: tracks [1, T, K, 2], visibility [1, T, K].
TEST(ExternalTracks, AcceptsCoTrackersBatchOfOne) {
  const Fixture f = setup("batch");
  NpyArray tracks = track_array(4, 3);
  tracks.shape.insert(tracks.shape.begin(), 1);
  NpyArray visibility = visibility_array(4, 3, 0.9);
  visibility.values[4] = 0.0;  // t = 1, k = 1
  visibility.shape.insert(visibility.shape.begin(), 1);
  write_npy(f.files.tracks, tracks, NpyDtype::float32);
  write_npy(f.files.visibility, visibility, NpyDtype::float32);
  VideoSource video(f.dir / "c0", {64, 48}, FitMode::none);
  const Tracks read = read_external_tracks(f.files, 3, video);
  ASSERT_EQ(read.frames, 4);
  ASSERT_EQ(read.anchors, 3);
  EXPECT_TRUE(read.at(2, 1).isApprox(Eigen::Vector2d(40, 12)));
  EXPECT_FLOAT_EQ(static_cast<float>(read.alpha(2, 1)), 0.9f);
  EXPECT_EQ(read.alpha(1, 1), 0.0);

  // Either file may carry the batch axis; a batch of two is not one candidate's tracks.
  write_npy(f.files.visibility, visibility_array(4, 3), NpyDtype::bool8);
  VideoSource again(f.dir / "c0", {64, 48}, FitMode::none);
  EXPECT_EQ(read_external_tracks(f.files, 3, again).alpha(1, 1), 1.0);
  tracks.shape[0] = 2;
  tracks.values.insert(tracks.values.end(), tracks.values.begin(), tracks.values.end());
  write_npy(f.files.tracks, tracks, NpyDtype::float32);
  VideoSource batch(f.dir / "c0", {64, 48}, FitMode::none);
  const std::string message = error_of([&] { read_external_tracks(f.files, 3, batch); });
  EXPECT_NE(message.find("shape [2, 4, 3, 2], expected [T, 3, 2] or [1, T, 3, 2]"),
            std::string::npos)
      << message;
}

TEST(ExternalTracks, WrongShapesAreInputErrorsNamingTheFileAndBothShapes) {
  struct Case {
    const char* what;
    NpyArray tracks, visibility;
    const char* file;
    const char* expected;
    const char* actual;
  };
  const std::vector<Case> cases = {
      {"K differs from the anchor count", track_array(4, 2), visibility_array(4, 2),
       "c0.tracks.npy", "expected [T, 3, 2]", "[4, 2, 2]"},
      {"last dimension is not 2", track_array(4, 3, 3), visibility_array(4, 3), "c0.tracks.npy",
       "expected [T, 3, 2]", "[4, 3, 3]"},
      {"T differs from the frame count", track_array(5, 3), visibility_array(5, 3), "c0.tracks.npy",
       "expected [4, 3, 2]", "[5, 3, 2]"},
      {"visibility shape differs", track_array(4, 3), visibility_array(4, 2), "c0.visibility.npy",
       "expected [4, 3]", "[4, 2]"},
      {"visibility has three dimensions", track_array(4, 3),
       NpyArray{{4, 3, 1}, std::vector<double>(12, 1)}, "c0.visibility.npy", "expected [4, 3]",
       "[4, 3, 1]"},
  };
  for (const Case& c : cases) {
    const Fixture f = setup("shape");
    write_npy(f.files.tracks, c.tracks, NpyDtype::float32);
    write_npy(f.files.visibility, c.visibility, NpyDtype::float32);
    VideoSource video(f.dir / "c0", {64, 48}, FitMode::none);
    const std::string message = error_of([&] { read_external_tracks(f.files, 3, video); });
    EXPECT_NE(message.find(c.file), std::string::npos) << c.what << ": " << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.what << ": " << message;
    EXPECT_NE(message.find(c.actual), std::string::npos) << c.what << ": " << message;
  }
}

TEST(ExternalTracks, WrongDtypesOrValuesAreInputErrors) {
  const Fixture f = setup("dtype");
  VideoSource video(f.dir / "c0", {64, 48}, FitMode::none);
  // Tracks saved as bool.
  write_npy(f.files.tracks, track_array(4, 3), NpyDtype::bool8);
  write_npy(f.files.visibility, visibility_array(4, 3), NpyDtype::bool8);
  std::string message = error_of([&] { read_external_tracks(f.files, 3, video); });
  EXPECT_NE(message.find("c0.tracks.npy: dtype bool"), std::string::npos) << message;
  // Visibility saved as logits.
  write_npy(f.files.tracks, track_array(4, 3), NpyDtype::float32);
  write_npy(f.files.visibility, visibility_array(4, 3, 3.5), NpyDtype::float32);
  message = error_of([&] { read_external_tracks(f.files, 3, video); });
  EXPECT_NE(message.find("c0.visibility.npy"), std::string::npos) << message;
  EXPECT_NE(message.find("outside [0, 1]"), std::string::npos) << message;
  // Visibility of another integer dtype (int64) is refused by the npy reader.
  {
    std::string header = "{'descr': '<i8', 'fortran_order': False, 'shape': (4, 3), }";
    header.append((64 - (10 + header.size() + 1) % 64) % 64, ' ');
    header += '\n';
    std::ofstream out(f.files.visibility, std::ios::binary);
    out.write("\x93NUMPY\x01\x00", 8);
    const char len[2] = {static_cast<char>(header.size()), 0};
    out.write(len, 2);
    out << header << std::string(96, '\0');
  }
  message = error_of([&] { read_external_tracks(f.files, 3, video); });
  EXPECT_NE(message.find("c0.visibility.npy: dtype '<i8'"), std::string::npos) << message;
  // A missing file.
  fs::remove(f.files.visibility);
  message = error_of([&] { read_external_tracks(f.files, 3, video); });
  EXPECT_NE(message.find("c0.visibility.npy: missing"), std::string::npos) << message;
}

TEST(ExternalTracks, NonFinitePositionsAreInvisible) {
  const Fixture f = setup("nan");
  NpyArray tracks = track_array(4, 1);
  tracks.values[2] = std::nan("");
  write_npy(f.files.tracks, tracks, NpyDtype::float32);
  write_npy(f.files.visibility, visibility_array(4, 1), NpyDtype::float32);
  VideoSource video(f.dir / "c0", {64, 48}, FitMode::none);
  const Tracks result = read_external_tracks(f.files, 1, video);
  EXPECT_EQ(result.alpha(1, 0), 0.0);
  EXPECT_EQ(result.alpha(0, 0), 1.0);
}

}  // namespace
}  // namespace gv2r::core
