// Map persistence end to end: a walk recorded on the simulated board survives save and load with
// the same guidance on the same frames and the same bytes when saved again; damaged files fall
// back to the backup; a save that fails at any step, or a process that dies at any step of a
// save, leaves a loadable map.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "bodynav/hal/board.h"
#include "map_store.h"
#include "navigator.h"
#include "sim/sim_board.h"
#include "sim/walker.h"
#include "tuning_file.h"

namespace fs = std::filesystem;
using namespace bodynav;
using namespace bodynav::app;

namespace {

const std::string kBoard = std::string(BODYNAV_TEST_DATA) + "/sim-small.yaml";

fs::path tempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("bodynav-map-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<uint8_t> readAll(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void writeAll(const fs::path& p, const std::vector<uint8_t>& b) {
  std::ofstream f(p, std::ios::binary);
  f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

core::Tuning tuning() {
  auto cfg = findShipped("config", "default");
  EXPECT_TRUE(cfg) << cfg.message();
  auto t = loadTuning(cfg.value());
  EXPECT_TRUE(t) << t.message();
  return t.value();
}

// A rig as a training would give it for sim-small's four 90° cameras of 160 px.
core::RigModel nominalRig() {
  core::RigModel r;
  for (double yaw : {0.0, 90.0, 180.0, -90.0})
    r.cameras.push_back({yaw, -90.0 / 160, 80, 160, 120});
  r.H = {{0, 90, 180, -90}, {-90, 0, 90, 180}, {180, -90, 0, 90}, {90, 180, -90, 0}};
  return r;
}

// The simulated board, a navigator on it, and the world's first path route.
struct Sim {
  core::Tuning t = tuning();
  hal::Board board;
  hal::sim::SimState* st = nullptr;
  const sim::Route* route = nullptr;
  std::unique_ptr<Navigator> nav;
  Sim() {
    auto b = hal::Registry::instance().loadBoard(kBoard);
    EXPECT_TRUE(b) << b.message();
    board = std::move(b).value();
    st = hal::sim::simState(board);
    EXPECT_TRUE(board.openAll());
    for (const auto& r : st->session->world().routes)
      if (r.kind == sim::Route::Kind::Path && !route) route = &r;
    nav = std::make_unique<Navigator>(board, t);
  }
  // Walks `seconds` of the route; returns the true pose at each node made (while recording).
  std::vector<core::TruePose> walk(double seconds, uint64_t seed,
                                   std::vector<core::FeatureSet>* frames = nullptr) {
    std::vector<core::TruePose> made;
    sim::Walker w(*route, sim::WalkerParams{}, seed);
    auto ex = core::makeExtractor(t.features.type, t.features.per_camera);
    hal::FrameSet fs;
    const double dt = 1.0 / t.loop.rate_hz;
    for (double s = 0; s < seconds; s += dt) {
      const auto& ws = w.step(dt);
      st->session->pose = ws.pose;
      if (frames) {
        EXPECT_TRUE(board.cameras->capture(fs));
        core::FeatureSet obs(ex->kind(), t.features.per_camera * fs.frames.size());
        for (size_t c = 0; c < fs.frames.size(); ++c)
          ex->extract(fs.frames[c].data, fs.frames[c].width, fs.frames[c].height,
                      fs.frames[c].stride_bytes, static_cast<uint8_t>(c), obs);
        frames->push_back(std::move(obs));
      } else {
        auto r = nav->step(s, dt);
        EXPECT_TRUE(r) << r.message();
        if (r && r->record.created) made.push_back({ws.pose.x_m, ws.pose.y_m, 0});
      }
      if (ws.done) break;
    }
    return made;
  }
};

bool sameBits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

}  // namespace

TEST(MapStore, RoundTripGivesTheSameGuidanceOnTheSameFramesAndTheSameBytes) {
  const fs::path dir = tempDir("roundtrip");
  const std::string path = (dir / "map.bnm").string();
  Sim a;
  a.nav->setRig(nominalRig());
  ASSERT_TRUE(a.nav->startRecording());
  const auto truth = a.walk(14, 21);
  a.nav->mark("door");
  a.nav->stopRecording();
  ASSERT_GE(a.nav->graph().size(), 3u);
  ASSERT_TRUE(a.nav->mapDirty());
  auto saved = a.nav->saveMap(path, truth, "home");
  ASSERT_TRUE(saved) << saved.message();
  EXPECT_FALSE(a.nav->mapDirty());

  Sim b;  // a fresh unit: no rig, no graph
  auto loaded = b.nav->loadMap(path);
  ASSERT_TRUE(loaded) << loaded.message();
  EXPECT_EQ(loaded->from, path);
  EXPECT_TRUE(loaded->notes.empty());
  ASSERT_EQ(b.nav->graph().size(), a.nav->graph().size());
  EXPECT_EQ(b.nav->graph().findMark("door"), a.nav->graph().findMark("door"));
  EXPECT_EQ(b.nav->rig().H, a.nav->rig().H);

  // The same frames (a second walk of the route, another seed) through both graphs.
  std::vector<core::FeatureSet> frames;
  a.walk(14, 77, &frames);
  ASSERT_GT(frames.size(), 50u);
  for (uint32_t from : {a.nav->graph().last(), core::kNoNode}) {
    core::Guide ga(a.nav->graph(), a.nav->rig(), a.t), gb(b.nav->graph(), b.nav->rig(), b.t);
    if (from == core::kNoNode) {
      ga.startLost(0), gb.startLost(0);
    } else {
      ga.start(from, 0), gb.start(from, 0);
    }
    size_t gone = 0;
    for (size_t i = 0; i < frames.size(); ++i) {
      const auto sa = ga.step(frames[i], 0.1), sb = gb.step(frames[i], 0.1);
      ASSERT_EQ(sa.node, sb.node) << "frame " << i;
      ASSERT_EQ(sa.next, sb.next) << "frame " << i;
      ASSERT_EQ(sa.cue.kind, sb.cue.kind) << "frame " << i;
      ASSERT_TRUE(sameBits(sa.cue.direction_body_deg, sb.cue.direction_body_deg)) << i;
      ASSERT_TRUE(sameBits(sa.cue.strength, sb.cue.strength)) << i;
      ASSERT_TRUE(sameBits(sa.gamma_deg, sb.gamma_deg)) << i;
      ASSERT_EQ(sa.gamma_valid, sb.gamma_valid) << i;
      ASSERT_TRUE(sameBits(sa.raw_direction_deg, sb.raw_direction_deg)) << i;
      ASSERT_TRUE(sameBits(sa.confidence, sb.confidence)) << i;
      ASSERT_EQ(ga.filter().belief().size(), gb.filter().belief().size());
      for (size_t k = 0; k < ga.filter().belief().size(); ++k)
        ASSERT_TRUE(sameBits(ga.filter().belief()[k], gb.filter().belief()[k]));
      gone += sa.cue.kind == core::CueKind::Go;
    }
    EXPECT_GT(gone, 0u) << "the walk gave no guidance at all: the comparison would be empty";
  }

  // Saved again from the loaded map: the same bytes (truth included).
  const std::string again = (dir / "again.bnm").string();
  auto re = loadMapFile(path, core::MapLimits::fromTuning(b.t));
  ASSERT_TRUE(re) << re.message();
  ASSERT_TRUE(b.nav->saveMap(again, re->truth, re->truth_world));
  EXPECT_EQ(readAll(again), readAll(path));
  fs::remove_all(dir);
}

namespace {

// Two small maps (A, the older; B, the newer) written through saveMapBytes.
struct TwoMaps {
  std::vector<uint8_t> a, b;
  TwoMaps() {
    Sim s;
    s.nav->setRig(nominalRig());
    EXPECT_TRUE(s.nav->startRecording());
    s.walk(4, 5);
    const fs::path d = tempDir("two");
    EXPECT_TRUE(s.nav->saveMap((d / "a").string()));
    s.nav->mark("x");
    EXPECT_TRUE(s.nav->saveMap((d / "b").string()));
    a = readAll(d / "a");
    b = readAll(d / "b");
    fs::remove_all(d);
  }
};

const TwoMaps& maps() {
  static const TwoMaps m;
  return m;
}

core::MapLimits limits() {
  return core::MapLimits::fromTuning(tuning());
}

}  // namespace

TEST(MapStore, SaveKeepsThePreviousMapAsBackup) {
  const fs::path dir = tempDir("backup");
  const std::string p = (dir / "map.bnm").string();
  ASSERT_NE(maps().a, maps().b);
  ASSERT_TRUE(saveMapBytes(p, maps().a));
  EXPECT_FALSE(fs::exists(mapBackupPath(p)));
  ASSERT_TRUE(saveMapBytes(p, maps().b));
  EXPECT_EQ(readAll(p), maps().b);
  EXPECT_EQ(readAll(mapBackupPath(p)), maps().a);
  EXPECT_FALSE(fs::exists(mapTempPath(p)));
  fs::remove_all(dir);
}

TEST(MapStore, DamagedMapFallsBackToTheBackupSayingWhy) {
  const fs::path dir = tempDir("fallback");
  const std::string p = (dir / "map.bnm").string();
  const auto& good = maps().a;
  struct Damage {
    std::string name;
    std::vector<uint8_t> bytes;
    std::string expect;
  };
  std::vector<Damage> cases;
  for (size_t cut : {size_t{5}, size_t{30}, good.size() / 2, good.size() - 1})
    cases.push_back({"truncated at " + std::to_string(cut),
                     {good.begin(), good.begin() + static_cast<std::ptrdiff_t>(cut)},
                     cut < 8 ? "no BNMAP magic" : "truncated"});
  {
    auto f = good;
    f[good.size() / 2] ^= 0x04;
    cases.push_back({"bit flip", f, "checksum mismatch"});
  }
  cases.push_back({"png", {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 0}, "PNG image"});
  cases.push_back({"empty", {}, "no BNMAP magic"});
  for (const auto& c : cases) {
    writeAll(mapBackupPath(p), maps().b);
    writeAll(p, c.bytes);
    auto r = loadMapWithBackup(p, limits());
    ASSERT_TRUE(r) << c.name << ": " << r.message();
    EXPECT_EQ(r->from, mapBackupPath(p)) << c.name;
    ASSERT_EQ(r->notes.size(), 2u) << c.name;
    EXPECT_EQ(r->notes[0].rfind(p + ": ", 0), 0u) << r->notes[0];
    EXPECT_NE(r->notes[0].find(c.expect), std::string::npos) << c.name << ": " << r->notes[0];
    EXPECT_EQ(r->notes[1], "using the backup " + mapBackupPath(p));
    // With no usable backup the error names both files.
    writeAll(mapBackupPath(p), {'n', 'o', 'p', 'e'});
    auto none = loadMapWithBackup(p, limits());
    ASSERT_FALSE(none) << c.name;
    EXPECT_NE(none.message().find(p + ": "), std::string::npos) << none.message();
    EXPECT_NE(none.message().find(mapBackupPath(p) + ": not a bodynav map"), std::string::npos)
        << none.message();
  }
  // Missing map, backup present (a crash between moving the old map aside and the rename).
  fs::remove(p);
  writeAll(mapBackupPath(p), maps().b);
  auto r = loadMapWithBackup(p, limits());
  ASSERT_TRUE(r) << r.message();
  EXPECT_EQ(r->notes[0], p + ": missing");
  fs::remove_all(dir);
}

TEST(MapStore, FailedSaveAtEachStepKeepsThePreviousMap) {
  const fs::path dir = tempDir("fail");
  const std::string p = (dir / "map.bnm").string();
  for (SaveStep step :
       {SaveStep::Create, SaveStep::Write, SaveStep::Sync, SaveStep::Backup, SaveStep::Rename}) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    ASSERT_TRUE(saveMapBytes(p, maps().a));
    auto s = saveMapBytes(p, maps().b, [&](SaveStep at) { return at != step; });
    ASSERT_FALSE(s) << saveStepName(step);
    EXPECT_NE(s.message().find("Input/output error"), std::string::npos) << s.message();
    EXPECT_NE(s.message().find(dir.string()), std::string::npos) << s.message();
    EXPECT_EQ(readAll(p), maps().a) << saveStepName(step);
    EXPECT_FALSE(fs::exists(mapTempPath(p))) << saveStepName(step);
    auto r = loadMapWithBackup(p, limits());
    ASSERT_TRUE(r) << r.message();
    EXPECT_EQ(r->from, p);
  }
  // A folder that cannot be written to (here: one that does not exist).
  auto s = saveMapBytes((dir / "no-such" / "map.bnm").string(), maps().a);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("no-such/map.bnm.tmp: cannot create: No such file or directory"),
            std::string::npos)
      << s.message();
  fs::remove_all(dir);
}

// A real full disk: a tiny tmpfs, where mounting one is allowed (root with CAP_SYS_ADMIN);
// skipped elsewhere.
TEST(MapStore, FullDiskKeepsThePreviousMap) {
  const fs::path dir = tempDir("full");
  const auto& old_map = maps().a;
  const size_t size_kib = (old_map.size() * 3 / 2) / 1024 + 8;
  const std::string mount = "mount -t tmpfs -o size=" + std::to_string(size_kib) + "k tmpfs " +
                            dir.string() + " 2>/dev/null";
  if (std::system(mount.c_str()) != 0) GTEST_SKIP() << "cannot mount a tmpfs here";
  struct Unmount {
    fs::path d;
    ~Unmount() {
      if (std::system(("umount " + d.string()).c_str()) == 0) fs::remove_all(d);
    }
  } unmount{dir};
  const std::string p = (dir / "map.bnm").string();
  ASSERT_TRUE(saveMapBytes(p, old_map));
  std::vector<uint8_t> bigger(old_map.size() * 2, 0x5a);
  auto s = saveMapBytes(p, bigger);
  EXPECT_FALSE(s);
  EXPECT_EQ(s.message(), p + ".tmp: write failed: No space left on device");
  EXPECT_EQ(readAll(p), old_map);
  EXPECT_FALSE(fs::exists(mapTempPath(p)));
  auto r = loadMapWithBackup(p, limits());
  EXPECT_TRUE(r) << r.message();
}

TEST(MapStore, ProcessDyingAtEachStepOfASaveLeavesALoadableMap) {
  const fs::path dir = tempDir("crash");
  const std::string p = (dir / "map.bnm").string();
  for (SaveStep step : {SaveStep::Create, SaveStep::Write, SaveStep::Sync, SaveStep::Backup,
                        SaveStep::Rename, SaveStep::SyncFolder}) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    ASSERT_TRUE(saveMapBytes(p, maps().a));
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      // The child dies at `step` without any cleanup, as on a power cut or a kill -9.
      (void)saveMapBytes(p, maps().b, [&](SaveStep at) {
        if (at == step) ::_exit(3);
        return true;
      });
      ::_exit(0);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 3) << saveStepName(step);
    auto r = loadMapWithBackup(p, limits());
    ASSERT_TRUE(r) << saveStepName(step) << ": " << r.message();
    const auto got = readAll(r->from);
    EXPECT_TRUE(got == maps().a || got == maps().b) << saveStepName(step);
    // The next save after the crash works and cleans up.
    ASSERT_TRUE(saveMapBytes(p, maps().b));
    EXPECT_EQ(readAll(p), maps().b);
    EXPECT_FALSE(fs::exists(mapTempPath(p)));
  }
  fs::remove_all(dir);
}

TEST(MapStore, SavingAfterABackupWasUsedKeepsTheGoodBackup) {
  const fs::path dir = tempDir("keepbak");
  const std::string p = (dir / "map.bnm").string();
  writeAll(mapBackupPath(p), maps().a);
  writeAll(p, {maps().b.begin(), maps().b.begin() + 100});  // corrupt
  Sim s;
  auto r = s.nav->loadMap(p);
  ASSERT_TRUE(r) << r.message();
  EXPECT_EQ(r->from, mapBackupPath(p));
  s.nav->mark("after-reboot");
  ASSERT_TRUE(s.nav->mapDirty());
  ASSERT_TRUE(s.nav->saveMap(p));
  EXPECT_EQ(readAll(mapBackupPath(p)), maps().a);  // not the corrupt file
  auto again = loadMapFile(p, limits());
  ASSERT_TRUE(again) << again.message();
  EXPECT_EQ(again->nodes.back().mark, "after-reboot");
  // The next save rotates as usual.
  s.nav->mark("later");
  ASSERT_TRUE(s.nav->saveMap(p));
  auto bak = loadMapFile(mapBackupPath(p), limits());
  ASSERT_TRUE(bak) << bak.message();
  EXPECT_EQ(bak->nodes.back().mark, "after-reboot");
  fs::remove_all(dir);
}

TEST(MapStore, FileLargerThanTheCapacitiesAllowIsRefusedUnread) {
  const fs::path dir = tempDir("huge");
  const std::string p = (dir / "map.bnm").string();
  { std::ofstream(p) << "x"; }
  fs::resize_file(p, uint64_t{1} << 36);  // sparse: takes no disk space
  auto r = loadMapFile(p, limits());
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find(p + ": 68719476736 bytes, more than a map within the tuning's"),
            std::string::npos)
      << r.message();
  fs::remove_all(dir);
}

TEST(MapStore, MapOfAnotherBoardIsRefused) {
  const fs::path dir = tempDir("board");
  const std::string p = (dir / "map.bnm").string();
  auto m = core::decodeMapBytes(maps().a, p, limits());
  ASSERT_TRUE(m) << m.message();
  core::MapData d = std::move(m).value();
  d.cameras = 3;
  d.rig.cameras.pop_back();
  d.rig.H.clear();
  for (int i = 0; i < 3; ++i) d.rig.H.push_back({0, 0, 0});
  for (auto& n : d.nodes) {
    core::FeatureSet keep(n.features.kind(), n.features.size());
    for (size_t i = 0; i < n.features.size(); ++i)
      if (n.features.feature(i).camera < 3)
        keep.push(n.features.feature(i), n.features.descriptor(i));
    n.features = keep;
  }
  ASSERT_TRUE(saveMapBytes(p, core::encodeMap(d.view()).encode()));
  Sim s;
  auto r = s.nav->loadMap(p);
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("made with 3 cameras, the board has 4"), std::string::npos)
      << r.message();
  EXPECT_EQ(s.nav->graph().size(), 0u);
  fs::remove_all(dir);
}
