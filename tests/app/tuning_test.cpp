#include <gtest/gtest.h>

#include <fstream>

#include "rig_file.h"
#include "tuning_file.h"

using bodynav::app::loadTuning;
using bodynav::app::loadTuningFromString;

TEST(Tuning, ShippedDefaultLoads) {
  auto t = loadTuning(std::string(BODYNAV_SOURCE_DIR) + "/config/default.yaml");
  ASSERT_TRUE(t.ok()) << t.message();
  EXPECT_EQ(t->features.type, "orb");
  EXPECT_DOUBLE_EQ(t->loop.rate_hz, 10);
}

TEST(Tuning, ErrorsNameFileLineKeyAndRange) {
  auto t = loadTuningFromString("loop:\n  rate_hz: 100\n", "c.yaml");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.message(), "c.yaml:2: loop.rate_hz: 100 is out of range [1, 30]");
  auto u = loadTuningFromString("features:\n  kind: orb\n", "c.yaml");
  ASSERT_FALSE(u.ok());
  EXPECT_NE(u.message().find("c.yaml:2: features.kind: unknown key"), std::string::npos)
      << u.message();
  auto v = loadTuningFromString("graph: 3\n", "c.yaml");
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.message().find("graph: '3' is not a section"), std::string::npos) << v.message();
}

TEST(Tuning, HomingMethodIsAChoice) {
  auto t =
      loadTuningFromString("guide:\n  homing_method: cone\n  homing_agree_deg: 30\n", "c.yaml");
  ASSERT_TRUE(t.ok()) << t.message();
  using M = bodynav::core::Tuning::Guide::HomingMethod;
  EXPECT_EQ(t->guide.homing_method, M::Cone);
  EXPECT_DOUBLE_EQ(t->guide.homing_agree_deg, 30);
  auto d = loadTuningFromString("guide:\n  homing_weight: 0\n", "c.yaml");
  ASSERT_TRUE(d.ok()) << d.message();
  EXPECT_EQ(d->guide.homing_method, M::Pairwise) << "the pairwise rule unless asked";
  auto c = loadTuningFromString("guide:\n  homing_method: correct\n", "c.yaml");
  ASSERT_TRUE(c.ok()) << c.message();
  EXPECT_EQ(c->guide.homing_method, M::Correct);
  auto u = loadTuningFromString("guide:\n  homing_method: pairs\n", "c.yaml");
  ASSERT_FALSE(u.ok());
  EXPECT_NE(u.message().find("c.yaml:2: guide.homing_method"), std::string::npos) << u.message();
}

// The rig file keeps the bearing model's lens terms; one written before them loads as linear.
TEST(RigFile, RoundTripKeepsTheLensTermsAndOlderFilesAreLinear) {
  const std::string dir = ::testing::TempDir();
  bodynav::core::RigModel rig;
  for (double yaw : {0.0, 180.0}) {
    bodynav::core::CameraBearing c{yaw, -0.1875, 320, 640, 480};
    c.lens_deg[1] = -6.125, c.lens_deg[3] = 0.5;
    rig.cameras.push_back(c);
  }
  rig.H = {{0, 180}, {180, 0}};
  const std::string path = dir + "/rig-lens.yaml";
  ASSERT_TRUE(bodynav::app::saveRigFile(path, rig).ok());
  auto back = bodynav::app::loadRigFile(path);
  ASSERT_TRUE(back.ok()) << back.message();
  ASSERT_EQ(back->cameras.size(), 2u);
  for (size_t c = 0; c < 2; ++c)
    for (int l = 0; l < 4; ++l)
      EXPECT_DOUBLE_EQ(back->cameras[c].lens_deg[l], rig.cameras[c].lens_deg[l]);
  EXPECT_NEAR(back->cameras[1].bearingDeg(20), rig.cameras[1].bearingDeg(20), 1e-3);

  auto old =
      bodynav::app::loadRigFile(std::string(BODYNAV_SOURCE_DIR) + "/tests/data/rig-ctl.yaml");
  ASSERT_TRUE(old.ok()) << old.message();
  for (const auto& c : old->cameras) EXPECT_TRUE(c.linear());

  {
    std::ofstream f(dir + "/rig-bad.yaml");
    f << "format: bodynav-rig-1\ncameras:\n  - {theta_deg: 0, k_deg_per_px: -0.2, cx_px: 320, "
         "width: 640, height: 480, lens_deg: [0, 400, 0, 0]}\nH_deg:\n  - [0]\n";
  }
  auto bad = bodynav::app::loadRigFile(dir + "/rig-bad.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("lens_deg"), std::string::npos) << bad.message();
  EXPECT_NE(bad.message().find("rig-bad.yaml:3"), std::string::npos) << bad.message();
}
