// bodynav map info | plot: what a saved map holds, and a picture of its graph.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "args.h"
#include "commands.h"
#include "core/map_file.h"
#include "map_store.h"
#include "sim/plan.h"
#include "sim/world.h"
#include "tuning_file.h"

namespace fs = std::filesystem;

namespace bodynav::app {

namespace {

const char* kMapHelp =
    "usage: bodynav map info MAP [--config FILE]\n"
    "       bodynav map plot MAP --out PNG [--config FILE]\n"
    "info: the map's format version, sections (bytes each), nodes, edges, marked places, loop\n"
    "closures, rig and memory. plot: the graph drawn at the nodes' true positions when the map\n"
    "came from simulation (its TRUE section), else in a force-directed layout seeded by walking\n"
    "the edges' departure bearings; marked places are labelled. The file is validated as\n"
    "`bodynav run` does (against the tuning's capacities, --config, default: default) and never\n"
    "falls back to the backup: each file is shown as it is.\n";

struct Opened {
  core::SectionFile file;
  core::MapData map;
  uint64_t bytes = 0;
};

Result<Opened> openMap(const std::string& path, const std::string& config) {
  auto cfg = findShipped("config", config);
  if (!cfg) return cfg.error();
  auto tuning = loadTuning(cfg.value());
  if (!tuning) return tuning.error();
  core::MapLimits limits = core::MapLimits::fromTuning(tuning.value());
  // Either descriptor kind is shown (the SIFT bound is the larger): take the one it declares.
  core::MapLimits sized = limits;
  sized.kind = core::DescriptorKind::Sift;
  auto bytes = readMapBytes(path, sized);
  if (!bytes) return bytes.error();
  auto sf = core::SectionFile::parse(bytes.value(), path, core::mapKnownTags(),
                                     core::mapMaxSectionBytes(sized));
  if (!sf) return sf.error();
  const core::Section* tune = sf->find(core::kTagTuning);
  if (tune && !tune->payload.empty() && tune->payload[0] <= 1)
    limits.kind = static_cast<core::DescriptorKind>(tune->payload[0]);
  auto m = core::decodeMap(sf.value(), path, limits);
  if (!m) return m.error();
  return Opened{std::move(sf).value(), std::move(m).value(), bytes->size()};
}

size_t undirectedEdges(const std::vector<core::Node>& nodes) {
  std::set<std::pair<uint32_t, uint32_t>> pairs;
  for (const auto& n : nodes)
    for (const auto& e : n.edges) pairs.insert({std::min(n.id, e.to), std::max(n.id, e.to)});
  return pairs.size();
}

int mapInfo(const std::string& path, const std::string& config) {
  auto o = openMap(path, config);
  if (!o) return fail(o.message());
  const core::MapData& m = o->map;
  size_t directed = 0, features = 0, ram = 0;
  std::vector<std::string> marks;
  for (const auto& n : m.nodes) {
    directed += n.edges.size();
    features += n.features.size();
    const size_t dbytes = n.features.kind() == core::DescriptorKind::Orb
                              ? core::FeatureSet::kOrbBytes
                              : core::FeatureSet::kSiftDims * sizeof(float);
    ram += sizeof(core::Node) + n.features.capacity() * (sizeof(core::Feature) + dbytes) +
           n.edges.capacity() * sizeof(core::Edge) + n.mark.capacity();
    if (!n.mark.empty()) marks.push_back(n.mark + " (node " + std::to_string(n.id) + ")");
  }
  std::printf("map %s: format version %u, %llu bytes\n", path.c_str(), core::kMapFormatVersion,
              static_cast<unsigned long long>(o->bytes));
  std::printf(
      "  descriptors %s, %u cameras, made with %u features per node and camera, %u nodes "
      "at most\n",
      m.kind == core::DescriptorKind::Orb ? "orb" : "sift", m.cameras, m.features_per_node,
      m.max_nodes);
  std::printf("  nodes %zu, edges %zu (%zu directed), features %zu (%.1f per node)\n",
              m.nodes.size(), undirectedEdges(m.nodes), directed, features,
              m.nodes.empty() ? 0.0 : static_cast<double>(features) / m.nodes.size());
  std::printf("  marked places %zu", marks.size());
  for (size_t i = 0; i < marks.size(); ++i) std::printf("%s%s", i ? ", " : ": ", marks[i].c_str());
  std::printf("\n  loop closures (merges) %llu\n", static_cast<unsigned long long>(m.merges));
  if (m.rig.valid())
    std::printf(
        "  rig: %zu cameras, antisymmetry error %.2f deg, circular error %.2f deg, %zu "
        "matches\n",
        m.rig.cameras.size(), m.rig.antisymmetry_error_deg, m.rig.circular_error_deg,
        m.rig.matches_used);
  else
    std::printf("  rig: none (not trained when the map was saved)\n");
  if (!m.truth.empty())
    std::printf("  ground truth: %zu node poses in world '%s'\n", m.truth.size(),
                m.truth_world.c_str());
  std::printf("  memory when loaded: %.2f MiB\n", static_cast<double>(ram) / (1024.0 * 1024.0));
  std::printf("  sections:\n");
  for (const auto& s : o->file.sections())
    std::printf("    %s v%u %-8s %10zu bytes\n", s.tagName().c_str(), s.version,
                s.flags & core::kSectionRequired ? "required" : "optional", s.payload.size());
  return 0;
}

// Positions without ground truth: walk the edges from each component's first node (one unit per
// edge, at the departure bearing turned by the frame rotations met on the way), then relax with
// a Fruchterman–Reingold force layout so that the drawing untangles.
std::vector<cv::Point2d> layout(const std::vector<core::Node>& nodes) {
  const size_t n = nodes.size();
  std::vector<cv::Point2d> p(n);
  std::vector<double> yaw(n, 0);
  std::vector<bool> seen(n, false);
  double offset_x = 0;
  for (size_t root = 0; root < n; ++root) {
    if (seen[root]) continue;
    std::vector<uint32_t> queue{static_cast<uint32_t>(root)};
    seen[root] = true;
    p[root] = {offset_x, 0};
    double max_x = offset_x;
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      const uint32_t v = queue[qi];
      for (const auto& e : nodes[v].edges) {
        if (seen[e.to]) continue;
        seen[e.to] = true;
        const double dir = (yaw[v] + e.departure_bearing_deg) * M_PI / 180;
        p[e.to] = p[v] + cv::Point2d(std::cos(dir), std::sin(dir));
        yaw[e.to] = yaw[v] + (std::isnan(e.frame_rotation_deg) ? e.departure_bearing_deg
                                                               : e.frame_rotation_deg);
        max_x = std::max(max_x, p[e.to].x);
        queue.push_back(e.to);
      }
    }
    offset_x = max_x + 3;
  }
  // Force relaxation, bounded to ~2·10⁸ pair visits in all.
  const int iterations =
      n < 2 ? 0 : static_cast<int>(std::clamp(2e8 / (double(n) * double(n)), 10.0, 200.0));
  double step = 0.5;
  std::vector<cv::Point2d> force(n);
  for (int it = 0; it < iterations; ++it) {
    std::fill(force.begin(), force.end(), cv::Point2d(0, 0));
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) {
        cv::Point2d d = p[i] - p[j];
        const double r2 = std::max(d.dot(d), 1e-4);
        const cv::Point2d f = d * (0.3 / r2);  // repulsion ∝ 1/r
        force[i] += f;
        force[j] -= f;
      }
    for (size_t i = 0; i < n; ++i)
      for (const auto& e : nodes[i].edges) {
        const cv::Point2d d = p[e.to] - p[i];
        const double r = std::max(std::sqrt(d.dot(d)), 1e-6);
        force[i] += d * ((r - 1.0) / r * 0.5);  // spring of rest length 1
      }
    for (size_t i = 0; i < n; ++i) {
      const double f = std::sqrt(force[i].dot(force[i]));
      if (f > 1e-12) p[i] += force[i] * (std::min(f, step) / f);
    }
    step *= 0.98;
  }
  return p;
}

int mapPlot(const std::string& path, const std::string& out, const std::string& config) {
  auto o = openMap(path, config);
  if (!o) return fail(o.message());
  const core::MapData& m = o->map;
  if (m.nodes.empty()) return fail(path + ": the map has no nodes to draw");
  const bool truth = !m.truth.empty();
  if (truth) {
    // On the world's floor plan when the simulated world is at hand.
    auto wpath = sim::findWorld(m.truth_world);
    auto world = wpath ? sim::loadWorld(wpath.value()) : Result<sim::World>(wpath.error());
    if (world) {
      std::vector<sim::PlanPath> paths;
      for (const auto& n : m.nodes)
        for (const auto& e : n.edges)
          if (n.id < e.to) {
            sim::PlanPath pp;
            pp.points = {{m.truth[n.id].x, m.truth[n.id].y}, {m.truth[e.to].x, m.truth[e.to].y}};
            pp.r = pp.g = pp.b = 120;
            pp.thickness = 1;
            paths.push_back(pp);
          }
      std::vector<sim::PlanMarker> markers;
      const size_t every = std::max<size_t>(1, m.nodes.size() / 25);
      for (const auto& n : m.nodes)
        if (!n.mark.empty())
          markers.push_back({{m.truth[n.id].x, m.truth[n.id].y}, n.mark, 20, 140, 40});
        else
          markers.push_back({{m.truth[n.id].x, m.truth[n.id].y},
                             n.id % every == 0 ? std::to_string(n.id) : "",
                             30,
                             90,
                             200});
      if (auto s = sim::drawPlan(world.value(), paths, markers, out); !s) return fail(s.message());
      std::printf("map plot: %zu nodes at their true positions on world '%s' -> %s\n",
                  m.nodes.size(), m.truth_world.c_str(), out.c_str());
      return 0;
    }
  }
  std::vector<cv::Point2d> p;
  if (truth)
    for (const auto& t : m.truth) p.push_back({t.x, t.y});
  else
    p = layout(m.nodes);
  cv::Point2d lo = p[0], hi = p[0];
  for (const auto& q : p) {
    lo.x = std::min(lo.x, q.x), lo.y = std::min(lo.y, q.y);
    hi.x = std::max(hi.x, q.x), hi.y = std::max(hi.y, q.y);
  }
  const int side = 1000, margin = 60;
  const double span = std::max({hi.x - lo.x, hi.y - lo.y, 1e-6});
  const double scale = (side - 2 * margin) / span;
  cv::Mat img(side + 40, side, CV_8UC3, cv::Scalar(250, 250, 250));
  // Centred on the canvas, north (+y) up.
  const double pad_x = (side - 2 * margin - (hi.x - lo.x) * scale) / 2;
  const double pad_y = (side - 2 * margin - (hi.y - lo.y) * scale) / 2;
  auto P = [&](const cv::Point2d& q) {
    return cv::Point(static_cast<int>(margin + pad_x + (q.x - lo.x) * scale),
                     static_cast<int>(side - margin - pad_y - (q.y - lo.y) * scale));
  };
  for (const auto& n : m.nodes)
    for (const auto& e : n.edges)
      if (n.id < e.to || !std::any_of(m.nodes[e.to].edges.begin(), m.nodes[e.to].edges.end(),
                                      [&](const core::Edge& b) { return b.to == n.id; })) {
        // Chain edges grey, others (loop closures) orange.
        const bool chain = e.to == n.id + 1 || n.id == e.to + 1;
        cv::line(img, P(p[n.id]), P(p[e.to]),
                 chain ? cv::Scalar(150, 150, 150) : cv::Scalar(0, 140, 255), chain ? 1 : 2,
                 cv::LINE_AA);
      }
  const size_t every = std::max<size_t>(1, m.nodes.size() / 25);
  for (const auto& n : m.nodes) {
    const double a = m.nodes.size() > 1 ? static_cast<double>(n.id) / (m.nodes.size() - 1) : 0;
    const cv::Scalar c(255 * (1 - a), 60, 255 * a);  // BGR: blue (first) to red (last)
    cv::circle(img, P(p[n.id]), 4, c, cv::FILLED, cv::LINE_AA);
    if (n.id % every == 0)
      cv::putText(img, std::to_string(n.id), P(p[n.id]) + cv::Point(5, 12),
                  cv::FONT_HERSHEY_SIMPLEX, 0.35, cv::Scalar(90, 90, 90), 1, cv::LINE_AA);
    if (!n.mark.empty()) {
      cv::drawMarker(img, P(p[n.id]), cv::Scalar(40, 140, 20), cv::MARKER_DIAMOND, 14, 2);
      cv::putText(img, n.mark, P(p[n.id]) + cv::Point(8, -6), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                  cv::Scalar(40, 140, 20), 1, cv::LINE_AA);
    }
  }
  const std::string title =
      fs::path(path).filename().string() + ": " + std::to_string(m.nodes.size()) + " nodes, " +
      std::to_string(undirectedEdges(m.nodes)) + " edges, " + std::to_string(m.merges) +
      " loop closures; " +
      (truth ? "true positions (world " + m.truth_world + ")" : "force-directed layout");
  cv::putText(img, title, cv::Point(10, side + 25), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  if (truth) {
    const int bar = static_cast<int>(5 * scale);
    cv::line(img, cv::Point(10, side - 15), cv::Point(10 + bar, side - 15), cv::Scalar(0, 0, 0), 2);
    cv::putText(img, "5 m", cv::Point(14 + bar, side - 10), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  try {
    if (!cv::imwrite(out, img)) return fail(out + ": cannot write");
  } catch (const cv::Exception& e) {
    return fail(out + ": cannot write: " + e.what());
  }
  std::printf("map plot: %zu nodes (%s) -> %s\n", m.nodes.size(),
              truth ? "true positions" : "force-directed layout", out.c_str());
  return 0;
}

}  // namespace

int cmdMap(int argc, char** argv, int first) {
  const std::string sub = argc > first ? argv[first] : "";
  if (sub == "--help" || sub == "help") {
    std::fputs(kMapHelp, stdout);
    return 0;
  }
  if (sub != "info" && sub != "plot") return fail("map needs info or plot (see map --help)");
  auto args = Args::parse(argc, argv, first + 1, {"out", "config"}, {"help"});
  if (!args) return fail(args.message());
  const Args& a = args.value();
  if (a.has("help")) {
    std::fputs(kMapHelp, stdout);
    return 0;
  }
  if (a.positional().size() != 1) return fail("map " + sub + " needs one MAP file (see --help)");
  const std::string config = a.get("config", "default");
  if (sub == "info") return mapInfo(a.positional()[0], config);
  if (!a.has("out")) return fail("map plot needs --out PNG");
  return mapPlot(a.positional()[0], a.get("out"), config);
}

}  // namespace bodynav::app
