#include "replay/replay.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "bodynav/hal/board.h"

namespace fs = std::filesystem;
using namespace bodynav::hal;

namespace {

fs::path freshDir(const std::string& name) {
  fs::path d =
      fs::temp_directory_path() / ("bodynav-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

struct Synthetic {
  std::vector<std::vector<uint8_t>> pixels;
  FrameSet set;
};

// Two cameras of different sizes with random content.
Synthetic makeFrames(uint64_t seed, int64_t t_ns) {
  Synthetic s;
  std::mt19937 rng(static_cast<uint32_t>(seed));
  const int sizes[2][2] = {{64, 48}, {40, 30}};
  for (auto& sz : sizes) {
    std::vector<uint8_t> px(static_cast<size_t>(sz[0] * sz[1]));
    for (auto& p : px) p = static_cast<uint8_t>(rng());
    s.pixels.push_back(std::move(px));
  }
  for (size_t c = 0; c < 2; ++c)
    s.set.frames.push_back({s.pixels[c].data(), sizes[c][0], sizes[c][1], sizes[c][0], t_ns, 0});
  s.set.t_ns = t_ns;
  return s;
}

std::vector<CameraInfo> cams() {
  CameraInfo a, b;
  a.name = "a", a.width = 64, a.height = 48;
  b.name = "b", b.width = 40, b.height = 30;
  return {a, b};
}

}  // namespace

TEST(Replay, RoundTripIsBitExact) {
  const auto dir = freshDir("rt");
  std::vector<Synthetic> written;
  {
    auto w = replay::DatasetWriter::create(dir.string(), cams(), 10, "test", true);
    ASSERT_TRUE(w.ok()) << w.message();
    for (int i = 0; i < 5; ++i) {
      written.push_back(makeFrames(static_cast<uint64_t>(i), 100'000'000LL * i));
      replay::PoseRecord p;
      p.x_m = i, p.y_m = -i, p.yaw_deg = 10.0 * i;
      ASSERT_TRUE(w->write(written.back().set, p).ok());
    }
    ASSERT_TRUE(w->finish().ok());
  }
  replay::ReplayCameraRig rig(dir.string());
  ASSERT_TRUE(rig.open().ok());
  ASSERT_EQ(rig.cameraCount(), 2u);
  FrameSet fs;
  for (int i = 0; i < 5; ++i) {
    ASSERT_FALSE(rig.endOfStream());
    ASSERT_TRUE(rig.capture(fs).ok());
    EXPECT_EQ(fs.t_ns, 100'000'000LL * i);
    for (size_t c = 0; c < 2; ++c) {
      ASSERT_EQ(fs.frames[c].width, written[static_cast<size_t>(i)].set.frames[c].width);
      EXPECT_EQ(0, std::memcmp(fs.frames[c].data, written[static_cast<size_t>(i)].pixels[c].data(),
                               written[static_cast<size_t>(i)].pixels[c].size()));
    }
    ASSERT_NE(rig.lastRecord(), nullptr);
    EXPECT_TRUE(rig.lastRecord()->has_pose);
    EXPECT_DOUBLE_EQ(rig.lastRecord()->yaw_deg, 10.0 * i);
  }
  EXPECT_TRUE(rig.endOfStream());
  EXPECT_FALSE(rig.capture(fs).ok());
  fs::remove_all(dir);
}

TEST(Replay, BoardFileSelectsReplay) {
  const auto dir = freshDir("board");
  {
    auto w = replay::DatasetWriter::create(dir.string(), cams(), 10, "test", false);
    ASSERT_TRUE(w.ok());
    auto f = makeFrames(1, 0);
    ASSERT_TRUE(w->write(f.set, std::nullopt).ok());
    ASSERT_TRUE(w->finish().ok());
  }
  auto b = Registry::instance().loadBoardFromString(
      "name: r\ncameras: {backend: replay, path: " + dir.string() + ", loop: true}\n", "r.yaml");
  ASSERT_TRUE(b.ok()) << b.message();
  ASSERT_TRUE(b->openAll().ok());
  FrameSet fs;
  ASSERT_TRUE(b->cameras->capture(fs).ok());
  ASSERT_TRUE(b->cameras->capture(fs).ok()) << "loop: true replays from the start";
  fs::remove_all(dir);
}

TEST(Replay, CorruptInputsAreNamed) {
  const auto dir = freshDir("bad");
  {
    auto w = replay::DatasetWriter::create(dir.string(), cams(), 10, "test", true);
    ASSERT_TRUE(w.ok());
    for (int i = 0; i < 2; ++i) {
      auto f = makeFrames(static_cast<uint64_t>(i), i);
      ASSERT_TRUE(w->write(f.set, replay::PoseRecord{}).ok());
    }
    ASSERT_TRUE(w->finish().ok());
  }
  // A frame of the wrong size.
  cv::imwrite((dir / "b" / "000001.png").string(), cv::Mat(10, 10, CV_8UC1, cv::Scalar(3)));
  replay::ReplayCameraRig rig(dir.string());
  ASSERT_TRUE(rig.open().ok());
  FrameSet fs;
  ASSERT_TRUE(rig.capture(fs).ok());
  auto s = rig.capture(fs);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("000001.png: is 10x10, dataset.yaml says 40x30"), std::string::npos)
      << s.message();
  // A malformed CSV row.
  {
    std::ofstream f(dir / "poses.csv", std::ios::app);
    f << "2,3,oops\n";
  }
  auto info = replay::readDataset(dir.string());
  ASSERT_FALSE(info.ok());
  EXPECT_NE(info.message().find("poses.csv:4: malformed row '2,3,oops'"), std::string::npos)
      << info.message();
  // Not a dataset at all.
  auto none = replay::readDataset((dir / "a").string());
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.message().find("not a bodynav dataset folder"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Replay, UnwritableFolderIsAnError) {
  auto w = replay::DatasetWriter::create("/proc/bodynav-nope/x", cams(), 10, "t", false);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.message().find("cannot create folder"), std::string::npos) << w.message();
}
