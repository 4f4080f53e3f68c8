// The stand-in's contact sheet shows the frames it names and marks each artifact's frames on
// the timeline, and nothing else.

#include "sim/videogen/contact_sheet.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/common/error.hpp"

namespace gv2r::sim {
namespace {

// Frame t is a flat grey of level 4 * t, so a thumbnail tells which frame it shows.
std::vector<cv::Mat> grey_frames(int count) {
  std::vector<cv::Mat> frames;
  for (int t = 0; t < count; ++t) frames.emplace_back(120, 160, CV_8UC3, cv::Scalar::all(4 * t));
  return frames;
}

nlohmann::json truth(const nlohmann::json& artifacts) {
  return {{"name", "c3"}, {"artifacts", artifacts}};
}

TEST(ContactSheet, SamplesEvenlySpacedFramesWithTheFirstAndTheLast) {
  EXPECT_EQ(contact_sheet_frames(60), (std::vector<int>{0, 8, 17, 25, 34, 42, 51, 59}));
  EXPECT_EQ(contact_sheet_frames(3), (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(contact_sheet_frames(0).empty());
}

TEST(ContactSheet, ShowsTheSampledFramesAndMarksAnArtifactsFramesOnTheTimeline) {
  const int frames = 40;
  const nlohmann::json drift = {{"kind", "drift"},  {"severity", 0.6}, {"first_frame", 10},
                                {"last_frame", 29}, {"seed", 1},       {"variant", ""}};
  const cv::Mat sheet =
      candidate_contact_sheet(grey_frames(frames), truth(nlohmann::json::array({drift})));
  const int width = kContactSheetFrames * kContactSheetThumbWidth;
  const int header = 24, thumb_height = 120;
  ASSERT_EQ(sheet.cols, width);
  ASSERT_GT(sheet.rows, header + thumb_height);
  // Each thumbnail, below its index strip, is the grey of the frame it names.
  const std::vector<int> shown = contact_sheet_frames(frames);
  for (size_t i = 0; i < shown.size(); ++i) {
    const cv::Vec3b pixel = sheet.at<cv::Vec3b>(header + thumb_height - 10,
                                                static_cast<int>(i) * kContactSheetThumbWidth + 80);
    EXPECT_EQ(pixel[0], 4 * shown[i]) << "thumbnail " << i;
  }
  // The timeline bar is in the drift colour exactly over frames 10-29.
  const int bar_y = header + thumb_height + 5;
  const auto [x0, x1] = contact_sheet_span(10, 29, frames, width);
  EXPECT_EQ(x0, 320);
  EXPECT_EQ(x1, 960);
  const cv::Vec3b inside = sheet.at<cv::Vec3b>(bar_y, (x0 + x1) / 2 + 3);
  const cv::Vec3b before = sheet.at<cv::Vec3b>(bar_y, x0 - 5);
  const cv::Vec3b after = sheet.at<cv::Vec3b>(bar_y, x1 + 5);
  EXPECT_EQ(inside, cv::Vec3b(60, 160, 255));
  EXPECT_EQ(before, cv::Vec3b(225, 225, 225));
  EXPECT_EQ(after, cv::Vec3b(225, 225, 225));
}

TEST(ContactSheet, ACleanCandidateHasNoTimelineRows) {
  const cv::Mat clean = candidate_contact_sheet(grey_frames(20), truth(nlohmann::json::array()));
  EXPECT_EQ(clean.rows, 24 + 120);
}

TEST(ContactSheet, RefusesAnArtifactOutsideTheVideoAndAnEmptyVideo) {
  const nlohmann::json late = {{"kind", "shake"},  {"severity", 0.2}, {"first_frame", 5},
                               {"last_frame", 25}, {"seed", 1},       {"variant", ""}};
  EXPECT_THROW(candidate_contact_sheet(grey_frames(20), truth(nlohmann::json::array({late}))),
               core::InputError);
  EXPECT_THROW(candidate_contact_sheet({}, truth(nlohmann::json::array())), core::InputError);
}

}  // namespace
}  // namespace gv2r::sim
