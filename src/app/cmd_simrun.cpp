// bodynav sim run: the whole closed loop on the simulated board — rig training (turning in place),
// a recording walk along the world's route, then a guided walk by a simulated person who follows
// nothing but the belt — and a report measured against ground truth.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "args.h"
#include "bodynav/hal/board.h"
#include "commands.h"
#include "core/guidance.h"
#include "core/place_graph.h"
#include "core/rig_training.h"
#include "sim/person.h"
#include "sim/plan.h"
#include "sim/sim_board.h"
#include "sim/walker.h"
#include "tuning_file.h"

namespace fs = std::filesystem;

namespace bodynav::app {

namespace {

int fail(const std::string& m) {
  std::fprintf(stderr, "bodynav: %s\n", m.c_str());
  return 1;
}

struct Stats {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  double pct(double p) const {
    if (v.empty()) return 0;
    std::vector<double> s = v;
    std::sort(s.begin(), s.end());
    return s[std::min(s.size() - 1, static_cast<size_t>(p * (s.size() - 1) + 0.5))];
  }
  double max() const { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }
  std::string json() const {
    char b[200];
    std::snprintf(b, sizeof b, "{\"median\": %.3f, \"p95\": %.3f, \"max\": %.3f, \"count\": %zu}",
                  pct(0.5), pct(0.95), max(), v.size());
    return b;
  }
};

struct TruePose {
  double x, y, yaw_deg;
};

const char* kHelp =
    "usage: bodynav sim run --world NAME --scenario homing|replay|point-to-point --seed N --out "
    "DIR\n"
    "                       [--board FILE] [--config FILE] [--quiet]\n"
    "Runs the closed loop on the simulated board: rig training (turning in place twice), a\n"
    "recording walk along the world's first route, then a guided walk by a simulated person who\n"
    "follows only the belt. Writes DIR/report.json and DIR/run.png (plan, taught route, guided\n"
    "path, nodes, cue arrows).\n";

}  // namespace

int cmdSimRun(int argc, char** argv, int first) {
  auto args =
      Args::parse(argc, argv, first, {"world", "scenario", "seed", "out", "board", "config"},
                  {"help", "quiet"});
  if (!args) return fail(args.message());
  const Args& a = args.value();
  if (a.has("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (!a.has("world") || !a.has("seed") || !a.has("out") || !a.has("scenario"))
    return fail("sim run needs --world, --scenario, --seed and --out (see --help)");
  const std::string scenario = a.get("scenario");
  if (scenario != "homing" && scenario != "replay" && scenario != "point-to-point")
    return fail("--scenario: '" + scenario + "' is not one of: homing, replay, point-to-point");
  auto seedr = parseInteger("--seed", a.get("seed"), 0, 1'000'000'000);
  if (!seedr) return fail(seedr.message());
  const uint64_t seed = static_cast<uint64_t>(seedr.value());
  const bool quiet = a.has("quiet");
  const std::string out = a.get("out");
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) return fail(out + ": cannot create output folder: " + ec.message());
  auto cfg = findShipped("config", a.get("config", "default"));
  if (!cfg) return fail(cfg.message());
  auto tuning_r = loadTuning(cfg.value());
  if (!tuning_r) return fail(tuning_r.message());
  const core::Tuning tuning = tuning_r.value();

  auto bpath = findShipped("board", a.get("board", "sim"));
  if (!bpath) return fail(bpath.message());
  auto board_r = hal::Registry::instance().loadBoard(bpath.value());
  if (!board_r) return fail(board_r.message());
  hal::Board board = std::move(board_r).value();
  auto* st = hal::sim::simState(board);
  if (!st) return fail(bpath.value() + ": not a simulated board");
  st->settings.world = a.get("world");
  st->settings.seed = seed;
  if (auto s = board.openAll(); !s) return fail(s.message());
  auto& ss = *st->session;
  const sim::World& world = ss.world();
  auto* clock = dynamic_cast<hal::SimClock*>(board.clock.get());
  const double rate = tuning.loop.rate_hz;
  const double dt = 1.0 / rate;
  const int64_t dt_ns = static_cast<int64_t>(1e9 / rate);
  const size_t ncam = board.cameras->cameraCount();

  auto extractor = core::makeExtractor(tuning.features.type, tuning.features.per_camera);
  core::FeatureSet obs(extractor->kind(), tuning.features.per_camera * ncam);
  hal::FrameSet frames;
  std::vector<double> ms_frame;
  auto captureAndExtract = [&](core::FeatureSet& into) -> Status {
    if (auto s = board.cameras->capture(frames); !s) return s;
    into.clear();
    for (size_t c = 0; c < frames.frames.size(); ++c) {
      const auto& f = frames.frames[c];
      extractor->extract(f.data, f.width, f.height, f.stride_bytes, static_cast<uint8_t>(c), into);
    }
    return {};
  };
  const auto wall0 = std::chrono::steady_clock::now();

  // 1. Rig training: turn in place twice at the world's spin point.
  const sim::Route* spin = nullptr;
  const sim::Route* route = nullptr;
  for (const auto& r : world.routes) {
    if (r.kind == sim::Route::Kind::Spin && !spin) spin = &r;
    if (r.kind == sim::Route::Kind::Path && !route) route = &r;
  }
  if (!spin || !route)
    return fail("world '" + world.name + "' needs a spin route and a path route");
  std::vector<core::CameraBearing> init;
  for (size_t c = 0; c < ncam; ++c) {
    core::CameraBearing b;
    b.width = board.cameras->info(c).width;
    b.height = board.cameras->info(c).height;
    init.push_back(b);
  }
  core::TrainingParams tp;
  tp.turns = spin->turns;
  tp.ratio = static_cast<float>(tuning.features.ratio);
  core::RigTrainer trainer(init, tp);
  auto train_extractor =
      core::makeExtractor(tuning.features.type, std::min<size_t>(150, tuning.features.per_camera));
  core::FeatureSet tfs(train_extractor->kind(), 150 * ncam);
  {
    sim::Walker w(*spin, sim::WalkerParams{}, seed);
    double t = 0;
    for (bool first_frame = true;; first_frame = false) {
      const auto& ws = first_frame ? w.state() : w.step(dt);
      ss.pose = ws.pose;
      ss.yaw_rate_rad_s = ws.yaw_rate_rad_s;
      if (auto s = board.cameras->capture(frames); !s) return fail(s.message());
      tfs.clear();
      for (size_t c = 0; c < frames.frames.size(); ++c) {
        const auto& f = frames.frames[c];
        train_extractor->extract(f.data, f.width, f.height, f.stride_bytes, static_cast<uint8_t>(c),
                                 tfs);
      }
      trainer.add(tfs, t);
      t += dt;
      clock->advanceNs(dt_ns);
      if (ws.done) break;
    }
  }
  auto rig_r = trainer.train();
  if (!rig_r) return fail(rig_r.message());
  const core::RigModel rig = rig_r.value();
  if (!quiet)
    std::fprintf(
        stderr, "sim run %s/%s seed %llu: rig trained (antisymmetry %.2f deg, circular %.2f deg)\n",
        world.name.c_str(), scenario.c_str(), static_cast<unsigned long long>(seed),
        rig.antisymmetry_error_deg, rig.circular_error_deg);

  // 2. Recording walk; the MARK button is pressed at each named place the route passes.
  core::PlaceGraph graph(tuning, extractor->kind());
  std::vector<TruePose> node_pose;
  std::vector<sim::Vec2> taught;
  double taught_time = 0;
  std::vector<std::string> marked;
  {
    sim::Walker w(*route, sim::WalkerParams{}, seed + 1000);
    for (bool first_frame = true;; first_frame = false) {
      const auto& ws = first_frame ? w.state() : w.step(dt);
      ss.pose = ws.pose;
      ss.yaw_rate_rad_s = ws.yaw_rate_rad_s;
      const auto t0 = std::chrono::steady_clock::now();
      if (auto s = captureAndExtract(obs); !s) return fail(s.message());
      const auto step = graph.observe(obs, ws.t_s, rig);
      ms_frame.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      if (step.created)
        node_pose.push_back({ws.pose.x_m, ws.pose.y_m, ws.pose.yaw_rad * 180 / M_PI});
      for (const auto& p : world.places)
        if (std::hypot(p.at.x - ws.pose.x_m, p.at.y - ws.pose.y_m) < 1.2 &&
            std::find(marked.begin(), marked.end(), p.name) == marked.end() && graph.size() > 2) {
          graph.mark(p.name);
          marked.push_back(p.name);
        }
      taught.push_back({ws.pose.x_m, ws.pose.y_m});
      clock->advanceNs(dt_ns);
      if (ws.done) {
        taught_time = ws.t_s;
        break;
      }
    }
  }
  const double taught_len = route->length();
  if (graph.size() < 2) return fail("recording made fewer than 2 nodes");
  if (!quiet)
    std::fprintf(stderr, "  recorded %zu nodes over %.0f m in %.0f s; %zu places marked\n",
                 graph.size(), taught_len, taught_time, marked.size());

  // 3. Scenario: start pose and goal node.
  uint32_t start_node = graph.last(), goal = 0;
  sim::BodyPose start{route->points.back().x, route->points.back().y,
                      node_pose.back().yaw_deg * M_PI / 180, 0};
  if (scenario == "replay") {
    start_node = 0;
    goal = graph.last();
    start = {route->points.front().x, route->points.front().y,
             node_pose.front().yaw_deg * M_PI / 180, 0};
  } else if (scenario == "point-to-point") {
    // The marked place nearest the middle of the recording.
    goal = graph.size() / 2;
    size_t best = SIZE_MAX;
    for (const auto& n : graph.nodes())
      if (!n.mark.empty()) {
        const size_t d = static_cast<size_t>(
            std::abs(static_cast<long>(n.id) - static_cast<long>(graph.size() / 2)));
        if (d < best) best = d, goal = n.id;
      }
  }
  const TruePose goal_pose = node_pose[goal];

  // 4. Guided walk.
  core::Guide guide(graph, rig, tuning);
  guide.start(start_node, goal);
  sim::Person person(world, start, sim::PersonParams{}, seed + 2000);
  std::vector<double> belt_az;
  for (size_t m = 0; m < board.belt->motorCount(); ++m)
    belt_az.push_back(board.belt->motorAzimuthDeg(m));
  std::vector<float> intensity;
  std::vector<sim::Vec2> guided{{start.x_m, start.y_m}};
  struct Arrow {
    sim::Vec2 at;
    double world_deg;
  };
  std::vector<Arrow> arrows;
  Stats rot_err, guide_err;
  size_t node_ok = 0, frames_n = 0, deadline_misses = 0;
  bool arrived = false;
  double t = 0;
  const double t_limit = 3.0 * taught_time;
  core::CueKind last_kind = core::CueKind::None;
  int last_motor_key = -1;
  while (t <= t_limit) {
    ss.pose = person.pose();
    ss.yaw_rate_rad_s = person.yawRate();
    const auto t0 = std::chrono::steady_clock::now();
    if (auto s = captureAndExtract(obs); !s) return fail(s.message());
    const core::GuideStep gs = guide.step(obs, dt);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ms_frame.push_back(ms);
    if (ms > 1000.0 / rate) ++deadline_misses;
    ++frames_n;
    const auto& p = person.pose();
    const double yaw_deg = p.yaw_rad * 180 / M_PI;
    // Ground truth: nearest node by creation position.
    uint32_t nearest = 0;
    double nd = 1e18;
    for (uint32_t i = 0; i < node_pose.size(); ++i) {
      const double d = std::hypot(node_pose[i].x - p.x_m, node_pose[i].y - p.y_m);
      if (d < nd) nd = d, nearest = i;
    }
    if (gs.node != core::kNoNode && (gs.node == nearest || graph.edge(gs.node, nearest))) ++node_ok;
    if (gs.node != core::kNoNode && gs.gamma_valid &&
        std::hypot(node_pose[gs.node].x - p.x_m, node_pose[gs.node].y - p.y_m) < 1.5)
      rot_err.add(std::fabs(core::wrapDeg(gs.gamma_deg - (yaw_deg - node_pose[gs.node].yaw_deg))));
    if ((gs.cue.kind == core::CueKind::Go || gs.cue.kind == core::CueKind::TurnAround) &&
        gs.next != core::kNoNode) {
      const auto& np = node_pose[gs.next];
      const double true_bearing =
          core::wrapDeg(std::atan2(np.y - p.y_m, np.x - p.x_m) * 180 / M_PI - yaw_deg);
      if (std::hypot(np.x - p.x_m, np.y - p.y_m) > 0.5)
        guide_err.add(std::fabs(core::wrapDeg(gs.cue.direction_body_deg - true_bearing)));
      if (frames_n % 40 == 0)
        arrows.push_back({{p.x_m, p.y_m}, yaw_deg + gs.cue.direction_body_deg});
    }
    // Cue → belt and audio (only on change), and what the person feels.
    sim::Felt felt;
    if (gs.cue.kind == core::CueKind::Go || gs.cue.kind == core::CueKind::TurnAround) {
      core::directionToMotors(gs.cue.direction_body_deg, belt_az, gs.cue.strength, intensity);
      int key = 0;
      for (size_t m = 0; m < intensity.size(); ++m)
        key = key * 31 + static_cast<int>(intensity[m] * 10);
      if (key != last_motor_key || gs.cue.kind != last_kind) {
        (void)board.belt->allOff();
        for (size_t m = 0; m < intensity.size(); ++m)
          if (intensity[m] > 0) {
            hal::MotorPattern mp{
                intensity[m],
                static_cast<uint16_t>(gs.cue.kind == core::CueKind::TurnAround ? 3 : 2), 80, 60,
                1000};
            (void)board.belt->set(m, mp);
          }
        hal::AudioCue ac;
        ac.pan = static_cast<float>(-std::sin(gs.cue.direction_body_deg * M_PI / 180));
        ac.frequency_hz = std::fabs(gs.cue.direction_body_deg) < 90 ? 880.0f : 440.0f;
        (void)board.audio->play(ac);
        last_motor_key = key;
      }
      // The person reads the belt: the intensity-weighted direction of the active motors.
      double sx = 0, sy = 0;
      for (size_t m = 0; m < intensity.size(); ++m) {
        sx += intensity[m] * std::cos(belt_az[m] * M_PI / 180);
        sy += intensity[m] * std::sin(belt_az[m] * M_PI / 180);
      }
      felt.go = true;
      felt.direction_deg = std::atan2(sy, sx) * 180 / M_PI;
    } else if (gs.cue.kind != last_kind) {
      (void)board.belt->allOff();
      const bool arrive = gs.cue.kind == core::CueKind::Arrived;
      for (size_t m = 0; m < belt_az.size(); ++m)
        (void)board.belt->set(
            m, hal::MotorPattern{1.0f, static_cast<uint16_t>(arrive ? 3 : 1),
                                 static_cast<uint16_t>(arrive ? 300 : 150), 200, 2000});
      hal::AudioCue ac;
      ac.kind = hal::AudioCue::Kind::Word;
      ac.word = arrive ? "arrived" : "lost";
      (void)board.audio->play(ac);
      last_motor_key = -1;
    }
    if (gs.cue.kind == core::CueKind::Lost) felt.stop = felt.lost = true;
    last_kind = gs.cue.kind;
    person.feel(t, felt);
    if (gs.cue.kind == core::CueKind::Arrived) {
      arrived = true;
      break;
    }
    person.step(t, dt);
    guided.push_back({person.pose().x_m, person.pose().y_m});
    t += dt;
    clock->advanceNs(dt_ns);
  }
  const auto& pf = person.pose();
  const double final_dist = std::hypot(pf.x_m - goal_pose.x, pf.y_m - goal_pose.y);
  const bool success = arrived && final_dist <= 2.0 && t <= t_limit;
  Stats msf;
  for (double m : ms_frame) msf.add(m);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  // Report.
  const std::string rp = (fs::path(out) / "report.json").string();
  {
    std::ofstream f(rp);
    char b[512];
    std::snprintf(b, sizeof b,
                  "{\"world\": \"%s\", \"scenario\": \"%s\", \"seed\": %llu, \"success\": %s, "
                  "\"final_distance_m\": %.3f, \"path_length_m\": %.3f, \"taught_length_m\": %.3f, "
                  "\"duration_s\": %.2f,\n",
                  world.name.c_str(), scenario.c_str(), static_cast<unsigned long long>(seed),
                  success ? "true" : "false", final_dist, person.walked(), taught_len, t);
    f << b;
    f << " \"rotation_error_deg\": " << rot_err.json() << ",\n";
    f << " \"guidance_error_deg\": " << guide_err.json() << ",\n";
    std::snprintf(
        b, sizeof b,
        " \"node_accuracy\": %.4f, \"nodes\": %zu, \"frames\": %zu, \"deadline_misses\": %zu,\n"
        " \"ms_per_frame\": {\"median\": %.2f, \"p95\": %.2f},\n"
        " \"rig\": {\"antisymmetry_error_deg\": %.3f, \"circular_error_deg\": %.3f},\n"
        " \"arrived\": %s, \"wall_time_s\": %.1f}\n",
        frames_n ? static_cast<double>(node_ok) / frames_n : 0.0, graph.size(), frames_n,
        deadline_misses, msf.pct(0.5), msf.pct(0.95), rig.antisymmetry_error_deg,
        rig.circular_error_deg, arrived ? "true" : "false", wall_s);
    f << b;
    if (!f.flush()) return fail(rp + ": write failed");
  }
  // Picture: plan, taught route (blue), guided path (red), nodes, cue arrows.
  std::vector<sim::PlanPath> paths;
  sim::PlanPath tp_path;
  tp_path.points = taught;
  tp_path.r = 40, tp_path.g = 90, tp_path.b = 220;
  tp_path.label = "taught";
  sim::PlanPath gp;
  gp.points = guided;
  gp.label = "guided";
  paths.push_back(tp_path);
  paths.push_back(gp);
  for (const auto& ar : arrows) {
    sim::PlanPath ap;
    ap.points = {ar.at,
                 {ar.at.x + 1.5 * std::cos(ar.world_deg * M_PI / 180),
                  ar.at.y + 1.5 * std::sin(ar.world_deg * M_PI / 180)}};
    ap.r = 20, ap.g = 160, ap.b = 40;
    ap.thickness = 2;
    paths.push_back(ap);
  }
  std::vector<sim::PlanMarker> markers;
  for (size_t i = 0; i < node_pose.size(); ++i)
    markers.push_back({{node_pose[i].x, node_pose[i].y}, i == goal ? "goal" : "", 120, 120, 120});
  if (auto s = sim::drawPlan(world, paths, markers, (fs::path(out) / "run.png").string()); !s)
    return fail(s.message());
  std::printf(
      "%s %s seed %llu: %s, %.1f m from goal, walked %.0f m (taught %.0f m) in %.0f s; "
      "rotation error median %.1f deg, node accuracy %.0f %%; report %s\n",
      world.name.c_str(), scenario.c_str(), static_cast<unsigned long long>(seed),
      success ? "SUCCESS" : "FAILED", final_dist, person.walked(), taught_len, t, rot_err.pct(0.5),
      frames_n ? 100.0 * node_ok / frames_n : 0.0, rp.c_str());
  return 0;
}

}  // namespace bodynav::app
