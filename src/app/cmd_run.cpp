// bodynav run: the navigator's bounded-rate loop on a board — the device's main job.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>

#include "args.h"
#include "commands.h"
#include "control.h"
#include "navigator.h"
#include "rig_file.h"
#include "service.h"
#include "tuning_file.h"

namespace fs = std::filesystem;

namespace bodynav::app {

namespace {

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) {
  g_stop = 1;
}

const char* kRunHelp =
    "usage: bodynav run --board FILE [--config FILE] [--rig RIG.yaml] [--map FILE] [--seconds N]\n"
    "                   [--quiet] [--control SOCKET] [--stall-after-s N]\n"
    "Runs the navigator at the tuning's frame rate (default 10 Hz): capture → features → record "
    "or\n"
    "guide → belt and audio cues. Frames that come while it is busy are dropped, never queued, "
    "and\n"
    "counted as deadline misses. Buttons: record (start/stop recording), mark (mark a place), "
    "home\n"
    "(guide home; long press: the next marked place; press while guiding: stop). The rig model "
    "comes\n"
    "from --rig, or STORAGE/rig.yaml of the board's map_dir. Stops on SIGINT/SIGTERM, at the end "
    "of a\n"
    "recorded dataset, or after --seconds of the board's clock.\n"
    "The map (--map, default STORAGE/map.bnm) is loaded at start (its backup MAP.bak when it is\n"
    "corrupt), and saved when recording stops, when guidance starts or stops, and on exit; the\n"
    "map's own rig is used unless --rig is given.\n"
    "--control SOCKET (or $BODYNAV_CONTROL): listen for `bodynav ctl` requests there (mode 0660).\n"
    "Under systemd (Type=notify): READY=1 once the board is open, WATCHDOG=1 from the frame loop\n"
    "while frames keep being processed, STATUS= lines; log lines carry journal priorities.\n"
    "--stall-after-s N (test hook): stop processing frames after N s of the board's clock, as a\n"
    "hung loop would, so the watchdog pings stop; SIGTERM still ends it.\n";

}  // namespace

int cmdRun(int argc, char** argv, int first) {
  auto args = Args::parse(argc, argv, first,
                          {"board", "config", "rig", "map", "seconds", "control", "stall-after-s"},
                          {"help", "quiet"});
  if (!args) return fail(args.message());
  const Args& a = args.value();
  if (a.has("help")) {
    std::fputs(kRunHelp, stdout);
    return 0;
  }
  if (!a.has("board")) return fail("run needs --board (see --help)");
  double seconds = 1e18;
  if (a.has("seconds")) {
    auto s = parseNumber("--seconds", a.get("seconds"), 0.1, 1e9);
    if (!s) return fail(s.message());
    seconds = s.value();
  }
  double stall_after_s = -1;
  if (a.has("stall-after-s")) {
    auto s = parseNumber("--stall-after-s", a.get("stall-after-s"), 0, 1e9);
    if (!s) return fail(s.message());
    stall_after_s = s.value();
  }
  auto cfg = findShipped("config", a.get("config", "default"));
  if (!cfg) return fail(cfg.message());
  auto tuning = loadTuning(cfg.value());
  if (!tuning) return fail(tuning.message());
  auto bpath = findShipped("board", a.get("board"));
  if (!bpath) return fail(bpath.message());
  auto board_r = hal::Registry::instance().loadBoard(bpath.value());
  if (!board_r) return fail(board_r.message());
  hal::Board board = std::move(board_r).value();
  if (auto s = board.openAll(); !s) return fail(s.message());

  Navigator nav(board, tuning.value());
  std::string map_path = a.get("map");
  if (map_path.empty() && !board.map_dir.empty())
    map_path = (fs::path(board.map_dir) / "map.bnm").string();
  MapKeeper keeper(nav, map_path, a.has("quiet"));
  keeper.loadAtStart();
  std::string rig_path = a.get("rig");
  if (rig_path.empty() && !nav.rig().valid() && !board.map_dir.empty() &&
      fs::exists(fs::path(board.map_dir) / "rig.yaml"))
    rig_path = (fs::path(board.map_dir) / "rig.yaml").string();
  if (!rig_path.empty()) {
    auto rig = loadRigFile(rig_path);
    if (!rig) return fail(rig.message());
    if (rig->cameras.size() != board.cameras->cameraCount())
      return fail(rig_path + ": rig has " + std::to_string(rig->cameras.size()) +
                  " cameras, the board " + std::to_string(board.cameras->cameraCount()));
    nav.setRig(rig.value());
  }
  std::string control_path = a.get("control");
  if (control_path.empty())
    if (const char* env = std::getenv("BODYNAV_CONTROL")) control_path = env;
  std::unique_ptr<ControlServer> control;
  if (!control_path.empty()) {
    auto c = ControlServer::listen(control_path);
    if (!c) {
      board.closeAll();
      return fail(c.message());
    }
    control = std::move(c).value();
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  hal::Clock& clock = *board.clock;
  const int64_t period_ns = static_cast<int64_t>(1e9 / tuning->loop.rate_hz);
  const int64_t t_start = clock.nowNs();
  int64_t next = t_start;
  size_t misses = 0, frames = 0;
  Mode last_mode = nav.mode();
  int64_t last_status = t_start;
  const bool quiet = a.has("quiet");
  // The service side: ready once the board is open; watchdog pings only while frames keep coming.
  ServiceNotifier notifier;
  LoopHealth health(notifier.watchdogUs() * 1000, 3 * period_ns + 500'000'000LL, monotonicNs());
  notifier.ready("running on board " + bpath.value() + ", mode " + modeName(nav.mode()));
  if (!quiet && notifier.active())
    logLine(LogPriority::Info, "notifying the service manager (%s), watchdog %s",
            ServiceNotifier::backend(),
            notifier.watchdogUs() > 0
                ? (std::to_string(notifier.watchdogUs() / 1000) + " ms").c_str()
                : "off");
  bool stalled = false;
  while (!g_stop) {
    const int64_t now = clock.nowNs();
    if (static_cast<double>(now - t_start) * 1e-9 >= seconds) break;
    if (board.cameras->endOfStream()) break;
    if (stall_after_s >= 0 && static_cast<double>(now - t_start) * 1e-9 >= stall_after_s) {
      if (!stalled) logLine(LogPriority::Warning, "test hook: frame loop stalled");
      stalled = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    if (control)
      control->poll(
          [&](const ControlRequest& req) { return answerControl(nav, req, frames, misses); },
          monotonicNs());
    nav.handleButtons();
    if (nav.mode() != last_mode && !quiet) {
      logLine(LogPriority::Notice, "mode %s -> %s at %.1f s", modeName(last_mode),
              modeName(nav.mode()), static_cast<double>(now - t_start) * 1e-9);
    }
    if (nav.mode() != last_mode) {
      keeper.onModeChange(last_mode, nav.mode());
      last_mode = nav.mode();
    }
    auto r =
        nav.step(static_cast<double>(now - t_start) * 1e-9, static_cast<double>(period_ns) * 1e-9);
    if (!r) {
      nav.stop();
      board.closeAll();
      (void)keeper.saveIfChanged();
      return fail(r.message());
    }
    ++frames;
    const int64_t real_now = monotonicNs();
    health.frameDone(real_now);
    if (health.pingDue(real_now)) notifier.watchdog();
    next += period_ns;
    // Busy past the next slot: those frames are dropped (not queued) and counted.
    const int64_t after = clock.nowNs();
    if (after > next) {
      const int64_t late = (after - next) / period_ns + 1;
      misses += static_cast<size_t>(late);
      next += late * period_ns;
    }
    if (after - last_status >= 5'000'000'000LL) {
      last_status = after;
      if (!quiet)
        logLine(
            LogPriority::Info, "%.0f s, mode %s, %zu nodes, cue %d %.0f deg, %zu deadline misses",
            static_cast<double>(after - t_start) * 1e-9, modeName(nav.mode()), nav.graph().size(),
            static_cast<int>(nav.lastCue().kind), nav.lastCue().direction_body_deg, misses);
      notifier.status("mode " + std::string(modeName(nav.mode())) + ", " +
                      std::to_string(nav.graph().size()) + " nodes, " + std::to_string(misses) +
                      " deadline misses");
    }
    clock.sleepUntilNs(next);
  }
  const Mode final_mode = nav.mode();
  notifier.stopping(g_stop ? "stopping on a signal" : "stopping");
  control.reset();
  nav.stop();  // motors off
  board.closeAll();
  const Status saved = keeper.saveIfChanged();  // also after SIGTERM / SIGINT
  std::printf(
      "run: %zu frames in %.1f s, %zu deadline misses, %zu nodes, %zu marked, mode %s\n", frames,
      static_cast<double>(clock.nowNs() - t_start) * 1e-9, misses, nav.graph().size(),
      static_cast<size_t>(std::count_if(nav.graph().nodes().begin(), nav.graph().nodes().end(),
                                        [](const core::Node& n) { return !n.mark.empty(); })),
      modeName(final_mode));
  return saved ? 0 : 1;
}

}  // namespace bodynav::app
