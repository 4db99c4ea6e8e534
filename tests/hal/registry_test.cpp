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
  // The list holds every compiled backend (the hardware ones depend on the build's options).
  EXPECT_EQ(b.message().rfind("x.yaml:3: cameras.backend: 'usb3000' is not one of: ", 0), 0u)
      << b.message();
  for (const char* name : {"null", "replay", "sim"})
    EXPECT_NE(b.message().find(name), std::string::npos) << b.message();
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

// Board files for real units: they build (devices are not opened: the hardware is not here).
TEST(Registry, ShippedRpi4BoardValidates) {
  auto b =
      Registry::instance().loadBoard(std::string(BODYNAV_SOURCE_DIR) + "/board/rpi4-usb4.yaml");
  ASSERT_TRUE(b.ok()) << b.message();
  EXPECT_EQ(b->cameras->cameraCount(), 4u);
  EXPECT_EQ(b->cameras->info(3).name, "right");
  EXPECT_DOUBLE_EQ(b->cameras->info(3).nominal_yaw_deg, -90.0);
  ASSERT_TRUE(b->belt);
  EXPECT_EQ(b->belt->motorCount(), 8u);
  EXPECT_DOUBLE_EQ(b->belt->motorAzimuthDeg(2), 90.0);
  ASSERT_TRUE(b->buttons);
  EXPECT_EQ(b->buttons->buttonCount(), 3u);
  EXPECT_EQ(b->buttons->name(2), "home");
  EXPECT_TRUE(b->audio);
}

TEST(Registry, GpiodBeltNeedsOneLinePerMotor) {
  auto b = Registry::instance().loadBoardFromString(
      "name: x\ncameras: {backend: null, devices: [{width: 64, height: 48}]}\n"
      "belt:\n  backend: gpiod\n  chip: gpiochip0\n  motors: 4\n  lines: [1, 2, 3]\n",
      "x.yaml");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.message().find("x.yaml:7: belt.lines: needs one line per motor (4), found 3"),
            std::string::npos)
      << b.message();
}

TEST(Registry, GpiodButtonsLongPressAfterDebounce) {
  auto b = Registry::instance().loadBoardFromString(
      "name: x\ncameras: {backend: null, devices: [{width: 64, height: 48}]}\n"
      "buttons: {backend: gpiod, chip: gpiochip0, lines: [5], names: [a], debounce_ms: 300,\n"
      "  long_press_ms: 200}\n",
      "x.yaml");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.message().find("buttons.long_press_ms: must be longer than debounce_ms"),
            std::string::npos)
      << b.message();
}

TEST(Registry, V4l2CameraNeedsDeviceAndKnownFormat) {
  auto b = Registry::instance().loadBoardFromString(
      "name: x\ncameras:\n  backend: v4l2\n  devices:\n    - {width: 640, height: 480, device: "
      "/dev/video0, "
      "format: rgb24}\n",
      "x.yaml");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.message().find("x.yaml:5: cameras.devices[0].format"), std::string::npos)
      << b.message();
  b = Registry::instance().loadBoardFromString(
      "name: x\ncameras:\n  backend: v4l2\n  devices:\n    - {width: 640, height: 480}\n",
      "x.yaml");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.message().find("cameras.devices[0].device"), std::string::npos) << b.message();
}

TEST(Registry, V4l2MissingCameraIsNamedAtOpen) {
  auto b = Registry::instance().loadBoardFromString(
      "name: x\ncameras:\n  backend: v4l2\n  devices:\n    - {name: front, width: 640, height: "
      "480, "
      "device: /dev/v4l/by-id/no-such-camera}\n",
      "x.yaml");
  ASSERT_TRUE(b.ok()) << b.message();
  auto st = b->cameras->open();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("camera 'front' (/dev/v4l/by-id/no-such-camera): not present"),
            std::string::npos)
      << st.message();
}

TEST(Registry, GpiodMissingChipIsNamedAtOpen) {
  auto b = Registry::instance().loadBoardFromString(
      "name: x\ncameras: {backend: null, devices: [{width: 64, height: 48}]}\n"
      "belt: {backend: gpiod, chip: gpiochip-none, motors: 2, lines: [0, 1]}\n",
      "x.yaml");
  ASSERT_TRUE(b.ok()) << b.message();
  auto st = b->belt->open();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("cannot open GPIO chip 'gpiochip-none'"), std::string::npos)
      << st.message();
}

TEST(Registry, ShippedRpi5BoardValidates) {
  auto b = Registry::instance().loadBoard(std::string(BODYNAV_SOURCE_DIR) + "/board/rpi5-csi.yaml");
  ASSERT_TRUE(b.ok()) << b.message();
  EXPECT_EQ(b->cameras->cameraCount(), 2u);
  EXPECT_DOUBLE_EQ(b->cameras->info(1).nominal_yaw_deg, 180.0);
  ASSERT_TRUE(b->belt);
  EXPECT_EQ(b->belt->motorCount(), 8u);
  ASSERT_TRUE(b->buttons);
  EXPECT_EQ(b->buttons->buttonCount(), 3u);
}
