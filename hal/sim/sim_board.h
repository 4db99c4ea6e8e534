// The simulated board: every sim device shares one SimState (the world run and the recorders).
// Tests and the simulation driver reach it through simState(board).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bodynav/hal/board.h"
#include "sim/renderer.h"
#include "sim/session.h"
#include "sim/walker.h"

namespace bodynav::hal::sim {

struct BeltCommand {
  int64_t t_ns = 0;
  int motor = -1;  // -1 = all off
  MotorPattern pattern;
};

struct AudioRecord {
  int64_t t_ns = 0;
  AudioCue cue;
};

struct ScriptedPress {
  double t_s = 0;
  std::string button;
  ButtonEvent::Kind kind = ButtonEvent::Kind::Press;
};

struct SimState {
  bodynav::sim::SessionSettings settings;
  double rate_hz = 10;
  std::vector<bodynav::sim::CameraModel> nominal;  // from the board file
  std::unique_ptr<bodynav::sim::Session> session;  // made at camera open()
  Clock* clock = nullptr;
  // What the devices were told, in order, with the clock's time.
  std::vector<BeltCommand> belt_log;
  std::vector<MotorPattern> belt_now;  // current pattern per motor
  std::vector<AudioRecord> audio_log;
  std::vector<ScriptedPress> script;
  std::vector<ButtonEvent> injected;  // presses added by a test or driver
  std::vector<std::string> button_names;
  double long_press_ms = 800;
  // motion: route — the body walks the session's route by the clock (for `bodynav run`);
  // none — whoever drives the simulation sets session->pose.
  std::string motion = "none";
  std::unique_ptr<bodynav::sim::Walker> walker;
};

// nullptr when the board has no sim devices.
SimState* simState(Board& board);

}  // namespace bodynav::hal::sim
