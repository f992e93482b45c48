// FrameCodec and compressed StereoFrame samples: round trips, and corrupt payloads as errors.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <vector>

#include "services/stereo_depth/frame_codec.h"
#include "services/stereo_depth/stereo_depth_service.h"
#include "services/stereo_depth/synthetic_scene.h"

namespace pmesh::stereo {
namespace {

std::string decode_error(const std::vector<uint8_t>& bytes, int w, int h) {
  try {
    FrameCodec::decode(bytes.data(), bytes.size(), w, h, "left");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(FrameCodec, RoundTrips) {
  const cv::Mat image = random_texture({160, 120}, 4);
  std::vector<uint8_t> bytes;
  FrameCodec(FrameEncoding::kPng).encode(image, bytes);
  const cv::Mat png = FrameCodec::decode(bytes.data(), bytes.size(), 160, 120, "left");
  EXPECT_EQ(cv::norm(png, image, cv::NORM_INF), 0);  // lossless
  FrameCodec(FrameEncoding::kJpeg, 95).encode(image, bytes);
  const cv::Mat jpeg = FrameCodec::decode(bytes.data(), bytes.size(), 160, 120, "left");
  EXPECT_EQ(jpeg.type(), CV_8UC1);
  EXPECT_LT(cv::norm(jpeg, image, cv::NORM_L1) / image.total(), 3.0);
  FrameCodec(FrameEncoding::kRaw).encode(image.colRange(10, 60), bytes);
  EXPECT_EQ(bytes.size(), 50u * 120u);
  cv::Mat bgr;
  cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  FrameCodec(FrameEncoding::kJpeg, 70).encode(bgr, bytes);
  EXPECT_EQ(FrameCodec::decode(bytes.data(), bytes.size(), 160, 120, "left").type(), CV_8UC3);
}

TEST(FrameCodec, CorruptOrWrongPayloadsAreClearErrors) {
  const cv::Mat image = random_texture({160, 120}, 4);
  std::vector<uint8_t> bytes;
  FrameCodec(FrameEncoding::kJpeg, 85).encode(image, bytes);
  EXPECT_NE(decode_error(bytes, 320, 120).find("decodes to 160x120"), std::string::npos);
  std::vector<uint8_t> garbage(500);
  for (std::size_t i = 0; i < garbage.size(); ++i)
    garbage[i] = static_cast<uint8_t>(i * 37 + 11);
  EXPECT_NE(decode_error(garbage, 160, 120).find("corrupt"), std::string::npos);
  std::vector<uint8_t> truncated(bytes.begin(), bytes.begin() + 20);
  EXPECT_NE(decode_error(truncated, 160, 120).find("left"), std::string::npos);
  EXPECT_NE(decode_error({}, 160, 120).find("no compressed data"), std::string::npos);
  // Flipped bytes inside the entropy-coded data: either an error or some image, never a crash.
  for (int k = 0; k < 50; ++k) {
    std::vector<uint8_t> flipped = bytes;
    flipped[200 + static_cast<std::size_t>(k) * 7 % (bytes.size() - 200)] ^= 0x5a;
    decode_error(flipped, 160, 120);
  }
  EXPECT_THROW(FrameCodec(FrameEncoding::kJpeg, 0), std::invalid_argument);
  EXPECT_THROW(parse_frame_encoding("webp"), std::invalid_argument);
  EXPECT_EQ(parse_frame_encoding("png"), FrameEncoding::kPng);
}

TEST(FrameCodec, CompressedStereoFramesDecode) {
  const cv::Mat l = random_texture({160, 120}, 4), r = shifted(l, 5);
  std::vector<uint8_t> lb, rb;
  const FrameCodec codec(FrameEncoding::kPng);
  codec.encode(l, lb);
  codec.encode(r, rb);
  pmesh_StereoFrame f{};
  f.width = 160;
  f.height = 120;
  f.encoding = pmesh_PNG;
  borrow_into(f.left, std::span(lb));
  borrow_into(f.right, std::span(rb));
  cv::Mat left, right;
  decode_stereo_frame(f, left, right);
  EXPECT_EQ(cv::norm(right, r, cv::NORM_INF), 0);
  lb.resize(lb.size() / 2);
  borrow_into(f.left, std::span(lb));
  try {
    decode_stereo_frame(f, left, right);
    ADD_FAILURE() << "a truncated PNG decoded";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("left"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pmesh::stereo
