#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "args.h"
#include "bodynav/hal/board.h"
#include "commands.h"
#include "replay/replay.h"
#include "sim/plan.h"
#include "sim/sim_board.h"
#include "sim/walker.h"
#include "tuning_file.h"

namespace fs = std::filesystem;

namespace bodynav::app {

namespace {

Status prepareOutDir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return makeError(dir + ": cannot create output folder: " + ec.message());
  const fs::path probe = fs::path(dir) / ".bodynav-write-test";
  {
    std::ofstream f(probe);
    if (!f || !(f << "x") || !f.flush()) return makeError(dir + ": output folder is not writable");
  }
  fs::remove(probe, ec);
  return {};
}

struct SimBoard {
  hal::Board board;
  hal::sim::SimState* st = nullptr;
};

// Loads the board file (default: the shipped sim board) and points its simulation at a world.
Result<SimBoard> openSimBoard(const Args& a, const std::string& world, uint64_t seed,
                              const std::string& route) {
  auto path = findShipped("board", a.get("board", "sim"));
  if (!path) return path.error();
  auto board = hal::Registry::instance().loadBoard(path.value());
  if (!board) return board.error();
  SimBoard sb{std::move(board).value(), nullptr};
  sb.st = hal::sim::simState(sb.board);
  if (!sb.st) return makeError(path.value() + ": not a simulated board (no sim devices)");
  sb.st->settings.world = world;
  sb.st->settings.seed = seed;
  sb.st->settings.route = route;
  if (auto s = sb.board.openAll(); !s) return s.error();
  return sb;
}

const char* kWalkHelp =
    "usage: bodynav sim walk --world NAME [--route NAME] --seed N --out DIR\n"
    "                        [--board FILE] [--max-seconds S] [--quiet]\n"
    "Walks a simulated person along a route of a world and records what the unit's cameras see:\n"
    "  DIR/<camera>/NNNNNN.png   frames (8-bit grey), one folder per camera\n"
    "  DIR/poses.csv             frame, time and ground-truth pose (x_m, y_m, yaw_deg)\n"
    "  DIR/dataset.yaml          cameras and rate (the replay backend reads the folder back)\n"
    "  DIR/rig_truth.yaml        the drawn rig, GROUND TRUTH (the navigator never reads it)\n"
    "  DIR/plan.png              the floor plan with the walked path\n"
    "The route defaults to the world's first. --board defaults to the shipped sim board.\n";

}  // namespace

int cmdSimWalk(int argc, char** argv, int first) {
  auto args =
      Args::parse(argc, argv, first, {"world", "route", "seed", "out", "board", "max-seconds"},
                  {"help", "quiet"});
  if (!args) return fail(args.message());
  const Args& a = args.value();
  if (a.has("help")) {
    std::fputs(kWalkHelp, stdout);
    return 0;
  }
  if (!a.has("world") || !a.has("seed") || !a.has("out"))
    return fail("sim walk needs --world, --seed and --out (see --help)");
  auto seed = parseInteger("--seed", a.get("seed"), 0, 1'000'000'000);
  if (!seed) return fail(seed.message());
  double max_s = 1e9;
  if (a.has("max-seconds")) {
    auto m = parseNumber("--max-seconds", a.get("max-seconds"), 0.1, 1e6);
    if (!m) return fail(m.message());
    max_s = m.value();
  }
  const std::string out = a.get("out");
  if (auto s = prepareOutDir(out); !s) return fail(s.message());

  auto sbr = openSimBoard(a, a.get("world"), static_cast<uint64_t>(seed.value()), a.get("route"));
  if (!sbr) return fail(sbr.message());
  SimBoard& sb = sbr.value();
  auto& ss = *sb.st->session;
  for (const auto& m : ss.missingPhotos())
    std::fprintf(stderr, "bodynav: note: photo %s not installed, using a procedural texture\n",
                 m.c_str());

  std::vector<hal::CameraInfo> infos;
  for (size_t c = 0; c < sb.board.cameras->cameraCount(); ++c)
    infos.push_back(sb.board.cameras->info(c));
  const double rate = sb.st->rate_hz;
  auto writer = hal::replay::DatasetWriter::create(out, infos, rate,
                                                   "bodynav sim walk --world " + ss.world().name +
                                                       " --route " + ss.route().name + " --seed " +
                                                       std::to_string(seed.value()),
                                                   true);
  if (!writer) return fail(writer.message());
  if (auto s = sim::writeRigTruth((fs::path(out) / "rig_truth.yaml").string(), ss.trueRig(),
                                  ss.nominalRig(), static_cast<uint64_t>(seed.value()));
      !s)
    return fail(s.message());

  auto* clock = dynamic_cast<hal::SimClock*>(sb.board.clock.get());
  sim::Walker walker(ss.route(), sim::WalkerParams{}, static_cast<uint64_t>(seed.value()));
  const double dt = 1.0 / rate;
  const bool tty = isatty(STDERR_FILENO) && !a.has("quiet");
  hal::FrameSet fs_;
  std::vector<double> render_ms;
  sim::PlanPath walked;
  walked.label = "start";
  uint64_t frame = 0;
  double last_print = -1e9;
  while (true) {
    const auto& ws = frame == 0 ? walker.state() : walker.step(dt);
    ss.pose = ws.pose;
    ss.yaw_rate_rad_s = ws.yaw_rate_rad_s;
    const auto t0 = std::chrono::steady_clock::now();
    if (auto s = sb.board.cameras->capture(fs_); !s) return fail(s.message());
    render_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    hal::replay::PoseRecord rec;
    rec.has_pose = true;
    rec.x_m = ws.pose.x_m;
    rec.y_m = ws.pose.y_m;
    rec.yaw_deg = ws.pose.yaw_rad * 180.0 / M_PI;
    if (auto s = writer->write(fs_, rec); !s) return fail(s.message());
    walked.points.push_back({ws.pose.x_m, ws.pose.y_m});
    ++frame;
    const bool end = ws.done || ws.t_s >= max_s;
    if (!a.has("quiet") && (end || (tty ? frame % 5 == 0 : ws.t_s - last_print >= 10.0))) {
      last_print = ws.t_s;
      std::fprintf(
          stderr, "%swalk %s/%s: %6.1f s  %6.1f / %.1f m  frame %5llu  render %.1f ms/set%s",
          tty ? "\r" : "", ss.world().name.c_str(), ss.route().name.c_str(), ws.t_s,
          ss.route().kind == sim::Route::Kind::Spin ? 0.0 : ws.distance_m, ss.route().length(),
          static_cast<unsigned long long>(frame), render_ms.back(), tty ? "   " : "\n");
    }
    if (end) break;
    clock->advanceNs(static_cast<int64_t>(dt * 1e9));
  }
  if (tty) std::fputc('\n', stderr);
  if (auto s = writer->finish(); !s) return fail(s.message());

  std::vector<sim::PlanMarker> places;
  for (const auto& p : ss.world().places) places.push_back({p.at, p.name});
  if (auto s = sim::drawPlan(ss.world(), {walked}, places, (fs::path(out) / "plan.png").string());
      !s)
    return fail(s.message());
  std::vector<double> sorted = render_ms;
  std::sort(sorted.begin(), sorted.end());
  const double med = sorted[sorted.size() / 2];
  std::printf(
      "wrote %llu frame sets (%zu cameras) to %s: %.1f m walked in %.1f s; render median %.1f ms "
      "per set\n",
      static_cast<unsigned long long>(frame), infos.size(), out.c_str(), walker.walkedLength(),
      walker.state().t_s, med);
  std::printf("plan: %s/plan.png  ground truth: %s/poses.csv, %s/rig_truth.yaml\n", out.c_str(),
              out.c_str(), out.c_str());
  sb.board.closeAll();
  return 0;
}

int cmdSimRender(int argc, char** argv, int first) {
  auto args = Args::parse(argc, argv, first, {"world", "at", "out", "seed", "board"}, {"help"});
  if (!args) return fail(args.message());
  const Args& a = args.value();
  if (a.has("help")) {
    std::fputs(
        "usage: bodynav sim render --world NAME --at X,Y,YAW_DEG --out DIR [--seed N] [--board "
        "FILE]\n"
        "Renders one frame set of the simulated rig standing at (X, Y) metres facing YAW_DEG\n"
        "(counter-clockwise from the world's +x): DIR/<camera>.png for each camera, and\n"
        "DIR/mosaic.png with all of them side by side.\n",
        stdout);
    return 0;
  }
  if (!a.has("world") || !a.has("at") || !a.has("out"))
    return fail("sim render needs --world, --at and --out (see --help)");
  double x, y, yaw;
  char tail;
  if (std::sscanf(a.get("at").c_str(), "%lf,%lf,%lf%c", &x, &y, &yaw, &tail) != 3)
    return fail("--at: '" + a.get("at") + "' is not X,Y,YAW_DEG");
  auto seed = parseInteger("--seed", a.get("seed", "1"), 0, 1'000'000'000);
  if (!seed) return fail(seed.message());
  const std::string out = a.get("out");
  if (auto s = prepareOutDir(out); !s) return fail(s.message());
  auto sbr = openSimBoard(a, a.get("world"), static_cast<uint64_t>(seed.value()), "");
  if (!sbr) return fail(sbr.message());
  SimBoard& sb = sbr.value();
  sb.st->session->pose = {x, y, yaw * M_PI / 180.0, 0.0};
  hal::FrameSet set;
  if (auto s = sb.board.cameras->capture(set); !s) return fail(s.message());
  int mw = 0, mh = 0;
  for (const auto& f : set.frames) {
    mw += f.width;
    mh = std::max(mh, f.height);
  }
  // All cameras side by side, left to right in board order, for a quick look.
  cv::Mat mosaic(mh, mw, CV_8UC1, cv::Scalar(0));
  int x0 = 0;
  for (size_t c = 0; c < set.frames.size(); ++c) {
    const auto& f = set.frames[c];
    cv::Mat img(f.height, f.width, CV_8UC1, const_cast<uint8_t*>(f.data),
                static_cast<size_t>(f.stride_bytes));
    img.copyTo(mosaic(cv::Rect(x0, 0, f.width, f.height)));
    x0 += f.width;
    const std::string p = (fs::path(out) / (sb.board.cameras->info(c).name + ".png")).string();
    if (!cv::imwrite(p, img)) return fail(p + ": cannot write");
    std::printf("%s\n", p.c_str());
  }
  const std::string mp = (fs::path(out) / "mosaic.png").string();
  if (!cv::imwrite(mp, mosaic)) return fail(mp + ": cannot write");
  std::printf("%s\n", mp.c_str());
  return 0;
}

int cmdCheck(int argc, char** argv, int first) {
  auto args = Args::parse(argc, argv, first, {"board", "config"}, {"help"});
  if (!args) return fail(args.message());
  const Args& a = args.value();
  if (a.has("help") || (!a.has("board") && !a.has("config"))) {
    std::fputs(
        "usage: bodynav check [--board FILE] [--config FILE]\n"
        "Validates a board file and/or a tuning file and reports the first error.\n",
        a.has("help") ? stdout : stderr);
    return a.has("help") ? 0 : 1;
  }
  if (a.has("board")) {
    auto path = findShipped("board", a.get("board"));
    if (!path) return fail(path.message());
    auto b = hal::Registry::instance().loadBoard(path.value());
    if (!b) return fail(b.message());
    std::printf("%s: board '%s' OK: %zu cameras, %zu motors, %zu buttons\n", path->c_str(),
                b->name.c_str(), b->cameras ? b->cameras->cameraCount() : 0,
                b->belt ? b->belt->motorCount() : 0, b->buttons ? b->buttons->buttonCount() : 0);
  }
  if (a.has("config")) {
    auto path = findShipped("config", a.get("config"));
    if (!path) return fail(path.message());
    auto t = loadTuning(path.value());
    if (!t) return fail(t.message());
    std::printf("%s: tuning OK\n", path->c_str());
  }
  return 0;
}

}  // namespace bodynav::app
