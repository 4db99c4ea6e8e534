// bodynav sim run: the whole closed loop on the simulated board — rig training (turning in place),
// a recording walk along the world's route, then a guided walk by a simulated person who follows
// nothing but the belt — and a report measured against ground truth.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <mutex>
#include <random>
#include <thread>
#include "args.h"
#include "bodynav/hal/board.h"
#include "commands.h"
#include "core/resection.h"
#include "navigator.h"
#include "sim/person.h"
#include "sim/plan.h"
#include "sim/sim_board.h"
#include "sim/walker.h"
#include "tuning_file.h"

namespace fs = std::filesystem;

namespace bodynav::app {

namespace {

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

using core::TruePose;  // where each node was made (x, y, yaw_deg), also saved in the map

const char* kHelp =
    "usage: bodynav sim run --world NAME --scenario homing|replay|point-to-point --seed N --out "
    "DIR\n"
    "                       [--route NAME] [--starts N] [--board FILE] [--config FILE] [--quiet]\n"
    "Runs the closed loop on the simulated board: rig training (turning in place twice), a\n"
    "recording walk along the world's first route (or --route), then a guided walk by a simulated\n"
    "person who follows only the belt. Writes DIR/report.json, DIR/run.png (plan, taught route,\n"
    "guided path, nodes, cue arrows) and DIR/map.bnm (the recorded map with the nodes' true\n"
    "poses). Scenario relocalize: --starts N kidnapped starts (default 20) on the recorded map;\n"
    "reports the seconds until the estimated node is right. Scenario heading: --starts N views\n"
    "per node from random poses up to 3 m off its spot; reports each reactive-heading\n"
    "estimator's error against the true bearing to the spot. Scenario spot: --starts N views per\n"
    "node from random poses up to 3 m off its spot, in sight of it or behind a wall; reports how\n"
    "often the guide's test takes each for the node's spot, by distance. Scenario place:\n"
    "--starts N views per node from random poses up to 1.5 m off its spot, in sight of it;\n"
    "reports how often the filter's likelihood ranks the nearest node (or a neighbour of it)\n"
    "first in its window.\n";

}  // namespace

struct ScenarioSpec {
  std::string world, scenario, out, board = "sim", config = "default", route;
  size_t starts = 20;  // relocalize: kidnapped starts
  uint64_t seed = 1;
  bool quiet = true;
};

struct ScenarioReport {
  std::string json;
  bool success = false;
  double final_distance_m = 0, rot_median = 0, rot_p95 = 0, guide_median = 0, node_accuracy = 0;
  double antisym = 0, circular = 0, ms_median = 0, wall_s = 0, path_m = 0, taught_m = 0;
  size_t nodes = 0;
};

// What the simulated person feels: the belt's current patterns, read back from the sim belt.
sim::Felt readBelt(const hal::sim::SimState& st, const std::vector<double>& az) {
  sim::Felt f;
  size_t on = 0;
  double sx = 0, sy = 0;
  uint16_t pulses = 0;
  for (size_t m = 0; m < st.belt_now.size(); ++m) {
    const auto& p = st.belt_now[m];
    if (p.intensity <= 0) continue;
    ++on;
    pulses = p.pulses;
    sx += p.intensity * std::cos(az[m] * M_PI / 180);
    sy += p.intensity * std::sin(az[m] * M_PI / 180);
  }
  if (on == 0) return f;
  if (on == st.belt_now.size() && on > 2) {  // the whole belt: arrived (3 pulses) or lost (1)
    f.stop = true;
    f.lost = pulses == 1;
    return f;
  }
  f.go = true;
  f.direction_deg = std::atan2(sy, sx) * 180 / M_PI;
  return f;
}

Result<ScenarioReport> runScenario(const ScenarioSpec& spec) {
  const std::string& scenario = spec.scenario;
  const bool trace = std::getenv("BODYNAV_TRACE") != nullptr;  // per-frame lines on stderr
  if (scenario != "homing" && scenario != "replay" && scenario != "point-to-point" &&
      scenario != "relocalize" && scenario != "heading" && scenario != "spot" &&
      scenario != "place")
    return makeError("--scenario: '" + scenario +
                     "' is not one of: homing, replay, point-to-point, relocalize, heading, spot, "
                     "place");
  std::error_code ec;
  fs::create_directories(spec.out, ec);
  if (ec) return makeError(spec.out + ": cannot create output folder: " + ec.message());
  auto cfg = findShipped("config", spec.config);
  if (!cfg) return cfg.error();
  auto tuning_r = loadTuning(cfg.value());
  if (!tuning_r) return tuning_r.error();
  const core::Tuning tuning = tuning_r.value();
  auto bpath = findShipped("board", spec.board);
  if (!bpath) return bpath.error();
  auto board_r = hal::Registry::instance().loadBoard(bpath.value());
  if (!board_r) return board_r.error();
  hal::Board board = std::move(board_r).value();
  auto* st = hal::sim::simState(board);
  if (!st) return makeError(bpath.value() + ": not a simulated board");
  st->settings.world = spec.world;
  st->settings.seed = spec.seed;
  if (auto s = board.openAll(); !s) return s.error();
  auto& ss = *st->session;
  const sim::World& world = ss.world();
  auto* clock = dynamic_cast<hal::SimClock*>(board.clock.get());
  const double rate = tuning.loop.rate_hz;
  const double dt = 1.0 / rate;
  const int64_t dt_ns = static_cast<int64_t>(1e9 / rate);
  const uint64_t seed = spec.seed;
  const auto wall0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return static_cast<double>(clock->nowNs()) * 1e-9; };

  const sim::Route* spin = nullptr;
  const sim::Route* route = nullptr;
  for (const auto& r : world.routes) {
    if (r.kind == sim::Route::Kind::Spin && !spin) spin = &r;
    if (r.kind == sim::Route::Kind::Path && !route && (spec.route.empty() || r.name == spec.route))
      route = &r;
  }
  if (!spec.route.empty() && !route)
    return makeError("world '" + world.name + "' has no route '" + spec.route + "'");
  if (!spin || !route)
    return makeError("world '" + world.name + "' needs a spin route and a path route");

  Navigator nav(board, tuning);
  nav.setGuideDiagnostics(trace);
  Stats ms_frame;
  // 1. Rig training: turn in place twice at the world's spin point.
  nav.startTraining(spin->turns);
  {
    sim::Walker w(*spin, sim::WalkerParams{}, seed);
    for (bool first = true;; first = false) {
      const auto& ws = first ? w.state() : w.step(dt);
      ss.pose = ws.pose;
      ss.yaw_rate_rad_s = ws.yaw_rate_rad_s;
      auto r = nav.step(elapsed(), dt);
      if (!r) return r.error();
      clock->advanceNs(dt_ns);
      if (ws.done) break;
    }
  }
  if (auto s = nav.finishTraining(); !s) return s.error();
  const core::RigModel& rig = nav.rig();
  if (!spec.quiet)
    std::fprintf(
        stderr, "sim run %s/%s seed %llu: rig trained (antisymmetry %.2f deg, circular %.2f deg)\n",
        world.name.c_str(), scenario.c_str(), static_cast<unsigned long long>(seed),
        rig.antisymmetry_error_deg, rig.circular_error_deg);
  if (trace)
    for (size_t c = 0; c < rig.cameras.size() && c < ss.trueRig().size(); ++c) {
      // The learned bearing model against the rendered camera (pinhole), across the image.
      const auto& cb = rig.cameras[c];
      const auto& tc = ss.trueRig()[c];
      std::fprintf(stderr, "camera %zu: theta %.2f (true %.2f) k %.4f hfov %.1f | error at", c,
                   cb.theta_deg, tc.yaw_deg, cb.k_deg_per_px, tc.hfov_deg);
      for (int q = 0; q <= 8; ++q) {
        const double x = (q / 8.0) * tc.width;
        std::fprintf(stderr, " %.1f", core::wrapDeg(cb.bearingDeg(x) - tc.bearingDeg(x)));
      }
      std::fprintf(stderr, "\n");
    }

  // 2. Recording walk; the MARK button is pressed at each named place the route passes.
  if (auto s = nav.startRecording(); !s) return s.error();
  std::vector<TruePose> node_pose;
  std::vector<sim::Vec2> taught;
  double taught_time = 0;
  std::vector<std::string> marked;
  sim::BodyPose end_pose{};
  {
    sim::Walker w(*route, sim::WalkerParams{}, seed + 1000);
    size_t follows_dropped = 0;  // for the trace
    for (bool first = true;; first = false) {
      const auto& ws = first ? w.state() : w.step(dt);
      ss.pose = ws.pose;
      ss.yaw_rate_rad_s = ws.yaw_rate_rad_s;
      auto r = nav.step(elapsed(), dt);
      if (!r) return r.error();
      ms_frame.add(r->process_ms);
      if (r->record.created) {
        node_pose.push_back({ws.pose.x_m, ws.pose.y_m, ws.pose.yaw_rad * 180 / M_PI});
        if (trace)
          std::fprintf(stderr, "node %zu made at %.2f,%.2f yaw %.0f (t %.1f)\n",
                       node_pose.size() - 1, ws.pose.x_m, ws.pose.y_m, ws.pose.yaw_rad * 180 / M_PI,
                       elapsed());
      }
      if (trace)
        for (const auto& m : r->merges) {
          const std::string held =
              m.held_next_matches < 0
                  ? ""
                  : "; held, " + std::to_string(m.held_next_matches) + " matches with the next's";
          std::fprintf(stderr,
                       "  merge %u -> %u: gamma %.1f (true %.1f, walk %.1f), %d matches (%.0f "
                       "%% in a sector, %.0f %% in a half), parallax %.1f, %.1f m apart%s%s\n",
                       m.from, m.into, m.gamma_deg,
                       core::wrapDeg(node_pose[m.from].yaw_deg - node_pose[m.into].yaw_deg),
                       m.expected_deg, m.matches, 100 * m.sector_share, 100 * m.half_share,
                       m.parallax_deg,
                       std::hypot(node_pose[m.from].x - node_pose[m.into].x,
                                  node_pose[m.from].y - node_pose[m.into].y),
                       m.opening   ? "; opening"
                       : m.crossed ? "; linked where the walk crossed its way"
                       : m.linked  ? "; linked, not merged"
                                   : "",
                       held.c_str());
        }
      if (trace && r->record.created && nav.loopCloser()) {
        uint32_t held_from = 0, held_into = 0;
        if (nav.loopCloser()->heldFollow(held_from, held_into) && held_from + 1 == node_pose.size())
          std::fprintf(stderr, "  hold %u -> %u for the next node: %.1f m apart\n", held_from,
                       held_into,
                       std::hypot(node_pose[held_from].x - node_pose[held_into].x,
                                  node_pose[held_from].y - node_pose[held_into].y));
        if (nav.loopCloser()->followsUnconfirmed() > follows_dropped) {
          follows_dropped = nav.loopCloser()->followsUnconfirmed();
          std::fprintf(stderr, "  held follow dropped\n");
        }
        const core::FollowMiss& fm = nav.loopCloser()->lastMiss();
        if (fm.node != core::kNoNode && fm.node + 1 == node_pose.size()) {
          if (fm.candidate == core::kNoNode)
            std::fprintf(stderr, "  no follow for node %u: no candidate\n", fm.node);
          else
            std::fprintf(stderr,
                         "  no follow for node %u: best %u (%.1f m away), %d matches, gamma %.1f, "
                         "walk %.1f, %.0f %% in a sector: %s\n",
                         fm.node, fm.candidate,
                         std::hypot(node_pose[fm.node].x - node_pose[fm.candidate].x,
                                    node_pose[fm.node].y - node_pose[fm.candidate].y),
                         fm.matches, fm.gamma_deg, fm.expected_deg, 100 * fm.sector_share, fm.why);
        }
      }
      for (const auto& p : world.places)
        if (std::hypot(p.at.x - ws.pose.x_m, p.at.y - ws.pose.y_m) < 1.2 &&
            std::find(marked.begin(), marked.end(), p.name) == marked.end() &&
            nav.graph().size() > 2) {
          nav.mark(p.name);
          marked.push_back(p.name);
        }
      taught.push_back({ws.pose.x_m, ws.pose.y_m});
      clock->advanceNs(dt_ns);
      end_pose = ws.pose;
      if (ws.done) {
        taught_time = ws.t_s;
        break;
      }
    }
  }
  nav.stopRecording();
  const core::PlaceGraph& graph = nav.graph();
  if (graph.size() > node_pose.size()) {  // the end of the recording became a node
    node_pose.push_back({end_pose.x_m, end_pose.y_m, end_pose.yaw_rad * 180 / M_PI});
    if (trace)
      std::fprintf(stderr, "node %zu made at %.2f,%.2f yaw %.0f (the end)\n", node_pose.size() - 1,
                   end_pose.x_m, end_pose.y_m, end_pose.yaw_rad * 180 / M_PI);
  }
  // Loop closure against ground truth: a node is a true revisit when an older node (made at
  // least closure.exclude_s earlier) was made within 2 m of it; a merge is false when the two
  // nodes' true creation points are more than 3 m apart.
  size_t true_revisits = 0, revisits_merged = 0, false_merges = 0;
  for (uint32_t i = 0; i < node_pose.size() && i < graph.size(); ++i) {
    bool revisit = false;
    for (uint32_t j = 0; j < i && !revisit; ++j)
      revisit = graph.node(j).created_s < graph.node(i).created_s - tuning.closure.exclude_s &&
                std::hypot(node_pose[i].x - node_pose[j].x, node_pose[i].y - node_pose[j].y) < 2.0;
    const bool merged = !graph.node(i).active();
    if (revisit) ++true_revisits, revisits_merged += merged ? 1 : 0;
    if (merged) {
      const uint32_t into = graph.resolve(i);
      if (std::hypot(node_pose[i].x - node_pose[into].x, node_pose[i].y - node_pose[into].y) > 3.0)
        ++false_merges;
    }
  }
  char lc_json[560];
  std::snprintf(lc_json, sizeof lc_json,
                "{\"true_revisits\": %zu, \"merged\": %zu, \"false_merges\": %zu, "
                "\"merges\": %zu, \"nodes_before\": %zu, \"nodes_after\": %zu, "
                "\"vocabulary_words\": %zu, \"descriptors_indexed\": %zu, "
                "\"openings\": %zu, \"openings_unconfirmed\": %zu, "
                "\"follows_unconfirmed\": %zu}",
                true_revisits, revisits_merged, false_merges, graph.merges(), graph.size(),
                graph.activeCount(), nav.loopCloser() ? nav.loopCloser()->vocabulary().words() : 0,
                nav.loopCloser() ? nav.loopCloser()->vocabulary().indexed() : 0,
                nav.recordingClosure().openings, nav.recordingClosure().openings_unconfirmed,
                nav.recordingClosure().follows_unconfirmed);
  // The true nearest map node to a point (merged nodes are no longer in the map).
  auto nearestNode = [&](double x, double y) {
    uint32_t best = 0;
    double bd = 1e18;
    for (uint32_t i = 0; i < node_pose.size() && i < graph.size(); ++i) {
      if (!graph.node(i).active()) continue;
      const double d = std::hypot(node_pose[i].x - x, node_pose[i].y - y);
      if (d < bd) bd = d, best = i;
    }
    return best;
  };
  const double taught_len = route->length();
  if (graph.size() < 2) return makeError("recording made fewer than 2 nodes");
  // The recorded map, with where each node truly was (for `bodynav map plot` and checks).
  if (auto s = nav.saveMap((fs::path(spec.out) / "map.bnm").string(), node_pose,
                           spec.world.size() <= 200 ? spec.world : world.name);
      !s)
    return s.error();
  if (!spec.quiet)
    std::fprintf(stderr,
                 "  recorded %zu nodes over %.0f m in %.0f s; %zu places marked; loop closure %s\n",
                 graph.size(), taught_len, taught_time, marked.size(), lc_json);
  if (scenario == "relocalize") {
    // Kidnapped starts: the unit knows the map but not where it is; the person walks on along
    // the route from a random point. Measured: seconds until the estimate is right (the true
    // nearest node, a neighbour of it, or a copy of it: a node made within 2 m of it, the
    // distance that makes a true revisit, which loop closure left unmerged) and stays right;
    // "strict" leaves out the copies.
    Stats secs, ms_reloc;
    size_t within = 0, within_strict = 0, frames_r = 0, right_r = 0;
    const double window_s = 8.0;
    std::mt19937_64 rng(seed * 7919 + 17);
    for (size_t k = 0; k < spec.starts; ++k) {
      sim::Walker w(*route, sim::WalkerParams{}, seed + 3000 + k);
      const double t_start = std::uniform_real_distribution<double>(0.02, 0.98)(rng) *
                             std::max(0.0, taught_time - window_s - 1);
      while (w.state().t_s < t_start && !w.state().done) w.step(dt);
      if (auto s = nav.guideTo(0, core::kNoNode); !s) return s.error();
      long last_wrong = -1, last_wrong_strict = -1, frame = 0;
      for (; static_cast<double>(frame) * dt < window_s && !w.state().done; ++frame) {
        const auto& ws = w.step(dt);
        ss.pose = ws.pose;
        ss.yaw_rate_rad_s = ws.yaw_rate_rad_s;
        auto fr = nav.step(elapsed(), dt);
        if (!fr) return fr.error();
        ms_reloc.add(fr->process_ms);
        clock->advanceNs(dt_ns);
        const uint32_t nearest = nearestNode(ws.pose.x_m, ws.pose.y_m);
        const uint32_t est = fr->guide.node;
        const bool strict = est != core::kNoNode && (est == nearest || graph.edge(est, nearest));
        const bool right = strict || (est != core::kNoNode && est < node_pose.size() &&
                                      std::hypot(node_pose[est].x - node_pose[nearest].x,
                                                 node_pose[est].y - node_pose[nearest].y) < 2.0);
        if (!strict) last_wrong_strict = frame;
        if (trace)
          std::fprintf(stderr, "  reloc t %.1f pos %.2f,%.2f: node %u (true %u) conf %.2f%s\n",
                       static_cast<double>(frame) * dt, ws.pose.x_m, ws.pose.y_m, est, nearest,
                       fr->guide.confidence, right ? "" : " WRONG");
        ++frames_r;
        if (right)
          ++right_r;
        else
          last_wrong = frame;
      }
      // Frame k's estimate comes (k + 1)·dt after the start; right from the frame after the
      // last wrong one. Wrong on the last frame counts as never (the whole window).
      auto rightAfter = [&](long wrong) {
        return wrong + 1 >= frame ? window_s : static_cast<double>(wrong + 2) * dt;
      };
      const bool never = last_wrong + 1 >= frame;
      const double sec = rightAfter(last_wrong);
      secs.add(sec);
      if (!never && sec <= 3.0 + 1e-9) ++within;
      if (last_wrong_strict + 1 < frame && rightAfter(last_wrong_strict) <= 3.0 + 1e-9)
        ++within_strict;
      nav.stop();
      if (!spec.quiet)
        std::fprintf(stderr, "  start %zu at %.0f s of the route: right after %.1f s%s\n", k,
                     t_start, sec, never ? " (never)" : "");
    }
    ScenarioReport rep;
    rep.success = spec.starts > 0 && within * 100 >= 95 * spec.starts;
    rep.node_accuracy = frames_r ? static_cast<double>(right_r) / frames_r : 0.0;
    rep.nodes = graph.activeCount();
    rep.ms_median = ms_reloc.pct(0.5);
    rep.antisym = rig.antisymmetry_error_deg;
    rep.circular = rig.circular_error_deg;
    rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    char b[1200];
    std::snprintf(
        b, sizeof b,
        "{\"world\": \"%s\", \"scenario\": \"relocalize\", \"seed\": %llu, \"success\": %s,\n"
        " \"relocalize\": {\"starts\": %zu, \"within_3s\": %zu, \"within_3s_strict\": %zu, "
        "\"window_s\": %.1f, "
        "\"seconds\": %s},\n"
        " \"loop_closure\": %s,\n"
        " \"node_accuracy\": %.4f, \"nodes\": %zu, \"frames\": %zu,\n"
        " \"ms_per_frame\": {\"median\": %.2f, \"p95\": %.2f},\n"
        " \"rig\": {\"antisymmetry_error_deg\": %.3f, \"circular_error_deg\": %.3f},"
        " \"wall_time_s\": %.1f}\n",
        world.name.c_str(), static_cast<unsigned long long>(seed), rep.success ? "true" : "false",
        spec.starts, within, within_strict, window_s, secs.json().c_str(), lc_json,
        rep.node_accuracy, graph.activeCount(), frames_r, ms_reloc.pct(0.5), ms_reloc.pct(0.95),
        rig.antisymmetry_error_deg, rig.circular_error_deg, rep.wall_s);
    rep.json = b;
    const std::string rp = (fs::path(spec.out) / "report.json").string();
    std::ofstream f(rp);
    f << rep.json;
    if (!f.flush()) return makeError(rp + ": write failed");
    return rep;
  }

  // The open-loop probes (heading, spot, place): a pose `d0` to `d0 + span` metres off a node's
  // spot in a random direction, at least 0.25 m from any wall (and, with in_sight, in sight of
  // the spot); false after 50 tries.
  auto offSpot = [&world](sim::Vec2 spot, double d0, double span, bool in_sight,
                          std::mt19937_64& rng, sim::Vec2& p, double& d) {
    std::uniform_real_distribution<double> U(0, 1);
    for (int tries = 0; tries < 50; ++tries) {
      d = d0 + span * U(rng);
      const double a = 2 * M_PI * U(rng);
      p = {spot.x + d * std::cos(a), spot.y + d * std::sin(a)};
      if (sim::wallClearance(world, p) >= 0.25 &&
          (!in_sight || !sim::segmentHitsWall(world, spot, p)))
        return true;
    }
    return false;
  };
  // ... the view from a pose there, standing still.
  auto lookFrom = [&](sim::Vec2 p, double yaw_rad) {
    ss.pose = {p.x, p.y, yaw_rad, 0};
    ss.yaw_rate_rad_s = 0;
    return nav.observe();
  };
  // ... and its report: the rig's figures, and `body` after the probes' count.
  auto probeReport = [&](const char* name, size_t probes,
                         const std::string& body) -> Result<ScenarioReport> {
    ScenarioReport rep;
    rep.nodes = graph.activeCount();
    rep.antisym = rig.antisymmetry_error_deg;
    rep.circular = rig.circular_error_deg;
    rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    rep.json = "{\"world\": \"" + world.name + "\", \"scenario\": \"" + name +
               "\", \"seed\": " + std::to_string(seed) + ", \"probes\": " + std::to_string(probes) +
               body + "}\n";
    const std::string rp = (fs::path(spec.out) / "report.json").string();
    std::ofstream f(rp);
    f << rep.json;
    if (!f.flush()) return makeError(rp + ": write failed");
    return rep;
  };

  if (scenario == "heading") {
    // Open-loop probe of the reactive heading: from --starts random poses around each node's
    // true spot (0.3-3 m off, in sight of it, clear of walls, facing anywhere), the view is
    // matched with the node's as the guide matches it, and each heading estimator's direction
    // is compared with the true body-frame bearing to the spot. Bins by distance, and by
    // whether the spot is narrow (within 1 m of a wall: doors, corridors) or open.
    constexpr int kEst = 8;  // heading estimators, named below
    struct Bin {
      Stats err[kEst];
      size_t tries = 0, valid[kEst] = {0}, within45[kEst] = {0};
    };
    constexpr int kDist = 3;
    Bin bins[2][kDist];                   // [narrow][distance bin]
    Stats gamma_err, joint_gamma_err[2];  // the views' own rotation; the joint cone's
    std::mt19937_64 rng(seed * 6007 + 29);
    std::uniform_real_distribution<double> U(0, 1);
    std::vector<core::Match> matches, edge_matches;
    std::vector<core::EdgeLandmark> edge_lm[2];  // [the map's edge, the true one]
    size_t probes = 0;
    for (uint32_t i = 0; i < node_pose.size() && i < graph.size(); ++i) {
      if (!graph.node(i).active()) continue;
      const sim::Vec2 spot{node_pose[i].x, node_pose[i].y};
      const bool narrow = sim::wallClearance(world, spot) < 1.0;
      // Resection: the landmarks the node's view shares with a neighbour's (the next node the
      // walk made, else the first with a known frame rotation), triangulated along the edge as
      // the map has it and as it truly lies.
      edge_lm[0].clear(), edge_lm[1].clear();
      {
        const core::Edge* e = nullptr;
        for (const core::Edge& x : graph.node(i).edges)
          if (std::isfinite(x.frame_rotation_deg) && x.to < node_pose.size() &&
              (e == nullptr || x.to == i + 1))
            e = &x;
        if (e != nullptr) {
          const auto& a = node_pose[i];
          const auto& b = node_pose[e->to];
          core::matchFeatures(graph.node(i).features, graph.node(e->to).features,
                              static_cast<float>(tuning.features.ratio), edge_matches);
          core::triangulateEdge(rig, graph.node(i).features, graph.node(e->to).features,
                                edge_matches, e->departure_bearing_deg, e->frame_rotation_deg, 2.0,
                                20.0, edge_lm[0]);
          core::triangulateEdge(
              rig, graph.node(i).features, graph.node(e->to).features, edge_matches,
              core::wrapDeg(std::atan2(b.y - a.y, b.x - a.x) * 180 / M_PI - a.yaw_deg),
              core::wrapDeg(b.yaw_deg - a.yaw_deg), 2.0, 20.0, edge_lm[1]);
        }
      }
      for (size_t k = 0; k < spec.starts; ++k) {
        sim::Vec2 p{};
        double d = 0;
        if (!offSpot(spot, 0.3, 2.7, true, rng, p, d)) continue;
        const double yaw = 2 * M_PI * U(rng);
        auto obs = lookFrom(p, yaw);
        if (!obs) return obs.error();
        core::matchFeatures(*obs.value(), graph.node(i).features,
                            static_cast<float>(tuning.features.ratio), matches);
        const double truth =
            core::wrapDeg(std::atan2(spot.y - p.y, spot.x - p.x) * 180 / M_PI - yaw * 180 / M_PI);
        Bin& b = bins[narrow ? 1 : 0][std::min(kDist - 1, static_cast<int>(d))];
        ++b.tries, ++probes;
        // Estimators: the pairwise rule; the cone under the views' own rotation, under the true
        // one, and under the true one 3° off (a tracked rotation's typical error near a node:
        // the closed loop's median is 1.5-4°), each cone only where its agreed run is at most
        // guide.homing_max_arc_deg wide and (with guide.homing_agree_deg) the pairwise rule
        // agrees with it, as the guide takes it.
        double got[kEst] = {0}, cons[kEst] = {0}, arc[kEst] = {0};
        bool valid[kEst] = {false};
        double par = -1;  // the pairwise rule's median parallax
        if (static_cast<int>(matches.size()) >= tuning.guide.homing_min_matches) {
          const core::FeatureSet& then = graph.node(i).features;
          const double true_gamma = core::wrapDeg(yaw * 180 / M_PI - node_pose[i].yaw_deg);
          const double scale = tuning.guide.homing_cone_scale_deg;
          const core::Homing hs[kEst] = {
              core::homingDirection(rig, *obs.value(), then, matches),
              core::homingCone(rig, *obs.value(), then, matches, 45.0, scale),
              core::homingCone(rig, *obs.value(), then, matches, 45.0, scale, true_gamma),
              core::homingCone(rig, *obs.value(), then, matches, 45.0, scale,
                               true_gamma + (k % 2 ? 3.0 : -3.0))};
          par = hs[0].parallax_deg;
          // Resection, from the views' own rotation (as the guide would start from its tracked
          // one): the way to the node's spot, the origin of its frame.
          const core::Rotation own = core::relativeRotation(rig, *obs.value(), then, matches);
          core::Homing rs[2];
          for (int e = 0; e < 2 && own.valid; ++e) {
            const core::Resection q =
                core::resect(rig, *obs.value(), matches, edge_lm[e], own.gamma_deg);
            rs[e].valid = q.valid;
            rs[e].direction_deg = q.directionTo(0, 0);
            rs[e].consistency = 1.0;
            rs[e].arc_deg = 0;
          }
          // The cone under the rotation its landmarks agree on best, searched within 10° of the
          // views' own, and of the true one 3° off.
          const core::Homing js[2] = {
              own.valid ? core::homingConeJoint(rig, *obs.value(), then, matches, own.gamma_deg,
                                                10.0, 0.25, 45.0, scale)
                        : core::Homing{},
              core::homingConeJoint(rig, *obs.value(), then, matches,
                                    true_gamma + (k % 2 ? 3.0 : -3.0), 10.0, 0.25, 45.0, scale)};
          const bool pairwise_ok =
              hs[0].valid && hs[0].consistency >= tuning.guide.homing_min_consistency;
          for (int m = 0; m < kEst; ++m) {
            const core::Homing& h = m < 4 ? hs[m] : m < 6 ? rs[m - 4] : js[m - 6];
            got[m] = h.direction_deg, cons[m] = h.consistency, arc[m] = h.arc_deg;
            valid[m] = h.valid && h.consistency >= tuning.guide.homing_min_consistency &&
                       (m == 0 || h.arc_deg <= tuning.guide.homing_max_arc_deg);
            if (((m > 0 && m < 4) || m >= 6) && tuning.guide.homing_agree_deg > 0)
              valid[m] = valid[m] && pairwise_ok &&
                         std::fabs(core::wrapDeg(hs[m].direction_deg - hs[0].direction_deg)) <=
                             tuning.guide.homing_agree_deg;
            if (!valid[m]) continue;
            const double e = std::fabs(core::wrapDeg(got[m] - truth));
            ++b.valid[m];
            b.err[m].add(e);
            if (e <= 45) ++b.within45[m];
          }
          if (own.valid) gamma_err.add(std::fabs(core::wrapDeg(own.gamma_deg - true_gamma)));
          for (int e = 0; e < 2; ++e)
            if (js[e].valid)
              joint_gamma_err[e].add(std::fabs(core::wrapDeg(js[e].gamma_deg - true_gamma)));
        }
        if (trace)
          std::fprintf(
              stderr,
              "  probe node %u at %.2f,%.2f yaw %.0f: %.2f m off, %s, %zu matches, true "
              "%.0f, pairwise %.0f (%.2f %s), cone %.0f (%.2f %s), true-gamma cone %.0f "
              "(%.2f %s), 3-deg-off cone %.0f (%.2f %s), resection %.0f (%s), true-edge %.0f "
              "(%s); arcs %.0f %.0f %.0f; parallax %.1f; edge landmarks %zu %zu\n",
              i, p.x, p.y, yaw * 180 / M_PI, d, narrow ? "narrow" : "open", matches.size(), truth,
              got[0], cons[0], valid[0] ? "ok" : "no", got[1], cons[1], valid[1] ? "ok" : "no",
              got[2], cons[2], valid[2] ? "ok" : "no", got[3], cons[3], valid[3] ? "ok" : "no",
              got[4], valid[4] ? "ok" : "no", got[5], valid[5] ? "ok" : "no", arc[1], arc[2],
              arc[3], par, edge_lm[0].size(), edge_lm[1].size());
      }
    }
    std::string js;
    const char* names[kEst] = {"pairwise",        "cone",
                               "cone_true_gamma", "cone_gamma_3_off",
                               "resection",       "resection_true_edge",
                               "cone_joint",      "cone_joint_from_3_off"};
    const char* where[2] = {"open", "narrow"};
    const char* dist[kDist] = {"0-1", "1-2", "2-3"};
    for (int m = 0; m < kEst; ++m) {
      js += std::string(m ? ",\n " : " ") + "\"" + names[m] + "\": {";
      for (int w = 0; w < 2; ++w)
        for (int k = 0; k < kDist; ++k) {
          const Bin& b = bins[w][k];
          char e[260];
          std::snprintf(e, sizeof e,
                        "%s\"%s %s m\": {\"probes\": %zu, \"valid\": %zu, \"within_45\": %.3f, "
                        "\"error_deg\": %s}",
                        w + k ? ", " : "", where[w], dist[k], b.tries, b.valid[m],
                        b.valid[m] ? static_cast<double>(b.within45[m]) / b.valid[m] : 0.0,
                        b.err[m].json().c_str());
          js += e;
          if (!spec.quiet)
            std::fprintf(stderr,
                         "  %-8s %-6s %s m: %4zu probes, %4zu valid, median error %5.1f deg, "
                         "%3.0f %% within 45 deg\n",
                         names[m], where[w], dist[k], b.tries, b.valid[m], b.err[m].pct(0.5),
                         b.valid[m] ? 100.0 * b.within45[m] / b.valid[m] : 0.0);
        }
      js += "}";
    }
    if (!spec.quiet)
      std::fprintf(stderr,
                   "  rotation error: views' own median %.1f p95 %.1f deg; joint cone from them "
                   "%.1f / %.1f, from the true one 3 deg off %.1f / %.1f\n",
                   gamma_err.pct(0.5), gamma_err.pct(0.95), joint_gamma_err[0].pct(0.5),
                   joint_gamma_err[0].pct(0.95), joint_gamma_err[1].pct(0.5),
                   joint_gamma_err[1].pct(0.95));
    return probeReport("heading", probes,
                       ", \"gamma_error_deg\": " + gamma_err.json() +
                           ", \"joint_gamma_error_deg\": " + joint_gamma_err[0].json() +
                           ", \"joint_gamma_from_3_off_error_deg\": " + joint_gamma_err[1].json() +
                           ",\n" + js);
  }

  if (scenario == "place") {
    // Open-loop probe of the filter's likelihood: from --starts random poses 0-1.5 m round each
    // node's true spot (clear of walls, in sight of it, facing anywhere), the view is scored
    // against every node within filter.neighbourhood_hops of the true nearest node, as the
    // filter scores its window (no rotation check). Counted: how often the best-scoring node is
    // the nearest one, or it or a neighbour of it (what node accuracy counts), and, for
    // reference, how often a node of the window taken at random would be the latter. With
    // BODYNAV_TRACE=1, one line a scored node: its hops from the nearest, its distance, its
    // matches and Ψ, and its matches by distance (under 16, 24, 32, 40, 48, 64, and over).
    constexpr int kBins = 7;
    const float bin_top[kBins - 1] = {16, 24, 32, 40, 48, 64};
    std::mt19937_64 rng(seed * 7919 + 43);
    std::uniform_real_distribution<double> U(0, 1);
    std::vector<core::Match> matches;
    std::vector<std::pair<uint32_t, int>> window;
    size_t probes = 0, exact = 0, right = 0;
    double chance = 0;  // the share of each window's nodes that are right, summed over the probes
    for (uint32_t i = 0; i < node_pose.size() && i < graph.size(); ++i) {
      if (!graph.node(i).active()) continue;
      const sim::Vec2 spot{node_pose[i].x, node_pose[i].y};
      for (size_t k = 0; k < spec.starts; ++k) {
        sim::Vec2 p{};
        double d = 0;
        if (!offSpot(spot, 0, 1.5, true, rng, p, d)) continue;
        const double yaw = 2 * M_PI * U(rng);
        auto obs = lookFrom(p, yaw);
        if (!obs) return obs.error();
        const uint32_t nearest = nearestNode(p.x, p.y);
        graph.neighbours(nearest, tuning.filter.neighbourhood_hops, window);
        uint32_t best = core::kNoNode;
        double best_lik = -1;
        size_t scored = 0, right_here = 0;
        for (const auto& [j, hops] : window) {
          if (!graph.node(j).active()) continue;
          ++scored;
          if (hops <= 1) ++right_here;
          core::matchFeatures(*obs.value(), graph.node(j).features,
                              static_cast<float>(tuning.features.ratio), matches);
          const core::Similarity sim_j = core::similarity(matches, tuning.features.min_matches);
          const double m = std::isfinite(sim_j.psi) ? sim_j.matches : 0.0;
          const double lik = core::nodeLikelihood(m, sim_j.psi, tuning.filter);
          if (lik > best_lik) best_lik = lik, best = j;
          if (trace) {
            int by[kBins] = {};
            for (const core::Match& mt : matches) {
              int b = 0;
              while (b < kBins - 1 && mt.distance >= bin_top[b]) ++b;
              ++by[b];
            }
            std::fprintf(stderr,
                         "  place probe %zu near %u at %.2f,%.2f yaw %.0f: node %u hops %d %.2f m, "
                         "%d matches of %zu, psi %.1f, by distance %d %d %d %d %d %d %d\n",
                         probes, nearest, p.x, p.y, yaw * 180 / M_PI, j, hops,
                         std::hypot(node_pose[j].x - p.x, node_pose[j].y - p.y), sim_j.matches,
                         graph.node(j).features.size(), std::isfinite(sim_j.psi) ? sim_j.psi : -1.0,
                         by[0], by[1], by[2], by[3], by[4], by[5], by[6]);
          }
        }
        ++probes;
        if (scored) chance += static_cast<double>(right_here) / static_cast<double>(scored);
        if (best == nearest) ++exact;
        if (best != core::kNoNode && (best == nearest || graph.edge(best, nearest))) ++right;
      }
    }
    auto share = [&](size_t n) { return probes ? static_cast<double>(n) / probes : 0.0; };
    if (!spec.quiet)
      std::fprintf(stderr,
                   "  %zu probes: the best-scoring node is the nearest in %.1f %%, it or a "
                   "neighbour in %.1f %% (a node of the window at random: %.1f %%)\n",
                   probes, 100 * share(exact), 100 * share(right),
                   probes ? 100 * chance / probes : 0.0);
    char e[300];
    std::snprintf(e, sizeof e,
                  ", \"nearest\": %.4f, \"nearest_or_neighbour\": %.4f, "
                  "\"chance_nearest_or_neighbour\": %.4f",
                  share(exact), share(right), probes ? chance / probes : 0.0);
    return probeReport("place", probes, e);
  }

  if (scenario == "spot") {
    // Open-loop probe of "on the node's spot": from --starts random poses 0-3 m round each
    // node's true spot (clear of walls, facing anywhere, in sight of the spot or not: a person
    // held at a wall beside a door, or in the next room), the view is matched with the node's
    // as the guide matches it, and the guide's test for "on the spot" (a compared view whose
    // median parallax is within guide.arrive_parallax_deg) is counted by distance. The lead
    // back ends on it, and the arrival counts its frames.
    constexpr int kDist = 8;
    const double edges[kDist + 1] = {0, 0.5, 1, 1.5, 2, 3, 5, 8, 12};
    struct Bin {
      size_t tries = 0, compared = 0, on = 0;
      Stats par, p80, share;
    };
    Bin bins[2][kDist];  // [behind a wall][distance bin]
    std::mt19937_64 rng(seed * 7919 + 31);
    std::uniform_real_distribution<double> U(0, 1);
    std::vector<core::Match> matches;
    size_t probes = 0;
    for (uint32_t i = 0; i < node_pose.size() && i < graph.size(); ++i) {
      if (!graph.node(i).active()) continue;
      const sim::Vec2 spot{node_pose[i].x, node_pose[i].y};
      const core::FeatureSet& then = graph.node(i).features;
      // How much of the node's view its nearest neighbour's shares (the most of any neighbour).
      const double nb_share =
          graph.neighbourShare(i, static_cast<float>(tuning.features.ratio), matches);
      for (size_t k = 0; k < spec.starts; ++k) {
        sim::Vec2 p{};
        double d = 0;
        if (!offSpot(spot, 0, edges[kDist], false, rng, p, d)) continue;
        const bool wall = sim::segmentHitsWall(world, spot, p);
        const double yaw = 2 * M_PI * U(rng);
        auto obs = lookFrom(p, yaw);
        if (!obs) return obs.error();
        const double share = core::matchedShare(*obs.value(), then,
                                                static_cast<float>(tuning.features.ratio), matches);
        int bi = 0;
        while (bi + 1 < kDist && d >= edges[bi + 1]) ++bi;
        Bin& b = bins[wall ? 1 : 0][bi];
        ++b.tries, ++probes;
        b.share.add(share);
        core::Homing h;
        if (static_cast<int>(matches.size()) >= tuning.guide.homing_min_matches)
          h = core::homingDirection(rig, *obs.value(), then, matches);
        const bool compared = core::comparedView(h);
        const bool on = compared && h.parallax_deg <= tuning.guide.arrive_parallax_deg;
        if (compared) {
          ++b.compared;
          b.par.add(h.parallax_deg);
          b.p80.add(h.parallax_p80_deg);
        }
        if (on) ++b.on;
        if (trace)
          std::fprintf(stderr,
                       "  spot node %u at %.2f,%.2f yaw %.0f: %.2f m off, %s, %zu matches of %zu "
                       "(view %zu), landmarks %d, parallax %.2f p80 %.2f, on %s, sectors %d, "
                       "off axis %d at %.2f, neighbour share %.3f\n",
                       i, p.x, p.y, yaw * 180 / M_PI, d, wall ? "wall" : "sight", matches.size(),
                       then.size(), obs.value()->size(), h.landmarks,
                       compared ? h.parallax_deg : -1.0, compared ? h.parallax_p80_deg : -1.0,
                       on ? "yes" : "no", h.sectors, h.off_axis_landmarks, h.off_axis_parallax_deg,
                       nb_share);
      }
    }
    std::string js;
    const char* where[2] = {"sight", "wall"};
    for (int w = 0; w < 2; ++w)
      for (int k = 0; k < kDist; ++k) {
        const Bin& b = bins[w][k];
        char e[400];
        std::snprintf(e, sizeof e,
                      "%s\"%s %.1f-%.1f m\": {\"probes\": %zu, \"compared\": %zu, \"on_spot\": "
                      "%.3f, \"parallax_deg\": %s, \"parallax_p80_deg\": %s, \"match_share\": %s}",
                      w + k ? ",\n " : " ", where[w], edges[k], edges[k + 1], b.tries, b.compared,
                      b.tries ? static_cast<double>(b.on) / b.tries : 0.0, b.par.json().c_str(),
                      b.p80.json().c_str(), b.share.json().c_str());
        js += e;
        if (!spec.quiet)
          std::fprintf(stderr,
                       "  %-5s %.1f-%.1f m: %4zu probes, %4zu compared, %3.0f %% on the spot; "
                       "parallax median %5.1f, p80 median %5.1f deg; match share %.2f\n",
                       where[w], edges[k], edges[k + 1], b.tries, b.compared,
                       b.tries ? 100.0 * b.on / b.tries : 0.0, b.par.pct(0.5), b.p80.pct(0.5),
                       b.share.pct(0.5));
      }
    return probeReport(
        "spot", probes,
        ", \"gate_deg\": " + std::to_string(tuning.guide.arrive_parallax_deg) + ",\n" + js);
  }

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
    goal = static_cast<uint32_t>(graph.size() / 2);
    size_t best = SIZE_MAX;
    for (const auto& n : graph.nodes())
      if (!n.mark.empty()) {
        const size_t d = static_cast<size_t>(
            std::labs(static_cast<long>(n.id) - static_cast<long>(graph.size() / 2)));
        if (d < best) best = d, goal = n.id;
      }
  }
  const TruePose goal_pose = node_pose[goal];
  // The straight-line and taught distances the user would have to walk.
  double taught_to_goal = 0;
  {
    // Taught path length between the start node's and goal's creation points.
    auto idxNear = [&](const TruePose& p) {
      size_t bi = 0;
      double bd = 1e18;
      for (size_t i = 0; i < taught.size(); ++i) {
        const double d = std::hypot(taught[i].x - p.x, taught[i].y - p.y);
        if (d < bd) bd = d, bi = i;
      }
      return bi;
    };
    size_t a = scenario == "replay" ? 0 : taught.size() - 1, b = idxNear(goal_pose);
    if (scenario == "homing") b = 0;
    if (a > b) std::swap(a, b);
    for (size_t i = a + 1; i <= b; ++i)
      taught_to_goal += std::hypot(taught[i].x - taught[i - 1].x, taught[i].y - taught[i - 1].y);
  }
  const double time_limit =
      3.0 * taught_time * std::max(0.05, taught_to_goal / std::max(taught_len, 1e-9));

  // 4. Guided walk: the person feels only the belt.
  if (auto s = nav.guideTo(goal, start_node); !s) return s.error();
  if (trace)
    for (const auto& n : graph.nodes())
      for (const auto& e : n.edges)
        std::fprintf(stderr, "edge %u -> %u: departure %.0f (true %.0f), frame rotation %.1f\n",
                     n.id, e.to, e.departure_bearing_deg,
                     core::wrapDeg(std::atan2(node_pose[e.to].y - node_pose[n.id].y,
                                              node_pose[e.to].x - node_pose[n.id].x) *
                                       180 / M_PI -
                                   node_pose[n.id].yaw_deg),
                     e.frame_rotation_deg);
  sim::Person person(world, start, sim::PersonParams{}, seed + 2000);
  std::vector<double> belt_az;
  for (size_t m = 0; m < board.belt->motorCount(); ++m)
    belt_az.push_back(board.belt->motorAzimuthDeg(m));
  std::vector<sim::Vec2> guided{{start.x_m, start.y_m}};
  struct Arrow {
    sim::Vec2 at;
    double world_deg;
  };
  std::vector<Arrow> arrows;
  Stats rot_err, guide_err;
  size_t node_ok = 0, frames_n = 0, deadline_misses = 0;
  bool arrived = false;
  core::ArrivalRule arrived_by = core::ArrivalRule::None;
  double t = 0;
  // The nearest the person came to the goal (a run out of time close by is a missed arrival;
  // one far off never got there).
  double closest_m = std::numeric_limits<double>::infinity();
  // ... and the closest in sight of the goal (no wall, nor anything over 1.2 m, on the straight
  // line between): the next room through a wall is near and yet not there.
  double closest_seen_m = std::numeric_limits<double>::infinity();
  auto inSight = [&](const sim::BodyPose& p) {
    return !sim::segmentHitsWall(world, {p.x_m, p.y_m}, {goal_pose.x, goal_pose.y}, 1.2);
  };
  while (t <= time_limit) {
    ss.pose = person.pose();
    ss.yaw_rate_rad_s = person.yawRate();
    auto fr = nav.step(elapsed(), dt);
    if (!fr) return fr.error();
    const core::GuideStep& gs = fr->guide;
    ms_frame.add(fr->process_ms);
    if (fr->process_ms > 1000.0 / rate) ++deadline_misses;
    ++frames_n;
    const auto& p = person.pose();
    const double yaw_deg = p.yaw_rad * 180 / M_PI;
    const uint32_t nearest = nearestNode(p.x_m, p.y_m);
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
    if (trace)
      std::fprintf(
          stderr,
          "t %.1f pos %.2f,%.2f yaw %.0f | node %u (true %u) conf %.2f next %u gamma %.1f (true "
          "%.1f) src %d meas %.1f/%d vo %.1f dir %.0f kind %d goal %.1f m par %.1f lat %.1f av %d "
          "mv %.1f rt %d share %.2f bp "
          "%.1f/%.1f p80 %.1f np %.1f/%.1f nd %.1f %.2f fl %d %.2f %.0f %d rb %.0f %.0f ma %.1f wl "
          "%.2f %.2f ws %.1f gm %.2f aw %.1f %.1f gs %.2f\n",
          t, p.x_m, p.y_m, yaw_deg, gs.node, nearest, gs.confidence, gs.next, gs.gamma_deg,
          gs.node != core::kNoNode ? core::wrapDeg(yaw_deg - node_pose[gs.node].yaw_deg) : 0.0,
          gs.gamma_source, gs.meas_gamma_deg, gs.meas_votes, gs.turned_deg,
          gs.cue.direction_body_deg, static_cast<int>(gs.cue.kind),
          std::hypot(goal_pose.x - p.x_m, goal_pose.y - p.y_m), gs.goal_parallax_deg,
          gs.lateral_deg, gs.ahead_votes, gs.moved_deg,
          gs.retreat     ? 1
          : gs.sidestep  ? 2
          : gs.detour    ? 3
          : gs.approach  ? 4
          : gs.turn_spot ? 5
          : gs.held_way  ? 6
          : gs.backtrack ? 7
                         : 0,
          gs.moved_share, gs.retreat_parallax_deg, gs.retreat_parallax_p80_deg,
          gs.goal_parallax_p80_deg, gs.node_parallax_deg, gs.node_parallax_p80_deg,
          gs.node_heading_deg, gs.node_consistency, gs.flip_landmarks, gs.flip_consistency,
          gs.flip_bearing_deg, gs.flip_counted ? 1 : 0, gs.retreat_bearing_deg,
          gs.retreat_swing_deg, gs.meas_other_gamma_deg, gs.wall_left_m, gs.wall_right_m,
          gs.wall_steer_deg, gs.goal_mass, person.againstWallsS(), person.stoppedByWallsS(),
          gs.goal_share);
    if (trace && nav.guide())
      for (const auto& sc : nav.guide()->filter().lastScores())
        std::fprintf(
            stderr, "    node %u (%.1f m away): %d matches of %zu, psi %.1f, lik %.1f, agree %d\n",
            sc.node, std::hypot(node_pose[sc.node].x - p.x_m, node_pose[sc.node].y - p.y_m),
            sc.matches, nav.graph().node(sc.node).features.size(), sc.psi, sc.likelihood,
            sc.agreeing);
    if (trace && nav.guide()) {
      // The true nearest node's match count, beside the filter's window (is it in view?).
      std::vector<core::Match> tm;
      core::matchFeatures(nav.lastObservation(), nav.graph().node(nearest).features,
                          static_cast<float>(tuning.features.ratio), tm);
      std::fprintf(stderr, "    true node %u: %zu matches\n", nearest, tm.size());
    }
    person.feel(t, readBelt(*st, belt_az));
    if (gs.cue.kind == core::CueKind::Arrived) {
      arrived = true;
      arrived_by = gs.arrived_by;
      break;
    }
    person.step(t, dt);
    guided.push_back({person.pose().x_m, person.pose().y_m});
    const double to_goal_m =
        std::hypot(person.pose().x_m - goal_pose.x, person.pose().y_m - goal_pose.y);
    closest_m = std::min(closest_m, to_goal_m);
    if (to_goal_m < closest_seen_m && inSight(person.pose())) closest_seen_m = to_goal_m;
    t += dt;
    clock->advanceNs(dt_ns);
  }
  const auto& pf = person.pose();
  ScenarioReport rep;
  rep.final_distance_m = std::hypot(pf.x_m - goal_pose.x, pf.y_m - goal_pose.y);
  closest_m = std::min(closest_m, rep.final_distance_m);
  const bool final_seen = inSight(pf);
  if (final_seen) closest_seen_m = std::min(closest_seen_m, rep.final_distance_m);
  rep.success = arrived && rep.final_distance_m <= 2.0 && t <= time_limit;
  rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  rep.rot_median = rot_err.pct(0.5);
  rep.rot_p95 = rot_err.pct(0.95);
  rep.guide_median = guide_err.pct(0.5);
  rep.node_accuracy = frames_n ? static_cast<double>(node_ok) / frames_n : 0.0;
  rep.antisym = rig.antisymmetry_error_deg;
  rep.circular = rig.circular_error_deg;
  rep.ms_median = ms_frame.pct(0.5);
  rep.nodes = graph.size();
  rep.path_m = person.walked();
  rep.taught_m = taught_to_goal;
  {
    char b[1000];
    std::snprintf(b, sizeof b,
                  "{\"world\": \"%s\", \"scenario\": \"%s\", \"seed\": %llu, \"success\": %s, "
                  "\"final_distance_m\": %.3f, \"path_length_m\": %.3f, \"taught_length_m\": %.3f, "
                  "\"duration_s\": %.2f,\n",
                  world.name.c_str(), scenario.c_str(), static_cast<unsigned long long>(seed),
                  rep.success ? "true" : "false", rep.final_distance_m, person.walked(),
                  taught_to_goal, t);
    rep.json = b;
    rep.json += " \"rotation_error_deg\": " + rot_err.json() + ",\n";
    rep.json += " \"guidance_error_deg\": " + guide_err.json() + ",\n";
    rep.json += std::string(" \"loop_closure\": ") + lc_json + ",\n";
    std::snprintf(
        b, sizeof b,
        " \"node_accuracy\": %.4f, \"nodes\": %zu, \"frames\": %zu, \"deadline_misses\": %zu,\n"
        " \"ms_per_frame\": {\"median\": %.2f, \"p95\": %.2f},\n"
        " \"rig\": {\"antisymmetry_error_deg\": %.3f, \"circular_error_deg\": %.3f},\n"
        " \"arrived\": %s, \"arrived_by\": \"%s\", \"taught_route_m\": %.2f, \"taught_time_s\": "
        "%.2f, \"time_limit_s\": "
        "%.2f,"
        " \"closest_to_goal_m\": %.3f, \"closest_in_sight_m\": %.3f, \"final_in_sight\": %s,"
        " \"against_walls_s\": %.1f, \"stopped_by_walls_s\": %.1f,"
        " \"marked_places\": %zu, \"wall_time_s\": %.1f}\n",
        rep.node_accuracy, graph.activeCount(), frames_n, deadline_misses, ms_frame.pct(0.5),
        ms_frame.pct(0.95), rig.antisymmetry_error_deg, rig.circular_error_deg,
        arrived ? "true" : "false", core::arrivalRuleName(arrived_by), taught_len, taught_time,
        time_limit, closest_m, std::isfinite(closest_seen_m) ? closest_seen_m : -1.0,
        final_seen ? "true" : "false", person.againstWallsS(), person.stoppedByWallsS(),
        marked.size(), rep.wall_s);
    rep.json += b;
  }
  const std::string rp = (fs::path(spec.out) / "report.json").string();
  {
    std::ofstream f(rp);
    f << rep.json;
    if (!f.flush()) return makeError(rp + ": write failed");
  }
  // Picture: plan, taught route (blue), guided path (red), nodes, cue arrows (green).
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
    paths.push_back(ap);
  }
  std::vector<sim::PlanMarker> markers;
  for (size_t i = 0; i < node_pose.size(); ++i)
    if (i < graph.size() && graph.node(static_cast<uint32_t>(i)).active())
      markers.push_back({{node_pose[i].x, node_pose[i].y}, i == goal ? "goal" : "", 120, 120, 120});
  if (auto s = sim::drawPlan(world, paths, markers, (fs::path(spec.out) / "run.png").string()); !s)
    return s.error();
  return rep;
}

int cmdSimRun(int argc, char** argv, int first) {
  auto args = Args::parse(
      argc, argv, first, {"world", "scenario", "seed", "out", "board", "config", "route", "starts"},
      {"help", "quiet"});
  if (!args) return fail(args.message());
  const Args& a = args.value();
  if (a.has("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (!a.has("world") || !a.has("seed") || !a.has("out") || !a.has("scenario"))
    return fail("sim run needs --world, --scenario, --seed and --out (see --help)");
  auto seedr = parseInteger("--seed", a.get("seed"), 0, 1'000'000'000);
  if (!seedr) return fail(seedr.message());
  ScenarioSpec spec;
  spec.world = a.get("world");
  spec.scenario = a.get("scenario");
  spec.seed = static_cast<uint64_t>(seedr.value());
  spec.out = a.get("out");
  spec.board = a.get("board", "sim");
  spec.config = a.get("config", "default");
  spec.route = a.get("route");
  if (a.has("starts")) {
    auto n = parseInteger("--starts", a.get("starts"), 1, 1000);
    if (!n) return fail(n.message());
    spec.starts = static_cast<size_t>(n.value());
  }
  spec.quiet = a.has("quiet");
  auto rep = runScenario(spec);
  if (!rep) return fail(rep.message());
  if (spec.scenario == "heading" || spec.scenario == "spot" || spec.scenario == "place") {
    std::printf("%s %s seed %llu: %zu nodes probed; %.0f s; report %s/report.json\n",
                spec.world.c_str(), spec.scenario.c_str(),
                static_cast<unsigned long long>(spec.seed), rep->nodes, rep->wall_s,
                spec.out.c_str());
    return 0;
  }
  std::printf(
      "%s %s seed %llu: %s, %.1f m from goal, walked %.0f m (taught %.0f m); rotation error median "
      "%.1f deg, "
      "node accuracy %.0f %%; %.0f s; report %s/report.json, picture %s/run.png\n",
      spec.world.c_str(), spec.scenario.c_str(), static_cast<unsigned long long>(spec.seed),
      rep->success ? "SUCCESS" : "FAILED", rep->final_distance_m, rep->path_m, rep->taught_m,
      rep->rot_median, 100 * rep->node_accuracy, rep->wall_s, spec.out.c_str(), spec.out.c_str());
  return 0;
}

namespace {

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  size_t pos = 0;
  while (pos <= s.size()) {
    const size_t e = s.find(',', pos);
    const std::string part = s.substr(pos, e == std::string::npos ? std::string::npos : e - pos);
    if (!part.empty()) out.push_back(part);
    if (e == std::string::npos) break;
    pos = e + 1;
  }
  return out;
}

}  // namespace

int cmdSimBatch(int argc, char** argv, int first) {
  auto args = Args::parse(
      argc, argv, first,
      {"worlds", "scenarios", "seeds", "out", "board", "config", "jobs", "route"}, {"help"});
  if (!args) return fail(args.message());
  const Args& a = args.value();
  if (a.has("help") || !a.has("worlds") || !a.has("out")) {
    std::fputs(
        "usage: bodynav sim batch --worlds A,B --scenarios homing,replay,point-to-point --seeds "
        "1-10\n"
        "                         --out DIR [--jobs N] [--route NAME] [--board FILE] [--config "
        "FILE]\n"
        "Runs every world × scenario × seed (N at a time, default 2), writes "
        "DIR/<world>-<scenario>-<seed>/,\n"
        "prints a summary table and writes DIR/summary.json.\n",
        a.has("help") ? stdout : stderr);
    return a.has("help") ? 0 : 1;
  }
  const auto worlds = splitList(a.get("worlds"));
  const auto scenarios = splitList(a.get("scenarios", "homing,replay,point-to-point"));
  long s0 = 1, s1 = 3;
  {
    const std::string sr = a.get("seeds", "1-3");
    const auto dash = sr.find('-');
    auto x = parseInteger("--seeds", sr.substr(0, dash), 0, 1'000'000'000);
    if (!x) return fail(x.message());
    s0 = s1 = x.value();
    if (dash != std::string::npos) {
      auto y = parseInteger("--seeds", sr.substr(dash + 1), s0, 1'000'000'000);
      if (!y) return fail(y.message());
      s1 = y.value();
    }
  }
  auto jobs_r = parseInteger("--jobs", a.get("jobs", "2"), 1, 64);
  if (!jobs_r) return fail(jobs_r.message());
  std::vector<ScenarioSpec> specs;
  for (const auto& w : worlds)
    for (const auto& sc : scenarios)
      for (long s = s0; s <= s1; ++s) {
        ScenarioSpec sp;
        sp.world = w;
        sp.scenario = sc;
        sp.seed = static_cast<uint64_t>(s);
        sp.out = (fs::path(a.get("out")) / (w + "-" + sc + "-" + std::to_string(s))).string();
        sp.board = a.get("board", "sim");
        sp.config = a.get("config", "default");
        sp.route = a.get("route");
        specs.push_back(sp);
      }
  std::vector<std::optional<ScenarioReport>> reps(specs.size());
  std::vector<std::string> errors(specs.size());
  std::mutex mu;
  size_t next = 0, finished = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&] {
    while (true) {
      size_t i;
      {
        std::lock_guard<std::mutex> l(mu);
        if (next >= specs.size()) return;
        i = next++;
      }
      auto r = runScenario(specs[i]);
      std::lock_guard<std::mutex> l(mu);
      if (r)
        reps[i] = r.value();
      else
        errors[i] = r.message();
      ++finished;
      std::fprintf(stderr, "[%zu/%zu] %s %s %llu: %s\n", finished, specs.size(),
                   specs[i].world.c_str(), specs[i].scenario.c_str(),
                   static_cast<unsigned long long>(specs[i].seed),
                   r ? (r->success ? "success" : "FAILED") : ("error: " + errors[i]).c_str());
    }
  };
  std::vector<std::thread> pool;
  for (long j = 0; j < jobs_r.value(); ++j) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Summary per world and overall.
  std::map<std::string, std::vector<const ScenarioReport*>> by_world;
  std::vector<const ScenarioReport*> all;
  for (size_t i = 0; i < specs.size(); ++i)
    if (reps[i]) by_world[specs[i].world].push_back(&*reps[i]), all.push_back(&*reps[i]);
  // Success rate and error medians over a group of runs; `expected` counts failed starts too.
  struct Summary {
    size_t expected = 0, completed = 0, ok = 0;
    Stats rot, rot95, acc, antisym, circ;
    double rate() const { return expected ? static_cast<double>(ok) / expected : 0.0; }
    std::string json() const {
      char b[512];
      std::snprintf(b, sizeof b,
                    "{\"runs\": %zu, \"completed\": %zu, \"success_rate\": %.3f, "
                    "\"rotation_error_median_deg\": %.2f, \"rotation_error_p95_deg\": %.2f, "
                    "\"node_accuracy_median\": %.3f, \"antisymmetry_max_deg\": %.2f, "
                    "\"circular_max_deg\": %.2f}",
                    expected, completed, rate(), rot.pct(0.5), rot95.pct(0.5), acc.pct(0.5),
                    antisym.max(), circ.max());
      return b;
    }
  };
  auto summarize = [](const std::vector<const ScenarioReport*>& v, size_t expected) {
    Summary s;
    s.expected = expected;
    s.completed = v.size();
    for (const auto* r : v) {
      s.ok += r->success;
      s.rot.add(r->rot_median);
      s.rot95.add(r->rot_p95);
      s.acc.add(r->node_accuracy);
      s.antisym.add(r->antisym);
      s.circ.add(r->circular);
    }
    return s;
  };
  std::printf("%-13s %6s %8s %9s %9s %9s %8s %8s\n", "world", "runs", "success", "rot_med",
              "rot_p95", "node_acc", "antisym", "circ");
  std::string json = "{\"wall_time_s\": " + std::to_string(wall) + ", \"worlds\": {";
  bool firstw = true;
  for (const auto& w : worlds) {
    const Summary sw = summarize(by_world[w], scenarios.size() * static_cast<size_t>(s1 - s0 + 1));
    std::printf("%-13s %6zu %7.0f%% %8.1f° %8.1f° %8.0f%% %7.1f° %7.1f°\n", w.c_str(), sw.expected,
                100.0 * sw.rate(), sw.rot.pct(0.5), sw.rot95.pct(0.5), 100 * sw.acc.pct(0.5),
                sw.antisym.max(), sw.circ.max());
    json += std::string(firstw ? "" : ", ") + "\"" + w + "\": " + sw.json();
    firstw = false;
  }
  const Summary overall = summarize(all, specs.size());
  json += "}, \"overall\": " + overall.json() + ", \"runs\": [";
  for (size_t i = 0; i < specs.size(); ++i) {
    json += i ? ",\n" : "\n";
    json += reps[i] ? reps[i]->json
                    : "{\"world\": \"" + specs[i].world + "\", \"error\": \"" + errors[i] + "\"}";
  }
  json += "]}\n";
  std::printf("overall: %zu/%zu successful (%.0f%%) in %.0f s\n", overall.ok, specs.size(),
              100.0 * overall.rate(), wall);
  const std::string sp = (fs::path(a.get("out")) / "summary.json").string();
  std::ofstream f(sp);
  f << json;
  if (!f.flush()) return fail(sp + ": write failed");
  std::printf("summary: %s\n", sp.c_str());
  for (const auto& e : errors)
    if (!e.empty()) return 1;
  return 0;
}

}  // namespace bodynav::app
