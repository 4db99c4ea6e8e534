// Two `sim batch` outputs compared run by run: the same world, scenario and seed under a baseline
// and a candidate configuration. A closed-loop run is chaotic (a change that does nothing
// measurable, a third of a percent on a gain, moved 5-6 of 12 home runs between home and not
// home), so success counts alone cannot tell a real effect from noise on a few dozen runs. The
// paired count of runs won and lost, with the exact sign test on them (McNemar's test), can.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "bodynav/common/result.h"

namespace bodynav::app {

struct BatchRun {
  std::string world, scenario;
  int64_t seed = 0;
  bool success = false;
  bool arrived = false;
  double final_distance_m = 0;
  double node_accuracy = 0;
  double rotation_p95_deg = 0;
  // Share of the guided walk spent against walls (report.json's against_walls_s over
  // duration_s); NaN in a summary written before the report had it.
  double held_share = 0;
};

// The runs of DIR/summary.json (written by `bodynav sim batch`).
Result<std::vector<BatchRun>> loadBatchRuns(const std::string& dir);

// P(X >= k) for X ~ Binomial(n, 1/2): the one-sided sign test's p for k wins of n discordant runs.
double signTestUpper(int k, int n);

struct BatchComparison {
  struct Side {
    int paired = 0, base_ok = 0, cand_ok = 0, won = 0, lost = 0;
    std::vector<double> base_accuracy, cand_accuracy, base_rot_p95, cand_rot_p95;
    std::vector<double> base_held, cand_held;  // held shares, where both runs have one
  };
  std::map<std::string, Side> worlds;  // per world
  Side all;
  std::vector<std::string> won, lost;     // "world scenario seed"
  std::vector<std::string> far_arrivals;  // the candidate said "arrived" over 2 m out, not the base
  int same_end = 0;                       // runs whose end point did not move (within 1 mm)
  int base_only = 0, cand_only = 0;       // runs in one batch only (not compared)
  double p_better = 1, p_worse = 1, p_two_sided = 1;  // the sign test on all paired runs
};

BatchComparison compareBatches(const std::vector<BatchRun>& base,
                               const std::vector<BatchRun>& cand);

// The comparison as text (what `bodynav sim compare` prints).
std::string formatComparison(const BatchComparison& c);

}  // namespace bodynav::app
