#include <gtest/gtest.h>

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
