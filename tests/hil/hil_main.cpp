// Hardware tests of the v4l2 and gpiod backends against the kernel's own test drivers (vivid,
// gpio-sim). They run inside the emulated machine that tests/hil/run-vm.sh boots; anywhere else
// the device they need is missing and they exit 77 (skipped).
//
//   bodynav_hil v4l2-format DEV | v4l2-stream DEV | v4l2-rig DEV0 DEV1
//   bodynav_hil v4l2-removal DEV PLATFORM_DEVICE   (e.g. vivid.0: unbound and bound again)
//   bodynav_hil belt CHIP SIM_DIR | belt-sigterm CHIP SIM_DIR | belt-watchdog CHIP SIM_DIR
//   bodynav_hil buttons CHIP SIM_DIR               (SIM_DIR: gpio-sim's sysfs folder of the bank)
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "bodynav/hal/board.h"
#include "core/guidance.h"
#include "gpiod/gpiod_backends.h"
#include "v4l2/v4l2_backends.h"

namespace {

using namespace bodynav;
constexpr int kSkip = 77;
int g_failures = 0;

#define CHECK(cond, ...)                                          \
  do {                                                            \
    if (!(cond)) {                                                \
      std::printf("FAIL %s:%d: %s: ", __FILE__, __LINE__, #cond); \
      std::printf(__VA_ARGS__);                                   \
      std::printf("\n");                                          \
      ++g_failures;                                               \
    }                                                             \
  } while (0)

int64_t monoNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
void sleepMs(int ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}
bool exists(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0;
}
bool writeFile(const std::string& p, const std::string& v) {
  std::ofstream f(p);
  f << v;
  f.flush();
  return static_cast<bool>(f);
}

hal::Board loadBoard(const std::string& yaml) {
  auto b = hal::Registry::instance().loadBoardFromString(yaml, "hil-board");
  if (!b) {
    std::printf("FAIL board: %s\n", b.message().c_str());
    std::exit(1);
  }
  return std::move(b).value();
}

int done(const char* name) {
  std::printf("%s: %s (%d failed checks)\n", name, g_failures ? "FAIL" : "ok", g_failures);
  return g_failures ? 1 : 0;
}

// ---------------------------------------------------------------------------------------- V4L2

std::string camYaml(const std::vector<std::string>& devs, const std::string& format,
                    const std::string& extra = "") {
  std::string y =
      "name: hil\ncameras:\n  backend: v4l2\n  fps: 30\n  buffers: 4\n" + extra + "  devices:\n";
  for (size_t i = 0; i < devs.size(); ++i)
    y += "    - {name: cam" + std::to_string(i) + ", device: " + devs[i] + ", format: " + format +
         ", width: 640, height: 480}\n";
  return y;
}

double meanOf(const hal::Frame& f) {
  double s = 0;
  for (int y = 0; y < f.height; y += 4)
    for (int x = 0; x < f.width; x += 4) s += f.at(x, y);
  return s / ((f.height / 4) * (f.width / 4));
}

double spreadOf(const hal::Frame& f) {
  int lo = 255, hi = 0;
  for (int y = 0; y < f.height; y += 4)
    for (int x = 0; x < f.width; x += 4) {
      lo = std::min<int>(lo, f.at(x, y));
      hi = std::max<int>(hi, f.at(x, y));
    }
  return hi - lo;
}

int v4l2Format(const std::string& dev) {
  if (!exists(dev)) return kSkip;
  for (const char* fmt : {"grey", "yuyv"}) {
    auto board = loadBoard(camYaml({dev}, fmt));
    auto* rig = dynamic_cast<hal::v4l2::V4l2Rig*>(board.cameras.get());
    auto st = rig->open();
    CHECK(st, "%s open: %s", fmt, st.message().c_str());
    if (!st) continue;
    const auto want =
        std::string(fmt) == "grey" ? hal::v4l2::PixelFormat::Grey : hal::v4l2::PixelFormat::Yuyv;
    CHECK(rig->camera(0).format() == want, "%s not negotiated", fmt);
    hal::FrameSet fs;
    for (int i = 0; i < 5; ++i) {
      st = rig->capture(fs);
      CHECK(st, "%s capture: %s", fmt, st.message().c_str());
    }
    if (st) {
      CHECK(fs.frames[0].width == 640 && fs.frames[0].height == 480, "size %dx%d",
            fs.frames[0].width, fs.frames[0].height);
      // vivid's colour bars: a picture, not a flat or empty buffer.
      CHECK(spreadOf(fs.frames[0]) > 100, "%s grey spread %.0f", fmt, spreadOf(fs.frames[0]));
      std::printf("%s 640x480: mean grey %.1f, spread %.0f, %.1f fps asked\n", fmt,
                  meanOf(fs.frames[0]), spreadOf(fs.frames[0]), rig->camera(0).fps());
    }
    rig->close();
  }
  // A size the driver cannot give is a clear error, not a silently different frame.
  auto board = loadBoard(
      camYaml({dev}, "yuyv").replace(camYaml({dev}, "yuyv").find("width: 640"), 10, "width: 650"));
  auto st = board.cameras->open();
  CHECK(!st && st.message().find("instead of 650x480") != std::string::npos, "650x480: %s",
        st ? "opened" : st.message().c_str());
  return done("v4l2-format");
}

int v4l2Stream(const std::string& dev) {
  if (!exists(dev)) return kSkip;
  auto board = loadBoard(camYaml({dev}, "auto"));
  auto st = board.cameras->open();
  CHECK(st, "open: %s", st.message().c_str());
  if (!st) return done("v4l2-stream");
  hal::FrameSet fs;
  int64_t prev_t = 0, first_t = 0;
  uint64_t prev_seq = 0;
  const int n = 40;
  int got = 0;
  const int64_t t0 = monoNs();
  for (int i = 0; i < n; ++i) {
    st = board.cameras->capture(fs);
    CHECK(st, "capture %d: %s", i, st.message().c_str());
    if (!st) break;
    const auto& f = fs.frames[0];
    if (i == 0) first_t = f.t_ns;
    if (i > 0) {
      CHECK(f.t_ns > prev_t, "frame %d: t %lld after %lld", i, (long long)f.t_ns,
            (long long)prev_t);
      CHECK(f.sequence > prev_seq, "frame %d: sequence %llu after %llu", i,
            (unsigned long long)f.sequence, (unsigned long long)prev_seq);
    }
    // Kernel timestamps are on CLOCK_MONOTONIC: not in the future, not far in the past.
    const int64_t now = monoNs();
    // (vivid stamps the nominal end of the frame, which can be a frame period ahead.)
    CHECK(std::llabs(now - f.t_ns) < 500'000'000LL, "t %lld vs now %lld", (long long)f.t_ns,
          (long long)now);
    prev_t = f.t_ns;
    prev_seq = f.sequence;
    ++got;
  }
  const double secs = static_cast<double>(monoNs() - t0) * 1e-9;
  CHECK(got >= 30, "only %d frames", got);
  std::printf("%d frames in %.2f s (%.1f/s), timestamps span %.2f s\n", got, secs, got / secs,
              static_cast<double>(prev_t - first_t) * 1e-9);
  board.cameras->close();
  return done("v4l2-stream");
}

int v4l2Rig(const std::string& d0, const std::string& d1) {
  if (!exists(d0) || !exists(d1)) return kSkip;
  auto board = loadBoard(camYaml({d0, d1}, "yuyv", "  sync_tolerance_ms: 20\n"));
  auto st = board.cameras->open();
  CHECK(st, "open: %s", st.message().c_str());
  if (!st) return done("v4l2-rig");
  hal::FrameSet fs;
  int64_t worst = 0, prev = 0;
  int sets = 0;
  for (int i = 0; i < 30; ++i) {
    st = board.cameras->capture(fs);
    CHECK(st, "set %d: %s", i, st.message().c_str());
    if (!st) break;
    CHECK(fs.frames.size() == 2, "%zu frames", fs.frames.size());
    const int64_t spread = std::llabs(fs.frames[0].t_ns - fs.frames[1].t_ns);
    worst = std::max(worst, spread);
    CHECK(spread <= 20'000'000, "set %d spread %.1f ms", i, spread * 1e-6);
    CHECK(fs.t_ns > prev, "set time not increasing");
    prev = fs.t_ns;
    ++sets;
  }
  std::printf("%d sets of 2 frames, worst timestamp spread %.2f ms (tolerance 20)\n", sets,
              worst * 1e-6);
  return done("v4l2-rig");
}

int v4l2Removal(const std::string& dev, const std::string& pdev) {
  const std::string drv = "/sys/bus/platform/drivers/vivid";
  if (!exists(dev) || !exists(drv + "/" + pdev)) return kSkip;
  auto board = loadBoard(camYaml({dev}, "auto", "  retry_ms: 100\n  retry_max_ms: 800\n"));
  auto* rig = dynamic_cast<hal::v4l2::V4l2Rig*>(board.cameras.get());
  auto st = rig->open();
  CHECK(st, "open: %s", st.message().c_str());
  if (!st) return done("v4l2-removal");
  hal::FrameSet fs;
  for (int i = 0; i < 5; ++i) CHECK(rig->capture(fs), "capture before removal");
  const uint64_t seq_before = fs.frames[0].sequence;
  // Unplug: unbinding the platform device unregisters the video node under the open stream.
  std::thread unplug([&] { writeFile(drv + "/unbind", pdev); });
  const int64_t t_unplug = monoNs();
  bool reported = false;
  std::string why;
  while (monoNs() - t_unplug < 3'000'000'000LL) {
    st = rig->capture(fs);
    if (!st) {
      reported = true;
      why = st.message();
      break;
    }
  }
  unplug.join();
  const double report_ms = static_cast<double>(monoNs() - t_unplug) * 1e-6;
  CHECK(reported, "no error within 3 s of the unplug");
  CHECK(rig->losses() == 1, "%llu losses", (unsigned long long)rig->losses());
  std::printf("removal reported after %.0f ms: %s\n", report_ms, why.c_str());
  CHECK(report_ms < 1500, "reported after %.0f ms", report_ms);
  // While gone: errors, quickly (the loop must not hang on a missing camera).
  for (int i = 0; i < 5; ++i) {
    const int64_t t = monoNs();
    st = rig->capture(fs);
    CHECK(!st, "capture succeeded with the camera gone");
    CHECK(monoNs() - t < 200'000'000, "capture blocked %.0f ms while gone", (monoNs() - t) * 1e-6);
    sleepMs(150);
  }
  CHECK(writeFile(drv + "/bind", pdev), "bind %s", pdev.c_str());
  const int64_t t_plug = monoNs();
  bool back = false;
  while (monoNs() - t_plug < 10'000'000'000LL) {
    if (rig->capture(fs)) {
      back = true;
      break;
    }
    sleepMs(50);
  }
  CHECK(back, "no frame within 10 s of re-plugging");
  CHECK(rig->recoveries() == 1, "%llu recoveries", (unsigned long long)rig->recoveries());
  if (back) {
    std::printf("resumed %.0f ms after re-plugging (sequence %llu before, %llu after)\n",
                (monoNs() - t_plug) * 1e-6, (unsigned long long)seq_before,
                (unsigned long long)fs.frames[0].sequence);
    int64_t prev = fs.frames[0].t_ns;
    for (int i = 0; i < 10; ++i) {
      st = rig->capture(fs);
      CHECK(st, "capture after recovery: %s", st.message().c_str());
      if (!st) break;
      CHECK(fs.frames[0].t_ns > prev, "timestamps after recovery");
      prev = fs.frames[0].t_ns;
    }
  }
  rig->close();
  return done("v4l2-removal");
}

// ----------------------------------------------------------------------------------- libcamera

// vimc through libcamera (needs udevd: libcamera only lists devices udev has seen).
int libcameraVimc() {
  if (!exists("/sys/bus/platform/drivers/vimc")) return kSkip;
  auto board = loadBoard(
      "name: hil\ncameras:\n  backend: libcamera\n  timeout_ms: 5000\n  devices:\n"
      "    - {name: vimc, width: 1920, height: 1080}\n");  // vimc's sensor size
  auto st = board.cameras->open();
  CHECK(st, "open: %s", st.message().c_str());
  if (!st) return done("libcamera-vimc");
  hal::FrameSet fs;
  int64_t prev = 0;
  int got = 0;
  const int64_t t0 = monoNs();
  for (int i = 0; i < 10; ++i) {
    st = board.cameras->capture(fs);
    CHECK(st, "capture %d: %s", i, st.message().c_str());
    if (!st) break;
    CHECK(fs.frames[0].width == 1920 && fs.frames[0].height == 1080, "size");
    if (i > 0) CHECK(fs.frames[0].t_ns > prev, "timestamps not increasing");
    prev = fs.frames[0].t_ns;
    ++got;
  }
  if (got > 0) {
    std::printf("libcamera/vimc: %d frames 1920x1080 in %.1f s, mean grey %.1f, spread %.0f\n", got,
                (monoNs() - t0) * 1e-9, meanOf(fs.frames[0]), spreadOf(fs.frames[0]));
    // vimc's test pattern (colour bars through a debayer): not a flat image.
    CHECK(spreadOf(fs.frames[0]) > 50, "spread %.0f", spreadOf(fs.frames[0]));
  }
  CHECK(got == 10, "%d frames", got);
  board.cameras->close();
  return done("libcamera-vimc");
}

// ---------------------------------------------------------------------------------------- GPIO

// gpio-sim's view of the lines: what the program drives, read from sysfs.
struct SimLines {
  std::string dir;
  std::vector<int> fds;
  SimLines(const std::string& d, int n) : dir(d) {
    for (int i = 0; i < n; ++i)
      fds.push_back(::open((d + "/sim_gpio" + std::to_string(i) + "/value").c_str(), O_RDONLY));
  }
  ~SimLines() {
    for (int fd : fds)
      if (fd >= 0) ::close(fd);
  }
  int value(int i) const {
    char c = 0;
    return pread(fds[static_cast<size_t>(i)], &c, 1, 0) == 1 ? c - '0' : -1;
  }
  void pull(int i, bool up) const {
    writeFile(dir + "/sim_gpio" + std::to_string(i) + "/pull", up ? "pull-up" : "pull-down");
  }
};

std::string beltYaml(const std::string& chip, const std::string& extra = "") {
  return "name: hil\ncameras: {backend: null, devices: [{width: 64, height: 48}]}\n"
         "belt:\n  backend: gpiod\n  chip: " +
         chip + "\n  motors: 8\n  lines: [0, 1, 2, 3, 4, 5, 6, 7]\n  pwm_hz: 100\n" + extra;
}

// High intervals [start, end) of one line in a sampled trace.
std::vector<std::pair<int64_t, int64_t>> highs(const std::vector<int64_t>& t,
                                               const std::vector<int>& v) {
  std::vector<std::pair<int64_t, int64_t>> out;
  for (size_t i = 0; i < v.size(); ++i) {
    if (v[i] == 1 && (i == 0 || v[i - 1] != 1)) out.push_back({t[i], t[i]});
    if (v[i] == 1) out.back().second = t[i];
  }
  return out;
}

// Timing tolerance: the VM's CPU is emulated (TCG) on a shared host, whose stalls show up as late
// wake-ups of ten or more ms (the measured figures are printed). Not measured on a real board.
constexpr double kTolMs = 20;

int beltOnce(const std::string& chip, const std::string& sim) {
  SimLines lines(sim, 8);
  auto board = loadBoard(beltYaml(chip));
  auto* b = dynamic_cast<hal::gpio::GpiodBelt*>(board.belt.get());
  auto st = b->open();
  CHECK(st, "open: %s", st.message().c_str());
  if (!st) return done("belt");
  for (int i = 0; i < 8; ++i) CHECK(lines.value(i) == 0, "line %d high after open", i);

  // "Go left" (90°): on an 8-motor belt that is motor 2 alone, with the navigator's pattern.
  std::vector<double> az;
  for (size_t m = 0; m < b->motorCount(); ++m) az.push_back(b->motorAzimuthDeg(m));
  std::vector<float> intensity;
  core::directionToMotors(90.0, az, 1.0, intensity);
  const hal::MotorPattern go{1.0f, 2, 80, 60, 1000};
  for (size_t m = 0; m < intensity.size(); ++m)
    if (intensity[m] > 0) CHECK(b->set(m, go), "set");
  const int64_t t0 = monoNs();
  std::vector<int64_t> t;
  std::vector<std::vector<int>> v(8);
  while (monoNs() - t0 < 1'900'000'000LL) {
    t.push_back(monoNs() - t0);
    for (int i = 0; i < 8; ++i) v[static_cast<size_t>(i)].push_back(lines.value(i));
    usleep(500);
  }
  std::printf("sampled %zu times in 1.9 s (%.2f ms apart)\n", t.size(), 1900.0 / t.size());
  for (int i = 0; i < 8; ++i) {
    const auto h = highs(t, v[static_cast<size_t>(i)]);
    if (intensity[static_cast<size_t>(i)] <= 0) {
      CHECK(h.empty(), "line %d (motor at %.0f deg) went high", i, az[static_cast<size_t>(i)]);
      continue;
    }
    // Two 80 ms pulses 140 ms apart, again one second later: 4 pulses in 1.9 s. The first pulse
    // starts when the PWM thread has woken to the command (its latency is checked on its own);
    // it ends, like every other edge, on the pattern's schedule from set().
    CHECK(h.size() == 4, "line %d: %zu pulses", i, h.size());
    for (size_t k = 0; k < h.size(); ++k)
      std::printf("line %d pulse %zu: %.1f ms from %.1f ms\n", i, k,
                  (h[k].second - h[k].first) * 1e-6, h[k].first * 1e-6);
    if (h.size() != 4) continue;
    const double latency_ms = h[0].first * 1e-6;
    std::printf("command to motor on: %.1f ms\n", latency_ms);
    CHECK(latency_ms < 50, "motor on %.1f ms after set()", latency_ms);
    CHECK(std::fabs(h[0].second * 1e-6 - 80) < kTolMs, "first pulse ends at %.1f ms, wants 80",
          h[0].second * 1e-6);
    for (size_t k = 1; k < h.size(); ++k) {
      const double on_ms = (h[k].second - h[k].first) * 1e-6;
      CHECK(std::fabs(on_ms - 80) < kTolMs, "pulse %zu lasts %.1f ms, wants 80 +- %.0f", k, on_ms,
            kTolMs);
    }
    const double gap = (h[3].first - h[2].first) * 1e-6, period = (h[3].first - h[1].first) * 1e-6;
    CHECK(std::fabs(gap - 140) < kTolMs, "pulse spacing %.1f ms, wants 140 +- %.0f", gap, kTolMs);
    CHECK(std::fabs(period - 1000) < kTolMs, "period %.1f ms, wants 1000 +- %.0f", period, kTolMs);
  }
  // Half intensity: software PWM at 100 Hz, about half the samples high.
  CHECK(b->allOff(), "allOff");
  CHECK(b->set(5, hal::MotorPattern{0.5f, 0, 0, 0, 0}), "set");
  sleepMs(50);
  int high = 0, n = 0;
  const int64_t t1 = monoNs();
  while (monoNs() - t1 < 500'000'000LL) {
    high += lines.value(5) == 1;
    ++n;
    usleep(300);
  }
  const double duty = static_cast<double>(high) / n;
  std::printf("PWM 0.5 at 100 Hz: duty %.2f over %d samples\n", duty, n);
  CHECK(duty > 0.35 && duty < 0.65, "duty %.2f", duty);
  for (int i = 0; i < 8; ++i)
    if (i != 5) CHECK(lines.value(i) == 0, "line %d high during PWM of line 5", i);
  const auto stats = b->stats();
  std::printf("PWM thread (%s): %lld edges, worst lateness %.2f ms\n",
              b->realtime() ? "SCHED_FIFO" : "normal priority", (long long)stats.edges,
              stats.max_lateness_ns * 1e-6);
  CHECK(stats.max_lateness_ns < kTolMs * 1e6, "lateness %.2f ms", stats.max_lateness_ns * 1e-6);
  // Stop: every line low, at once.
  CHECK(b->set(1, hal::MotorPattern{1.0f, 0, 0, 0, 0}), "set");
  sleepMs(30);
  CHECK(lines.value(1) == 1, "line 1 not on before stop");
  b->close();
  for (int i = 0; i < 8; ++i) CHECK(lines.value(i) == 0, "line %d high after close", i);
  return g_failures;
}

// The emulated CPU stalls now and then when the host is busy: a timing run that fails is tried
// again, up to three runs; a fault in the code fails every run.
int belt(const std::string& chip, const std::string& sim) {
  if (!exists(sim + "/sim_gpio0")) return kSkip;
  int failed = 0;
  for (int attempt = 1; attempt <= 3; ++attempt) {
    g_failures = 0;
    failed = beltOnce(chip, sim);
    std::printf("belt run %d: %d failed checks\n", attempt, failed);
    if (failed == 0) break;
  }
  g_failures = failed;
  return done("belt");
}

int beltWatchdog(const std::string& chip, const std::string& sim) {
  if (!exists(sim + "/sim_gpio0")) return kSkip;
  SimLines lines(sim, 8);
  auto board = loadBoard(beltYaml(chip, "  watchdog_ms: 300\n"));
  auto* b = dynamic_cast<hal::gpio::GpiodBelt*>(board.belt.get());
  CHECK(b->open(), "open");
  const hal::MotorPattern on{1.0f, 0, 0, 0, 0};
  CHECK(b->set(3, on), "set");
  // Fed every 100 ms: stays on.
  for (int i = 0; i < 6; ++i) {
    sleepMs(100);
    CHECK(lines.value(3) == 1, "line 3 off while fed (%d)", i);
    CHECK(b->set(3, on), "set");
  }
  const int64_t t = monoNs();
  while (lines.value(3) == 1 && monoNs() - t < 2'000'000'000LL) usleep(1000);
  const double off_ms = (monoNs() - t) * 1e-6;
  std::printf("watchdog (300 ms) turned line 3 off %.0f ms after the last command\n", off_ms);
  CHECK(lines.value(3) == 0, "line 3 still on");
  CHECK(off_ms > 250 && off_ms < 400, "off after %.0f ms", off_ms);
  CHECK(b->stats().watchdog_trips == 1, "%lld trips", (long long)b->stats().watchdog_trips);
  b->close();
  return done("belt-watchdog");
}

volatile sig_atomic_t g_stop = 0;

// The child for belt-sigterm: every motor on until SIGTERM, then the same shutdown as `bodynav
// run`.
int beltHold(const std::string& chip) {
  std::signal(SIGTERM, [](int) { g_stop = 1; });
  auto board = loadBoard(beltYaml(chip, "  watchdog_ms: 0\n"));
  if (!board.openAll()) return 2;
  for (size_t m = 0; m < 8; ++m) (void)board.belt->set(m, hal::MotorPattern{1.0f, 0, 0, 0, 0});
  while (!g_stop) usleep(1000);
  board.closeAll();
  return 0;
}

int beltSigterm(const std::string& self, const std::string& chip, const std::string& sim) {
  if (!exists(sim + "/sim_gpio0")) return kSkip;
  SimLines lines(sim, 8);
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/proc/self/exe", self.c_str(), "belt-hold", chip.c_str(), nullptr);
    _exit(127);
  }
  const int64_t t = monoNs();
  int on = 0;
  // (The child loads a large binary under an emulated CPU: allow it time to start.)
  while (monoNs() - t < 30'000'000'000LL) {
    on = 0;
    for (int i = 0; i < 8; ++i) on += lines.value(i) == 1;
    if (on == 8) break;
    usleep(2000);
  }
  CHECK(on == 8, "only %d lines on before SIGTERM", on);
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0, "child status %d", status);
  for (int i = 0; i < 8; ++i) CHECK(lines.value(i) == 0, "line %d high after SIGTERM", i);
  return done("belt-sigterm");
}

int buttons(const std::string& chip, const std::string& sim) {
  if (!exists(sim + "/sim_gpio0")) return kSkip;
  SimLines lines(sim, 3);
  for (int i = 0; i < 3; ++i) lines.pull(i, true);  // idle: pulled up, pressed = low
  sleepMs(20);
  auto board = loadBoard(
      "name: hil\ncameras: {backend: null, devices: [{width: 64, height: 48}]}\n"
      "buttons:\n  backend: gpiod\n  chip: " +
      chip +
      "\n  lines: [0, 1, 2]\n  names: [record, mark, home]\n  active_low: true\n"
      "  debounce_ms: 30\n  long_press_ms: 800\n");
  auto* b = dynamic_cast<hal::gpio::GpiodButtons*>(board.buttons.get());
  auto st = b->open();
  CHECK(st, "open: %s", st.message().c_str());
  if (!st) return done("buttons");
  auto drain = [&](int wait_ms) {
    sleepMs(wait_ms);
    std::vector<hal::ButtonEvent> ev;
    hal::ButtonEvent e;
    while (b->poll(e)) ev.push_back(e);
    return ev;
  };
  CHECK(drain(100).empty(), "events with nothing pressed");
  // A clean press of `mark`.
  lines.pull(1, false);
  sleepMs(150);
  lines.pull(1, true);
  auto ev = drain(200);
  CHECK(ev.size() == 1 && ev[0].button == 1 && ev[0].kind == hal::ButtonEvent::Kind::Press,
        "clean press: %zu events", ev.size());
  // A bouncing contact: six edges a few ms apart, held, then released with bounces too.
  const int64_t edges0 = b->edgesSeen();
  for (int k = 0; k < 3; ++k) {
    lines.pull(0, false);
    usleep(3000);
    lines.pull(0, true);
    usleep(3000);
  }
  lines.pull(0, false);
  sleepMs(200);
  for (int k = 0; k < 2; ++k) {
    lines.pull(0, true);
    usleep(3000);
    lines.pull(0, false);
    usleep(3000);
  }
  lines.pull(0, true);
  ev = drain(200);
  std::printf("bounce burst: %lld edges seen, %zu events\n", (long long)(b->edgesSeen() - edges0),
              ev.size());
  CHECK(b->edgesSeen() - edges0 >= 6, "the burst gave only %lld edges",
        (long long)(b->edgesSeen() - edges0));
  CHECK(ev.size() == 1 && ev[0].button == 0 && ev[0].kind == hal::ButtonEvent::Kind::Press,
        "bounced press: %zu events", ev.size());
  // A press shorter than the debounce time is noise. (Retried when the emulated CPU stalled and
  // the glitch came out longer than meant.)
  for (int attempt = 1; attempt <= 5; ++attempt) {
    const int64_t g0 = monoNs();
    lines.pull(2, false);
    usleep(8000);
    lines.pull(2, true);
    const double glitch_ms = (monoNs() - g0) * 1e-6;
    ev = drain(150);
    std::printf("glitch of %.1f ms: %zu events\n", glitch_ms, ev.size());
    if (glitch_ms > 20 && attempt < 5) continue;
    CHECK(glitch_ms <= 20, "could not make a glitch shorter than 20 ms");
    CHECK(ev.empty(), "a %.1f ms glitch gave %zu events", glitch_ms, ev.size());
    break;
  }
  // A long press of `home`: one LongPress while held, nothing on release.
  const int64_t t_press = monoNs();
  lines.pull(2, false);
  ev = drain(1100);
  CHECK(ev.size() == 1 && ev[0].button == 2 && ev[0].kind == hal::ButtonEvent::Kind::LongPress,
        "long press: %zu events while held", ev.size());
  if (ev.size() == 1) {
    const double at_ms = (ev[0].t_ns - t_press) * 1e-6;
    std::printf("long press recognised %.0f ms after the press (threshold 800)\n", at_ms);
    CHECK(at_ms > 780 && at_ms < 950, "at %.0f ms", at_ms);
  }
  lines.pull(2, true);
  ev = drain(200);
  CHECK(ev.empty(), "release after a long press gave %zu events", ev.size());
  b->close();
  return done("buttons");
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const std::vector<std::string> a(argv + 1, argv + argc);
  auto need = [&](size_t n) {
    if (a.size() < n + 1) {
      std::fprintf(stderr, "bodynav_hil: %s needs %zu arguments\n", a.empty() ? "?" : a[0].c_str(),
                   n);
      std::exit(2);
    }
  };
  if (a.empty()) {
    std::fprintf(stderr, "usage: bodynav_hil TEST ARGS... (see the source)\n");
    return 2;
  }
  const std::string& cmd = a[0];
  if (cmd == "v4l2-format") return need(1), v4l2Format(a[1]);
  if (cmd == "v4l2-stream") return need(1), v4l2Stream(a[1]);
  if (cmd == "v4l2-rig") return need(2), v4l2Rig(a[1], a[2]);
  if (cmd == "v4l2-removal") return need(2), v4l2Removal(a[1], a[2]);
  if (cmd == "libcamera-vimc") return libcameraVimc();
  if (cmd == "belt") return need(2), belt(a[1], a[2]);
  if (cmd == "belt-watchdog") return need(2), beltWatchdog(a[1], a[2]);
  if (cmd == "belt-sigterm") return need(2), beltSigterm(argv[0], a[1], a[2]);
  if (cmd == "belt-hold") return need(1), beltHold(a[1]);
  if (cmd == "buttons") return need(2), buttons(a[1], a[2]);
  std::fprintf(stderr, "bodynav_hil: unknown test '%s'\n", cmd.c_str());
  return 2;
}
