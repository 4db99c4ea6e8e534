// `bodynav sim walk` end to end: for each shipped world, the recorded dataset is read back by the
// replay backend frame for frame, and equals a fresh simulation of the same seed bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "bodynav/hal/board.h"
#include "replay/replay.h"
#include "sim/sim_board.h"
#include "sim/walker.h"

namespace fs = std::filesystem;
using namespace bodynav;

namespace {

const std::string kBoard = std::string(BODYNAV_TEST_DATA) + "/sim-small.yaml";

int runWalk(const std::string& world, int seed, const fs::path& out, double seconds) {
  const std::string cmd = std::string(BODYNAV_BINARY) + " sim walk --quiet --board " + kBoard +
                          " --world " + world + " --seed " + std::to_string(seed) + " --out " +
                          out.string() + " --max-seconds " + std::to_string(seconds) + " > " +
                          (out.string() + ".log") + " 2>&1";
  return std::system(cmd.c_str());
}

}  // namespace

class SimWalk : public ::testing::TestWithParam<std::string> {};

TEST_P(SimWalk, DatasetReplaysFrameForFrameAndIsDeterministic) {
  const std::string world = GetParam();
  const fs::path out =
      fs::temp_directory_path() / ("bodynav-walk-" + world + "-" + std::to_string(::getpid()));
  fs::remove_all(out);
  ASSERT_EQ(runWalk(world, 3, out, 2.0), 0) << "see " << out.string() << ".log";
  for (const char* f : {"dataset.yaml", "poses.csv", "rig_truth.yaml", "plan.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;

  // Replay it.
  hal::replay::ReplayCameraRig rig(out.string());
  ASSERT_TRUE(rig.open().ok());
  ASSERT_EQ(rig.cameraCount(), 4u);
  const size_t n = rig.dataset().records.size();
  EXPECT_EQ(n, 21u);  // frames at t = 0, 0.1, ..., 2.0 s

  // Simulate the same walk again, independently, and compare every frame.
  auto board = hal::Registry::instance().loadBoard(kBoard);
  ASSERT_TRUE(board.ok()) << board.message();
  auto* st = hal::sim::simState(*board);
  st->settings.world = world;
  st->settings.seed = 3;
  ASSERT_TRUE(board->openAll().ok());
  auto& ss = *st->session;
  auto* clock = dynamic_cast<hal::SimClock*>(board->clock.get());
  sim::Walker walker(ss.route(), sim::WalkerParams{}, 3);
  hal::FrameSet live, replayed;
  for (size_t i = 0; i < n; ++i) {
    const auto& ws = i == 0 ? walker.state() : walker.step(0.1);
    ss.pose = ws.pose;
    ss.yaw_rate_rad_s = ws.yaw_rate_rad_s;
    ASSERT_TRUE(board->cameras->capture(live).ok());
    ASSERT_TRUE(rig.capture(replayed).ok()) << "frame " << i;
    EXPECT_EQ(replayed.t_ns, live.t_ns);
    const auto* rec = rig.lastRecord();
    ASSERT_TRUE(rec && rec->has_pose);
    EXPECT_NEAR(rec->x_m, ws.pose.x_m, 1e-3);
    EXPECT_NEAR(rec->yaw_deg, ws.pose.yaw_rad * 180 / M_PI, 1e-2);
    for (size_t c = 0; c < 4; ++c) {
      const auto& a = live.frames[c];
      const auto& b = replayed.frames[c];
      ASSERT_EQ(a.width, b.width);
      ASSERT_EQ(a.height, b.height);
      ASSERT_EQ(0, std::memcmp(a.data, b.data, static_cast<size_t>(a.width) * a.height))
          << "frame " << i << " camera " << c;
    }
    clock->advanceNs(100'000'000);
  }
  EXPECT_TRUE(rig.endOfStream());

  // The frames look like a building, not noise or a blank: a real spread of grey levels, with
  // structure (neighbouring pixels are correlated far more than noise would be).
  const auto& f = live.frames[0];
  double mean = 0, var = 0, diff = 0;
  const size_t px = static_cast<size_t>(f.width) * f.height;
  for (size_t i = 0; i < px; ++i) mean += f.data[i];
  mean /= static_cast<double>(px);
  for (size_t i = 0; i < px; ++i) var += (f.data[i] - mean) * (f.data[i] - mean);
  var /= static_cast<double>(px);
  for (int y = 0; y < f.height; ++y)
    for (int x = 1; x < f.width; ++x) diff += std::abs(f.at(x, y) - f.at(x - 1, y));
  diff /= static_cast<double>((f.width - 1) * f.height);
  EXPECT_GT(mean, 30);
  EXPECT_LT(mean, 225);
  EXPECT_GT(std::sqrt(var), 8.0);
  EXPECT_LT(diff, 0.5 * std::sqrt(var)) << "adjacent pixels should be correlated";
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Worlds, SimWalk,
                         ::testing::Values("home", "office-loop", "atrium", "mezzanine"));

TEST(SimWalkSeeds, DifferentSeedsDrawDifferentRigs) {
  const fs::path a = fs::temp_directory_path() / ("bodynav-seed-a-" + std::to_string(::getpid()));
  const fs::path b = fs::temp_directory_path() / ("bodynav-seed-b-" + std::to_string(::getpid()));
  fs::remove_all(a);
  fs::remove_all(b);
  ASSERT_EQ(runWalk("home", 1, a, 0.1), 0);
  ASSERT_EQ(runWalk("home", 2, b, 0.1), 0);
  auto slurp = [](const fs::path& p) {
    std::ifstream f(p);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  EXPECT_NE(slurp(a / "rig_truth.yaml"), slurp(b / "rig_truth.yaml"));
  EXPECT_NE(slurp(a / "rig_truth.yaml").find("ground_truth: true"), std::string::npos);
  fs::remove_all(a);
  fs::remove_all(b);
}
