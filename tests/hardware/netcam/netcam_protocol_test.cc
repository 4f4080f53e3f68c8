#include "hardware/netcam/netcam_protocol.hpp"

#include <gtest/gtest.h>

namespace gv2r::hw::netcam {
namespace {

RgbdFrame test_frame(int width, int height) {
  RgbdFrame frame;
  frame.stamp_s = 1.25;
  frame.rgb.create(height, width, CV_8UC3);
  frame.depth_m.create(height, width, CV_32F);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      frame.rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(u % 256, v % 256, (u + 2 * v) % 256);
      frame.depth_m.at<float>(v, u) = (u == 0 && v == 0) ? 0.0f : 0.5f + 0.001f * (u + v * width);
    }
  return frame;
}

TEST(NetcamProtocol, FrameRoundTripsBitExactWithTheDocumentedHeader) {
  const RgbdFrame frame = test_frame(7, 5);
  const EncodedFrame encoded = encode_frame(frame);
  EXPECT_EQ(encoded.header.dump(),
            "{\"command\":\"capture_frame\",\"stamp_s\":1.25,\"width\":7,\"height\":5,"
            "\"rgb_format\":\"bgr8\",\"depth_format\":\"float32_le_m\",\"rgb_bytes\":105,"
            "\"depth_bytes\":140}");
  ASSERT_EQ(encoded.payload.size(), 105u + 140u);
  // First pixel: B, G, R bytes; first depth: 0.0f little-endian.
  EXPECT_EQ(static_cast<unsigned char>(encoded.payload[0]), 0);
  // Pixel (u=0, v=1) is (B, G, R) = (0, 1, 2): bytes 21..23 (row 1 starts at 7 * 3).
  EXPECT_EQ(static_cast<unsigned char>(encoded.payload[21]), 0);
  EXPECT_EQ(static_cast<unsigned char>(encoded.payload[22]), 1);
  EXPECT_EQ(static_cast<unsigned char>(encoded.payload[23]), 2);
  const FrameHeader header = decode_frame_header(Json::parse(encoded.header.dump()));
  const RgbdFrame decoded = decode_frame(header, encoded.payload);
  EXPECT_DOUBLE_EQ(decoded.stamp_s, 1.25);
  EXPECT_EQ(cv::norm(decoded.rgb, frame.rgb, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(decoded.depth_m, frame.depth_m, cv::NORM_INF), 0.0);
}

TEST(NetcamProtocol, FrameLineEndsWithCrLfAndHasNoOtherNewline) {
  const std::string line = frame_line(error_reply("capture_frame", "two\nlines"));
  ASSERT_GE(line.size(), 2u);
  EXPECT_EQ(line.substr(line.size() - 2), "\r\n");
  EXPECT_EQ(line.find('\n'), line.size() - 1);
}

TEST(NetcamProtocol, HeaderInconsistentWithItsSizeIsRefused) {
  Json header = Json::parse(encode_frame(test_frame(4, 3)).header.dump());
  header["depth_bytes"] = 47;
  EXPECT_THROW(decode_frame_header(header), NetcamProtocolError);
  header = Json::parse(encode_frame(test_frame(4, 3)).header.dump());
  header["rgb_format"] = "rgb8";
  EXPECT_THROW(decode_frame_header(header), NetcamProtocolError);
  header.erase("rgb_format");
  EXPECT_THROW(decode_frame_header(header), NetcamProtocolError);
  const FrameHeader good =
      decode_frame_header(Json::parse(encode_frame(test_frame(4, 3)).header.dump()));
  EXPECT_THROW(decode_frame(good, std::string(10, '\0')), NetcamProtocolError);
}

TEST(NetcamProtocol, EncodeRefusesFramesOfTheWrongType) {
  RgbdFrame frame = test_frame(4, 3);
  frame.depth_m.convertTo(frame.depth_m, CV_16U);
  EXPECT_THROW(encode_frame(frame), NetcamProtocolError);
}

TEST(NetcamProtocol, CameraInfoRoundTripsAndRejectsANonRigidPose) {
  core::Intrinsics K;
  K.width = 640;
  K.height = 480;
  K.fx = 610.5;
  K.fy = 611.0;
  K.cx = 319.5;
  K.cy = 239.25;
  const core::Pose T = core::make_pose({0.78, -0.34, 0.48}, Eigen::Vector3d(0, 0, 1), 0.3);
  const Json reply = Json::parse(camera_info_reply(K, T).dump());
  const CameraInfo info = decode_camera_info(reply);
  EXPECT_EQ(info.intrinsics.width, 640);
  EXPECT_DOUBLE_EQ(info.intrinsics.cy, 239.25);
  EXPECT_TRUE(info.T_base_camera.isApprox(T, 1e-12));
  Json bad = reply;
  bad["T_base_camera"][0] = 2.0;
  EXPECT_THROW(decode_camera_info(bad), NetcamProtocolError);
  bad = reply;
  bad["fx"] = "610";
  EXPECT_THROW(decode_camera_info(bad), NetcamProtocolError);
}

TEST(NetcamProtocol, ReplyErrorChecksTheCommandAndReportsTheError) {
  EXPECT_EQ(reply_error(Json::parse(R"({"command":"capture_frame"})"), "capture_frame"), "");
  EXPECT_EQ(reply_error(Json::parse(R"({"command":"x","error":"boom"})"), "x"), "boom");
  EXPECT_THROW(reply_error(Json::parse(R"({"command":"y"})"), "x"), NetcamProtocolError);
}

}  // namespace
}  // namespace gv2r::hw::netcam
