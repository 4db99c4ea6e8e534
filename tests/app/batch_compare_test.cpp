#include "batch_compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using bodynav::app::BatchRun;
using bodynav::app::compareBatches;
using bodynav::app::formatComparison;
using bodynav::app::loadBatchRuns;
using bodynav::app::signTestUpper;

// The one-sided sign test against hand-computed binomial tails.
TEST(BatchCompare, SignTestTails) {
  EXPECT_DOUBLE_EQ(signTestUpper(0, 10), 1.0);
  EXPECT_NEAR(signTestUpper(10, 10), 1.0 / 1024, 1e-12);
  EXPECT_NEAR(signTestUpper(9, 10), 11.0 / 1024, 1e-12);
  EXPECT_NEAR(signTestUpper(1, 2), 0.75, 1e-12);
  // 15 of 20: (C(20,15) + ... + C(20,20)) / 2^20 = 21700 / 1048576.
  EXPECT_NEAR(signTestUpper(15, 20), 21700.0 / 1048576, 1e-12);
  EXPECT_DOUBLE_EQ(signTestUpper(3, 0), 1.0) << "no run changed: no evidence";
}

namespace {
BatchRun run(const char* world, const char* scenario, int seed, bool ok, double dist = 0.5,
             bool arrived = true) {
  BatchRun r;
  r.world = world, r.scenario = scenario, r.seed = seed;
  r.success = ok, r.arrived = arrived, r.final_distance_m = dist;
  r.node_accuracy = ok ? 0.9 : 0.5;
  r.rotation_p95_deg = ok ? 10 : 30;
  r.held_share = ok ? 0.2 : 0.6;
  return r;
}
}  // namespace

// Runs pair by world, scenario and seed; only the runs that changed outcome count for the test.
TEST(BatchCompare, PairsRunsAndCountsTheOnesThatChanged) {
  std::vector<BatchRun> base, cand;
  for (int s = 0; s < 12; ++s) {
    const bool b = s < 6;            // the baseline gets home on 0-5
    const bool c = s < 3 || s >= 6;  // the candidate loses 3-5 and wins 6-11
    base.push_back(run("home", "homing", s, b, b ? 0.5 : 4.0, b));
    cand.push_back(run("home", "homing", s, c, c ? 0.5 : 4.0, c));
  }
  base.push_back(run("atrium", "replay", 1, true));
  cand.push_back(run("atrium", "replay", 1, false, 3.5, true));  // said "arrived" 3.5 m out
  base.push_back(run("atrium", "replay", 2, true));              // in the baseline only
  cand.push_back(run("office-loop", "homing", 1, true));         // in the candidate only
  const auto c = compareBatches(base, cand);
  EXPECT_EQ(c.all.paired, 13);
  EXPECT_EQ(c.all.base_ok, 7);
  EXPECT_EQ(c.all.cand_ok, 9);
  EXPECT_EQ(c.all.won, 6);
  EXPECT_EQ(c.all.lost, 4);
  ASSERT_EQ(c.worlds.count("home"), 1u);
  EXPECT_EQ(c.worlds.at("home").won, 6);
  EXPECT_EQ(c.worlds.at("home").lost, 3);
  EXPECT_EQ(c.worlds.at("atrium").lost, 1);
  EXPECT_EQ(c.base_only, 1);
  EXPECT_EQ(c.cand_only, 1);
  ASSERT_EQ(c.far_arrivals.size(), 1u);
  EXPECT_EQ(c.far_arrivals[0], "atrium replay 1");
  EXPECT_EQ(c.same_end, 3 + 0 + 0) << "home 0-2 ended where they did";
  EXPECT_NEAR(c.p_better, signTestUpper(6, 10), 1e-12);
  EXPECT_NEAR(c.p_worse, signTestUpper(4, 10), 1e-12);
  EXPECT_GT(c.p_better, 0.05) << "6 won against 4 lost is no evidence";
  const std::string text = formatComparison(c);
  EXPECT_NE(text.find("won 6, lost 4"), std::string::npos) << text;
  // Home: the base held 0.2 on its 6 runs home and 0.6 on the rest, the candidate on 9 and 3.
  EXPECT_NE(text.find("0.40 -> 0.20\n"), std::string::npos) << text;
  std::vector<BatchRun> old_base = base;
  for (auto& r : old_base) r.held_share = std::nan("");
  EXPECT_NE(formatComparison(compareBatches(old_base, cand)).find("10.0 ->   30.0       -\n"),
            std::string::npos)
      << "a summary without it";
  EXPECT_NE(text.find("lost: atrium replay 1, home homing 3, home homing 4, home homing 5\n"),
            std::string::npos)
      << text;
}

TEST(BatchCompare, ReadsABatchSummaryAndNamesWhatIsWrong) {
  const fs::path dir = fs::temp_directory_path() / "bodynav-batch-compare-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto missing = loadBatchRuns(dir.string());
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("summary.json: no batch summary here"), std::string::npos)
      << missing.message();
  {
    std::ofstream f(dir / "summary.json");
    f << "{\"wall_time_s\": 1.0, \"runs\": [\n"
         "{\"world\": \"home\", \"scenario\": \"homing\", \"seed\": 110, \"success\": true, "
         "\"final_distance_m\": 0.288, \"rotation_error_deg\": {\"median\": 2.7, \"p95\": 18.7}, "
         "\"node_accuracy\": 0.76, \"arrived\": true, \"duration_s\": 60.0, "
         "\"against_walls_s\": 15.0},\n"
         "{\"world\": \"home\", \"scenario\": \"replay\", \"seed\": 110, \"success\": false, "
         "\"final_distance_m\": 5.0, \"rotation_error_deg\": {\"median\": 2.7, \"p95\": 8.5}, "
         "\"node_accuracy\": 0.5, \"arrived\": false, \"duration_s\": 60.0}]}\n";
  }
  auto runs = loadBatchRuns(dir.string());
  ASSERT_TRUE(runs.ok()) << runs.message();
  ASSERT_EQ(runs->size(), 2u);
  EXPECT_EQ((*runs)[0].seed, 110);
  EXPECT_TRUE((*runs)[0].success);
  EXPECT_DOUBLE_EQ((*runs)[0].rotation_p95_deg, 18.7);
  EXPECT_DOUBLE_EQ((*runs)[0].held_share, 0.25);
  EXPECT_TRUE(std::isnan((*runs)[1].held_share)) << "a run without the time held";
  EXPECT_EQ((*runs)[1].scenario, "replay");
  EXPECT_FALSE((*runs)[1].arrived);
  {
    std::ofstream f(dir / "summary.json");
    f << "{\"runs\": [\n{\"world\": \"home\", \"scenario\": \"homing\", \"seed\": 1,\n"
         " \"success\": \"perhaps\", \"final_distance_m\": 1, \"node_accuracy\": 1,\n"
         " \"rotation_error_deg\": {\"p95\": 1}}]}\n";
  }
  auto bad = loadBatchRuns(dir.string());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("summary.json:3: runs[0].success"), std::string::npos)
      << bad.message();
  fs::remove_all(dir);
}
