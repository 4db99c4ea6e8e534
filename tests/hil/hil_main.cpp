// Hardware tests of the v4l2 and gpiod backends against the kernel's own test drivers (vivid,
// gpio-sim). They run inside the emulated machine that tests/hil/run-vm.sh boots; anywhere else
// the device they need is missing and they exit 77 (skipped).
//
//   bodynav_hil v4l2-format DEV | v4l2-stream DEV | v4l2-rig DEV0 DEV1
//   bodynav_hil v4l2-removal DEV PLATFORM_DEVICE   (e.g. vivid.0: unbound and bound again)
//   bodynav_hil v4l2-by-path LINK PLATFORM_DEVICE  (a /dev/v4l/by-path link to the device's node)
//   bodynav_hil belt CHIP SIM_DIR | belt-sigterm CHIP SIM_DIR | belt-watchdog CHIP SIM_DIR
//   bodynav_hil belt-stuck CHIP SIM_DIR            (negative control of the trace check)
//   bodynav_hil buttons CHIP SIM_DIR               (SIM_DIR: gpio-sim's sysfs folder of the bank)
//   bodynav_hil gpio-trace-start CHIP | gpio-trace-check CHIP [went-on]
//                                       (around another program: were its lines left low?)
//
// After a program releases a line, gpio-sim shows the line's pull, not what was driven; the checks
// after an exit or a close read the kernel's gpio trace events instead (tracefs, mounted by
// vm-init.sh), which keep the last level each line was set to.
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <iterator>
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

// A camera named in the board file by its stable link, as a real unit names its USB cameras by
// port: /dev/v4l/by-path/... made by udev's 60-persistent-v4l.rules. (Both vivid instances hang
// off the one platform device vivid.0 with index 0, so the link names one of their nodes.)
int v4l2ByPath(const std::string& link, const std::string& pdev) {
  if (!exists("/sys/bus/platform/drivers/vivid/" + pdev)) return kSkip;
  struct stat st {};
  const bool is_link = ::lstat(link.c_str(), &st) == 0 && S_ISLNK(st.st_mode);
  CHECK(is_link, "%s is not a link (did udev make /dev/v4l/by-path?)", link.c_str());
  if (!is_link) return done("v4l2-by-path");
  char real[PATH_MAX];
  const std::string node = ::realpath(link.c_str(), real) ? real : "";
  // The node the link names must be the platform device's: /sys/class/video4linux/videoN/device.
  char dev[PATH_MAX];
  const std::string name = node.substr(node.rfind('/') + 1);
  const std::string owner =
      ::realpath(("/sys/class/video4linux/" + name + "/device").c_str(), dev) ? dev : "";
  std::printf("%s -> %s (device %s)\n", link.c_str(), node.c_str(), owner.c_str());
  CHECK(owner.size() > pdev.size() && owner.substr(owner.size() - pdev.size() - 1) == "/" + pdev,
        "%s belongs to %s, not %s", node.c_str(), owner.c_str(), pdev.c_str());
  auto board = loadBoard(camYaml({link}, "yuyv"));
  auto* rig = dynamic_cast<hal::v4l2::V4l2Rig*>(board.cameras.get());
  auto s = rig->open();
  CHECK(s, "open: %s", s.message().c_str());
  if (!s) return done("v4l2-by-path");
  CHECK(rig->camera(0).resolvedPath() == node, "opened %s, the link names %s",
        rig->camera(0).resolvedPath().c_str(), node.c_str());
  hal::FrameSet fs;
  int got = 0;
  for (int i = 0; i < 5; ++i) {
    s = rig->capture(fs);
    CHECK(s, "capture %d: %s", i, s.message().c_str());
    if (!s) break;
    ++got;
  }
  if (got == 5) {
    CHECK(fs.frames[0].width == 640 && fs.frames[0].height == 480, "size %dx%d", fs.frames[0].width,
          fs.frames[0].height);
    CHECK(spreadOf(fs.frames[0]) > 100, "grey spread %.0f", spreadOf(fs.frames[0]));
    std::printf("opened through the link as %s: %d frames 640x480, spread %.0f\n",
                rig->camera(0).resolvedPath().c_str(), got, spreadOf(fs.frames[0]));
  }
  rig->close();
  return done("v4l2-by-path");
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

// What a program last drove on each line, from the kernel's gpio trace events. gpio-sim's sysfs
// `value` shows what a holder drives only while the line is held: once a process releases a line
// (on exit, or by closing it) gpio-sim reports the line's pull (pull-down: 0), so a belt left on
// and released would read 0 as well. The trace (tracefs events/gpio/gpio_value, "GPIO set VALUE"
// with the global GPIO number, and gpio_direction) keeps every level set through gpiolib in
// order, and outlives the process: the last level set on a line is the level it was left at.
struct GpioRange {
  unsigned base = 0, count = 0;
  std::string how;  // where the base came from, for the log
};

std::string readText(const std::string& p) {
  std::ifstream f(p);
  std::string s((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  return s;
}

// The chip's global GPIO numbers: from debugfs's gpio summary ("gpiochip0: GPIOs 1016-1023, ..."),
// checked against the sysfs class device of the chip's parent (.../gpio/gpiochipBASE/base) where
// that is unambiguous. Both must agree where both are there.
bool gpioRange(const std::string& chip, GpioRange& r, std::string& why) {
  bool from_debugfs = false;
  {
    std::ifstream f("/sys/kernel/debug/gpio");
    std::string line;
    while (std::getline(f, line)) {
      unsigned a = 0, b = 0;
      if (line.rfind(chip + ": ", 0) == 0 &&
          std::sscanf(line.c_str() + chip.size(), ": GPIOs %u-%u", &a, &b) == 2 && b >= a) {
        r = {a, b - a + 1, "debugfs"};
        from_debugfs = true;
        break;
      }
    }
  }
  // /sys/bus/gpio/devices/CHIP -> /sys/devices/.../PARENT/CHIP; the old sysfs interface names its
  // device after the base: PARENT/gpio/gpiochipBASE.
  char real[PATH_MAX];
  int candidates = 0;
  GpioRange s;
  if (::realpath(("/sys/bus/gpio/devices/" + chip).c_str(), real)) {
    const std::string parent = std::string(real).substr(0, std::string(real).rfind('/'));
    if (DIR* d = ::opendir((parent + "/gpio").c_str())) {
      while (dirent* e = ::readdir(d)) {
        if (std::strncmp(e->d_name, "gpiochip", 8) != 0) continue;
        const std::string dir = parent + "/gpio/" + e->d_name;
        s = {static_cast<unsigned>(std::atoi(readText(dir + "/base").c_str())),
             static_cast<unsigned>(std::atoi(readText(dir + "/ngpio").c_str())), "sysfs"};
        ++candidates;
      }
      ::closedir(d);
    }
  }
  if (candidates == 1 && from_debugfs && (s.base != r.base || s.count != r.count)) {
    why = chip + ": debugfs says GPIOs " + std::to_string(r.base) + "+" + std::to_string(r.count) +
          ", sysfs " + std::to_string(s.base) + "+" + std::to_string(s.count);
    return false;
  }
  if (candidates == 1 && from_debugfs) r.how = "debugfs and sysfs agree";
  if (candidates == 1 && !from_debugfs) r = s;
  if (candidates != 1 && !from_debugfs) {
    why = "cannot tell the GPIO numbers of " + chip +
          " (no /sys/kernel/debug/gpio entry: is debugfs mounted? no unique sysfs gpiochip)";
    return false;
  }
  return true;
}

std::string traceDir() {
  for (const char* d : {"/sys/kernel/tracing", "/sys/kernel/debug/tracing"})
    if (exists(std::string(d) + "/events/gpio/gpio_value/enable")) return d;
  return "";
}

// Clears the trace and records the gpio events of the range's lines from now on.
bool gpioTraceStart(const GpioRange& r, std::string& why) {
  const std::string t = traceDir();
  if (t.empty()) {
    why = "no gpio trace events (tracefs not mounted at /sys/kernel/tracing?)";
    return false;
  }
  const std::string in_range =
      "gpio >= " + std::to_string(r.base) + " && gpio < " + std::to_string(r.base + r.count);
  const bool ok = writeFile(t + "/tracing_on", "0") && writeFile(t + "/trace_clock", "global") &&
                  writeFile(t + "/buffer_size_kb", "4096") &&
                  writeFile(t + "/events/gpio/gpio_value/filter", "get == 0 && " + in_range) &&
                  writeFile(t + "/events/gpio/gpio_direction/filter", in_range) &&
                  writeFile(t + "/events/gpio/gpio_value/enable", "1") &&
                  writeFile(t + "/events/gpio/gpio_direction/enable", "1") &&
                  writeFile(t + "/trace", "") && writeFile(t + "/tracing_on", "1");
  if (!ok) why = "cannot set up the gpio trace in " + t;
  return ok;
}

// One line's record in the trace.
struct LineTrace {
  int sets = 0, highs = 0;
  int last = -1;             // last level set, -1: none recorded
  bool input_after = false;  // turned into an input after its last set (not driven at all)
  std::string by;            // task and time of the last set
};

// Stops the trace and reads what was set on each line of the range since gpioTraceStart.
bool gpioTraceRead(const GpioRange& r, std::vector<LineTrace>& lines, std::string& note,
                   std::string& why) {
  const std::string t = traceDir();
  lines.assign(r.count, LineTrace{});
  if (t.empty() || !writeFile(t + "/tracing_on", "0")) {
    why = "no gpio trace to read";
    return false;
  }
  std::ifstream f(t + "/trace");
  std::string line;
  long events = 0, lost = 0;
  while (std::getline(f, line)) {
    if (line.find("LOST") != std::string::npos && line.find("EVENTS") != std::string::npos) ++lost;
    const size_t v = line.find(" gpio_value: "), d = line.find(" gpio_direction: ");
    if (v == std::string::npos && d == std::string::npos) continue;
    unsigned gpio = 0;
    char what[8] = {};
    int value = 0;
    const bool is_value = v != std::string::npos;
    const char* rest = line.c_str() + (is_value ? v + 13 : d + 17);
    if (std::sscanf(rest, "%u %7s %d", &gpio, what, &value) < 2) continue;
    if (gpio < r.base || gpio >= r.base + r.count) continue;
    LineTrace& lt = lines[gpio - r.base];
    ++events;
    if (is_value && std::strcmp(what, "set") == 0) {
      ++lt.sets;
      lt.highs += value != 0;
      lt.last = value != 0;
      lt.input_after = false;
      // "   TASK-PID   [CPU] FLAGS   TIMESTAMP: gpio_value: ..."
      std::string head = line.substr(0, v);
      head.erase(0, head.find_first_not_of(' '));
      std::string ts = head.substr(head.find_last_of(' ') + 1);
      if (!ts.empty() && ts.back() == ':') ts.pop_back();
      lt.by = head.substr(0, head.find(' ')) + " at " + ts + " s";
    } else if (!is_value && std::strcmp(what, "in") == 0) {
      lt.input_after = true;
    }
  }
  writeFile(t + "/events/gpio/gpio_value/enable", "0");
  writeFile(t + "/events/gpio/gpio_direction/enable", "0");
  note = std::to_string(events) + " trace events" +
         (lost ? ", " + std::to_string(lost) + " gaps (events lost)" : "");
  return true;
}

// What is wrong with each line at the end of a trace ("" where it was left low): lines that were
// never set are unknown (the check must see the program drive them), a line whose last set was
// high was released with its motor on, a line turned into an input was left undriven. With
// went_on, a line must also have been set high at some time (a test that turned every motor on).
std::vector<std::string> linesNotLeftLow(const GpioRange& r, const std::vector<LineTrace>& lines,
                                         bool went_on) {
  std::vector<std::string> out;
  for (size_t i = 0; i < lines.size(); ++i) {
    const LineTrace& l = lines[i];
    const std::string name =
        "line " + std::to_string(i) + " (gpio " + std::to_string(r.base + i) + ")";
    if (l.sets == 0)
      out.push_back(name + ": no level set in the trace");
    else if (l.last != 0)
      out.push_back(name + ": last set to " + std::to_string(l.last) + " by " + l.by +
                    ", released while on");
    else if (l.input_after)
      out.push_back(name + ": made an input after its last set, left undriven");
    else if (went_on && l.highs == 0)
      out.push_back(name + ": never set high, so the trace proves nothing about it");
    else
      out.push_back("");
  }
  return out;
}

// Reads the trace, prints each line's record and returns how many lines were not left low.
int checkLeftLow(const GpioRange& r, bool went_on, const char* when,
                 std::vector<LineTrace>* record = nullptr) {
  std::vector<LineTrace> lines;
  std::string note, why;
  if (!gpioTraceRead(r, lines, note, why)) {
    std::printf("FAIL gpio trace: %s\n", why.c_str());
    return static_cast<int>(r.count);
  }
  const auto bad = linesNotLeftLow(r, lines, went_on);
  int n = 0;
  for (size_t i = 0; i < bad.size(); ++i) {
    if (bad[i].empty()) {
      std::printf("trace %s: line %zu (gpio %zu): %d sets, %d high, last set 0 by %s\n", when, i,
                  r.base + i, lines[i].sets, lines[i].highs, lines[i].by.c_str());
    } else {
      std::printf("trace %s: NOT LOW: %s\n", when, bad[i].c_str());
      ++n;
    }
  }
  std::printf("trace %s: %d of %u lines left low (%s)\n", when, static_cast<int>(r.count) - n,
              r.count, note.c_str());
  if (record) *record = lines;
  return n;
}

// Starts the trace for a test, or counts a failed check and says why.
bool startTrace(const std::string& chip, GpioRange& r) {
  std::string why;
  const bool ok = gpioRange(chip, r, why) && gpioTraceStart(r, why);
  CHECK(ok, "gpio trace: %s", why.c_str());
  if (ok)
    std::printf("gpio trace of %s: GPIOs %u-%u (%s)\n", chip.c_str(), r.base, r.base + r.count - 1,
                r.how.c_str());
  return ok;
}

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
  GpioRange tr;
  const bool traced = startTrace(chip, tr);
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
  // (Released lines read their pull-down here, whatever was driven: the trace says what was.)
  for (int i = 0; i < 8; ++i) CHECK(lines.value(i) == 0, "line %d high after close", i);
  if (traced) CHECK(checkLeftLow(tr, false, "after close") == 0, "lines not left low");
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
  GpioRange tr;
  const bool traced = startTrace(chip, tr);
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
  if (traced) CHECK(checkLeftLow(tr, false, "after close") == 0, "lines not left low");
  return done("belt-watchdog");
}

volatile sig_atomic_t g_stop = 0;

// The child for belt-sigterm: every motor on until SIGTERM, then the same shutdown as `bodynav
// run`. With leave-on (the negative control, belt-stuck) it exits at SIGTERM without turning the
// motors off: the kernel releases the lines while they are driven high.
int beltHold(const std::string& chip, bool leave_on) {
  std::signal(SIGTERM, [](int) { g_stop = 1; });
  auto board = loadBoard(beltYaml(chip, "  watchdog_ms: 0\n"));
  if (!board.openAll()) return 2;
  for (size_t m = 0; m < 8; ++m) (void)board.belt->set(m, hal::MotorPattern{1.0f, 0, 0, 0, 0});
  while (!g_stop) usleep(1000);
  if (leave_on) _exit(0);
  board.closeAll();
  return 0;
}

// Starts the belt-hold child with the trace on, waits until it holds every line high, sends
// SIGTERM and waits for it to exit. Returns the number of belt lines the trace shows not left low
// (-1 when the trace could not be read), and prints each line's record.
int sigtermChild(const std::string& self, const std::string& chip, const std::string& sim,
                 bool leave_on, int& sysfs_high, std::vector<LineTrace>* record = nullptr) {
  SimLines lines(sim, 8);
  GpioRange tr;
  if (!startTrace(chip, tr)) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/proc/self/exe", self.c_str(), "belt-hold", chip.c_str(),
          leave_on ? "leave-on" : nullptr, nullptr);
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
  sysfs_high = 0;
  std::string shown;
  for (int i = 0; i < 8; ++i) {
    sysfs_high += lines.value(i) != 0;
    shown += " " + std::to_string(lines.value(i));
  }
  std::printf("gpio-sim sysfs values after the child exited:%s\n", shown.c_str());
  return checkLeftLow(tr, true, "after SIGTERM", record);
}

int beltSigterm(const std::string& self, const std::string& chip, const std::string& sim) {
  if (!exists(sim + "/sim_gpio0")) return kSkip;
  int sysfs_high = 0;
  const int bad = sigtermChild(self, chip, sim, false, sysfs_high);
  CHECK(sysfs_high == 0, "%d lines read high in sysfs after SIGTERM", sysfs_high);
  CHECK(bad == 0, "%d belt lines not left low after SIGTERM (trace)", bad);
  return done("belt-sigterm");
}

// Negative control of the trace check: a child that releases its lines with every motor on. The
// sysfs values read 0 (the pull of a released line) and cannot tell; the trace check must name
// all 8 lines as left on, or it could not catch the fault it is there for.
int beltStuck(const std::string& self, const std::string& chip, const std::string& sim) {
  if (!exists(sim + "/sim_gpio0")) return kSkip;
  int sysfs_high = 0;
  std::vector<LineTrace> record;
  const int bad = sigtermChild(self, chip, sim, true, sysfs_high, &record);
  // Each line must be named for the right reason: released while set high (not, say, missing
  // from an empty trace).
  const auto left_on = std::count_if(record.begin(), record.end(),
                                     [](const LineTrace& l) { return l.sets > 0 && l.last == 1; });
  std::printf(
      "negative control: sysfs shows %d of 8 lines high after the exit, the trace check names %d "
      "of 8 as not left low, %d of them released while set high\n",
      sysfs_high, bad, static_cast<int>(left_on));
  CHECK(bad == 8 && left_on == 8, "the trace check found %d of 8 lines left on, wants 8",
        static_cast<int>(left_on));
  if (bad == 8 && left_on == 8)
    std::printf("negative control: the trace check detects every motor left on\n");
  return done("belt-stuck");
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

// For vm-init.sh around `bodynav run`: start the trace of a chip's lines, then check that every
// line was last set low.
int gpioTraceStartCmd(const std::string& chip) {
  if (!exists("/sys/bus/gpio/devices/" + chip)) return kSkip;
  GpioRange r;
  return startTrace(chip, r) ? 0 : 1;
}

int gpioTraceCheckCmd(const std::string& chip, bool went_on) {
  if (!exists("/sys/bus/gpio/devices/" + chip)) return kSkip;
  GpioRange r;
  std::string why;
  if (!gpioRange(chip, r, why)) {
    std::printf("FAIL gpio trace: %s\n", why.c_str());
    return 1;
  }
  return checkLeftLow(r, went_on, ("of " + chip).c_str()) == 0 ? 0 : 1;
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
  if (cmd == "v4l2-by-path") return need(2), v4l2ByPath(a[1], a[2]);
  if (cmd == "libcamera-vimc") return libcameraVimc();
  if (cmd == "belt") return need(2), belt(a[1], a[2]);
  if (cmd == "belt-watchdog") return need(2), beltWatchdog(a[1], a[2]);
  if (cmd == "belt-sigterm") return need(2), beltSigterm(argv[0], a[1], a[2]);
  if (cmd == "belt-stuck") return need(2), beltStuck(argv[0], a[1], a[2]);
  if (cmd == "belt-hold") return need(1), beltHold(a[1], a.size() > 2 && a[2] == "leave-on");
  if (cmd == "buttons") return need(2), buttons(a[1], a[2]);
  if (cmd == "gpio-trace-start") return need(1), gpioTraceStartCmd(a[1]);
  if (cmd == "gpio-trace-check")
    return need(1), gpioTraceCheckCmd(a[1], a.size() > 2 && a[2] == "went-on");
  std::fprintf(stderr, "bodynav_hil: unknown test '%s'\n", cmd.c_str());
  return 2;
}
