#include <gtest/gtest.h>

#include <algorithm>

#include "bodynav/hal/board.h"
#include "sim/sim_board.h"

using bodynav::hal::Registry;

namespace {
const char* kNullBoard = R"(
name: bench
cameras:
  backend: null
  devices:
    - {name: a, width: 320, height: 240}
    - {name: b, width: 160, height: 120}
belt: {backend: null, azimuths_deg: [0, 90, 180, 270]}
buttons: {backend: null, names: [record, mark]}
audio: {backend: null}
)";
}

TEST(Registry, ListsCompiledBackends) {
  const auto cams = Registry::instance().cameraBackends();
  for (const char* b : {"null", "replay", "sim"})
    EXPECT_NE(std::find(cams.begin(), cams.end(), b), cams.end()) << b;
}

TEST(Registry, BuildsNullBoardWithMixedFrameSizes) {
  auto b = Registry::instance().loadBoardFromString(kNullBoard, "null.yaml");
  ASSERT_TRUE(b.ok()) << b.message();
  ASSERT_TRUE(b->openAll().ok());
  EXPECT_EQ(b->cameras->cameraCount(), 2u);
  bodynav::hal::FrameSet fs;
  ASSERT_TRUE(b->cameras->capture(fs).ok());
  ASSERT_EQ(fs.frames.size(), 2u);
  EXPECT_EQ(fs.frames[0].width, 320);
  EXPECT_EQ(fs.frames[1].height, 120);
  const uint8_t* first = fs.frames[0].data;
  ASSERT_TRUE(b->cameras->capture(fs).ok());
  EXPECT_EQ(fs.frames[0].data, first) << "buffers are allocated once at open";
  EXPECT_EQ(b->belt->motorCount(), 4u);
  EXPECT_DOUBLE_EQ(b->belt->motorAzimuthDeg(3), -90.0);
  EXPECT_FALSE(b->belt->set(4, {}).ok());
}

TEST(Registry, UnknownBackendIsNamed) {
  auto b = Registry::instance().loadBoardFromString(
      "name: x\ncameras:\n  backend: usb3000\n  devices: []\n", "x.yaml");
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.message(), "x.yaml:3: cameras.backend: 'usb3000' is not one of: null, replay, sim");
}

TEST(Registry, UnknownKeyInBackendSection) {
  auto b = Registry::instance().loadBoardFromString(
      "name: x\ncameras:\n  backend: null\n  devices:\n    - {width: 64, height: 48, fov: 3}\n",
      "x.yaml");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.message().find("x.yaml:5: cameras.devices[0].fov: unknown key"), std::string::npos)
      << b.message();
}

TEST(Registry, MissingCamerasSection) {
  auto b = Registry::instance().loadBoardFromString("name: x\n", "x.yaml");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.message().find("needs a cameras section"), std::string::npos);
}

TEST(Registry, SimNeedsSimClock) {
  auto b = Registry::instance().loadBoardFromString(
      "name: x\ncameras:\n  backend: sim\n  devices:\n    - {width: 64, height: 48}\n", "x.yaml");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.message().find("clock: sim"), std::string::npos) << b.message();
}

TEST(Registry, ShippedSimBoardBuildsAndRecordsCommands) {
  auto b = Registry::instance().loadBoard(std::string(BODYNAV_SOURCE_DIR) + "/board/sim.yaml");
  ASSERT_TRUE(b.ok()) << b.message();
  EXPECT_EQ(b->cameras->cameraCount(), 4u);
  EXPECT_EQ(b->belt->motorCount(), 8u);
  EXPECT_EQ(b->buttons->buttonCount(), 3u);
  auto* st = bodynav::hal::sim::simState(*b);
  ASSERT_NE(st, nullptr);
  EXPECT_EQ(st->settings.world, "office-loop");
  // The recorders keep every command with the clock's time.
  auto* clock = dynamic_cast<bodynav::hal::SimClock*>(b->clock.get());
  ASSERT_NE(clock, nullptr);
  clock->advanceNs(1'500'000'000);
  bodynav::hal::MotorPattern p{0.6f, 2, 80, 60, 1000};
  ASSERT_TRUE(b->belt->set(2, p).ok());
  ASSERT_TRUE(b->belt->allOff().ok());
  ASSERT_EQ(st->belt_log.size(), 2u);
  EXPECT_EQ(st->belt_log[0].t_ns, 1'500'000'000);
  EXPECT_EQ(st->belt_log[0].motor, 2);
  EXPECT_EQ(st->belt_log[0].pattern, p);
  EXPECT_EQ(st->belt_log[1].motor, -1);
  EXPECT_FALSE(b->belt->set(1, {1.5f}).ok());
  bodynav::hal::AudioCue cue;
  cue.pan = -0.5f;
  ASSERT_TRUE(b->audio->play(cue).ok());
  ASSERT_EQ(st->audio_log.size(), 1u);
  EXPECT_FLOAT_EQ(st->audio_log[0].cue.pan, -0.5f);
}

TEST(Registry, SimButtonScriptFiresOnTime) {
  auto b = Registry::instance().loadBoardFromString(R"(
name: s
clock: sim
cameras:
  backend: sim
  devices: [{width: 32, height: 24}]
buttons: {backend: sim, names: [record, mark]}
sim:
  world: home
  script: [{t_s: 2.0, button: mark}, {t_s: 3.0, button: record, kind: long}]
)",
                                                    "s.yaml");
  ASSERT_TRUE(b.ok()) << b.message();
  ASSERT_TRUE(b->buttons->open().ok());
  auto* clock = dynamic_cast<bodynav::hal::SimClock*>(b->clock.get());
  bodynav::hal::ButtonEvent e;
  clock->advanceNs(1'900'000'000);
  EXPECT_FALSE(b->buttons->poll(e));
  clock->advanceNs(200'000'000);
  ASSERT_TRUE(b->buttons->poll(e));
  EXPECT_EQ(e.button, 1u);
  EXPECT_EQ(e.kind, bodynav::hal::ButtonEvent::Kind::Press);
  EXPECT_FALSE(b->buttons->poll(e));
  clock->advanceNs(1'000'000'000);
  ASSERT_TRUE(b->buttons->poll(e));
  EXPECT_EQ(e.button, 0u);
  EXPECT_EQ(e.kind, bodynav::hal::ButtonEvent::Kind::LongPress);
}

TEST(Registry, SimScriptWithUnknownButtonFailsAtOpen) {
  auto b = Registry::instance().loadBoardFromString(R"(
name: s
clock: sim
cameras: {backend: sim, devices: [{width: 32, height: 24}]}
buttons: {backend: sim, names: [record]}
sim: {world: home, script: [{t_s: 1, button: mrak}]}
)",
                                                    "s.yaml");
  ASSERT_TRUE(b.ok()) << b.message();
  auto s = b->buttons->open();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("unknown button 'mrak'"), std::string::npos);
}
