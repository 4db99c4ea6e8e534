#include "batch_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>
#include <tuple>

#include "args.h"
#include "bodynav/common/config_reader.h"
#include "commands.h"

namespace fs = std::filesystem;

namespace bodynav::app {

namespace {

std::string runKey(const BatchRun& r) {
  return r.world + " " + r.scenario + " " + std::to_string(r.seed);
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void tally(BatchComparison::Side& s, const BatchRun& b, const BatchRun& c) {
  ++s.paired;
  s.base_ok += b.success;
  s.cand_ok += c.success;
  s.won += c.success && !b.success;
  s.lost += b.success && !c.success;
  s.base_accuracy.push_back(b.node_accuracy);
  s.cand_accuracy.push_back(c.node_accuracy);
  s.base_rot_p95.push_back(b.rotation_p95_deg);
  s.cand_rot_p95.push_back(c.rotation_p95_deg);
  if (!std::isnan(b.held_share) && !std::isnan(c.held_share)) {
    s.base_held.push_back(b.held_share);
    s.cand_held.push_back(c.held_share);
  }
}

void appendSide(std::string& out, const std::string& name, const BatchComparison::Side& s) {
  char b[256];
  std::snprintf(b, sizeof b, "%-14s %6d %6d %6d %5d %5d   %5.3f -> %5.3f   %6.1f -> %6.1f",
                name.c_str(), s.paired, s.base_ok, s.cand_ok, s.won, s.lost,
                median(s.base_accuracy), median(s.cand_accuracy), median(s.base_rot_p95),
                median(s.cand_rot_p95));
  out += b;
  if (s.base_held.empty()) {
    out += "       -\n";  // (summaries from before the report counted it)
  } else {
    std::snprintf(b, sizeof b, "   %4.2f -> %4.2f\n", median(s.base_held), median(s.cand_held));
    out += b;
  }
}

}  // namespace

Result<std::vector<BatchRun>> loadBatchRuns(const std::string& dir) {
  const std::string path = (fs::path(dir) / "summary.json").string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    return makeError(path + ": no batch summary here (run `bodynav sim batch --out " + dir +
                     "` first)");
  try {
    auto root = config::Reader::fromFile(path);
    std::vector<BatchRun> runs;
    for (auto& r : root.sequence("runs")) {
      BatchRun b;
      b.world = r.string("world");
      b.scenario = r.string("scenario");
      b.seed = r.integer("seed", 0, std::numeric_limits<long>::max());
      b.success = r.boolean("success");
      b.arrived = r.boolean("arrived", false);
      b.final_distance_m = r.number("final_distance_m", 0, 1e6);
      b.node_accuracy = r.number("node_accuracy", 0, 1);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      auto rot = r.child("rotation_error_deg");
      b.rotation_p95_deg = rot.number("p95", 0, 360, nan);
      const double held = r.number("against_walls_s", 0, 1e9, nan);
      const double dur = r.number("duration_s", 0, 1e9, nan);
      b.held_share = dur > 0 && !std::isnan(held) ? std::min(1.0, held / dur) : nan;
      runs.push_back(std::move(b));
    }
    return runs;
  } catch (const config::ConfigError& e) {
    return makeError(e.what());
  }
}

double signTestUpper(int k, int n) {
  if (n <= 0 || k <= 0) return 1.0;
  if (k > n) return 0.0;
  // Σ_{i=k..n} C(n, i) / 2^n, each term through lgamma (n is at most a few thousand runs).
  double p = 0;
  for (int i = k; i <= n; ++i)
    p += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                  n * std::log(2.0));
  return std::min(1.0, p);
}

BatchComparison compareBatches(const std::vector<BatchRun>& base,
                               const std::vector<BatchRun>& cand) {
  BatchComparison c;
  std::map<std::string, const BatchRun*> by_key;
  for (const auto& b : base) by_key[runKey(b)] = &b;
  std::set<std::string> seen;
  // In world, scenario, seed order, so that the lists read in that order.
  std::vector<const BatchRun*> order;
  for (const auto& r : cand) order.push_back(&r);
  std::sort(order.begin(), order.end(), [](const BatchRun* a, const BatchRun* b) {
    return std::tie(a->world, a->scenario, a->seed) < std::tie(b->world, b->scenario, b->seed);
  });
  for (const BatchRun* rp : order) {
    const BatchRun& r = *rp;
    const std::string k = runKey(r);
    auto it = by_key.find(k);
    if (it == by_key.end()) {
      ++c.cand_only;
      continue;
    }
    seen.insert(k);
    const BatchRun& b = *it->second;
    tally(c.all, b, r);
    tally(c.worlds[r.world], b, r);
    if (r.success && !b.success) c.won.push_back(k);
    if (b.success && !r.success) c.lost.push_back(k);
    if (std::fabs(r.final_distance_m - b.final_distance_m) < 1e-3) ++c.same_end;
    if (r.arrived && r.final_distance_m > 2.0 && !(b.arrived && b.final_distance_m > 2.0))
      c.far_arrivals.push_back(k);
  }
  c.base_only = static_cast<int>(by_key.size() - seen.size());
  const int n = c.all.won + c.all.lost;
  c.p_better = signTestUpper(c.all.won, n);
  c.p_worse = signTestUpper(c.all.lost, n);
  c.p_two_sided = std::min(1.0, 2 * std::min(c.p_better, c.p_worse));
  return c;
}

std::string formatComparison(const BatchComparison& c) {
  std::string out =
      "world          paired   base   cand   won  lost   node accuracy      rotation p95   "
      "held share\n";
  for (const auto& [w, s] : c.worlds) appendSide(out, w, s);
  if (c.worlds.size() > 1) appendSide(out, "all", c.all);
  char b[512];
  std::snprintf(b, sizeof b,
                "sign test on the %d runs that changed outcome (won %d, lost %d): "
                "p(better) = %.3f, p(worse) = %.3f, two-sided p = %.3f\n"
                "end point unchanged in %d of %d paired runs\n",
                c.all.won + c.all.lost, c.all.won, c.all.lost, c.p_better, c.p_worse, c.p_two_sided,
                c.same_end, c.all.paired);
  out += b;
  auto list = [&](const char* what, const std::vector<std::string>& v) {
    if (v.empty()) return;
    out += what;
    for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : " ") + v[i];
    out += "\n";
  };
  list("won:", c.won);
  list("lost:", c.lost);
  list("new \"arrived\" over 2 m out:", c.far_arrivals);
  if (c.base_only || c.cand_only) {
    std::snprintf(b, sizeof b,
                  "not compared: %d runs in the baseline only, %d in the candidate only\n",
                  c.base_only, c.cand_only);
    out += b;
  }
  return out;
}

namespace {

const char* kSimCompareHelp =
    "usage: bodynav sim compare BASE_DIR CANDIDATE_DIR\n"
    "Compares two `bodynav sim batch` outputs (their summary.json) run by run: the same world,\n"
    "scenario and seed under a baseline and a candidate configuration. Prints, per world, the\n"
    "runs paired, the successes of each, the runs the candidate won and lost, and the medians of\n"
    "node accuracy and rotation error p95; then the exact sign test (McNemar's) on the runs that\n"
    "changed outcome, which runs those were, and any new \"arrived\" over 2 m from the goal.\n"
    "A closed-loop run is chaotic: compare on many seeds, and decide by a rule set beforehand.\n";

}  // namespace

int cmdSimCompare(int argc, char** argv, int first) {
  auto args = Args::parse(argc, argv, first, {}, {"help"});
  if (!args) return fail(args.message());
  const Args& a = args.value();
  if (a.has("help")) {
    std::fputs(kSimCompareHelp, stdout);
    return 0;
  }
  if (a.positional().size() != 2)
    return fail("sim compare needs two batch folders, BASE_DIR and CANDIDATE_DIR (see --help)");
  auto base = loadBatchRuns(a.positional()[0]);
  if (!base) return fail(base.message());
  auto cand = loadBatchRuns(a.positional()[1]);
  if (!cand) return fail(cand.message());
  const BatchComparison c = compareBatches(base.value(), cand.value());
  if (c.all.paired == 0)
    return fail("sim compare: the two batches share no run (world, scenario, seed)");
  std::fputs(formatComparison(c).c_str(), stdout);
  return 0;
}

}  // namespace bodynav::app
