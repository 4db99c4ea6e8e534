#include "gpiod_backends.h"

#include <gpiod.h>
#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstring>
#include <ctime>

#include "bodynav/common/config_reader.h"
#include "bodynav/hal/board.h"
#include "bodynav/hal/internal/sections.h"

namespace bodynav::hal::gpio {
namespace {

constexpr const char* kConsumer = "bodynav";

int64_t monoNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void sleepUntil(int64_t t_ns) {
  timespec ts{static_cast<time_t>(t_ns / 1'000'000'000), static_cast<long>(t_ns % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

std::string errnoText() {
  return std::strerror(errno);
}

// Opens the chip and finds every line; on failure the chip is closed again.
Status openLines(const std::string& chip_name, const std::vector<LineRef>& refs, gpiod_chip*& chip,
                 std::vector<gpiod_line*>& lines) {
  chip = gpiod_chip_open_lookup(chip_name.c_str());
  if (!chip) return makeError("cannot open GPIO chip '" + chip_name + "': " + errnoText());
  lines.clear();
  for (const auto& r : refs) {
    gpiod_line* l = r.by_name ? gpiod_chip_find_line(chip, r.text.c_str())
                              : gpiod_chip_get_line(chip, r.offset);
    if (!l) {
      const std::string why = "GPIO chip '" + chip_name + "' has no line " +
                              (r.by_name ? "named '" + r.text + "'" : r.text) + " (" +
                              std::to_string(gpiod_chip_num_lines(chip)) + " lines)";
      gpiod_chip_close(chip);
      chip = nullptr;
      return makeError(why);
    }
    lines.push_back(l);
  }
  return {};
}

std::vector<LineRef> readLines(config::Reader& s, size_t expected, const char* what) {
  auto list = s.sequence("lines");
  if (list.size() != expected)
    s.fail("lines", "needs one line per " + std::string(what) + " (" + std::to_string(expected) +
                        "), found " + std::to_string(list.size()));
  std::vector<LineRef> out;
  for (auto& e : list) {
    LineRef r;
    r.text = e.asString();
    r.by_name = r.text.empty() || !std::all_of(r.text.begin(), r.text.end(),
                                               [](char c) { return c >= '0' && c <= '9'; });
    if (!r.by_name) r.offset = static_cast<unsigned>(e.asNumber(0, 1023));
    out.push_back(r);
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------- belt

GpiodBelt::GpiodBelt(BeltSettings s) : s_(std::move(s)) {}

GpiodBelt::~GpiodBelt() {
  close();
}

Status GpiodBelt::open() {
  close();
  if (auto st = openLines(s_.chip, s_.lines, chip_, lines_); !st) return st;
  const int flags = s_.active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0;
  for (size_t i = 0; i < lines_.size(); ++i) {
    if (gpiod_line_request_output_flags(lines_[i], kConsumer, flags, 0) < 0) {
      const std::string why = "cannot drive line " + s_.lines[i].text + " of '" + s_.chip +
                              "' as output: " + errnoText();
      close();
      return makeError(why);
    }
  }
  {
    std::lock_guard lk(mu_);
    motors_.assign(lines_.size(), Motor{});
    stop_ = false;
    tripped_ = false;
    error_.clear();
    stats_ = {};
    last_command_ns_ = monoNs();
  }
  thread_ = std::thread([this] { run(); });
  return {};
}

void GpiodBelt::close() {
  if (thread_.joinable()) {
    {
      std::lock_guard lk(mu_);
      stop_ = true;
      ++commands_;
    }
    cv_.notify_all();
    thread_.join();
  }
  // Off before release: a released line keeps whatever level it had on most controllers.
  for (auto* l : lines_) {
    gpiod_line_set_value(l, 0);
    gpiod_line_release(l);
  }
  lines_.clear();
  if (chip_) gpiod_chip_close(chip_);
  chip_ = nullptr;
}

Status GpiodBelt::set(size_t motor, const MotorPattern& p) {
  std::lock_guard lk(mu_);
  if (motor >= motors_.size())
    return makeError("gpiod belt: no motor " + std::to_string(motor) + " (" +
                     std::to_string(motors_.size()) + " motors, or not open)");
  if (!error_.empty()) return makeError("gpiod belt: " + error_);
  const int64_t now = monoNs();
  last_command_ns_ = now;
  tripped_ = false;
  // The same pattern again keeps its phase: callers may repeat a command to keep the watchdog fed.
  if (!(motors_[motor].pattern == p)) motors_[motor] = Motor{p, now};
  ++commands_;
  cv_.notify_all();
  return {};
}

Status GpiodBelt::allOff() {
  std::lock_guard lk(mu_);
  last_command_ns_ = monoNs();
  for (auto& m : motors_) m = Motor{};
  ++commands_;
  cv_.notify_all();
  if (!error_.empty()) return makeError("gpiod belt: " + error_);
  return {};
}

BeltStats GpiodBelt::stats() const {
  std::lock_guard lk(mu_);
  return stats_;
}

bool GpiodBelt::envelopeOn(const Motor& m, int64_t now_ns, int64_t& next_edge_ns) const {
  constexpr int64_t kMs = 1'000'000;
  next_edge_ns = INT64_MAX;
  const MotorPattern& p = m.pattern;
  if (p.intensity <= 0.0f) return false;
  if (p.pulses == 0) return true;
  const int64_t on = p.on_ms * kMs, unit = on + p.off_ms * kMs;
  if (on <= 0) return false;
  const int64_t burst = unit * p.pulses;
  const int64_t cycle = p.period_ms == 0 ? 0 : std::max<int64_t>(burst, p.period_ms * kMs);
  int64_t t = now_ns - m.start_ns;
  if (t < 0) {
    next_edge_ns = m.start_ns;
    return false;
  }
  if (cycle == 0 && t >= burst) return false;
  const int64_t cycle_start = cycle == 0 ? m.start_ns : m.start_ns + (t / cycle) * cycle;
  if (cycle != 0) t %= cycle;
  const int64_t k = t / unit;
  if (k >= p.pulses) {  // the pause after the burst
    if (cycle != 0) next_edge_ns = cycle_start + cycle;
    return false;
  }
  const bool is_on = t - k * unit < on;
  next_edge_ns = cycle_start + k * unit + (is_on ? on : unit);
  if (!is_on && k + 1 >= p.pulses) next_edge_ns = cycle == 0 ? INT64_MAX : cycle_start + cycle;
  return is_on;
}

void GpiodBelt::writeAll(const std::vector<int>& values) {
  for (size_t i = 0; i < lines_.size(); ++i) {
    if (gpiod_line_set_value(lines_[i], values[i]) < 0) {
      std::lock_guard lk(mu_);
      if (error_.empty()) error_ = "writing line " + s_.lines[i].text + " failed: " + errnoText();
    }
  }
}

// One PWM period at a time: every motor whose envelope is on starts high, each goes low after its
// duty share, then the next period. A period ends early at the next pattern edge, so pulses start
// and stop on time rather than on the PWM grid. Wake-ups use absolute monotonic deadlines, so
// lateness does not accumulate; the worst lateness is kept in the stats.
void GpiodBelt::run() {
  if (s_.realtime) {
    sched_param sp{};
    sp.sched_priority = 50;
    realtime_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0;
  }
  const int64_t period_ns = static_cast<int64_t>(1e9 / s_.pwm_hz);
  const size_t n = lines_.size();
  std::vector<int> values(n, 0), shown(n, -1);
  std::vector<int64_t> on_ns(n, 0);
  std::vector<size_t> order(n);
  int64_t period_start = monoNs();
  for (;;) {
    bool any = false;
    int64_t period_end = 0;
    {
      std::unique_lock lk(mu_);
      if (stop_) break;
      const int64_t now = monoNs();
      const bool active = std::any_of(motors_.begin(), motors_.end(),
                                      [](const Motor& m) { return m.pattern.intensity > 0; });
      if (active && s_.watchdog_ms > 0 &&
          now - last_command_ns_ > s_.watchdog_ms * int64_t{1'000'000}) {
        for (auto& m : motors_) m = Motor{};
        tripped_ = true;
        ++stats_.watchdog_trips;
      }
      if (!error_.empty())
        for (auto& m : motors_) m = Motor{};
      if (now - period_start > period_ns) period_start = now;  // late or idle: no catching up
      period_end = period_start + period_ns;
      int64_t next_edge = INT64_MAX;
      std::vector<float>& duty = duty_;
      duty.assign(n, 0.0f);
      for (size_t i = 0; i < n; ++i) {
        int64_t edge = INT64_MAX;
        if (envelopeOn(motors_[i], period_start, edge))
          duty[i] = std::clamp(motors_[i].pattern.intensity, 0.0f, 1.0f);
        next_edge = std::min(next_edge, edge);
      }
      if (next_edge > period_start) period_end = std::min(period_end, next_edge);
      const int64_t len = period_end - period_start;
      for (size_t i = 0; i < n; ++i) {
        on_ns[i] =
            duty[i] >= 0.99f ? len : static_cast<int64_t>(static_cast<double>(duty[i]) * len);
        if (on_ns[i] > 0) any = true;
      }
      if (!any) {
        std::fill(values.begin(), values.end(), 0);
        if (values != shown) {
          lk.unlock();
          writeAll(values);
          shown = values;
          lk.lock();
        }
        // Nothing on: wake on a command, at the next pattern edge, or to check the watchdog. The
        // wait ends a little early and the edge itself is met with clock_nanosleep, which keeps
        // to the deadline better than a timed condition wait.
        const int64_t wake = std::min(next_edge, now + 100'000'000);
        const uint64_t seen = commands_;
        const auto until =
            std::chrono::steady_clock::time_point(std::chrono::nanoseconds(wake - 2'000'000));
        const bool commanded =
            cv_.wait_until(lk, until, [&] { return stop_ || commands_ != seen; });
        if (!commanded && wake == next_edge) {
          lk.unlock();
          sleepUntil(next_edge);
          lk.lock();
        }
        const int64_t woke = monoNs();
        period_start = next_edge <= woke ? next_edge : woke;
        continue;
      }
    }
    for (size_t i = 0; i < n; ++i) values[i] = on_ns[i] > 0 ? 1 : 0;
    if (values != shown) {
      writeAll(values);
      shown = values;
    }
    for (size_t i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return on_ns[a] < on_ns[b]; });
    int64_t worst = 0, edges = 0;
    for (size_t k = 0; k < n; ++k) {
      const size_t i = order[k];
      if (on_ns[i] <= 0 || period_start + on_ns[i] >= period_end) continue;
      const int64_t due = period_start + on_ns[i];
      sleepUntil(due);
      worst = std::max(worst, monoNs() - due);
      values[i] = 0;
      // Motors due at the same instant go low together.
      while (k + 1 < n && on_ns[order[k + 1]] == on_ns[i]) values[order[++k]] = 0;
      writeAll(values);
      shown = values;
      ++edges;
    }
    period_start = period_end;
    sleepUntil(period_start);
    worst = std::max(worst, monoNs() - period_start);
    std::lock_guard lk(mu_);
    stats_.edges += edges + 1;
    stats_.max_lateness_ns = std::max(stats_.max_lateness_ns, worst);
  }
  std::fill(values.begin(), values.end(), 0);
  writeAll(values);
}

// ------------------------------------------------------------------------------------- buttons

GpiodButtons::GpiodButtons(ButtonSettings s) : s_(std::move(s)) {}

GpiodButtons::~GpiodButtons() {
  close();
}

Status GpiodButtons::open() {
  close();
  if (auto st = openLines(s_.chip, s_.lines, chip_, lines_); !st) return st;
  int flags = s_.active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0;
  if (s_.bias == "pull-up") flags |= GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_UP;
  if (s_.bias == "pull-down") flags |= GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_DOWN;
  if (s_.bias == "disable") flags |= GPIOD_LINE_REQUEST_FLAG_BIAS_DISABLE;
  state_.assign(lines_.size(), State{});
  for (size_t i = 0; i < lines_.size(); ++i) {
    if (gpiod_line_request_both_edges_events_flags(lines_[i], kConsumer, flags) < 0) {
      const std::string why = "cannot watch line " + s_.lines[i].text + " of '" + s_.chip +
                              "' for edges: " + errnoText();
      close();
      return makeError(why);
    }
    const int v = gpiod_line_get_value(lines_[i]);
    state_[i].raw = state_[i].stable = v == 1;
  }
  wake_fd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (wake_fd_ < 0) {
    close();
    return makeError("gpiod buttons: eventfd: " + errnoText());
  }
  stop_ = false;
  thread_ = std::thread([this] { run(); });
  return {};
}

void GpiodButtons::close() {
  if (thread_.joinable()) {
    stop_ = true;
    const uint64_t one = 1;
    (void)!write(wake_fd_, &one, sizeof one);
    thread_.join();
  }
  if (wake_fd_ >= 0) ::close(wake_fd_);
  wake_fd_ = -1;
  for (auto* l : lines_) gpiod_line_release(l);
  lines_.clear();
  if (chip_) gpiod_chip_close(chip_);
  chip_ = nullptr;
}

bool GpiodButtons::poll(ButtonEvent& out) {
  std::lock_guard lk(mu_);
  if (queue_.empty()) return false;
  out = queue_.front();
  queue_.pop_front();
  return true;
}

// A level counts once it has held for debounce_ms after the last edge; the level is then read from
// the line itself, so a burst whose edges were coalesced still ends in the right state.
void GpiodButtons::settle(size_t b, int64_t now_ns) {
  State& s = state_[b];
  const int64_t debounce_ns = s_.debounce_ms * int64_t{1'000'000};
  if (s.settle_ns != 0 && now_ns >= s.settle_ns) {
    const int v = gpiod_line_get_value(lines_[b]);
    const bool level = v == 1;
    const int64_t edge_ns = s.settle_ns - debounce_ns;
    s.settle_ns = 0;
    if (v >= 0 && level != s.stable) {
      s.stable = level;
      if (level) {
        s.pressed_ns = edge_ns;
        s.long_sent = false;
      } else if (!s.long_sent) {
        std::lock_guard lk(mu_);
        queue_.push_back(ButtonEvent{b, ButtonEvent::Kind::Press, s.pressed_ns});
      }
    }
  }
  if (s.stable && !s.long_sent && now_ns - s.pressed_ns >= s_.long_press_ms * int64_t{1'000'000}) {
    s.long_sent = true;
    std::lock_guard lk(mu_);
    queue_.push_back(ButtonEvent{b, ButtonEvent::Kind::LongPress, now_ns});
  }
}

void GpiodButtons::run() {
  const size_t n = lines_.size();
  std::vector<pollfd> fds(n + 1);
  for (size_t i = 0; i < n; ++i) fds[i] = pollfd{gpiod_line_event_get_fd(lines_[i]), POLLIN, 0};
  fds[n] = pollfd{wake_fd_, POLLIN, 0};
  const int64_t debounce_ns = s_.debounce_ms * int64_t{1'000'000};
  while (!stop_) {
    int64_t now = monoNs();
    int64_t next = now + 200'000'000;
    for (size_t b = 0; b < n; ++b) {
      const State& s = state_[b];
      if (s.settle_ns != 0) next = std::min(next, s.settle_ns);
      if (s.stable && !s.long_sent)
        next = std::min(next, s.pressed_ns + s_.long_press_ms * int64_t{1'000'000});
    }
    const int timeout_ms =
        static_cast<int>(std::max<int64_t>(0, (next - now + 999'999) / 1'000'000));
    const int r = ::poll(fds.data(), fds.size(), timeout_ms);
    if (r < 0 && errno != EINTR) break;
    for (size_t b = 0; b < n; ++b) {
      if (!(fds[b].revents & POLLIN)) continue;
      gpiod_line_event ev{};
      if (gpiod_line_event_read(lines_[b], &ev) < 0) continue;
      const int64_t t = static_cast<int64_t>(ev.ts.tv_sec) * 1'000'000'000 + ev.ts.tv_nsec;
      state_[b].raw = ev.event_type == GPIOD_LINE_EVENT_RISING_EDGE;
      state_[b].settle_ns = std::max(t, monoNs() - debounce_ns) + debounce_ns;
      ++edges_;
    }
    now = monoNs();
    for (size_t b = 0; b < n; ++b) settle(b, now);
  }
}

// ------------------------------------------------------------------------------------ registry

namespace {

Result<std::unique_ptr<HapticBelt>> makeBelt(config::Reader& s, BuildContext&) {
  BeltSettings b;
  b.chip = s.string("chip");
  b.azimuths_deg = internal::readMotorAzimuths(s);
  b.lines = readLines(s, b.azimuths_deg.size(), "motor");
  b.pwm_hz = s.number("pwm_hz", 20, 2000, 200);
  b.watchdog_ms = static_cast<int>(s.integer("watchdog_ms", 0, 60000, 0));
  b.active_low = s.boolean("active_low", false);
  b.realtime = s.boolean("realtime", true);
  return std::unique_ptr<HapticBelt>(std::make_unique<GpiodBelt>(std::move(b)));
}

Result<std::unique_ptr<Buttons>> makeButtons(config::Reader& s, BuildContext&) {
  ButtonSettings b;
  b.chip = s.string("chip");
  b.names = internal::readButtonNames(s);
  b.lines = readLines(s, b.names.size(), "button");
  b.active_low = s.boolean("active_low", true);
  b.bias = s.choice("bias", {"as-is", "pull-up", "pull-down", "disable"}, "as-is");
  b.debounce_ms = static_cast<int>(s.integer("debounce_ms", 1, 500, 30));
  b.long_press_ms = static_cast<int>(s.integer("long_press_ms", 100, 10000, 800));
  if (b.long_press_ms <= b.debounce_ms)
    s.fail("long_press_ms",
           "must be longer than debounce_ms (" + std::to_string(b.debounce_ms) + ")");
  return std::unique_ptr<Buttons>(std::make_unique<GpiodButtons>(std::move(b)));
}

}  // namespace
}  // namespace bodynav::hal::gpio

namespace bodynav::hal {

void registerGpiodBackends(Registry& r) {
  r.addBelt("gpiod", gpio::makeBelt);
  r.addButtons("gpiod", gpio::makeButtons);
}

}  // namespace bodynav::hal
