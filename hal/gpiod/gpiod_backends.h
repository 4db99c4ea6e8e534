// GPIO backends over the GPIO character device (libgpiod 1.6): a haptic belt with one output line
// per motor, driven by software PWM on its own thread, and push buttons read from edge events.
//
// Board file sections (see board/rpi4-usb4.yaml):
//   belt:    {backend: gpiod, chip: gpiochip0, lines: [17, 27, ...] or line names, motors |
//   azimuths_deg,
//             pwm_hz, watchdog_ms, active_low}
//   buttons: {backend: gpiod, chip, lines, names, active_low, bias, debounce_ms, long_press_ms}
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "bodynav/hal/belt.h"
#include "bodynav/hal/buttons.h"

struct gpiod_chip;
struct gpiod_line;

namespace bodynav::hal::gpio {

// A line named by offset ("17") or by the name the board's device tree gives it ("GPIO17").
struct LineRef {
  std::string text;
  bool by_name = false;
  unsigned offset = 0;
};

struct BeltSettings {
  std::string chip;  // gpiochip0, /dev/gpiochip0, a chip label or number
  std::vector<LineRef> lines;
  std::vector<double> azimuths_deg;
  double pwm_hz = 200;
  // All off when neither set() nor allOff() came for this long (0 = off). Only for a caller that
  // repeats its commands: the navigator sends one on each change of cue.
  int watchdog_ms = 0;
  bool active_low = false;
  bool realtime = true;  // try SCHED_FIFO for the PWM thread (needs CAP_SYS_NICE; else normal)
};

// Timing figures of the PWM thread, for tests and diagnostics.
struct BeltStats {
  int64_t edges = 0;            // scheduled line changes carried out
  int64_t max_lateness_ns = 0;  // worst wake-up after a scheduled change
  int64_t watchdog_trips = 0;
};

class GpiodBelt final : public HapticBelt {
 public:
  explicit GpiodBelt(BeltSettings s);
  ~GpiodBelt() override;
  Status open() override;
  void close() override;
  size_t motorCount() const override { return s_.azimuths_deg.size(); }
  double motorAzimuthDeg(size_t m) const override { return s_.azimuths_deg[m]; }
  Status set(size_t motor, const MotorPattern& pattern) override;
  Status allOff() override;
  BeltStats stats() const;
  bool realtime() const { return realtime_; }

 private:
  struct Motor {
    MotorPattern pattern;
    int64_t start_ns = 0;
  };
  void run();
  // Whether the pattern's envelope is on at now_ns, and when it next changes (INT64_MAX: never).
  bool envelopeOn(const Motor& m, int64_t now_ns, int64_t& next_edge_ns) const;
  void writeAll(const std::vector<int>& values);

  BeltSettings s_;
  gpiod_chip* chip_ = nullptr;
  std::vector<gpiod_line*> lines_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::vector<Motor> motors_;
  int64_t last_command_ns_ = 0;
  uint64_t commands_ = 0;  // counts set()/allOff()/close(), so a wake-up is never missed
  bool stop_ = false;
  bool tripped_ = false;
  std::string error_;
  BeltStats stats_;
  std::vector<float> duty_;  // per motor, used by the PWM thread only
  std::atomic<bool> realtime_{false};
  std::thread thread_;
};

struct ButtonSettings {
  std::string chip;
  std::vector<LineRef> lines;
  std::vector<std::string> names;
  bool active_low = true;  // a button that pulls the line to ground when pressed
  std::string bias = "as-is";
  int debounce_ms = 30;
  int long_press_ms = 800;
};

class GpiodButtons final : public Buttons {
 public:
  explicit GpiodButtons(ButtonSettings s);
  ~GpiodButtons() override;
  Status open() override;
  void close() override;
  size_t buttonCount() const override { return s_.names.size(); }
  const std::string& name(size_t b) const override { return s_.names[b]; }
  bool poll(ButtonEvent& out) override;
  int64_t edgesSeen() const { return edges_.load(); }

 private:
  struct State {
    bool raw = false;        // level after the last edge
    bool stable = false;     // debounced level
    int64_t settle_ns = 0;   // when `raw` becomes the debounced level (0 = settled)
    int64_t pressed_ns = 0;  // when the debounced press began
    bool long_sent = false;
  };
  void run();
  void settle(size_t b, int64_t now_ns);

  ButtonSettings s_;
  gpiod_chip* chip_ = nullptr;
  std::vector<gpiod_line*> lines_;
  std::vector<State> state_;
  int wake_fd_ = -1;
  std::atomic<bool> stop_{false};
  std::atomic<int64_t> edges_{0};
  std::mutex mu_;
  std::deque<ButtonEvent> queue_;
  std::thread thread_;
};

}  // namespace bodynav::hal::gpio
