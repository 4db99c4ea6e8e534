// The simulated person at walls: stopped a body radius short of them, sliding along them, never
// walking along a wall's own line.
#include "sim/person.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bodynav::sim {
namespace {

World corridor() {
  World w;
  w.walls.push_back({{0, 0}, {20, 0}});  // a long wall along y = 0
  w.walls.push_back({{5, -5}, {5, 5}});  // and one across at x = 5
  return w;
}

PersonParams steady() {
  PersonParams p;
  p.heading_noise_deg = 0;
  p.reaction_s = 0;
  p.speed_min_mps = p.speed_max_mps = 1.0;
  return p;
}

void walk(Person& who, double direction_deg, double seconds) {
  Felt f;
  f.go = true;
  f.direction_deg = direction_deg;
  who.feel(0, f);
  for (double t = 0; t < seconds; t += 0.1) who.step(t, 0.1);
}

TEST(Person, StopsABodyRadiusShortOfAWall) {
  const World w = corridor();
  Person who(w, {2, 1, -M_PI / 2, 0}, steady(), 1);  // facing the wall at y = 0
  walk(who, 0, 5);
  EXPECT_GT(who.pose().y_m, 0.2 - 1e-6);
  EXPECT_LT(who.pose().y_m, 0.35) << "walked up to it";
  EXPECT_NEAR(who.pose().x_m, 2.0, 1e-6) << "straight into it: nowhere to slide";
  // 0.8 m to walk at 1 m/s, then held there for the rest of the 5 s.
  EXPECT_NEAR(who.stoppedByWallsS(), 4.2, 0.15);
  EXPECT_DOUBLE_EQ(who.againstWallsS(), who.stoppedByWallsS());
}

TEST(Person, SlidesAlongAWallMetAtAnAngle) {
  const World w = corridor();
  Person who(w, {1, 1, -M_PI / 4, 0}, steady(), 2);  // toward the wall, 45° to it
  walk(who, 0, 4);
  EXPECT_GT(who.pose().y_m, 0.2 - 1e-6);
  EXPECT_GT(who.pose().x_m, 3.0) << "slid on along the wall";
  EXPECT_LT(who.pose().x_m, 5.0 - 0.2 + 1e-6) << "and stopped at the one across";
  // Against the wall from about 1.1 s (0.8 m across to it at 45°), sliding the rest of the 4 s
  // (at cos 45°, not yet at the wall across).
  EXPECT_NEAR(who.againstWallsS(), 2.9, 0.2) << "slid";
  EXPECT_EQ(who.stoppedByWallsS(), 0.0);
}

TEST(Person, CountsNoTimeAgainstWallsInTheOpen) {
  const World w = corridor();
  Person who(w, {10, 3, M_PI / 2, 0}, steady(), 4);  // away from both walls
  walk(who, 0, 3);
  EXPECT_GT(who.pose().y_m, 5.5);
  EXPECT_EQ(who.againstWallsS(), 0.0);
  EXPECT_EQ(who.stoppedByWallsS(), 0.0);
}

TEST(Person, CannotWalkAlongAWallsOwnLine) {
  const World w = corridor();
  // Standing on the line of the wall across (x = 5), facing along it: with the crossing test
  // alone, a walk parallel to the wall never "crossed" it.
  Person who(w, {5, -6, M_PI / 2, 0}, steady(), 3);
  walk(who, 0, 4);
  EXPECT_LT(who.pose().y_m, -5.0 + 1e-6) << "stopped at the wall's end, not walked along it";
}

}  // namespace
}  // namespace bodynav::sim
