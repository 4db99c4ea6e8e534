// The simulated person at walls: stopped a body radius short of them, sliding along them and round
// their ends, held in a corner, never walking along a wall's own line.
#include "sim/person.h"

#include <gtest/gtest.h>

#include <algorithm>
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

TEST(Person, SlidesRoundAWallsEndMetAtAnAngle) {
  World w;
  w.walls.push_back({{0, 0}, {5, 0}});  // a wall whose west end, at the origin, is a door jamb
  // From the north-west, toward the jamb's end at 20° west of straight down (the way through
  // the door beside it): x and y each alone bring the body nearer the end, and it stood there.
  Person who(w, {-0.5, 1, -70 * M_PI / 180, 0}, steady(), 5);
  Felt f;
  f.go = true;
  who.feel(0, f);
  double nearest = 1e9;
  for (double t = 0; t < 4; t += 0.1) {
    who.step(t, 0.1);
    nearest = std::min(nearest, wallClearance(w, {who.pose().x_m, who.pose().y_m}));
  }
  EXPECT_LT(who.pose().y_m, -1.0) << "slid round the end and walked on through";
  EXPECT_GT(nearest, 0.2 - 1e-6) << "never nearer the wall than the body's radius";
  EXPECT_GT(who.againstWallsS(), 0.0);
  EXPECT_EQ(who.stoppedByWallsS(), 0.0);
}

TEST(Person, StaysInACornerOfTwoWalls) {
  const World w = corridor();
  Person who(w, {4, 1, -M_PI / 4, 0}, steady(), 6);  // into the corner of y = 0 and x = 5
  walk(who, 0, 4);
  // (Within a step of 0.1 m of the body's radius off both.)
  EXPECT_NEAR(who.pose().x_m, 4.8, 0.05);
  EXPECT_NEAR(who.pose().y_m, 0.2, 0.05);
  EXPECT_GT(who.stoppedByWallsS(), 2.0) << "held in the corner";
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
