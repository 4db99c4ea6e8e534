// The v4l2 backend's conversion of a captured frame to grey. vivid, the camera of the emulated-
// hardware suite, offers no MJPEG, so MJPEG decoding is checked here on frames OpenCV encodes:
// the size, the pixels, a colour frame, a frame without Huffman tables (as many UVC cameras send
// them), and the errors.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "v4l2/v4l2_backends.h"

namespace bodynav::hal::v4l2 {
namespace {

constexpr int kW = 640, kH = 480;

// A smooth picture with edges: gradients and a few filled shapes (JPEG keeps it close).
cv::Mat scene() {
  cv::Mat bgr(kH, kW, CV_8UC3);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      bgr.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<uint8_t>(x * 255 / kW), static_cast<uint8_t>(y * 255 / kH),
                    static_cast<uint8_t>(128 + (x - y) / 8));
  cv::rectangle(bgr, {100, 80, 160, 120}, {255, 255, 255}, cv::FILLED);
  cv::circle(bgr, {450, 300}, 70, {20, 40, 200}, cv::FILLED);
  cv::rectangle(bgr, {300, 60, 40, 300}, {0, 0, 0}, cv::FILLED);
  return bgr;
}

std::vector<uint8_t> jpeg(const cv::Mat& img, int quality = 95) {
  std::vector<uint8_t> out;
  EXPECT_TRUE(cv::imencode(".jpg", img, out, {cv::IMWRITE_JPEG_QUALITY, quality}));
  return out;
}

struct Diff {
  double mean = 0;
  int max = 0;
};
Diff diff(const std::vector<uint8_t>& grey, const cv::Mat& want) {
  Diff d;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const int e = std::abs(grey[static_cast<size_t>(y) * kW + x] - want.at<uint8_t>(y, x));
      d.mean += e;
      d.max = std::max(d.max, e);
    }
  d.mean /= kW * kH;
  return d;
}

Status decode(const std::vector<uint8_t>& bytes, std::vector<uint8_t>& grey) {
  grey.assign(static_cast<size_t>(kW) * kH, 7);
  return frameToGrey(PixelFormat::Mjpeg, bytes.data(), bytes.size(), kW, kH, 0, grey.data());
}

TEST(V4l2Convert, MjpegGreyFrameDecodesToItsPixels) {
  cv::Mat want;
  cv::cvtColor(scene(), want, cv::COLOR_BGR2GRAY);
  std::vector<uint8_t> grey;
  const Status st = decode(jpeg(want), grey);
  ASSERT_TRUE(st) << st.message();
  const Diff d = diff(grey, want);
  EXPECT_LT(d.mean, 1.5);
  EXPECT_LT(d.max, 40);  // at the sharp edges only
  // The shapes are where they were drawn (not shifted, flipped or scaled).
  EXPECT_GT(grey[static_cast<size_t>(140) * kW + 180], 240);  // white rectangle
  EXPECT_LT(grey[static_cast<size_t>(200) * kW + 320], 15);   // black bar
}

TEST(V4l2Convert, MjpegColourFrameDecodesToItsLuma) {
  const cv::Mat bgr = scene();
  cv::Mat want;
  cv::cvtColor(bgr, want, cv::COLOR_BGR2GRAY);
  std::vector<uint8_t> grey;
  const Status st = decode(jpeg(bgr), grey);
  ASSERT_TRUE(st) << st.message();
  const Diff d = diff(grey, want);
  EXPECT_LT(d.mean, 2.0);
  EXPECT_LT(d.max, 60);
}

// Many UVC cameras leave the Huffman tables (DHT segments) out of their MJPEG frames and rely on
// the standard ones (as AVI's MJPEG does); the decoder must supply them.
TEST(V4l2Convert, MjpegWithoutHuffmanTablesDecodes) {
  cv::Mat want;
  cv::cvtColor(scene(), want, cv::COLOR_BGR2GRAY);
  const std::vector<uint8_t> full = jpeg(want);
  std::vector<uint8_t> stripped;
  size_t i = 0, removed = 0;
  // Copy segment by segment up to the start of scan, leaving out each DHT (FF C4).
  while (i + 4 <= full.size() && full[i] == 0xFF) {
    const uint8_t marker = full[i + 1];
    if (marker == 0xD8) {  // SOI: no length
      stripped.insert(stripped.end(), full.begin() + static_cast<long>(i),
                      full.begin() + static_cast<long>(i) + 2);
      i += 2;
      continue;
    }
    const size_t len = (static_cast<size_t>(full[i + 2]) << 8) | full[i + 3];
    if (marker == 0xDA) break;  // SOS: the rest is the scan
    if (marker == 0xC4)
      ++removed;
    else
      stripped.insert(stripped.end(), full.begin() + static_cast<long>(i),
                      full.begin() + static_cast<long>(i + 2 + len));
    i += 2 + len;
  }
  ASSERT_GT(removed, 0u) << "the encoder wrote no Huffman tables to take out";
  stripped.insert(stripped.end(), full.begin() + static_cast<long>(i), full.end());
  std::vector<uint8_t> grey;
  const Status st = decode(stripped, grey);
  ASSERT_TRUE(st) << st.message();
  // OpenCV's encoder writes the standard tables, so the pixels are the same.
  std::vector<uint8_t> ref;
  ASSERT_TRUE(decode(full, ref));
  EXPECT_EQ(grey, ref);
}

TEST(V4l2Convert, MjpegOfAnotherSizeIsAnError) {
  cv::Mat small;
  cv::cvtColor(scene(), small, cv::COLOR_BGR2GRAY);
  cv::resize(small, small, {320, 240});
  std::vector<uint8_t> grey;
  const Status st = decode(jpeg(small), grey);
  ASSERT_FALSE(st);
  EXPECT_NE(st.message().find("320x240"), std::string::npos) << st.message();
}

// Not a stale frame: the buffer still holds the last frame's pixels, which must not be passed on
// as a new one.
TEST(V4l2Convert, UndecodableMjpegIsAnError) {
  std::vector<uint8_t> junk(5000);
  for (size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<uint8_t>(i * 37 + 11);
  std::vector<uint8_t> grey;
  Status st = decode(junk, grey);
  ASSERT_FALSE(st);
  EXPECT_NE(st.message().find("undecodable"), std::string::npos) << st.message();
  // A JPEG start of image followed by garbage: the JPEG decoder is picked and its header fails.
  junk[0] = 0xFF, junk[1] = 0xD8, junk[2] = 0xFF, junk[3] = 0xE0;
  st = decode(junk, grey);
  EXPECT_FALSE(st) << "a frame with a broken header was taken";
  // A frame cut short (a USB transfer lost) must not read past its bytes. It may decode in part
  // (libjpeg pads a truncated scan) or fail, but not crash.
  std::vector<uint8_t> cut = jpeg(cv::Mat(kH, kW, CV_8UC1, cv::Scalar(90)));
  cut.resize(cut.size() / 3);
  (void)decode(cut, grey);
}

TEST(V4l2Convert, YuyvTakesTheLumaOfPaddedRows) {
  const int w = 6, h = 3, stride = 2 * w + 4;  // 4 bytes of padding per row
  std::vector<uint8_t> src(static_cast<size_t>(stride) * h, 0xEE);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      src[static_cast<size_t>(y) * stride + 2 * x] = static_cast<uint8_t>(10 * y + x);  // Y
      src[static_cast<size_t>(y) * stride + 2 * x + 1] = 128;                           // U/V
    }
  std::vector<uint8_t> grey(static_cast<size_t>(w) * h);
  ASSERT_TRUE(frameToGrey(PixelFormat::Yuyv, src.data(), src.size(), w, h, stride, grey.data()));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) EXPECT_EQ(grey[static_cast<size_t>(y) * w + x], 10 * y + x);
}

TEST(V4l2Convert, GreyCopiesPaddedRows) {
  const int w = 5, h = 4, stride = 8;
  std::vector<uint8_t> src(static_cast<size_t>(stride) * h, 0xEE);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      src[static_cast<size_t>(y) * stride + x] = static_cast<uint8_t>(y * w + x);
  std::vector<uint8_t> grey(static_cast<size_t>(w) * h);
  ASSERT_TRUE(frameToGrey(PixelFormat::Grey, src.data(), src.size(), w, h, stride, grey.data()));
  for (size_t i = 0; i < grey.size(); ++i) EXPECT_EQ(grey[i], i);
}

TEST(V4l2Convert, NoFormatIsAnError) {
  uint8_t px = 0;
  EXPECT_FALSE(frameToGrey(PixelFormat::Auto, &px, 1, 1, 1, 1, &px));
}

}  // namespace
}  // namespace bodynav::hal::v4l2
